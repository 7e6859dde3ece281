use granulab::closed_form::restitution as rc;
use granulab::contact::*;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::thornton::Thornton;
use granulab::contact::kelvin_voigt::KelvinVoigt;
use granulab::contact::maxwell::Maxwell;
use granulab::contact::hertz_damped::HertzDamped;
use granulab::impact::{ImpactScene, SolverOptions, simulate, OnUnstable};
use granulab::numerics::ode::Method;
fn main() {
    let e_u = 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let r = 0.9e-3;
    let run = |law: AnyLaw, v: f64, opts: SolverOptions| simulate(&ImpactScene::normal(law, m, r, v).unwrap(), &opts).unwrap();
    let tight = SolverOptions { rtol: 1e-12, ..Default::default() };
    let wb = AnyLaw::WaltonBraun(WaltonBraun::new(1.819e6, 3.368e6).unwrap());
    let x = run(wb, 2.0, tight);
    println!("WB e-exact {:.2e} imp {:.2e} en {:.2e} {:?}", x.restitution - rc::walton_braun(1.819e6, 3.368e6), x.restitution_from_impulse - x.restitution, x.restitution_from_energies - x.restitution, x.solver.outcome);
    for ev in [true,false] {
        let o = SolverOptions { method: Method::Rk4, dt: Some(x.contact_time_s/100.0), events: ev, ..Default::default() };
        let y = run(wb, 2.0, o);
        println!("  rk4 tc/100 events={ev}: de {:.2e}", y.restitution - rc::walton_braun(1.819e6, 3.368e6));
    }
    for v in [4.0, 10.0] {
        let th = Thornton::new(e_u, r, 700e6).unwrap();
        let vy = th.yield_velocity(1040.0);
        let x = run(AnyLaw::Thornton(th), v, tight);
        println!("Thornton v={v} vy={vy:.3} e {:.8} closed {:.8} de {:.2e} en {:.2e} perm {:.3e}", x.restitution, rc::thornton(v, vy), x.restitution - rc::thornton(v, vy), x.restitution_from_energies - rc::thornton(v,vy), x.permanent_overlap_m);
        for ev in [true,false] {
            let o = SolverOptions { method: Method::Rk4, dt: Some(x.contact_time_s/100.0), events: ev, ..Default::default() };
            let y = run(AnyLaw::Thornton(th), v, o);
            println!("  rk4 tc/100 events={ev}: de {:.2e}", y.restitution - rc::thornton(v, vy));
        }
    }
    for end in [ContactEnd::ZeroOverlap, ContactEnd::ZeroForce] {
        let (k, eta) = (2e6, 0.05);
        let x = run(AnyLaw::KelvinVoigt(KelvinVoigt::new(k, eta, end).unwrap()), 2.0, tight);
        let exact = match end { ContactEnd::ZeroOverlap => (rc::kelvin_voigt_zero_overlap(m, k, eta), rc::kelvin_voigt_contact_time_zero_overlap(m,k,eta)), ContactEnd::ZeroForce => rc::kelvin_voigt_zero_force(m, k, eta) };
        println!("KV {end:?} e {:.8} de {:.2e} dtc {:.2e}", x.restitution, x.restitution - exact.0, x.contact_time_s/exact.1 - 1.0);
    }
    let (k, eta) = (2e6, 1.0);
    let x = run(AnyLaw::Maxwell(Maxwell::new(k, eta).unwrap()), 2.0, tight);
    println!("Maxwell e {:.8} de {:.2e} perm {:.3e} {:?}", x.restitution, x.restitution - rc::maxwell(m, k, eta), x.permanent_overlap_m, x.solver.end_reason);
    let e_star = 2.0 * e_u;
    for a in [1e-7, 1e-6] {
        let law = HertzDamped::new(e_star, r, a, ContactEnd::ZeroForce).unwrap();
        let law0 = HertzDamped::new(e_star, r, a, ContactEnd::ZeroOverlap).unwrap();
        let x = run(AnyLaw::HertzDamped(law), 2.0, tight);
        let x0 = run(AnyLaw::HertzDamped(law0), 2.0, tight);
        let eps = rc::brilliantov_epsilon(a, law.coefficient(), m, 2.0);
        println!("HD A={a} eps={eps:.3e} e_F {:.8} e_s {:.8} series {:.8}", x.restitution, x0.restitution, rc::brilliantov(a, law.coefficient(), m, 2.0));
    }
}
