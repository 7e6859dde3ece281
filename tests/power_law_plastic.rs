//! The power-law plastic law (beyond the paper) against its closed forms, and through
//! every route: impact, drop, compression, DEM export.

mod common;

use common::http::post_json;
use granulab::contact::power_law_plastic::{PowerLawPlastic, PowerUnloading};
use granulab::contact::{Compressed, History, Kinematics, NormalLaw};
use serde_json::{Value, json};

async fn post(path: &str, body: Value) -> (u16, Value) {
    let (s, _, b) = post_json(path, &body.to_string(), "application/json").await;
    (s.as_u16(), serde_json::from_slice(&b).unwrap_or(Value::Null))
}

#[test]
fn loading_and_unloading_follow_their_closed_forms() {
    let r = 0.8e-3;
    let law = PowerLawPlastic::new(r, 50e6, 1.5, PowerUnloading::Power { plasticity_ratio: 0.4 }).unwrap();
    // F = 2πR p_F δ_ref (δ/δ_ref)ⁿ, δ_ref = R/100, written out
    let d = 20e-6;
    let d_ref = r / 100.0;
    let f = 2.0 * std::f64::consts::PI * r * 50e6 * d_ref * (d / d_ref).powf(1.5);
    assert!((law.loading_force(d) / f - 1.0).abs() < 1e-12);
    // δ_pⁿ = (1 − λ_P) δ_maxⁿ, and the released work by a numerical integral (Simpson)
    let mut h = History::default();
    for i in 1..=100 {
        law.advance(&Kinematics::moving(d * i as f64 / 100.0, 1.0), &mut h);
    }
    let dp = d * 0.6f64.powf(1.0 / 1.5);
    assert!((h.plastic_overlap / dp - 1.0).abs() < 1e-12);
    let n = 2000;
    let step = (d - dp) / n as f64;
    let g = |x: f64| law.force(&Kinematics::moving(x, -1.0), &h);
    let simpson: f64 = (0..n)
        .map(|i| {
            let a = dp + i as f64 * step;
            step / 6.0 * (g(a) + 4.0 * g(a + 0.5 * step) + g(a + step))
        })
        .sum();
    assert!(
        (law.released_work(d) / simpson - 1.0).abs() < 1e-6,
        "{} {simpson}",
        law.released_work(d)
    );
    // continuous at the top, zero at δ_p
    assert!((g(d) / f - 1.0).abs() < 1e-9 && g(dp) == 0.0);
    // Hertzian unloading with β = 0: F = (4/3)E*√R_p (δ − δ_p)^{3/2}, R_p = 4E* a³/(3F), a² = 2Rδ − δ²
    let e = 5e9;
    let hz = PowerLawPlastic::new(
        r,
        50e6,
        1.5,
        PowerUnloading::Hertzian {
            e_star: e,
            modulus_exponent: 0.0,
        },
    )
    .unwrap();
    let a2: f64 = 2.0 * r * d - d * d;
    let r_p = 4.0 * e * a2.powf(1.5) / (3.0 * f);
    let dp = d - a2 / r_p;
    assert!((hz.plastic_overlap(d) / dp - 1.0).abs() < 1e-12);
    // in compression both contacts are in series: total displacement twice the overlap
    let c = Compressed(granulab::contact::AnyLaw::PowerLawPlastic(law));
    assert!((c.force(&Kinematics::at(2.0 * d), &History::default()) / f - 1.0).abs() < 1e-12);
}

#[tokio::test]
async fn every_route_runs_the_law() {
    let law = json!({"type": "power_law_plastic", "flow_pressure_pa": 37.4e6, "flow_exponent": 1.92,
        "unloading": "hertzian", "youngs_modulus_pa": 3e9, "modulus_exponent": 1.4});
    let (s, v) = post(
        "/api/v1/impact",
        json!({"material": "zeolite_13x", "law": law, "velocity_m_per_s": 2.0}),
    )
    .await;
    assert_eq!(s, 200, "{v}");
    let e = v["restitution"].as_f64().or(v["outcome"]["restitution"].as_f64());
    eprintln!("impact e = {e:?}");
    assert_eq!(v["model"]["law"]["type"], "power_law_plastic", "{}", v["model"]);
    let (s, v) = post(
        "/api/v1/drop",
        json!({"material": "zeolite_13x", "law": law, "height_m": 0.1, "camera": false}),
    )
    .await;
    assert_eq!(s, 200, "{v}");
    let steps = json!([{"type": "cycle", "count": 3, "steps": [
        {"type": "load", "until": {"force_n": 5.0}}, {"type": "unload", "until": {"force_n": 0}}]}]);
    let (s, v) = post(
        "/api/v1/compression",
        json!({"material": "zeolite_13x", "law": law, "breakage": {"enabled": false},
        "program": {"steps": steps}}),
    )
    .await;
    assert_eq!(s, 200, "{v}");
    assert_eq!(v["cycles"].as_array().unwrap().len(), 3);
    assert_eq!(v["model"]["cyclic_hardening"]["enabled"], true, "{}", v["model"]);
    let (s, v) = post("/api/v1/dem-export", json!({"material": "zeolite_13x", "law": law, "code": "liggghts", "model": "hooke", "velocities_m_per_s": [1.0, 2.0]})).await;
    assert_eq!(s, 200, "{v}");
    // the Edinburgh model of LIGGGHTS is refused at /model, saying why
    let (s, v) = post("/api/v1/dem-export", json!({"material": "zeolite_13x", "law": law, "code": "liggghts", "model": "edinburgh", "velocities_m_per_s": [1.0]})).await;
    assert_eq!(s, 422, "{v}");
    assert!(
        v.to_string().contains("/model") && v.to_string().contains("not exported yet"),
        "{v}"
    );
    // a bad exponent is refused at its pointer with the range
    let (s, v) = post("/api/v1/impact", json!({"material": "zeolite_13x", "law": {"type": "power_law_plastic", "flow_pressure_pa": 1e7, "flow_exponent": 4}})).await;
    assert_eq!(s, 422, "{v}");
    assert!(
        v.to_string().contains("/law/flow_exponent") && v.to_string().contains("[1, 3]"),
        "{v}"
    );
}
