//! Table 7: restitution from the drop rig and from compression.

use super::*;
use serde_json::{Value, json};

/// Table 7: restitution from the drop rig and from compression.
pub(super) fn table7() -> Vec<RowSpec> {
    const FITTED: &str = "a calibration round trip: the paper fitted k_U to this measured e_n (§4.5.1, Walton–Braun e = √(k_L/k_U) with k_L = k_el-pl,g, or k_pl,g for sodium benzoate), and the drop rig uses that k_U, so √(k_L/k_U) returns e_n by construction; it checks the rig's integration, not the model";
    let e_n = [
        ("gamma_alumina", "γ-Al₂O₃", 0.735, 0.018, CALIBRATION, FITTED),
        ("zeolite_4a", "zeolite 4A", 0.653, 0.007, CALIBRATION, FITTED),
        (
            "zeolite_13x",
            "zeolite 13X",
            0.644,
            0.010,
            CALIBRATION,
            "a calibration round trip: the preset's k_U is fitted to this measured e_n (the paper's own k_U = 636 N/mm gives 0.634 with k_el-pl,g, row eq46-13x-paper-k-u), so the rig returns e_n by construction",
        ),
        (
            "sodium_benzoate_coarse",
            "sodium benzoate",
            0.532,
            0.018,
            CALIBRATION,
            FITTED,
        ),
    ];
    let mut out: Vec<RowSpec> = e_n
        .iter()
        .map(|(id, name, e, e_pm, kind, note)| {
            row(
                &format!("table7-{id}-e-n"),
                "Table 7",
                "Table 7, Eq. 46",
                &format!("e_n of {name} (drop rig, 2 m/s)"),
                "1",
                *e,
                pm(*e, *e_pm),
                *kind,
                note,
                (
                    "POST",
                    "/api/v1/drop",
                    json!({"material": id, "impact_velocity_m_per_s": 2.0, "camera": false}),
                    "/restitution/true",
                ),
                same,
            )
            .with_figure("fig31-restitution-velocity.svg")
        })
        .collect();
    fn dissipated(e: f64, _: &Value) -> f64 {
        1.0 - e * e
    }
    for (id, name, frac) in [
        ("gamma_alumina", "γ-Al₂O₃", 0.46),
        ("zeolite_4a", "zeolite 4A", 0.57),
        ("zeolite_13x", "zeolite 13X", 0.59),
        ("sodium_benzoate_coarse", "sodium benzoate", 0.72),
    ] {
        out.push(row(
            &format!("table7-{id}-dissipated-impact"),
            "Table 7",
            "Table 7",
            &format!("dissipated fraction 1 − e_n² of {name} (impact)"),
            "1",
            frac,
            printed(frac, 2),
            CALIBRATION,
            "a calibration round trip: 1 − e_n² of the drop rig's e_n, whose k_U was fitted to Table 7's e_n (rows table7-*-e-n); it checks that the table's fraction is 1 − e_n² of its e_n (0.4598 / 0.5736 / 0.5853 / 0.7170)",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": id, "impact_velocity_m_per_s": 2.0, "camera": false}),
                "/restitution/true",
            ),
            dissipated,
        ));
    }
    for (id, name, fu, frac, kind, note) in [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            20.0,
            0.68,
            CALIBRATION,
            "a calibration round trip: 1 − e_eq² of the compression rig, whose unloading stiffness is calibrated to Table 7's e_eq (the paper gives none for compression)",
        ),
        (
            "zeolite_4a",
            "zeolite 4A",
            20.0,
            0.77,
            INCONSISTENT,
            "Table 7's own e_eq = 0.50 gives 1 − e_eq² = 0.750 (the rig, calibrated to that e_eq, shows it), not the printed 0.77",
        ),
        (
            "zeolite_13x",
            "zeolite 13X",
            7.3,
            0.72,
            INCONSISTENT,
            "Table 7's own e_eq = 0.52 gives 1 − e_eq² = 0.730 (the rig, calibrated to that e_eq, shows it), not the printed 0.72",
        ),
        (
            "sodium_benzoate_coarse",
            "sodium benzoate",
            11.5,
            0.99,
            CALIBRATION,
            "a calibration round trip: 1 − e_eq² of the compression rig, whose unloading stiffness is calibrated to Table 7's e_eq (the paper gives none for compression)",
        ),
    ] {
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [
            {"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}});
        out.push(row(
            &format!("table7-{id}-dissipated-compression"),
            "Table 7",
            "Table 7",
            &format!("dissipated fraction 1 − e_eq² of {name} (compression)"),
            "1",
            frac,
            printed(frac, 2),
            kind,
            note,
            ("POST", "/api/v1/compression", body, "/cycles/0/equivalent_restitution"),
            dissipated,
        ));
    }
    for (id, name, fu, e, e_pm) in [
        ("gamma_alumina", "γ-Al₂O₃", 20.0, 0.57, 0.02),
        ("zeolite_4a", "zeolite 4A", 20.0, 0.50, 0.03),
        ("zeolite_13x", "zeolite 13X", 7.3, 0.52, 0.06),
        ("sodium_benzoate_coarse", "sodium benzoate", 11.5, 0.11, 0.03),
    ] {
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [
            {"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}});
        out.push(row(&format!("table7-{id}-e-eq"), "Table 7", "Table 7, Eq. 61", &format!("e_eq of {name} to F_U = {fu} N (compression rig)"), "1", e, pm(e, e_pm), CALIBRATION,
            "a calibration round trip: the paper gives no unloading stiffness of compression, so the preset's is calibrated to this e_eq and the rig returns it",
            ("POST", "/api/v1/compression", body, "/cycles/0/equivalent_restitution"), same));
    }
    out.push(row(
        "s453-less-dissipated-13x",
        "Table 7",
        "§4.5.3 against Table 7",
        "how much less of its energy zeolite 13X loses by impact than by compression, from Table 7's fractions (0.72 − 0.59), against the text's range \"15–27 %\" (its lower end)",
        "%",
        15.0,
        printed(15.0, 0),
        INCONSISTENT,
        "arithmetic on Table 7's own fractions (the request only fetches the granule): γ-Al₂O₃ 0.68 − 0.46 = 22, zeolite 4A 20, sodium benzoate 27, but zeolite 13X 0.72 − 0.59 = 13 percentage points, below the text's \"15–27 %\"",
        ("GET", "/api/v1/materials/zeolite_13x", Value::Null, "/density/value"),
        |_, _| 100.0 * (0.72 - 0.59),
    ));
    out
}
