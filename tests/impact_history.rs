//! The impact engine beyond one virgin contact: the contact's history out and back in
//! (a second impact on the dent), gravity and a starting gap with the exact ends, a
//! spinning granule, and the approach and rebound flights recorded on request — each
//! asserted against an independent value.

mod common;

use common::impact::{hertz_contact_time, mass, request, with};
use common::{E_STAR, R};
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::hertz::Hertz;
use granulab::contact::tangential::CundallStrack;
use granulab::contact::unloading::Unloading;
use granulab::contact::yield_point::YieldPoint;
use granulab::contact::{AnyLaw, History, Kinematics, NormalLaw};
use granulab::impact::{ImpactScene, SolverOptions, simulate};
use granulab::numerics::ode::Method;
use serde_json::json;

#[test]
fn history_in_and_out() {
    let y = YieldPoint::from_compression_yield(8.5, 12.5e-6, 1.8e-3).unwrap();
    let law = AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap());
    let first = ImpactScene::normal(law, mass(), R, 6.0).unwrap();
    let r1 = simulate(&first, &SolverOptions::default()).unwrap();
    let h = r1.history_after.unwrap();
    assert!(h.permanent_overlap_m > 0.0 && (h.max_overlap_m - r1.max_overlap_m).abs() < 1e-18);
    // the same granule hit again at a lower speed reloads elastically along the unloading
    // curve, a Hertz contact of radius R_p from the dent: e = 1 and t_c from Eq. 17
    let mut hist = History::default();
    law.advance(&Kinematics::moving(h.max_overlap_m, 1.0), &mut hist);
    law.advance(&Kinematics::moving(h.max_overlap_m, -0.0), &mut hist);
    let r_p = hist.unloading.radius();
    for v in [2.0, 4.0] {
        let again = ImpactScene {
            initial_history: hist,
            ..ImpactScene::normal(law, mass(), R, v).unwrap()
        };
        for opts in [SolverOptions::default(), with(Method::Dop853, 1e-10)] {
            let r = simulate(&again, &opts).unwrap();
            assert!(
                (r.restitution - 1.0).abs() < 3e-10,
                "{} v {v}: {}",
                r.solver.method,
                r.restitution
            );
            let tc = hertz_contact_time(mass(), v, r_p, y.e_star);
            assert!(
                (r.contact_time_s / tc - 1.0).abs() < 3e-9,
                "{} v {v}: {} vs {tc}",
                r.solver.method,
                r.contact_time_s
            );
            assert!(r.max_overlap_m < h.max_overlap_m);
            assert_eq!(r.permanent_overlap_m, h.permanent_overlap_m);
        }
    }
    // above the previous maximum, plastic flow resumes: a smaller loss than a virgin
    // granule at the same speed, and a deeper dent
    let again = ImpactScene {
        initial_history: hist,
        ..ImpactScene::normal(law, mass(), R, 8.0).unwrap()
    };
    let r = simulate(&again, &SolverOptions::default()).unwrap();
    let d = simulate(&again, &with(Method::Dop853, 1e-10)).unwrap();
    let virgin = simulate(
        &ImpactScene::normal(law, mass(), R, 8.0).unwrap(),
        &SolverOptions::default(),
    )
    .unwrap();
    assert!(r.restitution < 1.0 && r.restitution > virgin.restitution);
    assert!(r.permanent_overlap_m > h.permanent_overlap_m);
    assert!(
        (r.restitution - d.restitution).abs() < 1e-8,
        "{} vs {}",
        r.restitution,
        d.restitution
    );
    assert!((r.contact_time_s / d.contact_time_s - 1.0).abs() < 1e-8);
    // through the API
    let (scene, _) = request(
        json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 3.0, "prior_max_overlap_m": 1.2e-5}),
    );
    assert_eq!(scene.initial_history.max_overlap, 1.2e-5);
}

