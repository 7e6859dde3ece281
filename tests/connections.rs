//! Connections held to their limits, over real sockets against the release binary: a
//! client dripping its headers or its body, an idle keep-alive connection, more
//! connections than the cap, SIGTERM with half-sent requests open, and computations
//! cancelled by a shutdown.

mod common;

use common::binary::{Server, body, header, status};
use std::io::{ErrorKind, Read, Write};
use std::time::{Duration, Instant};

/// Read until the server closes the connection (or `limit` passes): (bytes, when closed).
fn read_until_closed(s: &mut std::net::TcpStream, limit: Duration) -> (String, Option<Duration>) {
    let t = Instant::now();
    s.set_read_timeout(Some(Duration::from_millis(50))).unwrap();
    let mut out = Vec::new();
    let mut buf = [0u8; 4096];
    while t.elapsed() < limit {
        match s.read(&mut buf) {
            Ok(0) => return (String::from_utf8_lossy(&out).into_owned(), Some(t.elapsed())),
            Ok(n) => out.extend_from_slice(&buf[..n]),
            Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {}
            Err(_) => return (String::from_utf8_lossy(&out).into_owned(), Some(t.elapsed())),
        }
    }
    (String::from_utf8_lossy(&out).into_owned(), None)
}

#[test]
fn a_client_dripping_its_headers_is_disconnected_by_the_header_timeout() {
    let mut server = Server::start(&["--header-timeout-s", "1"]);
    let mut s = server.connect();
    let head = format!(
        "GET /healthz HTTP/1.1\r\nHost: {}\r\nX-Slow: {}\r\n",
        server.addr,
        "a".repeat(60)
    );
    let t = Instant::now();
    let mut closed = None;
    // one byte every 50 ms: the headers would take 5 s to complete
    for b in head.bytes() {
        if s.write_all(&[b]).is_err() {
            closed = Some(t.elapsed());
            break;
        }
        let (_, c) = read_until_closed(&mut s, Duration::from_millis(50));
        if let Some(c) = c {
            closed = Some(t.elapsed().saturating_sub(Duration::from_millis(50)) + c);
            break;
        }
    }
    let closed = closed.expect("the connection is closed before its headers complete");
    assert!(
        closed >= Duration::from_millis(900) && closed < Duration::from_millis(2500),
        "closed after {closed:?}, the header timeout is 1 s"
    );
    assert!(
        server
            .wait_for_log("closed: no complete request within 1.0 s", Duration::from_secs(2))
            .is_some(),
        "a log line says why"
    );
}

#[test]
fn an_idle_keep_alive_connection_is_closed_after_the_timeout() {
    let server = Server::start(&["--header-timeout-s", "1"]);
    let mut s = server.connect();
    s.write_all(format!("GET /healthz HTTP/1.1\r\nHost: {}\r\n\r\n", server.addr).as_bytes())
        .unwrap();
    let t = Instant::now();
    let (out, closed) = read_until_closed(&mut s, Duration::from_secs(5));
    assert_eq!(status(&out), 200, "{out}");
    assert!(header(&out, "connection").is_none(), "keep-alive by default: {out}");
    let closed = closed.expect("the idle connection is closed");
    assert!(
        closed >= Duration::from_millis(900) && closed < Duration::from_millis(2500),
        "idle connection closed after {:?} (the timeout is 1 s)",
        t.elapsed()
    );
}

#[test]
fn a_body_arriving_too_slowly_is_answered_408_and_the_connection_closed() {
    let server = Server::start(&["--body-timeout-s", "1"]);
    let mut s = server.connect();
    let json = r#"{"material": "zeolite_4a"}"#;
    s.write_all(
        format!(
            "POST /api/v1/impact HTTP/1.1\r\nHost: {}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n{{",
            server.addr,
            json.len()
        )
        .as_bytes(),
    )
    .unwrap();
    let (out, closed) = read_until_closed(&mut s, Duration::from_secs(5));
    let closed = closed.expect("the connection is closed");
    assert!(closed < Duration::from_millis(2500), "closed after {closed:?}");
    assert_eq!(status(&out), 408, "{out}");
    assert_eq!(header(&out, "content-type"), Some("application/problem+json"));
    let v: serde_json::Value = serde_json::from_str(body(&out)).unwrap();
    assert_eq!(v["status"], 408);
}

