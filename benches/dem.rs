//! Time of a DEM export (γ-Al₂O₃'s preset law on the steel plate, five velocities, fitted
//! over the range and at the check velocity side by side, the
//! calibration computed once outside the timing), per code model, and of one impact on a
//! code's force law as granulab simulates it. benches/dem_compare.sh runs the code itself
//! on the exported check input beside it.
//!
//!     cargo bench --bench dem

use criterion::{Criterion, criterion_group, criterion_main};
use granulab::dem::codes::{Contact, GranuleData, Model, Setup};
use granulab::dem::collision::collide_law;
use granulab::dem::{FitMode, Reference, export};
use granulab::impact::{ImpactScene, SolverOptions, simulate};
use granulab::materials::library;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let m = library().get("gamma_alumina").unwrap();
    let (d, rho) = (m.diameter.value, m.density.value);
    let mass = std::f64::consts::PI / 6.0 * d.powi(3) * rho;
    let setup = Setup {
        granule: GranuleData {
            radius: d / 2.0,
            density: rho,
            mass,
            poisson_ratio: m.poisson_ratio.value,
        },
        wall: Some(library().target.elastic_body()),
        reference_speed: 1.0,
        contact: Contact::Wall,
    };
    let refs: Vec<Reference> = [1.0, 2.0, 3.0, 4.0, 5.0]
        .iter()
        .map(|&v| {
            let scene = ImpactScene::normal(m.drop_law, mass, d / 2.0, v).unwrap();
            let r = simulate(&scene, &SolverOptions::default()).unwrap();
            Reference {
                speed: v,
                restitution: r.restitution,
                contact_time_s: r.contact_time_s,
                max_force_n: r.max_force_n,
            }
        })
        .collect();
    let mut g = c.benchmark_group("dem-export");
    for model in Model::ALL {
        for (mode, label) in [(FitMode::Range, "range"), (FitMode::CheckVelocity, "check velocity")] {
            let name = format!("{} {} ({label} fit)", model.code().name(), model.name());
            g.bench_function(&name, |b| {
                b.iter(|| export(black_box(model), &setup, &refs, mode, None).unwrap())
            });
        }
    }
    g.finish();
    let mut g = c.benchmark_group("dem-impact");
    for model in [
        Model::LammpsHertzTsuji,
        Model::LiggghtsThorntonNing,
        Model::YadeViscoelastic,
    ] {
        let x = export(model, &setup, &refs, FitMode::Range, None).unwrap();
        let law = model.law(&setup, x.inputs);
        let name = format!("{} {}", model.code().name(), model.name());
        g.bench_function(&name, |b| {
            b.iter(|| collide_law(black_box(&law), mass, 2.0, None).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
