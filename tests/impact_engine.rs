//! The impact engine against closed forms, on the γ-Al2O3 granule of the issue:
//! d = 1.8 mm, ρ = 1040 kg/m³, E = 14.5 GPa, ν = 0.25, rigid wall, v = 2 m/s.

use granulab::closed_form::hertz_impact::HertzImpact;
use granulab::closed_form::restitution as rc;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::contact::hertz_damped::HertzDamped;
use granulab::contact::kelvin_voigt::KelvinVoigt;
use granulab::contact::maxwell::Maxwell;
use granulab::contact::tangential::CundallStrack;
use granulab::contact::thornton::Thornton;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::{AnyLaw, ContactEnd};
use granulab::impact::{
    EndReason, ImpactError, ImpactResult, ImpactScene, OnUnstable, Outcome, SolverOptions, simulate,
};
use granulab::numerics::ode::{Method, imaginary_axis_bound};
use proptest::prelude::*;

const R: f64 = 0.9e-3;
const E_USUAL: f64 = 14.5e9 / (1.0 - 0.0625);
const E_STAR: f64 = 2.0 * E_USUAL;

fn mass() -> f64 {
    sphere_mass(1.8e-3, 1040.0)
}

fn hertz_scene(v: f64) -> ImpactScene {
    ImpactScene::normal(AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()), mass(), R, v).unwrap()
}

fn exact_hertz(v: f64) -> HertzImpact {
    HertzImpact {
        mass: mass(),
        velocity: v,
        e_star: E_STAR,
        radius: R,
    }
}

fn run(scene: &ImpactScene, opts: SolverOptions) -> ImpactResult {
    simulate(scene, &opts).unwrap()
}

fn fixed(method: Method, dt: f64, events: bool) -> SolverOptions {
    SolverOptions {
        method: method.into(),
        dt: Some(dt),
        events,
        on_unstable: OnUnstable::Run,
        ..Default::default()
    }
}

fn adaptive(method: Method, rtol: f64) -> SolverOptions {
    SolverOptions {
        method: method.into(),
        rtol,
        ..Default::default()
    }
}

#[test]
fn stability_bounds_on_the_imaginary_axis() {
    assert_eq!(imaginary_axis_bound(Method::Euler), Some(0.0));
    for (m, b) in [
        (Method::SymplecticEuler, 2.0),
        (Method::Verlet, 2.0),
        (Method::Rk4, 2.0 * 2f64.sqrt()),
        (Method::Dop853, 5.96),
    ] {
        let got = imaginary_axis_bound(m).unwrap();
        assert!((got - b).abs() < 0.005, "{}: {got}", m.name());
    }
    let dopri5 = imaginary_axis_bound(Method::Dopri5).unwrap();
    assert!((dopri5 - 1.0).abs() < 0.01, "{dopri5}");
    assert_eq!(imaginary_axis_bound(Method::ImplicitMidpoint), None);
}

#[test]
fn euler_gains_energy_with_first_order_error() {
    let tc = exact_hertz(2.0).contact_time();
    let err = |n: f64| run(&hertz_scene(2.0), fixed(Method::Euler, tc / n, true)).restitution - 1.0;
    let (e100, e200, e400) = (err(100.0), err(200.0), err(400.0));
    assert!(e100 > 0.0 && e200 > 0.0 && e400 > 0.0, "Euler's e exceeds 1");
    assert!(
        (e100 / e200 - 2.0).abs() < 0.15 && (e200 / e400 - 2.0).abs() < 0.1,
        "order 1: {e100} {e200} {e400}"
    );
    let r = run(&hertz_scene(2.0), fixed(Method::Euler, tc / 20.0, true));
    assert!(r.restitution > 1.2, "{}", r.restitution);
    assert_eq!(r.solver.outcome, Outcome::Unstable);
    assert!(r.solver.warnings.iter().any(|w| w.contains("cannot create energy")));
    // refused by default: no step of Euler is stable on an oscillator
    let refused = simulate(
        &hertz_scene(2.0),
        &SolverOptions {
            method: Method::Euler.into(),
            dt: Some(tc / 1000.0),
            ..Default::default()
        },
    );
    assert!(matches!(refused, Err(ImpactError::Unstable { suggested_dt: None, .. })));
}

