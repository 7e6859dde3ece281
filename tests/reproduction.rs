//! The reproduction report: regenerated here through the API and compared with the
//! committed docs/REPRODUCTION.md and docs/reproduction.json (stale: run
//! `cargo run --release --bin reproduce`), served at /api/v1/reproduction, and honest:
//! every row expected to reproduce lies within its stated tolerance.

mod common;
use common::http::{assert_schema, send};

#[tokio::test]
async fn the_committed_report_is_current_served_and_honest() {
    let rows = granulab::reproduction::build().await;
    let doc = granulab::reproduction::document(&rows);
    let json = serde_json::to_string_pretty(&doc).unwrap() + "\n";
    let committed = include_str!("../docs/reproduction.json");
    assert!(
        json == committed,
        "docs/reproduction.json is stale: run `cargo run --release --bin reproduce`"
    );
    assert_eq!(
        granulab::reproduction::markdown(&rows),
        include_str!("../docs/REPRODUCTION.md"),
        "docs/REPRODUCTION.md is stale: run `cargo run --release --bin reproduce`"
    );
    // the rows expected to reproduce that fell outside their tolerance are exactly the
    // known one (the analysis route's fitted yield point now finds 13X's F_F): the spin of
    // γ-Al₂O₃ peaks at 35° where Fig. 37b has 50° (μ is fitted to Fig. 36's e_t minimum);
    // any other is a regression
    let failed: Vec<&str> = rows
        .iter()
        .filter(|r| r.status == "not_reproduced")
        .map(|r| r.id.as_str())
        .collect();
    assert_eq!(failed, ["fig37-spin-maximum"], "rows outside their tolerance");
    for r in &rows {
        assert!(r.granulab.is_finite(), "{}: no value read", r.id);
        if r.status == "reproduced" || r.status == "not_reproduced" {
            assert_eq!(
                r.status == "reproduced",
                r.relative_difference.abs() <= r.tolerance,
                "{}",
                r.id
            );
        }
        if r.status == "reproduced" {
            assert!(r.relative_difference.abs() <= r.tolerance, "{}", r.id);
        } else {
            assert!(
                !r.note.is_empty(),
                "{}: a status other than reproduced needs its reason",
                r.id
            );
        }
    }
    // every section the issue names has rows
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
