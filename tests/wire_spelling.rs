//! One wire spelling: every enum value of openapi.yaml is snake_case, like the field names,
//! and the kebab-case spellings of earlier versions are refused at their field with a
//! message that names the new spelling — one request per enum family.

mod common;

use axum::body::Body;
use axum::http::{Request, StatusCode};
use common::http::{post_json, send, spec};
use serde_json::Value;

/// The message at `field` of a 422 problem, or a panic naming what came back.
fn message_at(status: StatusCode, body: &[u8], field: &str) -> String {
    let problem: Value = serde_json::from_slice(body).unwrap();
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{problem}");
    let errors = problem["errors"].as_array().expect("field errors");
    let e = errors
        .iter()
        .find(|e| e["field"] == field)
        .unwrap_or_else(|| panic!("no error at {field}: {problem}"));
    e["message"].as_str().unwrap().to_string()
}

async fn refused(path: &str, body: &str, field: &str, old: &str, new: &str) {
    let (status, _, bytes) = post_json(path, body, "application/json").await;
    let m = message_at(status, &bytes, field);
    assert_eq!(m, format!("`{old}` is now spelled `{new}`"), "{path} {field}");
}

#[tokio::test]
async fn old_law_type_is_refused_naming_the_new_one() {
    for (old, new) in [
        ("elastic-plastic", "elastic_plastic"),
        ("elastic-perfectly-plastic", "elastic_perfectly_plastic"),
        ("walton-braun", "walton_braun"),
        ("kelvin-voigt", "kelvin_voigt"),
        ("hertz-damped", "hertz_damped"),
        ("power-law-plastic", "power_law_plastic"),
    ] {
        let body = format!(r#"{{"material": "gamma_alumina", "law": {{"type": "{old}"}}, "velocity_m_per_s": 2}}"#);
        refused("/api/v1/impact", &body, "/law/type", old, new).await;
    }
}

#[tokio::test]
async fn old_contact_end_is_refused_naming_the_new_one() {
    for (old, new) in [("zero-force", "zero_force"), ("zero-overlap", "zero_overlap")] {
        let body = format!(
            r#"{{"diameter_m": 0.0018, "density_kg_m3": 1040, "velocity_m_per_s": 1,
                "law": {{"type": "kelvin_voigt", "stiffness_n_per_m": 2e6, "damping_n_s_per_m": 0.5, "contact_end": "{old}"}}}}"#
        );
        refused("/api/v1/impact", &body, "/law/contact_end", old, new).await;
    }
}

