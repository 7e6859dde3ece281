//! The closed forms and the paper's constants.

use super::*;
use serde_json::{Value, json};

/// Eq. 63 from the law an impact answer echoes: v_F = (πp_F/E*)²√(2p_F/(5ρ1)).
fn yield_velocity(p_f: f64, a: &Value) -> f64 {
    let e_star = a
        .pointer("/model/law/effective_modulus_paper_pa")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    let rho = a
        .pointer("/model/density_kg_m3")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    crate::closed_form::elastic_plastic_impact::yield_velocity(p_f, e_star, rho)
}

/// Eq. 62's constant from a Hertz impact's contact time (γ-Al₂O₃ on a rigid wall, 1 m/s):
/// t_el,crit (Eq. 20) over [m1² E1^{1/2} (1−ν1²)²/(v1 R1⁶ ρ1^{5/2})]^{1/5}.
fn critical_constant(t: f64, _: &Value) -> f64 {
    let (d, rho, e1, nu, v) = (1.8e-3f64, 1040.0f64, 14.5e9f64, 0.25f64, 1.0f64);
    let (r, m) = (0.5 * d, std::f64::consts::PI / 6.0 * d.powi(3) * rho);
    let t_crit = t * (e1 / (4.0 * r * r * rho)).sqrt();
    t_crit / (m * m * e1.sqrt() * (1.0 - nu * nu).powi(2) / (v * r.powi(6) * rho.powf(2.5))).powf(0.2)
}

/// The Hertz impact of a response echoing its law (paper E*, R*), mass and velocity.
fn hertz_of(a: &Value) -> crate::closed_form::hertz_impact::HertzImpact {
    let f = |p: &str| a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN);
    crate::closed_form::hertz_impact::HertzImpact {
        mass: f("/model/effective_mass_kg"),
        velocity: f("/model/velocity_m_per_s"),
        e_star: f("/model/law/effective_modulus_paper_pa"),
        radius: f("/model/law/effective_radius_m"),
    }
}

/// t_el,crit = t_el √(E1/(4R1²ρ1)) of γ-Al₂O₃ (Eq. 20) from its Hertz contact time.
fn t_crit_ratio(t: f64, _: &Value) -> f64 {
    let (d, rho, e1) = (1.8e-3f64, 1040.0f64, 14.5e9f64);
    t * (e1 / (4.0 * (0.5 * d).powi(2) * rho)).sqrt()
}

/// Engine over Eq. 15.
fn over_eq15(s: f64, a: &Value) -> f64 {
    s / hertz_of(a).max_overlap()
}

/// Engine over Eq. 16.
fn over_eq16(f: f64, a: &Value) -> f64 {
    f / hertz_of(a).max_force()
}

/// The yield point of an elastic-perfectly plastic response's law.
fn yield_point_of(a: &Value) -> Option<crate::contact::yield_point::YieldPoint> {
    let f = |p: &str| a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN);
    crate::contact::yield_point::YieldPoint::new(
        f("/model/law/effective_modulus_paper_pa"),
        f("/model/law/effective_radius_m"),
        f("/model/law/yield_pressure_pa"),
    )
    .ok()
}

/// Engine over Eq. 64.
fn over_eq64(f: f64, a: &Value) -> f64 {
    let rho = a
        .pointer("/model/density_kg_m3")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    let v = a
        .pointer("/model/velocity_m_per_s")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    yield_point_of(a).map_or(f64::NAN, |y| {
        f / crate::closed_form::elastic_plastic_impact::max_force(&y, rho, v)
    })
}

/// Eq. 66 as printed, from the engine's e, over the engine's s_max.
fn eq66_printed_over_engine(s: f64, a: &Value) -> f64 {
    let g = |p: &str| a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN);
    crate::closed_form::elastic_plastic_impact::max_overlap_from_restitution_printed(
        g("/model/law/effective_radius_m"),
        g("/model/velocity_m_per_s"),
        g("/model/density_kg_m3"),
        g("/restitution"),
        g("/model/law/yield_pressure_pa"),
    ) / s
}

