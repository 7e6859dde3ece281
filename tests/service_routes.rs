//! The HTTP service through the real router (`tower::ServiceExt::oneshot`): routes
//! against openapi.yaml, responses validated against the spec's schemas, numbers,
//! content negotiation, and every kind of bad input.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use granulab::api::{app, routes};
use http_body_util::BodyExt;
use serde_json::{Value, json};
use std::collections::BTreeSet;
use tower::ServiceExt;

mod common;
use common::http::{assert_schema, post_json, send, spec};

async fn get(path: &str) -> (StatusCode, String, Vec<u8>) {
    send(Request::get(path).body(Body::empty()).unwrap()).await
}

async fn impact(body: Value) -> (StatusCode, Value) {
    let (s, _, b) = post_json("/api/v1/impact", &body.to_string(), "application/json").await;
    (s, serde_json::from_slice(&b).unwrap_or(Value::Null))
}

/// A 4xx problem naming `field`.
fn assert_problem(status: StatusCode, ct: &str, body: &[u8], expected: StatusCode, field: Option<&str>) -> Value {
    assert_eq!(status, expected, "{}", String::from_utf8_lossy(body));
    assert_eq!(ct, "application/problem+json");
    let v: Value = serde_json::from_slice(body).unwrap();
    assert_schema("Problem", &v);
    assert_eq!(v["status"], expected.as_u16());
    if let Some(f) = field {
        let fields: Vec<&str> = v["errors"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["field"].as_str().unwrap())
            .collect();
        assert!(fields.contains(&f), "expected field {f} in {fields:?}: {v}");
    }
    v
}

#[test]
fn served_routes_and_the_spec_agree() {
    let spec = spec();
    let documented: BTreeSet<(String, String)> = spec["paths"]
        .as_object()
        .unwrap()
        .iter()
        .flat_map(|(path, ops)| ops.as_object().unwrap().keys().map(move |m| (m.clone(), path.clone())))
        .collect();
    let served: BTreeSet<(String, String)> = routes()
        .into_iter()
        .map(|(m, p, _)| (m.to_string(), p.to_string()))
        .collect();
    assert_eq!(
        documented, served,
        "openapi.yaml and api::routes() must list the same routes"
    );
    assert_eq!(spec["openapi"], "3.1.0");
}

#[test]
fn the_specs_law_schemas_are_the_core_law_table() {
    // openapi.yaml holds the law schemas generated from the table (cargo run --bin
    // law_schemas prints them): a law or parameter added to one and not the other fails
    let spec = spec();
    for (name, expected) in granulab::api::law_schema::law_schemas() {
        let documented = &spec["components"]["schemas"][&name];
        assert_eq!(
            documented, &expected,
            "openapi.yaml's {name} differs from the law table; regenerate with `cargo run --bin law_schemas`"
        );
    }
    // and every law schema validates a request the parser accepts, and refuses what it refuses
    for law in granulab::contact::law_table::LAWS {
        let ok = json!({"type": law.name});
        assert_schema("Law", &ok);
        let bad = json!({"type": law.name, "no_such_parameter": 1});
        let schema = json!({"$ref": "#/components/schemas/Law", "components": spec["components"]});
        assert!(!jsonschema::validator_for(&schema).unwrap().is_valid(&bad));
    }
}

