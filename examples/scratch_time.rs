use granulab::impact::SolverOptions;
use granulab::materials::library;
use granulab::rigs::drop::camera::Camera;
use granulab::rigs::drop::flight::{Body, FlightModel, Fluid};
use granulab::rigs::drop::presets::steel_plate;
use granulab::rigs::drop::{Drop, Filming, Release, run};
fn main() {
    let m = library().get("gamma_alumina").unwrap();
    let air = Fluid {
        density: 1.19,
        viscosity: 1.8e-5,
    };
    let flight = FlightModel {
        gravity: 9.81,
        fluid: Some(air),
        drag: true,
        buoyancy: false,
        added_mass: false,
    };
    let mut d = Drop {
        body: Body {
            diameter: m.diameter.value,
            density: m.density.value,
        },
        law: m.drop_law,
        tangential: None,
        release: Release::Height(0.3),
        flight,
        gravity_during_contact: false,
        plate: steel_plate(),
        tilt: 0.0,
        solver: SolverOptions::default(),
        filming: None,
    };
    for cam in [false, true] {
        d.filming = cam.then(|| Filming {
            camera: Camera::default(),
            fit_frames: 10,
            max_frames: 5000,
            window: Some(12),
        });
        let t = std::time::Instant::now();
        let n = 20;
        let mut frames = 0;
        for _ in 0..n {
            let r = run(&d, None).unwrap();
            frames = r.film.map_or(0, |f| f.frames.len());
        }
        println!("camera {cam}: {:?} per drop, {frames} frames", t.elapsed() / n);
    }
}
#[allow(dead_code)]
fn unused() {}
