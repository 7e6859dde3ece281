//! The free-fall rig's core (src/rigs/drop): the flight against an independent
//! integration of the drag ODE and against √(2gh), the true restitution of the presets,
//! e from heights biased by drag, the camera's e against the true e within its stated
//! uncertainty, oblique impacts against the sliding closed form, and the model report
//! against the full model.

use granulab::closed_form::drag::drag_force;
use granulab::contact::AnyLaw;
use granulab::contact::tangential::CundallStrack;
use granulab::impact::SolverOptions;
use granulab::materials::library;
use granulab::rigs::drop::camera::Camera;
use granulab::rigs::drop::flight::{Body, FlightModel, Fluid};
use granulab::rigs::drop::plate::{Plate, PlateMaterial};
use granulab::rigs::drop::{Drop, Filming, Release, run};

fn air() -> Fluid {
    let a = &library().air;
    Fluid {
        density: a.density.value,
        viscosity: a.viscosity.value,
    }
}

fn steel(inclination_deg: f64) -> Plate {
    let t = &library().target;
    Plate {
        material: PlateMaterial::Elastic {
            body: t.elastic_body(),
            density: t.density.value,
        },
        inclination: inclination_deg.to_radians(),
        thickness: t.thickness.value,
        width: t.width.value,
    }
}

fn full_air(g: f64) -> FlightModel {
    FlightModel {
        gravity: g,
        fluid: Some(air()),
        drag: true,
        buoyancy: true,
        added_mass: true,
    }
}

fn preset_drop(id: &str, release: Release, flight: FlightModel) -> Drop {
    let m = library().get(id).unwrap();
    Drop {
        body: Body {
            diameter: m.diameter.value,
            density: m.density.value,
        },
        law: m.drop_law,
        tangential: None,
        release,
        flight,
        gravity_during_contact: false,
        plate: steel(0.0),
        tilt: 0.0,
        solver: SolverOptions::default(),
        filming: None,
    }
}

/// RK4 of the fall with drag, buoyancy and added mass, written here: speed at a fall of h.
fn rk4_fall(body: &Body, f: &Fluid, g: f64, h: f64) -> f64 {
    let v_vol = std::f64::consts::PI / 6.0 * body.diameter.powi(3);
    let m = body.density * v_vol + 0.5 * f.density * v_vol;
    let w = (body.density - f.density) * v_vol * g;
    // dv/dz along the fall (z the distance fallen): v dv/dz = (w − F_D(v))/m
    let a = |v: f64| (w - drag_force(v, body.diameter, f.density, f.viscosity)) / m;
    let (mut z, mut v, mut t) = (0.0, 0.0, 0.0);
    let dt = 1e-6;
    while z < h {
        let (k1v, k1z) = (a(v), v);
        let (k2v, k2z) = (a(v + 0.5 * dt * k1v), v + 0.5 * dt * k1v);
        let (k3v, k3z) = (a(v + 0.5 * dt * k2v), v + 0.5 * dt * k2v);
        let (k4v, k4z) = (a(v + dt * k3v), v + dt * k3v);
        let dz = dt / 6.0 * (k1z + 2.0 * k2z + 2.0 * k3z + k4z);
        let dv = dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if z + dz >= h {
            // the last part of the step, linearly
            let frac = (h - z) / dz;
            v += frac * dv;
            z = h;
        } else {
            z += dz;
            v += dv;
        }
        t += dt;
    }
    let _ = t;
    v
}

#[test]
fn free_fall_in_air_against_an_independent_integration_and_in_vacuum_exactly() {
    let body = Body {
        diameter: 1.8e-3,
        density: 1040.0,
    };
    for h in [0.012, 0.16, 0.5, 1.5] {
        let mut d = preset_drop("gamma_alumina", Release::Height(h), full_air(9.81));
        d.body = body;
        let r = run(&d, None).unwrap();
        let v = -r.impact_velocity[1];
        let expect = rk4_fall(&body, &air(), 9.81, h);
        assert!((v / expect - 1.0).abs() < 1e-6, "h = {h}: {v} against {expect}");
        // vacuum: exactly √(2gh)
        let mut d = preset_drop("gamma_alumina", Release::Height(h), FlightModel::vacuum(9.81));
        d.body = body;
        let r = run(&d, None).unwrap();
        let v = -r.impact_velocity[1];
        assert!((v / (2.0 * 9.81 * h).sqrt() - 1.0).abs() < 1e-12, "h = {h}: {v}");
        assert!((r.contact_start_s - (2.0 * h / 9.81).sqrt()).abs() < 1e-12);
    }
}

