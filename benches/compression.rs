//! Time per compression test (quasi-static rig): a γ-Al2O3 granule to breakage at 1 kHz
//! (about 2000 samples), a 20-cycle test of zeolite 13X at 7 N, and a 100-granule series
//! to breakage, side by side with the same test at 10 kHz (how the cost grows with the
//! sampling rate) and with 5 cycles (with the cycle count).
//!
//!     cargo bench --bench compression

use criterion::{Criterion, criterion_group, criterion_main};
use granulab::materials::library;
use granulab::rigs::compression::series::series;
use granulab::rigs::compression::{Breakage, Control, Machine, Program, Specimen, Step, Until, run};
use std::hint::black_box;

fn specimen(id: &str) -> Specimen {
    let m = library().get(id).unwrap();
    Specimen {
        law: m.compression_law,
        diameter: m.diameter.value,
        mass: m.mass(),
        hardening: None,
    }
}

fn load(until: Until) -> Step {
    Step::Load {
        control: Control::Position,
        speed: 2e-5,
        force_rate: 0.0,
        until,
    }
}

fn bench(c: &mut Criterion) {
    let gamma = specimen("gamma_alumina");
    let to_break = Program {
        pretest: None,
        steps: vec![load(Until::Break)],
    }
    .expand()
    .unwrap();
    let b = Breakage {
        force: Some(39.0),
        ..Breakage::default()
    };
    let mut g = c.benchmark_group("compression");
    for hz in [1000.0, 10000.0] {
        let m = Machine {
            sampling_hz: hz,
            ..Machine::default()
        };
        let r = run(&gamma, None, &to_break, &m, &b, None);
        eprintln!("to breakage at {hz} Hz: {} samples, {:?}", r.samples, r.end_reason);
        g.bench_function(format!("to_breakage_{hz}Hz"), |bb| {
            bb.iter(|| run(black_box(&gamma), None, &to_break, &m, &b, None).samples)
        });
    }
    let x13 = specimen("zeolite_13x");
    for n in [5, 20] {
        let p = Program {
            pretest: None,
            steps: vec![Step::Cycle {
                count: n,
                steps: vec![
                    load(Until::Force(7.0)),
                    Step::Unload {
                        control: Control::Position,
                        speed: 2e-5,
                        force_rate: 0.0,
                        until: Until::Force(0.0),
                    },
                ],
            }],
        }
        .expand()
        .unwrap();
        let r = run(&x13, None, &p, &Machine::default(), &Breakage::default(), None);
        eprintln!("{n} cycles: {} samples", r.samples);
        g.bench_function(format!("cycles_{n}"), |bb| {
            bb.iter(|| {
                run(
                    black_box(&x13),
                    None,
                    &p,
                    &Machine::default(),
                    &Breakage::default(),
                    None,
                )
                .samples
            })
        });
    }
    let m = library().get("gamma_alumina").unwrap();
    g.bench_function("series_100_to_breakage", |bb| {
        bb.iter(|| {
            series(
                black_box(m),
                100,
                3,
                &to_break,
                &Machine::default(),
                &Breakage::default(),
                true,
                None,
            )
            .repeats
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
