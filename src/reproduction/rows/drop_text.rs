//! The drop rig's statements of §§3.3, 4.5 and 4.6: the heights the text derives from the
//! yield velocities and the drag, Fig. 31 for every granule, Fig. 36's e_t minima and e_n
//! at oblique incidence, and Fig. 37a's rebound angle.

use super::*;
use serde_json::{Value, json};

/// The trajectory's fall: (fallen distance in m, downward speed in m/s) of each sample
/// before the contact.
fn fall(a: &Value) -> Vec<(f64, f64)> {
    let col = |k: &str| -> Vec<f64> {
        a.pointer(&format!("/trajectory/{k}"))
            .and_then(Value::as_array)
            .map(|v| v.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect())
            .unwrap_or_default()
    };
    let (z, vz) = (col("z_m"), col("vz_m_per_s"));
    let z0 = z.first().copied().unwrap_or(f64::NAN);
    z.iter()
        .zip(&vz)
        .map(|(z, v)| (z0 - z, -v))
        .take_while(|(_, u)| *u >= 0.0)
        .collect()
}

/// The fallen distance at which the downward speed first reaches `speed` (linear between
/// samples), m.
fn fallen_at_speed(a: &Value, speed: f64) -> f64 {
    let f = fall(a);
    f.windows(2)
        .find(|w| w[0].1 < speed && w[1].1 >= speed)
        .map_or(f64::NAN, |w| {
            w[0].0 + (speed - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0)
        })
}

fn height_at_1_7(_: f64, a: &Value) -> f64 {
    fallen_at_speed(a, 1.7)
}
fn height_at_3_6(_: f64, a: &Value) -> f64 {
    fallen_at_speed(a, 3.6)
}

/// The fallen distance at which the fall in air is first 5 % slower than √(2gh), m.
fn height_at_drag_deficit(_: f64, a: &Value) -> f64 {
    let g = a
        .pointer("/model/gravity_m_per_s2")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    fall(a)
        .into_iter()
        .find(|(h, u)| *h > 0.0 && *u < 0.95 * (2.0 * g * h).sqrt())
        .map_or(f64::NAN, |p| p.0)
}

/// A drop from `h` with a fine trajectory (the fall read sample by sample).
fn traced(id: &str, h: f64) -> Value {
    json!({"material": id, "height_m": h, "camera": false, "frames": false, "trajectory_points": 10000})
}

/// §§3.3 and 4.5.2: the heights of the text.
pub(super) fn heights() -> Vec<RowSpec> {
    vec![
        row(
            "s452-zeolite-13x-plastic-height",
            "Figures",
            "§4.5.2, Fig. 34",
            "drop height at which zeolite 13X's fall in air reaches the paper's yield velocity 1.7 m/s (the text: \"plastic deformation at drop heights above 0.15 m\")",
            "m",
            0.15,
            printed(0.15, 2),
            PREDICTION,
            "the rig's fall of zeolite 13X (d50 = 1.4 mm) in the paper's air (Eqs. 48–49 with the ½ of the dynamic pressure), read off its trajectory where the speed reaches the paper's v_1,F = 1.7 m/s; a fall without air needs 0.147 m, so the text's 0.15 m is the drag-free height",
            ("POST", "/api/v1/drop", traced("zeolite_13x", 0.5), "/impact_velocity_m_per_s"),
            height_at_1_7,
        )
        .with_figure("fig14-fall-velocity.svg"),
        row(
            "s452-gamma-alumina-elastic-height",
            "Figures",
            "§4.5.2, Fig. 34",
            "drop height at which γ-Al₂O₃'s fall in air reaches the paper's yield velocity 3.6 m/s (the text: elastic \"after the fall from the height below 1.0 m\")",
            "m",
            1.0,
            printed(1.0, 1),
            PREDICTION,
            "the rig's fall of γ-Al₂O₃ (d50 = 1.8 mm) in the paper's air, read off its trajectory where the speed reaches the paper's v_1,F = 3.6 m/s; without air 0.66 m would do: the text's 1.0 m is above both, so falls from about 0.87–1.0 m already exceed the yield velocity the text says they stay below",
            ("POST", "/api/v1/drop", traced("gamma_alumina", 1.5), "/impact_velocity_m_per_s"),
            height_at_3_6,
        )
        .with_figure("fig14-fall-velocity.svg"),
        row(
            "s33-drag-noticeable-height",
            "Figures",
            "§3.3, Fig. 14",
            "drop height above which γ-Al₂O₃'s fall in air is more than 5 % slower than without air (the text: \"a noticeable difference ... at the heights above 0.2 m\")",
            "m",
            0.2,
            printed(0.2, 1),
            UNPUBLISHED,
            "the paper does not say how large a difference it calls noticeable: the rig's fall of γ-Al₂O₃ in the paper's air is 1 % slower than √(2gh) at 0.033 m, 2 % at 0.084 m, 3.9 % at the text's 0.2 m and 5 % at the height shown; any threshold of about 4 % gives the text's 0.2 m",
            ("POST", "/api/v1/drop", traced("gamma_alumina", 1.0), "/impact_velocity_m_per_s"),
            height_at_drag_deficit,
        )
        .with_figure("fig14-fall-velocity.svg"),
    ]
}