#[tokio::test]
async fn every_documented_route_answers() {
    for (method, path, _) in routes() {
        let concrete = path
            .replace("/reproduction/rows/{id}", "/reproduction/rows/table7-gamma-alumina-e-n")
            .replace("{id}", "zeolite_4a")
            .replace("{file}", "app.js");
        let (status, _, body) = if method == "get" {
            get(&concrete).await
        } else {
            let body = if path == "/api/v1/drop/analysis" {
                let frames: Vec<Value> = (0..40)
                    .map(|k| {
                        // a ball falling and rebounding from row 200 (e = 0.7) at 4000 fps
                        let t = k as f64 / 4000.0 - 0.005;
                        let z = if t < 0.0 {
                            -1.5 * t - 4.9 * t * t
                        } else {
                            1.05 * t - 4.9 * t * t
                        };
                        json!({"frame": k, "x_px": 100.0, "y_px": 200.0 - z / 60e-6})
                    })
                    .collect();
                json!({"fps": 4000, "pixel_size_m": 60e-6, "frames": frames})
            } else if path == "/api/v1/drop/sweep" {
                json!({"material": "gamma_alumina", "camera": false, "sweep": {"angles_deg": [0, 30]}})
            } else if path == "/api/v1/dem-export" {
                json!({"material": "gamma_alumina", "code": "lammps", "model": "hooke", "velocities_m_per_s": [2]})
            } else if path.starts_with("/api/v1/drop") {
                json!({"material": "gamma_alumina", "height_m": 0.05})
            } else if path.ends_with("impact") {
                json!({"material": "gamma_alumina"})
            } else if path.ends_with("compression/fit") {
                json!({"diameter_m": 1.6e-3, "family": "power_law_plastic", "rows": [
                    {"amplitude_n": 2, "loading_work_j": 1.5e-5, "elastic_work_j": 5e-6},
                    {"amplitude_n": 5, "loading_work_j": 5e-5, "elastic_work_j": 1.7e-5}]})
            } else if path.ends_with("analysis") {
                let s: Vec<f64> = (0..50).map(|i| i as f64 * 1e-7).collect();
                let f: Vec<f64> = s.iter().map(|x| 1e9 * x * x.sqrt()).collect();
                json!({"diameter_m": 1.8e-3, "poisson_ratio": 0.25, "curve": {"displacement_m": s, "force_n": f}})
            } else if path.ends_with("series") {
                json!({"material": "gamma_alumina", "repeats": 3, "program": {"steps": [{"type": "load", "until": {"force_n": 5}}]}})
            } else if path.ends_with("compression") {
                json!({"material": "gamma_alumina", "program": {"steps": [{"type": "load", "until": {"force_n": 5}}]}})
            } else {
                json!({"scene": "walton_braun", "methods": ["dop853"], "tolerances": [1e-6], "repeats": 1})
            };
            post_json(&concrete, &body.to_string(), "application/json").await
        };
        assert_eq!(
            status,
            StatusCode::OK,
            "{method} {concrete}: {}",
            String::from_utf8_lossy(&body)
        );
    }
    let (s, _, b) = get("/openapi.yaml").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(String::from_utf8(b).unwrap(), include_str!("../openapi.yaml"));
}

#[tokio::test]
async fn read_routes_match_their_schemas() {
    let (s, ct, b) = get("/healthz").await;
    assert_eq!((s, ct.as_str()), (StatusCode::OK, "application/json"));
    assert_schema("Health", &serde_json::from_slice(&b).unwrap());

    let (_, _, b) = get("/api/v1/materials").await;
    let lib: Value = serde_json::from_slice(&b).unwrap();
    assert_schema("MaterialList", &lib);
    // the paper's five granules and zeolite 13X fitted to Table 6 (power-law plastic)
    assert_eq!(lib["materials"].as_array().unwrap().len(), 6);
    let t6 = &lib["materials"][5];
    assert_eq!(t6["id"], "zeolite_13x_table6");
    assert_eq!(t6["default_laws"]["drop"]["type"], "power_law_plastic");
    assert_eq!(t6["default_laws"]["compression"]["type"], "power_law_plastic");
    let gamma = &lib["materials"][0];
    assert_eq!(gamma["id"], "gamma_alumina");
    assert_eq!(gamma["youngs_modulus"]["value"], 14.5e9);
    assert_eq!(gamma["youngs_modulus"]["unit"], "Pa");
    assert_eq!(gamma["default_laws"]["drop"]["type"], "walton_braun");
    assert_eq!(gamma["default_laws"]["drop"]["unloading_stiffness_n_per_m"], 3.368e6);

    let (s, _, b) = get("/api/v1/materials/zeolite_13x").await;
    assert_eq!(s, StatusCode::OK);
    let m: Value = serde_json::from_slice(&b).unwrap();
    assert_schema("Material", &m);
    assert!(
        m["calibrations"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c["parameter"] == "drop_law.unloading_stiffness_n_per_m")
    );

    let (s, ct, b) = get("/api/v1/materials/granite").await;
    let p = assert_problem(s, &ct, &b, StatusCode::NOT_FOUND, None);
    assert!(p["detail"].as_str().unwrap().contains("gamma_alumina"));

    let (_, _, b) = get("/api/v1/models").await;
    let models: Value = serde_json::from_slice(&b).unwrap();
    assert_schema("Models", &models);
    assert_eq!(models["laws"].as_array().unwrap().len(), 10);
    assert_eq!(models["integrators"].as_array().unwrap().len(), 7);
    let verlet = models["integrators"]
        .as_array()
        .unwrap()
        .iter()
        .find(|i| i["method"] == "verlet")
        .unwrap();
    assert_eq!(verlet["stability_bound_imaginary_axis"], 2.0);
}

