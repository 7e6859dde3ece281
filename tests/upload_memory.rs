//! The memory of uploads is bounded by design (issue 18, defect 1): the release binary on
//! a real socket receives the largest allowed body of each upload kind at once — a JSON
//! frame table, a measured curve, a frame table CSV, PNG frames, ZIPs of frames in
//! several parts, ZIPs with huge entries, and a body over the limit — and its peak
//! resident memory (VmHWM) stays under the documented bound: its idle peak plus the
//! uploads' budget (`UPLOAD_MEMORY_MIB`) plus 64 MiB for everything else.

use granulab::api::uploads::UPLOAD_MEMORY_MIB;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

#[path = "common/upload.rs"]
mod upload;

struct Server {
    child: Child,
    addr: String,
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn start() -> Server {
    let mut child = Command::new(env!("CARGO_BIN_EXE_granulab"))
        .args(["--addr", "127.0.0.1:0"])
        .env("RUST_LOG", "warn,granulab=info")
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary starts");
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    let addr = loop {
        let line = lines.next().expect("the server logs its address").unwrap();
        if let Some(rest) = line.split("listening on http://").nth(1) {
            break rest.split_whitespace().next().unwrap().to_string();
        }
    };
    std::thread::spawn(move || lines.for_each(drop));
    Server { child, addr }
}

/// A field of /proc/PID/status, KiB.
fn status_kib(pid: u32, field: &str) -> u64 {
    let s = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap();
    let line = s.lines().find(|l| l.starts_with(field)).unwrap();
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

/// POST `body` and read the answer's status (the server may answer before it has read
/// the whole body: a refused write is not an error here). 503s are retried.
fn post(addr: &str, path: &str, ct: &str, body: &[u8]) -> u16 {
    for _ in 0..30 {
        let mut s = TcpStream::connect(addr).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(60))).unwrap();
        let head = format!(
            "POST {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: {ct}\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
            body.len()
        );
        let _ = s.write_all(head.as_bytes()).and_then(|_| s.write_all(body));
        let mut out = Vec::new();
        let _ = s.read_to_end(&mut out);
        let text = String::from_utf8_lossy(&out);
        let status: u16 = text.split_whitespace().nth(1).and_then(|c| c.parse().ok()).unwrap_or(0);
        if status != 503 {
            return status;
        }
        std::thread::sleep(Duration::from_millis(500));
    }
    503
}

const FILM: &str = "/api/v1/drop/analysis";
const SETTINGS: [(&str, &str); 2] = [("fps", "4000"), ("pixel_size_m", "6e-5")];

/// An upload: what it is, its path, content type, body and the statuses it may get.
type Body = (&'static str, &'static str, String, Vec<u8>, Vec<u16>);

