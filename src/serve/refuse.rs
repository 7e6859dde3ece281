//! Connections the server does not take: over the connection cap (answered 503 and
//! closed at once) and failed accepts (out of file descriptors: a short pause). Both are
//! logged at most once a second, with the count since the last line.

use std::net::SocketAddr;
use std::time::{Duration, Instant};
use tokio::net::TcpStream;

/// The refusal log's state.
#[derive(Debug, Default)]
pub struct Refusals {
    refused: u64,
    failed: u64,
    last_log: Option<Instant>,
}

/// The answer to a connection over the cap: a complete HTTP/1.1 503 problem+json.
pub fn refusal(cap: usize) -> String {
    let body = format!(
        "{{\"status\":503,\"title\":\"Busy\",\"detail\":\"the server has its largest number of open connections ({cap}); retry in a moment\",\"errors\":[]}}"
    );
    format!(
        "HTTP/1.1 503 Service Unavailable\r\ncontent-type: application/problem+json\r\nretry-after: 1\r\nconnection: close\r\ncontent-length: {}\r\n\r\n{body}",
        body.len()
    )
}

impl Refusals {
    fn due(&mut self) -> bool {
        let due = self.last_log.is_none_or(|t| t.elapsed() >= Duration::from_secs(1));
        if due {
            self.last_log = Some(Instant::now());
        }
        due
    }

    /// Answer 503 without waiting (what the socket's buffer takes) and close.
    pub fn refuse(&mut self, stream: TcpStream, peer: SocketAddr, cap: usize) {
        let _ = stream.try_write(refusal(cap).as_bytes());
        drop(stream);
        self.refused += 1;
        if self.due() {
            tracing::warn!(
                "connection limit reached ({cap} open): refused {} connection(s) with 503, the latest from {peer}",
                self.refused
            );
            self.refused = 0;
        }
    }

    /// An accept failed (typically out of file descriptors): log and pause 50 ms so that
    /// the loop does not spin while connections close.
    pub async fn accept_error(&mut self, e: &std::io::Error) {
        self.failed += 1;
        if self.due() {
            tracing::warn!("accept failed {} time(s): {e}", self.failed);
            self.failed = 0;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}
