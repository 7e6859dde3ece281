//! Time per drop on the free-fall rig (γ-Al2O3 from 0.3 m onto the steel plate), side by
//! side: the model sized to the scene (drag only: buoyancy, added mass and gravity during
//! the contact are below 1e-3) against the fully modelled scene, without and with the
//! camera (every frame in the field of view, or the frames the fits use), and a series
//! of 50 valid drops (γ-Al2O3, 80 % valid) without and with the camera.
//!
//!     cargo bench --bench drop

use criterion::{Criterion, criterion_group, criterion_main};
use granulab::impact::SolverOptions;
use granulab::materials::library;
use granulab::rigs::drop::camera::Camera;
use granulab::rigs::drop::flight::{Body, FlightModel, Fluid};
use granulab::rigs::drop::presets::{calibration, steel_plate};
use granulab::rigs::drop::series::{Series, Variability, run_series};
use granulab::rigs::drop::{Drop, Filming, Release, run};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let m = library().get("gamma_alumina").unwrap();
    let air = Fluid {
        density: library().air.density.value,
        viscosity: library().air.viscosity.value,
    };
    let model = |full: bool| FlightModel {
        gravity: 9.81,
        fluid: Some(air),
        drag: true,
        buoyancy: full,
        added_mass: full,
    };
    let cal = calibration(m);
    let base = Drop {
        body: Body {
            diameter: m.diameter.value,
            density: m.density.value,
        },
        law: m.drop_law,
        tangential: granulab::contact::tangential::CundallStrack::new(cal.friction, 6.0 / 7.0).ok(),
        release: Release::Height(0.3),
        flight: model(false),
        gravity_during_contact: false,
        plate: steel_plate(),
        tilt: 0.0,
        solver: SolverOptions::default(),
        filming: None,
    };
    let full = Drop {
        flight: model(true),
        gravity_during_contact: true,
        ..base
    };
    let filming = |window| {
        Some(Filming {
            camera: Camera::default(),
            fit_frames: 10,
            max_frames: 5000,
            window,
        })
    };
    let mut g = c.benchmark_group("drop");
    // a drop from 3 mm: drag (8e-4) below the tolerance, the flight in closed form
    let short = Drop {
        release: Release::Height(0.003),
        flight: FlightModel::vacuum(9.81),
        ..base
    };
    let short_full = Drop {
        release: Release::Height(0.003),
        ..full
    };
    let cases = [
        ("sized_3mm_no_camera", short),
        ("full_3mm_no_camera", short_full),
        ("sized_no_camera", base),
        ("full_no_camera", full),
        (
            "sized_camera_all_frames",
            Drop {
                filming: filming(None),
                ..base
            },
        ),
        (
            "sized_camera_fit_frames",
            Drop {
                filming: filming(Some(12)),
                ..base
            },
        ),
        (
            "full_camera_all_frames",
            Drop {
                filming: filming(None),
                ..full
            },
        ),
    ];
    for (name, d) in cases {
        let r = run(&d, None).unwrap();
        eprintln!(
            "{name}: e {:.6}, frames {}, impact speed {:.6} m/s",
            r.restitution_normal,
            r.film.as_ref().map_or(0, |f| f.frames.len()),
            -r.impact_velocity[1]
        );
        g.bench_function(name, |b| {
            b.iter(|| run(black_box(&d), None).unwrap().restitution_normal)
        });
    }
    let law = m.drop_law;
    let law_for = move |_d: f64| Some(law);
    let no_marker = filming(Some(10)).map(|f| Filming {
        camera: Camera {
            marker: false,
            ..f.camera
        },
        ..f
    });
    for (name, filming) in [
        ("series_50_valid_no_camera", None),
        ("series_50_valid_camera", filming(Some(10))),
        ("series_50_valid_camera_no_marker", no_marker),
    ] {
        let s = Series {
            drop: Drop { filming, ..base },
            law_for_diameter: &law_for,
            variability: Variability {
                diameter_range: m.diameter_range_m,
                stiffness_std: 0.1,
                tilt_std: cal.tilt_std,
                restitution_std: 0.018 / 0.735,
            },
            valid_drops: 50,
            max_drops: 1000,
            max_rebound_angle_deg: 8.0,
            seed: 1,
        };
        let r = run_series(&s, None).unwrap();
        eprintln!("{name}: {} drops for 50 valid", r.drops.len());
        g.bench_function(name, |b| {
            b.iter(|| run_series(black_box(&s), None).unwrap().drops.len())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
