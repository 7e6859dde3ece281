//! Writes docs/REPRODUCTION.md and docs/reproduction.json (every number of the paper that
//! granulab computes, each by a request to its own API) and the SVGs of docs/figures/
//! (granulab's curves beside the numbers the paper states for its figures).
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
    std::fs::create_dir_all("docs/figures").expect("create docs/figures");
    for f in granulab::reproduction::figures().await {
        std::fs::write(format!("docs/figures/{}", f.file), &f.svg).expect("write docs/figures");
    }
    for r in &rows {
        println!(
            "{:<10} {:<40} paper {:<10} granulab {:<12} {}",
            r.section, r.id, r.paper, r.granulab, r.status
        );
    }
}
