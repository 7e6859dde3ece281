//! Force laws of the core: closed-form works against adaptive quadrature (1e-9 relative),
//! stiffness against the numerical derivative of the force, continuity at yield.

use granulab::closed_form::works;
use granulab::contact::elastic_perfectly_plastic::{ElasticPerfectlyPlastic, PlasticGeometry};
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::hertz::Hertz;
use granulab::contact::kelvin_voigt::KelvinVoigt;
use granulab::contact::plastic::Plastic;
use granulab::contact::unloading::Unloading;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::yield_point::YieldPoint;
use granulab::contact::{Compressed, ContactEnd, History, Kinematics, NormalLaw};
use granulab::math::{PI, rel_diff};
use granulab::numerics::quadrature::integrate;

mod common;
use common::all_laws;

const D: f64 = 1.8e-3;
const R: f64 = 0.9e-3;
const E_STAR: f64 = 2.0 * 14.5e9 / (1.0 - 0.0625);

fn quad(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    integrate(f, a, b, 1e-14, 0.0).value
}

fn yield_point() -> YieldPoint {
    YieldPoint::new(E_STAR, R, 700e6).unwrap()
}

#[test]
fn hertz_work_eq12_and_eq10_equal_quadrature() {
    let h = Hertz::new(E_STAR, R).unwrap();
    for s in [1e-7, 3e-6, 2.5e-5] {
        let q = quad(|x| h.force_at(x), 0.0, s);
        assert!(rel_diff(h.work_to(s), q) < 1e-9);
        assert!(rel_diff(works::hertz_work_point(E_STAR, R, s), q) < 1e-9);
        assert!(rel_diff(h.work_to(s), 0.4 * h.force_at(s) * s) < 1e-12);
        // compression (Eq. 10, total displacement)
        let c = Compressed(h);
        let qc = quad(|x| c.force(&Kinematics::at(x), &History::default()), 0.0, s);
        assert!(rel_diff(works::hertz_work_compression(E_STAR, D, s), qc) < 1e-9, "{s}");
        // Eq. 10 explicitly: F = (1/6)E*√d s^{3/2}
        let f = c.force(&Kinematics::at(s), &History::default());
        assert!(rel_diff(f, E_STAR * D.sqrt() * s.powf(1.5) / 6.0) < 1e-12);
    }
}

#[test]
fn elastic_plastic_works_eq38_eq39_equal_quadrature() {
    let law = Compressed(ElasticPlastic::new(yield_point(), Unloading::Hertzian).unwrap());
    let y = yield_point();
    let sf = 2.0 * y.yield_overlap(); // total
    let f = |x: f64| law.force(&Kinematics::at(x), &History::default());
    // Eq. 38 at s_F: (1/15)E*√d s_F^{5/2} = (2/5)F_F s_F
    let w_elel = works::hertz_work_compression(E_STAR, D, sf);
    assert!(rel_diff(w_elel, quad(f, 0.0, sf)) < 1e-9);
    assert!(rel_diff(w_elel, 0.4 * y.yield_force() * sf) < 1e-12);
    for s in [1.01 * sf, 2.0 * sf, 7.0 * sf, 40.0 * sf] {
        let closed = works::elastic_plastic_work_compression(y.yield_pressure, D, sf, s);
        assert!(rel_diff(closed, quad(f, sf, s)) < 1e-9, "Eq. 39 at s = {s}");
        // point-contact loading work of the law: W_wgw(s) = 2 W_point(s/2)
        let point = law.point_law();
        assert!(rel_diff(2.0 * point.loading_work(0.5 * s), quad(f, 0.0, s)) < 1e-9);
        // Eq. 32: F = πR1 p_F κ_A s/2
        let kappa = 1.0 - (sf / s).cbrt() / 3.0;
        assert!(rel_diff(f(s), PI * R * y.yield_pressure * kappa * s / 2.0) < 1e-12);
    }
}

#[test]
fn plastic_work_eq40_and_eq35() {
    let p = Compressed(Plastic::new(R, 112e6, Unloading::Rigid).unwrap());
    let f = |x: f64| p.force(&Kinematics::at(x), &History::default());
    for s in [1e-6, 4e-5, 6.6e-5] {
        assert!(rel_diff(f(s), PI * R * 112e6 * s) < 1e-12, "Eq. 35");
        assert!(rel_diff(works::plastic_work_compression(112e6, R, s), quad(f, 0.0, s)) < 1e-9);
        assert!(rel_diff(works::plastic_work_compression(112e6, R, s), 0.5 * f(s) * s) < 1e-12);
        // Eq. 36: k = πR1 p_F
        assert!(rel_diff(p.stiffness(&Kinematics::at(s), &History::default()), PI * R * 112e6) < 1e-12);
    }
}

