//! The reproduction report: regenerated here through the API and compared with the
//! committed docs/REPRODUCTION.md and docs/reproduction.json (stale: run
//! `cargo run --release --bin reproduce`), served at /api/v1/reproduction, and honest: every
//! row's class and status is the one tests/reproduction_expected.tsv states, a status judged
//! by a tolerance agrees with it, and every row says why.

mod common;
use common::http::{assert_schema, send};

/// (id, class, status) of every row, in order, as the checked-in table states them.
fn expected() -> Vec<(String, String, String)> {
    include_str!("reproduction_expected.tsv")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            assert_eq!(f.len(), 3, "reproduction_expected.tsv: {l}");
            (f[0].to_string(), f[1].to_string(), f[2].to_string())
        })
        .collect()
}

#[tokio::test]
async fn the_committed_report_is_current_served_and_honest() {
    let rows = granulab::reproduction::build().await;
    let doc = granulab::reproduction::document(&rows);
    let json = serde_json::to_string_pretty(&doc).unwrap() + "\n";
    assert!(
        json == include_str!("../docs/reproduction.json"),
        "docs/reproduction.json is stale: run `cargo run --release --bin reproduce`"
    );
    assert_eq!(
        granulab::reproduction::markdown(&rows),
        include_str!("../docs/REPRODUCTION.md"),
        "docs/REPRODUCTION.md is stale: run `cargo run --release --bin reproduce`"
    );
    // a row whose class or status changes must change the checked-in table with it
    let got: Vec<(String, String, String)> = rows
        .iter()
        .map(|r| (r.id.clone(), r.class.to_string(), r.status.to_string()))
        .collect();
    let want = expected();
    let changed: Vec<String> = want
        .iter()
        .zip(&got)
        .filter(|(w, g)| w != g)
        .map(|(w, g)| format!("{} {} {} → {} {} {}", w.0, w.1, w.2, g.0, g.1, g.2))
        .collect();
    assert!(changed.is_empty(), "rows changed class or status: {changed:#?}");
    assert_eq!(
        got.len(),
        want.len(),
        "rows added or removed: update reproduction_expected.tsv"
    );
}

#[tokio::test]
async fn every_status_means_one_thing() {
    let rows = granulab::reproduction::build().await;
    let mut ids = std::collections::BTreeSet::new();
    for r in &rows {
        assert!(ids.insert(r.id.clone()), "{}: id twice", r.id);
        assert!(r.granulab.is_finite(), "{}: no value read", r.id);
        assert!(r.note.len() > 40, "{}: a note that stands on its own", r.id);
        assert!(!r.note.contains("PHYSICS"), "{}: the note is not only a pointer", r.id);
        match r.status {
            // judged by the tolerance stated before computing
            "reproduced" => assert!(r.relative_difference.abs() <= r.tolerance, "{}", r.id),
            "not_reproduced" => {
                assert!(r.relative_difference.abs() > r.tolerance, "{}", r.id);
                assert!(r.note.contains("% off"), "{}: says by how much", r.id);
            }
            // stated, and only for the classes they describe
            "not_reproducible" => assert_eq!(r.class, "prediction", "{}", r.id),
            "paper_inconsistent" => assert_eq!(r.class, "paper_check", "{}", r.id),
            s => panic!("{}: status {s}", r.id),
        }
        match r.class {
            "calibration" => assert!(r.note.contains("round trip"), "{}: says it is a round trip", r.id),
            "identity" => assert!(
                r.note.contains("by construction") || r.note.contains("read back"),
                "{}: says it is an identity",
                r.id
            ),
            "prediction" | "paper_check" => {}
            c => panic!("{}: class {c}", r.id),
        }
        // a tolerance from the paper's ± or printed precision: never zero unless the row
        // reads an input back or counts
        assert!(
            r.tolerance > 0.0 || r.class == "identity" || r.unit == "cycles",
            "{}",
            r.id
        );
    }
    // the headline counts predictions only, and the counts add up
    let doc = granulab::reproduction::document(&rows);
    let p = &doc["summary"]["predictions"];
    let n = |s: &str| rows.iter().filter(|r| r.class == "prediction" && r.status == s).count() as u64;
    assert_eq!(p["reproduced"], n("reproduced"));
    assert_eq!(p["not_reproduced"], n("not_reproduced"));
    assert_eq!(p["not_reproducible"], n("not_reproducible"));
    let total: u64 = doc["summary"]["by_class"]
        .as_object()
        .unwrap()
        .values()
        .flat_map(|m| m.as_object().unwrap().values())
        .map(|v| v.as_u64().unwrap())
        .sum();
    assert_eq!(total as usize, rows.len());
    for s in [
        "Table 2",
        "Table 3",
        "Table 4",
        "Table 5",
        "Table 6",
        "Table 7",
        "Closed forms",
        "Figures",
    ] {
        assert!(rows.iter().any(|r| r.section == s), "{s}");
    }
    let (status, ct, body) = send(
        axum::http::Request::get("/api/v1/reproduction")
            .body(axum::body::Body::empty())
            .unwrap(),
    )
    .await;
    assert_eq!((status.as_u16(), ct.as_str()), (200, "application/json"));
    let served: serde_json::Value = serde_json::from_slice(&body).unwrap();
    assert_schema("Reproduction", &served);
    assert_eq!(served, doc);
}

