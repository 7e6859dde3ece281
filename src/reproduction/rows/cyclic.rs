//! Figs. 23–28: cyclic hardening.

use super::*;
use serde_json::{Value, json};

/// Fig. 27's cyclic test of zeolite 13X (d = 1.68 mm, 7 N, α = 2) and sodium benzoate's
/// hardening (α = 1.66 at 16 N, d = 1.76 mm, Figs. 23, 24b, 26).
pub(super) fn cyclic_rows() -> Vec<RowSpec> {
    fn cycles(f: f64, n: u32) -> Value {
        json!([{"type": "cycle", "count": n, "steps": [{"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]}])
    }
    /// α = ln(s_pl,1/s_pl,z)/ln z (Eq. 57) of cycle z = 25 from the answer.
    fn alpha_25(v: f64, a: &Value) -> f64 {
        let s1 = a
            .pointer("/cycles/0/plastic_displacement_m")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN);
        (s1 / v).ln() / 25f64.ln()
    }
    let z13 = json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": true}, "program": {"steps": cycles(7.0, 20)}});
    let sb = json!({"material": "sodium_benzoate_coarse", "diameter_m": 1.76e-3, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": true}, "program": {"steps": cycles(16.0, 30)}});
    let z13_plain = json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": false}, "program": {"steps": cycles(7.0, 1)}});
    vec![
        row(
            "fig27-s-pl-1-predicted",
            "Figures",
            "Fig. 27",
            "first-cycle plastic displacement s_pl,1 of zeolite 13X (d = 1.68 mm, 7 N) by the paper's law from Table 3's means",
            "µm",
            22.0,
            printed(22.0, 0),
            PREDICTION,
            "the rig's granule (Hertz to Table 3's mean yield point, Eq. 32 beyond, the preset's unloading) loaded to 7 N and unloaded: its permanent displacement is about twice the 22 µm Fig. 27 fits for its granule; the paper's single granule is stiffer plastically than Table 3's mean 13X (compare Table 5, where the rig's 13X also absorbs 77 % more work than measured)",
            ("POST", "/api/v1/compression", z13_plain, "/cycles/0/plastic_displacement_m"),
            micro,
        )
        .with_figure("fig27-first-cycles-13x.svg"),
        row(
            "fig27-s-pl-1",
            "Figures",
            "Fig. 27",
            "first-cycle plastic displacement s_pl,1 of zeolite 13X (d = 1.68 mm, 7 N)",
            "µm",
            22.0,
            printed(22.0, 0),
            IDENTITY,
            "an input read back: with cyclic hardening on, the rig takes Fig. 27's s_pl,1 = 22 µm as the first cycle's plastic displacement of this test (the paper's diameter and amplitude); row fig27-s-pl-1-predicted shows what the paper's law itself gives",
            (
                "POST",
                "/api/v1/compression",
                z13.clone(),
                "/cycles/0/plastic_displacement_m",
            ),
            micro,
        )
        .with_figure("fig21-cycles-13x.svg"),
        row(
            "fig27-s-pl-5",
            "Figures",
            "Fig. 27, Eq. 57",
            "plastic displacement of cycle 5, s_pl,1/z² = 22 µm/25 (zeolite 13X, α = 2)",
            "µm",
            0.88,
            printed(0.88, 2),
            IDENTITY,
            "true by construction: Eq. 57, s_pl,z = s_pl,1/z^α, with the paper's α = 2 and s_pl,1 = 22 µm given to the rig",
            ("POST", "/api/v1/compression", z13, "/cycles/4/plastic_displacement_m"),
            micro,
        )
        .with_figure("fig24-strains-per-cycle.svg"),
        row(
            "fig26-sodium-benzoate-alpha",
            "Figures",
            "Figs. 23, 24b, 26, Eq. 57",
            "hardening exponent α of sodium benzoate from cycles 1 and 25 (16 N, d = 1.76 mm; saturation after about 25 cycles)",
            "1",
            1.66,
            printed(1.66, 2),
            IDENTITY,
            "true by construction: α = ln(s_pl,1/s_pl,25)/ln 25 read from the rig's cycles returns the paper's α = 1.66 that the preset carries (Eq. 57); the rig predicts no hardening of its own",
            ("POST", "/api/v1/compression", sb, "/cycles/24/plastic_displacement_m"),
            alpha_25,
        )
        .with_figure("fig26-total-plastic.svg"),
    ]
    .into_iter()
    .chain(sodium_benzoate_hardening())
    .collect()
}

/// Sodium benzoate's cyclic hardening as the rig's own laws give it (no α told), and the
/// saturation Eq. 57 gives with the paper's α = 1.66.
fn sodium_benzoate_hardening() -> Vec<RowSpec> {
    fn cycles(n: u32, hardening: bool) -> Value {
        json!({"material": "sodium_benzoate_coarse", "diameter_m": 1.76e-3, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": hardening},
            "program": {"steps": [{"type": "cycle", "count": n, "steps": [{"type": "load", "until": {"force_n": 16.0}}, {"type": "unload", "until": {"force_n": 0}}]}]}})
    }
    /// s_pl,2/s_pl,1 from the answer.
    fn second_over_first(s2: f64, a: &Value) -> f64 {
        s2 / a
            .pointer("/cycles/0/plastic_displacement_m")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN)
    }
    vec![
        row(
            "fig26-sodium-benzoate-second-cycle",
            "Figures",
            "Figs. 23, 24b, 26, Eq. 57",
            "plastic displacement of sodium benzoate's second cycle over its first (16 N, d = 1.76 mm), the rig's plastic law without a hardening input, against Eq. 57's 2^−α with the paper's α = 1.66",
            "1",
            super::super::sig6(2f64.powf(-1.66)),
            super::super::sig6(0.005 * std::f64::consts::LN_2),
            PREDICTION,
            "the rig's perfectly plastic granule reloads elastically along its unloading line up to the previous maximum, so a second cycle to the same 16 N adds no plastic displacement: the paper's laws predict no cyclic hardening at all, where the measured granule still yields 2^−1.66 = 32 % of its first cycle's plastic displacement in the second (the tolerance is α's printed precision, ±0.005 in the exponent); the rig reproduces Eq. 57 only when given α (row fig26-sodium-benzoate-alpha)",
            ("POST", "/api/v1/compression", cycles(2, false), "/cycles/1/plastic_displacement_m"),
            second_over_first,
        )
        .with_figure("fig23-cycles-sodium-benzoate.svg"),
        row(
            "fig28-sodium-benzoate-saturation",
            "Figures",
            "§4.3, Figs. 23, 26, Eq. 57",
            "cycles of sodium benzoate at 16 N until the plastic increment falls below 0.5 % of the first (\"after 25 cycles ... without permanent deformation\")",
            "cycles",
            25.0,
            0.0,
            UNPUBLISHED,
            "the paper does not say when a cycle counts as without permanent deformation: Eq. 57 with the paper's α = 1.66 on the rig's 30 cycles gives 25 for \"below 0.5 % of the first cycle's increment\" (shown; 1 % gives 17), the same threshold that gives zeolite 13X's 15 cycles (row fig28-saturation), so the two statements agree with each other under one unpublished threshold",
            ("POST", "/api/v1/compression", cycles(30, true), "/cycles/0/plastic_displacement_m"),
            super::figures::cycles_to_saturation,
        )
        .with_figure("fig28-saturation.svg"),
    ]
}
