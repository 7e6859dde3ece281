//! Coulomb's law on every normal law: the tangential impulse of an oblique impact never
//! exceeds μ times the normal impulse, and gross sliding gives Maw–Barber–Fawcett's
//! e_t = 1 − μ(1 + e_n)cot Θ (a rigid-body impulse balance, independent of the code:
//! in slip |ΔJ_t| = μ ΔJ_n, and the contact point never stops when its initial speed
//! exceeds the (7/2)μ(1 + e_n)v_n that sliding removes from it for a solid sphere).

use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz_damped::HertzDamped;
use granulab::contact::kelvin_voigt::KelvinVoigt;
use granulab::contact::tangential::CundallStrack;
use granulab::contact::{AnyLaw, ContactEnd, NormalLaw};
use granulab::impact::{EndReason, ImpactResult, ImpactScene, SolverOptions, simulate};
use granulab::numerics::ode::Method;
use proptest::prelude::*;
use serde_json::{Value, json};

mod common;
use common::http::post_json;
use common::{E_STAR, R, all_laws};

/// The granule of the laws of `common`: d = 1.8 mm, ρ = 1040 kg/m³.
fn mass() -> f64 {
    sphere_mass(2.0 * R, 1040.0)
}

/// The issue's scene through HTTP: a 5 mm granule, ρ = 2700 kg/m³, rigid wall, 3.9 m/s
/// at 40°, μ = 0.092, κ = 0.285.
async fn issue_scene(law: Value, method: &str) -> Value {
    let body = json!({
        "diameter_m": 0.005, "density_kg_m3": 2700, "target": "rigid",
        "velocity_m_per_s": 3.9, "angle_deg": 40, "law": law,
        "tangential": {"friction_coefficient": 0.092, "stiffness_ratio": 0.285},
        "solver": {"method": method}, "curve_points": 400,
    });
    let (status, _, bytes) = post_json("/api/v1/impact", &body.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(status, 200, "{v}");
    v
}

/// Gross sliding's tangential velocity change μ(1 + e_n)v_n against the response, and the
/// tangential force against μ·max(F_n, 0) at every point of the curve.
fn assert_gross_sliding(v: &Value, what: &str) {
    let (mu, vn, vt) = (0.092, 3.9 * 40f64.to_radians().cos(), 3.9 * 40f64.to_radians().sin());
    let e_n = v["restitution"].as_f64().unwrap();
    let t = &v["tangential"];
    let dvt = vt - t["tangential_rebound_velocity_m_per_s"].as_f64().unwrap();
    let most = mu * (1.0 + e_n) * vn;
    assert!(
        (dvt - most).abs() < 1e-6 * vt,
        "{what}: Δv_t = {dvt} m/s where sliding takes μ(1 + e_n)v_n = {most}"
    );
    assert_eq!(t["sliding_throughout"], true, "{what}");
    let c = &v["curve"];
    for (fn_, ft) in c["force_n"]
        .as_array()
        .unwrap()
        .iter()
        .zip(c["tangential_force_n"].as_array().unwrap())
    {
        let (fn_, ft) = (fn_.as_f64().unwrap(), ft.as_f64().unwrap());
        assert!(
            ft.abs() <= mu * fn_.max(0.0) * (1.0 + 1e-9) + 1e-12,
            "{what}: |F_t| = {ft} > μ F_n = {}",
            mu * fn_
        );
    }
}

/// Issue 17's examples: the damped laws slid with 2.6 times the tangential impulse
/// friction allows; the undamped ones were right. Every method agrees now.
#[tokio::test]
async fn the_issues_damped_oblique_impacts_slide_within_coulombs_limit() {
    let laws = [
        json!({"type": "kelvin_voigt", "stiffness_n_per_m": 2e7, "damping_n_s_per_m": 0.01}),
        json!({"type": "kelvin_voigt", "stiffness_n_per_m": 2e7, "damping_n_s_per_m": 1e-9}),
        json!({"type": "kelvin_voigt", "stiffness_n_per_m": 2e7, "damping_n_s_per_m": 0.01, "contact_end": "zero_overlap"}),
        json!({"type": "hertz_damped", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25, "dissipation_time_s": 1e-12}),
        json!({"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}),
        json!({"type": "walton_braun", "loading_stiffness_n_per_m": 2e7, "unloading_stiffness_n_per_m": 3e7}),
    ];
    for law in &laws {
        for method in ["auto", "rk4", "dopri5"] {
            let v = issue_scene(law.clone(), method).await;
            assert_gross_sliding(&v, &format!("{law} by {method}"));
        }
    }
}

/// With a longer dissipation time the viscous force dominates the first micrometres of
/// the contact, which then sticks until its elastic part catches up: not gross sliding,
/// but never beyond Coulomb's limit either.
#[tokio::test]
async fn a_long_dissipation_time_sticks_at_first_and_stays_within_coulombs_limit() {
    let law =
        json!({"type": "hertz_damped", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25, "dissipation_time_s": 1e-7});
    let v = issue_scene(law, "auto").await;
    let (mu, vn, vt) = (0.092, 3.9 * 40f64.to_radians().cos(), 3.9 * 40f64.to_radians().sin());
    let e_n = v["restitution"].as_f64().unwrap();
    let dvt = vt - v["tangential"]["tangential_rebound_velocity_m_per_s"].as_f64().unwrap();
    assert!(dvt <= mu * (1.0 + e_n) * vn * (1.0 + 1e-9), "Δv_t = {dvt}");
    assert!(dvt > 0.99 * mu * (1.0 + e_n) * vn, "Δv_t = {dvt}");
}

/// A law of the core with the drawn damping (the damped laws), or as `common` has it.
fn law_of(index: usize, damping: f64) -> AnyLaw {
    let laws = all_laws();
    match laws[index % laws.len()] {
        AnyLaw::KelvinVoigt(kv) => AnyLaw::KelvinVoigt(KelvinVoigt::new(kv.stiffness, 5.0 * damping, kv.end).unwrap()),
        AnyLaw::HertzDamped(hd) => {
            AnyLaw::HertzDamped(HertzDamped::new(E_STAR, R, 1e-6 * damping.powi(3), hd.end).unwrap())
        }
        law => law,
    }
}

#[allow(clippy::too_many_arguments)]
fn oblique(
    law: AnyLaw,
    v: f64,
    deg: f64,
    mu: f64,
    kappa: f64,
    spin: f64,
    method: Method,
    points: usize,
) -> ImpactResult {
    let mut scene = ImpactScene::normal(law, mass(), R, v)
        .unwrap()
        .oblique(deg.to_radians(), CundallStrack::new(mu, kappa).unwrap())
        .unwrap();
    scene.spin = spin;
    let opts = SolverOptions {
        method: method.into(),
        rtol: 1e-10,
        curve_points: points,
        ..Default::default()
    };
    simulate(&scene, &opts).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]

    /// Over random oblique scenes of every law (damping, angle, μ, κ, spin): the
    /// tangential impulse m|Δu| never exceeds μ times the normal impulse m(1 + e_n)v_n
    /// (laws that pull before the overlap closes are checked point by point instead, as
    /// their net normal impulse is below the compressive one that bounds friction), and
    /// where the contact point cannot stop, e_t = 1 − μ(1 + e_n)cot Θ.
    #[test]
    fn friction_never_exceeds_coulombs_limit(
        index in 0usize..64,
        damping in 0.0f64..1.0,
        v in 0.5f64..5.0,
        deg in 2.0f64..88.0,
        mu in 0.02f64..1.0,
        kappa in 0.2f64..1.5,
        spin_ratio in prop_oneof![Just(0.0), -1.0f64..1.0],
        dop853 in any::<bool>(),
    ) {
        let law = law_of(index, damping);
        let method = if dop853 { Method::Dop853 } else { Method::Dopri5 };
        let vn = v * deg.to_radians().cos();
        let vt = v * deg.to_radians().sin();
        let spin = spin_ratio * vt / R;
        let pulls = law.contact_end() == ContactEnd::ZeroOverlap;
        let r = oblique(law, v, deg, mu, kappa, spin, method, if pulls { 200 } else { 0 });
        prop_assume!(r.solver.end_reason == EndReason::Separated);
        let t = r.tangential.unwrap();
        let jt = (vt - t.tangential_rebound_velocity_m_per_s).abs();
        let jn = (1.0 + r.restitution) * vn;
        if pulls {
            let c = r.curve.as_ref().unwrap();
            for (fn_, ft) in c.force_n.iter().zip(c.tangential_force_n.as_ref().unwrap()) {
                prop_assert!(ft.abs() <= mu * fn_.max(0.0) * (1.0 + 1e-9) + 1e-15, "|F_t| = {ft} beyond μF_n = {}", mu * fn_);
            }
        } else {
            prop_assert!(jt <= mu * jn * (1.0 + 1e-9), "{}: Δv_t = {jt} > μ(1 + e_n)v_n = {}", law.name(), mu * jn);
        }
        // contact-point speed u + Rω at impact (ω in the engine's sign: rolling is −v_t/R)
        let vc = vt - R * spin;
        let cannot_stop = vc.abs() > 3.5 * mu * jn * 1.001 && kappa * vc.abs() > 1.001 * mu * vn;
        if cannot_stop && !law.is_rate_dependent() {
            prop_assert!(t.sliding_throughout, "{}", law.name());
        }
        if cannot_stop && t.sliding_throughout {
            let et = 1.0 - vc.signum() * mu * (1.0 + r.restitution) * vn / vt;
            prop_assert!((t.tangential_restitution.unwrap() - et).abs() < 1e-6, "{}: e_t {} vs {et}", law.name(), t.tangential_restitution.unwrap());
        }
    }
}