#[tokio::test]
async fn impact_numbers_against_closed_forms() {
    // The preset's Walton–Braun law: e = √(k_L/k_U) = 0.73490.
    let (s, v) = impact(json!({"material": "gamma_alumina"})).await;
    assert_eq!(s, StatusCode::OK);
    assert_schema("ImpactResponse", &v);
    assert!((v["restitution"].as_f64().unwrap() - (1.819f64 / 3.368).sqrt()).abs() < 1e-7);
    assert_eq!(v["solver"]["outcome"], "ok");
    assert_eq!(v["curve"]["time_s"].as_array().unwrap().len(), 200);
    // Hertz on the rigid wall: e = 1 and the exact contact time.
    let (s, v) = impact(json!({"diameter_m": 1.8e-3, "density_kg_m3": 1040, "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "target": "rigid", "velocity_m_per_s": 2.0, "solver": {"rtol": 1e-10}})).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let m = std::f64::consts::PI / 6.0 * 1.8e-3f64.powi(3) * 1040.0;
    let e_star = 2.0 * 14.5e9 / 0.9375;
    let tc = 3.784_699_280_286_786 * (m * m / (2.0 * 0.9e-3 * e_star * e_star)).powf(0.2);
    assert!((v["restitution"].as_f64().unwrap() - 1.0).abs() < 3e-10);
    assert!((v["contact_time_s"].as_f64().unwrap() / tc - 1.0).abs() < 3e-10);
    assert!((v["model"]["law"]["effective_modulus_paper_pa"].as_f64().unwrap() / e_star - 1.0).abs() < 1e-12);
    // The steel target lowers E* by 6.46 % (docs/PHYSICS.md §0.3).
    let (_, st) = impact(json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "target": "steel"})).await;
    let e_steel = st["model"]["law"]["effective_modulus_paper_pa"].as_f64().unwrap();
    assert!((1.0 - e_steel / e_star - 0.0646).abs() < 5e-4);
    // Oblique and sliding: e_t = 1 − μ(1 + e_n) cot Θ.
    let (s, v) = impact(json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "angle_deg": 80, "tangential": {"friction_coefficient": 0.3}, "solver": {"rtol": 1e-10}})).await;
    assert_eq!(s, StatusCode::OK);
    assert_schema("ImpactResponse", &v);
    let et = 1.0 - 0.3 * 2.0 / 80f64.to_radians().tan();
    assert!((v["tangential"]["tangential_restitution"].as_f64().unwrap() - et).abs() < 1e-6);
    assert!(v["curve"]["tangential_force_n"].is_array());
    // Two granules: effective mass and radius (Eqs. 5, 14).
    let (s, v) = impact(json!({"material": "zeolite_4a", "law": {"type": "hertz"}, "target": {"youngs_modulus_pa": 2.7e9, "poisson_ratio": 0.25, "diameter_m": 2.3e-3, "density_kg_m3": 1140}})).await;
    assert_eq!(s, StatusCode::OK);
    let m1 = std::f64::consts::PI / 6.0 * 2.3e-3f64.powi(3) * 1140.0;
    assert!((v["model"]["effective_mass_kg"].as_f64().unwrap() / (0.5 * m1) - 1.0).abs() < 1e-12);
    assert!((v["model"]["law"]["effective_radius_m"].as_f64().unwrap() / 0.575e-3 - 1.0).abs() < 1e-12);
}

#[tokio::test]
async fn same_request_same_bytes_but_the_wall_time() {
    let body = json!({"material": "zeolite_4a", "law": {"type": "thornton", "yield_pressure_pa": 3e8}, "velocity_m_per_s": 4.0}).to_string();
    let (_, _, a) = post_json("/api/v1/impact", &body, "application/json").await;
    let (_, _, b) = post_json("/api/v1/impact", &body, "application/json").await;
    let mut a: Value = serde_json::from_slice(&a).unwrap();
    let mut b: Value = serde_json::from_slice(&b).unwrap();
    a["solver"]["wall_time_s"] = json!(0);
    b["solver"]["wall_time_s"] = json!(0);
    assert_eq!(a.to_string(), b.to_string());
    let (_, _, c1) = post_json("/api/v1/impact", &body, "text/csv").await;
    let (_, _, c2) = post_json("/api/v1/impact", &body, "text/csv").await;
    assert_eq!(c1, c2);
}

