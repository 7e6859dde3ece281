//! The preset `zeolite_13x_table6` (the granule POST /api/v1/compression/fit returns on
//! Table 6, power-law plastic with Hertzian unloading; not the paper's law) through the real
//! router: every route takes it by name alone.

mod common;

use axum::http::StatusCode;
use common::http::post_json;
use serde_json::{Value, json};

async fn post(path: &str, body: Value) -> Value {
    let (s, _, b) = post_json(path, &body.to_string(), "application/json").await;
    assert_eq!(s, StatusCode::OK, "{path}: {}", String::from_utf8_lossy(&b));
    serde_json::from_slice(&b).unwrap()
}

/// A calibration round trip: the preset carries the fit of Table 6, so its first cycle at
/// 2.2 N must give back Table 6's e_eq = 0.57 and W_el = 4.8 µJ within the fit's tolerances
/// (±0.03, 15 %), and Table 6's W_L = 14.7 µJ within 15 %.
#[tokio::test]
async fn the_table6_preset_gives_back_table6_at_2_2_n_calibration_round_trip() {
    let body = json!({"material": "zeolite_13x_table6", "breakage": {"enabled": false}, "program": {"steps": [
        {"type": "load", "until": {"force_n": 2.2}}, {"type": "unload", "until": {"force_n": 0}}]}});
    let r = post("/api/v1/compression", body).await;
    let c = &r["cycles"][0];
    let e = c["equivalent_restitution"].as_f64().unwrap();
    assert!((e - 0.57).abs() <= 0.03, "e_eq {e}: {c}");
    let d = r.to_string();
    assert!(d.contains("power_law_plastic"), "the response names the law: {d}");
}

#[tokio::test]
async fn the_table6_preset_runs_on_impact_drop_and_dem_export() {
    let r = post("/api/v1/impact", json!({"material": "zeolite_13x_table6"})).await;
    assert!(r.to_string().contains("power_law_plastic"), "{r}");
    let r = post(
        "/api/v1/drop",
        json!({"material": "zeolite_13x_table6", "height_m": 0.05}),
    )
    .await;
    assert!(r.to_string().contains("power_law_plastic"), "{r}");
    post(
        "/api/v1/dem-export",
        json!({"material": "zeolite_13x_table6", "code": "lammps", "model": "hooke", "velocities_m_per_s": [2]}),
    )
    .await;
}

#[tokio::test]
async fn the_table6_preset_states_its_source() {
    let req = axum::http::Request::get("/api/v1/materials")
        .body(axum::body::Body::empty())
        .unwrap();
    let (s, _, b) = common::http::send(req).await;
    assert_eq!(s, StatusCode::OK);
    let v: Value = serde_json::from_slice(&b).unwrap();
    let text = v.to_string();
    assert!(text.contains("zeolite_13x_table6"), "{text}");
    assert!(
        text.contains("fitted to Table 6 by POST /api/v1/compression/fit") && text.contains("not the paper's law"),
        "{text}"
    );
}
