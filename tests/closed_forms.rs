//! Closed forms of the paper checked against independent computations: quadrature of
//! their defining integrals, energy balances, and the numbers of docs/PHYSICS.md.

use granulab::closed_form::{drag, elastic_plastic_impact, hertz_impact, restitution, waves};
use granulab::contact::elastic_perfectly_plastic::{ElasticPerfectlyPlastic, PlasticGeometry};
use granulab::contact::geometry::{ElasticBody, effective_modulus_paper, sphere_mass};
use granulab::contact::unloading::Unloading;
use granulab::contact::yield_point::YieldPoint;
use granulab::math::{PI, rel_diff};
use granulab::numerics::quadrature::integrate;
use granulab::numerics::roots::solve_increasing;

const GAMMA: ElasticBody = ElasticBody {
    youngs_modulus: 14.5e9,
    poisson_ratio: 0.25,
};
const STEEL: ElasticBody = ElasticBody {
    youngs_modulus: 210e9,
    poisson_ratio: 0.25,
};

#[test]
fn contact_time_constant_is_the_exact_integral() {
    // t_c = 2 s_max/v ∫_0^1 dx/√(1 − x^{5/2}), with x = 1 − u² to remove the end singularity
    let i = integrate(
        |u: f64| 2.0 * u / (-(2.5 * (-u * u).ln_1p()).exp_m1()).sqrt(),
        0.0,
        1.0,
        1e-15,
        0.0,
    )
    .value;
    let c = 2.0 * i * (15.0f64 / 8.0).powf(0.4);
    assert!(rel_diff(c, hertz_impact::CONTACT_TIME_CONSTANT) < 1e-12, "{c}");
    assert!(rel_diff(c * 4f64.powf(-0.2), hertz_impact::CONTACT_TIME_CONSTANT_USUAL) < 1e-12);
    assert!(rel_diff(c / 2.0 * 4f64.powf(-0.2), hertz_impact::CRITICAL_TIME_CONSTANT) < 1e-12);
    // the paper's 3.78 is 0.124 % low
    assert!((1.0 - 3.78 / c - 0.00124).abs() < 0.00001);
}

#[test]
fn hertz_impact_energy_balance_and_eq62() {
    let m = sphere_mass(1.8e-3, 1040.0);
    let e_star = effective_modulus_paper(GAMMA, ElasticBody::RIGID);
    let imp = hertz_impact::HertzImpact {
        mass: m,
        velocity: 2.0,
        e_star,
        radius: 0.9e-3,
    };
    let s = imp.max_overlap();
    assert!(rel_diff(4.0 / 15.0 * e_star * 0.9e-3f64.sqrt() * s.powf(2.5), 0.5 * m * 4.0) < 1e-12);
    assert!(rel_diff(imp.max_force(), 2.0 / 3.0 * e_star * 0.9e-3f64.sqrt() * s.powf(1.5)) < 1e-12);
    // Eq. 62 equals Eq. 20 applied to Eq. 17 (rigid wall)
    let ratio = hertz_impact::critical_time_ratio(imp.contact_time(), 0.9e-3, 1040.0, 14.5e9);
    let closed = hertz_impact::critical_time_ratio_closed_form(m, 14.5e9, 0.25, 2.0, 0.9e-3, 1040.0);
    assert!(rel_diff(ratio, closed) < 1e-12);
    // t_crit = 1 only at ~3.4e5 m/s (docs/PHYSICS.md §1, Eq. 62)
    let v1 = solve_increasing(
        |lv: f64| 1.0 - hertz_impact::critical_time_ratio_closed_form(m, 14.5e9, 0.25, lv.exp(), 0.9e-3, 1040.0),
        0.0,
        5.0,
        1e-12,
    )
    .unwrap()
    .x
    .exp();
    assert!((v1 / 3.4e5 - 1.0).abs() < 0.05, "{v1}");
    // docs/PHYSICS.md §0.3: the steel wall lowers E* by 6.46 %, F_max by 2.6 %, lengthens t_el by 2.7 %
    let e_steel = effective_modulus_paper(GAMMA, STEEL);
    assert!((1.0 - e_steel / e_star - 0.0646).abs() < 0.0005);
    let steel = hertz_impact::HertzImpact { e_star: e_steel, ..imp };
    assert!((1.0 - steel.max_force() / imp.max_force() - 0.026).abs() < 0.001);
    assert!((steel.contact_time() / imp.contact_time() - 1.027).abs() < 0.001);
}

