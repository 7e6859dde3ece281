//! Fit a zeolite 13X granule (d = 1.62 mm, ρ = 1150 kg/m³) to Table 6 — the first cycle
//! at 2.2, 5.2, 8.2 and 11.2 N in sequence — over (F_F, s_F, k_U) of the elastic-plastic
//! law with linear unloading, by Nelder–Mead on the squared errors scaled by the issue's
//! tolerances (±0.03 in e_eq, 15 % in W_L/m):
//!
//!     cargo run --release --example fit_table6
//!
//! Finding (2026-12-14): the fit runs to F_F, s_F → 0 (fully plastic) and still misses:
//! e_eq 0.52 / 0.56 / 0.62 / 0.67 and W_L/m 3.9 / 18.7 / 37.9 / 61.0 J/kg against Table 6's
//! 0.57 / 0.60 / 0.60 / 0.61 and 5.7 / 19.3 / 31.5 / 48.3. Table 6's loading work grows as
//! F^1.31 from 2.2 to 11.2 N, slower than Hertz (F^{5/3}), the plastic law (F²) or anything
//! between, so no single parameter set of these laws reproduces all four amplitudes.
use granulab::contact::AnyLaw;
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::unloading::Unloading;
use granulab::contact::yield_point::YieldPoint;
use granulab::numerics::optimize::nelder_mead;
use granulab::rigs::compression::{Breakage, Control, Machine, Program, Specimen, Step, Until, run};
fn main() {
    let d = 1.62e-3;
    let m = std::f64::consts::PI / 6.0 * d * d * d * 1150.0;
    let amps = [2.2, 5.2, 8.2, 11.2];
    let e_t = [0.57, 0.60, 0.60, 0.61];
    let w_t = [5.7, 19.3, 31.5, 48.3];
    let mut steps = vec![];
    for a in amps {
        steps.push(Step::Cycle {
            count: 1,
            steps: vec![
                Step::Load {
                    control: Control::Position,
                    speed: 2e-5,
                    force_rate: 0.0,
                    until: Until::Force(a),
                },
                Step::Unload {
                    speed: 2e-5,
                    until: Until::Force(0.0),
                },
            ],
        });
    }
    let prog = Program { pretest: None, steps }.expand().unwrap();
    let eval = |x: &[f64]| -> Option<(Vec<f64>, Vec<f64>)> {
        let (ff, sf, ku) = (x[0].exp(), x[1].exp(), x[2].exp());
        let y = YieldPoint::from_compression_yield(ff, sf, d).ok()?;
        let law = ElasticPlastic::new(y, Unloading::Linear { stiffness: ku }).ok()?;
        let spec = Specimen {
            law: AnyLaw::ElasticPlastic(law),
            diameter: d,
            mass: m,
            hardening: None,
        };
        let r = run(
            &spec,
            None,
            &prog,
            &Machine {
                sampling_hz: 200.0,
                ..Machine::default()
            },
            &Breakage::default(),
            None,
        );
        if r.cycles.len() != 4 {
            return None;
        }
        Some((
            r.cycles.iter().map(|c| c.equivalent_restitution).collect(),
            r.cycles.iter().map(|c| c.loading_work_j / m).collect(),
        ))
    };
    let obj = |x: &[f64]| match eval(x) {
        Some((e, w)) => (0..4)
            .map(|i| ((e[i] - e_t[i]) / 0.03).powi(2) + ((w[i] / w_t[i]).ln() / 0.15).powi(2))
            .sum(),
        None => 1e9,
    };
    let x0 = [1.4f64.ln(), 8e-6f64.ln(), 1e6f64.ln()];
    println!("x0: {:?}", eval(&x0));
    let best = nelder_mead(obj, &x0, &[0.3, 0.3, 0.3], 1e-10, 3000);
    let Some((e, w)) = eval(&best.x) else {
        println!("best {:?} not evaluable", best);
        return;
    };
    println!(
        "F_F {:.4} N, s_F {:.4} um, k_U {:.1} N/mm; value {} after {}",
        best.x[0].exp(),
        best.x[1].exp() * 1e6,
        best.x[2].exp() / 1e3,
        best.value,
        best.evaluations
    );
    println!("e_eq {:?}\nW_L/m {:?}", e, w);
}