#[test]
fn true_restitution_of_the_walton_braun_presets_is_table7() {
    for (id, e_n) in [
        ("gamma_alumina", 0.735),
        ("zeolite_4a", 0.653),
        ("sodium_benzoate_coarse", 0.53182),
    ] {
        let d = preset_drop(id, Release::Height(0.3), full_air(9.81));
        let r = run(&d, None).unwrap();
        assert!(
            (r.restitution_normal - e_n).abs() < 5e-4,
            "{id}: {}",
            r.restitution_normal
        );
    }
}

#[test]
fn e_from_heights_is_biased_low_by_drag() {
    // docs/PHYSICS.md §2.9: √(h_R/h) with e = 0.735 is 1 / 2 / 5 % low at h = 0.019 / 0.048 /
    // 0.159 m for γ-Al₂O₃ (d = 1.8 mm, ρ = 1040 kg/m³)
    for (h, low) in [(0.019, 0.01), (0.048, 0.02), (0.159, 0.05)] {
        let mut d = preset_drop("gamma_alumina", Release::Height(h), full_air(9.81));
        d.body = Body {
            diameter: 1.8e-3,
            density: 1040.0,
        };
        let r = run(&d, None).unwrap();
        let bias = 1.0 - r.restitution_from_heights.unwrap() / r.restitution_normal;
        assert!((bias - low).abs() < 0.002, "h = {h}: {bias}");
        // in vacuum the heights give e exactly
        d.flight = FlightModel::vacuum(9.81);
        let r = run(&d, None).unwrap();
        assert!((r.restitution_from_heights.unwrap() / r.restitution_normal - 1.0).abs() < 1e-9);
    }
}

#[test]
fn the_camera_measures_the_true_e_within_its_uncertainty() {
    let mut z = Vec::new();
    for seed in 0..30 {
        let mut d = preset_drop("gamma_alumina", Release::Height(0.1), full_air(9.81));
        d.filming = Some(Filming {
            camera: Camera {
                seed,
                ..Camera::default()
            },
            fit_frames: 10,
            max_frames: 2000,
            window: None,
        });
        let r = run(&d, None).unwrap();
        let film = r.film.as_ref().unwrap();
        let m = film.measurement.as_ref().unwrap();
        z.push((m.restitution - r.restitution_normal) / m.restitution_uncertainty);
        if seed == 0 {
            println!(
                "frames {} lost {} e_cam {} ± {} true {}",
                film.frames.len(),
                film.frames_lost,
                m.restitution,
                m.restitution_uncertainty,
                r.restitution_normal
            );
        }
    }
    let rms = (z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64).sqrt();
    println!("{z:?} rms {rms}");
    assert!(rms < 2.0 && rms > 0.3, "{rms}");
}

#[test]
fn oblique_sliding_follows_the_closed_form_and_never_gains_energy() {
    let mu = 0.2;
    for deg in [10.0, 30.0, 50.0, 70.0] {
        let mut d = preset_drop("gamma_alumina", Release::Velocity(2.3), FlightModel::vacuum(9.81));
        d.plate = steel(deg);
        d.tangential = Some(CundallStrack::new(mu, CundallStrack::mindlin_ratio(0.25).unwrap()).unwrap());
        let r = run(&d, None).unwrap();
        let e_t = r.restitution_tangential.unwrap();
        let theta = f64::to_radians(deg);
        let e_n = r.restitution_normal;
        let sliding = 1.0 - mu * (1.0 + e_n) / theta.tan();
        println!(
            "{deg}: e_n {e_n} e_t {e_t} sliding {sliding} angle {} ω {}",
            r.rebound_angle_deg, r.angular_velocity
        );
        if sliding > 5.0 / 7.0 {
            assert!((e_t - sliding).abs() < 1e-6, "{deg}: {e_t} against {sliding}");
        }
        let m = d.body.mass();
        let ke_in = 0.5 * m * (r.impact_velocity[0].powi(2) + r.impact_velocity[1].powi(2));
        let inertia = 0.4 * m * d.body.radius().powi(2);
        let ke_out = 0.5 * m * (r.rebound_velocity[0].powi(2) + r.rebound_velocity[1].powi(2))
            + 0.5 * inertia * r.angular_velocity.powi(2);
        assert!(ke_out <= ke_in * (1.0 + 1e-9));
        let _ = AnyLaw::name(&d.law);
    }
}

