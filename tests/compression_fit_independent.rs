//! An independent check of POST /api/v1/compression/fit: per-cycle rows written here from the
//! power-law plastic law's closed forms (coded in this test, not the crate's law), sent to the
//! route, and the recovered p_F, n and λ_P compared with the values the rows were written from.

mod common;

use axum::http::StatusCode;
use common::http::post_json;
use serde_json::{Value, json};
use std::f64::consts::PI;

const D: f64 = 1.62e-3;
const P_F: f64 = 40e6;
const N: f64 = 1.5;
const LAMBDA: f64 = 0.3;

/// Rows of a stepped program (one cycle at each amplitude, no hardening), both contacts:
/// loading F = k₁δⁿ, k₁ = 2πR p_F (R/100)^{1−n}; unloading k₂(δⁿ − δ_pⁿ), k₂ = k₁/λ_P,
/// δ_pⁿ = (1 − λ_P)δ_maxⁿ; the reload of a higher amplitude elastic to the previous maximum.
fn rows(amplitudes: &[f64]) -> Vec<Value> {
    let r = 0.5 * D;
    let k1 = 2.0 * PI * r * P_F * (0.01 * r).powf(1.0 - N);
    let k2 = k1 / LAMBDA;
    let released = |m: f64, p: f64| k2 * ((m.powf(N + 1.0) - p.powf(N + 1.0)) / (N + 1.0) - p.powf(N) * (m - p));
    let (mut prev_max, mut prev_p, mut prev_el) = (0.0f64, 0.0f64, 0.0f64);
    amplitudes
        .iter()
        .map(|&f| {
            let m = (f / k1).powf(1.0 / N);
            let p = m * (1.0 - LAMBDA).powf(1.0 / N);
            let plastic = k1 * (m.powf(N + 1.0) - prev_max.powf(N + 1.0)) / (N + 1.0);
            let w_l = 2.0 * (prev_el + plastic);
            let w_el = released(m, p);
            let row = json!({"amplitude_n": f, "repeats": 1, "loading_work_j": w_l, "elastic_work_j": 2.0 * w_el,
                "plastic_displacement_m": 2.0 * (p - prev_p)});
            (prev_max, prev_p, prev_el) = (m, p, w_el);
            row
        })
        .collect()
}

#[tokio::test]
async fn the_fit_recovers_a_power_law_granule_from_rows_written_independently() {
    let body = json!({"diameter_m": D, "density_kg_m3": 1150, "family": "power_law_plastic",
        "rows": rows(&[2.0, 5.0, 8.0, 11.0])});
    let (s, _, b) = post_json("/api/v1/compression/fit", &body.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&b).unwrap();
    assert_eq!(s, StatusCode::OK, "{v}");
    for (name, truth) in [
        ("flow_pressure_pa", P_F),
        ("flow_exponent", N),
        ("plasticity_ratio", LAMBDA),
    ] {
        let p = v["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == name)
            .expect(name);
        let (x, sd) = (p["value"].as_f64().unwrap(), p["std"].as_f64().unwrap_or(0.0));
        // within its stated uncertainty (3σ); exact rows leave σ of order 1e-5 relative, so a
        // floor of 1e-4 relative covers the rig's sampling of the curve
        assert!(sd.is_finite() && sd > 0.0, "{name}: σ {sd}");
        assert!(
            (x - truth).abs() <= (3.0 * sd).max(1e-4 * truth),
            "{name}: {x} ± {sd}, truth {truth}: {v}"
        );
    }
}
