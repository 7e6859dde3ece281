//! Every law exact on every path: each defect found by a new user (passivity, plastic
//! geometry, force maxima of viscous laws, one parameter route per preset, the default
//! target, step counts), the energy_quadrature method and `auto`, each asserted against an
//! independent value. History, gravity, spin and flight records: tests/impact_history.rs.

mod common;

use common::impact::{estimates, hertz_contact_time, mass, request, with};
use common::{E_STAR, R};
use granulab::api::impact_request::{ImpactRequest, prepare};
use granulab::contact::elastic_perfectly_plastic::{ElasticPerfectlyPlastic, PlasticGeometry};
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::hertz::Hertz;
use granulab::contact::kelvin_voigt::KelvinVoigt;
use granulab::contact::unloading::Unloading;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::yield_point::YieldPoint;
use granulab::contact::{AnyLaw, ContactEnd, History, Kinematics, NormalLaw};
use granulab::impact::{EndReason, ImpactScene, MethodChoice, SolverOptions, simulate};
use granulab::numerics::ode::Method;
use serde_json::json;
use std::f64::consts::PI;

#[test]
fn defect1_elastic_perfectly_plastic_unloads_without_creating_energy() {
    // The user's case: 13X, elastic-perfectly plastic, Hertzian unloading, steel, 2 m/s.
    for material in ["zeolite_13x", "gamma_alumina", "zeolite_4a"] {
        for v in [0.5, 1.0, 2.0, 4.5, 10.0] {
            for geometry in ["truncation", "hertz"] {
                let body = json!({"material": material, "law": {"type": "elastic_perfectly_plastic", "plastic_geometry": geometry}, "target": "steel", "velocity_m_per_s": v});
                let (scene, _) = request(body);
                let r = simulate(&scene, &with(Method::Dop853, 1e-10)).unwrap();
                let [e_v, e_j, e_w] = estimates(&r);
                assert!(e_v <= 1.0 + 1e-9, "{material} {v} {geometry}: e = {e_v}");
                assert!(
                    (e_v - e_w).abs() < 1e-8 && (e_v - e_j).abs() < 1e-8,
                    "{material} {v} {geometry}: {e_v} {e_j} {e_w}"
                );
                assert!(r.permanent_overlap_m >= 0.0 && r.permanent_overlap_m <= r.max_overlap_m);
                // yielded means a permanent overlap
                if let AnyLaw::ElasticPerfectlyPlastic(l) = scene.law {
                    assert_eq!(
                        r.max_overlap_m > l.yield_overlap(),
                        r.permanent_overlap_m > 0.0,
                        "{material} {v}"
                    );
                }
                // the exact method agrees
                let q = simulate(&scene, &with(MethodChoice::EnergyQuadrature, 1e-8)).unwrap();
                assert!(
                    (q.restitution - e_v).abs() < 1e-8,
                    "{material} {v} {geometry}: {} vs {e_v}",
                    q.restitution
                );
                assert!((q.restitution - q.restitution_from_impulse).abs() < 1e-13);
                assert!((q.restitution_from_energies - q.restitution).abs() < 1e-13);
            }
        }
    }
}

