//! Table 5: the works of compression to F_U, both columns (experiment and theory).

use super::*;
use serde_json::{Value, json};

/// W_el-pl = W_L − W_el,el with W_el,el = (2/5)F_F s_F of Table 3 (Eq. 38), in µJ.
fn w_el_pl_gamma(w: f64, _: &Value) -> f64 {
    (w - 0.4 * 8.5 * 12.5e-6) * 1e6
}
fn w_el_pl_4a(w: f64, _: &Value) -> f64 {
    (w - 0.4 * 16.4 * 50e-6) * 1e6
}
fn w_el_pl_13x(w: f64, _: &Value) -> f64 {
    (w - 0.4 * 1.0 * 10e-6) * 1e6
}

/// The theory column's unpublished inputs.
const THEORY_UNPUBLISHED: &str = "the paper's theory column matches its own experiment (γ-Al₂O₃ W_L 358 against 355 µJ, zeolite 13X 117.5 against 117.1, sodium benzoate 200 against 203) but does not follow from Table 3's means by any route to p_F (γ-Al₂O₃ W_el-pl 150–200 µJ, 13X 190–240 µJ; sodium benzoate's 200 µJ needs k_w-g-w = 330.6 N/mm where Table 3 gives 245.5): it was most likely computed for the single granules of Fig. 19 (d = 1.67 / 1.56 / 1.60 mm) with their own yield points, which the paper does not publish. Shown: granulab's granule at d50 with Table 3's means";

/// One row of Table 5.
#[allow(clippy::too_many_arguments)]
fn work_row(
    (id, name, fu): (&str, &str, f64),
    (what, symbol, column): (&str, &str, &str),
    paper: f64,
    decimals: i32,
    kind: (Class, Expect),
    note: &'static str,
    (body, pointer): (Value, &str),
    transform: fn(f64, &Value) -> f64,
) -> RowSpec {
    let col = if column == "Exp." { "exp" } else { "theory" };
    row(
        &format!("table5-{id}-{what}-{col}"),
        "Table 5",
        if column == "Exp." {
            "Table 5 (Exp.)"
        } else {
            "Table 5 (Theor.)"
        },
        &format!("{symbol} of {name} to F_U = {fu} N, the paper's {column} column against the rig at d50"),
        "µJ",
        paper,
        printed(paper, decimals),
        kind,
        note,
        ("POST", "/api/v1/compression", body, pointer),
        transform,
    )
    .with_figure("fig19-loading-unloading.svg")
}

/// Table 5: W_el,el, W_el-pl and W_L of each granule, against both columns.
pub(super) fn table5() -> Vec<RowSpec> {
    let to_fu = |id: &str, fu: f64| {
        json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [
            {"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}})
    };
    let to_ff = |id: &str, ff: f64| json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": ff}}]}});
    const EXP: &str = "the rig's granule at d50 with Table 3's means (route B's p_F = 6F_F/(π d50 s_F), Eqs. 32, 38, 39) against the measured work; the paper prints it without a ±, so the tolerance is half its last digit: a single granule's work differs from the mean granule's by more than that";
    const EL_EL: &str = "W_el,el = (2/5)F_F s_F, the Hertz work to Table 3's mean yield point (Eq. 38; it does not depend on ν1 once F_F and s_F are given): 42.5 / 328 / 4.0 µJ; the paper's theory column needs other granules (Fig. 19's d and their own yield points, not published) or a ν1 that no single value fits for all three";
    const FOUR_A: &str = "the rig's zeolite 4A granule at d50 with route B's p_F = 6F_F/(π d50 s_F): the paper's theory column for 4A is close (within 2–4 %) but not equal; the paper's Fig. 19b granule has d = 2.10 mm, not d50 = 2.3 mm";
    type T = fn(f64, &Value) -> f64;
    let mut out = Vec::new();
    for (id, name, fu, ff, exp, theory, kind_l, el_pl) in [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            20.0,
            8.5,
            [44.0, 311.0, 355.0],
            [48.0, 310.0, 358.0],
            UNPUBLISHED,
            w_el_pl_gamma as T,
        ),
        (
            "zeolite_4a",
            "zeolite 4A",
            20.0,
            16.4,
            [329.0, 162.0, 491.0],
            [345.2, 172.9, 518.1],
            PREDICTION,
            w_el_pl_4a,
        ),
        (
            "zeolite_13x",
            "zeolite 13X",
            7.3,
            1.0,
            [5.2, 111.9, 117.1],
            [4.8, 112.7, 117.5],
            UNPUBLISHED,
            w_el_pl_13x,
        ),
    ] {
        let m = (id, name, fu);
        let dec = |x: f64| if x.fract() == 0.0 { 0 } else { 1 };
        let theory_note = if kind_l == PREDICTION {
            FOUR_A
        } else {
            THEORY_UNPUBLISHED
        };
        for (col, vals) in [("Exp.", exp), ("Theor.", theory)] {
            let (note_l, kind) = if col == "Exp." {
                (EXP, PREDICTION)
            } else {
                (theory_note, kind_l)
            };
            let el_note = if col == "Exp." { EXP } else { EL_EL };
            out.push(work_row(
                m,
                ("w-el-el", "elastic work W_el,el to the yield point", col),
                vals[0],
                dec(vals[0]),
                PREDICTION,
                el_note,
                (to_ff(id, ff), "/cycles/0/loading_work_j"),
                micro,
            ));
            out.push(work_row(
                m,
                ("w-el-pl", "elastic-plastic work W_el-pl from F_F", col),
                vals[1],
                dec(vals[1]),
                kind,
                note_l,
                (to_fu(id, fu), "/cycles/0/loading_work_j"),
                el_pl,
            ));
            out.push(work_row(
                m,
                ("w-l", "loading work W_L", col),
                vals[2],
                dec(vals[2]),
                kind,
                note_l,
                (to_fu(id, fu), "/cycles/0/loading_work_j"),
                micro,
            ));
        }
    }
    let sb = ("sodium_benzoate_coarse", "sodium benzoate", 11.5);
    let body = to_fu(sb.0, 11.5);
    out.push(work_row(sb, ("w-l", "loading (plastic) work W_L = W_pl", "Exp."), 203.0, 0, PREDICTION,
        "W_pl = F_U²/(2k_w-g-w) with k_w-g-w = k_pl,g/2 = 245.5 N/mm of Table 3's coarse fraction (Eq. 40): 269 µJ; the measured 203 µJ needs a 35 % stiffer granule (330.6 N/mm), which Table 3's k_pl,g = 491 ± 98 N/mm allows within its scatter but not at its mean",
        (body.clone(), "/cycles/0/loading_work_j"), micro));
    out.push(work_row(
        sb,
        ("w-l", "loading (plastic) work W_L = W_pl", "Theor."),
        200.0,
        0,
        UNPUBLISHED,
        THEORY_UNPUBLISHED,
        (body, "/cycles/0/loading_work_j"),
        micro,
    ));
    out
}
