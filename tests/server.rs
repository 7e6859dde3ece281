//! The real binary on a real socket: port 0, the log names the port, requests over TCP,
//! graceful shutdown on SIGTERM; and the web page in headless Chromium against it.

mod common;

use common::binary::{Server, body, status};
use std::io::{Read, Write};
use std::net::TcpStream;
use std::process::Command;
use std::time::Duration;

/// One request on a new connection: the status and the body.
fn request(server: &Server, raw: &str) -> (u16, String) {
    let out = server.exchange(raw);
    (status(&out), body(&out).to_string())
}

#[test]
fn binary_serves_on_port_zero_and_stops_on_sigterm() {
    let mut server = Server::start(&[]);
    assert!(
        !server.addr.ends_with(":0"),
        "port 0 is resolved in the log: {}",
        server.addr
    );
    let (code, text) = request(
        &server,
        &format!(
            "GET /healthz HTTP/1.1\r\nHost: {}\r\nConnection: close\r\n\r\n",
            server.addr
        ),
    );
    assert_eq!(code, 200);
    assert!(text.contains("\"status\":\"ok\""));
    let json = r#"{"material": "zeolite_4a"}"#;
    let (code, text) = request(
        &server,
        &format!(
            "POST /api/v1/impact HTTP/1.1\r\nHost: {}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{json}",
            server.addr,
            json.len()
        ),
    );
    assert_eq!(code, 200);
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(
        (v["restitution"].as_f64().unwrap() - (893.0f64 / 2094.0).sqrt()).abs() < 1e-7,
        "{}",
        v["restitution"]
    );
    server.stop_within(Duration::from_secs(20));
    let line = server.wait_for_log("/api/v1/impact", Duration::from_secs(2));
    assert!(
        line.as_deref().is_some_and(|l| l.contains("request")),
        "a log line per request: {:?}",
        server.lines
    );
    assert!(server.wait_for_log("shutting down", Duration::from_secs(2)).is_some());
}

/// Runs one browser test script of tests/browser against the binary; its summary line.
fn browser_test(script: &str, summary: &str) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/browser");
    assert!(
        dir.join("node_modules/playwright-core").exists() && dir.join("node_modules/axe-core").exists(),
        "run `npm ci --prefix tests/browser` first (.ci/run does), and install Debian's chromium"
    );
    let mut server = Server::start(&[]);
    let out = Command::new("node")
        .arg(dir.join(script))
        .arg(format!("http://{}", server.addr))
        .output()
        .expect("node runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    server.stop_within(Duration::from_secs(20));
    assert!(out.status.success(), "browser tests failed:\n{stdout}{stderr}");
    assert!(stdout.contains(summary), "{stdout}{stderr}");
}

#[test]
fn web_page_in_headless_chromium() {
    browser_test("page.test.mjs", "11 passed, 0 failed");
}

/// The page as a lab bench (issue 25): readable charts, the compression method editor and
/// results, the series, the analyses of a CSV and of a film, the DEM export of another law,
/// honest input, a lost server, ARIA tabs and axe-core, each at 1280 × 900 and 390 × 844.
#[test]
fn lab_bench_page_in_headless_chromium() {
    browser_test("bench.test.mjs", "30 passed, 0 failed");
}

#[test]
fn sigterm_stops_the_server_within_a_second_while_jobs_compute() {
    let mut server = Server::start(&[]);
    // Six sweeps of 5 million implicit_midpoint steps each (about 0.6 s apiece here):
    // without cancellation a graceful shutdown would wait for all of them.
    let json = r#"{"scene":"hertz","methods":["implicit_midpoint"],"steps_per_contact":[100000,100000,100000,100000,100000],"repeats":10}"#;
    let raw = format!(
        "POST /api/v1/work-precision HTTP/1.1\r\nHost: {}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{json}",
        server.addr,
        json.len()
    );
    let clients: Vec<_> = (0..6)
        .map(|_| {
            let (addr, raw) = (server.addr.clone(), raw.clone());
            std::thread::spawn(move || {
                let mut s = TcpStream::connect(&addr).unwrap();
                s.set_read_timeout(Some(Duration::from_secs(30))).unwrap();
                s.write_all(raw.as_bytes()).unwrap();
                let mut out = String::new();
                let _ = s.read_to_string(&mut out);
                out
            })
        })
        .collect();
    std::thread::sleep(Duration::from_millis(300));
    server.stop_within(Duration::from_secs(1));
    for c in clients {
        let out = c.join().unwrap();
        // each request got an answer (cancelled jobs a 503) or its connection closed
        assert!(out.is_empty() || out.starts_with("HTTP/1.1 "), "{out}");
    }
}
