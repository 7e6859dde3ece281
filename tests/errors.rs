//! Errors written for people (issue "The service never hangs and speaks plainly"):
//! no Rust internals, readable numbers, every problem at once, exact pointers, strict
//! parsing, nothing silently ignored — through the real router.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use granulab::api::app;
use serde_json::{Value, json};
use tower::ServiceExt;

mod common;
use common::http::post_json;

async fn send(path: &str, body: &str, accept: &str) -> (StatusCode, String, String) {
    let (status, ct, bytes) = post_json(path, body, accept).await;
    (status, ct, String::from_utf8(bytes).unwrap())
}

/// A refused request: its status, its fields and its messages, checked for Rust words.
async fn problem(path: &str, body: &str) -> (StatusCode, Vec<(String, String)>, Value) {
    let (status, ct, text) = send(path, body, "application/json").await;
    assert_eq!(
        ct,
        "application/problem+json",
        "{status} {}",
        &text[..text.len().min(300)]
    );
    for word in [
        "LawSpec",
        "TargetSpec",
        "ImpactRequest",
        "untagged",
        "internally tagged",
        "usize",
        "f64",
        "variant",
        "`",
        "struct ",
    ] {
        assert!(!text.contains(word), "{word:?} in {text}");
    }
    let v: Value = serde_json::from_str(&text).unwrap();
    let fields = v["errors"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            (
                e["field"].as_str().unwrap().to_string(),
                e["message"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    (status, fields, v)
}

const IMPACT: &str = "/api/v1/impact";

#[tokio::test]
async fn no_rust_internals_and_exact_pointers() {
    let (s, f, _) = problem(
        IMPACT,
        r#"{"material": "gamma_alumina", "law": {"youngs_modulus_pa": 1e10}}"#,
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(f[0].0, "/law/type");
    assert!(f[0].1.contains("hertz") && f[0].1.contains("required"), "{f:?}");
    let (_, f, _) = problem(
        IMPACT,
        r#"{"material": "gamma_alumina", "target": {"youngs_modulus_pa": 2e11}}"#,
    )
    .await;
    assert_eq!(f[0].0, "/target/poisson_ratio");
    let (_, f, _) = problem(IMPACT, r#"{"material": "gamma_alumina", "curve_points": -1}"#).await;
    assert_eq!(f[0].0, "/curve_points");
    assert!(f[0].1.contains("whole number") && f[0].1.contains("-1"), "{f:?}");
    let (_, f, _) = problem(IMPACT, r#"{"material": "gamma_alumina", "velocity_m_per_s": "fast"}"#).await;
    assert_eq!(
        f[0],
        (
            "/velocity_m_per_s".into(),
            "must be a number, got the string \"fast\"".into()
        )
    );
    let (_, f, _) = problem(
        IMPACT,
        r#"{"material": "gamma_alumina", "law": {"type": "elastic_plastic", "unloading": "springy"}}"#,
    )
    .await;
    assert_eq!(f[0].0, "/law/unloading");
    assert!(f[0].1.contains("hertzian, linear, rigid"));
    let (_, f, _) = problem(IMPACT, r#"{"material": "gamma_alumina", "law": {"type": "kelvin_voigt", "stiffness_n_per_m": 1e6, "damping_n_s_per_m": 1, "contact_end": 3}}"#).await;
    assert_eq!(f[0].0, "/law/contact_end");
    let (_, f, _) = problem(IMPACT, r#"{"material": "gamma_alumina", "colour": "red"}"#).await;
    assert_eq!(f[0].0, "/colour");
    assert!(f[0].1.contains("velocity_m_per_s"), "{f:?}");
    // work-precision: a missing scene, and too many points named at /methods
    let (_, f, _) = problem("/api/v1/work-precision", r#"{"methods": ["rk4"]}"#).await;
    assert_eq!(f[0], ("/scene".into(), "is required".into()));
    let (_, f, _) = problem(
        "/api/v1/work-precision",
        &json!({"scene": "hertz", "tolerances": vec![1e-6; 60], "methods": ["dop853", "dopri5", "rk4", "verlet"]})
            .to_string(),
    )
    .await;
    assert_eq!(f[0].0, "/methods");
}

#[tokio::test]
async fn every_problem_at_once_with_readable_numbers() {
    let (_, f, _) = problem(
        IMPACT,
        r#"{"material": "gamma_alumina", "velocity_m_per_s": 1e308, "law": {"type": "hertz", "youngs_modulus_pa": -5, "poisson_ratio": 0.7}, "solver": {"rtol": 5}}"#,
    )
    .await;
    let fields: Vec<&str> = f.iter().map(|e| e.0.as_str()).collect();
    for want in [
        "/velocity_m_per_s",
        "/law/youngs_modulus_pa",
        "/law/poisson_ratio",
        "/solver/rtol",
    ] {
        assert!(fields.contains(&want), "{want} in {fields:?}");
    }
    let all: String = f.iter().map(|e| e.1.clone()).collect::<Vec<_>>().join(" | ");
    assert!(all.contains("1e308") && !all.contains("00000000000"), "{all}");
    assert!(all.contains("[1e-14, 0.1]"), "{all}");
    assert!(all.contains("[0, 0.5)"), "{all}");
}

#[tokio::test]
async fn strict_parsing() {
    // trailing garbage
    let (s, ct, text) = send(IMPACT, r#"{"material": "gamma_alumina"} xyz"#, "application/json").await;
    assert_eq!(
        (s, ct.as_str()),
        (StatusCode::BAD_REQUEST, "application/problem+json"),
        "{text}"
    );
    assert!(text.contains("more after the JSON object"));
    // a list is not an object
    let (s, f, _) = problem(IMPACT, r#"["gamma_alumina", 2]"#).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(f[0].0, "");
    assert!(f[0].1.contains("must be a JSON object, got a list"));
    // an explicit null is refused (documented: leave the field out)
    let (s, f, _) = problem(
        IMPACT,
        r#"{"material": "gamma_alumina", "angle_deg": null, "law": {"type": "hertz", "poisson_ratio": null}}"#,
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    let fields: Vec<&str> = f.iter().map(|e| e.0.as_str()).collect();
    assert!(
        fields.contains(&"/angle_deg") && fields.contains(&"/law/poisson_ratio"),
        "{fields:?}"
    );
    // Accept: text/* gives the CSV the route offers
    let (s, ct, text) = send(IMPACT, r#"{"material": "gamma_alumina", "curve_points": 3}"#, "text/*").await;
    assert_eq!(s, StatusCode::OK);
    assert!(ct.starts_with("text/csv") && text.starts_with("time_s,overlap_m,force_n"));
    // a repeated query parameter is a problem+json naming it
    let resp = app()
        .oneshot(
            Request::post("/api/v1/impact?chart=force_time&chart=force_overlap")
                .header(header::CONTENT_TYPE, "application/json")
                .header(header::ACCEPT, "image/svg+xml")
                .body(Body::from(r#"{"material": "gamma_alumina"}"#))
                .unwrap(),
        )
        .await
        .unwrap();
    assert_eq!(resp.status(), StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(resp.headers()[header::CONTENT_TYPE], "application/problem+json");
}

#[tokio::test]
async fn nothing_is_silently_ignored() {
    let (s, _, text) = send(
        IMPACT,
        r#"{"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "rk4", "rtol": 1e-6}}"#,
        "application/json",
    )
    .await;
    assert_eq!(s, StatusCode::OK);
    let v: Value = serde_json::from_str(&text).unwrap();
    let w = v["solver"]["warnings"].to_string();
    assert!(w.contains("solver.rtol is not used by rk4"), "{w}");
    let (_, _, text) = send(
        IMPACT,
        r#"{"material": "gamma_alumina", "solver": {"method": "dop853", "dt_s": 1e-8, "events": false}}"#,
        "application/json",
    )
    .await;
    let v: Value = serde_json::from_str(&text).unwrap();
    let w = v["solver"]["warnings"].to_string();
    assert!(
        w.contains("solver.dt_s is not used by dop853") && w.contains("solver.events"),
        "{w}"
    );
    let (_, f, _) = problem(IMPACT, r#"{"material": "gamma_alumina", "target": {"youngs_modulus_pa": 2e11, "poisson_ratio": 0.3, "density_kg_m3": 7800}}"#).await;
    assert_eq!(f[0].0, "/target/diameter_m");
    // the echo says when the target's compliance did not enter
    let (_, _, text) = send(
        IMPACT,
        r#"{"material": "gamma_alumina", "target": "steel"}"#,
        "application/json",
    )
    .await;
    let v: Value = serde_json::from_str(&text).unwrap();
    assert!(
        v["model"]["target_compliance"]
            .as_str()
            .unwrap()
            .contains("did not enter")
    );
}

#[tokio::test]
async fn a_plastic_impact_without_recovery_is_captured() {
    for method in ["auto", "dop853"] {
        let body = json!({"material": "sodium_benzoate_coarse", "law": {"type": "plastic", "unloading": "rigid"}, "solver": {"method": method}}).to_string();
        let (s, _, text) = send(IMPACT, &body, "application/json").await;
        assert_eq!(s, StatusCode::OK, "{text}");
        let v: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(v["restitution"], 0.0);
        assert_eq!(v["solver"]["end_reason"], "captured", "{method}");
        assert!(v["solver"]["warnings"].to_string().contains("no elastic recovery"));
    }
}
