//! POST /api/v1/compression/fit from a cyclic test given as its curve: one written here
//! from the power-law plastic law's equations (an independent check), and the rig's own
//! cyclic curve (a round trip).

mod common;

use axum::http::StatusCode;
use common::http::post_json;
use serde_json::{Value, json};
use std::f64::consts::PI;

const D: f64 = 1.62e-3;
const P_F: f64 = 40e6;
const N: f64 = 1.5;
const LAMBDA: f64 = 0.3;

/// A stepped test (one cycle at each amplitude) as samples, both contacts (s = 2δ): loading
/// F = k₁δⁿ, k₁ = 2πR p_F (R/100)^{1−n}; unloading k₂(δⁿ − δ_pⁿ), k₂ = k₁/λ_P,
/// δ_pⁿ = (1 − λ_P)δ_maxⁿ; the reload elastic along the last unloading to its maximum.
fn curve(amplitudes: &[f64], per_run: usize) -> (Vec<f64>, Vec<f64>) {
    let r = 0.5 * D;
    let k1 = 2.0 * PI * r * P_F * (0.01 * r).powf(1.0 - N);
    let k2 = k1 / LAMBDA;
    let (mut s, mut f) = (Vec::new(), Vec::new());
    let (mut from, mut prev): (f64, Option<(f64, f64)>) = (-2e-6, None); // (δ_max, δ_p)
    for &amp in amplitudes {
        let m = (amp / k1).powf(1.0 / N);
        let p = m * (1.0 - LAMBDA).powf(1.0 / N);
        for i in 0..=per_run {
            let d = from + (m - from) * i as f64 / per_run as f64;
            let force = match prev {
                Some((pm, pp)) if d < pm => k2 * (d.max(pp).powf(N) - pp.powf(N)),
                _ => k1 * d.max(0.0).powf(N),
            };
            s.push(2.0 * d);
            f.push(force);
        }
        let to = p - 1e-6;
        for i in 1..=per_run {
            let d = m + (to - m) * i as f64 / per_run as f64;
            s.push(2.0 * d);
            f.push(k2 * (d.max(p).powf(N) - p.powf(N)));
        }
        (from, prev) = (to, Some((m, p)));
    }
    (s, f)
}

fn parameter(v: &Value, name: &str) -> (f64, f64) {
    let p = v["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == name)
        .expect(name);
    (p["value"].as_f64().unwrap(), p["std"].as_f64().unwrap_or(0.0))
}

#[tokio::test]
async fn the_fit_recovers_a_power_law_granule_from_a_curve_written_independently() {
    let (s, f) = curve(&[2.0, 5.0, 8.0, 11.0], 1500);
    let body = json!({"diameter_m": D, "density_kg_m3": 1150, "family": "power_law_plastic", "plates": "rigid",
        "curve": {"displacement_m": s, "force_n": f}});
    let (st, _, b) = post_json("/api/v1/compression/fit", &body.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&b).unwrap();
    assert_eq!(st, StatusCode::OK, "{v}");
    assert_eq!(
        v["rows_from_curve"]["rows"].as_array().unwrap().len(),
        4,
        "{}",
        v["rows_from_curve"]
    );
    for (name, truth) in [
        ("flow_pressure_pa", P_F),
        ("flow_exponent", N),
        ("plasticity_ratio", LAMBDA),
    ] {
        let (x, sd) = parameter(&v, name);
        assert!(sd.is_finite() && sd > 0.0, "{name}: σ {sd}");
        // within 3σ; the curve's trapezoid works and the rig's sampling leave a floor of
        // 1e-3 relative
        assert!(
            (x - truth).abs() <= (3.0 * sd).max(1e-3 * truth),
            "{name}: {x} ± {sd}, truth {truth}"
        );
    }
}

#[tokio::test]
async fn round_trip_the_rigs_own_cyclic_curve_gives_back_its_law() {
    let law = json!({"type": "power_law_plastic", "flow_pressure_pa": P_F, "flow_exponent": N, "unloading": "power", "plasticity_ratio": LAMBDA});
    let steps: Vec<Value> = [2.0, 5.0, 8.0, 11.0]
        .iter()
        .flat_map(|a| {
            [
                json!({"type": "load", "speed_m_per_s": 2e-5, "until": {"force_n": a}}),
                json!({"type": "unload", "speed_m_per_s": 2e-5, "until": {"force_n": 0}}),
            ]
        })
        .collect();
    let sim = json!({"diameter_m": D, "density_kg_m3": 1150, "plates": "rigid", "law": law, "breakage": {"enabled": false}, "program": {"steps": steps}});
    let (st, _, b) = post_json("/api/v1/compression", &sim.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&b).unwrap();
    assert_eq!(st, StatusCode::OK, "{v}");
    let body = json!({"diameter_m": D, "density_kg_m3": 1150, "family": "power_law_plastic", "plates": "rigid",
        "curve": {"displacement_m": v["curve"]["displacement_m"], "force_n": v["curve"]["force_n"]}});
    let (st, _, b) = post_json("/api/v1/compression/fit", &body.to_string(), "application/json").await;
    let fit: Value = serde_json::from_slice(&b).unwrap();
    assert_eq!(st, StatusCode::OK, "{fit}");
    for (name, truth) in [
        ("flow_pressure_pa", P_F),
        ("flow_exponent", N),
        ("plasticity_ratio", LAMBDA),
    ] {
        let (x, sd) = parameter(&fit, name);
        assert!(
            (x - truth).abs() <= (3.0 * sd).max(1e-3 * truth),
            "{name}: {x} ± {sd}, truth {truth}"
        );
    }
}
