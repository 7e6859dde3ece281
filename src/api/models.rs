//! `GET /api/v1/models`: every contact law (from the core's law table) and every method
//! with parameters, units, ranges, defaults and equation numbers. The page builds its
//! form from this.

use crate::contact::law_table::{LAWS, ParamKind, ParamSpec};
use crate::numerics::ode::{Method, imaginary_axis_bound};
use axum::Json;
use serde_json::{Value, json};

fn p(name: &str, unit: &str, default: Value, description: &str) -> Value {
    json!({"name": name, "unit": unit, "default": default, "description": description})
}

/// One parameter of the table as JSON.
fn param_json(s: &ParamSpec) -> Value {
    let mut v = json!({
        "name": s.name,
        "unit": s.unit,
        "default": s.default,
        "description": s.description,
    });
    match s.kind {
        ParamKind::Number {
            min,
            max,
            min_open,
            max_open,
        } => {
            v["kind"] = json!("number");
            v["minimum"] = json!(min);
            v["maximum"] = json!(max);
            v["minimum_excluded"] = json!(min_open);
            v["maximum_excluded"] = json!(max_open);
        }
        ParamKind::Choice(values) => {
            v["kind"] = json!("choice");
            v["values"] = json!(values);
        }
    }
    v
}

/// The laws of the table as JSON.
pub fn laws_json() -> Value {
    Value::Array(
        LAWS.iter()
            .map(|l| {
                json!({
                    "type": l.name,
                    "title": l.title,
                    "equations": l.equations,
                    "validity": l.validity,
                    "friction_normal_force": l.friction_normal_force,
                    "parameters": l.params.iter().map(param_json).collect::<Vec<_>>(),
                })
            })
            .collect(),
    )
}

/// The catalogue.
pub async fn list() -> Json<Value> {
    let integrators: Vec<Value> = Method::ALL
        .iter()
        .map(|m| {
            json!({
                "method": m.name(),
                "order": m.order(),
                "adaptive": m.is_adaptive(),
                "stability_bound_imaginary_axis": imaginary_axis_bound(*m),
                "parameters": if m.is_adaptive() {
                    vec![p("rtol", "1", json!(crate::impact::spec::defaults::RTOL), "target relative accuracy of e and t_c, in [1e-14, 0.1]")]
                } else {
                    vec![p("dt_s", "s", json!("estimated contact time / 100"), "fixed step"), p("events", "", json!(true), "locate events and restart the step there")]
                },
            })
        })
        .collect();
    Json(json!({
        "laws": laws_json(),
        "methods": [
            {"method": "auto", "default": true, "description": "the cheapest method that meets rtol for the scene: energy_quadrature for normal impacts of rate-independent laws (Hertz, elastic-plastic, plastic, elastic-perfectly-plastic, walton_braun, thornton), dop853 otherwise; solver.method and solver.method_reason say which ran"},
            {"method": "energy_quadrature", "default": false, "description": "exact energy balance of each branch, s_max by Newton, t_c = ∫ds/v by Gauss-Legendre after the substitution s = s_max sin²φ (error below 1e-12); rate-independent normal impacts only, refused with a 422 otherwise"},
        ],
        "integrators": integrators,
        "tangential": {"type": "cundall_strack", "parameters": [
            p("friction_coefficient", "1", Value::Null, "Coulomb μ in [0, 2]"),
            p("stiffness_ratio", "1", json!("2(1−ν1)/(2−ν1), ν1 from the law or the preset"), "k_t/k_n (Mindlin)")]},
        "conventions": "SI units; the paper's E* carries the factor 2 of Eq. (4); forces compressive positive; angles in degrees from the normal; spin positive in the rolling sense of the tangential motion",
    }))
}
