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
        rtol: RTOL,
        curve_points: points,
        ..Default::default()
    };
    simulate(&scene, &opts).unwrap()
}

/// Impulse per unit mass of the tension a law that ends at zero overlap pulls with,
/// ∫max(−F_n, 0)dt/m, m/s: by the test's own RK4 of the normal motion m s̈ = −F_n(s, ṡ)
/// (independent of the tangential one) with `steps` steps over the contact time `tc`, the
/// end s = 0 interpolated within the last step.
fn tension_impulse(law: &AnyLaw, vn: f64, tc: f64, steps: usize) -> f64 {
    use granulab::contact::{History, Kinematics};
    let (h, m, dt) = (History::default(), mass(), tc / steps as f64);
    // [s, ṡ, ∫max(−F, 0)dt/m]
    let rhs = |y: [f64; 3]| {
        let f = law.raw_force(&Kinematics::moving(y[0].max(0.0), y[1]), &h) / m;
        [y[1], -f, (-f).max(0.0)]
    };
    let mut y = [0.0, vn, 0.0];
    for _ in 0..4 * steps {
        let at = |k: [f64; 3], c: f64| [0, 1, 2].map(|i| y[i] + c * dt * k[i]);
        let k1 = rhs(y);
        let k2 = rhs(at(k1, 0.5));
        let k3 = rhs(at(k2, 0.5));
        let k4 = rhs(at(k3, 1.0));
        let next = [0, 1, 2].map(|i| y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if next[0] <= 0.0 {
            let w = y[0] / (y[0] - next[0]);
            return y[2] + w * (next[2] - y[2]);
        }
        y = next;
    }
    panic!("the test's RK4 found no end of the contact")
}

/// The engine's tolerance rtol (see `oblique`).
const RTOL: f64 = 1e-10;

/// Stick at a damped contact's start that the engine still calls sliding throughout: a
/// normal impulse up to this fraction of the whole (the engine's `NEGLIGIBLE_STICK`).
const NEGLIGIBLE_STICK: f64 = 1e-6;

/// One scene of the property: Err with the failed claim, Ok(None) where the scene does not
/// separate (not a case), else Ok(Some(x)) with x the error of e_t against gross sliding's
/// (NaN where the contact point can stop).
#[allow(clippy::too_many_arguments)]
fn coulomb_case(
    index: usize,
    damping: f64,
    v: f64,
    deg: f64,
    mu: f64,
    kappa: f64,
    spin_ratio: f64,
    method: Method,
) -> Result<Option<f64>, String> {
    let law = law_of(index, damping);
    let vn = v * deg.to_radians().cos();
    let vt = v * deg.to_radians().sin();
    let spin = spin_ratio * vt / R;
    let pulls = law.contact_end() == ContactEnd::ZeroOverlap;
    let r = oblique(law, v, deg, mu, kappa, spin, method, if pulls { 200 } else { 0 });
    if r.solver.end_reason != EndReason::Separated {
        return Ok(None);
    }
    let t = r.tangential.unwrap();
    let jt = (vt - t.tangential_rebound_velocity_m_per_s).abs();
    let jn = (1.0 + r.restitution) * vn;
    if pulls {
        let c = r.curve.as_ref().unwrap();
        for (fn_, ft) in c.force_n.iter().zip(c.tangential_force_n.as_ref().unwrap()) {
            if ft.abs() > mu * fn_.max(0.0) * (1.0 + 1e-9) + 1e-15 {
                return Err(format!("|F_t| = {ft} beyond μF_n = {}", mu * fn_));
            }
        }
    } else if jt > mu * jn * (1.0 + 1e-9) {
        return Err(format!("{}: Δv_t = {jt} > μ(1 + e_n)v_n = {}", law.name(), mu * jn));
    }
    // contact-point speed u + Rω at impact (ω in the engine's sign: rolling is −v_t/R)
    let vc = vt - R * spin;
    let cannot_stop = vc.abs() > 3.5 * mu * jn * 1.001 && kappa * vc.abs() > 1.001 * mu * vn;
    // (a fixed step of t_c/100 locates the end of the start's stick on its Hermite output,
    // far coarser than the NEGLIGIBLE_STICK the flag admits: the claim is the adaptive ones')
    if cannot_stop && !law.is_rate_dependent() && !t.sliding_throughout && method.is_adaptive() {
        return Err(format!("{}: not sliding throughout", law.name()));
    }
    if !(cannot_stop && t.sliding_throughout) {
        return Ok(Some(f64::NAN));
    }
    // Gross sliding: Coulomb's limit is μ·max(F_n, 0), so the tangential impulse per unit
    // mass is μ∫max(F_n, 0)dt/m = μ[(1 + e_n)v_n + ∫max(−F_n, 0)dt/m]: the net normal
    // impulse (1 + e_n)v_n·m (e_n where the contact ends) plus the tension a law that ends
    // at zero overlap pulls with before the overlap closes (the hertz-damped term
    // (3/2)A√s ṡ outweighs s^{3/2} for s < (3/2)A|ṡ|, Kelvin–Voigt's cṡ for s < c|ṡ|/k),
    // which carries no friction. Laws clipped at zero force have no tension.
    let tension = if pulls {
        tension_impulse(&law, vn, r.contact_time_s, 100_000)
    } else {
        0.0
    };
    let slid = mu * (jn + tension);
    let et = 1.0 - vc.signum() * slid / vt;
    // "Sliding throughout" admits a stick at contact start (a damped force's friction
    // exceeds the spring before the overlap grows) with up to NEGLIGIBLE_STICK of the normal
    // impulse; friction withheld there reduces |Δu| by at most μ times that impulse. So
    // sign(v_c)(e_t − et) lies in [0, NEGLIGIBLE_STICK·μ(1 + e_n)v_n/v_t], up to the
    // integration error: at rtol 1e-10 e_t moves by ≤ 3e-9 from rtol 1e-12 (the two regression
    // cases), so 100·rtol = 1e-8 is allowed either side (the test's RK4 of the tension, 1e5
    // steps, agrees with 1e6 to 1e-10).
    let err = vc.signum() * (t.tangential_restitution.unwrap() - et);
    let allowed = NEGLIGIBLE_STICK * mu * jn / vt;
    let slack = if method.is_adaptive() {
        100.0 * RTOL
    } else {
        RK4_ET_SLACK
    };
    if !(-slack..=allowed + slack).contains(&err) {
        return Err(format!(
            "{}: e_t {} vs {et} (sliding takes μ[(1 + e_n)v_n + tension] = {slid}, tension {tension})",
            law.name(),
            t.tangential_restitution.unwrap()
        ));
    }
    Ok(Some(err))
}

/// The property's configuration: a fixed seed (CI runs the same cases every time; set
/// PROPTEST_RNG_SEED to explore others) and 160 cases unless PROPTEST_CASES says otherwise.
fn property_config() -> ProptestConfig {
    let mut config = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = 160;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = proptest::test_runner::RngSeed::Fixed(0x6772_616e_756c_6162);
    }
    // about one scene in twelve does not separate (rejected): room for as many
    config.max_global_rejects = config.max_global_rejects.max(config.cases);
    config
}