#[test]
fn yield_velocity_eq63_and_max_force_eq64() {
    let e_star = effective_modulus_paper(GAMMA, ElasticBody::RIGID);
    let y = YieldPoint::new(e_star, 0.9e-3, 795e6).unwrap();
    let rho = 1040.0;
    let v_f = elastic_plastic_impact::yield_velocity(y.yield_pressure, e_star, rho);
    // Eq. 63 written out with the numbers: (π·795e6/E*)²·√(2·795e6/(5·1040))
    let independent = (PI * 795e6 / (2.0 * 14.5e9 / 0.9375)).powi(2) * (2.0 * 795e6 / (5.0 * 1040.0f64)).sqrt();
    assert!(rel_diff(v_f, independent) < 1e-14);
    // Eq. 16 at v_F gives exactly F_F (docs/PHYSICS.md Eq. 63)
    let m = sphere_mass(1.8e-3, rho);
    let hz = hertz_impact::HertzImpact {
        mass: m,
        velocity: v_f,
        e_star,
        radius: 0.9e-3,
    };
    assert!(rel_diff(hz.max_force(), y.yield_force()) < 1e-12);
    // docs/PHYSICS.md §2.8: 795 MPa reproduces the quoted 3.6 m/s for γ at ν = 0.25
    assert!((v_f - 3.6).abs() < 0.05, "{v_f}");
    // Eq. 64 against the energy balance of F = F_F + πRp_F(s − s_F)
    let law = ElasticPerfectlyPlastic::with_geometry(y, PlasticGeometry::Hertz, Unloading::Hertzian).unwrap();
    for v in [1.2 * v_f, 2.0 * v_f, 5.0 * v_f] {
        let s = solve_increasing(
            |s| law.loading_work(s) - 0.5 * m * v * v,
            0.0,
            law.yield_overlap(),
            1e-18,
        )
        .unwrap()
        .x;
        assert!(rel_diff(elastic_plastic_impact::max_force(&y, rho, v), law.loading_force(s)) < 1e-9);
    }
    assert!(
        rel_diff(
            elastic_plastic_impact::max_force(&y, rho, 0.5 * v_f),
            y.yield_force() * 0.5f64.powf(1.2)
        ) < 1e-12
    );
    // The truncation counterpart of Eq. 64 against the energy balance of
    // F = F_F + 2πRp_F(s − s_F), solved here by bisection on the explicit work
    let ff = y.yield_force();
    let sf = y.yield_overlap();
    let kp = 2.0 * PI * 0.9e-3 * y.yield_pressure;
    for v in [1.01 * v_f, 2.0 * v_f, 5.0 * v_f] {
        let work = |s: f64| 0.4 * ff * sf + ff * (s - sf) + 0.5 * kp * (s - sf).powi(2);
        let (mut lo, mut hi) = (sf, 100.0 * sf);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if work(mid) < 0.5 * m * v * v {
                lo = mid
            } else {
                hi = mid
            }
        }
        let f = ff + kp * (0.5 * (lo + hi) - sf);
        assert!(rel_diff(elastic_plastic_impact::max_force_truncation(&y, rho, v), f) < 1e-12);
    }
    // Eq. 66 for the single contact (docs/PHYSICS.md row 66): the energy lost (1 − e²)mv²/2
    // equals the work ½πR p_F s_max² of F = πR p_F s; the printed form is √2 larger
    let e = 0.735;
    let s = elastic_plastic_impact::max_overlap_from_restitution(0.9e-3, 4.0, rho, e, y.yield_pressure);
    assert!(
        rel_diff(
            0.5 * PI * 0.9e-3 * y.yield_pressure * s * s,
            (1.0 - e * e) * 0.5 * m * 16.0
        ) < 1e-12
    );
    let printed = elastic_plastic_impact::max_overlap_from_restitution_printed(0.9e-3, 4.0, rho, e, y.yield_pressure);
    // the printed 8ρ1 balances the compression form F = πR1 p_F s/2 (total displacement)
    assert!(
        rel_diff(
            0.25 * PI * 0.9e-3 * y.yield_pressure * printed * printed,
            (1.0 - e * e) * 0.5 * m * 16.0
        ) < 1e-12
    );
    let f = elastic_plastic_impact::max_force_from_restitution(&y, 4.0, rho, e);
    assert!(f > 0.0 && f < PI * 0.9e-3 * y.yield_pressure * s);
}