#[test]
fn sigterm_with_half_sent_requests_open_exits_within_a_second() {
    let mut server = Server::start(&[]);
    // headers cut in the middle, a body cut in the middle, an idle connection
    let mut a = server.connect();
    a.write_all(b"GET /healthz HTTP/1.1\r\nHo").unwrap();
    let mut b = server.connect();
    b.write_all(
        b"POST /api/v1/impact HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{\"mat",
    )
    .unwrap();
    let _idle = server.connect();
    std::thread::sleep(Duration::from_millis(200));
    let took = server.stop_within(Duration::from_secs(1));
    assert!(took < Duration::from_secs(1), "{took:?}");
    let (_, closed) = read_until_closed(&mut a, Duration::from_secs(1));
    assert!(closed.is_some(), "the half-sent connection is closed");
}

#[test]
fn connections_over_the_cap_are_refused_at_once_with_a_log_line() {
    let mut server = Server::start(&["--max-connections", "4"]);
    // four open connections, each served once (so each is accepted and counted)
    let mut open: Vec<_> = (0..4)
        .map(|_| {
            let mut s = server.connect();
            s.write_all(b"GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n").unwrap();
            let mut buf = [0u8; 512];
            let n = s.read(&mut buf).unwrap();
            assert_eq!(status(&String::from_utf8_lossy(&buf[..n])), 200);
            s
        })
        .collect();
    let t = Instant::now();
    let mut fifth = server.connect();
    let (out, closed) = read_until_closed(&mut fifth, Duration::from_secs(2));
    assert!(
        closed.is_some_and(|c| c < Duration::from_millis(500)),
        "{:?}",
        t.elapsed()
    );
    assert_eq!(status(&out), 503, "{out}");
    assert_eq!(header(&out, "content-type"), Some("application/problem+json"));
    assert_eq!(header(&out, "retry-after"), Some("1"));
    let v: serde_json::Value = serde_json::from_str(body(&out)).unwrap();
    assert!(v["detail"].as_str().unwrap().contains("(4)"), "{v}");
    assert!(
        server
            .wait_for_log("connection limit reached (4 open)", Duration::from_secs(2))
            .is_some()
    );
    // one closes: a new connection is served again
    drop(open.pop());
    std::thread::sleep(Duration::from_millis(200));
    let out = server.exchange("GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    assert_eq!(status(&out), 200, "{out}");
}

#[test]
fn computations_cancelled_by_a_shutdown_answer_503_shutting_down() {
    let mut server = Server::start(&[]);
    // three sweeps of 5 million implicit_midpoint steps (about 0.6 s each alone)
    let json = r#"{"scene":"hertz","methods":["implicit_midpoint"],"steps_per_contact":[100000,100000,100000,100000,100000],"repeats":10}"#;
    let raw = format!(
        "POST /api/v1/work-precision HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{json}",
        json.len()
    );
    let clients: Vec<_> = (0..3)
        .map(|_| {
            let (addr, raw) = (server.addr.clone(), raw.clone());
            std::thread::spawn(move || {
                let mut s = std::net::TcpStream::connect(&addr).unwrap();
                s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
                s.write_all(raw.as_bytes()).unwrap();
                let mut out = Vec::new();
                let _ = s.read_to_end(&mut out);
                String::from_utf8_lossy(&out).into_owned()
            })
        })
        .collect();
    std::thread::sleep(Duration::from_millis(250));
    server.stop_within(Duration::from_secs(1));
    for c in clients {
        let out = c.join().unwrap();
        let head: String = out.chars().take(400).collect();
        assert_eq!(status(&out), 503, "a cancelled computation is not a result: {head}");
        assert_eq!(header(&out, "content-type"), Some("application/problem+json"), "{head}");
        assert_eq!(header(&out, "retry-after"), Some("5"), "{head}");
        let v: serde_json::Value = serde_json::from_str(body(&out)).unwrap();
        assert_eq!(v["title"], "Shutting down", "{v}");
    }
}
