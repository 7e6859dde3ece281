//! The curves of energy_quadrature, sampled in its own variable φ (s = s_max sin²φ): every
//! point on the exact Hertz trajectory, t(s) = (s_max/v) ∫₀^{s/s_max} dξ/√(1 − ξ^{5/2})
//! (the energy balance ½m ṡ² = ½m v² − (4/15)E*... written out; integrated here by a
//! composite Simpson rule of the test's own), and the kinked laws' curves on their laws.

use granulab::contact::elastic_perfectly_plastic::ElasticPerfectlyPlastic;
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::contact::plastic::Plastic;
use granulab::contact::power_law_plastic::{PowerLawPlastic, PowerUnloading};
use granulab::contact::unloading::Unloading;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::yield_point::YieldPoint;
use granulab::contact::{AnyLaw, History, Kinematics, NormalLaw};
use granulab::impact::{ImpactScene, MethodChoice, SolverOptions, simulate};

mod common;
use common::{E_STAR, R};

/// (s_max/v) ∫₀^{x} dξ/√(1 − ξ^{5/2}) with ξ = sin²θ, by Simpson over 4000 intervals.
fn hertz_time(x: f64, s_max: f64, v: f64) -> f64 {
    let theta = x.clamp(0.0, 1.0).sqrt().asin();
    let n = 4000;
    let h = theta / n as f64;
    let f = |th: f64| {
        let (s, c) = th.sin_cos();
        let d = 1.0 - s.powi(5);
        if d <= 0.0 {
            2.0 / 2.5f64.sqrt()
        } else {
            2.0 * s * c / d.sqrt()
        }
    };
    let mut sum = f(0.0) + f(theta);
    for i in 1..n {
        sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h);
    }
    s_max / v * sum * h / 3.0
}

fn options(points: usize) -> SolverOptions {
    SolverOptions {
        method: MethodChoice::EnergyQuadrature,
        curve_points: points,
        ..Default::default()
    }
}

#[test]
fn hertz_curve_points_lie_on_the_exact_trajectory() {
    let (m, v) = (sphere_mass(2.0 * R, 1040.0), 2.0);
    let scene = ImpactScene::normal(AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()), m, R, v).unwrap();
    for points in [7, 200, 201, 1000] {
        let r = simulate(&scene, &options(points)).unwrap();
        let c = r.curve.as_ref().unwrap();
        let (s_max, tc) = (r.max_overlap_m, r.contact_time_s);
        assert_eq!(c.time_s.len(), points);
        assert_eq!(c.time_s[0], 0.0);
        assert!((c.time_s[points - 1] - tc).abs() < 1e-15 * tc);
        assert!(c.time_s.windows(2).all(|w| w[1] > w[0]), "times increase");
        let hz = Hertz::new(E_STAR, R).unwrap();
        let half = points.div_ceil(2);
        for (i, (&t, &s)) in c.time_s.iter().zip(&c.overlap_m).enumerate() {
            let loading = hertz_time(s / s_max, s_max, v);
            let exact = if i < half { loading } else { tc - loading };
            assert!(
                (t - exact).abs() < 1e-11 * tc,
                "{points} points, #{i}: t {t} vs {exact}"
            );
            assert!((c.force_n[i] - hz.force_at(s)).abs() <= 1e-12 * r.max_force_n);
        }
        assert!(
            (c.overlap_m[half - 1] - s_max).abs() < 1e-15 * s_max,
            "the maximum is a point"
        );
    }
}

#[test]
fn kinked_law_curves_follow_the_law_on_both_branches() {
    let y = YieldPoint::new(E_STAR, R, 700e6).unwrap();
    let law = AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap());
    let scene = ImpactScene::normal(law, sphere_mass(2.0 * R, 1040.0), R, 5.0).unwrap();
    let r = simulate(&scene, &options(200)).unwrap();
    let c = r.curve.as_ref().unwrap();
    assert_eq!(c.time_s.len(), 200);
    assert!(c.time_s.windows(2).all(|w| w[1] > w[0]));
    assert!((c.time_s[199] - r.contact_time_s).abs() < 1e-15 * r.contact_time_s);
    let mut h = History::default();
    law.advance(&Kinematics::moving(r.max_overlap_m, -0.0), &mut h);
    for i in 0..200 {
        let s = c.overlap_m[i];
        let f = if i < 100 {
            law.force(&Kinematics::at(s), &History::default())
        } else {
            law.force(&Kinematics::moving(s, -1.0), &h)
        };
        assert!((c.force_n[i] - f).abs() <= 1e-12 * r.max_force_n, "#{i}");
    }
    // the overlap rises to s_max and falls to the permanent overlap
    assert!((c.overlap_m[99] - r.max_overlap_m).abs() < 1e-15 * r.max_overlap_m);
    assert!((c.overlap_m[199] - r.permanent_overlap_m).abs() < 1e-12 * r.max_overlap_m);
}