#[test]
fn corrected_eq42_equals_quadrature_of_eq41_both_forms() {
    let y = yield_point();
    let sf = 2.0 * y.yield_overlap();
    // p_F from Eq. 26 in compression with these E*, s_F, d: identical to y.yield_pressure
    let p_f = YieldPoint::yield_pressure_route_a(E_STAR, sf, D);
    assert!(rel_diff(p_f, y.yield_pressure) < 1e-12);
    let printed = |x: f64| works::elastic_perfectly_plastic_force_as_printed(E_STAR, D, sf, x);
    let law = Compressed(ElasticPerfectlyPlastic::new(y, Unloading::Hertzian).unwrap());
    let cont = |x: f64| law.force(&Kinematics::at(x), &History::default());
    for s in [1.5 * sf, 3.0 * sf, 10.0 * sf] {
        let w = works::elastic_perfectly_plastic_work_as_printed(E_STAR, D, sf, s);
        let q = quad(printed, 0.0, sf) + quad(printed, sf, s);
        assert!(rel_diff(w, q) < 1e-9, "as printed");
        let w = works::elastic_perfectly_plastic_work(E_STAR, D, sf, s);
        let q = quad(cont, 0.0, sf) + quad(cont, sf, s);
        assert!(rel_diff(w, q) < 1e-9, "continuous");
        // compression slope πR1 p_F per total displacement (Eq. 41)
        assert!(rel_diff(cont(s) - y.yield_force(), PI * R * y.yield_pressure * (s - sf)) < 1e-12);
    }
}

#[test]
fn unloading_released_work_equals_quadrature() {
    let y = yield_point();
    for unloading in [Unloading::Hertzian, Unloading::Linear { stiffness: 6e6 }] {
        let law = ElasticPlastic::new(y, unloading).unwrap();
        let mut h = History::default();
        let s_max = 8.0 * law.yield_overlap();
        law.advance(&Kinematics::at(s_max), &mut h);
        let f = |x: f64| law.force(&Kinematics::moving(x, -1.0), &h);
        let q = quad(f, h.plastic_overlap, s_max);
        assert!(rel_diff(law.unloading.released_work(&h), q) < 1e-9, "{unloading:?}");
        assert!(h.plastic_overlap > 0.0 && h.plastic_overlap < s_max);
        // the unloading curve starts at the maximum force
        assert!(rel_diff(f(s_max * (1.0 - 1e-15)), law.loading_force(s_max)) < 1e-9);
        // loading work of the law
        let ql = quad(|x| law.loading_force(x), 0.0, law.yield_overlap())
            + quad(|x| law.loading_force(x), law.yield_overlap(), s_max);
        assert!(rel_diff(law.loading_work(s_max), ql) < 1e-9);
    }
    // Hertzian unloading radius R_p = (2/3)E* a³/F (docs/PHYSICS.md §5.7a), a² = R s_max
    let law = ElasticPlastic::new(y, Unloading::Hertzian).unwrap();
    let mut h = History::default();
    let s_max = 5.0 * law.yield_overlap();
    law.advance(&Kinematics::at(s_max), &mut h);
    let a = (R * s_max).sqrt();
    assert!(
        rel_diff(
            h.unloading.radius(),
            2.0 / 3.0 * E_STAR * a.powi(3) / law.loading_force(s_max)
        ) < 1e-12
    );
    assert!(h.unloading.radius() > R);
}

/// dF/ds of `law` against a central difference on the loading curve and, after a
/// maximum at `s_max`, on the unloading curve. `to_total` maps per-contact overlaps of the
/// history to the law's displacement.
fn check_stiffness<L: NormalLaw>(law: &L, s_max: f64, to_total: f64, name: &str) {
    let rate = 0.01;
    let check = |h: &History, s: f64, rate: f64, what: &str| {
        let k = |x: f64| Kinematics::moving(x, rate);
        let step = 1e-6 * s;
        let num = (law.force(&k(s + step), h) - law.force(&k(s - step), h)) / (2.0 * step);
        let ana = law.stiffness(&k(s), h);
        assert!(
            (num - ana).abs() <= 2e-6 * ana.abs().max(1.0),
            "{name} {what} s={s}: numerical {num} analytic {ana}"
        );
    };
    let virgin = History::default();
    for frac in [0.05, 0.3, 0.9] {
        check(&virgin, frac * s_max, rate, "loading");
    }
    let mut h = History::default();
    law.advance(&Kinematics::moving(s_max, -rate), &mut h);
    let perm = to_total * h.plastic_overlap;
    for frac in [0.2, 0.6, 0.95] {
        let s = perm + frac * (s_max - perm);
        if law.force(&Kinematics::moving(s, -rate), &h) > 0.0 && s < s_max * (1.0 - 1e-6) {
            check(&h, s, -rate, "unloading");
        }
    }
}