#[tokio::test]
async fn the_committed_figures_are_what_the_command_draws() {
    let figures = granulab::reproduction::figures().await;
    assert!(figures.len() >= 10, "figures: {}", figures.len());
    let rows = granulab::reproduction::build().await;
    for f in &figures {
        let path = format!("{}/docs/figures/{}", env!("CARGO_MANIFEST_DIR"), f.file);
        let committed = std::fs::read_to_string(&path)
            .unwrap_or_else(|_| panic!("{path} missing: run `cargo run --release --bin reproduce`"));
        assert!(
            committed == f.svg,
            "{path} is stale: run `cargo run --release --bin reproduce`"
        );
        // an SVG document: one root element, closed, with drawn paths and the paper's series
        let t = f.svg.trim();
        assert!(
            t.starts_with("<svg") && t.ends_with("</svg>"),
            "{}: not an SVG document",
            f.file
        );
        assert_eq!(t.matches("<svg").count(), 1, "{}", f.file);
        assert!(
            t.contains("<polyline") || t.contains("<path"),
            "{}: nothing drawn",
            f.file
        );
        assert!(
            t.contains("paper, as printed"),
            "{}: the paper's numbers are marked",
            f.file
        );
        assert!(!t.contains("NaN"), "{}: a value was not read", f.file);
    }
    // every figure a row links exists, and every figure is linked from a row
    for r in rows.iter().filter_map(|r| r.figure) {
        assert!(figures.iter().any(|f| f.file == r), "{r}: linked but not drawn");
    }
    for f in &figures {
        assert!(
            rows.iter().any(|r| r.figure == Some(f.file)),
            "{}: drawn but linked from no row",
            f.file
        );
    }
}

#[test]
fn the_reproduction_tab_in_headless_chromium() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/browser");
    assert!(
        dir.join("node_modules/playwright-core").exists(),
        "run `npm ci --prefix tests/browser` first (.ci/run does), and install Debian's chromium"
    );
    let server = common::binary::Server::start(&[]);
    let out = std::process::Command::new("node")
        .arg(dir.join("reproduction.test.mjs"))
        .arg(format!("http://{}", server.addr))
        .output()
        .expect("node runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}{}", String::from_utf8_lossy(&out.stderr));
    drop(server);
    assert!(out.status.success(), "browser tests failed:\n{stdout}");
    assert!(stdout.contains("4 passed, 0 failed"), "{stdout}");
}
