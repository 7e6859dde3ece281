//! Table 3: the stiffnesses, κ_A and the breakage force from the compression rig.

use super::*;
use serde_json::{Value, json};

/// Table 3: the elastic stiffness at the yield point from a compression test to F_F.
pub(super) fn table3() -> Vec<RowSpec> {
    fn k_el(v: f64, a: &Value) -> f64 {
        // k_el,g = 3 F_F/s_F (Hertz through the yield point in total displacement, N/mm)
        3.0 * a
            .pointer("/cycles/0/max_force_n")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN)
            / v
            / 1e3
    }
    [("gamma_alumina", "γ-Al₂O₃", 8.5, 2120.0, 330.0), ("zeolite_4a", "zeolite 4A", 16.4, 983.0, 76.0), ("zeolite_13x", "zeolite 13X", 1.0, 294.0, 34.0)]
        .iter()
        .map(|(id, name, ff, k, k_pm)| {
            let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": ff}}]}});
            row(
                &format!("table3-{id}-k-el"),
                "Table 3",
                "Table 3",
                &format!("k_n,el,g of {name} at F_F = {ff} N"),
                "N/mm",
                *k,
                pm(*k, *k_pm),
                PREDICTION,
                "the rig's granule (Table 3's E1, F_F and s_F at d50) loaded to F_F; Hertz through the yield point gives k = 3F_F/s_F in total displacement (Eq. 11), judged against Table 3's ± (the scatter of the granules); the table's means are close to, not exactly, Hertz through the mean yield point (γ-Al₂O₃ −3.8 %)",
                ("POST", "/api/v1/compression", body, "/cycles/0/max_displacement_m"),
                k_el,
            )
        })
        .collect()
}

/// Table 3 near breakage: κ_A (Eq. 23) at s = 0.98 s_B and the granule's elastic-plastic
/// stiffness at F = 0.98 F_B (twice the rig's slope).
pub(super) fn table3_at_breakage() -> Vec<RowSpec> {
    fn kappa(s: f64, a: &Value) -> f64 {
        // Eq. 23 with the total displacements at s = 0.98 s_B (s_B the rig's displacement
        // at F_B): κ_A = 1 − (1/3)(s_F/s)^{1/3}
        let s = 0.98 * s;
        let sf = a
            .pointer("/model/law/yield_overlap_m")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN)
            * 2.0;
        1.0 - (sf / s).cbrt() / 3.0
    }
    fn k_elpl(_: f64, a: &Value) -> f64 {
        // the last two samples of the loading curve: k_g = 2 dF/ds (N/mm)
        let f = a["curve"]["force_n"].as_array().cloned().unwrap_or_default();
        let s = a["curve"]["displacement_m"].as_array().cloned().unwrap_or_default();
        let n = f.len().min(s.len());
        if n < 2 {
            return f64::NAN;
        }
        let g = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
        2.0 * (g(&f[n - 1]) - g(&f[n - 2])) / (g(&s[n - 1]) - g(&s[n - 2])) / 1e3
    }
    let mut out = Vec::new();
    for (id, name, fb, kappa_paper, k_paper, k_pm) in [
        ("gamma_alumina", "γ-Al₂O₃", 39.0, 0.79, 1819.0, 174.0),
        ("zeolite_4a", "zeolite 4A", 26.1, 0.70, 893.0, 49.0),
        ("zeolite_13x", "zeolite 13X", 8.8, 0.81, 256.0, 26.0),
    ] {
        let to_break = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": fb}}]}});
        out.push(row(&format!("table3-{id}-kappa"), "Table 3", "Table 3, Eq. 23", &format!("κ_A of {name} at s = 0.98 s_B (s_B the rig's displacement at F_B = {fb} N)"), "1", kappa_paper, printed(kappa_paper, 2), PREDICTION,
            "Eq. 23, κ_A = 1 − (1/3)(s_F/s)^{1/3}, at 0.98 of the rig's displacement at Table 3's mean F_B, with the preset's s_F (route B: p_F = 6F_F/(π d50 s_F)); the paper prints κ_A to two decimals without a ±, so the tolerance is half its last digit",
            ("POST", "/api/v1/compression", to_break, "/cycles/0/max_displacement_m"), kappa));
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": 0.98 * fb}}]}});
        out.push(row(&format!("table3-{id}-k-el-pl"), "Table 3", "Table 3, Eq. 30", &format!("k_n,el-pl,g of {name} at F = 0.98 F_B"), "N/mm", k_paper, pm(k_paper, k_pm), PREDICTION,
            "twice the rig's slope dF/ds at 0.98 F_B (Eq. 30 in total displacement, k_g = 2 k_w-g-w) with route B's p_F, judged against Table 3's ±; for zeolite 4A Eq. 30 with route B's p_F gives a slope 11 % below the measured one (the measured curve stiffens towards breakage more than Eq. 30's κ_A growth does)",
            ("POST", "/api/v1/compression", body, "/cycles/0/max_force_n"), k_elpl));
    }
    for (id, name, fb, fb_std) in [
        ("gamma_alumina", "γ-Al₂O₃", 39.0, 3.6),
        ("zeolite_4a", "zeolite 4A", 26.1, 4.4),
        ("zeolite_13x", "zeolite 13X", 8.8, 1.1),
        ("sodium_benzoate_coarse", "sodium benzoate (coarse)", 16.3, 2.9),
    ] {
        let body =
            json!({"material": id, "repeats": 50, "program": {"steps": [{"type": "load", "until": {"break": true}}]}});
        out.push(row(&format!("table3-{id}-breakage-force"), "Table 3", "Table 3", &format!("mean breakage force F_B of 50 {name} granules broken on the rig"), "N", fb, (300.0 * fb_std / fb / 50f64.sqrt()).round() / 100.0, CALIBRATION,
            "a calibration round trip: the paper gives no breakage criterion to compute F_B from, so the rig draws each granule's F_B from Table 3's mean and standard deviation; the row checks only that the rig's break detection (a drop of the force from its peak) returns that mean within 3 standard errors of 50 granules (rounded to a percent)",
            ("POST", "/api/v1/compression/series", body, "/statistics/breakage_force_n/mean"), same));
    }
    out
}
