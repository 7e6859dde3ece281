//! The free-fall rig through the real router: numbers against Table 7, closed forms and
//! the paper's figures, every format, the spec's schemas, the bad requests, and a user's
//! own film (PNG frames with a reflection, a ZIP, a frame table) measured like a
//! simulated one.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use granulab::api::app;
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

mod common;
use common::http::{assert_schema, error_fields, post_json};

async fn post(path: &str, body: &Value) -> (StatusCode, Value) {
    let (s, _, b) = post_json(path, &body.to_string(), "application/json").await;
    (s, serde_json::from_slice(&b).unwrap_or(Value::Null))
}

fn table7(id: &str) -> f64 {
    match id {
        "gamma_alumina" => 0.735,
        "zeolite_4a" => 0.653,
        "zeolite_13x" => 0.644,
        _ => 0.53,
    }
}

#[tokio::test]
async fn one_drop_gives_table7_three_ways_with_its_report() {
    for id in ["gamma_alumina", "zeolite_4a", "sodium_benzoate_coarse"] {
        let (s, v) = post("/api/v1/drop", &json!({"material": id, "height_m": 0.16})).await;
        assert_eq!(s, StatusCode::OK, "{v}");
        assert_schema("DropResponse", &v);
        let e = v["restitution"]["true"].as_f64().unwrap();
        // Walton–Braun presets: e = √(k_L/k_U) (Eq. 46), Table 7 to its printed digits
        let law = &v["model"]["law"];
        let wb = (law["loading_stiffness_n_per_m"].as_f64().unwrap()
            / law["unloading_stiffness_n_per_m"].as_f64().unwrap())
        .sqrt();
        assert!((e - wb).abs() < 1e-9, "{id}: {e} against {wb}");
        assert!((e - table7(id)).abs() < 0.0025, "{id}: {e}");
        // the camera within 3 standard errors of the true e
        let cam = v["restitution"]["camera"].as_f64().unwrap();
        let sigma = v["restitution"]["camera_uncertainty"].as_f64().unwrap();
        assert!(
            (cam - e).abs() < 3.0 * sigma && sigma < 0.01,
            "{id}: {cam} ± {sigma} against {e}"
        );
        // from heights: biased low by drag, about 3 % at 0.16 m
        let h = v["restitution"]["from_heights"].as_f64().unwrap();
        assert!(h < e && h > 0.93 * e, "{id}: {h}");
        // the report names every effect, and drag is included at 0.16 m, buoyancy not
        let report = v["model_report"].as_array().unwrap();
        let line = |name: &str| {
            report
                .iter()
                .find(|l| l["effect"] == name)
                .unwrap_or_else(|| panic!("{name}"))
        };
        for name in [
            "drag",
            "buoyancy",
            "gravity_during_contact",
            "target_compliance",
            "elastic_waves",
            "plate_thickness",
            "yield",
        ] {
            let _ = line(name);
        }
        assert_eq!(line("drag")["included"], true);
        assert_eq!(line("buoyancy")["included"], false);
        // the fall time of a fall slowed by drag exceeds the vacuum one
        assert!(v["fall_time_s"].as_f64().unwrap() > (2.0 * 0.16 / 9.81f64).sqrt());
        assert!(v["frames"].as_array().unwrap().len() > 20);
    }
}

