//! Writes docs/REPRODUCTION.md and docs/reproduction.json: every number of the paper that
//! granulab computes, each by a request to its own API.
//!
//!     cargo run --release --bin reproduce

#[tokio::main]
async fn main() {
    let rows = granulab::reproduction::build().await;
    let doc = granulab::reproduction::document(&rows);
    let json = serde_json::to_string_pretty(&doc).expect("json") + "\n";
    std::fs::write("docs/reproduction.json", json).expect("write docs/reproduction.json");
    std::fs::write("docs/REPRODUCTION.md", granulab::reproduction::markdown(&rows))
        .expect("write docs/REPRODUCTION.md");
    for r in &rows {
        println!(
            "{:<10} {:<40} paper {:<10} granulab {:<12} {}",
            r.section, r.id, r.paper, r.granulab, r.status
        );
    }
}
