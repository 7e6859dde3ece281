use granulab::closed_form::hertz_impact::HertzImpact;
use granulab::contact::hertz::Hertz;
use granulab::contact::AnyLaw;
use granulab::contact::geometry::sphere_mass;
use granulab::impact::{ImpactScene, SolverOptions, simulate};
use granulab::numerics::ode::Method;
fn main() {
    let e_star = 2.0 * 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let law = AnyLaw::Hertz(Hertz::new(e_star, 0.9e-3).unwrap());
    let scene = ImpactScene::normal(law, m, 0.9e-3, 2.0).unwrap();
    let hz = HertzImpact { mass: m, velocity: 2.0, e_star, radius: 0.9e-3 };
    for method in [Method::Dopri5, Method::Dop853] {
        for rtol in [1e-6, 1e-8, 1e-10] {
            let r = simulate(&scene, &SolverOptions { method, rtol, ..Default::default() }).unwrap();
            println!("{:8} rtol {rtol:e}: de {:.2e} dsmax {:.2e} dFmax {:.2e} e_imp {:.2e} e_en {:.2e}", method.name(), r.restitution - 1.0, r.max_overlap_m / hz.max_overlap() - 1.0, r.max_force_n/hz.max_force()-1.0, r.restitution_from_impulse-1.0, r.restitution_from_energies-1.0);
        }
    }
}
