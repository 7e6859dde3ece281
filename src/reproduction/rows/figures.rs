//! The figures' and the text's numbers.

use super::*;
use serde_json::{Value, json};

/// The impact angle of the largest angular velocity in a sweep over angles.
fn angle_of_max_spin(_: f64, a: &Value) -> f64 {
    a["points"]
        .as_array()
        .and_then(|pts| {
            pts.iter()
                .filter_map(|p| Some((p["angle_deg"].as_f64()?, p["angular_velocity_rad_per_s"].as_f64()?)))
                .max_by(|x, y| x.1.total_cmp(&y.1))
        })
        .map_or(f64::NAN, |p| p.0)
}

/// The first cycle whose plastic increment is below 0.5 % of the first cycle's.
pub(super) fn cycles_to_saturation(first: f64, a: &Value) -> f64 {
    a["cycles"]
        .as_array()
        .and_then(|c| {
            c.iter()
                .position(|c| c["plastic_displacement_m"].as_f64().is_some_and(|p| p < 0.005 * first))
        })
        .map_or(f64::NAN, |i| (i + 1) as f64)
}

/// The figures whose numbers can be read.
pub(super) fn figures() -> Vec<RowSpec> {
    fn ratio_to_first(v: f64, a: &Value) -> f64 {
        v / a
            .pointer("/points/0/restitution_normal")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN)
    }
    fn angle_of_min_et(_: f64, a: &Value) -> f64 {
        let pts = a["points"].as_array().cloned().unwrap_or_default();
        pts.iter()
            .filter_map(|p| Some((p["angle_deg"].as_f64()?, p["restitution_tangential"].as_f64()?)))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .map_or(f64::NAN, |p| p.0)
    }
    let angles: Vec<f64> = (1..=14).map(|i| 5.0 * i as f64).collect();
    vec![
        row(
            "fig28-saturation",
            "Figures",
            "Figs. 26–28, Eq. 57",
            "cycles of zeolite 13X at 7 N until the plastic increment falls below 0.5 % of the first (\"saturation after about 15 cycles\")",
            "cycles",
            15.0,
            0.0,
            UNPUBLISHED,
            "the paper does not say when a cycle counts as saturated: with Eq. 57's s_pl,z = s_pl,1/z^α and the paper's α = 2 on the rig's 20 cycles (d = 1.68 mm), \"below 0.5 % of the first cycle's increment\" gives 15 (shown) and \"below 1 %\" gives 11; the number depends on that unpublished threshold",
            (
                "POST",
                "/api/v1/compression",
                json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false}, "program": {"steps": [{"type": "cycle", "count": 20, "steps": [{"type": "load", "until": {"force_n": 7.0}}, {"type": "unload", "until": {"force_n": 0.0}}]}]}}),
                "/cycles/0/plastic_displacement_m",
            ),
            cycles_to_saturation,
        )
        .with_figure("fig22-reload-stiffness-13x.svg"),
        row(
            "fig14-gamma-1.5m",
            "Figures",
            "§3.3, Fig. 14, Eq. 48",
            "impact velocity of γ-Al₂O₃ after a fall of 1.5 m in air (§3.3: drop heights 12 mm to 1.5 m, \"i.e. about 0.5–4.5 m/s\")",
            "m/s",
            4.5,
            printed(4.5, 1),
            PREDICTION,
            "Eq. 48 with the drag of Eq. 49 (with the ½ of ½ρ_f v² that the printed Eq. 48 lacks; as printed it would give 3.63 m/s) and the paper's air (η_f = 1.8·10⁻⁵ kg/(m s), ρ_f = 1.19 kg/m³): 4.38 m/s; the text's round \"about 4.5 m/s\" is 2.7 % above, and a fall without air would reach 5.42 m/s",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": "gamma_alumina", "height_m": 1.5, "camera": false}),
                "/impact_velocity_m_per_s",
            ),
            same,
        )
        .with_figure("fig14-fall-velocity.svg"),
        row(
            "fig14-gamma-12mm",
            "Figures",
            "§3.3, Eq. 48",
            "impact velocity of γ-Al₂O₃ after a fall of 12 mm in air (§3.3: \"about 0.5 m/s\")",
            "m/s",
            0.5,
            printed(0.5, 1),
            PREDICTION,
            "Eq. 48 with the drag of Eq. 49 and the paper's air over a 12 mm fall: drag is negligible there, √(2gh) = 0.485 m/s",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": "gamma_alumina", "height_m": 0.012, "camera": false}),
                "/impact_velocity_m_per_s",
            ),
            same,
        )
        .with_figure("fig14-fall-velocity.svg"),
        row(
            "fig31-constant-e",
            "Figures",
            "Fig. 31",
            "e_n at 4.5 m/s over e_n at 0.5 m/s (zeolite 13X): constant",
            "1",
            1.0,
            0.01,
            IDENTITY,
            "true by construction: the drop rig's Walton–Braun contact gives e = √(k_L/k_U) at every velocity, so the ratio is 1 whatever the paper measured; Fig. 31's measured e_n is constant over 0.5–4.5 m/s within its scatter, which this row cannot test",
            (
                "POST",
                "/api/v1/drop/sweep",
                json!({"material": "zeolite_13x", "camera": false, "sweep": {"velocities_m_per_s": [0.5, 4.5]}}),
                "/points/1/restitution_normal",
            ),
            ratio_to_first,
        )
        .with_figure("fig31-restitution-velocity.svg"),
        row(
            "fig36-et-minimum",
            "Figures",
            "Fig. 36",
            "impact angle of the e_t minimum, γ-Al₂O₃ at 2.3 m/s",
            "°",
            30.0,
            printed(30.0, -1),
            CALIBRATION,
            "a calibration round trip: the paper gives no friction coefficient, so μ is fitted to put the e_t minimum at Fig. 36's 30°, found again here on a 5° grid",
            (
                "POST",
                "/api/v1/drop/sweep",
                json!({"material": "gamma_alumina", "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": angles}}),
                "/points/0/restitution_normal",
            ),
            angle_of_min_et,
        )
        .with_figure("fig36-restitution-angle.svg"),
        row(
            "fig37-spin-maximum",
            "Figures",
            "Fig. 37b",
            "impact angle of the largest angular velocity after the rebound, γ-Al₂O₃ at 2.3 m/s (\"a maximum at about 50°\")",
            "°",
            50.0,
            printed(50.0, -1),
            PREDICTION,
            "the spin peaks where the Cundall–Strack contact passes from rolling to sliding; with μ fitted to put Fig. 36's e_t minimum at 30° that is near 35° on a 5° grid: one μ of this contact cannot place both where the paper's rough granules have them (the paper's \"about 50°\" read as ±5°)",
            (
                "POST",
                "/api/v1/drop/sweep",
                json!({"material": "gamma_alumina", "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": (1..=16).map(|i| 5.0 * i as f64).collect::<Vec<_>>()}}),
                "/points/0/angular_velocity_rad_per_s",
            ),
            angle_of_max_spin,
        )
        .with_figure("fig37-rebound-spin-angle.svg"),
        row(
            "s32-valid-fraction",
            "Figures",
            "§3.2",
            "fraction of valid drops of γ-Al₂O₃ (rebound angle ≤ 8°)",
            "1",
            0.8,
            printed(0.8, 1),
            CALIBRATION,
            "a calibration round trip: the spread of the contact normal's tilt of each granule is fitted to the valid fraction the paper reports (§3.2: about 80 % of γ-Al₂O₃'s drops rebound within 8°)",
            (
                "POST",
                "/api/v1/drop/series",
                json!({"material": "gamma_alumina", "height_m": 0.3, "camera": false}),
                "/valid_fraction",
            ),
            same,
        ),
    ]
    .into_iter()
    .chain(valid_fractions())
    .collect()
}

/// §3.2's valid fractions of the other granules (the tilt spread of each preset is fitted to
/// its own fraction).
fn valid_fractions() -> Vec<RowSpec> {
    [("zeolite_4a", "zeolite 4A", 0.3), ("zeolite_13x", "zeolite 13X", 0.3), ("sodium_benzoate_coarse", "sodium benzoate", 0.2)]
        .iter()
        .map(|(id, name, f)| {
            row(
                &format!("s32-valid-fraction-{id}"),
                "Figures",
                "§3.2",
                &format!("fraction of valid drops of {name} (rebound angle ≤ 8°)"),
                "1",
                *f,
                printed(*f, 1),
                CALIBRATION,
                "a calibration round trip: the spread of the contact normal's tilt of each granule is fitted to the valid fraction the paper reports (§3.2: about 30 % for the zeolites, 20 % for sodium benzoate)",
                ("POST", "/api/v1/drop/series", json!({"material": id, "height_m": 0.3, "camera": false}), "/valid_fraction"),
                same,
            )
        })
        .collect()
}
