//! The DEM exports verified by running the codes: for every preset and every model of
//! LAMMPS, LIGGGHTS and Yade (Debian's packages, installed by scripts/test.sh), the
//! exported check inputs — a granule hitting the wall, and two granules colliding
//! head-on in the code's pair style — are run at three velocities of the range with the
//! exported parameters, and the `granulab_check e=… tc=…` each prints must agree with
//! the export's `predicted` (the wall's, and `particle.predicted`) within 1e-3 relative. granulab computes `predicted` from its own model of
//! each code's force law; the codes compute theirs — the comparison is independent.

use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::http::post_json;

const PRESETS: [&str; 5] = [
    "gamma_alumina",
    "zeolite_4a",
    "zeolite_13x",
    "sodium_benzoate_fine",
    "sodium_benzoate_coarse",
];
const MODELS: [(&str, &str); 9] = [
    ("lammps", "hertz_tsuji"),
    ("lammps", "hertz_viscoelastic"),
    ("lammps", "hooke"),
    ("liggghts", "hertz"),
    ("liggghts", "hooke"),
    ("liggghts", "thornton_ning"),
    ("liggghts", "hooke_hysteresis"),
    ("yade", "viscoelastic"),
    ("yade", "hertz_mindlin"),
];
/// The presets whose granule–granule inputs are run too (every model; a hard elastic-plastic
/// granule and a soft plastic one, to keep the binary's time modest).
const PAIR_PRESETS: [&str; 2] = ["gamma_alumina", "sodium_benzoate_coarse"];
/// The check velocity first (the slowest, so that the run covers the longest contact).
const VELOCITIES: [f64; 3] = [1.0, 2.5, 5.0];

async fn export(material: &str, code: &str, model: &str) -> Value {
    let body = json!({"material": material, "code": code, "model": model, "velocities_m_per_s": VELOCITIES});
    let (s, _, b) = post_json("/api/v1/dem-export", &body.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&b).unwrap();
    assert_eq!(s, 200, "{material} {code} {model}: {v}");
    v
}

fn binary(code: &str) -> &'static str {
    match code {
        "lammps" => "lmp",
        "liggghts" => "liggghts",
        _ => "yade",
    }
}

/// Run the input at `v` and read its check line.
fn run(code: &str, dir: &Path, file: &str, v: f64) -> (f64, f64) {
    let mut cmd = Command::new(binary(code));
    match code {
        "lammps" => cmd.args(["-in", file, "-log", "none", "-nocite", "-var", "v", &v.to_string()]),
        "liggghts" => cmd.args(["-in", file, "-log", "none", "-var", "v", &v.to_string()]),
        _ => cmd.args(["-n", "-x", file, &v.to_string()]),
    };
    let out = cmd
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("{code} must be installed (scripts/test.sh installs Debian's package): {e}"));
    let text = String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    let line = text
        .lines()
        .find(|l| l.starts_with("granulab_check "))
        .unwrap_or_else(|| panic!("{code} {file} at {v} m/s printed no check line:\n{text}"));
    let field = |k: &str| -> f64 {
        line.split_whitespace()
            .find_map(|w| w.strip_prefix(k))
            .and_then(|x| x.parse().ok())
            .unwrap_or_else(|| panic!("no {k} in {line:?}"))
    };
    (field("e="), field("tc="))
}

#[tokio::test(flavor = "multi_thread")]
async fn every_exported_input_gives_the_predicted_restitution_and_contact_time() {
    let root = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("dem_codes");
    let mut jobs = Vec::new();
    for material in PRESETS {
        for (code, model) in MODELS {
            let x = export(material, code, model).await;
            // the granule–wall contact at the top level, the granule–granule one under
            // "particle" (two granules colliding head-on in the code's pair style)
            let parts = if PAIR_PRESETS.contains(&material) {
                vec![(&x, "wall"), (&x["particle"], "particle")]
            } else {
                vec![(&x, "wall")]
            };
            for (part, contact) in parts {
                let dir = root.join(format!("{material}-{code}-{model}-{contact}"));
                std::fs::create_dir_all(&dir).unwrap();
                let file = part["check"]["file_name"].as_str().unwrap().to_string();
                std::fs::write(dir.join(&file), part["input"].as_str().unwrap()).unwrap();
                for (i, v) in VELOCITIES.iter().enumerate() {
                    let p = &part["predicted"][i];
                    assert_eq!(p["velocity_m_per_s"].as_f64().unwrap(), *v);
                    jobs.push((
                        format!("{material} {code} {model} {contact} at {v} m/s"),
                        code,
                        dir.clone(),
                        file.clone(),
                        *v,
                        p["restitution"].as_f64().unwrap(),
                        p["contact_time_s"].as_f64().unwrap(),
                    ));
                }
            }
        }
    }
    // the runs, a few at a time
    let results: Vec<(String, f64, f64, f64, f64)> = std::thread::scope(|s| {
        let chunks: Vec<_> = jobs.chunks(jobs.len().div_ceil(4)).collect();
        let handles: Vec<_> = chunks
            .into_iter()
            .map(|chunk| {
                s.spawn(move || {
                    chunk
                        .iter()
                        .map(|(name, code, dir, file, v, e, tc)| {
                            let (e_code, tc_code) = run(code, dir, file, *v);
                            (name.clone(), *e, e_code, *tc, tc_code)
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(
        results.len(),
        (PRESETS.len() + PAIR_PRESETS.len()) * MODELS.len() * VELOCITIES.len()
    );
    let mut worst = (0.0_f64, String::new());
    let mut failures = Vec::new();
    for (name, e, e_code, tc, tc_code) in &results {
        let de = (e_code / e - 1.0).abs();
        let dt = (tc_code / tc - 1.0).abs();
        if de.max(dt) > worst.0 {
            worst = (de.max(dt), name.clone());
        }
        if de > 1e-3 || dt > 1e-3 {
            failures.push(format!(
                "{name}: e {e_code} (code) against {e} (predicted), t_c {tc_code} against {tc}"
            ));
        }
    }
    eprintln!("largest relative difference: {:.2e} ({})", worst.0, worst.1);
    assert!(failures.is_empty(), "{failures:#?}");
}