/// The impact angle of the e_t minimum in a sweep over angles.
fn angle_of_min_et(_: f64, a: &Value) -> f64 {
    a["points"]
        .as_array()
        .and_then(|pts| {
            pts.iter()
                .filter_map(|p| Some((p["angle_deg"].as_f64()?, p["restitution_tangential"].as_f64()?)))
                .min_by(|x, y| x.1.total_cmp(&y.1))
        })
        .map_or(f64::NAN, |p| p.0)
}

/// e_n at the last velocity of a sweep over the first's.
fn ratio_to_first(v: f64, a: &Value) -> f64 {
    v / a
        .pointer("/points/0/restitution_normal")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN)
}

/// The rebound angle at the sweep's only angle over that angle.
fn rebound_over_impact(r: f64, a: &Value) -> f64 {
    r / a
        .pointer("/points/0/angle_deg")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN)
}

/// Figs. 31, 36 and 37 for the granules beside γ-Al₂O₃ (and 13X in Fig. 31).
pub(super) fn oblique() -> Vec<RowSpec> {
    let mut out: Vec<RowSpec> = [("gamma_alumina", "γ-Al₂O₃"), ("zeolite_4a", "zeolite 4A"), ("sodium_benzoate_coarse", "sodium benzoate")]
        .iter()
        .map(|(id, name)| {
            row(&format!("fig31-constant-e-{id}"), "Figures", "Fig. 31", &format!("e_n at 4.5 m/s over e_n at 0.5 m/s ({name}): constant"), "1", 1.0, 0.01, IDENTITY,
                "true by construction: the drop rig's Walton–Braun contact gives e = √(k_L/k_U) at every velocity, so the ratio is 1 whatever the paper measured; Fig. 31's measured e_n is constant over 0.5–4.5 m/s within its scatter, which this row cannot test",
                ("POST", "/api/v1/drop/sweep", json!({"material": id, "camera": false, "sweep": {"velocities_m_per_s": [0.5, 4.5]}}), "/points/1/restitution_normal"), ratio_to_first)
            .with_figure("fig31-restitution-velocity.svg")
        })
        .collect();
    let angles: Vec<f64> = (1..=14).map(|i| 5.0 * i as f64).collect();
    for (id, name, minimum) in [
        ("zeolite_4a", "zeolite 4A", 30.0),
        ("sodium_benzoate_coarse", "sodium benzoate", 20.0),
    ] {
        out.push(row(&format!("fig36-et-minimum-{id}"), "Figures", "Fig. 36b", &format!("impact angle of the e_t minimum, {name} at 2.3 m/s"), "°", minimum, printed(minimum, -1), CALIBRATION,
            "a calibration round trip: the paper gives no friction coefficient, so each granule's μ is fitted to put its e_t minimum where Fig. 36b has it (30° for zeolite 4A, 20° for sodium benzoate), found again here on a 5° grid",
            ("POST", "/api/v1/drop/sweep", json!({"material": id, "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": angles}}), "/points/0/restitution_normal"), angle_of_min_et)
            .with_figure("fig36-restitution-angle.svg"));
    }
    out.push(row("fig36-gamma-alumina-e-n-at-60", "Figures", "Fig. 36a, Table 7", "mean e_n of 50 drops of γ-Al₂O₃ at 2.3 m/s on a plate inclined 60°, with the tilt of the contact normal fitted to §3.2's valid fraction (every rebound counted)", "1", 0.735, pm(0.735, 0.018), PREDICTION,
        "Fig. 36a shows e_n independent of the impact angle from 0° to 80° (at Table 7's 0.735 ± 0.018); the rig's granule has the same Walton–Braun e along its contact normal at every angle, and the tilt of that normal (fitted to §3.2's 80 % valid drops at normal incidence) mixes the oblique impact's tangential velocity into the velocity normal to the plate symmetrically, so the mean stays unbiased (shown, within Table 7's ±) while the scatter grows: the std of e_n is about 0.125 at 60° against 0.02 at 0°, a spread the paper prints no number for at oblique incidence",
        ("POST", "/api/v1/drop/series", json!({"material": "gamma_alumina", "camera": false, "impact_velocity_m_per_s": 2.3, "target": {"inclination_deg": 60.0}, "max_rebound_angle_deg": 90.0}), "/restitution_normal/mean"), same)
        .with_figure("fig36-restitution-angle.svg"));
    out.push(row("fig37a-zeolite-4a-rebound-angle-30", "Figures", "Fig. 37a, §4.6", "rebound angle over impact angle of zeolite 4A at 30° and 2.3 m/s (one mean granule, no tilt), against the ratio 1 the paper's 4A stays above at every angle", "1", 1.0, printed(30.0, 0), PREDICTION,
        "Fig. 37a and §4.6: zeolite 4A's rebound angle is always higher than the impact angle (its shape and roughness); the rig's mean granule, a sphere with μ fitted to Fig. 36b's e_t minimum and no tilt, rebounds below the impact angle between about 19° and 36° (above it outside that range, as friction and spin make a sphere do), like the paper's γ-Al₂O₃: the shape and roughness that raise 4A's rebound angle in the paper are not in the rig's sphere (the tolerance is the angle's 0.5° in 30°)",
        ("POST", "/api/v1/drop/sweep", json!({"material": "zeolite_4a", "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": [30.0]}}), "/points/0/rebound_angle_deg"), rebound_over_impact)
        .with_figure("fig37-rebound-spin-angle.svg"));
    out
}
