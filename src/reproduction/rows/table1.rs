//! Table 1's closed-form constants (Thornton's 2.08, Johnson's 3.4, Brilliantov's 1.15) and
//! Eq. 31's 7/9, each recovered from granulab's integration or its force law.

use super::*;
use serde_json::{Value, json};

fn num(a: &Value, p: &str) -> f64 {
    a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN)
}

/// Thornton's constant 6√3/5 (printed 2.08) from the engine's e of his law:
/// e² / [(1 − r²/6)·(r/(r + 2√(6/5 − r²/5)))^{1/2}], r = v_y/v, v_y from the echoed law.
fn thornton_constant(e: f64, a: &Value) -> f64 {
    let v_y = crate::closed_form::restitution::thornton_yield_velocity(
        num(a, "/model/law/yield_pressure_pa"),
        num(a, "/model/law/effective_modulus_usual_pa"),
        num(a, "/model/density_kg_m3"),
    );
    let r = v_y / num(a, "/model/velocity_m_per_s");
    e * e / ((1.0 - r * r / 6.0) * (r / (r + 2.0 * (1.2 - r * r / 5.0).sqrt())).sqrt())
}

/// Johnson's prefactor (printed 3.4) from the engine's e of a fully plastic impact:
/// e v^{1/4} / (Y⁵/(E⁴ρ))^{1/8}, Y = p_F/3 (mean pressure 3Y), E the usual modulus E*/2.
fn johnson_constant(e: f64, a: &Value) -> f64 {
    let y = num(a, "/model/law/yield_pressure_pa") / 3.0;
    let e_usual = 0.5 * num(a, "/model/law/effective_modulus_paper_pa");
    let rho = num(a, "/model/density_kg_m3");
    e * num(a, "/model/velocity_m_per_s").powf(0.25) / (y.powi(5) / (e_usual.powi(4) * rho)).powf(0.125)
}

/// Brilliantov's C1 (printed 1.15) from the engine's e at small ε: (1 − e)/ε,
/// ε = (3/2)A(k/m*)^{2/5}v^{1/5}, k = (2/3)E*√R (the second order, C2 ε, is 0.07 % of C1 here).
fn brilliantov_constant(e: f64, a: &Value) -> f64 {
    let k =
        2.0 / 3.0 * num(a, "/model/law/effective_modulus_paper_pa") * num(a, "/model/law/effective_radius_m").sqrt();
    let eps = crate::closed_form::restitution::brilliantov_epsilon(
        num(a, "/model/law/dissipation_time_s"),
        k,
        num(a, "/model/effective_mass_kg"),
        num(a, "/model/velocity_m_per_s"),
    );
    (1.0 - e) / eps
}

/// Eq. 31 from the force law itself: the slope of Eq. 25 just above s_F over the slope of
/// Eq. 6 just below it (one-sided differences over 10⁻⁶ s_F), for the preset's law.
fn slope_ratio_at_yield(_: f64, a: &Value) -> f64 {
    let y = crate::contact::yield_point::YieldPoint::new(
        num(a, "/model/law/effective_modulus_paper_pa"),
        num(a, "/model/law/effective_radius_m"),
        num(a, "/model/law/yield_pressure_pa"),
    );
    let law = y.and_then(|y| {
        crate::contact::elastic_plastic::ElasticPlastic::new(y, crate::contact::unloading::Unloading::Hertzian)
    });
    let Ok(law) = law else { return f64::NAN };
    let (sf, h) = (law.yield_overlap(), 1e-6);
    let f = |s: f64| law.loading_force(s);
    ((f(sf * (1.0 + h)) - f(sf)) / (sf * h)) / ((f(sf) - f(sf * (1.0 - h))) / (sf * h))
}

