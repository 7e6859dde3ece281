//! One tolerance for every number a drop reports (issue 22, defect 5): an effect is left
//! out only if none of the impact velocity, the rebound height and e from heights moves by
//! more than the tolerance — checked against the full model through the real router — and
//! e from heights is not reported on an inclined plate, where it is no measure of e.

use serde_json::{Value, json};

mod common;
use common::http::post_json;

async fn drop(body: Value) -> Value {
    let (s, _, b) = post_json("/api/v1/drop", &body.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&b).unwrap();
    assert_eq!(s, 200, "{v}");
    v
}

#[tokio::test]
async fn every_reported_number_is_within_the_tolerance_of_the_full_model() {
    for (tol, h) in [(0.01, 0.02), (0.01, 0.05), (0.003, 0.02), (0.001, 0.3)] {
        for id in ["gamma_alumina", "sodium_benzoate_fine"] {
            let body =
                |model: &str| json!({"material": id, "height_m": h, "camera": false, "model": model, "tolerance": tol});
            let reduced = drop(body("reduced")).await;
            let full = drop(body("full")).await;
            for p in [
                "/impact_velocity_m_per_s",
                "/rebound_height_m",
                "/restitution/from_heights",
                "/restitution/true",
            ] {
                let a = reduced.pointer(p).and_then(Value::as_f64).unwrap();
                let b = full.pointer(p).and_then(Value::as_f64).unwrap();
                assert!(
                    (a / b - 1.0).abs() <= tol,
                    "{id} h {h} tolerance {tol} {p}: reduced {a} against full {b}"
                );
            }
        }
    }
}

#[tokio::test]
async fn e_from_heights_is_not_reported_on_an_inclined_plate() {
    let v =
        drop(json!({"material": "gamma_alumina", "height_m": 0.1, "camera": false, "target": {"inclination_deg": 30}}))
            .await;
    assert!(v["restitution"]["from_heights"].is_null(), "{}", v["restitution"]);
    assert!(v["restitution"]["true"].as_f64().unwrap() > 0.5);
    let v = drop(json!({"material": "gamma_alumina", "height_m": 0.1, "camera": false})).await;
    assert!(v["restitution"]["from_heights"].as_f64().is_some());
}