#[tokio::test]
async fn csv_and_svg_by_content_negotiation() {
    let body = json!({"material": "gamma_alumina", "curve_points": 11}).to_string();
    let (s, ct, b) = post_json("/api/v1/impact", &body, "text/csv").await;
    assert_eq!(s, StatusCode::OK);
    assert!(ct.starts_with("text/csv"));
    let text = String::from_utf8(b).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "time_s,overlap_m,force_n");
    assert_eq!(lines.len(), 12);
    let last: Vec<f64> = lines[11].split(',').map(|x| x.parse().unwrap()).collect();
    assert!(last[2].abs() < 1e-9, "the force vanishes at separation");
    for chart in ["force_overlap", "force_time"] {
        let (s, ct, b) = post_json(&format!("/api/v1/impact?chart={chart}"), &body, "image/svg+xml").await;
        assert_eq!((s, ct.as_str()), (StatusCode::OK, "image/svg+xml"));
        assert!(String::from_utf8(b).unwrap().starts_with("<svg"));
    }
    let (s, ct, b) = post_json("/api/v1/impact", &body, "application/xml").await;
    assert_problem(s, &ct, &b, StatusCode::NOT_ACCEPTABLE, None);
}

#[tokio::test]
async fn work_precision_sweep_with_defaults_and_svg() {
    let body = json!({"scene": "walton_braun", "methods": ["dop853", "rk4"], "tolerances": [1e-4, 1e-8], "steps_per_contact": [20, 200], "repeats": 1, "svg": true});
    let (s, _, b) = post_json("/api/v1/work-precision", &body.to_string(), "application/json").await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let v: Value = serde_json::from_slice(&b).unwrap();
    assert_schema("WorkPrecisionResponse", &v);
    assert_eq!(v["points"].as_array().unwrap().len(), 4);
    assert!((v["reference"]["restitution"].as_f64().unwrap() - (1.819f64 / 3.368).sqrt()).abs() < 1e-12);
    let tight = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["rtol"] == 1e-8)
        .unwrap();
    assert!(tight["error"].as_f64().unwrap() < 3e-8);
    assert!(v["svg"].as_str().unwrap().starts_with("<svg"));
    // {"scene": "hertz"} alone works (all methods, default tolerances and steps)
    let (s, ct, b) = post_json(
        "/api/v1/work-precision",
        r#"{"scene": "hertz", "repeats": 1}"#,
        "image/svg+xml",
    )
    .await;
    assert_eq!((s, ct.as_str()), (StatusCode::OK, "image/svg+xml"));
    assert!(b.len() > 10_000);
    let (s, ct, b) = post_json("/api/v1/work-precision", r#"{"scene": "granite"}"#, "application/json").await;
    assert_problem(s, &ct, &b, StatusCode::UNPROCESSABLE_ENTITY, Some("/scene"));
    let (s, ct, b) = post_json("/api/v1/work-precision", r#"{"scene": "hertz", "methods": ["euler"], "steps_per_contact": [100000, 100000, 100000, 100000, 100000, 100000], "repeats": 10}"#, "application/json").await;
    assert_problem(s, &ct, &b, StatusCode::UNPROCESSABLE_ENTITY, Some("/steps_per_contact"));
}

#[tokio::test]
async fn bad_input_gets_a_clear_problem() {
    let cases: Vec<(&str, StatusCode, Option<&str>, &str)> = vec![
        (
            r#"{"material": "gamma_alumina","#,
            StatusCode::BAD_REQUEST,
            Some(""),
            "malformed JSON",
        ),
        (
            r#"{"material": "gamma_alumina", "velocity_m_per_s": "fast"}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/velocity_m_per_s"),
            "wrong type",
        ),
        (
            r#"{"material": "gamma_alumina", "speed": 2}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/speed"),
            "unknown field",
        ),
        (
            r#"{"material": "gamma_alumina", "law": {"type": "hertz", "foo": 1}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/law/foo"),
            "unknown law field",
        ),
        (
            r#"{"material": "granite"}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/material"),
            "unknown preset",
        ),
        (
            r#"{"material": "gamma_alumina", "law": {"type": "jkr"}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/law/type"),
            "unknown law",
        ),
        (
            r#"{"diameter_m": 0.002, "density_kg_m3": 1000, "law": {"type": "elastic_plastic", "youngs_modulus_pa": 1e9, "poisson_ratio": 0.3}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/law/yield_pressure_pa"),
            "missing parameter",
        ),
        (
            r#"{"law": {"type": "hertz"}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/diameter_m"),
            "missing geometry",
        ),
        (
            r#"{"material": "gamma_alumina", "law": {"type": "hertz", "poisson_ratio": 0.7}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/law/poisson_ratio"),
            "out of range",
        ),
        (
            r#"{"material": "gamma_alumina", "velocity_m_per_s": -1}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/velocity_m_per_s"),
            "negative velocity",
        ),
        (
            r#"{"material": "gamma_alumina", "velocity_m_per_s": 1e999}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/velocity_m_per_s"),
            "non-finite",
        ),
        (
            r#"{"material": "gamma_alumina", "angle_deg": 95}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/angle_deg"),
            "angle",
        ),
        (
            r#"{"material": "gamma_alumina", "law": {"type": "walton_braun", "loading_stiffness_n_per_m": 2e6, "unloading_stiffness_n_per_m": 1e6}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/law/unloading_stiffness_n_per_m"),
            "energy-creating law",
        ),
        (
            r#"{"material": "gamma_alumina", "solver": {"method": "rk5"}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/solver/method"),
            "unknown method",
        ),
        (
            r#"{"material": "gamma_alumina", "solver": {"rtol": 1e-20}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/solver/rtol"),
            "rtol",
        ),
        (
            r#"{"material": "gamma_alumina", "curve_points": 1000000}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/curve_points"),
            "too many points",
        ),
        (
            r#"{"material": "gamma_alumina", "solver": {"method": "rk4", "dt_s": 1e-15}}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/solver/dt_s"),
            "too long",
        ),
        (
            r#"{"material": "gamma_alumina", "target": "glass"}"#,
            StatusCode::UNPROCESSABLE_ENTITY,
            Some("/target"),
            "target",
        ),
        (r#"[1, 2]"#, StatusCode::UNPROCESSABLE_ENTITY, None, "not an object"),
    ];
    for (body, status, field, what) in cases {
        let (s, ct, b) = post_json("/api/v1/impact", body, "application/json").await;
        let v = assert_problem(s, &ct, &b, status, field);
        assert!(!v["detail"].as_str().unwrap().is_empty(), "{what}");
    }
    // out-of-range messages name the value and the range
    let (_, _, b) = post_json(
        "/api/v1/impact",
        r#"{"material": "gamma_alumina", "velocity_m_per_s": 500}"#,
        "application/json",
    )
    .await;
    let v: Value = serde_json::from_slice(&b).unwrap();
    let msg = v["errors"][0]["message"].as_str().unwrap();
    assert!(msg.contains("500") && msg.contains("100"), "{msg}");
    // a fixed step beyond the stability bound: the bound and a suggested step
    let (s, ct, b) = post_json(
        "/api/v1/impact",
        r#"{"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "verlet", "dt_s": 3e-6}}"#,
        "application/json",
    )
    .await;
    let v = assert_problem(s, &ct, &b, StatusCode::UNPROCESSABLE_ENTITY, Some("/solver/dt_s"));
    let d = v["detail"].as_str().unwrap();
    assert!(d.contains("stability bound 2 (") && d.contains("suggested dt_s"), "{d}");
    // on_unstable = run reports unstable instead
    let (s, v) = impact(json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "verlet", "dt_s": 3e-6, "on_unstable": "run"}})).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(v["solver"]["outcome"], "unstable");
    // Euler blowing up with a huge step never returns non-finite numbers
    let (s, _, b) = post_json("/api/v1/impact", r#"{"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "euler", "dt_s": 1e-5, "on_unstable": "run"}}"#, "application/json").await;
    assert!(s == StatusCode::OK || s == StatusCode::UNPROCESSABLE_ENTITY);
    assert!(!String::from_utf8_lossy(&b).contains("null"));
    // body over the limit
    let big = format!(r#"{{"material": "gamma_alumina", "pad": "{}"}}"#, "x".repeat(100_000));
    let (s, ct, b) = post_json("/api/v1/impact", &big, "application/json").await;
    assert_problem(s, &ct, &b, StatusCode::PAYLOAD_TOO_LARGE, None);
    // wrong content type
    let (s, ct, b) = send(
        Request::post("/api/v1/impact")
            .header(header::CONTENT_TYPE, "text/plain")
            .body(Body::from("{}"))
            .unwrap(),
    )
    .await;
    assert_problem(s, &ct, &b, StatusCode::UNSUPPORTED_MEDIA_TYPE, None);
    // unknown route, wrong method
    let (s, ct, b) = get("/api/v1/nothing").await;
    assert_problem(s, &ct, &b, StatusCode::NOT_FOUND, None);
    let (s, ct, b) = get("/api/v1/impact").await;
    assert_problem(s, &ct, &b, StatusCode::METHOD_NOT_ALLOWED, None);
}

#[tokio::test]
async fn a_heavy_request_runs_off_the_workers_and_within_its_budget() {
    use granulab::api::app_with;
    use granulab::api::compute::ComputePool;
    use std::time::Duration;
    // About 1.5 million RK4 steps: sent to the blocking pool.
    let heavy = json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "rk4", "dt_s": 3.6e-12}, "curve_points": 0}).to_string();
    let router = app();
    let req = |body: String| {
        Request::post("/api/v1/impact")
            .header(header::CONTENT_TYPE, "application/json")
            .body(Body::from(body))
            .unwrap()
    };
    let slow = tokio::spawn(router.clone().oneshot(req(heavy.clone())));
    tokio::time::sleep(Duration::from_millis(20)).await;
    let quick = router
        .clone()
        .oneshot(Request::get("/healthz").body(Body::empty()).unwrap())
        .await
        .unwrap();
    assert_eq!(quick.status(), StatusCode::OK);
    assert!(
        !slow.is_finished(),
        "healthz answered while the heavy impact was still computing"
    );
    let done = slow.await.unwrap().unwrap();
    assert_eq!(done.status(), StatusCode::OK);
    // With a 20 ms budget the same request is refused with a 503 problem.
    let tight = app_with(ComputePool::new(1, Duration::from_millis(20)));
    let resp = tight.oneshot(req(heavy)).await.unwrap();
    let status = resp.status();
    let ct = resp
        .headers()
        .get(header::CONTENT_TYPE)
        .unwrap()
        .to_str()
        .unwrap()
        .to_string();
    let body = resp.into_body().collect().await.unwrap().to_bytes().to_vec();
    let p = assert_problem(status, &ct, &body, StatusCode::SERVICE_UNAVAILABLE, None);
    assert!(p["detail"].as_str().unwrap().contains("did not finish"));
}