/// Closed forms and the paper's inconsistencies among them.
pub(super) fn closed_forms() -> Vec<RowSpec> {
    fn constant(t: f64, _: &Value) -> f64 {
        // t_el/(m²/(v R E*²))^{1/5}, γ-Al₂O₃ (d 1.8 mm, ρ 1040, E1 14.5 GPa, ν 0.25) on a rigid wall at 1 m/s
        let (d, rho, e1, nu, v) = (1.8e-3f64, 1040.0, 14.5e9, 0.25f64, 1.0);
        let m = std::f64::consts::PI / 6.0 * d.powi(3) * rho;
        let e_star = 2.0 * e1 / (1.0 - nu * nu);
        t / (m * m / (v * 0.5 * d * e_star * e_star)).powf(0.2)
    }
    let hertz = json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "target": "rigid", "velocity_m_per_s": 1.0});
    let waves = json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "impact_velocity_m_per_s": 0.5, "camera": false});
    let epp = |v: f64| json!({"material": "gamma_alumina", "law": {"type": "elastic_perfectly_plastic", "plastic_geometry": "hertz"}, "velocity_m_per_s": v, "curve_points": 0});
    vec![
        row(
            "eq15-hertz-max-overlap",
            "Closed forms",
            "Eq. 15",
            "maximum overlap of a Hertz impact (γ-Al₂O₃, rigid wall, 1 m/s): integrated over Eq. 15",
            "1",
            1.0,
            1e-6,
            IDENTITY,
            "true by construction (the paper prints the equation, not a number): the engine's integrated maximum overlap over Eq. 15's closed form of the same impact; it checks the engine against the equation",
            ("POST", "/api/v1/impact", hertz.clone(), "/max_overlap_m"),
            over_eq15,
        ),
        row(
            "eq16-hertz-max-force",
            "Closed forms",
            "Eq. 16",
            "maximum force of a Hertz impact (γ-Al₂O₃, rigid wall, 1 m/s): integrated over Eq. 16",
            "1",
            1.0,
            1e-6,
            IDENTITY,
            "true by construction (the paper prints the equation, not a number): the engine's integrated maximum force over Eq. 16's closed form of the same impact",
            ("POST", "/api/v1/impact", hertz.clone(), "/max_force_n"),
            over_eq16,
        ),
        row(
            "eq64-max-force",
            "Closed forms",
            "Eq. 64",
            "maximum force of an elastic-perfectly plastic impact (γ-Al₂O₃, Hertz geometry, steel, 10 m/s): integrated over Eq. 64",
            "1",
            1.0,
            1e-6,
            IDENTITY,
            "true by construction (the paper prints the equation, not a number): the engine's integrated maximum force over Eq. 64, F_max = F_F√((6/5)(v/v_F)² − 1/5), which holds for the plastic slope πR·p_F of the Hertz geometry",
            ("POST", "/api/v1/impact", epp(10.0), "/max_force_n"),
            over_eq64,
        ),
        row(
            "eq66-printed",
            "Closed forms",
            "Eq. 66",
            "s_max from the restitution by Eq. 66 as printed (8ρ1), over the integrated s_max (γ-Al₂O₃, Hertz geometry, 30 m/s, where s_max/R1 = 0.044 is still small; the engine's e = 0.69)",
            "1",
            1.0,
            0.05,
            INCONSISTENT,
            "the printed 8ρ1 belongs to the total-displacement (compression) form of Eq. 32; for the single contact of an impact the energy balance gives 4ρ1, √2 less (granulab's closed form is the single-contact one). Both neglect the elastic recovery, valid as e → 0: at e = 0.69 the printed form gives 0.97 of the integrated s_max and the single-contact one 0.69 — the printed form lands near 1 by two errors cancelling",
            ("POST", "/api/v1/impact", epp(30.0), "/max_overlap_m"),
            eq66_printed_over_engine,
        ),
        row(
            "eq17-constant",
            "Closed forms",
            "Eq. 17",
            "contact-time constant of a Hertz impact",
            "1",
            3.78,
            printed(3.78, 2),
            CHECK,
            "the constant of Eq. 17 from the engine's Hertz contact time: 2·(2/5)B(2/5, 1/2)(15/8)^{2/5} = 3.784699, which the paper prints as 3.78, right at its printed precision (granulab uses the exact constant)",
            ("POST", "/api/v1/impact", hertz, "/contact_time_s"),
            constant,
        ),
        row(
            "eq62-constant",
            "Closed forms",
            "Eqs. 20, 62",
            "constant of the critical time ratio t_el,crit = t_el √(E1/(4R1²ρ1))",
            "1",
            1.43,
            printed(1.43, 2),
            CHECK,
            "the constant of Eq. 62 from the engine's Hertz contact time: (3.784699/2)·4^{−1/5} = 1.43413, which the paper prints as 1.43, right at its printed precision (the text's limit t_crit → 1 is a separate error, row eq62-limit)",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "target": "rigid", "velocity_m_per_s": 1.0}),
                "/contact_time_s",
            ),
            critical_constant,
        ),
        row(
            "eq46-13x-paper-k-u",
            "Closed forms",
            "Eq. 46, §4.5.1",
            "Walton–Braun e of zeolite 13X with the paper's k_U = 636 N/mm and k_L = k_el-pl,g = 256 N/mm",
            "1",
            0.644,
            printed(0.644, 3),
            INCONSISTENT,
            "the paper says it fitted k_U to e_n by Walton–Braun, e = √(k_L/k_U): its k_U = 636 N/mm with k_L = k_el-pl,g = 256 N/mm gives 0.634 (with k_el,g = 294 N/mm 0.680), not its measured 0.644; possibly a misprint of k_U (0.644 needs 617 N/mm)",
            (
                "POST",
                "/api/v1/impact",
                json!({"diameter_m": 1.4e-3, "density_kg_m3": 1150, "law": {"type": "walton_braun", "loading_stiffness_n_per_m": 256e3, "unloading_stiffness_n_per_m": 636e3}, "velocity_m_per_s": 2.0}),
                "/restitution",
            ),
            same,
        ),
        row(
            "eq52-longitudinal",
            "Closed forms",
            "Eq. 52",
            "longitudinal wave speed in the steel plate",
            "m/s",
            5367.0,
            printed(5367.0, 0),
            INCONSISTENT,
            "Eq. 52 with the plate's E = 210 GPa, ν = 0.25 and ρ = 7850 kg/m³ printed beside it gives 5665.85 m/s; the printed 5367 m/s does not follow from it",
            (
                "POST",
                "/api/v1/drop",
                waves.clone(),
                "/target/longitudinal_wave_speed_m_per_s",
            ),
            same,
        ),
        row(
            "eq52-transversal",
            "Closed forms",
            "Eq. 52",
            "transversal wave speed in the steel plate",
            "m/s",
            3626.0,
            printed(3626.0, 0),
            INCONSISTENT,
            "Eq. 52 with the plate's E = 210 GPa, ν = 0.25 and ρ = 7850 kg/m³ gives 3271.18 m/s; the printed 3626 m/s does not follow from it, and the printed pair (3626/5367 = 0.68) contradicts the text's own v_t < 0.64 v_l",
            (
                "POST",
                "/api/v1/drop",
                waves.clone(),
                "/target/transversal_wave_speed_m_per_s",
            ),
            same,
        ),
        row(
            "eq63-gamma-yield-velocity",
            "Closed forms",
            "Eq. 63, Fig. 34",
            "yield velocity of γ-Al₂O₃ on the steel plate",
            "m/s",
            3.6,
            printed(3.6, 1),
            PREDICTION,
            "Eq. 63, v_F = (πp_F/E*)²√(2p_F/(5ρ1)), with the impact law as the drop rig uses it (route B's p_F = 6F_F/(π d50 s_F), E* including the steel plate, ν1 = 0.25); the paper prints the velocity to two digits without saying how it got p_F, and routes A and C give other values (rows eq63-*-route-*)",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 2.0}),
                "/model/law/yield_pressure_pa",
            ),
            yield_velocity,
        ),
        row(
            "eq63-13x-yield-velocity",
            "Closed forms",
            "Eq. 63, Fig. 34",
            "yield velocity of zeolite 13X on the steel plate",
            "m/s",
            1.7,
            printed(1.7, 1),
            PREDICTION,
            "Eq. 63, v_F = (πp_F/E*)²√(2p_F/(5ρ1)), with the impact law as the drop rig uses it (route B's p_F, E* including the steel plate, ν1 = 0.25); the paper prints the velocity without saying how it got p_F, and routes A and C give other values (rows eq63-*-route-*)",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "zeolite_13x", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 1.0}),
                "/model/law/yield_pressure_pa",
            ),
            yield_velocity,
        ),
        row(
            "eq51-thickness",
            "Closed forms",
            "Eq. 51",
            "minimum plate thickness for γ-Al₂O₃ at 0.5 m/s (Hertz contact time)",
            "mm",
            21.0,
            printed(21.0, 0),
            PREDICTION,
            "Eq. 51, δ > v_l t_c/2, with Eq. 52's v_l from the plate's printed E, ν and ρ and the exact Eq. 17 contact time of γ-Al₂O₃ (Table 3's E1, ν1 = 0.25) on the steel wall at 0.5 m/s",
            ("POST", "/api/v1/drop", waves, "/target/minimum_thickness_m"),
            milli,
        ),
        row(
            "eq51-thickness-zeolite-4a",
            "Closed forms",
            "§3.3, Eq. 51",
            "minimum plate thickness for zeolite 4A at 0.5 m/s (Hertz contact time, Eq. 17) against the 30 mm plate the paper used",
            "mm",
            30.0,
            printed(30.0, 0),
            INCONSISTENT,
            "the paper finds 21 mm from Eqs. 51 and 17 \"with the properties of the granules\" and uses a 30 mm plate; the same equations with zeolite 4A's Table 3 E1 = 2.7 GPa and d50 = 2.3 mm (ν1 = 0.25) give about 52 mm at the lowest velocity, 0.5 m/s (a softer granule's contact lasts longer): the plate is not thick enough by the paper's own criterion",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": "zeolite_4a", "law": {"type": "hertz", "youngs_modulus_pa": 2.7e9, "poisson_ratio": 0.25}, "impact_velocity_m_per_s": 0.5, "camera": false}),
                "/target/minimum_thickness_m",
            ),
            milli,
        ),
        row(
            "eq51-thickness-zeolite-13x",
            "Closed forms",
            "§3.3, Eq. 51",
            "minimum plate thickness for zeolite 13X at 0.5 m/s (Hertz contact time, Eq. 17) against the 30 mm plate the paper used",
            "mm",
            30.0,
            printed(30.0, 0),
            INCONSISTENT,
            "the paper uses a 30 mm plate as thick enough by Eq. 51; with zeolite 13X's Table 3 E1 = 2.3 GPa and d50 = 1.4 mm (ν1 = 0.25) Eqs. 51 and 17 give about 34 mm at 0.5 m/s: the plate is not thick enough by the paper's own criterion",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": "zeolite_13x", "law": {"type": "hertz", "youngs_modulus_pa": 2.3e9, "poisson_ratio": 0.25}, "impact_velocity_m_per_s": 0.5, "camera": false}),
                "/target/minimum_thickness_m",
            ),
            milli,
        ),
        row(
            "eq62-limit",
            "Closed forms",
            "§4.5.2, Eq. 62",
            "critical time ratio t_el,crit = t_el √(E1/(4R1²ρ1)) of γ-Al₂O₃ at 100 m/s (Hertz, rigid wall), against the text's limit \"t_crit → 1\" as v → ∞",
            "1",
            1.0,
            printed(1.0, 0),
            INCONSISTENT,
            "Eq. 62 itself gives t_crit ∝ v^{−1/5}, which falls towards 0, not 1, as the velocity grows (shown at 100 m/s from the engine's Hertz contact time); the text's limit contradicts its own equation",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "target": "rigid", "velocity_m_per_s": 100.0}),
                "/contact_time_s",
            ),
            t_crit_ratio,
        ),
    ]
}
