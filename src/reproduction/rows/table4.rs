//! Table 4 and Eq. 53: sodium benzoate's contact size, yield pressure and strength.

use super::*;
use serde_json::{Value, json};

/// Eq. 53: the breakage strength of sodium benzoate at s_B (Table 4).
pub(super) fn breakage_strength() -> Vec<RowSpec> {
    fn sigma_fine(f: f64, _: &Value) -> f64 {
        f / (std::f64::consts::PI * 0.435e-3f64.powi(2)) / 1e6
    }
    fn sigma_coarse(f: f64, _: &Value) -> f64 {
        f / (std::f64::consts::PI * 0.695e-3f64.powi(2)) / 1e6
    }
    let body = |id: &str, d: f64, sb: f64| {
        json!({"material": id, "diameter_m": d, "plates": "rigid", "breakage": {"enabled": false},
            "program": {"steps": [{"type": "load", "until": {"displacement_m": sb}}]}})
    };
    vec![
        row(
            "eq53-sodium-benzoate-fine",
            "Table 4",
            "Table 4, Eq. 53",
            "breakage strength σ_max of the fine fraction at s_B = 43 µm",
            "MPa",
            10.5,
            pm(10.5, 1.8),
            PREDICTION,
            "Eq. 53, σ = F(s_B)/(πR1²) = (s_B/R1)p_F, with the rig's force at Table 4's s_B and p_F from Table 3's k_pl,g (105.4 MPa), judged against Table 4's ±; Table 4's own p_F of 114 MPa would give 11.27 MPa",
            (
                "POST",
                "/api/v1/compression",
                body("sodium_benzoate_fine", 0.87e-3, 43e-6),
                "/summary/max_force_n",
            ),
            sigma_fine,
        ),
        row(
            "eq53-sodium-benzoate-coarse",
            "Table 4",
            "Table 4, Eq. 53",
            "breakage strength σ_max of the coarse fraction at s_B = 66 µm",
            "MPa",
            10.7,
            pm(10.7, 1.7),
            PREDICTION,
            "Eq. 53, σ = F(s_B)/(πR1²), with the rig's force at Table 4's s_B and p_F from Table 3's k_pl,g (112.4 MPa), judged against Table 4's ±",
            (
                "POST",
                "/api/v1/compression",
                body("sodium_benzoate_coarse", 1.39e-3, 66e-6),
                "/summary/max_force_n",
            ),
            sigma_coarse,
        ),
    ]
}

/// Eq. 34's contact diameter at s = 40 µm from a preset's diameter: d = 2√(R1 s), in µm.
fn eq34_diameter(d: f64, _: &Value) -> f64 {
    2.0 * (0.5 * d * 40e-6).sqrt() * 1e6
}

/// Half a diameter in µm.
fn radius_micro(d: f64, _: &Value) -> f64 {
    0.5 * d * 1e6
}

/// Table 4: contact diameters of sodium benzoate at 40 µm (Eq. 34's column against the
/// paper's own equation, the experiment's against the rig) and the contact radius at s_B.
pub(super) fn table4() -> Vec<RowSpec> {
    let mut out = Vec::new();
    for (id, name, d, dk34, dk, dk_pm, sb, rk, rk_pm) in [
        (
            "sodium_benzoate_fine",
            "fine",
            0.87e-3,
            264.0,
            245.0,
            14.0,
            43e-6,
            136.0,
            14.0,
        ),
        (
            "sodium_benzoate_coarse",
            "coarse",
            1.39e-3,
            333.0,
            308.0,
            18.0,
            66e-6,
            215.0,
            20.0,
        ),
    ] {
        let at = |s: f64| {
            json!({"material": id, "diameter_m": d, "plates": "rigid", "breakage": {"enabled": false},
                "program": {"steps": [{"type": "load", "until": {"displacement_m": s}}]}})
        };
        out.push(row(
            &format!("table4-{id}-contact-diameter-eq34"),
            "Table 4",
            "Table 4 (column Eq. 34)",
            &format!("contact diameter d_k,pl at s = 40 µm by Eq. 34, d = 2√(R1 s), from the {name} fraction's d50"),
            "µm",
            dk34,
            printed(dk34, 0),
            CHECK,
            "Table 4's Eq. 34 column against Eq. 34 itself with the fraction's d50 (the preset's diameter, read back): the column is the equation's value at the printed precision",
            ("GET", &format!("/api/v1/materials/{id}"), Value::Null, "/diameter/value"),
            eq34_diameter,
        ));
        out.push(row(
            &format!("table4-{id}-contact-diameter"),
            "Table 4",
            "Table 4 (column Experiment), Eq. 33",
            &format!("contact diameter d_k,pl at s = 40 µm, {name} fraction, measured by SEM against the rig's"),
            "µm",
            dk,
            pm(dk, dk_pm),
            PREDICTION,
            "the rig's perfectly plastic granule between rigid plates reports the exact truncation geometry (Eq. 33, r² = 2R s_c − s_c² per contact, 1.2 % / 0.6 % below Eq. 34's r² ≈ R1 s); the SEM-measured flattened area is smaller still (the paper's Fig. 18: the real contact of a rough granule is not the whole circle), beyond Table 4's ±",
            ("POST", "/api/v1/compression", at(40e-6), "/summary/max_contact_diameter_m"),
            micro,
        ));
        out.push(row(
            &format!("table4-{id}-contact-radius-at-s-b"),
            "Table 4",
            "Table 4, Eq. 33",
            &format!("contact radius r_k,pl at s_B = {} µm, {name} fraction", sb * 1e6),
            "µm",
            rk,
            pm(rk, rk_pm),
            PREDICTION,
            "half the rig's contact diameter at Table 4's mean s_B (exact truncation geometry between rigid plates), judged against Table 4's ±",
            ("POST", "/api/v1/compression", at(sb), "/summary/max_contact_diameter_m"),
            radius_micro,
        ));
    }
    out
}

/// Table 4's p_F of sodium benzoate: the preset's, from k_pl,g.
pub(super) fn table4_pressure() -> Vec<RowSpec> {
    fn mega(v: f64, _: &Value) -> f64 {
        v / 1e6
    }
    [
        ("sodium_benzoate_fine", "fine", 0.87e-3, 114.0, INCONSISTENT, "Table 4's p_F = 114 MPa of the fine fraction against the paper's other numbers of that fraction: F_B/(πR1 s_B) of Tables 3 and 4 gives 105.5 MPa, Table 3's k_pl,g/(2πR1) 105.4 MPa (the preset's p_F, shown) and Table 4's own σ_max R1/s_B 106.2 MPa"),
        ("sodium_benzoate_coarse", "coarse", 1.39e-3, 112.0, CHECK, "Table 4's p_F against Table 3's k_pl,g of the same fraction: p_F = k_pl,g/(2πR1) (Eq. 36 in total displacement) = 112.4 MPa, the preset's p_F (shown)"),
    ]
    .iter()
    .map(|(id, name, d, p, expect, note)| {
        let body = json!({"material": id, "diameter_m": d, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": 1.0}}]}});
        row(&format!("table4-{id}-p-f"), "Table 4", "Table 4, Eq. 36", &format!("yield pressure p_F of the {name} fraction"), "MPa", *p, printed(*p, 0), *expect, note,
            ("POST", "/api/v1/compression", body, "/model/law/yield_pressure_pa"), mega)
    })
    .collect()
}
