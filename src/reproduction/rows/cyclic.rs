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
        .with_figure("fig27-first-cycles-13x.svg"),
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
        .with_figure("fig21-cycles-13x.svg"),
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
        .with_figure("fig23-plastic-per-cycle.svg"),
    ]
}
