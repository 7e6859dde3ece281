//! The spec and the server agree on the requests schemathesis found refused while the
//! spec allowed them (service issue, defect 7): each is now refused by the spec's own
//! schema AND by the server with a 422 at the same field, and the whole numbers written
//! as `5.0` that the spec calls integers are served.

mod common;

use axum::http::StatusCode;
use common::http::{error_fields, post_json, spec};
use serde_json::{Value, json};

/// The request schema of a route as the spec states it.
fn spec_allows(path: &str, body: &Value) -> bool {
    let spec = spec();
    let schema = &spec["paths"][path]["post"]["requestBody"]["content"]["application/json"]["schema"];
    let wrapped = json!({"$ref": schema["$ref"], "components": spec["components"]});
    jsonschema::validator_for(&wrapped)
        .expect("schema compiles")
        .is_valid(body)
}

async fn problem(path: &str, body: &Value) -> (StatusCode, Value) {
    let (status, _, bytes) = post_json(path, &body.to_string(), "application/json").await;
    (status, serde_json::from_slice(&bytes).unwrap_or(Value::Null))
}

#[tokio::test]
async fn requests_the_server_refuses_the_spec_refuses_too() {
    let load = json!({"type": "load", "until": {"force_n": 1}});
    let zeros = vec![0.0; 10];
    let cases = [
        ("/api/v1/impact", json!({"material": ""}), "/material"),
        ("/api/v1/drop", json!({"material": ""}), "/material"),
        (
            "/api/v1/compression",
            json!({"material": "gamma_alumina", "program": {"steps": [{"type": "hold"}]}}),
            "/program/steps/0/duration_s",
        ),
        (
            "/api/v1/compression",
            json!({"material": "gamma_alumina", "program": {"steps": [{"type": "hold", "duration_s": 1, "speed_m_per_s": 1e-5}]}}),
            "/program/steps/0/speed_m_per_s",
        ),
        (
            "/api/v1/compression",
            json!({"material": "gamma_alumina", "program": {"steps": [load, {"type": "unload", "until": {"break": true}}]}}),
            "/program/steps/1/until",
        ),
        (
            "/api/v1/compression/analysis",
            json!({"diameter_m": 1.8e-3, "poisson_ratio": 0.25, "csv": "displacement_m,force_n\n0,0\n", "curve": {"displacement_m": zeros, "force_n": zeros}}),
            "/curve",
        ),
        (
            "/api/v1/drop/sweep",
            json!({"material": "gamma_alumina", "sweep": {"angles_deg": [10], "velocities_m_per_s": [1]}}),
            "/sweep",
        ),
        (
            "/api/v1/drop/sweep",
            json!({"material": "gamma_alumina", "sweep": {}}),
            "/sweep",
        ),
        (
            "/api/v1/drop",
            json!({"material": "gamma_alumina", "height_m": 0.1, "impact_velocity_m_per_s": 1}),
            "/impact_velocity_m_per_s",
        ),
        ("/api/v1/impact", json!({"law": {"type": "hertz"}}), "/diameter_m"),
        // schemathesis --checks all, seed 1: a DEM export against a second granule, a key
        // the pretest does not have, a force rate of 0 N/s, a seed beyond 2^64 − 1
        (
            "/api/v1/dem-export",
            json!({"material": "gamma_alumina", "code": "lammps", "model": "hooke", "velocities_m_per_s": [2],
                "target": {"youngs_modulus_pa": 2e11, "poisson_ratio": 0.3, "diameter_m": 1e-3, "density_kg_m3": 2000}}),
            "/target",
        ),
        (
            "/api/v1/compression",
            json!({"material": "gamma_alumina", "program": {"pretest": {"speed_m_per_s": 1e-4, "trigger_force_n": 0.1, "x²": 1},
                "steps": [{"type": "load", "until": {"force_n": 1}}]}}),
            "/program/pretest/x²",
        ),
        (
            "/api/v1/compression",
            json!({"material": "gamma_alumina", "program": {"steps": [{"type": "cycle", "count": 1, "steps": [
                {"type": "load", "control": "position", "force_rate_n_per_s": 0, "until": {"force_n": 1}}]}]}}),
            "/program/steps/0/steps/0/force_rate_n_per_s",
        ),
        (
            "/api/v1/compression/series",
            json!({"material": "gamma_alumina", "seed": 153286534908528128331612160.0,
                "program": {"steps": [{"type": "load", "until": {"force_n": 1}}]}}),
            "/seed",
        ),
        (
            "/api/v1/dem-export",
            json!({"material": "gamma_alumina", "code": "yade", "model": "hertz", "velocities_m_per_s": [2]}),
            "/model",
        ),
    ];
    for (path, body, field) in cases {
        assert!(!spec_allows(path, &body), "the spec allows {path} {body}");
        let (status, p) = problem(path, &body).await;
        assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{path} {body}: {p}");
        assert!(error_fields(&p).contains(&field), "{path} {body}: {p}");
    }
}

