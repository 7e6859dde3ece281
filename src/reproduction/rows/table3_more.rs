//! Table 3's columns predicted from other columns and Table 4: s_F from E1 and F_F (Eq. 10),
//! sodium benzoate's k_pl,g from Table 4's p_F (Eq. 36) and its F_B at Table 4's s_B (Eq. 35).

use super::*;
use serde_json::{Value, json};

/// The first cycle's largest displacement in µm.
fn first_max_displacement_micro(s: f64, _: &Value) -> f64 {
    s * 1e6
}

/// k_g = 2F/s of a plastic granule (Eq. 36: F = πR1p_F s in total displacement, the granule
/// twice the rig's slope), N/mm.
fn granule_stiffness(f: f64, a: &Value) -> f64 {
    let s = a
        .pointer("/cycles/0/max_displacement_m")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    2.0 * f / s / 1e3
}

/// s_F of Table 3 from its E1 and F_F through Hertz (Eq. 10) at d50.
fn yield_displacements() -> Vec<RowSpec> {
    [
        ("gamma_alumina", "γ-Al₂O₃", 14.5e9, 8.5, 12.5, 3.8),
        ("zeolite_4a", "zeolite 4A", 2.7e9, 16.4, 50.0, 5.0),
        ("zeolite_13x", "zeolite 13X", 2.3e9, 1.0, 10.0, 0.9),
    ]
    .iter()
    .map(|(id, name, e1, ff, sf, sf_pm)| {
        let body = json!({"material": id, "law": {"type": "hertz", "youngs_modulus_pa": e1, "poisson_ratio": 0.25}, "breakage": {"enabled": false},
            "program": {"steps": [{"type": "load", "until": {"force_n": ff}}]}});
        row(
            &format!("table3-{id}-s-f"),
            "Table 3",
            "Table 3, Eq. 10",
            &format!("yield displacement s_F of {name}: the rig's Hertz granule (Table 3's E1, ν1 = 0.25, steel plates) at d50 loaded to Table 3's F_F"),
            "µm",
            *sf,
            pm(*sf, *sf_pm),
            PREDICTION,
            "Eq. 10 between the rig's steel plates with Table 3's E1 and ν1 = 0.25 (assumed: the paper gives none), loaded to Table 3's mean F_F at d50: the total displacement there against Table 3's s_F and its ±; with ν1 = 0 γ-Al₂O₃'s three numbers agree to 0.15 % at d50",
            ("POST", "/api/v1/compression", body, "/cycles/0/max_displacement_m"),
            first_max_displacement_micro,
        )
    })
    .collect()
}

/// Sodium benzoate's k_pl,g and F_B from Table 4.
fn sodium_benzoate() -> Vec<RowSpec> {
    let mut out = Vec::new();
    for (id, name, d, p_f, k, k_pm, s_b, f_b, f_b_pm) in [
        (
            "sodium_benzoate_fine",
            "fine",
            0.87e-3,
            114e6,
            288.0,
            61.0,
            43e-6,
            6.2,
            2.1,
        ),
        (
            "sodium_benzoate_coarse",
            "coarse",
            1.39e-3,
            112e6,
            491.0,
            98.0,
            66e-6,
            16.3,
            2.9,
        ),
    ] {
        let plastic = json!({"material": id, "diameter_m": d, "plates": "rigid", "law": {"type": "plastic", "yield_pressure_pa": p_f}, "breakage": {"enabled": false},
            "program": {"steps": [{"type": "load", "until": {"displacement_m": 40e-6}}]}});
        out.push(row(
            &format!("table3-{id}-k-pl"),
            "Table 3",
            "Table 3, Table 4, Eq. 36",
            &format!("plastic stiffness k_n,pl,g of the {name} sodium benzoate fraction from Table 4's p_F = {} MPa", p_f / 1e6),
            "N/mm",
            k,
            pm(k, k_pm),
            PREDICTION,
            "the rig's perfectly plastic granule at the fraction's d50 with Table 4's p_F (not the preset's, which is fitted to this k_pl,g), loaded to 40 µm between rigid plates: twice its slope F/s = πR1p_F (Eq. 36; k_g = 2k_w-g-w) against Table 3's k_pl,g and its ±",
            ("POST", "/api/v1/compression", plastic, "/cycles/0/max_force_n"),
            granule_stiffness,
        ));
        let to_s_b = json!({"material": id, "diameter_m": d, "plates": "rigid", "breakage": {"enabled": false},
            "program": {"steps": [{"type": "load", "until": {"displacement_m": s_b}}]}});
        out.push(row(
            &format!("table3-{id}-breakage-force-at-s-b"),
            "Table 3",
            "Table 3, Table 4, Eq. 35",
            &format!("breakage force F_B of the {name} sodium benzoate fraction: the rig's force at Table 4's s_B = {} µm", s_b * 1e6),
            "N",
            f_b,
            pm(f_b, f_b_pm),
            PREDICTION,
            "Eq. 35, F = πR1p_F s, of the rig's plastic granule (p_F from Table 3's k_pl,g) at the fraction's d50, pressed between rigid plates to Table 4's mean displacement at breakage s_B: the force there against Table 3's F_B and its ±",
            ("POST", "/api/v1/compression", to_s_b, "/cycles/0/max_force_n"),
            same,
        ));
    }
    out
}

/// Table 3's s_F, k_pl,g and sodium benzoate's F_B, predicted.
pub(super) fn table3_more() -> Vec<RowSpec> {
    let mut out = yield_displacements();
    out.extend(sodium_benzoate());
    out
}
