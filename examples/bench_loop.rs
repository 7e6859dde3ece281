//! Runs the benchmark impact N times (for profiling with callgrind).
use granulab::contact::AnyLaw;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::impact::{ImpactScene, SolverOptions, simulate};
use granulab::numerics::ode::Method;
fn main() {
    let n: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(10000);
    let e_star = 2.0 * 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let law = AnyLaw::Hertz(Hertz::new(e_star, 0.9e-3).unwrap());
    let scene = ImpactScene::normal(law, m, 0.9e-3, 2.0).unwrap();
    let opts = SolverOptions {
        method: Method::Dop853,
        rtol: 1e-7,
        ..Default::default()
    };
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    for _ in 0..n {
        acc += simulate(&scene, &opts).unwrap().restitution;
    }
    println!("{:.3} us/impact ({acc})", t.elapsed().as_secs_f64() / n as f64 * 1e6);
}
