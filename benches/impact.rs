//! Time per impact: the Hertz impact of the γ-Al2O3 granule (d = 1.8 mm, ρ = 1040 kg/m³,
//! E = 14.5 GPa, ν = 0.25, rigid wall) at 2 m/s, to |Δe| ≤ 1e-8 and |Δt_c|/t_c ≤ 1e-8.
//!
//!     cargo bench --bench impact
//!
//! Side by side: granulab's DOP853 and DOPRI5 (events, full result) and the ode_solvers
//! crate's Dop853 on the same equations at the tolerance that reaches the same accuracy
//! in e. ode_solvers has no event location, so it is given the exact contact time as
//! its end point (less work than finding it). scipy's solve_ivp runs in
//! benches/scipy_impact.py.

use criterion::{Criterion, criterion_group, criterion_main};
use granulab::closed_form::hertz_impact::HertzImpact;
use granulab::contact::AnyLaw;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::impact::{ImpactScene, SolverOptions, simulate};
use granulab::numerics::ode::Method;
use ode_solvers::{Dop853, System, Vector2};
use std::hint::black_box;

const R: f64 = 0.9e-3;
const E_STAR: f64 = 2.0 * 14.5e9 / (1.0 - 0.0625);

struct HertzOde {
    c_over_m: f64,
}

impl System<f64, Vector2<f64>> for HertzOde {
    fn system(&self, _t: f64, y: &Vector2<f64>, dy: &mut Vector2<f64>) {
        dy[0] = y[1];
        dy[1] = -self.c_over_m * y[0].max(0.0).powf(1.5);
    }
}

fn ode_solvers_impact(m: f64, tc: f64, s_max: f64, rtol: f64) -> f64 {
    let c = 2.0 / 3.0 * E_STAR * R.sqrt();
    // Scaled variables (x = s/s_max, u = v/v0, τ = t v0/s_max): its scalar atol then
    // means the same for both components.
    let k = c * s_max.powf(1.5) * s_max / (m * 4.0);
    let mut solver = Dop853::new(
        HertzOde { c_over_m: k },
        0.0,
        tc * 2.0 / s_max,
        tc * 2.0 / s_max,
        Vector2::new(0.0, 1.0),
        rtol,
        rtol,
    );
    solver.set_output(ode_solvers::dop_shared::OutputType::Sparse);
    solver.integrate().expect("integrates");
    -solver.y_out().last().expect("output")[1]
}

fn bench(c: &mut Criterion) {
    let m = sphere_mass(1.8e-3, 1040.0);
    let scene = ImpactScene::normal(AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()), m, R, 2.0).unwrap();
    let exact = HertzImpact {
        mass: m,
        velocity: 2.0,
        e_star: E_STAR,
        radius: R,
    };
    let (tc, s_max) = (exact.contact_time(), exact.max_overlap());
    let mut group = c.benchmark_group("hertz_impact_1e-8");
    for (method, rtol) in [(Method::Dop853, 1e-7), (Method::Dopri5, 3e-8)] {
        let opts = SolverOptions {
            method: method.into(),
            rtol,
            ..Default::default()
        };
        let r = simulate(&scene, &opts).unwrap();
        let (de, dtc) = ((r.restitution - 1.0).abs(), (r.contact_time_s / tc - 1.0).abs());
        assert!(de <= 1e-8 && dtc <= 1e-8, "{}: {de} {dtc}", method.name());
        eprintln!(
            "granulab {} rtol {rtol:e}: |de| {de:.2e}, |dtc| {dtc:.2e}, {} RHS evaluations",
            method.name(),
            r.solver.rhs_evaluations
        );
        group.bench_function(format!("granulab_{}_rtol{rtol:e}", method.name()), |b| {
            b.iter(|| simulate(black_box(&scene), black_box(&opts)).unwrap().restitution)
        });
    }
    // auto (energy_quadrature for this scene) to 1e-10.
    let opts = SolverOptions::default();
    let r = simulate(&scene, &opts).unwrap();
    let (de, dtc) = ((r.restitution - 1.0).abs(), (r.contact_time_s / tc - 1.0).abs());
    assert!(de <= 1e-10 && dtc <= 1e-10, "auto: {de} {dtc}");
    eprintln!(
        "granulab auto ({}): |de| {de:.2e}, |dtc| {dtc:.2e}, {} force/work evaluations",
        r.solver.method, r.solver.rhs_evaluations
    );
    group.bench_function("granulab_auto_1e-10", |b| {
        b.iter(|| simulate(black_box(&scene), black_box(&opts)).unwrap().restitution)
    });
    // ode_solvers: the loosest tolerance of a decade scan that reaches |de| ≤ 1e-8.
    let rtol = [1e-8, 1e-9, 1e-10, 1e-11, 1e-12]
        .into_iter()
        .find(|&t| (ode_solvers_impact(m, tc, s_max, t) - 1.0).abs() <= 1e-8)
        .expect("ode_solvers reaches 1e-8");
    eprintln!(
        "ode_solvers Dop853 rtol {rtol:e}: |de| {:.2e}",
        (ode_solvers_impact(m, tc, s_max, rtol) - 1.0).abs()
    );
    group.bench_function(format!("ode_solvers_dop853_rtol{rtol:e}"), |b| {
        b.iter(|| ode_solvers_impact(black_box(m), black_box(tc), black_box(s_max), black_box(rtol)))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
