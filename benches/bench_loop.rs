//! Runs the benchmark impact N times with a method and a number of curve points (for
//! profiling with callgrind or perf, or a side-by-side run with benches/scipy_impact.py):
//!     cargo bench --bench bench_loop -- 100000 energy_quadrature 200
//! (`cargo bench` appends `--bench`, which is skipped.)
use granulab::closed_form::hertz_impact::HertzImpact;
use granulab::contact::AnyLaw;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::impact::{ImpactScene, MethodChoice, SolverOptions, simulate};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with("--")).collect();
    let n: usize = args.first().map(|s| s.parse().unwrap()).unwrap_or(10000);
    let method = args.get(1).cloned().unwrap_or_else(|| "auto".into());
    let e_star = 2.0 * 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let law = AnyLaw::Hertz(Hertz::new(e_star, 0.9e-3).unwrap());
    let scene = ImpactScene::normal(law, m, 0.9e-3, 2.0).unwrap();
    let opts = SolverOptions {
        method: MethodChoice::from_name(&method).expect("method"),
        rtol: 1e-7,
        curve_points: args.get(2).map_or(0, |s| s.parse().unwrap()),
        ..Default::default()
    };
    let exact = HertzImpact {
        mass: m,
        velocity: 2.0,
        e_star,
        radius: 0.9e-3,
    }
    .contact_time();
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    let mut last = None;
    for _ in 0..n {
        let r = simulate(&scene, &opts).unwrap();
        acc += r.restitution;
        last = Some(r);
    }
    let r = last.unwrap();
    println!(
        "{:.3} us/impact ({acc}); |de| = {:.2e}, |dtc|/tc = {:.2e}, evaluations {}",
        t.elapsed().as_secs_f64() / n as f64 * 1e6,
        (r.restitution - 1.0).abs(),
        (r.contact_time_s / exact - 1.0).abs(),
        r.solver.rhs_evaluations
    );
}
