//! The release binary on a real socket: started with arguments on port 0, its address
//! read from its log, its log lines collected, stopped by a signal.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::Receiver;
use std::time::{Duration, Instant};

/// A running `granulab` process.
pub struct Server {
    /// The process.
    pub child: Child,
    /// `127.0.0.1:PORT`.
    pub addr: String,
    log: Receiver<String>,
    /// Log lines read so far.
    pub lines: Vec<String>,
}

impl Server {
    /// Start `granulab --addr 127.0.0.1:0 ARGS…` and wait for its address.
    // The child is reaped by `stop_within` or by `Drop`, which clippy cannot see.
    #[allow(clippy::zombie_processes)]
    pub fn start(args: &[&str]) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_granulab"))
            .args(["--addr", "127.0.0.1:0"])
            .args(args)
            .env("RUST_LOG", "info")
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("the binary starts");
        let stdout = child.stdout.take().unwrap();
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                let _ = tx.send(line);
            }
        });
        let deadline = Instant::now() + Duration::from_secs(20);
        loop {
            let line = rx
                .recv_timeout(deadline.saturating_duration_since(Instant::now()))
                .expect("the server logs its address");
            if let Some(rest) = line.split("listening on http://").nth(1) {
                let addr = rest.split_whitespace().next().unwrap().to_string();
                return Server {
                    child,
                    addr,
                    log: rx,
                    lines: vec![line],
                };
            }
        }
    }

    /// A new connection.
    pub fn connect(&self) -> TcpStream {
        let s = TcpStream::connect(&self.addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(30))).unwrap();
        s
    }

    /// Send `raw` on a new connection and read until the server closes it.
    pub fn exchange(&self, raw: &str) -> String {
        let mut s = self.connect();
        s.write_all(raw.as_bytes()).unwrap();
        let mut out = Vec::new();
        let _ = s.read_to_end(&mut out);
        String::from_utf8_lossy(&out).into_owned()
    }

    /// Wait up to `within` for a log line containing `needle`.
    pub fn wait_for_log(&mut self, needle: &str, within: Duration) -> Option<String> {
        let deadline = Instant::now() + within;
        if let Some(l) = self.lines.iter().find(|l| l.contains(needle)) {
            return Some(l.clone());
        }
        while let Ok(l) = self
            .log
            .recv_timeout(deadline.saturating_duration_since(Instant::now()))
        {
            self.lines.push(l.clone());
            if l.contains(needle) {
                return Some(l);
            }
        }
        None
    }

    /// Send SIGTERM; the time until the process has exited (panics after `limit`).
    pub fn stop_within(&mut self, limit: Duration) -> Duration {
        let pid = self.child.id().to_string();
        let t = Instant::now();
        assert!(Command::new("kill").args(["-TERM", &pid]).status().unwrap().success());
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                assert!(status.success(), "a graceful shutdown exits 0: {status:?}");
                return t.elapsed();
            }
            assert!(
                t.elapsed() < limit,
                "the server still runs {:.2} s after SIGTERM",
                t.elapsed().as_secs_f64()
            );
            std::thread::sleep(Duration::from_millis(5));
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if self.child.try_wait().ok().flatten().is_none() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}

/// The status code of a raw HTTP/1.1 answer (0 when there is none).
pub fn status(raw: &str) -> u16 {
    raw.strip_prefix("HTTP/1.1 ")
        .and_then(|r| r.get(..3))
        .and_then(|c| c.parse().ok())
        .unwrap_or(0)
}

/// The value of a header of a raw answer (names compared without case).
pub fn header<'a>(raw: &'a str, name: &str) -> Option<&'a str> {
    let head = raw.split("\r\n\r\n").next()?;
    head.lines().skip(1).find_map(|l| {
        let (k, v) = l.split_once(':')?;
        k.eq_ignore_ascii_case(name).then(|| v.trim())
    })
}

/// The body of a raw answer.
pub fn body(raw: &str) -> &str {
    raw.split_once("\r\n\r\n").map_or("", |x| x.1)
}
