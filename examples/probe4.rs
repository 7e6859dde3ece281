use granulab::contact::*;
use granulab::contact::hertz::Hertz;
use granulab::contact::tangential::CundallStrack;
use granulab::contact::geometry::sphere_mass;
use granulab::impact::{ImpactScene, SolverOptions, simulate};
fn main() {
    let e_star = 2.0 * 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let r = 0.9e-3;
    let law = AnyLaw::Hertz(Hertz::new(e_star, r).unwrap());
    let mu = 0.3;
    let cs = CundallStrack::new(mu, CundallStrack::mindlin_ratio(0.25).unwrap()).unwrap();
    for deg in [5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 70.0, 80.0, 85.0] {
        let th: f64 = (deg as f64).to_radians();
        let sc = ImpactScene::normal(law, m, r, 2.0).unwrap().oblique(th, cs).unwrap();
        let x = simulate(&sc, &SolverOptions { rtol: 1e-10, curve_points: 0, ..Default::default() }).unwrap();
        let t = x.tangential.unwrap();
        let et_slide = 1.0 - mu * (1.0 + x.restitution) / th.tan();
        let ke_end = x.impact_energy_j - x.dissipated_energy_j;
        println!("{deg:4}: en {:.10} et {:.8} slide-formula {:.8} d {:.1e} sliding {} w {:.1} reb {:.2} KE ratio {:.8} steps {} rej {} {:?} {:?}", x.restitution, t.tangential_restitution, et_slide, t.tangential_restitution-et_slide, t.sliding_throughout, t.angular_velocity_rad_per_s, t.rebound_angle_rad.to_degrees(), ke_end/x.impact_energy_j, x.solver.steps, x.solver.rejected_steps, x.solver.outcome, x.solver.warnings);
    }
}