/// The overlaps s(t_i) at the given times by RK4 on m s̈ = −F(s, ṡ, history) (the history
/// advanced after every step), at most `t_end/steps` a step, landing on each t_i.
fn rk4_overlaps(law: &AnyLaw, m: f64, v0: f64, times: &[f64], steps: f64) -> Vec<f64> {
    let dt_max = times[times.len() - 1] / steps;
    let mut h = History::default();
    let (mut s, mut v, mut t) = (0.0f64, v0, 0.0f64);
    let acc = |s: f64, v: f64, h: &History| -law.force(&Kinematics::moving(s, v), h) / m;
    let mut out = Vec::with_capacity(times.len());
    for &ti in times {
        let k = ((ti - t) / dt_max).ceil().max(1.0) as usize;
        let dt = (ti - t) / k as f64;
        for _ in 0..k {
            let (s1, v1) = (s, v);
            let a1 = acc(s1, v1, &h);
            let (s2, v2) = (s + 0.5 * dt * v1, v + 0.5 * dt * a1);
            let a2 = acc(s2, v2, &h);
            let (s3, v3) = (s + 0.5 * dt * v2, v + 0.5 * dt * a2);
            let a3 = acc(s3, v3, &h);
            let (s4, v4) = (s + dt * v3, v + dt * a3);
            let a4 = acc(s4, v4, &h);
            s += dt / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
            v += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
            law.advance(&Kinematics::moving(s, v), &mut h);
        }
        t = ti;
        out.push(s);
    }
    out
}

#[test]
fn rate_independent_law_curves_follow_an_independent_time_integration() {
    // Every rate-independent law's 200-point curve against the test's own RK4 in time
    // (2·10⁵ steps a contact; it agrees to 2e-13 s_max): the overlap at each of the curve's
    // times within 1e-11 s_max (times 3e-8 late, what 12 nodes a branch leave, show as
    // 2e-8 to 9e-8 s_max here), and the force on the law's branch at the curve's overlap.
    let y = YieldPoint::new(E_STAR, R, 700e6).unwrap();
    let laws = [
        ("hertz", AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap())),
        (
            "elastic_plastic",
            AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap()),
        ),
        (
            "elastic_perfectly_plastic",
            AnyLaw::ElasticPerfectlyPlastic(ElasticPerfectlyPlastic::new(y, Unloading::Hertzian).unwrap()),
        ),
        (
            "plastic, linear unloading",
            AnyLaw::Plastic(Plastic::new(R, 110e6, Unloading::Linear { stiffness: 4e6 }).unwrap()),
        ),
        (
            "walton_braun",
            AnyLaw::WaltonBraun(WaltonBraun::new(1.819e6, 3.368e6).unwrap()),
        ),
        (
            "power-law plastic, Hertzian unloading",
            AnyLaw::PowerLawPlastic(
                PowerLawPlastic::new(
                    R,
                    110e6,
                    1.3,
                    PowerUnloading::Hertzian {
                        e_star: E_STAR,
                        modulus_exponent: 0.0,
                    },
                )
                .unwrap(),
            ),
        ),
    ];
    let m = sphere_mass(2.0 * R, 1040.0);
    for (name, law) in laws {
        let v = 5.0;
        let scene = ImpactScene::normal(law, m, R, v).unwrap();
        let r = simulate(&scene, &options(200)).unwrap();
        assert_eq!(r.solver.method, "energy_quadrature", "{name}");
        let c = r.curve.as_ref().unwrap();
        assert!(c.time_s.windows(2).all(|w| w[1] > w[0]), "{name}: times increase");
        let rk4 = rk4_overlaps(&law, m, v, &c.time_s, 2e5);
        let mut h = History::default();
        law.advance(&Kinematics::moving(r.max_overlap_m, -0.0), &mut h);
        for (i, (&s, &expected)) in c.overlap_m.iter().zip(&rk4).enumerate() {
            assert!(
                (s - expected).abs() < 1e-11 * r.max_overlap_m,
                "{name} #{i}: s {s} vs RK4 {expected} (t = {})",
                c.time_s[i]
            );
            let f = if i < 100 {
                law.force(&Kinematics::at(s), &History::default())
            } else {
                law.force(&Kinematics::moving(s, -1.0), &h)
            };
            assert!((c.force_n[i] - f).abs() <= 1e-12 * r.max_force_n, "{name} #{i}");
        }
    }
}
