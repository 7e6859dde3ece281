//! The real binary on a real socket: port 0, the log names the port, requests over TCP,
//! graceful shutdown on SIGTERM; and the web page in headless Chromium against it.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

struct Server {
    child: Child,
    addr: String,
    log: std::sync::mpsc::Receiver<String>,
}

impl Server {
    // The child is reaped by `terminate` or by `Drop`, which clippy cannot see.
    #[allow(clippy::zombie_processes)]
    fn start() -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_granulab"))
            .args(["--addr", "127.0.0.1:0"])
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
                assert!(!addr.ends_with(":0"), "port 0 is resolved in the log: {line}");
                return Server { child, addr, log: rx };
            }
        }
    }

    fn request(&self, raw: &str) -> (u16, String) {
        let mut s = TcpStream::connect(&self.addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(30))).unwrap();
        s.write_all(raw.as_bytes()).unwrap();
        let mut out = String::new();
        s.read_to_string(&mut out).unwrap();
        let status = out.split_whitespace().nth(1).unwrap().parse().unwrap();
        let body = out.split_once("\r\n\r\n").map(|x| x.1.to_string()).unwrap_or_default();
        (status, body)
    }

    fn terminate(&mut self) -> Vec<String> {
        let pid = self.child.id().to_string();
        assert!(Command::new("kill").args(["-TERM", &pid]).status().unwrap().success());
        let deadline = Instant::now() + Duration::from_secs(20);
        loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                assert!(status.success(), "graceful shutdown exits 0: {status:?}");
                break;
            }
            assert!(Instant::now() < deadline, "the server stops on SIGTERM");
            std::thread::sleep(Duration::from_millis(50));
        }
        self.log.try_iter().collect()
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

#[test]
fn binary_serves_on_port_zero_and_stops_on_sigterm() {
    let mut server = Server::start();
    let (status, body) = server.request(&format!(
        "GET /healthz HTTP/1.1\r\nHost: {}\r\nConnection: close\r\n\r\n",
        server.addr
    ));
    assert_eq!(status, 200);
    assert!(body.contains("\"status\":\"ok\""));
    let json = r#"{"material": "zeolite_4a"}"#;
    let (status, body) = server.request(&format!(
        "POST /api/v1/impact HTTP/1.1\r\nHost: {}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{json}",
        server.addr,
        json.len()
    ));
    assert_eq!(status, 200);
    let v: serde_json::Value = serde_json::from_str(&body).unwrap();
    assert!(
        (v["restitution"].as_f64().unwrap() - (893.0f64 / 2094.0).sqrt()).abs() < 1e-7,
        "{}",
        v["restitution"]
    );
    let log = server.terminate();
    assert!(
        log.iter()
            .any(|l| l.contains("request") && l.contains("/api/v1/impact")),
        "a log line per request: {log:?}"
    );
    assert!(log.iter().any(|l| l.contains("shutting down")));
}

#[test]
fn web_page_in_headless_chromium() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/browser");
    assert!(
        dir.join("node_modules/playwright-core").exists(),
        "run `npm ci --prefix tests/browser` first (.ci/run does), and install Debian's chromium"
    );
    let mut server = Server::start();
    let out = Command::new("node")
        .arg(dir.join("page.test.mjs"))
        .arg(format!("http://{}", server.addr))
        .output()
        .expect("node runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}{}", String::from_utf8_lossy(&out.stderr));
    server.terminate();
    assert!(out.status.success(), "browser tests failed:\n{stdout}");
    assert!(stdout.contains("11 passed, 0 failed"), "{stdout}");
}

#[test]
fn sigterm_stops_the_server_within_a_second_while_jobs_compute() {
    let server = Server::start();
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
    let mut server = server;
    let pid = server.child.id().to_string();
    let t = Instant::now();
    assert!(Command::new("kill").args(["-TERM", &pid]).status().unwrap().success());
    loop {
        if let Some(status) = server.child.try_wait().unwrap() {
            assert!(status.success(), "{status:?}");
            break;
        }
        assert!(
            t.elapsed() < Duration::from_secs(1),
            "the server still runs 1 s after SIGTERM"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    for c in clients {
        let out = c.join().unwrap();
        // each request got an answer (cancelled jobs a 503) or its connection closed
        assert!(out.is_empty() || out.starts_with("HTTP/1.1 "), "{out}");
    }
}