proptest! {
    #![proptest_config(property_config())]

    /// Over random oblique scenes of every law (damping, angle, μ, κ, spin): the
    /// tangential impulse m|Δu| never exceeds μ times the normal impulse m(1 + e_n)v_n
    /// (laws that pull before the overlap closes are checked point by point instead, as
    /// their net normal impulse is below the compressive one that bounds friction), and
    /// where the contact point cannot stop, e_t = 1 − μ∫max(F_n, 0)dt/(m v_t) (see
    /// `coulomb_case`).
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
        let method = if dop853 { Method::Dop853 } else { Method::Dopri5 };
        let case = coulomb_case(index, damping, v, deg, mu, kappa, spin_ratio, method);
        prop_assert!(case.is_ok(), "{}", case.as_ref().unwrap_err());
        let err = case.unwrap();
        prop_assume!(err.is_some());
        if std::env::var_os("COULOMB_REPORT").is_some() && err.is_some_and(|e| !e.is_nan()) {
            println!("e_t error {:e} (index {index})", err.unwrap());
        }
    }
}

/// RK4's fixed step (t_c/100 by default) in the property: e_t of gross sliding within this
/// of the impulse balance (the stick/slip events are located on its third-order Hermite
/// output, the tension impulse of the test's own RK4 is compared with the engine's step).
const RK4_ET_SLACK: f64 = 1e-6;

/// The property's configuration for RK4: as `property_config`, 40 cases by default (each
/// scene is the same as the adaptive property's; RK4 adds the fixed-step event path).
fn rk4_config() -> ProptestConfig {
    let mut config = property_config();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = 40;
    }
    config
}

proptest! {
    #![proptest_config(rk4_config())]

    /// The same property by classical RK4 at its default fixed step with events: Coulomb's
    /// limit holds to 1e-9 (in slip Δu = μΔv_n holds stage by stage; in stick every stage's
    /// force is held to the limit), and gross sliding's e_t within RK4_ET_SLACK where the
    /// engine reports sliding throughout.
    #[test]
    fn friction_never_exceeds_coulombs_limit_by_rk4(
        index in 0usize..64,
        damping in 0.0f64..1.0,
        v in 0.5f64..5.0,
        deg in 2.0f64..88.0,
        mu in 0.02f64..1.0,
        kappa in 0.2f64..1.5,
        spin_ratio in prop_oneof![Just(0.0), -1.0f64..1.0],
    ) {
        let case = coulomb_case(index, damping, v, deg, mu, kappa, spin_ratio, Method::Rk4);
        prop_assert!(case.is_ok(), "{}", case.as_ref().unwrap_err());
    }
}