/// The largest allowed body of each kind.
fn bodies() -> Vec<Body> {
    let mut out = Vec::new();
    // a JSON frame table just under the route's 1 MiB
    let row = r#"{"frame": 1234, "x_px": 123.45678901234567, "y_px": 234.5678901234567},"#;
    let mut json = String::from(r#"{"fps": 4000, "pixel_size_m": 6e-5, "frames": ["#);
    while json.len() + row.len() + 200 < 1 << 20 {
        json.push_str(row);
    }
    json.push_str(r#"{"frame": 0, "x_px": 1, "y_px": 1}]}"#);
    out.push((
        "JSON frame table",
        FILM,
        "application/json".into(),
        json.into_bytes(),
        vec![422],
    ));
    // a 60 MiB JSON array of zeros: refused from its Content-Length
    let mut zeros = b"{\"frames\": [".to_vec();
    zeros.extend(b"0,".repeat(30 << 20));
    zeros.extend(b"0]}");
    out.push(("60 MiB JSON", FILM, "application/json".into(), zeros, vec![413]));
    // a measured curve just under 8 MiB: two arrays of 2 million zeros
    let half = "0,".repeat(1_999_999) + "0";
    let curve = format!(
        r#"{{"diameter_m": 1e-3, "poisson_ratio": 0.25, "curve": {{"displacement_m": [{half}], "force_n": [{half}]}}}}"#
    );
    assert!(curve.len() < 8 << 20);
    out.push((
        "curve",
        "/api/v1/compression/analysis",
        "application/json".into(),
        curve.into_bytes(),
        vec![422],
    ));
    // a frame table CSV at its part's 1 MiB
    let mut csv = String::from("frame,x_px,y_px\n");
    let mut k = 0;
    while csv.len() + 40 < 1 << 20 {
        csv.push_str(&format!("{k},{:.6},{:.6}\n", 100.0 + k as f64 * 1e-3, 50.0));
        k += 1;
    }
    let (ct, body) = upload::multipart(&SETTINGS, &[("frame_table", "t.csv", csv.into_bytes())]);
    out.push(("CSV", FILM, ct, body, vec![422]));
    // PNG frames of noise filling the 64 MiB body
    let frame = upload::png(2048, 2048, |x, y| upload::noise(x, y, 7));
    let n = ((64 << 20) - 4096) / (frame.len() + 200);
    let files: Vec<_> = (0..n).map(|_| ("frame", "f.png", frame.clone())).collect();
    let (ct, body) = upload::multipart(&SETTINGS, &files);
    assert!(body.len() <= 64 << 20, "{}", body.len());
    out.push(("PNG frames", FILM, ct, body, vec![200, 422]));
    // three ZIPs of twenty black 4 Mpx frames: 240 Mpx decoded
    let black = upload::png(2048, 2048, |_, _| 0);
    let z = upload::zip_of(
        &(0..20)
            .map(|k| (format!("{k:02}.png"), black.clone()))
            .collect::<Vec<_>>(),
    );
    let (ct, body) = upload::multipart(
        &SETTINGS,
        &[
            ("frames_zip", "a.zip", z.clone()),
            ("frames_zip", "b.zip", z.clone()),
            ("frames_zip", "c.zip", z),
        ],
    );
    out.push(("ZIPs of frames", FILM, ct, body, vec![200, 422]));
    // four ZIPs, each a 200 MiB entry of zeros
    let z = upload::zip_of(&[("big.png".to_string(), vec![0u8; 200 << 20])]);
    let files: Vec<_> = (0..4).map(|_| ("frames_zip", "z.zip", z.clone())).collect();
    let (ct, body) = upload::multipart(&SETTINGS, &files);
    out.push(("ZIPs of 200 MiB entries", FILM, ct, body, vec![422]));
    out
}

#[test]
fn the_largest_uploads_at_once_stay_within_the_documented_memory() {
    let bodies = bodies();
    let server = start();
    let pid = server.child.id();
    // warm: one small analysis
    let (ct, body) = upload::multipart(
        &SETTINGS,
        &[("frame_table", "t.csv", b"frame,x_px,y_px\n0,1,1\n".to_vec())],
    );
    assert_eq!(post(&server.addr, FILM, &ct, &body), 200);
    let idle = status_kib(pid, "VmHWM:");
    let started = Instant::now();
    let handles: Vec<_> = bodies
        .into_iter()
        .map(|(what, path, ct, body, want)| {
            let addr = server.addr.clone();
            std::thread::spawn(move || {
                let status = post(&addr, path, &ct, &body);
                (what, status, want)
            })
        })
        .collect();
    for h in handles {
        let (what, status, want) = h.join().unwrap();
        assert!(want.contains(&status), "{what}: {status}, expected one of {want:?}");
    }
    let peak = status_kib(pid, "VmHWM:");
    let bound = idle + (UPLOAD_MEMORY_MIB as u64 + 64) * 1024;
    eprintln!(
        "idle peak {} MiB, peak {} MiB, bound {} MiB, {:.1} s",
        idle / 1024,
        peak / 1024,
        bound / 1024,
        started.elapsed().as_secs_f64()
    );
    assert!(
        peak <= bound,
        "peak RSS {} MiB over the bound {} MiB",
        peak / 1024,
        bound / 1024
    );
    // and the server still answers at once
    let t = Instant::now();
    let (ct, body) = upload::multipart(
        &SETTINGS,
        &[("frame_table", "t.csv", b"frame,x_px,y_px\n0,1,1\n".to_vec())],
    );
    assert_eq!(post(&server.addr, FILM, &ct, &body), 200);
    assert!(t.elapsed() < Duration::from_secs(5));
}