#[test]
fn verlet_accuracy_and_the_guard_at_half_the_contact_time() {
    let tc = exact_hertz(2.0).contact_time();
    for events in [true, false] {
        let e20 = run(&hertz_scene(2.0), fixed(Method::Verlet, tc / 20.0, events)).restitution;
        let e50 = run(&hertz_scene(2.0), fixed(Method::Verlet, tc / 50.0, events)).restitution;
        assert!((e20 - 1.0).abs() < 5e-4, "events={events}: {e20}");
        assert!((e50 - 1.0).abs() < 5e-5, "events={events}: {e50}");
    }
    let refused = simulate(
        &hertz_scene(2.0),
        &SolverOptions {
            method: Method::Verlet.into(),
            dt: Some(tc / 2.0),
            ..Default::default()
        },
    );
    let Err(ImpactError::Unstable {
        omega_dt,
        bound,
        suggested_dt: Some(suggested),
        ..
    }) = refused
    else {
        panic!("the guard fires at t_c/2: {refused:?}")
    };
    assert_eq!(bound, 2.0);
    assert!(omega_dt > 2.0 && omega_dt < 2.2, "{omega_dt}");
    assert!(suggested < tc / 2.0);
    // and the suggested step runs
    let ok = simulate(
        &hertz_scene(2.0),
        &SolverOptions {
            method: Method::Verlet.into(),
            dt: Some(suggested),
            ..Default::default()
        },
    );
    assert!(ok.is_ok());
    // running anyway reports unstable
    let r = run(&hertz_scene(2.0), fixed(Method::Verlet, tc / 2.0, true));
    assert_eq!(r.solver.outcome, Outcome::Unstable);
}

#[test]
fn rk4_events_buy_two_orders_of_magnitude() {
    // Walton–Braun: without events the unloading branch starts at the step after the
    // maximum and separation is detected a step late.
    let (kl, ku) = (1.819e6, 3.368e6);
    let wb = ImpactScene::normal(AnyLaw::WaltonBraun(WaltonBraun::new(kl, ku).unwrap()), mass(), R, 2.0).unwrap();
    let tc = 0.5 * std::f64::consts::PI * ((mass() / kl).sqrt() + (mass() / ku).sqrt());
    let exact = rc::walton_braun(kl, ku);
    let with = (run(&wb, fixed(Method::Rk4, tc / 100.0, true)).restitution - exact).abs();
    let without = (run(&wb, fixed(Method::Rk4, tc / 100.0, false)).restitution - exact).abs();
    assert!(100.0 * with < without, "with {with:.3e} without {without:.3e}");
    // Hertz: e = 1 either way, but the contact time is 1e5 times more accurate
    let tch = exact_hertz(2.0).contact_time();
    let with = (run(&hertz_scene(2.0), fixed(Method::Rk4, tch / 100.0, true)).contact_time_s / tch - 1.0).abs();
    let without = (run(&hertz_scene(2.0), fixed(Method::Rk4, tch / 100.0, false)).contact_time_s / tch - 1.0).abs();
    assert!(100.0 * with < without, "t_c: with {with:.3e} without {without:.3e}");
}

#[test]
fn adaptive_methods_meet_three_times_rtol() {
    let exact = exact_hertz(2.0);
    for method in [Method::Dopri5, Method::Dop853] {
        for k in 4..=10 {
            let rtol = 10f64.powi(-k);
            let r = run(&hertz_scene(2.0), adaptive(method, rtol));
            let de = (r.restitution - 1.0).abs();
            let dtc = (r.contact_time_s / exact.contact_time() - 1.0).abs();
            assert!(
                de <= 3.0 * rtol && dtc <= 3.0 * rtol,
                "{} rtol {rtol:e}: de {de:.2e} dtc {dtc:.2e}",
                method.name()
            );
            assert_eq!(r.solver.outcome, Outcome::Ok);
            assert_eq!(r.solver.end_reason, EndReason::Separated);
            // maximum overlap and force against Eqs. 15 and 16
            assert!((r.max_overlap_m / exact.max_overlap() - 1.0).abs() <= 3.0 * rtol);
            assert!((r.max_force_n / exact.max_force() - 1.0).abs() <= 5.0 * rtol);
        }
    }
}