#[tokio::test]
async fn a_hold_without_duration_is_one_required_error() {
    let body = json!({"material": "gamma_alumina", "program": {"steps": [{"type": "hold"}]}});
    let (status, p) = problem("/api/v1/compression", &body).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    let errors = p["errors"].as_array().unwrap();
    assert_eq!(errors.len(), 1, "{p}");
    assert_eq!(errors[0]["field"], "/program/steps/0/duration_s");
    let message = errors[0]["message"].as_str().unwrap();
    assert!(
        message.contains("required") && message.contains("(0, 3600] s"),
        "{message}"
    );
    assert!(!message.contains("NaN"), "{message}");
}

#[tokio::test]
async fn whole_numbers_written_with_a_fraction_count() {
    // JSON Schema's integer includes 5.0; the server counts it as 5
    let wp = json!({"scene": "hertz", "methods": ["dop853"], "tolerances": [1e-6], "repeats": 1.0});
    assert!(spec_allows("/api/v1/work-precision", &wp));
    let (status, p) = problem("/api/v1/work-precision", &wp).await;
    assert_eq!(status, StatusCode::OK, "{p}");
    let cycles = json!({"material": "zeolite_13x", "breakage": {"enabled": false}, "machine": {"seed": 3.0},
        "program": {"steps": [{"type": "cycle", "count": 3.0, "steps": [
            {"type": "load", "until": {"force_n": 2}}, {"type": "unload"}]}]}});
    assert!(spec_allows("/api/v1/compression", &cycles));
    let (status, p) = problem("/api/v1/compression", &cycles).await;
    assert_eq!(status, StatusCode::OK, "{p}");
    assert_eq!(p["cycles"].as_array().map(Vec::len), Some(3), "three cycles counted");
    // the cycle's count alone written 3.0 (schemathesis: `count: 88.0` refused when no other
    // field of the body took the whole-number pass)
    let alone = json!({"material": "zeolite_13x", "breakage": {"enabled": false},
        "program": {"steps": [{"type": "cycle", "count": 3.0, "steps": [
            {"type": "load", "until": {"force_n": 2}}, {"type": "unload"}]}]}});
    let (status, p) = problem("/api/v1/compression", &alone).await;
    assert_eq!(status, StatusCode::OK, "{p}");
    assert_eq!(p["cycles"].as_array().map(Vec::len), Some(3), "three cycles counted");
    // a force rate above the schema's maximum is refused under position control too (it
    // was accepted and ignored)
    let rate = json!({"material": "zeolite_13x", "breakage": {"enabled": false},
        "program": {"steps": [{"type": "load", "control": "position", "force_rate_n_per_s": 10001, "until": {"force_n": 2}}]}});
    assert!(!spec_allows("/api/v1/compression", &rate));
    let (status, p) = problem("/api/v1/compression", &rate).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{p}");
    assert_eq!(error_fields(&p), ["/program/steps/0/force_rate_n_per_s"]);
    // a fraction is still refused where a count is wanted
    let (status, p) = problem("/api/v1/work-precision", &json!({"scene": "hertz", "repeats": 1.5})).await;
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(error_fields(&p), ["/repeats"]);
}
