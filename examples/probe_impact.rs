use granulab::closed_form::hertz_impact::HertzImpact;
use granulab::contact::hertz::Hertz;
use granulab::contact::AnyLaw;
use granulab::contact::geometry::sphere_mass;
use granulab::impact::{ImpactScene, SolverOptions, simulate, OnUnstable};
use granulab::numerics::ode::Method;
fn main() {
    let e_star = 2.0 * 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let law = AnyLaw::Hertz(Hertz::new(e_star, 0.9e-3).unwrap());
    let scene = ImpactScene::normal(law, m, 0.9e-3, 2.0).unwrap();
    let tc = HertzImpact { mass: m, velocity: 2.0, e_star, radius: 0.9e-3 }.contact_time();
    for method in [Method::Dopri5, Method::Dop853] {
        for rtol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12] {
            let r = simulate(&scene, &SolverOptions { method, rtol, ..Default::default() }).unwrap();
            println!("{:8} rtol {rtol:e}: de {:.2e} dtc {:.2e} steps {} rej {} rhs {} {:?} {:.1}us", method.name(), r.restitution - 1.0, r.contact_time_s / tc - 1.0, r.solver.steps, r.solver.rejected_steps, r.solver.rhs_evaluations, r.solver.outcome, r.solver.wall_time_s*1e6);
        }
    }
    for method in [Method::Euler, Method::SymplecticEuler, Method::Verlet, Method::Rk4, Method::ImplicitMidpoint] {
        for n in [20.0, 50.0, 100.0, 1000.0] {
            for events in [true, false] {
            let r = simulate(&scene, &SolverOptions { method, dt: Some(tc / n), events, on_unstable: OnUnstable::Run, ..Default::default() }).unwrap();
            println!("{:18} tc/{n} ev={events}: e-1 {:.3e} dtc {:.2e} steps {} rhs {} {:?} {:?}", method.name(), r.restitution - 1.0, r.contact_time_s / tc - 1.0, r.solver.steps, r.solver.rhs_evaluations, r.solver.outcome, r.solver.omega_dt);
            }
        }
    }
}