#[test]
fn preset_calibrations_put_the_et_minimum_and_the_valid_fraction_where_the_paper_has_them() {
    use granulab::rigs::drop::calibration::angle_of_minimum;
    use granulab::rigs::drop::presets::{calibration, steel_plate};
    use granulab::rigs::drop::series::{Series, Variability, run_series};
    for (id, angle, fraction) in [
        ("gamma_alumina", 30.0, 0.8f64),
        ("zeolite_4a", 30.0, 0.3),
        ("sodium_benzoate_coarse", 20.0, 0.2),
    ] {
        let m = library().get(id).unwrap();
        let t0 = std::time::Instant::now();
        let c = calibration(m);
        println!("{id}: {c:?} in {:?}", t0.elapsed());
        let ratio = CundallStrack::mindlin_ratio(0.25).unwrap();
        let mut d = preset_drop(id, Release::Velocity(2.3), FlightModel::vacuum(9.81));
        d.tangential = Some(CundallStrack::new(c.friction, ratio).unwrap());
        let a = angle_of_minimum(&d, steel_plate(), c.friction, ratio)
            .unwrap()
            .to_degrees();
        assert!((a - angle).abs() < 0.5, "{id}: minimum at {a}°");
        // a series of 400 drops: the valid fraction within 3 standard errors of the paper's
        let law = m.drop_law;
        let s = Series {
            drop: Drop {
                release: Release::Height(0.3),
                ..d
            },
            law_for_diameter: &|_| Some(law),
            variability: Variability {
                diameter_range: m.diameter_range_m,
                stiffness_std: 0.1,
                tilt_std: c.tilt_std,
                restitution_std: 0.0,
            },
            valid_drops: 400,
            max_drops: 400,
            max_rebound_angle_deg: 8.0,
            seed: 7,
        };
        let r = run_series(&s, None).unwrap();
        let f = r.valid().count() as f64 / r.drops.len() as f64;
        let se = (fraction * (1.0 - fraction) / 400.0).sqrt();
        println!("{id}: valid {f} e {:?}", r.restitution());
        assert!((f - fraction).abs() < 3.0 * se, "{id}: {f}");
    }
}