#[tokio::test]
async fn a_preset_fills_every_missing_law_parameter() {
    let (s, v) =
        impact(json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 4.0})).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let p_f = v["model"]["law"]["yield_pressure_pa"].as_f64().unwrap();
    assert!(
        (p_f / (6.0 * 8.5 / (std::f64::consts::PI * 1.8e-3 * 12.5e-6)) - 1.0).abs() < 1e-12,
        "route-B p_F: {p_f}"
    );
    assert!(v["restitution"].as_f64().unwrap() < 1.0 && v["permanent_overlap_m"].as_f64().unwrap() > 0.0);
    let (s, v) = impact(json!({"material": "zeolite_13x", "law": {"type": "walton_braun"}})).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!(
        (v["restitution"].as_f64().unwrap() - 0.644).abs() < 1e-7,
        "calibrated 13X k_U"
    );
    // sodium benzoate has no measured E1: the request must give it, and says so otherwise
    let (s, v) = impact(json!({"material": "sodium_benzoate_coarse", "law": {"type": "thornton"}})).await;
    assert_eq!(
        (s, v["errors"][0]["field"].as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, Some("/law/youngs_modulus_pa"))
    );
    let (s, v) = impact(json!({"material": "sodium_benzoate_coarse", "law": {"type": "thornton", "youngs_modulus_pa": 5e9}, "velocity_m_per_s": 3.0})).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!((v["model"]["law"]["yield_pressure_pa"].as_f64().unwrap() - 1.124e8).abs() < 1e6);
}
