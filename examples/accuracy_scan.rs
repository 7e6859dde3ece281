//! Prints |de| and |dt_c|/t_c of the Hertz benchmark scene for a range of tolerances.
use granulab::closed_form::hertz_impact::HertzImpact;
use granulab::contact::AnyLaw;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::impact::{ImpactScene, SolverOptions, simulate};
use granulab::numerics::ode::Method;
fn main() {
    let e_star = 2.0 * 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let scene = ImpactScene::normal(AnyLaw::Hertz(Hertz::new(e_star, 0.9e-3).unwrap()), m, 0.9e-3, 2.0).unwrap();
    let tc = HertzImpact {
        mass: m,
        velocity: 2.0,
        e_star,
        radius: 0.9e-3,
    }
    .contact_time();
    for method in [Method::Dopri5, Method::Dop853] {
        for rtol in [1e-6, 3e-7, 1e-7, 3e-8, 1e-8] {
            let r = simulate(
                &scene,
                &SolverOptions {
                    method: method.into(),
                    rtol,
                    ..Default::default()
                },
            )
            .unwrap();
            println!(
                "{:8} rtol {rtol:.0e}: |de| {:.2e} |dtc| {:.2e} rhs {}",
                method.name(),
                (r.restitution - 1.0).abs(),
                (r.contact_time_s / tc - 1.0).abs(),
                r.solver.rhs_evaluations
            );
        }
    }
}
