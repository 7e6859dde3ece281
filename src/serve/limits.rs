//! The server's connection limits and their defaults.

use std::time::Duration;

/// Largest number of header lines hyper parses; the router refuses more than
/// [`crate::api::http_limits::MAX_HEADERS`] with a problem+json 431, hyper itself (an
/// empty 431) only beyond this.
pub const HYPER_MAX_HEADERS: usize = 200;

/// How long and how many connections the server keeps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// Longest time from waiting for a request (a new connection, or a keep-alive one after
    /// its last answer) to the end of its headers: also the idle keep-alive timeout.
    pub header_read: Duration,
    /// Longest time from the end of a request's headers to the end of its body.
    pub body_read: Duration,
    /// Largest number of open connections; one more is answered 503 and closed.
    pub max_connections: usize,
    /// At shutdown, the longest wait for busy connections to finish their answer.
    pub shutdown_grace: Duration,
}

impl Default for Limits {
    /// 10 s for headers (and idle keep-alive), 30 s for a body, 512 connections, 0.6 s of
    /// shutdown grace.
    fn default() -> Self {
        Limits {
            header_read: Duration::from_secs(10),
            body_read: Duration::from_secs(30),
            max_connections: 512,
            shutdown_grace: Duration::from_millis(600),
        }
    }
}