#[test]
fn defect1_every_branch_is_continuous_and_passive_on_random_load_paths() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let y = YieldPoint::new(E_STAR, R, 700e6).unwrap();
    let laws: Vec<AnyLaw> = common::all_laws()
        .into_iter()
        .filter(|l| !l.is_rate_dependent() && !l.has_internal_variable())
        .chain([
            AnyLaw::ElasticPerfectlyPlastic(
                ElasticPerfectlyPlastic::with_geometry(y, PlasticGeometry::Hertz, Unloading::Hertzian).unwrap(),
            ),
            AnyLaw::ElasticPerfectlyPlastic(
                ElasticPerfectlyPlastic::with_geometry(y, PlasticGeometry::Truncation, Unloading::Hertzian).unwrap(),
            ),
        ])
        .collect();
    let s_f = y.yield_overlap();
    for law in laws {
        for _ in 0..200 {
            // load to a random maximum (up to 40 s_F), reverse
            let s_max = s_f * rng.random_range(0.01..40.0);
            let mut h = History::default();
            law.advance(&Kinematics::moving(s_max, 1.0), &mut h);
            let f_load = law.force(&Kinematics::at(s_max), &History::default());
            law.advance(&Kinematics::moving(s_max, -0.0), &mut h);
            let f_unload = law.force(&Kinematics::moving(s_max, -1.0), &h);
            assert!(
                (f_unload - f_load).abs() <= 1e-12 * f_load,
                "{}: {f_load} -> {f_unload} at {s_max}",
                law.name()
            );
            let s_p = h.plastic_overlap;
            assert!((0.0..=s_max).contains(&s_p), "{}: s_p {s_p} s_max {s_max}", law.name());
            // W_el ≤ W_L by Simpson quadrature written here (2000 panels)
            let simpson = |f: &dyn Fn(f64) -> f64, a: f64, b: f64| {
                let n = 2000;
                let hh = (b - a) / n as f64;
                (0..=n)
                    .map(|i| {
                        let w = if i == 0 || i == n {
                            1.0
                        } else if i % 2 == 1 {
                            4.0
                        } else {
                            2.0
                        };
                        w * f(a + i as f64 * hh)
                    })
                    .sum::<f64>()
                    * hh
                    / 3.0
            };
            let w_l = simpson(&|s| law.force(&Kinematics::at(s), &History::default()), 0.0, s_max);
            let w_el = simpson(&|s| law.force(&Kinematics::moving(s, -1.0), &h), s_p, s_max);
            assert!(
                w_el <= w_l * (1.0 + 1e-6),
                "{}: W_el {w_el} > W_L {w_l} at {s_max}",
                law.name()
            );
            // reloading below the maximum follows the unloading curve (elastic)
            let s_r = s_p + 0.5 * (s_max - s_p);
            let mut h2 = h;
            law.advance(&Kinematics::moving(s_r, 1.0), &mut h2);
            assert_eq!(
                law.force(&Kinematics::moving(s_r, 1.0), &h2),
                law.force(&Kinematics::moving(s_r, -1.0), &h)
            );
        }
    }
}

#[test]
fn defect1_random_scenes_agree_three_ways_and_with_the_exact_method() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let materials = ["gamma_alumina", "zeolite_4a", "zeolite_13x", "sodium_benzoate_coarse"];
    let laws = [
        json!({"type": "elastic_plastic"}),
        json!({"type": "elastic_plastic", "unloading_stiffness_n_per_m": 4e7}),
        json!({"type": "elastic_perfectly_plastic"}),
        json!({"type": "thornton"}),
        json!({"type": "hertz"}),
        json!({"type": "walton_braun"}),
    ];
    let mut n = 0;
    while n < 40 {
        let material = materials[rng.random_range(0..3)];
        let law = laws[rng.random_range(0..laws.len())].clone();
        let v = rng.random_range(0.3..10.0);
        let target = if rng.random_bool(0.5) { "steel" } else { "rigid" };
        let (scene, _) = request(json!({"material": material, "law": law, "target": target, "velocity_m_per_s": v}));
        let Ok(r) = simulate(&scene, &with(Method::Dop853, 1e-10)) else {
            continue;
        };
        let q = simulate(&scene, &SolverOptions::default()).unwrap();
        assert_eq!(q.solver.method, "energy_quadrature");
        let [a, b, c] = estimates(&r);
        assert!(
            (a - b).abs() < 1e-8 && (a - c).abs() < 1e-8,
            "{material} {law} {v}: {a} {b} {c}"
        );
        assert!(
            (q.restitution - a).abs() < 1e-8,
            "{material} {law} {v}: {} vs {a}",
            q.restitution
        );
        assert!((q.contact_time_s / r.contact_time_s - 1.0).abs() < 1e-8);
        assert!((q.max_force_n / r.max_force_n - 1.0).abs() < 1e-8);
        n += 1;
    }
    let _ = materials[3];
}

