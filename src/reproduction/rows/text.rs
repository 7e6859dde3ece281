//! The text against the paper's own tables: the round numbers of §§2.2, 4.1 and 4.5.1
//! computed from the values the tables print (read from the presets, or through the engine).

use super::*;
use serde_json::{Value, json};

fn num(a: &Value, p: &str) -> f64 {
    a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN)
}

/// F_B/F_F of a preset (Table 3's means, read from the material).
fn breakage_over_yield(f_b: f64, a: &Value) -> f64 {
    f_b / num(a, "/yield_force/value")
}

/// Pa → MPa.
fn mega(p: f64, _: &Value) -> f64 {
    p / 1e6
}

/// Route A's p_F (Eq. 26 in compression, p_F = (E*/π)√(s_F/d1)) from Table 3's E1, s_F and
/// d50 with the preset's ν1 (rigid plates, E* = 2E1/(1 − ν1²)), MPa.
fn route_a_pressure(e1: f64, a: &Value) -> f64 {
    let nu = num(a, "/poisson_ratio/value");
    crate::contact::yield_point::YieldPoint::yield_pressure_route_a(
        2.0 * e1 / (1.0 - nu * nu),
        num(a, "/yield_displacement/value"),
        num(a, "/diameter/value"),
    ) / 1e6
}

/// The text's statements that its tables contradict (or bear out at the printed precision).
pub(super) fn text_checks() -> Vec<RowSpec> {
    let gamma = ("GET", "/api/v1/materials/gamma_alumina");
    let mut out = vec![
        row(
            "s41-breakage-three-times-yield",
            "Text",
            "§4.1, Table 3",
            "breakage force over yield force of γ-Al₂O₃ (the text: \"approximately three times higher than the yield force\")",
            "1",
            3.0,
            printed(3.0, 0),
            INCONSISTENT,
            "Table 3's means give F_B/F_F = 39 N/8.5 N = 4.59 for γ-Al₂O₃, not the text's \"approximately three times\" (even the extremes of Table 3's ±, 35.4/10.5 = 3.4, stay above 3)",
            (gamma.0, gamma.1, Value::Null, "/breakage_force/value"),
            breakage_over_yield,
        ),
        row(
            "s22-contact-pressure-route-b",
            "Text",
            "§2.2, Table 3",
            "γ-Al₂O₃'s yield pressure by route B, p_F = 6F_F/(π d50 s_F), against the upper end of the text's \"100–700 MPa\"",
            "MPa",
            700.0,
            printed(700.0, -2),
            CHECK,
            "route B's p_F = 6F_F/(π d50 s_F) from Table 3's F_F = 8.5 N, s_F = 12.5 µm at d50 = 1.8 mm is 721 MPa, just above the text's 700 MPa but within the round number's printed precision (±50 MPa); route A (next row) is not",
            (gamma.0, gamma.1, Value::Null, "/yield_pressure/value"),
            mega,
        ),
        row(
            "s22-contact-pressure-route-a",
            "Text",
            "§2.2, Table 3, Eq. 26",
            "γ-Al₂O₃'s yield pressure by route A, p_F = (E*/π)√(s_F/d50) (E1 = 14.5 GPa, ν1 = 0.25, rigid plates), against the upper end of the text's \"100–700 MPa\"",
            "MPa",
            700.0,
            printed(700.0, -2),
            INCONSISTENT,
            "Eq. 26 with Table 3's E1 = 14.5 GPa and s_F = 12.5 µm at d50 = 1.8 mm gives about 820 MPa (769–845 MPa over ν1 = 0–0.3), above the text's range of 100–700 MPa: the text's range does not contain the pressure its own Table 3 and Eq. 26 give for γ-Al₂O₃",
            (gamma.0, gamma.1, Value::Null, "/youngs_modulus/value"),
            route_a_pressure,
        ),
    ];
    out.extend(loading_stiffness_rows());
    out
}

/// §4.5.1 says k_L = k_n,el,g; with the quoted k_U that misses the measured e_n, while
/// k_L = k_n,el-pl,g returns it (rows table7-*-e-n).
fn loading_stiffness_rows() -> Vec<RowSpec> {
    [
        ("gamma_alumina", "γ-Al₂O₃", 1.8e-3, 1040.0, 2120e3, 3368e3, 0.735, "√(2120/3368) = 0.793 for γ-Al₂O₃, 8 % above the measured e_n = 0.735; with k_L = k_n,el-pl,g = 1819 N/mm the same k_U gives 0.735 (row table7-gamma-alumina-e-n): the quoted k_U was fitted with the elastic-plastic stiffness, not the k_n,el,g the text names"),
        ("zeolite_4a", "zeolite 4A", 2.3e-3, 1140.0, 983e3, 2094e3, 0.653, "√(983/2094) = 0.685 for zeolite 4A, 5 % above the measured e_n = 0.653; with k_L = k_n,el-pl,g = 893 N/mm the same k_U gives 0.653 (row table7-zeolite-4a-e-n): the quoted k_U was fitted with the elastic-plastic stiffness, not the k_n,el,g the text names"),
    ]
    .iter()
    .map(|(id, name, d, rho, k_l, k_u, e, note)| {
        row(
            &format!("s451-{id}-k-l-elastic"),
            "Text",
            "§4.5.1, Eq. 46, Tables 3 and 7",
            &format!("Walton–Braun e of {name} with the text's k_L = k_n,el,g (Table 3) and its quoted k_U, against the measured e_n"),
            "1",
            *e,
            printed(*e, 3),
            INCONSISTENT,
            note,
            (
                "POST",
                "/api/v1/impact",
                json!({"diameter_m": d, "density_kg_m3": rho, "law": {"type": "walton_braun", "loading_stiffness_n_per_m": k_l, "unloading_stiffness_n_per_m": k_u}, "velocity_m_per_s": 2.0}),
                "/restitution",
            ),
            same,
        )
    })
    .collect()
}
