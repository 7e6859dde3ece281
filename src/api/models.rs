//! `GET /api/v1/models`: every contact law and integrator with parameters, units,
//! defaults and equation numbers.

use crate::numerics::ode::{Method, imaginary_axis_bound};
use axum::Json;
use serde_json::{Value, json};

fn p(name: &str, unit: &str, default: Value, description: &str) -> Value {
    json!({"name": name, "unit": unit, "default": default, "description": description})
}

/// The catalogue.
pub async fn list() -> Json<Value> {
    let elastic = || {
        vec![
            p(
                "youngs_modulus_pa",
                "Pa",
                json!("preset E1"),
                "granule Young's modulus E1; E* follows Eq. (4) with the target",
            ),
            p(
                "poisson_ratio",
                "1",
                json!("preset ν1 (0.25, assumed)"),
                "granule Poisson ratio ν1",
            ),
        ]
    };
    let with = |mut base: Vec<Value>, extra: Vec<Value>| {
        base.extend(extra);
        base
    };
    let unloading = || {
        vec![
            p(
                "unloading",
                "",
                json!("hertzian"),
                "hertzian (R_p = (2/3)E* a³/F_max), linear (k_U) or rigid",
            ),
            p(
                "unloading_stiffness_n_per_m",
                "N/m",
                Value::Null,
                "k_U of linear unloading, per contact",
            ),
        ]
    };
    let laws = json!([
        {"type": "hertz", "equations": "Eqs. 6, 8, 10-12", "parameters": elastic()},
        {"type": "elastic-plastic", "equations": "Eqs. 22-32 (Antonyuk-Tomas)", "parameters": with(with(elastic(), vec![p("yield_pressure_pa", "Pa", Value::Null, "micro-yield pressure p_F")]), unloading())},
        {"type": "plastic", "equations": "Eqs. 33-36, 40", "parameters": vec![
            p("yield_pressure_pa", "Pa", Value::Null, "plastic yield pressure p_F"),
            p("unloading", "", json!("rigid, or linear when a stiffness is given"), "linear or rigid"),
            p("unloading_stiffness_n_per_m", "N/m", Value::Null, "k_U >= 2πR p_F")]},
        {"type": "elastic-perfectly-plastic", "equations": "Eq. 41 force-continuous, corrected Eq. 42", "parameters": with(with(elastic(), vec![p("yield_pressure_pa", "Pa", Value::Null, "p_F")]), unloading())},
        {"type": "walton-braun", "equations": "Eq. 46", "parameters": vec![
            p("loading_stiffness_n_per_m", "N/m", Value::Null, "k_L"),
            p("unloading_stiffness_n_per_m", "N/m", Value::Null, "constant k_U >= k_L (e = √(k_L/k_U))"),
            p("unloading_slope_per_m", "1/m", Value::Null, "S of k_U = k_L + S F_max (instead of a constant k_U)")]},
        {"type": "thornton", "equations": "Thornton (1997), Table 1", "parameters": with(elastic(), vec![p("yield_pressure_pa", "Pa", Value::Null, "limiting contact pressure p_y")])},
        {"type": "kelvin-voigt", "equations": "Table 1 (Schäfer et al. 1996)", "parameters": vec![
            p("stiffness_n_per_m", "N/m", Value::Null, "k"), p("damping_n_s_per_m", "N s/m", Value::Null, "η"),
            p("contact_end", "", json!("zero-force"), "zero-force (no tension) or zero-overlap")]},
        {"type": "maxwell", "equations": "Table 1 (Stronge)", "parameters": vec![
            p("stiffness_n_per_m", "N/m", Value::Null, "k"), p("damping_n_s_per_m", "N s/m", Value::Null, "η (series dashpot)")]},
        {"type": "hertz-damped", "equations": "Table 1 (Brilliantov et al. 1996)", "parameters": with(elastic(), vec![
            p("dissipation_time_s", "s", Value::Null, "dissipative constant A"),
            p("contact_end", "", json!("zero-force"), "zero-force or zero-overlap")])},
    ]);
    let integrators: Vec<Value> = Method::ALL
        .iter()
        .map(|m| {
            json!({
                "method": m.name(),
                "order": m.order(),
                "adaptive": m.is_adaptive(),
                "stability_bound_imaginary_axis": imaginary_axis_bound(*m),
                "parameters": if m.is_adaptive() {
                    vec![p("rtol", "1", json!(1e-8), "target relative accuracy of e and t_c, in [1e-14, 0.1]")]
                } else {
                    vec![p("dt_s", "s", json!("estimated contact time / 100"), "fixed step"), p("events", "", json!(true), "locate events and restart the step there")]
                },
            })
        })
        .collect();
    Json(json!({
        "laws": laws,
        "integrators": integrators,
        "tangential": {"type": "cundall-strack", "parameters": [
            p("friction_coefficient", "1", Value::Null, "Coulomb μ in [0, 2]"),
            p("stiffness_ratio", "1", json!("2(1−ν)/(2−ν)"), "k_t/k_n (Mindlin)")]},
        "conventions": "SI units; the paper's E* carries the factor 2 of Eq. (4); forces compressive positive",
    }))
}