#[test]
fn each_estimate_of_the_model_report_against_the_effect_it_estimates() {
    use granulab::rigs::drop::effects::drag_on_fall;
    for id in ["gamma_alumina", "zeolite_13x", "sodium_benzoate_coarse"] {
        for h in [0.02, 0.2, 1.5] {
            let base = preset_drop(id, Release::Height(h), FlightModel::vacuum(9.81));
            let speed = |flight: FlightModel| {
                let mut d = base;
                d.flight = flight;
                -run(&d, None).unwrap().impact_velocity[1]
            };
            let vac = speed(FlightModel::vacuum(9.81));
            let with = |drag, buoyancy, added_mass| FlightModel {
                gravity: 9.81,
                fluid: Some(air()),
                drag,
                buoyancy,
                added_mass,
            };
            // drag: the first-order estimate ∫F_D dz/(2mgh) against the integrated loss
            let actual = 1.0 - speed(with(true, false, false)) / vac;
            let est = drag_on_fall(&base.body, &air(), 9.81, h);
            assert!(
                est / actual > 0.9 && est / actual < 1.6,
                "{id} {h}: drag {est} against {actual}"
            );
            // buoyancy ρ_f/(2ρ1) and added mass ρ_f/(4ρ1) on the impact velocity
            let rho_ratio = air().density / base.body.density;
            let b = 1.0 - speed(with(false, true, false)) / vac;
            assert!((b / (0.5 * rho_ratio) - 1.0).abs() < 0.01, "{id}: buoyancy {b}");
            let a = speed(with(false, true, false)) / speed(with(false, true, true)) - 1.0;
            assert!((a / (0.25 * rho_ratio) - 1.0).abs() < 0.01, "{id}: added mass {a}");
        }
        // gravity during the contact: m g/F_max bounds its effect on e and t_c (for the
        // linear Walton–Braun springs e is unchanged exactly: the loading and unloading
        // works shift by the same 2mg/F_max)
        let mut d = preset_drop(id, Release::Velocity(0.5), FlightModel::vacuum(9.81));
        let off = run(&d, None).unwrap();
        d.gravity_during_contact = true;
        let on = run(&d, None).unwrap();
        let est = d.body.mass() * 9.81 / off.impact.max_force_n;
        let de = (on.restitution_normal / off.restitution_normal - 1.0).abs();
        let dt = (on.impact.contact_time_s / off.impact.contact_time_s - 1.0).abs();
        assert!(de < 1e-9 && dt > 0.0 && dt < 3.0 * est, "{id}: {de} {dt} against {est}");
    }
}

/// Mean stated uncertainty of the camera's e over 8 seeds, the fits over the same 2.5 ms
/// of flight on each side (10 frames at 4000 fps).
fn mean_uncertainty(fps: f64, pixel: f64) -> f64 {
    let mut sum = 0.0;
    for seed in 0..8 {
        let mut d = preset_drop("gamma_alumina", Release::Height(0.1), FlightModel::vacuum(9.81));
        d.filming = Some(Filming {
            camera: Camera {
                seed,
                fps,
                pixel_size_m: pixel,
                ..Camera::default()
            },
            fit_frames: (10.0 * fps / 4000.0).round() as usize,
            max_frames: 5000,
            window: None,
        });
        let r = run(&d, None).unwrap();
        sum += r.film.unwrap().measurement.unwrap().restitution_uncertainty;
    }
    sum / 8.0
}

#[test]
fn the_cameras_uncertainty_shrinks_with_fps_and_finer_pixels() {
    let by_fps: Vec<f64> = [2000.0, 4000.0, 8000.0]
        .iter()
        .map(|f| mean_uncertainty(*f, 60e-6))
        .collect();
    assert!(by_fps.windows(2).all(|w| w[1] < w[0]), "{by_fps:?}");
    let by_pixel: Vec<f64> = [120e-6, 60e-6, 30e-6]
        .iter()
        .map(|p| mean_uncertainty(4000.0, *p))
        .collect();
    assert!(by_pixel.windows(2).all(|w| w[1] < w[0]), "{by_pixel:?}");
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    #[test]
    fn no_oblique_impact_gains_energy(angle in 0.0f64..80.0, mu in 0.0f64..1.0, v in 0.3f64..5.0, which in 0usize..3) {
        let id = ["gamma_alumina", "zeolite_4a", "sodium_benzoate_coarse"][which];
        let mut d = preset_drop(id, Release::Velocity(v), FlightModel::vacuum(9.81));
        d.plate = steel(angle);
        d.tangential = Some(CundallStrack::new(mu, CundallStrack::mindlin_ratio(0.25).unwrap()).unwrap());
        let r = run(&d, None).unwrap();
        let m = d.body.mass();
        let ke_in = 0.5 * m * (r.impact_velocity[0].powi(2) + r.impact_velocity[1].powi(2));
        let inertia = 0.4 * m * d.body.radius().powi(2);
        let ke_out = 0.5 * m * (r.rebound_velocity[0].powi(2) + r.rebound_velocity[1].powi(2)) + 0.5 * inertia * r.angular_velocity.powi(2);
        proptest::prop_assert!(ke_out <= ke_in * (1.0 + 1e-9), "{} > {}", ke_out, ke_in);
    }
}
