//! Table 6: zeolite 13X at stepped amplitudes.

use super::*;
use serde_json::{Value, json};

/// The figures of Table 6's program: the force–displacement curves (Fig. 29, the works'
/// areas) and e_eq per cycle (Fig. 30).
const FIG_CURVES: &str = "fig29-table6-curves.svg";
const FIG_E: &str = "fig30-table6-restitution.svg";

/// W_L/m1 of Table 6's granule (d = 1.62 mm, ρ1 = 1150 kg/m³) in J/kg.
fn per_mass(v: f64, _: &Value) -> f64 {
    v / (std::f64::consts::PI / 6.0 * 1.62e-3f64.powi(3) * 1150.0)
}

/// Table 6: zeolite 13X at stepped amplitudes, by the paper's laws (preset `zeolite_13x`):
/// the first cycle at each amplitude, W_L/m1, W_el and e_eq.
pub(super) fn table6() -> Vec<RowSpec> {
    const NOTE: &str = "the paper's laws (preset zeolite-13x: Hertz to Table 3's yield point, then Eq. 32 with a constant p_F) at d = 1.62 mm on §4.4's program of 5 cycles at each of 2.2, 5.2, 8.2 and 11.2 N: Table 6 is measured and internally consistent, and the paper's laws miss it: the table's dissipated work grows as 1 : 3.2 : 5.2 : 7.8 with the amplitude, a constant-p_F plastic branch as 1 : 4.6 : 8.3 : 12.0 (the measured granule hardens with the load); no elastic-plastic granule of the paper's law fits all four amplitudes";
    let steps: Vec<Value> = [2.2, 5.2, 8.2, 11.2]
        .iter()
        .map(|f| json!({"type": "cycle", "count": 5, "steps": [{"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]}))
        .collect();
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.62e-3, "breakage": {"enabled": false}, "program": {"steps": steps}});
    let mut out = Vec::new();
    for (cycle, f, w, w_el, e) in [
        (0, 2.2, 5.7, 4.8, 0.57),
        (5, 5.2, 19.3, 17.5, 0.60),
        (10, 8.2, 31.5, 29.0, 0.60),
        (15, 11.2, 48.3, 46.2, 0.61),
    ] {
        let at = |k: &str| {
            (
                "POST",
                "/api/v1/compression",
                body.clone(),
                format!("/cycles/{cycle}/{k}"),
            )
        };
        let q = |what: &str| format!("{what} of the first cycle at {f} N (zeolite 13X, d = 1.62 mm, the paper's laws)");
        let (m, r, b, p) = at("loading_work_j");
        out.push(
            row(
                &format!("table6-w-l-{f}N"),
                "Table 6",
                "Table 6",
                &q("W_L/m1"),
                "J/kg",
                w,
                printed(w, 1),
                PREDICTION,
                NOTE,
                (m, r, b, &p),
                per_mass,
            )
            .with_figure(FIG_CURVES),
        );
        let (m, r, b, p) = at("elastic_work_j");
        out.push(
            row(
                &format!("table6-w-el-{f}N"),
                "Table 6",
                "Table 6",
                &q("W_el"),
                "µJ",
                w_el,
                printed(w_el, 1),
                PREDICTION,
                NOTE,
                (m, r, b, &p),
                micro,
            )
            .with_figure(FIG_E),
        );
        let (m, r, b, p) = at("equivalent_restitution");
        out.push(
            row(
                &format!("table6-e-eq-{f}N"),
                "Table 6",
                "Table 6, Eq. 61",
                &q("e_eq"),
                "1",
                e,
                printed(e, 2),
                PREDICTION,
                NOTE,
                (m, r, b, &p),
                same,
            )
            .with_figure(FIG_E),
        );
    }
    out.extend(table6_checks());
    out
}

/// Table 6 against itself: W_L/m1 from its W_L and the granule's mass, and e_eq = √(W_el/W_L).
fn table6_checks() -> Vec<RowSpec> {
    fn per_mass_of(w_l: f64) -> fn(f64, &Value) -> f64 {
        match w_l {
            x if x < 20.0 => |rho, _| 14.7e-6 / (std::f64::consts::PI / 6.0 * 1.62e-3f64.powi(3) * rho),
            x if x < 60.0 => |rho, _| 49.5e-6 / (std::f64::consts::PI / 6.0 * 1.62e-3f64.powi(3) * rho),
            x if x < 100.0 => |rho, _| 80.7e-6 / (std::f64::consts::PI / 6.0 * 1.62e-3f64.powi(3) * rho),
            _ => |rho, _| 123.7e-6 / (std::f64::consts::PI / 6.0 * 1.62e-3f64.powi(3) * rho),
        }
    }
    fn e_eq_5_2(_: f64, _: &Value) -> f64 {
        (17.5f64 / 49.5).sqrt()
    }
    let get = || ("GET", "/api/v1/materials/zeolite_13x", Value::Null, "/density/value");
    let mut out = Vec::new();
    for (f, w_l, w) in [
        (2.2, 14.7, 5.7),
        (5.2, 49.5, 19.3),
        (8.2, 80.7, 31.5),
        (11.2, 123.7, 48.3),
    ] {
        out.push(row(
            &format!("table6-check-w-l-per-mass-{f}N"),
            "Table 6",
            "Table 6",
            &format!("W_L/m1 at {f} N from Table 6's W_L = {w_l} µJ and the mass of a 1.62 mm granule of Table 2's density (the preset's, read back)"),
            "J/kg",
            w,
            printed(w, 1),
            CHECK,
            "Table 6's two columns W_L and W_L/m1 agree for the granule of Fig. 29 (d1 = 1.62 mm) at Table 2's ρ1 = 1150 kg/m³ (m1 = 2.560 mg)",
            get(),
            per_mass_of(w_l),
        ));
    }
    out.push(row(
        "table6-check-e-eq-5.2N",
        "Table 6",
        "Table 6, Eq. 61",
        "e_eq = √(W_el/W_L) at 5.2 N from Table 6's own works (17.5 and 49.5 µJ)",
        "1",
        0.60,
        printed(0.60, 2),
        INCONSISTENT,
        "arithmetic on the table's own numbers (the request only fetches the granule): √(17.5/49.5) = 0.5946 rounds to 0.59, the table prints 0.60; its other three e_eq (0.571, 0.599, 0.611) round to the printed 0.57, 0.60, 0.61",
        get(),
        e_eq_5_2,
    ));
    out
}

/// Table 6 through the granule fitted to it (preset `zeolite_13x_table6`, power-law
/// plastic; not the paper's law): the first cycle at each amplitude of §4.4's program.
pub(super) fn table6_fitted() -> Vec<RowSpec> {
    const NOTE: &str = "a calibration round trip: the granule (preset zeolite-13x-table6, power-law plastic with Hertzian unloading, not the paper's law) was fitted to these four cycles by POST /api/v1/compression/fit, so it returns them within the fit's residual; its status is judged, by choice, at the fit tolerance issue 21 states before computing (e_eq within ±0.03, W_L/m1 and W_el within 15 %), not at the printed precision; the paper's laws miss Table 6 (rows table6-w-l-*, table6-w-el-*, table6-e-eq-*)";
    // issue 21's fit tolerance, stated before computing: e_eq ±0.03 absolute, the works 15 %
    const WORK_FIT: f64 = 0.15;
    let steps: Vec<Value> = [2.2, 5.2, 8.2, 11.2]
        .iter()
        .map(|f| json!({"type": "cycle", "count": 5, "steps": [{"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]}))
        .collect();
    let body = json!({"material": "zeolite_13x_table6", "breakage": {"enabled": false}, "program": {"steps": steps}});
    let mut out = Vec::new();
    for (cycle, f, w, w_el, e) in [
        (0, 2.2, 5.7, 4.8, 0.57),
        (5, 5.2, 19.3, 17.5, 0.60),
        (10, 8.2, 31.5, 29.0, 0.60),
        (15, 11.2, 48.3, 46.2, 0.61),
    ] {
        let at = |k: &str| {
            (
                "POST",
                "/api/v1/compression",
                body.clone(),
                format!("/cycles/{cycle}/{k}"),
            )
        };
        let q = |what: &str| {
            format!("{what} of the first cycle at {f} N (zeolite 13X, d = 1.62 mm, the granule fitted to Table 6)")
        };
        let (m, r, b, ptr) = at("equivalent_restitution");
        out.push(
            row(
                &format!("table6-fitted-e-eq-{f}N"),
                "Table 6",
                "Table 6, Eq. 61",
                &q("e_eq"),
                "1",
                e,
                super::super::sig6(0.03 / e),
                CALIBRATION,
                NOTE,
                (m, r, b, &ptr),
                same,
            )
            .with_printed_precision(printed(e, 2)),
        );
        let (m, r, b, ptr) = at("loading_work_j");
        out.push(
            row(
                &format!("table6-fitted-w-l-{f}N"),
                "Table 6",
                "Table 6",
                &q("W_L/m1"),
                "J/kg",
                w,
                WORK_FIT,
                CALIBRATION,
                NOTE,
                (m, r, b, &ptr),
                per_mass,
            )
            .with_printed_precision(printed(w, 1)),
        );
        let (m, r, b, ptr) = at("elastic_work_j");
        out.push(
            row(
                &format!("table6-fitted-w-el-{f}N"),
                "Table 6",
                "Table 6",
                &q("W_el"),
                "µJ",
                w_el,
                WORK_FIT,
                CALIBRATION,
                NOTE,
                (m, r, b, &ptr),
                micro,
            )
            .with_printed_precision(printed(w_el, 1)),
        );
    }
    out
}