#[test]
fn stiffness_equals_numerical_derivative_for_every_law_and_branch() {
    for law in all_laws() {
        check_stiffness(&law, 4e-5, 1.0, law.name());
        check_stiffness(&Compressed(law), 8e-5, 2.0, &format!("{} (compression)", law.name()));
    }
}

#[test]
fn force_continuity_at_yield_and_eq31_ratio() {
    let y = yield_point();
    let law = ElasticPlastic::new(y, Unloading::Hertzian).unwrap();
    let sf = law.yield_overlap();
    let below = law.loading_force(sf * (1.0 - 1e-12));
    let above = law.loading_force(sf * (1.0 + 1e-12));
    assert!(rel_diff(below, above) < 1e-10);
    // Eq. 25 = Eq. 6 at s_F exactly, and F_F of Eq. 28
    let hertz = Hertz::new(E_STAR, R).unwrap();
    let eq25 = PI * R * y.yield_pressure * (1.0 - 1.0 / 3.0) * sf;
    assert!(rel_diff(eq25, hertz.force_at(sf)) < 1e-12);
    assert!(rel_diff(eq25, y.yield_force()) < 1e-12);
    // Eq. 31: k_el-pl(s_F)/k_el(s_F) = 7/9
    assert!((y.stiffness_ratio_at_yield() - 7.0 / 9.0).abs() < 1e-12);
    // Eq. 26 and Eq. 29 are consistent with Eq. 27 and Eq. 3
    assert!(rel_diff(y.hertz_pressure_at_yield(), y.yield_pressure) < 1e-12);
    assert!(rel_diff(y.yield_contact_radius(), (1.5 * R * y.yield_force() / E_STAR).cbrt()) < 1e-12);
    // route C inverts Eq. 28
    assert!(
        rel_diff(
            YieldPoint::yield_pressure_route_c(E_STAR, y.yield_force(), R),
            y.yield_pressure
        ) < 1e-12
    );
    // EPP and Thornton are continuous too
    let epp = ElasticPerfectlyPlastic::with_geometry(y, PlasticGeometry::Hertz, Unloading::Hertzian).unwrap();
    assert!(
        rel_diff(
            epp.loading_force(sf * (1.0 - 1e-12)),
            epp.loading_force(sf * (1.0 + 1e-12))
        ) < 1e-10
    );
}

#[test]
fn reloading_below_the_maximum_follows_unloading_and_plastic_flow_resumes_above() {
    let y = yield_point();
    let law = ElasticPlastic::new(y, Unloading::Hertzian).unwrap();
    let sf = law.yield_overlap();
    let mut h = History::default();
    let s1 = 6.0 * sf;
    law.advance(&Kinematics::moving(s1, 1.0), &mut h);
    let sp = h.plastic_overlap;
    // unload to zero force
    law.advance(&Kinematics::moving(sp, -1.0), &mut h);
    assert_eq!(law.force(&Kinematics::moving(sp, -1.0), &h), 0.0);
    // reload: same curve as unloading, below the loading curve
    let s = 0.5 * (sp + s1);
    let reload = law.force(&Kinematics::moving(s, 1.0), &h);
    let unload = law.unloading.force(y.e_star, s, &h);
    assert_eq!(reload, unload);
    assert!(reload < law.loading_force(s));
    // beyond the maximum, the loading law again
    let s2 = 1.5 * s1;
    law.advance(&Kinematics::moving(s2, 1.0), &mut h);
    assert_eq!(law.force(&Kinematics::moving(s2, 1.0), &h), law.loading_force(s2));
    assert!(h.plastic_overlap > sp);
}

#[test]
fn walton_braun_rejects_energy_creating_unloading_and_contact_ends() {
    assert!(WaltonBraun::new(2e6, 1e6).is_err());
    let e = ElasticPlastic::new(yield_point(), Unloading::Linear { stiffness: 1.0 }).unwrap_err();
    assert_eq!(e.parameter, "unloading_stiffness_n_per_m");
    assert!(e.allowed.contains(">="));
    let kv = KelvinVoigt::new(1e6, 10.0, ContactEnd::ZeroOverlap).unwrap();
    // zero_overlap end allows tension
    assert!(kv.force(&Kinematics::moving(1e-7, -1.0), &History::default()) < 0.0);
    let kv = KelvinVoigt::new(1e6, 10.0, ContactEnd::ZeroForce).unwrap();
    assert_eq!(kv.force(&Kinematics::moving(1e-7, -1.0), &History::default()), 0.0);
}