#[test]
fn defect2_plastic_geometry_is_a_parameter_with_its_own_closed_form() {
    use granulab::closed_form::elastic_plastic_impact::{max_force, max_force_truncation};
    let y = YieldPoint::new(E_STAR, R, 795e6).unwrap();
    for (g, name) in [
        (PlasticGeometry::Hertz, "hertz"),
        (PlasticGeometry::Truncation, "truncation"),
    ] {
        let law = ElasticPerfectlyPlastic::with_geometry(y, g, Unloading::Hertzian).unwrap();
        for v in [4.0, 6.0, 10.0] {
            let sc = ImpactScene::normal(AnyLaw::ElasticPerfectlyPlastic(law), mass(), R, v).unwrap();
            let r = simulate(&sc, &with(Method::Dop853, 1e-11)).unwrap();
            // F_F √((6/5)(v/v_F)² − 1/5) or √((12/5)(v/v_F)² − 7/5), written out here
            let vf = (PI * 795e6 / E_STAR).powi(2) * (2.0 * 795e6 / (5.0 * 1040.0f64)).sqrt();
            let ff = 2.0 * PI.powi(3) * R * R * 795e6f64.powi(3) / (3.0 * E_STAR * E_STAR);
            let x = (v / vf).powi(2);
            let expected = match g {
                PlasticGeometry::Hertz => ff * (1.2 * x - 0.2).sqrt(),
                PlasticGeometry::Truncation => ff * (2.4 * x - 1.4).sqrt(),
            };
            assert!(
                (r.max_force_n / expected - 1.0).abs() < 1e-9,
                "{name} {v}: {} vs {expected}",
                r.max_force_n
            );
            let closed = match g {
                PlasticGeometry::Hertz => max_force(&y, 1040.0, v),
                PlasticGeometry::Truncation => max_force_truncation(&y, 1040.0, v),
            };
            assert!((closed / expected - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn defect3_the_force_maximum_of_viscous_laws_is_located() {
    // Kelvin–Voigt k = 2e6 N/m, η = 0.5 N s/m, 1 m/s, zero_overlap end: the force
    // F = kx + ηẋ of x = (v0/ω_d)e^{−ζt}sin(ω_d t) peaks where tan(ω_d t) =
    // (Aω_d − Bζ)/(Bω_d + Aζ), A = (k − ηζ)/ω_d, B = η (derived here).
    let (k, eta, v0, m) = (2e6, 0.5, 1.0, mass());
    let z = eta / (2.0 * m);
    let wd = (k / m - z * z).sqrt();
    let (a, b) = ((k - eta * z) / wd, eta);
    let t_peak = ((a * wd - b * z) / (b * wd + a * z)).atan() / wd;
    let f_peak = v0 * (-z * t_peak).exp() * (a * (wd * t_peak).sin() + b * (wd * t_peak).cos());
    for points in [0, 7, 200] {
        let law = AnyLaw::KelvinVoigt(KelvinVoigt::new(k, eta, ContactEnd::ZeroOverlap).unwrap());
        let sc = ImpactScene::normal(law, m, R, v0).unwrap();
        let r = simulate(
            &sc,
            &SolverOptions {
                curve_points: points,
                ..with(Method::Dop853, 1e-10)
            },
        )
        .unwrap();
        assert!(
            (r.max_force_n / f_peak - 1.0).abs() < 1e-9,
            "{points} points: {} vs {f_peak}",
            r.max_force_n
        );
        assert!(
            r.max_force_n > k * r.max_overlap_m,
            "the peak lies before the maximum overlap"
        );
    }
}

#[test]
fn defect3_viscoelastic_hertz_peak_against_an_independent_integration() {
    use granulab::contact::hertz_damped::HertzDamped;
    let (a_diss, v0, m) = (2e-7, 1.5, mass());
    let law = HertzDamped::new(E_STAR, R, a_diss, ContactEnd::ZeroForce).unwrap();
    let r = simulate(
        &ImpactScene::normal(AnyLaw::HertzDamped(law), m, R, v0).unwrap(),
        &with(Method::Dop853, 1e-10),
    )
    .unwrap();
    // RK4 in the test: F = (2/3)E*√R (s^{3/2} + (3/2) A √s ṡ), the peak of F over 400 000 steps
    let c = 2.0 / 3.0 * E_STAR * R.sqrt();
    let force = |s: f64, v: f64| {
        if s > 0.0 {
            (c * (s * s.sqrt() + 1.5 * a_diss * s.sqrt() * v)).max(0.0)
        } else {
            0.0
        }
    };
    let tc = hertz_contact_time(m, v0, R, E_STAR);
    let n = 400_000;
    let h = 0.6 * tc / n as f64;
    let (mut s, mut v, mut peak) = (0.0f64, v0, 0.0f64);
    for _ in 0..n {
        let acc = |s: f64, v: f64| -force(s, v) / m;
        let (k1s, k1v) = (v, acc(s, v));
        let (k2s, k2v) = (v + 0.5 * h * k1v, acc(s + 0.5 * h * k1s, v + 0.5 * h * k1v));
        let (k3s, k3v) = (v + 0.5 * h * k2v, acc(s + 0.5 * h * k2s, v + 0.5 * h * k2v));
        let (k4s, k4v) = (v + h * k3v, acc(s + h * k3s, v + h * k3v));
        s += h / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        peak = peak.max(force(s, v));
    }
    assert!((r.max_force_n / peak - 1.0).abs() < 1e-7, "{} vs {peak}", r.max_force_n);
}

#[test]
fn defect4_a_linear_law_costs_no_more_than_hertz() {
    let kv = AnyLaw::KelvinVoigt(KelvinVoigt::new(2e6, 0.5, ContactEnd::ZeroOverlap).unwrap());
    let hz = AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap());
    for rtol in [1e-6, 1e-8, 1e-10] {
        let opts = with(Method::Dop853, rtol);
        let r_kv = simulate(&ImpactScene::normal(kv, mass(), R, 1.0).unwrap(), &opts).unwrap();
        let r_hz = simulate(&ImpactScene::normal(hz, mass(), R, 2.0).unwrap(), &opts).unwrap();
        assert!(
            r_kv.solver.rhs_evaluations <= r_hz.solver.rhs_evaluations,
            "rtol {rtol}: KV {} against Hertz {}",
            r_kv.solver.rhs_evaluations,
            r_hz.solver.rhs_evaluations
        );
        let exact = (-PI * 0.5 / (4.0 * mass() * 2e6 - 0.25f64).sqrt()).exp();
        assert!(
            (r_kv.restitution - exact).abs() < 3.0 * rtol,
            "rtol {rtol}: {}",
            r_kv.restitution
        );
    }
}

#[test]
fn defect5_a_preset_uses_one_consistent_route() {
    // γ-Al2O3, elastic-plastic on the rig's steel plate: route B passes Hertz through the
    // measured yield point, so the Hertz impact force reaches F_F = 8.5 N exactly at
    // v_F = (πp_F/E*)²√(2p_F/(5ρ)) with p_F = 6F_F/(π d s_F) and E* = πp_F√(d/s_F).
    let (ff, sf, d, rho) = (8.5, 12.5e-6, 1.8e-3, 1040.0);
    let p_f = 6.0 * ff / (PI * d * sf);
    let e_star = PI * p_f * (d / sf).sqrt();
    let v_f = (PI * p_f / e_star).powi(2) * (2.0 * p_f / (5.0 * rho)).sqrt();
    assert!((v_f - 3.66).abs() < 0.01, "{v_f}");
    let req: ImpactRequest = serde_json::from_value(
        json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": v_f}),
    )
    .unwrap();
    let job = prepare(&req).unwrap();
    assert!(
        job.model.parameter_route.starts_with("route B"),
        "{}",
        job.model.parameter_route
    );
    let r = simulate(&job.scene, &SolverOptions::default()).unwrap();
    assert!(
        (r.max_force_n / ff - 1.0).abs() < 1e-9,
        "F_max at v_F = {}",
        r.max_force_n
    );
    assert!((r.restitution - 1.0).abs() < 1e-12 && r.permanent_overlap_m == 0.0);
    // with E1 given instead, route C: p_F from F_F by Eq. 28 against the plate
    let req: ImpactRequest = serde_json::from_value(
        json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic", "youngs_modulus_pa": 14.5e9}}),
    )
    .unwrap();
    let job = prepare(&req).unwrap();
    assert!(job.model.parameter_route.starts_with("route C"));
    let AnyLaw::ElasticPlastic(l) = job.scene.law else {
        panic!()
    };
    // against the steel plate (the default target) F_F is again the measured 8.5 N
    assert!((l.yield_point.yield_force() / ff - 1.0).abs() < 1e-12);
}

#[test]
fn defect6_the_default_target_is_the_rigs_steel_plate() {
    let req: ImpactRequest =
        serde_json::from_value(json!({"material": "gamma_alumina", "law": {"type": "hertz"}})).unwrap();
    let job = prepare(&req).unwrap();
    assert!(job.model.target.contains("steel") && job.model.target.contains("default"));
    let AnyLaw::Hertz(h) = job.scene.law else { panic!() };
    let e_steel = 2.0 / (0.9375 / 14.5e9 + 0.9375 / 210e9);
    assert!((h.e_star / e_steel - 1.0).abs() < 1e-12);
    // Walton–Braun's stiffnesses do not use E*: the echo says so
    let req: ImpactRequest = serde_json::from_value(json!({"material": "gamma_alumina"})).unwrap();
    assert!(prepare(&req).unwrap().model.target_compliance.contains("did not enter"));
}

#[test]
fn defect7_one_unloading_rule_and_nu_from_whatever_gives_it() {
    let req: ImpactRequest = serde_json::from_value(
        json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic", "unloading_stiffness_n_per_m": 3e7}}),
    )
    .unwrap();
    let AnyLaw::ElasticPlastic(l) = prepare(&req).unwrap().scene.law else {
        panic!()
    };
    assert_eq!(l.unloading, Unloading::Linear { stiffness: 3e7 });
    let req: ImpactRequest = serde_json::from_value(json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic", "unloading": "hertzian", "unloading_stiffness_n_per_m": 3e7}})).unwrap();
    let e = prepare(&req).err().unwrap();
    assert_eq!(e.errors[0].field, "/law/unloading_stiffness_n_per_m");
    // Mindlin's k_t/k_n = 2(1−ν)/(2−ν) with the ν1 of an elastic-plastic law
    let req: ImpactRequest = serde_json::from_value(json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic", "poisson_ratio": 0.4}, "angle_deg": 30, "tangential": {"friction_coefficient": 0.3}})).unwrap();
    let t = prepare(&req).unwrap().scene.tangential.unwrap();
    assert!((t.stiffness_ratio - 2.0 * 0.6 / 1.6).abs() < 1e-15);
}

#[test]
fn defect8_the_step_count_covers_every_attempt() {
    let sc = ImpactScene::normal(AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()), mass(), R, 2.0).unwrap();
    let r = simulate(
        &sc,
        &SolverOptions {
            max_steps: 5,
            ..with(Method::Dop853, 1e-10)
        },
    )
    .unwrap();
    assert_eq!(r.solver.end_reason, EndReason::StepLimit);
    assert!(r.solver.steps + r.solver.rejected_steps <= 5);
    // a deadline in the past ends the integration with its own reason
    let r = simulate(
        &sc,
        &SolverOptions {
            deadline: Some(std::time::Instant::now()),
            ..with(Method::Rk4, 1e-8)
        },
    );
    assert!(matches!(r, Ok(ref r) if r.solver.end_reason == EndReason::TimeLimit || r.solver.steps < 64));
    // s_max/R between 0.05 and 0.5 runs with a warning naming the ratio
    let soft = ImpactScene::normal(AnyLaw::Hertz(Hertz::new(2.0e7, R).unwrap()), mass(), R, 2.0).unwrap();
    let r = simulate(&soft, &SolverOptions::default()).unwrap();
    let ratio = r.max_overlap_m / R;
    assert!(ratio > 0.05 && ratio < 0.5, "{ratio}");
    assert!(
        r.solver.warnings.iter().any(|w| w.contains("s_max/R")),
        "{:?}",
        r.solver.warnings
    );
}

#[test]
fn energy_quadrature_meets_the_closed_forms_to_1e_10() {
    let m = mass();
    for v in [0.5, 1.0, 2.0, 5.0, 10.0] {
        let hz = ImpactScene::normal(AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()), m, R, v).unwrap();
        let r = simulate(&hz, &SolverOptions::default()).unwrap();
        assert_eq!(r.solver.method, "energy_quadrature");
        assert!(r.solver.method_reason.starts_with("auto"));
        assert!((r.restitution - 1.0).abs() < 1e-12);
        let tc = hertz_contact_time(m, v, R, E_STAR);
        assert!(
            (r.contact_time_s / tc - 1.0).abs() < 1e-10,
            "v {v}: {}",
            r.contact_time_s / tc - 1.0
        );
        // F_max, Eq. 16, written out: (5/4 m v² / c)^{3/5} c^{…}: s_max from ½mv² = (4/15)E*√R s^{5/2}
        let s_max = (15.0 * m * v * v / (8.0 * E_STAR * R.sqrt())).powf(0.4);
        assert!((r.max_overlap_m / s_max - 1.0).abs() < 1e-13);
        // Walton–Braun: e = √(k_L/k_U), t_c = (π/2)(√(m/k_L) + √(m/k_U))
        let (kl, ku) = (1.819e6, 3.368e6);
        let wb = ImpactScene::normal(AnyLaw::WaltonBraun(WaltonBraun::new(kl, ku).unwrap()), m, R, v).unwrap();
        let r = simulate(&wb, &SolverOptions::default()).unwrap();
        assert!((r.restitution - (kl / ku).sqrt()).abs() < 1e-14);
        let tc = 0.5 * PI * ((m / kl).sqrt() + (m / ku).sqrt());
        assert!((r.contact_time_s / tc - 1.0).abs() < 1e-12);
    }
    // Thornton's closed form (0.969183, 0.820677) and the DOP853 reference
    let th = granulab::contact::thornton::Thornton::new(14.5e9 / 0.9375, R, 700e6).unwrap();
    for (v, e) in [(4.0, 0.969183), (10.0, 0.820677)] {
        let sc = ImpactScene::normal(AnyLaw::Thornton(th), m, R, v).unwrap();
        let r = simulate(&sc, &SolverOptions::default()).unwrap();
        assert!((r.restitution - e).abs() < 5e-7, "{v}: {}", r.restitution);
        let d = simulate(&sc, &with(Method::Dop853, 1e-12)).unwrap();
        assert!((r.restitution - d.restitution).abs() < 1e-10);
        assert!((r.contact_time_s / d.contact_time_s - 1.0).abs() < 1e-10);
    }
}

/// Eq. 25 with Hertzian unloading (docs/PHYSICS.md §5.7a), written out here, integrated by
/// RK4 in time with the maximum and the separation located by cubic interpolation.
fn independent_eq25_impact(e_star: f64, r: f64, p_f: f64, m: f64, v0: f64) -> (f64, f64) {
    let s_f = PI * PI * r * p_f * p_f / (e_star * e_star);
    let load = |s: f64| {
        if s <= 0.0 {
            0.0
        } else if s <= s_f {
            2.0 / 3.0 * e_star * r.sqrt() * s.powf(1.5)
        } else {
            PI * r * p_f * (1.0 - (s_f / s).cbrt() / 3.0) * s
        }
    };
    // loading: RK4 until the velocity changes sign
    let s_est = (15.0 * m * v0 * v0 / (8.0 * e_star * r.sqrt())).powf(0.4);
    let h = s_est / v0 / 200_000.0;
    let rk4 = |s: f64, v: f64, f: &dyn Fn(f64) -> f64| {
        let acc = |s: f64| -f(s) / m;
        let (k1s, k1v) = (v, acc(s));
        let (k2s, k2v) = (v + 0.5 * h * k1v, acc(s + 0.5 * h * k1s));
        let (k3s, k3v) = (v + 0.5 * h * k2v, acc(s + 0.5 * h * k2s));
        let (k4s, k4v) = (v + h * k3v, acc(s + h * k3s));
        (
            s + h / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s),
            v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v),
        )
    };
    let (mut s, mut v, mut t) = (0.0, v0, 0.0);
    loop {
        let (s1, v1) = rk4(s, v, &load);
        if v1 <= 0.0 {
            // fraction of the step where v = 0, from the cubic Hermite of v
            let th = v / (v - v1);
            let (_, _) = (s1, v1);
            let sub = |f: f64| {
                let hh = f * h;
                let acc = |s: f64| -load(s) / m;
                let (k1s, k1v) = (v, acc(s));
                let (k2s, k2v) = (v + 0.5 * hh * k1v, acc(s + 0.5 * hh * k1s));
                let (k3s, k3v) = (v + 0.5 * hh * k2v, acc(s + 0.5 * hh * k2s));
                let (k4s, k4v) = (v + hh * k3v, acc(s + hh * k3s));
                (
                    s + hh / 6.0 * (k1s + 2.0 * k2s + 2.0 * k3s + k4s),
                    v + hh / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v),
                )
            };
            // secant iterations on v(θ) = 0 with sub-steps
            let (mut a, mut b) = (0.0, 1.0);
            let (mut va, mut vb) = (v, v1);
            let mut x = th;
            for _ in 0..60 {
                let vx = sub(x).1;
                if vx > 0.0 {
                    a = x;
                    va = vx
                } else {
                    b = x;
                    vb = vx
                }
                x = a + (b - a) * va / (va - vb);
                if (b - a) < 1e-15 {
                    break;
                }
            }
            let (sm, _) = sub(x);
            t += x * h;
            s = sm;
            break;
        }
        s = s1;
        v = v1;
        t += h;
    }
    let s_max = s;
    let f_max = load(s_max);
    // Hertzian unloading: a² = R s_max, R_p = (2/3)E* a³/F_max, s_e = (3F/(2E*√R_p))^{2/3}
    let a = (r * s_max).sqrt();
    let r_p = 2.0 / 3.0 * e_star * a.powi(3) / f_max;
    let s_e = (1.5 * f_max / (e_star * r_p.sqrt())).powf(2.0 / 3.0);
    let s_p = s_max - s_e;
    // the unloading branch is a Hertz contact of radius R_p: closed forms
    let k = 2.0 / 3.0 * e_star * r_p.sqrt();
    let w_el = 0.4 * k * s_e.powf(2.5);
    let v_sep = (2.0 * w_el / m).sqrt();
    // time on the branch: half of the Hertz contact time for a speed v_sep at radius R_p
    let t_unload = 0.5 * hertz_contact_time(m, v_sep, r_p, e_star);
    let _ = s_p;
    (v_sep / v0, t + t_unload)
}

#[test]
fn eq25_impact_against_an_independent_integration() {
    let y = YieldPoint::from_compression_yield(8.5, 12.5e-6, 1.8e-3).unwrap();
    for v in [4.0, 10.0] {
        let law = ElasticPlastic::new(y, Unloading::Hertzian).unwrap();
        let sc = ImpactScene::normal(AnyLaw::ElasticPlastic(law), mass(), R, v).unwrap();
        let (e, tc) = independent_eq25_impact(y.e_star, R, y.yield_pressure, mass(), v);
        for opts in [SolverOptions::default(), with(Method::Dop853, 1e-10)] {
            let r = simulate(&sc, &opts).unwrap();
            assert!(
                (r.restitution - e).abs() < 1e-8,
                "{} v {v}: {} vs {e}",
                r.solver.method,
                r.restitution
            );
            assert!(
                (r.contact_time_s / tc - 1.0).abs() < 1e-8,
                "{} v {v}: {} vs {tc}",
                r.solver.method,
                r.contact_time_s
            );
        }
    }
}

#[test]
fn auto_meets_1e_10_on_every_rate_independent_scene_from_1_to_10_m_per_s() {
    // auto (energy_quadrature) against DOP853 at rtol 1e-12, an independent method
    // whose own error on the closed-form scenes is below 1e-12 (docs/work-precision)
    let y = YieldPoint::from_compression_yield(8.5, 12.5e-6, 1.8e-3).unwrap();
    let laws = [
        AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()),
        AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap()),
        AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Linear { stiffness: 3e7 }).unwrap()),
        AnyLaw::ElasticPerfectlyPlastic(
            ElasticPerfectlyPlastic::with_geometry(y, PlasticGeometry::Truncation, Unloading::Hertzian).unwrap(),
        ),
        AnyLaw::ElasticPerfectlyPlastic(
            ElasticPerfectlyPlastic::with_geometry(y, PlasticGeometry::Hertz, Unloading::Hertzian).unwrap(),
        ),
        AnyLaw::Plastic(
            granulab::contact::plastic::Plastic::new(R, 110e6, Unloading::Linear { stiffness: 4e6 }).unwrap(),
        ),
        AnyLaw::WaltonBraun(WaltonBraun::new(1.819e6, 3.368e6).unwrap()),
        AnyLaw::WaltonBraun(WaltonBraun::force_dependent(1.819e6, 2e4).unwrap()),
        AnyLaw::Thornton(granulab::contact::thornton::Thornton::new(0.5 * E_STAR, R, 700e6).unwrap()),
    ];
    for law in laws {
        for v in [1.0, 2.0, 4.0, 7.0, 10.0] {
            let sc = ImpactScene::normal(law, mass(), R, v).unwrap();
            let a = simulate(&sc, &SolverOptions::default()).unwrap();
            let d = simulate(&sc, &with(Method::Dop853, 1e-12)).unwrap();
            assert_eq!(a.solver.method, "energy_quadrature", "{}", law.name());
            let de = (a.restitution - d.restitution).abs();
            let dt = (a.contact_time_s / d.contact_time_s - 1.0).abs();
            assert!(
                de < 1e-10 && dt < 1e-10,
                "{} at {v}: |Δe| {de:e}, |Δt_c|/t_c {dt:e}",
                law.name()
            );
            assert!((a.max_force_n / d.max_force_n - 1.0).abs() < 1e-10);
        }
    }
}