/// The two scenes random seeds found failing with the net normal impulse in e_t (both
/// hertz-damped ending at zero overlap, by Dopri5): e_t 0.7676594 and 0.8872607 where
/// 1 − μ(1 + e_n)v_n/v_t gives 0.7676612 and 0.8872623; the tension's 1.78e-6 and 1.62e-6.
#[test]
fn hertz_damped_tension_carries_no_friction_in_gross_sliding() {
    let cases = [
        (
            47,
            0.308231345344947,
            1.7317238732390472,
            69.42735321778096,
            0.31319373046819726,
            1.1198732233178033,
        ),
        (
            15,
            0.31099945289252634,
            3.392121823542946,
            57.25351078618532,
            0.08898145981008268,
            0.7866372506583876,
        ),
    ];
    for (index, damping, v, deg, mu, kappa) in cases {
        let err = coulomb_case(index, damping, v, deg, mu, kappa, 0.0, Method::Dopri5)
            .unwrap()
            .unwrap();
        assert!(!err.is_nan(), "case {index} is not gross sliding");
    }
}

/// Two more seeds' scenes (Kelvin–Voigt ending at zero overlap, heavily damped, by
/// DOP853), whose contacts stuck on into tension, |F_t| up to 0.05 N with F_n < 0:
/// 1. slip turned to stick with the spring set to the limit, where the stick-to-slip
///    margin is exactly zero, so a step from there past the end of the stick crossed no
///    sign change (e_t 0.619 where Dopri5 gives 0.551);
/// 2. with spin, the spring passed through zero in tension, where μ·max(F_n, 0) − |τ|
///    touches zero, and the root finder took that touch, after the real crossing in the
///    same step, for the event (e_t 0.99999999997 where Dopri5 gives 0.9982).
#[test]
fn a_stick_ends_where_the_force_falls_below_the_spring() {
    let cases = [
        (
            12,
            0.8584122178661897,
            0.5,
            10.551250406619568,
            0.23935099589682052,
            0.5295665441669716,
            0.0,
        ),
        (
            60,
            0.25510310858350105,
            0.5,
            16.54167587761084,
            0.8359481262399281,
            1.3128299560416046,
            0.9422486787286134,
        ),
    ];
    for (index, damping, v, deg, mu, kappa, spin_ratio) in cases {
        coulomb_case(index, damping, v, deg, mu, kappa, spin_ratio, Method::Dop853)
            .unwrap()
            .unwrap();
        let spin = spin_ratio * v * f64::to_radians(deg).sin() / R;
        let e_t = |method| {
            let r = oblique(law_of(index, damping), v, deg, mu, kappa, spin, method, 0);
            r.tangential.unwrap().tangential_restitution.unwrap()
        };
        let (a, b) = (e_t(Method::Dop853), e_t(Method::Dopri5));
        assert!((a - b).abs() < 1e-8, "case {index}: e_t {a} by DOP853, {b} by Dopri5");
    }
}

/// Four scenes random seeds found (PROPTEST_CASES=20000, seeds 987654321, 1234567, 55555,
/// 31337; Kelvin–Voigt ending at zero overlap, heavily damped, by DOP853): a brief slip
/// began and ended inside one step, the stick-to-slip function μF_n − |τ| positive at both
/// ends, so the contact stuck on through it with |F_t| beyond μF_n on the curve: 0.10322
/// over 0.10314 N (0.08 %), 0.29861 over 0.29790 N (0.24 %), 0.54203 over 0.54152 N
/// (0.10 %), 0.103755 over 0.103442 N (0.30 %). The stepper now samples the function
/// inside each stick step on the dense output; each case holds Coulomb's limit point by
/// point, and DOP853's e_t agrees with Dopri5's.
#[test]
fn a_brief_slip_inside_one_step_is_found() {
    let cases = [
        (
            28,
            0.788174227886004,
            0.5,
            17.97011348558986,
            0.5419522822950612,
            0.7071692405586848,
            0.0,
        ),
        (
            12,
            0.6176238808450731,
            0.5,
            41.66938273024174,
            0.8958392075344422,
            0.7462282664124918,
            0.0,
        ),
        (
            60,
            0.6084529348808013,
            0.5,
            46.33307767042927,
            0.9193813882337594,
            1.444421081615226,
            0.0,
        ),
        (
            28,
            0.8489500369854863,
            0.5,
            12.514539425865827,
            0.3120003258533096,
            0.9129788605940474,
            0.0,
        ),
    ];
    for (index, damping, v, deg, mu, kappa, spin_ratio) in cases {
        coulomb_case(index, damping, v, deg, mu, kappa, spin_ratio, Method::Dop853)
            .unwrap_or_else(|e| panic!("case {index}: {e}"));
        let e_t = |method| {
            let r = oblique(law_of(index, damping), v, deg, mu, kappa, 0.0, method, 0);
            r.tangential.unwrap().tangential_restitution.unwrap()
        };
        let (a, b) = (e_t(Method::Dop853), e_t(Method::Dopri5));
        assert!((a - b).abs() < 1e-8, "case {index}: e_t {a} by DOP853, {b} by Dopri5");
    }
}