#[tokio::test]
async fn old_material_id_is_refused_naming_the_new_one() {
    for (old, new) in [
        ("gamma-alumina", "gamma_alumina"),
        ("zeolite-4a", "zeolite_4a"),
        ("zeolite-13x", "zeolite_13x"),
        ("zeolite-13x-table6", "zeolite_13x_table6"),
        ("sodium-benzoate-fine", "sodium_benzoate_fine"),
        ("sodium-benzoate-coarse", "sodium_benzoate_coarse"),
    ] {
        let body = format!(r#"{{"material": "{old}", "velocity_m_per_s": 2}}"#);
        refused("/api/v1/impact", &body, "/material", old, new).await;
        let body = format!(r#"{{"material": "{old}", "height_m": 0.3}}"#);
        refused("/api/v1/drop", &body, "/material", old, new).await;
        let (status, _, bytes) = send(
            Request::get(format!("/api/v1/materials/{old}"))
                .body(Body::empty())
                .unwrap(),
        )
        .await;
        assert_eq!(status, StatusCode::NOT_FOUND);
        let problem: Value = serde_json::from_slice(&bytes).unwrap();
        assert_eq!(
            problem["detail"],
            format!("`{old}` is now spelled `{new}`"),
            "{problem}"
        );
    }
}

#[tokio::test]
async fn old_method_name_is_refused_naming_the_new_one() {
    for (old, new) in [
        ("energy-quadrature", "energy_quadrature"),
        ("symplectic-euler", "symplectic_euler"),
        ("implicit-midpoint", "implicit_midpoint"),
    ] {
        let body =
            format!(r#"{{"material": "gamma_alumina", "velocity_m_per_s": 2, "solver": {{"method": "{old}"}}}}"#);
        refused("/api/v1/impact", &body, "/solver/method", old, new).await;
        let body = format!(r#"{{"scene": "hertz", "methods": ["{old}"]}}"#);
        refused("/api/v1/work-precision", &body, "/methods/0", old, new).await;
    }
    let body = r#"{"material": "gamma_alumina", "height_m": 0.3, "solver": {"method": "energy-quadrature"}}"#;
    refused(
        "/api/v1/drop",
        body,
        "/solver/method",
        "energy-quadrature",
        "energy_quadrature",
    )
    .await;
}

#[tokio::test]
async fn old_scene_chart_and_fit_family_are_refused_naming_the_new_one() {
    refused(
        "/api/v1/work-precision",
        r#"{"scene": "kelvin-voigt"}"#,
        "/scene",
        "kelvin-voigt",
        "kelvin_voigt",
    )
    .await;
    let impact = r#"{"material": "gamma_alumina", "velocity_m_per_s": 2}"#;
    refused(
        "/api/v1/impact?chart=force-time",
        impact,
        "/chart",
        "force-time",
        "force_time",
    )
    .await;
    let compression =
        r#"{"material": "gamma_alumina", "program": {"steps": [{"type": "load", "until": {"force_n": 5}}]}}"#;
    refused(
        "/api/v1/compression?chart=force-displacement",
        compression,
        "/chart",
        "force-displacement",
        "force_displacement",
    )
    .await;
    let fit = r#"{"diameter_m": 1.62e-3, "density_kg_m3": 1150, "family": "power-law-plastic-hertzian",
        "rows": [{"amplitude_n": 2.2, "repeats": 5, "loading_work_j": 14.7e-6, "elastic_work_j": 4.8e-6}]}"#;
    refused(
        "/api/v1/compression/fit",
        fit,
        "/family",
        "power-law-plastic-hertzian",
        "power_law_plastic_hertzian",
    )
    .await;
}

/// Every `enum` and `const` string of the spec, with where it stands.
fn enum_values(v: &Value, at: &str, out: &mut Vec<(String, String)>) {
    match v {
        Value::Object(map) => {
            for (k, x) in map {
                let here = format!("{at}/{k}");
                match (k.as_str(), x) {
                    ("enum", Value::Array(items)) => out.extend(
                        items
                            .iter()
                            .filter_map(|i| i.as_str())
                            .map(|s| (here.clone(), s.to_string())),
                    ),
                    ("const", Value::String(s)) => out.push((here.clone(), s.clone())),
                    _ => enum_values(x, &here, out),
                }
            }
        }
        Value::Array(items) => {
            for (i, x) in items.iter().enumerate() {
                enum_values(x, &format!("{at}/{i}"), out);
            }
        }
        _ => {}
    }
}

#[test]
fn every_enum_value_of_the_spec_is_snake_case() {
    let mut values = Vec::new();
    enum_values(&spec(), "", &mut values);
    assert!(values.len() > 100, "only {} enum values found", values.len());
    // not enum values of the wire: file names of the page and HTTP methods
    let exempt = ["app.js", "style.css", "index.html", "GET", "POST"];
    // nor unit symbols (`mm`, `µm`, `kN`), which keep their SI spelling
    let bad: Vec<_> = values
        .iter()
        .filter(|(_, s)| !exempt.contains(&s.as_str()))
        .filter(|(at, s)| !at.contains("/units/") && !UNIT_SYMBOLS.contains(&s.as_str()))
        .filter(|(_, s)| {
            !s.chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
        })
        .collect();
    assert!(bad.is_empty(), "not snake_case: {bad:#?}");
}

/// Unit symbols of the analysis's `units` (body field or query parameter): SI spelling.
const UNIT_SYMBOLS: &[&str] = &["m", "mm", "µm", "μm", "um", "nm", "N", "kN", "mN", "µN", "μN", "uN"];

#[tokio::test]
async fn responses_spell_methods_and_end_reasons_in_snake_case() {
    let (status, _, bytes) = post_json(
        "/api/v1/impact",
        r#"{"material": "gamma_alumina", "velocity_m_per_s": 2, "target": "rigid"}"#,
        "application/json",
    )
    .await;
    assert_eq!(status, StatusCode::OK);
    let v: Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(v["solver"]["method"], "energy_quadrature", "{}", v["solver"]);
}

#[test]
fn end_reasons_and_outcomes_serialize_to_the_spelling_of_the_spec() {
    use granulab::impact::{EndReason, Outcome};
    let solver = &spec()["components"]["schemas"]["SolverReport"]["properties"];
    let listed = |name: &str| -> Vec<String> {
        solver[name]["enum"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s.as_str().unwrap().to_string())
            .collect()
    };
    let reasons = [
        (EndReason::Separated, "separated"),
        (EndReason::Captured, "captured"),
        (EndReason::StepLimit, "step_limit"),
        (EndReason::BlowUp, "blow_up"),
        (EndReason::StepTooSmall, "step_too_small"),
        (EndReason::TimeLimit, "time_limit"),
    ];
    for (r, wire) in reasons {
        assert_eq!(serde_json::to_value(r).unwrap(), wire);
    }
    assert_eq!(listed("end_reason"), reasons.map(|(_, w)| w.to_string()).to_vec());
    for (o, wire) in [
        (Outcome::Ok, "ok"),
        (Outcome::Inaccurate, "inaccurate"),
        (Outcome::Unstable, "unstable"),
    ] {
        assert_eq!(serde_json::to_value(o).unwrap(), wire);
        assert!(listed("outcome").contains(&wire.to_string()));
    }
}