#[test]
fn walton_braun_thornton_and_kelvin_voigt_against_closed_forms() {
    let tight = adaptive(Method::Dop853, 1e-12);
    let (kl, ku) = (1.819e6, 3.368e6);
    let wb = ImpactScene::normal(AnyLaw::WaltonBraun(WaltonBraun::new(kl, ku).unwrap()), mass(), R, 2.0).unwrap();
    let r = run(&wb, tight);
    assert!((r.restitution - (kl / ku).sqrt()).abs() < 1e-10, "{}", r.restitution);
    assert!((r.restitution_from_impulse - r.restitution).abs() < 1e-10);
    assert!((r.restitution_from_energies - r.restitution).abs() < 1e-10);
    // force-dependent unloading
    let s = 2e4;
    let wbf = ImpactScene::normal(
        AnyLaw::WaltonBraun(WaltonBraun::force_dependent(kl, s).unwrap()),
        mass(),
        R,
        2.0,
    )
    .unwrap();
    let r = run(&wbf, tight);
    assert!((r.restitution - rc::walton_braun_force_dependent(kl, s, mass(), 2.0)).abs() < 1e-10);

    // Thornton (1997) for E1 = 14.5 GPa, ν = 0.25, p_y = 700 MPa, d = 1.8 mm,
    // ρ = 1040 kg/m³ on a rigid wall: e from his closed form, evaluated independently
    // (0.969183 at 4 m/s, 0.820677 at 10 m/s)
    let th = Thornton::new(E_USUAL, R, 700e6).unwrap();
    for (v, e_thornton) in [(4.0, 0.969183), (10.0, 0.820677)] {
        let sc = ImpactScene::normal(AnyLaw::Thornton(th), mass(), R, v).unwrap();
        let r = run(&sc, tight);
        assert!((r.restitution - e_thornton).abs() < 5e-7, "v = {v}: {}", r.restitution);
        assert!(r.permanent_overlap_m > 0.0 && r.permanent_overlap_m < r.max_overlap_m);
    }
    for end in [ContactEnd::ZeroOverlap, ContactEnd::ZeroForce] {
        let (k, eta) = (2e6, 0.358);
        let sc = ImpactScene::normal(
            AnyLaw::KelvinVoigt(KelvinVoigt::new(k, eta, end).unwrap()),
            mass(),
            R,
            2.0,
        )
        .unwrap();
        let r = run(&sc, tight);
        let (e, tc) = match end {
            ContactEnd::ZeroOverlap => (
                rc::kelvin_voigt_zero_overlap(mass(), k, eta),
                rc::kelvin_voigt_contact_time_zero_overlap(mass(), k, eta),
            ),
            ContactEnd::ZeroForce => rc::kelvin_voigt_zero_force(mass(), k, eta),
        };
        assert!((r.restitution - e).abs() < 1e-9, "{end:?}: {} vs {e}", r.restitution);
        assert!((r.contact_time_s / tc - 1.0).abs() < 1e-9);
    }
}

#[test]
fn maxwell_and_viscoelastic_hertz_against_their_closed_forms() {
    let tight = adaptive(Method::Dop853, 1e-12);
    let k = 2e6;
    for eta in [2.0, 5.0, 20.0] {
        let sc = ImpactScene::normal(AnyLaw::Maxwell(Maxwell::new(k, eta).unwrap()), mass(), R, 2.0).unwrap();
        let r = run(&sc, tight);
        assert!(
            (r.restitution - rc::maxwell(mass(), k, eta)).abs() < 1e-9,
            "eta {eta}: {}",
            r.restitution
        );
        assert!(r.permanent_overlap_m > 0.0, "the dashpot keeps a residual displacement");
    }
    // Brilliantov series: the second-order series is accurate to O(ε³) for ε ≪ 1
    for a in [2e-9, 5e-9] {
        let law = HertzDamped::new(E_STAR, R, a, ContactEnd::ZeroOverlap).unwrap();
        let sc = ImpactScene::normal(AnyLaw::HertzDamped(law), mass(), R, 2.0).unwrap();
        let r = run(&sc, tight);
        // the Hertz coefficient (2/3)E*√R of the paper's convention, written out here
        let k = 2.0 / 3.0 * E_STAR * R.sqrt();
        let eps = rc::brilliantov_epsilon(a, k, mass(), 2.0);
        let series = rc::brilliantov(a, k, mass(), 2.0);
        assert!(eps < 0.01);
        assert!(
            (r.restitution - series).abs() < 2.0 * eps.powi(3),
            "eps {eps}: {} vs {series}",
            r.restitution
        );
    }
}