#[test]
fn wave_speeds_eq52_and_minimum_thickness_eq51() {
    let vl = waves::longitudinal_speed(210e9, 0.25, 7850.0);
    let vt = waves::transversal_speed(210e9, 0.25, 7850.0);
    assert!((vl - 5665.85).abs() < 0.01, "{vl}");
    assert!((vt - 3271.18).abs() < 0.01, "{vt}");
    assert!((vt / vl - 0.577).abs() < 0.001);
    // docs/PHYSICS.md §2.6: γ at 0.5 m/s, 3.78 constant, steel-wall E*, d50 → 20.7 mm (formula v_l)
    let m = sphere_mass(1.8e-3, 1040.0);
    let e_star = effective_modulus_paper(GAMMA, STEEL);
    let t = hertz_impact::HertzImpact {
        mass: m,
        velocity: 0.5,
        e_star,
        radius: 0.9e-3,
    }
    .contact_time_paper_rounded();
    assert!((waves::minimum_thickness(vl, t) * 1e3 - 20.7).abs() < 0.05);
    assert!((waves::minimum_thickness(5367.0, t) * 1e3 - 19.6).abs() < 0.05);
    assert!(
        rel_diff(
            waves::minimum_lateral_size(vt, t),
            2.0 * waves::minimum_lateral_size_as_printed(vt, t)
        ) < 1e-15
    );
    // 4A at 0.5 m/s needs 52.5 mm
    let m4 = sphere_mass(2.3e-3, 1140.0);
    let e4 = effective_modulus_paper(
        ElasticBody {
            youngs_modulus: 2.7e9,
            poisson_ratio: 0.25,
        },
        STEEL,
    );
    let t4 = hertz_impact::HertzImpact {
        mass: m4,
        velocity: 0.5,
        e_star: e4,
        radius: 1.15e-3,
    }
    .contact_time_paper_rounded();
    assert!((waves::minimum_thickness(vl, t4) * 1e3 - 52.5).abs() < 0.1);
}