/// Table 1's constants and Eq. 31.
pub(super) fn table1() -> Vec<RowSpec> {
    let solver = json!({"rtol": 1e-10});
    vec![
        row(
            "table1-thornton-constant",
            "Table 1",
            "Table 1 (Thornton 1997)",
            "the constant under the root of Thornton's e(v) (printed 2.08), from the engine's integrated impact of Thornton's law at 0.3 m/s, 3.4 times its yield velocity",
            "1",
            2.08,
            printed(2.08, 2),
            CHECK,
            "Thornton's elastic-perfectly plastic law (Hertz geometry, Hertzian unloading from the enlarged radius) integrated by the engine at 3.4 times its yield velocity (v_y = 0.088 m/s); dividing e² by the velocity-dependent factors of his closed form leaves 6√3/5 = 2.07846, which the paper prints as 2.08, right at its printed precision",
            (
                "POST",
                "/api/v1/impact",
                json!({"diameter_m": 2e-3, "density_kg_m3": 1000, "law": {"type": "thornton", "youngs_modulus_pa": 1e9, "poisson_ratio": 0.0, "yield_pressure_pa": 2e7}, "target": "rigid", "velocity_m_per_s": 0.3, "solver": solver.clone()}),
                "/restitution",
            ),
            thornton_constant,
        ),
        row(
            "table1-johnson-constant",
            "Table 1",
            "Table 1 (Johnson 1985)",
            "the prefactor of Johnson's fully plastic e = 3.4(Y⁵/(E⁴ρ))^{1/8}v^{−1/4}, from the engine's integrated impact far above the yield velocity",
            "1",
            3.4,
            printed(3.4, 1),
            CHECK,
            "Johnson's fully plastic impact (mean contact pressure 3Y on the truncated contact a² = 2Rδ, Hertzian elastic rebound) is the engine's elastic-perfectly plastic law with the truncation geometry and Hertzian unloading at p_F = 3Y; integrated at 1 m/s, about 4500 times its yield velocity (s_max/R = 0.008), e v^{1/4}/(Y⁵/(E⁴ρ))^{1/8} gives the prefactor √(18π/5)(9/8)^{1/8} = 3.4129 that the paper prints as 3.4 (the table's σ_F² should read σ_F⁵)",
            (
                "POST",
                "/api/v1/impact",
                json!({"diameter_m": 2e-3, "density_kg_m3": 1000, "law": {"type": "elastic_perfectly_plastic", "youngs_modulus_pa": 1e10, "poisson_ratio": 0.0, "yield_pressure_pa": 1e7, "plastic_geometry": "truncation", "unloading": "hertzian"}, "target": "rigid", "velocity_m_per_s": 1.0, "solver": solver.clone()}),
                "/restitution",
            ),
            johnson_constant,
        ),
        row(
            "table1-brilliantov-constant",
            "Table 1",
            "Table 1 (Brilliantov et al. 1996)",
            "the first-order coefficient of Brilliantov's e = 1 − b v^{1/5} (printed 1.15), from the engine's integrated viscoelastic Hertz impact at ε = 10⁻³",
            "1",
            1.15,
            printed(1.15, 2),
            CHECK,
            "the viscoelastic Hertz law F = (2/3)E*√R(s^{3/2} + (3/2)A√s ṡ) integrated by the engine at a small dissipation (ε = (3/2)A(k/m*)^{2/5}v^{1/5} about 10⁻³): (1 − e)/ε gives 1.1527, Schwager and Pöschel's C1 = 1.15345 less its second-order term C2ε (0.07 %); the paper prints C1 as 1.15, right at its printed precision",
            (
                "POST",
                "/api/v1/impact",
                json!({"diameter_m": 2e-3, "density_kg_m3": 1000, "law": {"type": "hertz_damped", "youngs_modulus_pa": 1e9, "poisson_ratio": 0.0, "dissipation_time_s": 4e-9, "contact_end": "zero_overlap"}, "target": "rigid", "velocity_m_per_s": 1.0, "solver": solver}),
                "/restitution",
            ),
            brilliantov_constant,
        ),
        row(
            "eq31-stiffness-ratio",
            "Table 1",
            "Eq. 31",
            "ratio of the elastic-plastic to the elastic stiffness at the yield point (γ-Al₂O₃'s law; the ratio holds for any granule)",
            "1",
            7.0 / 9.0,
            1e-4,
            CHECK,
            "the slopes of the rig's own force law on either side of the yield point, Eq. 25 just above s_F over Hertz (Eq. 6) just below it, by one-sided differences over 10⁻⁶ s_F (the tolerance is that of the differences): the paper's exact 7/9 follows from its Eqs. 25 and 26 (the text cites Eq. 10 where the point-contact Eq. 8 is meant)",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 1.0, "curve_points": 0}),
                "/max_force_n",
            ),
            slope_ratio_at_yield,
        ),
    ]
}