#[tokio::test]
async fn vacuum_and_a_given_speed_are_exact() {
    let (s, v) = post(
        "/api/v1/drop",
        &json!({"material": "zeolite_4a", "height_m": 0.5, "air": "vacuum", "camera": false}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let v_in = v["impact_velocity_m_per_s"].as_f64().unwrap();
    assert!((v_in / (2.0 * 9.81 * 0.5f64).sqrt() - 1.0).abs() < 1e-12);
    let e = v["restitution"]["true"].as_f64().unwrap();
    assert!((v["restitution"]["from_heights"].as_f64().unwrap() / e - 1.0).abs() < 1e-9);
    assert!(v["camera"].is_null() && v["frames"].is_null());
    // a given speed: no fall simulated, said so
    let (_, v) = post(
        "/api/v1/drop",
        &json!({"material": "zeolite_4a", "impact_velocity_m_per_s": 3.0, "camera": false}),
    )
    .await;
    assert!((v["impact_velocity_m_per_s"].as_f64().unwrap() - 3.0).abs() < 1e-12);
    let fall = v["model_report"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["effect"] == "fall")
        .unwrap();
    assert_eq!(fall["included"], false);
    assert!(v["fall_time_s"].is_null());
}

#[tokio::test]
async fn csv_svg_and_the_same_bytes_for_the_same_request() {
    let body = json!({"material": "gamma_alumina", "height_m": 0.05});
    let (s, ct, b) = post_json("/api/v1/drop", &body.to_string(), "text/csv").await;
    assert_eq!((s, ct.as_str()), (StatusCode::OK, "text/csv; charset=utf-8"));
    let text = String::from_utf8(b).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_s,x_m,z_m,vx_m_per_s,vz_m_per_s"));
    assert_eq!(lines.next(), Some("s,m,m,m/s,m/s"));
    assert_eq!(lines.count(), 200);
    let (_, _, b) = post_json("/api/v1/drop?table=frames", &body.to_string(), "text/csv").await;
    let text = String::from_utf8(b).unwrap();
    assert!(text.starts_with("frame,time_s,x_px,y_px,x_m,z_m\n-,s,px,px,m,m\n"));
    for chart in ["trajectory", "restitution"] {
        let (s, ct, b) = post_json(
            &format!("/api/v1/drop?chart={chart}"),
            &body.to_string(),
            "image/svg+xml",
        )
        .await;
        assert_eq!((s, ct.as_str()), (StatusCode::OK, "image/svg+xml"));
        assert!(String::from_utf8(b).unwrap().contains("<svg"));
    }
    // determinism: the same bytes but the wall time
    let strip = |mut v: Value| {
        v["solver"]["wall_time_s"] = Value::Null;
        v["impact"]["solver"]["wall_time_s"] = Value::Null;
        v.to_string()
    };
    let (_, a) = post("/api/v1/drop", &body).await;
    let (_, b) = post("/api/v1/drop", &body).await;
    assert_eq!(strip(a), strip(b));
}

#[tokio::test]
async fn bad_requests_are_refused_with_the_field() {
    let cases = [
        (json!({"material": "gamma_alumina", "height_m": -1}), "/height_m"),
        (
            json!({"material": "gamma_alumina", "target": {"inclination_deg": 90}}),
            "/target/inclination_deg",
        ),
        (
            json!({"material": "gamma_alumina", "camera": {"width_px": 100000, "height_px": 10000}}),
            "/camera/width_px",
        ),
        (
            json!({"material": "gamma_alumina", "camera": {"width_px": 40000, "height_px": 40000}}),
            "/camera",
        ),
        (
            json!({"material": "gamma_alumina", "camera": {"fps": 0}}),
            "/camera/fps",
        ),
        (
            json!({"material": "gamma_alumina", "camera": {"colour": true}}),
            "/camera/colour",
        ),
        (json!({"material": "gamma_alumina", "air": "water"}), "/air"),
        (
            json!({"material": "gamma_alumina", "height_m": 0.1, "impact_velocity_m_per_s": 1}),
            "/impact_velocity_m_per_s",
        ),
        (json!({"material": "gamma_alumina", "model": "everything"}), "/model"),
        (
            json!({"material": "gamma_alumina", "target": {"type": "glass"}}),
            "/target/type",
        ),
        (json!({"material": "gamma_alumina", "tolerance": 0}), "/tolerance"),
        (json!({"diameter_m": 1e-3}), "/density_kg_m3"),
    ];
    for (body, pointer) in cases {
        let (s, v) = post("/api/v1/drop", &body).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{body}: {v}");
        let fields = error_fields(&v);
        assert!(fields.contains(&pointer), "{pointer} in {fields:?} for {body}");
    }
    // a series of 1e9 drops is refused before computing
    let (s, v) = post(
        "/api/v1/drop/series",
        &json!({"material": "gamma_alumina", "valid_drops": 1_000_000_000u64}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/valid_drops");
    let (s, v) = post(
        "/api/v1/drop/series",
        &json!({"material": "gamma_alumina", "colour": 1}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["field"], "/colour");
    // valid drops that can never be reached: a bounded number of drops and the reason
    let (s, v) = post(
        "/api/v1/drop/series",
        &json!({"material": "zeolite_4a", "camera": false, "valid_drops": 10, "max_drops": 40, "max_rebound_angle_deg": 0.001}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("DropSeriesResponse", &v);
    assert_eq!(v["end_reason"], "max_drops");
    assert_eq!(v["drops"], 40);
    assert!(v["end_detail"].as_str().unwrap().contains("only"));
}

#[tokio::test]
async fn series_of_fifty_valid_drops_like_table7() {
    for id in ["gamma_alumina", "zeolite_4a", "zeolite_13x", "sodium_benzoate_coarse"] {
        let (s, v) = post(
            "/api/v1/drop/series",
            &json!({"material": id, "height_m": 0.3, "include_drops": true}),
        )
        .await;
        assert_eq!(s, StatusCode::OK, "{v}");
        assert_schema("DropSeriesResponse", &v);
        assert_eq!(v["valid_drops"], 50);
        assert_eq!(v["end_reason"], "complete");
        // the mean e_n as the camera measures it, against Table 7
        let e = v["restitution_normal"]["mean"].as_f64().unwrap();
        assert!((e - table7(id)).abs() < 0.006, "{id}: {e}");
        // every valid drop's rebound within 8°, the valid fraction near the paper's (a
        // calibration round trip: the tilt's spread is fitted to it; what this checks
        // independently is that the fitted spread, derived from a single tilted drop,
        // carries over to a population of diameters, stiffnesses and e)
        let drops = v["single_drops"].as_array().unwrap();
        assert_eq!(drops.len() as u64, v["drops"].as_u64().unwrap());
        for d in drops.iter().filter(|d| d["valid"] == true) {
            assert!(d["rebound_angle_deg"].as_f64().unwrap().abs() <= 8.0);
        }
        let paper = v["paper"]["valid_fraction"].as_f64().unwrap();
        let f = v["valid_fraction"].as_f64().unwrap();
        let n = v["drops"].as_f64().unwrap();
        assert!(
            (f - paper).abs() < 3.0 * (paper * (1.0 - paper) / n).sqrt() + 0.02,
            "{id}: {f} against {paper}"
        );
        let counts: u64 = v["histogram"]["counts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c.as_u64().unwrap())
            .sum();
        assert_eq!(counts, 50);
    }
}

#[tokio::test]
async fn sweeps_show_figs_31_36_and_37() {
    // Fig. 31: e independent of the impact velocity for these granules
    let (s, v) = post(
        "/api/v1/drop/sweep",
        &json!({"material": "zeolite_13x", "camera": false, "sweep": {"velocities_m_per_s": [0.5, 1.0, 2.0, 3.0, 4.5]}}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("DropSweepResponse", &v);
    let e: Vec<f64> = v["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["restitution_normal"].as_f64().unwrap())
        .collect();
    assert!(e.iter().all(|x| (x - e[0]).abs() < 1e-6), "{e:?}");
    // Fig. 36: e_n flat, e_t with its minimum near 30° (γ-Al₂O₃, μ fitted to it)
    let angles: Vec<f64> = (1..=16).map(|i| 5.0 * i as f64).collect();
    let (_, v) = post(
        "/api/v1/drop/sweep",
        &json!({"material": "gamma_alumina", "camera": false, "sweep": {"angles_deg": angles}}),
    )
    .await;
    let pts = v["points"].as_array().unwrap();
    let e_n: Vec<f64> = pts.iter().map(|p| p["restitution_normal"].as_f64().unwrap()).collect();
    assert!(e_n.iter().all(|x| (x - e_n[0]).abs() < 1e-6));
    let e_t: Vec<f64> = pts
        .iter()
        .map(|p| p["restitution_tangential"].as_f64().unwrap())
        .collect();
    let k = (0..e_t.len()).min_by(|a, b| e_t[*a].total_cmp(&e_t[*b])).unwrap();
    assert!((angles[k] - 30.0).abs() <= 5.0, "minimum at {}", angles[k]);
    // gross sliding at large angles: e_t = 1 − μ(1 + e_n)cot Θ
    let mu = v["model"]["tangential"]["friction_coefficient"].as_f64().unwrap();
    for (p, a) in pts.iter().zip(&angles).filter(|(_, a)| **a >= 60.0) {
        let th = a.to_radians();
        let closed = 1.0 - mu * (1.0 + e_n[0]) / th.tan();
        assert!(
            (p["restitution_tangential"].as_f64().unwrap() - closed).abs() < 1e-6,
            "{a}°"
        );
    }
    // Fig. 37: the rebound angle grows with the impact angle, the spin peaks between
    let rebound: Vec<f64> = pts.iter().map(|p| p["rebound_angle_deg"].as_f64().unwrap()).collect();
    assert!(rebound.windows(2).all(|w| w[1] > w[0]));
    let w: Vec<f64> = pts
        .iter()
        .map(|p| p["angular_velocity_rad_per_s"].as_f64().unwrap())
        .collect();
    let kw = (0..w.len()).max_by(|a, b| w[*a].total_cmp(&w[*b])).unwrap();
    assert!(kw > 0 && kw < w.len() - 1, "{w:?}");
}

#[tokio::test]
async fn frames_as_png_and_a_contact_sheet() {
    let body =
        json!({"material": "gamma_alumina", "height_m": 0.05, "frames_png": {"around_impact": 3, "tile_px": 64}});
    let (s, ct, b) = post_json("/api/v1/drop/frames", &body.to_string(), "image/png").await;
    assert_eq!(
        (s, ct.as_str()),
        (StatusCode::OK, "image/png"),
        "{}",
        String::from_utf8_lossy(&b)
    );
    let img = granulab::rigs::drop::camera::decode_png(&b, 1 << 22).unwrap();
    assert_eq!((img.width, img.height), (6 * 64 + 5 * 2, 64));
    let (_, _, b2) = post_json("/api/v1/drop/frames", &body.to_string(), "image/png").await;
    assert_eq!(b, b2);
    // one whole frame, by its number in the frame table
    let (_, v) = post("/api/v1/drop", &json!({"material": "gamma_alumina", "height_m": 0.05})).await;
    let n = v["frames"][3]["frame"].as_u64().unwrap();
    let body = json!({"material": "gamma_alumina", "height_m": 0.05, "frames_png": {"frame": n}});
    let (s, _, b) = post_json("/api/v1/drop/frames", &body.to_string(), "image/png").await;
    assert_eq!(s, StatusCode::OK);
    let img = granulab::rigs::drop::camera::decode_png(&b, 1 << 22).unwrap();
    assert_eq!((img.width, img.height), (512, 256));
    // tracked again, the frame gives the table's centre
    let spot = granulab::rigs::drop::tracking::locate(&img, None, 50.0).unwrap();
    assert!((spot.centre[0] - v["frames"][3]["x_px"].as_f64().unwrap()).abs() < 1e-9);
    assert!((spot.centre[1] - v["frames"][3]["y_px"].as_f64().unwrap()).abs() < 1e-9);
    let body = json!({"material": "gamma_alumina", "height_m": 0.05, "frames_png": {"frame": 1_000_000}});
    let (s, _, _) = post_json("/api/v1/drop/frames", &body.to_string(), "image/png").await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
}

/// The rendered frames of a simulated drop as PNG, with a dimmer reflection of the
/// granule mirrored below the plate row added to each.
fn rendered_film(with_reflection: bool) -> (Vec<Vec<u8>>, f64, f64) {
    use granulab::rigs::drop::camera::{Camera, encode_png, render};
    use granulab::rigs::drop::flight::{Body, FlightModel};
    use granulab::rigs::drop::presets::steel_plate;
    use granulab::rigs::drop::run::exposure_at;
    use granulab::rigs::drop::{Drop, Filming, Release, run};
    let m = granulab::materials::library().get("gamma_alumina").unwrap();
    let cam = Camera {
        noise: 3.0,
        seed: 11,
        ..Camera::default()
    };
    let d = Drop {
        body: Body {
            diameter: m.diameter.value,
            density: m.density.value,
        },
        law: m.drop_law,
        tangential: None,
        release: Release::Height(0.08),
        flight: FlightModel::vacuum(9.81),
        gravity_during_contact: false,
        plate: steel_plate(),
        tilt: 0.0,
        solver: Default::default(),
        filming: Some(Filming {
            camera: cam,
            fit_frames: 10,
            max_frames: 5000,
            window: Some(14),
        }),
    };
    let r = run(&d, None).unwrap();
    let film = r.film.as_ref().unwrap();
    let r_px = d.body.radius() / cam.pixel_size_m;
    let plate_row = cam.origin_px[1];
    let pngs = film
        .frames
        .iter()
        .map(|f| {
            let time = film.first_frame_s + f.frame as f64 / cam.fps;
            let mut img = render(&cam, &exposure_at(&r, &cam, time, r_px), f.frame, true, false);
            if with_reflection {
                // the mirror image in the polished plate, at 40 % of the brightness
                let copy = img.clone();
                for j in 0..img.height {
                    let src = 2.0 * plate_row - j as f64 - 1.0 + 2.0 * r_px;
                    if src >= 0.0 && (src as u32) < img.height && (j as f64) > plate_row {
                        for i in 0..img.width {
                            let v = copy.at(i, src as u32) as f64 * 0.4;
                            let k = (j * img.width + i) as usize;
                            img.pixels[k] = img.pixels[k].max(v as u8);
                        }
                    }
                }
            }
            encode_png(&img)
        })
        .collect();
    (pngs, r.restitution_normal, plate_row)
}

fn multipart(fields: &[(&str, &str)], files: &[(&str, &str, &str, Vec<u8>)]) -> (String, Vec<u8>) {
    let boundary = "granulab-test-boundary";
    let mut body = Vec::new();
    for (name, value) in fields {
        body.extend(
            format!("--{boundary}\r\nContent-Disposition: form-data; name=\"{name}\"\r\n\r\n{value}\r\n").as_bytes(),
        );
    }
    for (name, file, ct, bytes) in files {
        body.extend(
            format!("--{boundary}\r\nContent-Disposition: form-data; name=\"{name}\"; filename=\"{file}\"\r\nContent-Type: {ct}\r\n\r\n")
                .as_bytes(),
        );
        body.extend(bytes);
        body.extend(b"\r\n");
    }
    body.extend(format!("--{boundary}--\r\n").as_bytes());
    (format!("multipart/form-data; boundary={boundary}"), body)
}

async fn send(ct: &str, body: Vec<u8>) -> (StatusCode, Value) {
    let resp = app()
        .oneshot(
            Request::post("/api/v1/drop/analysis")
                .header(header::CONTENT_TYPE, ct)
                .body(Body::from(body))
                .unwrap(),
        )
        .await
        .unwrap();
    let s = resp.status();
    let b = resp.into_body().collect().await.unwrap().to_bytes();
    (s, serde_json::from_slice(&b).unwrap_or(Value::Null))
}

#[tokio::test]
async fn a_users_film_is_measured_like_a_simulated_one() {
    let (pngs, e_true, plate_row) = rendered_film(true);
    let row = plate_row.to_string();
    let settings = [
        ("fps", "4000"),
        ("pixel_size_m", "6e-5"),
        ("plate_row_px", row.as_str()),
    ];
    let files: Vec<(&str, &str, &str, Vec<u8>)> = pngs
        .iter()
        .map(|p| ("frame", "f.png", "image/png", p.clone()))
        .collect();
    let (ct, body) = multipart(&settings, &files);
    let (s, v) = send(&ct, body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("FilmAnalysis", &v);
    assert_eq!(v["frames_tracked"].as_u64().unwrap() as usize, pngs.len());
    // the reflection lies below the plate row, which is left out of the tracking
    assert_eq!(v["frames_with_other_objects"], 0, "{}", v["frames_with_other_objects"]);
    let m = &v["measurement"];
    let (e, sigma) = (
        m["restitution"].as_f64().unwrap(),
        m["restitution_uncertainty"].as_f64().unwrap(),
    );
    assert!(
        (e - e_true).abs() < 3.0 * sigma && sigma < 0.01,
        "{e} ± {sigma} against {e_true}"
    );
    assert_eq!(v["evaluated"], "where the granule's lowest point meets the plate row");
    // the same frames as a ZIP, and without the plate row (the fits meet each other)
    let mut zip_bytes = Vec::new();
    {
        let mut z = zip::ZipWriter::new(std::io::Cursor::new(&mut zip_bytes));
        for (k, p) in pngs.iter().enumerate() {
            z.start_file(format!("frame_{k:04}.png"), zip::write::SimpleFileOptions::default())
                .unwrap();
            std::io::Write::write_all(&mut z, p).unwrap();
        }
        z.finish().unwrap();
    }
    let (ct, body) = multipart(
        &[("fps", "4000"), ("pixel_size_m", "6e-5")],
        &[("frames_zip", "film.zip", "application/zip", zip_bytes)],
    );
    let (s, v2) = send(&ct, body).await;
    assert_eq!(s, StatusCode::OK, "{v2}");
    let e2 = v2["measurement"]["restitution"].as_f64().unwrap();
    let s2 = v2["measurement"]["restitution_uncertainty"].as_f64().unwrap();
    assert!((e2 - e_true).abs() < 3.0 * s2, "{e2} ± {s2}");
    // the frame table of the first analysis, as CSV and as JSON: the same e
    let rows: Vec<(u64, f64, f64)> = v["frames"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| {
            (
                f["frame"].as_u64().unwrap(),
                f["x_px"].as_f64().unwrap(),
                f["y_px"].as_f64().unwrap(),
            )
        })
        .collect();
    let mut csv_text = "frame,x_px,y_px\n1,px,px\n".to_string();
    for (f, x, y) in &rows {
        csv_text.push_str(&format!("{f},{x},{y}\n"));
    }
    let (ct, body) = multipart(
        &settings,
        &[("frame_table", "t.csv", "text/csv", csv_text.into_bytes())],
    );
    let (s, v3) = send(&ct, body).await;
    assert_eq!(s, StatusCode::OK, "{v3}");
    // without the tracked radius the plate is not used: the fits meet each other
    assert_eq!(v3["evaluated"], "where the fits before and after the impact meet");
    let e3 = v3["measurement"]["restitution"].as_f64().unwrap();
    assert!((e3 - e2).abs() < 1e-9, "{e3} against {e2}");
    let frames: Vec<Value> = rows
        .iter()
        .map(|(f, x, y)| json!({"frame": f, "x_px": x, "y_px": y}))
        .collect();
    let (s, v4) = send(
        "application/json",
        json!({"fps": 4000, "pixel_size_m": 6e-5, "frames": frames})
            .to_string()
            .into_bytes(),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v4}");
    assert!((v4["measurement"]["restitution"].as_f64().unwrap() - e3).abs() < 1e-12);
    // bad films
    let (ct, body) = multipart(
        &[("pixel_size_m", "6e-5")],
        &[("frame", "a.png", "image/png", pngs[0].clone())],
    );
    let (s, v) = send(&ct, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/fps");
    let (ct, body) = multipart(&settings, &[("frame", "a.png", "image/png", b"not a png".to_vec())]);
    let (s, v) = send(&ct, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/frame/0");
    let (s, _) = send("text/plain", b"hello".to_vec()).await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE);
}

#[tokio::test]
async fn the_reduced_model_agrees_with_the_full_one_within_the_tolerance() {
    for id in ["gamma_alumina", "zeolite_13x", "sodium_benzoate_coarse"] {
        for h in [0.02, 0.3, 1.5] {
            for incl in [0.0, 30.0] {
                let body = |model: &str| json!({"material": id, "height_m": h, "target": {"inclination_deg": incl}, "camera": false, "model": model});
                let (_, r) = post("/api/v1/drop", &body("reduced")).await;
                let (_, f) = post("/api/v1/drop", &body("full")).await;
                let get = |v: &Value, p: &str| v.pointer(p).and_then(Value::as_f64);
                for p in [
                    "/restitution/true",
                    "/restitution/tangential_true",
                    "/restitution/from_heights",
                    "/impact_velocity_m_per_s",
                    "/rebound_velocity_m_per_s",
                    "/rebound_height_m",
                    "/impact/max_force_n",
                    "/impact/contact_time_s",
                    "/angular_velocity_rad_per_s",
                ] {
                    if let (Some(a), Some(b)) = (get(&r, p), get(&f, p)) {
                        assert!(
                            (a - b).abs() <= 1e-3 * b.abs().max(1e-12),
                            "{id} h {h} Θ {incl} {p}: {a} against {b}"
                        );
                    }
                }
                // the full model includes every effect the rig has
                let included = |v: &Value, name: &str| {
                    v["model_report"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .find(|l| l["effect"] == name)
                        .unwrap()["included"]
                        == true
                };
                for name in ["drag", "buoyancy", "added_mass", "gravity_during_contact"] {
                    assert!(included(&f, name), "{name}");
                }
                assert!(!included(&r, "buoyancy"));
            }
        }
    }
}

#[tokio::test]
async fn the_marker_measures_the_spin_and_the_fits_the_rebound_angle() {
    for incl in [20.0, 40.0] {
        let (s, v) = post(
            "/api/v1/drop",
            &json!({"material": "gamma_alumina", "height_m": 0.3, "target": {"inclination_deg": incl}}),
        )
        .await;
        assert_eq!(s, StatusCode::OK, "{v}");
        let m = &v["camera"]["measurement"];
        let w_true = v["angular_velocity_rad_per_s"].as_f64().unwrap();
        let (w, sw) = (
            m["angular_velocity_rad_per_s"].as_f64().unwrap(),
            m["angular_velocity_uncertainty_rad_per_s"].as_f64().unwrap(),
        );
        assert!(
            w_true > 100.0 && (w - w_true).abs() < 3.0 * sw.max(1e-3 * w_true),
            "{incl}°: ω {w} ± {sw} against {w_true}"
        );
        let a_true = v["rebound_angle_deg"].as_f64().unwrap();
        let (a, sa) = (
            m["rebound_angle_deg"].as_f64().unwrap(),
            m["rebound_angle_uncertainty_deg"].as_f64().unwrap(),
        );
        assert!(
            (a - a_true).abs() < 3.0 * sa.max(0.01),
            "{incl}°: {a} ± {sa} against {a_true}"
        );
        let et = v["restitution"]["tangential_true"].as_f64().unwrap();
        assert!((m["tangential_restitution"].as_f64().unwrap() - et).abs() < 0.005);
    }
}

#[tokio::test]
async fn the_impact_route_reports_its_effects_too() {
    // γ-Al₂O₃ with Hertz on the steel plate: docs/PHYSICS.md §0.3, the plate lowers F_max by 2.6 %
    let (s, v) = post(
        "/api/v1/impact",
        &json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "velocity_m_per_s": 5}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("ImpactResponse", &v);
    let report = v["model_report"].as_array().unwrap();
    let line = |name: &str| report.iter().find(|l| l["effect"] == name).unwrap().clone();
    let c = line("target_compliance");
    assert_eq!(c["included"], true);
    assert!((c["estimate"].as_f64().unwrap() - 0.026).abs() < 0.004, "{c}");
    // at 5 m/s an elastic law misses yield (v_F ≈ 3.2 m/s by route B)
    assert!(line("yield")["estimate"].as_f64().unwrap() > 0.01);
    assert_eq!(line("gravity_during_contact")["included"], false);
    let (_, v) = post(
        "/api/v1/impact",
        &json!({"material": "gamma_alumina", "gravity_m_per_s2": 9.81, "initial_gap_m": 1e-3}),
    )
    .await;
    let g = v["model_report"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["effect"] == "gravity_during_contact")
        .unwrap()
        .clone();
    assert_eq!(g["included"], true);
}

#[tokio::test]
async fn the_papers_plate_is_too_thin_for_zeolites_at_half_a_metre_per_second() {
    // docs/PHYSICS.md §2.6: with the Hertz contact time (Eq. 17, ν1 = 0.25, steel wall) zeolite
    // 4A at 0.5 m/s needs δ > v_l t/2 = 52.5 mm (v_l by Eq. 52); the paper's plate is 30 mm
    let (s, v) = post(
        "/api/v1/drop",
        &json!({"material": "zeolite_4a", "impact_velocity_m_per_s": 0.5, "law": {"type": "hertz"}, "camera": false}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let t = &v["target"];
    assert!((t["longitudinal_wave_speed_m_per_s"].as_f64().unwrap() - 5665.85).abs() < 0.01);
    assert!(
        (t["minimum_thickness_m"].as_f64().unwrap() / 52.5e-3 - 1.0).abs() < 0.01,
        "{t}"
    );
    assert_eq!(t["thick_enough"], false);
    assert!(
        v["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().starts_with("the plate (0.03 m) is thinner"))
    );
    // γ-Al₂O₃ at 4.5 m/s: thick enough, no warning
    let (_, v) = post(
        "/api/v1/drop",
        &json!({"material": "gamma_alumina", "impact_velocity_m_per_s": 4.5, "law": {"type": "hertz"}, "camera": false}),
    )
    .await;
    assert_eq!(v["target"]["thick_enough"], true);
    assert!(
        !v["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().starts_with("the plate"))
    );
}

/// Issue 22, defect 6: the rig's inputs are refused at the field the user sent, with the
/// reason in words; defaults follow the fields they depend on.
#[tokio::test]
async fn the_rigs_inputs_are_refused_at_the_fields_sent() {
    let cases = [
        // a fluid denser than the granule (1140 kg/m³): it would float, not fall
        (
            json!({"material": "zeolite_4a", "air": {"density_kg_m3": 1900, "viscosity_pa_s": 1e-3}}),
            "/air/density_kg_m3",
            "at least as dense as the granule",
        ),
        (
            json!({"material": "zeolite_4a", "impact_velocity_m_per_s": 2, "air": {"density_kg_m3": 1140, "viscosity_pa_s": 1e-3}}),
            "/air/density_kg_m3",
            "floats",
        ),
        // a viscosity below any gas (the drag's Reynolds number underflowed)
        (
            json!({"material": "zeolite_13x_table6", "air": {"density_kg_m3": 5e-324, "viscosity_pa_s": 5e-324}}),
            "/air/viscosity_pa_s",
            "out of range",
        ),
        // a fluid so viscous that the fall (Stokes settling, 1239 s) misses the flight limit
        (
            json!({"material": "zeolite_4a", "air": {"density_kg_m3": 1000, "viscosity_pa_s": 5}}),
            "/air/viscosity_pa_s",
            "settles at about",
        ),
        // a 10 µm granule settles in the library's air too slowly for a 0.1 m fall
        (
            json!({"diameter_m": 1e-5, "density_kg_m3": 2000, "law": {"type": "hertz", "youngs_modulus_pa": 1e9, "poisson_ratio": 0.25}}),
            "/diameter_m",
            "settles at about",
        ),
        (
            json!({"material": "gamma_alumina", "height_m": 1e-12}),
            "/height_m",
            "air cushion",
        ),
        (
            json!({"material": "gamma_alumina", "impact_velocity_m_per_s": 1e-143}),
            "/impact_velocity_m_per_s",
            "air cushion",
        ),
        (
            json!({"material": "gamma_alumina", "camera": {"fps": 1e5, "exposure_s": 1e-4}}),
            "/camera/exposure_s",
            "longer than one frame period",
        ),
    ];
    for (body, pointer, words) in cases {
        let (s, v) = post("/api/v1/drop", &body).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{body}: {v}");
        assert_eq!(v["errors"][0]["field"], pointer, "{body}: {v}");
        let message = v["errors"][0]["message"].as_str().unwrap();
        assert!(message.contains(words), "{body}: {message}");
    }
    // a dense gas at a tenth of a m/s²: Newton's drag holds the granule back (settling at
    // 0.088 m/s at most, 82 m take 930 s or more against the flight limit of 811 s)
    let (s, v) = post(
        "/api/v1/drop/sweep",
        &json!({"material": "gamma_alumina", "sweep": {"angles_deg": [0.0]}, "air": {"density_kg_m3": 71.3, "viscosity_pa_s": 1e-6}, "gravity_m_per_s2": 0.1, "height_m": 82.3}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["field"], "/air/density_kg_m3", "{v}");
    let (s, v) = post(
        "/api/v1/drop/sweep",
        &json!({"material": "zeolite_4a", "sweep": {"velocities_m_per_s": [4.0, 5e-324]}}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["field"], "/sweep/velocities_m_per_s/1");
    // at 200 000 fps the default exposure is one frame period (5 µs), not a refusal at a
    // field never sent
    let (s, v) = post(
        "/api/v1/drop",
        &json!({"material": "zeolite_4a", "camera": {"fps": 2e5}, "frames": false, "trajectory_points": 2}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["model"]["camera"]["exposure_s"], 5e-6);
}

/// A count written `139.0` is the whole number 139 on every drop route, inside the
/// camera too (schemathesis found `/camera/height_px`, `/camera/fit_frames`, `/max_drops`
/// refused).
#[tokio::test]
async fn whole_numbers_written_with_a_fraction_count_on_the_drop_routes() {
    let camera = json!({"fit_frames": 10.0, "height_px": 256.0, "width_px": 512.0, "seed": 3.0});
    let (s, v) = post(
        "/api/v1/drop",
        &json!({"material": "zeolite_4a", "camera": camera, "frames": false, "trajectory_points": 2.0}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["model"]["camera"]["fit_frames"], 10);
    assert_eq!(v["model"]["camera"]["height_px"], 256);
    let (s, v) = post(
        "/api/v1/drop/series",
        &json!({"material": "zeolite_4a", "camera": camera, "valid_drops": 3.0, "max_drops": 30.0}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, v) = post(
        "/api/v1/drop/sweep",
        &json!({"material": "zeolite_4a", "camera": camera, "sweep": {"velocities_m_per_s": [1, 2.0]}}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let (s, _, b) = post_json(
        "/api/v1/drop/frames",
        &json!({"material": "zeolite_4a", "camera": camera, "frames_png": {"around_impact": 2.0, "tile_px": 64.0}})
            .to_string(),
        "application/json",
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    assert!(b.starts_with(b"\x89PNG"));
    // the wrong shape is named in words
    let (s, v) = post("/api/v1/drop", &json!({"material": "zeolite_4a", "camera": 5})).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/camera");
    assert_eq!(
        v["errors"][0]["message"],
        "must be an object, true or false, got the number 5"
    );
}

/// The contact normal's tilt biases a series' e_n (issue 22, item 4): the series states the
/// bias, the mean of the true e_n against the plate less the e_n along each drop's tilted
/// normal. Checked against the kinematics of a rebound off a tilted normal, independent of
/// the engine: e_plate = e cos²ψ − e_t' sin²ψ with e_t' the restitution along the tilted
/// tangent (between −1 and 1), so the bias lies between −(e + 1)·⟨sin²ψ⟩ and 0 on a
/// horizontal plate; e_n along the contact normal is the law's, Table 7's 0.735.
#[tokio::test]
async fn a_series_states_the_tilts_bias_on_e_n() {
    let (s, v) = post(
        "/api/v1/drop/series",
        &json!({"material": "gamma_alumina", "camera": false, "include_drops": true}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("DropSeriesResponse", &v);
    let b = v["tilt_bias"]["restitution_normal"].as_f64().unwrap();
    let sin2: Vec<f64> = v["single_drops"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["valid"] == true)
        .map(|d| d["tilt_deg"].as_f64().unwrap().to_radians().sin().powi(2))
        .collect();
    let m = sin2.iter().sum::<f64>() / sin2.len() as f64;
    assert!(
        b <= 0.0 && b >= -(0.735 + 1.0) * m - 1e-9,
        "bias {b} against ⟨sin²ψ⟩ {m}"
    );
    assert!(b < -1e-5, "a tilt of some degrees biases e_n visibly: {b}");
    let rel = v["tilt_bias"]["relative"].as_f64().unwrap();
    assert!((rel - b / 0.735).abs() < 0.01 * rel.abs(), "{rel} against {b}");
    let note = v["tilt_bias"]["note"].as_str().unwrap();
    assert!(note.contains("lower") && note.contains('%'), "{note}");
    eprintln!("normal incidence: {note}");
    // oblique incidence (a 30° plate): the bias is stated there too, and larger
    let (s, w) = post(
        "/api/v1/drop/series",
        &json!({"material": "gamma_alumina", "camera": false, "target": {"inclination_deg": 30.0}, "max_drops": 2000}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{w}");
    let bo = w["tilt_bias"]["restitution_normal"].as_f64().unwrap();
    eprintln!("at 30°: {}", w["tilt_bias"]["note"]);
    assert!(bo.abs() > b.abs(), "oblique {bo} against normal {b}");
}
