//! Writes the work-precision charts of the impact engine: one JSON and one SVG per scene
//! into the directory given as the first argument (default `docs/work-precision`).
//!
//!     cargo run --release --bin work_precision -- docs/work-precision

use granulab::charts::work_precision_svg;
use granulab::impact::work_precision::{ChartScene, SweepConfig, sweep};
use std::path::PathBuf;

fn main() -> std::io::Result<()> {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "docs/work-precision".into()));
    std::fs::create_dir_all(&dir)?;
    let config = SweepConfig {
        repeats: 7,
        ..Default::default()
    };
    for scene in ChartScene::ALL {
        let wp = sweep(scene, &config);
        let json = serde_json::to_string_pretty(&wp).expect("serializable");
        std::fs::write(dir.join(format!("{}.json", scene.name())), json)?;
        std::fs::write(dir.join(format!("{}.svg", scene.name())), work_precision_svg(&wp))?;
        println!(
            "{}: {} points, reference {}",
            scene.name(),
            wp.points.len(),
            wp.reference.source
        );
    }
    Ok(())
}