#[test]
fn curves_and_energy_bookkeeping() {
    let opts = SolverOptions {
        curve_points: 201,
        ..adaptive(Method::Dop853, 1e-10)
    };
    let r = run(&hertz_scene(2.0), opts);
    let c = r.curve.as_ref().unwrap();
    assert_eq!(c.time_s.len(), 201);
    assert_eq!(c.time_s[0], 0.0);
    assert!((c.time_s[200] - r.contact_time_s).abs() < 1e-18);
    assert!(c.time_s.windows(2).all(|w| w[1] > w[0]));
    // F(s) follows Hertz along the whole curve, and the peak is F_max
    let hz = Hertz::new(E_STAR, R).unwrap();
    for (s, f) in c.overlap_m.iter().zip(&c.force_n) {
        assert!((f - hz.force_at(*s)).abs() <= 1e-9 * r.max_force_n);
    }
    let peak = c.force_n.iter().cloned().fold(0.0, f64::max);
    assert!(peak <= r.max_force_n * (1.0 + 1e-12) && peak > 0.999 * r.max_force_n);
    assert!(r.dissipated_energy_j.abs() < 1e-9 * r.impact_energy_j);
    assert!(r.solver.steps > 0 && r.solver.rhs_evaluations > 12 * r.solver.steps / 2);
    assert!(r.solver.wall_time_s > 0.0);
}

#[test]
fn every_method_runs_every_law_without_blowing_up() {
    for law in [
        AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()),
        AnyLaw::Thornton(Thornton::new(E_USUAL, R, 700e6).unwrap()),
        AnyLaw::Maxwell(Maxwell::new(2e6, 5.0).unwrap()),
        AnyLaw::KelvinVoigt(KelvinVoigt::new(2e6, 0.358, ContactEnd::ZeroForce).unwrap()),
        AnyLaw::HertzDamped(HertzDamped::new(E_STAR, R, 1e-7, ContactEnd::ZeroForce).unwrap()),
    ] {
        let sc = ImpactScene::normal(law, mass(), R, 3.0).unwrap();
        let reference = run(&sc, adaptive(Method::Dop853, 1e-12)).restitution;
        let tc = sc.contact_time_estimate();
        for method in Method::ALL {
            let opts = if method.is_adaptive() {
                adaptive(method, 1e-8)
            } else {
                fixed(method, tc / 2000.0, true)
            };
            let r = run(&sc, opts);
            let tol = if method == Method::Euler { 5e-2 } else { 2e-4 };
            assert!(
                (r.restitution - reference).abs() < tol,
                "{} {}: {} vs {reference}",
                law.name(),
                method.name(),
                r.restitution
            );
            assert!(r.restitution.is_finite() && r.contact_time_s.is_finite());
        }
    }
}

#[test]
fn oblique_normal_restitution_does_not_depend_on_the_angle_and_sliding_matches_closed_form() {
    let mu = 0.3;
    let cs = CundallStrack::new(mu, CundallStrack::mindlin_ratio(0.25).unwrap()).unwrap();
    for deg in [5.0f64, 15.0, 30.0, 45.0, 60.0, 70.0, 80.0, 85.0] {
        let th = deg.to_radians();
        let sc = hertz_scene(2.0).oblique(th, cs).unwrap();
        let r = run(&sc, adaptive(Method::Dop853, 1e-10));
        assert!((r.restitution - 1.0).abs() < 1e-8, "{deg}°: e_n = {}", r.restitution);
        let t = r.tangential.unwrap();
        // gross sliding when tanΘ > (7/2)μ(1 + e_n)
        if th.tan() > 3.5 * mu * 2.0 {
            assert!(t.sliding_throughout, "{deg}°");
            let et = 1.0 - mu * (1.0 + r.restitution) / th.tan();
            assert!(
                (t.tangential_restitution.unwrap() - et).abs() < 1e-6,
                "{deg}°: {} vs {et}",
                t.tangential_restitution.unwrap()
            );
        } else {
            assert!(!t.sliding_throughout, "{deg}°");
        }
        assert!(r.dissipated_energy_j >= -1e-9 * r.impact_energy_j);
    }
}