#[test]
fn gravity_and_a_starting_gap_keep_the_exact_ends() {
    let y = YieldPoint::from_compression_yield(8.5, 12.5e-6, 1.8e-3).unwrap();
    let law = AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap());
    // an absurd gravity (1e5 g) so that it shows at the 1e-6 level
    let g = 9.81e5;
    let sc = ImpactScene {
        normal_gravity: g,
        initial_gap: 1e-5,
        ..ImpactScene::normal(law, mass(), R, 4.0).unwrap()
    };
    let q = simulate(&sc, &SolverOptions::default()).unwrap();
    let d = simulate(&sc, &with(Method::Dop853, 1e-11)).unwrap();
    assert_eq!(q.solver.method, "energy_quadrature");
    assert!(
        (q.restitution - d.restitution).abs() < 1e-9,
        "{} vs {}",
        q.restitution,
        d.restitution
    );
    assert!((q.contact_time_s / d.contact_time_s - 1.0).abs() < 1e-9);
    assert!((q.impact_energy_j / (0.5 * mass() * (16.0 + 2.0 * g * 1e-5)) - 1.0).abs() < 1e-14);
    // and the integrator keeps its analytic ends (a few hundred evaluations, not thousands)
    assert!(d.solver.rhs_evaluations < 1500, "{}", d.solver.rhs_evaluations);
    // without gravity the same granule rebounds faster
    let free = simulate(
        &ImpactScene::normal(law, mass(), R, (16.0f64 + 2.0 * g * 1e-5).sqrt()).unwrap(),
        &SolverOptions::default(),
    )
    .unwrap();
    assert!(free.rebound_velocity_m_per_s > q.rebound_velocity_m_per_s);
}

#[test]
fn a_spinning_granule_hitting_a_wall_normally() {
    // The DEM verification case: a sphere spinning at ω0 hits a wall normally, sliding
    // throughout (small μ): the friction impulse μJ_n, J_n = m v (1 + e), slows the spin
    // by R μ J_n / I and gives the centre a tangential speed μ v (1 + e) (derived here).
    let hz = AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap());
    let (m, v, omega0, mu) = (mass(), 1.0, 500.0, 0.05);
    let mut sc = ImpactScene::normal(hz, m, R, v)
        .unwrap()
        .oblique(0.0, CundallStrack::new(mu, 0.857).unwrap())
        .unwrap();
    sc.spin = omega0;
    assert!(sc.is_oblique());
    let r = simulate(&sc, &with(Method::Dop853, 1e-10)).unwrap();
    let t = r.tangential.unwrap();
    assert!(t.sliding_throughout);
    assert!(t.tangential_restitution.is_none());
    let j_n = m * v * (1.0 + r.restitution);
    let inertia = 0.4 * m * R * R;
    assert!(
        (t.angular_velocity_rad_per_s - (omega0 - R * mu * j_n / inertia)).abs() < 1e-6 * omega0,
        "{}",
        t.angular_velocity_rad_per_s
    );
    // a positive (rolling-sense) spin drives the granule forward, like topspin: the
    // contact point slides backwards at Rω and the friction on the granule points forward
    assert!((t.tangential_rebound_velocity_m_per_s - mu * j_n / m).abs() < 1e-9);
    assert!((r.restitution - 1.0).abs() < 1e-8);
}

#[test]
fn approach_and_rebound_recorded_on_request() {
    // a drop from 2 mm above the plate at 1 m/s with gravity, through the API
    let (scene, opts) = request(
        json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 1.0,
        "initial_gap_m": 2e-3, "gravity_m_per_s2": 9.81, "record_flight": {"rebound_time_s": 0.01, "points": 21}}),
    );
    for o in [
        opts,
        SolverOptions {
            method: Method::Dop853.into(),
            rtol: 1e-10,
            ..opts
        },
    ] {
        let r = simulate(&scene, &o).unwrap();
        let f = r.flight.as_ref().unwrap();
        // free fall: v_c = √(v0² + 2 g h), reached at t = (v_c − v0)/g
        let v_c = (1.0f64 + 2.0 * 9.81 * 2e-3).sqrt();
        let t_c = (v_c - 1.0) / 9.81;
        assert!((f.approach.time_s[20] - t_c).abs() < 1e-12 * t_c.max(1.0) + 1e-15);
        assert!(f.approach.height_m[20].abs() < 1e-15 && (f.approach.velocity_m_per_s[20] + v_c).abs() < 1e-12);
        assert!((r.impact_energy_j / (0.5 * scene.mass * v_c * v_c) - 1.0).abs() < 1e-12);
        // the rebound starts at separation with the rebound speed and decelerates by g
        assert!((f.rebound.velocity_m_per_s[0] - r.rebound_velocity_m_per_s).abs() < 1e-15);
        assert!(
            (f.rebound.time_s[0] - (t_c + r.contact_time_s)).abs() < 1e-9 * t_c,
            "{} vs {}",
            f.rebound.time_s[0],
            t_c + r.contact_time_s
        );
        let v_end = r.rebound_velocity_m_per_s - 9.81 * 0.01;
        assert!((f.rebound.velocity_m_per_s[20] - v_end).abs() < 1e-12);
        assert_eq!(f.rebound.time_s.len(), 21);
    }
}