/// Fall from rest through `h` (m) with corrected drag and buoyancy, RK4 in time.
fn fall_speed(d: f64, rho: f64, h: f64) -> f64 {
    let (rho_f, eta) = (1.19, 1.8e-5);
    let m = sphere_mass(d, rho);
    let acc = |v: f64| 9.81 * (1.0 - rho_f / rho) - drag::drag_force(v, d, rho_f, eta) / m;
    let (mut x, mut v, dt) = (0.0, 0.0, 1e-5);
    while x < h {
        let (k1v, k1x) = (acc(v), v);
        let (k2v, k2x) = (acc(v + 0.5 * dt * k1v), v + 0.5 * dt * k1v);
        let (k3v, k3x) = (acc(v + 0.5 * dt * k2v), v + 0.5 * dt * k2v);
        let (k4v, k4x) = (acc(v + dt * k3v), v + dt * k3v);
        let dx = dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        if x + dx >= h {
            return v + (h - x) / dx * dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        x += dx;
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    v
}

#[test]
fn kaskas_drag_reproduces_fall_speeds_of_physics_md() {
    assert!(rel_diff(drag::kaskas_drag_coefficient(100.0), 0.24 + 0.4 + 0.4) < 1e-15);
    assert!(
        rel_diff(
            drag::reynolds_number(4.0, 1.8e-3, 1.19, 1.8e-5),
            4.0 * 1.8e-3 * 1.19 / 1.8e-5
        ) < 1e-15
    );
    // v(1.5 m) = 4.38 / 4.68 / 4.18 m/s (γ / 4A / 13X at d50), docs/PHYSICS.md Eq. 48
    for (d, rho, v) in [(1.8e-3, 1040.0, 4.38), (2.3e-3, 1140.0, 4.68), (1.4e-3, 1150.0, 4.18)] {
        let got = fall_speed(d, rho, 1.5);
        assert!((got - v).abs() < 0.006, "{d}: {got}");
    }
    // §2.9: γ slowed by 1 % at h = 0.033 m against free fall
    let free = (2.0f64 * 9.81 * (1.0 - 1.19 / 1040.0) * 0.033).sqrt();
    assert!((1.0 - fall_speed(1.8e-3, 1040.0, 0.033) / free - 0.01).abs() < 0.0007);
}

#[test]
fn restitution_closed_forms_constants() {
    // Brilliantov C2 = (3/5) C1²
    assert!(rel_diff(restitution::BRILLIANTOV_C2, 0.6 * restitution::BRILLIANTOV_C1.powi(2)) < 1e-15);
    // Johnson: √(18π/5)(9/8)^{1/8} = 3.4129
    let j = restitution::johnson_fully_plastic(1.0, 1.0, 1.0, 1.0);
    assert!((j - 3.4129).abs() < 1e-4);
    // Thornton: continuity at v_y and the high-velocity asymptote 1.18499 (v_y/v)^{1/4}
    assert!((restitution::thornton(1.0 + 1e-12, 1.0) - 1.0).abs() < 1e-5);
    let v = 1e8;
    assert!(rel_diff(restitution::thornton(v, 1.0), restitution::thornton_asymptote(v, 1.0)) < 1e-6);
    // Kelvin–Voigt reference case of docs/PHYSICS.md §4: 0.73112 (zero overlap) vs 0.74574 (zero force)
    let (m, k) = (1.0, 1.0 + 0.099687f64.powi(2));
    let eta = 2.0 * 0.099687;
    assert!((restitution::kelvin_voigt_zero_overlap(m, k, eta) - 0.73112).abs() < 2e-5);
    let (e, t) = restitution::kelvin_voigt_zero_force(m, k, eta);
    assert!((e - 0.74574).abs() < 5e-5, "{e}");
    assert!(t < restitution::kelvin_voigt_contact_time_zero_overlap(m, k, eta));
    // Walton–Braun variable k_U reduces to (1 + S F_max/k_L)^{-1/2}
    let (kl, s, mm, vv): (f64, f64, f64, f64) = (2e6, 3e4, 3e-6, 2.0);
    let fmax = vv * (mm * kl).sqrt();
    assert!(
        rel_diff(
            restitution::walton_braun_force_dependent(kl, s, mm, vv),
            restitution::walton_braun(kl, kl + s * fmax)
        ) < 1e-14
    );
    // Maxwell: e → 1 as η → ∞ and 0 when η ≤ √(km)/2
    assert!(restitution::maxwell(1.0, 1.0, 1e6) > 0.999);
    assert_eq!(restitution::maxwell(1.0, 1.0, 0.4), 0.0);
}

#[test]
fn energies_wave_transit_and_hertz_overlap_at_force_against_hand_values() {
    // Eq. (43): a rebound with 36 % of the impact's kinetic energy has e = 0.6
    assert!((restitution::from_energies(0.36e-6, 1e-6) - 0.6).abs() < 1e-15);
    // Eqs. (18–19): γ-Al2O3, d = 1.8 mm, ρ = 1040 kg/m³, E = 14.5 GPa: t_w = 0.48206 µs
    // (1.8e-3 · √(1040/14.5e9), evaluated by hand), and Eq. (20) is t_el / t_w
    let t_w = hertz_impact::wave_transit_time(1.8e-3, 1040.0, 14.5e9);
    assert!(rel_diff(t_w, 4.820_645_256_566e-7) < 1e-12, "{t_w}");
    let ratio = hertz_impact::critical_time_ratio(5e-6, 0.9e-3, 1040.0, 14.5e9);
    assert!(rel_diff(ratio, 5e-6 / t_w) < 1e-12, "{ratio}");
    // inverse of Eq. (6), F = (2/3) E* √R s^{3/2}, at 10 N
    let (e_star, r) = (3.093e10, 0.9e-3);
    let s = granulab::contact::hertz::Hertz::new(e_star, r)
        .unwrap()
        .overlap_at_force(10.0);
    assert!(
        rel_diff(2.0 / 3.0 * e_star * r.sqrt() * s.powf(1.5), 10.0) < 1e-12,
        "{s}"
    );
}