#[test]
fn dop853_agrees_with_the_ode_solvers_crate() {
    use granulab::numerics::ode::{DriverOutcome, OdeSystem, Vector, integrate};
    use ode_solvers::{Dop853, System, Vector2};
    // The Hertz impact in dimensionless form, x'' = −K x^{3/2} (x = s/s_max, time in
    // units of s_max/v, K = 5/4 so that x_max = 1), over the smooth stretch from
    // x = 0.01 to τ = 1.2; both codes at rtol = atol = 1e-12.
    const K: f64 = 1.25;
    struct Theirs;
    impl System<f64, Vector2<f64>> for Theirs {
        fn system(&self, _t: f64, y: &Vector2<f64>, dy: &mut Vector2<f64>) {
            dy[0] = y[1];
            dy[1] = -K * y[0].max(0.0).powf(1.5);
        }
    }
    struct Ours;
    impl OdeSystem<2> for Ours {
        fn rhs(&self, _t: f64, y: &Vector<2>) -> Vector<2> {
            Vector::<2>::new(y[1], -K * y[0].max(0.0).powf(1.5))
        }
    }
    let x0: f64 = 0.01;
    let u0 = (1.0 - 2.0 * K * x0.powf(2.5) / 2.5).sqrt();
    let t1 = 1.2;
    let mut theirs = Dop853::new(Theirs, 0.0, t1, t1, Vector2::new(x0, u0), 1e-12, 1e-12);
    // Sparse output: the step values. (ode_solvers 0.6.2's dense output of Dop853 at
    // x_end returned 8020 instead of 0.958 here.)
    theirs.set_output(ode_solvers::dop_shared::OutputType::Sparse);
    theirs.integrate().unwrap();
    let yt = *theirs.y_out().last().unwrap();
    let ours = integrate(
        Method::Dop853,
        &Ours,
        0.0,
        Vector::<2>::new(x0, u0),
        t1,
        1e-3,
        0.0,
        &Vector::<2>::repeat(1e-12),
        100_000,
    );
    assert_eq!(ours.outcome, DriverOutcome::Completed);
    assert!((ours.y[0] - yt[0]).abs() < 1e-10, "{} vs {}", ours.y[0], yt[0]);
    assert!((ours.y[1] - yt[1]).abs() < 1e-10, "{} vs {}", ours.y[1], yt[1]);
    // and both conserve the energy u² + (4K/5) x^{5/2} = 1
    let energy = |x: f64, u: f64| u * u + 0.8 * K * x.powf(2.5);
    assert!((energy(ours.y[0], ours.y[1]) - 1.0).abs() < 1e-10);
    assert!((energy(yt[0], yt[1]) - 1.0).abs() < 1e-10);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Slip never creates energy: elastic Hertz normal law, Cundall–Strack tangential
    /// spring with Coulomb slip, any angle, friction and stiffness ratio.
    #[test]
    fn oblique_impacts_never_gain_energy(
        deg in 1.0f64..89.0,
        mu in 0.0f64..1.5,
        kappa in 0.2f64..2.0,
        v in 0.3f64..6.0,
    ) {
        let cs = CundallStrack::new(mu, kappa).unwrap();
        let sc = hertz_scene(v).oblique(deg.to_radians(), cs).unwrap();
        let r = simulate(&sc, &adaptive(Method::Dop853, 1e-9)).unwrap();
        prop_assert_eq!(r.solver.end_reason, EndReason::Separated);
        let ke_end = r.impact_energy_j - r.dissipated_energy_j;
        prop_assert!(ke_end <= r.impact_energy_j * (1.0 + 1e-8), "gained {:.3e}", ke_end / r.impact_energy_j - 1.0);
        let t = r.tangential.unwrap();
        prop_assert!(t.tangential_restitution.unwrap() <= 1.0 + 1e-8);
        prop_assert!((r.restitution - 1.0).abs() < 1e-6);
    }
}
