//! `POST /api/v1/compression/fit`: Table 6 through the route, and a calibration round trip.

mod common;

use common::http::post_json;
use common::table6::{AMPLITUDES, E_EQ, W_EL_UJ, W_L_UJ};
use granulab::contact::AnyLaw;
use granulab::contact::power_law_plastic::{PowerLawPlastic, PowerUnloading};
use granulab::rigs::compression::fit::{Family, Problem, Row, Scales, model_rows, program};
use serde_json::{Value, json};

async fn post(path: &str, body: Value) -> (u16, Value) {
    let (s, _, b) = post_json(path, &body.to_string(), "application/json").await;
    (s.as_u16(), serde_json::from_slice(&b).unwrap_or(Value::Null))
}

#[tokio::test]
async fn table6_through_the_fit_route() {
    // Table 6 (d = 1.62 mm, ρ = 1150 kg/m³): W_L and W_el (µJ) of each amplitude's first cycle
    let table: Vec<_> = (0..4)
        .map(|i| (AMPLITUDES[i], W_L_UJ[i], W_EL_UJ[i], E_EQ[i]))
        .collect();
    let rows: Vec<Value> = table
        .iter()
        .map(|(f, wl, wel, _)| json!({"amplitude_n": f, "repeats": 5, "loading_work_j": wl * 1e-6, "elastic_work_j": wel * 1e-6}))
        .collect();
    let body = json!({"diameter_m": 1.62e-3, "density_kg_m3": 1150, "family": "power_law_plastic_hertzian", "saturation_alpha": 2.0, "rows": rows});
    let (s, v) = post("/api/v1/compression/fit", body).await;
    assert_eq!(s, 200, "{v}");
    for (i, (_, wl, wel, e)) in table.iter().enumerate() {
        let m = &v["residuals"][i]["model"];
        assert!(
            (m["equivalent_restitution"].as_f64().unwrap() - e).abs() <= 0.03,
            "{i}: {m}"
        );
        assert!(
            (m["loading_work_j"].as_f64().unwrap() / (wl * 1e-6) - 1.0).abs() <= 0.15,
            "{i}: {m}"
        );
        assert!(
            (m["elastic_work_j"].as_f64().unwrap() / (wel * 1e-6) - 1.0).abs() <= 0.15,
            "{i}: {m}"
        );
    }
    assert_eq!(v["parameters"].as_array().unwrap().len(), 4);
    assert!(
        v["parameters"]
            .as_array()
            .unwrap()
            .iter()
            .all(|p| p["std"].as_f64().unwrap() > 0.0)
    );
    // the fitted law is ready for the other routes
    let (s, r) = post(
        "/api/v1/impact",
        json!({"material": "zeolite_13x", "diameter_m": 1.62e-3, "law": v["law"], "velocity_m_per_s": 1.0}),
    )
    .await;
    assert_eq!(s, 200, "{r}");
    // bad rows are refused at their pointers
    let (s, r) = post(
        "/api/v1/compression/fit",
        json!({"diameter_m": 1.62e-3, "family": "hertz", "rows": [{"amplitude_n": -1}]}),
    )
    .await;
    assert_eq!(s, 422, "{r}");
    let t = r.to_string();
    assert!(t.contains("/family") && t.contains("/rows/0/amplitude_n"), "{r}");
}

#[tokio::test]
async fn fit_route_recovers_a_known_granule_calibration_round_trip() {
    // rows written by the rig itself with a known power-law granule (a calibration round
    // trip: the fit's model is the same rig), five amplitudes, no hardening
    let d = 1.6e-3;
    let truth = PowerLawPlastic::new(0.5 * d, 40e6, 1.3, PowerUnloading::Power { plasticity_ratio: 0.35 }).unwrap();
    let amplitudes = [1.0, 2.5, 4.0, 6.0, 9.0];
    let p = Problem {
        rows: amplitudes
            .iter()
            .map(|&a| Row {
                amplitude: a,
                repeats: 1,
                ..Row::default()
            })
            .collect(),
        diameter: d,
        mass: std::f64::consts::PI / 6.0 * d.powi(3) * 1000.0,
        family: Family::PowerLawPlastic,
        alpha: None,
        scales: Scales {
            relative: 0.05,
            restitution: 0.01,
        },
        max_evaluations: 10,
        deadline: None,
    };
    let m = model_rows(&p, AnyLaw::PowerLawPlastic(truth), &program(&p.rows)).unwrap();
    let rows: Vec<Value> = amplitudes
        .iter()
        .zip(&m)
        .map(|(a, r)| json!({"amplitude_n": a, "loading_work_j": r.loading_work, "elastic_work_j": r.elastic_work}))
        .collect();
    let (s, v) = post(
        "/api/v1/compression/fit",
        json!({"diameter_m": d, "family": "power_law_plastic", "rows": rows}),
    )
    .await;
    assert_eq!(s, 200, "{v}");
    let truth_values = [40e6, 1.3, 0.35];
    for (p, t) in v["parameters"].as_array().unwrap().iter().zip(truth_values) {
        let (x, sd) = (p["value"].as_f64().unwrap(), p["std"].as_f64().unwrap());
        assert!((x / t - 1.0).abs() < 0.01, "{p} against {t}");
        assert!((x - t).abs() <= 3.0 * sd.max(1e-9 * t), "{p} against {t}: outside 3σ");
    }
}
