//! A lab's films through `POST /api/v1/drop/analysis` (issue 22, defects 1–3): films
//! rendered here, by a renderer of this test (not the rig's), imperfect the way real
//! footage is — a background pedestal with noise, a lit plate edge, a shaded granule, a
//! dim granule, a reflection in the plate, a granule entering the view, a missing frame,
//! 12-bit data in 16-bit PNGs, a wrong fps, a wrong diameter, a wrong plate row — each
//! with the expected e (the renderer's exact instantaneous rebound in vacuum) or the
//! expected message.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use serde_json::Value;

mod common;
use common::http::{assert_schema, send};
#[path = "common/upload.rs"]
mod upload;

/// The true e of every film.
const E_TRUE: f64 = 0.73;
/// Pixel size, m.
const PIXEL: f64 = 60e-6;
/// The camera's true frame rate, 1/s.
const FPS: f64 = 4000.0;
/// The plate's surface row, px.
const PLATE_ROW: f64 = 217.6;

/// A scene as a lab's camera sees it.
#[derive(Clone, Copy)]
struct Look {
    /// Level of the background above the plate.
    pedestal: f64,
    /// Level of the plate below its surface row.
    plate: f64,
    /// Level of the lit edge (the three rows below the surface), if lit.
    edge: Option<f64>,
    /// The granule's level at its centre (shaded to 75 % at its rim).
    granule: f64,
    /// Fraction of the granule's level mirrored in the plate, if it reflects.
    reflection: Option<f64>,
    /// Standard deviation of the sensor noise, levels.
    noise: f64,
    /// Highest level (255, 4095, 65535).
    max: f64,
    /// The noise's seed.
    seed: u64,
}

impl Default for Look {
    fn default() -> Self {
        Look {
            pedestal: 20.0,
            plate: 40.0,
            edge: None,
            granule: 220.0,
            reflection: None,
            noise: 2.0,
            max: 255.0,
            seed: 1,
        }
    }
}

/// A vertical drop with an instantaneous impact in vacuum: speed 1.25 m/s at the contact,
/// e = E_TRUE, g = 9.81 m/s², a granule of radius 15 px, frames at FPS with a trigger
/// phase of 0.37 frame.
struct Drop {
    frames_before: i64,
    frames_after: i64,
}

const R_PX: f64 = 15.0;

impl Drop {
    /// The granule's centre (column, row) at frame k (k = 0 is the first frame after the
    /// contact minus `frames_before`).
    fn centre(&self, k: i64) -> [f64; 2] {
        let (v, g) = (1.25 / PIXEL, 9.81 / PIXEL);
        let t = (k - self.frames_before) as f64 / FPS + 0.37 / FPS;
        let z = if t < 0.0 {
            -v * t - 0.5 * g * t * t
        } else {
            E_TRUE * v * t - 0.5 * g * t * t
        };
        [233.3, PLATE_ROW - R_PX - z]
    }
    fn count(&self) -> i64 {
        self.frames_before + self.frames_after
    }
}

/// A xorshift generator and a Box–Muller normal deviate.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        (-2.0 * self.uniform().ln()).sqrt() * (std::f64::consts::TAU * self.uniform()).cos()
    }
}

/// Fraction of pixel (i, j) the disc at c covers and the mean shade over that part
/// (8 × 8 samples in the pixels its rim crosses).
fn cover(i: u32, j: u32, c: [f64; 2], r: f64) -> (f64, f64) {
    let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
    let d = (x - c[0]).hypot(y - c[1]);
    let shade = |d: f64| 0.75 + 0.25 * (1.0 - (d / r).powi(2)).max(0.0).sqrt();
    if d > r + 0.8 {
        return (0.0, 0.0);
    }
    if d < r - 0.8 {
        return (1.0, shade(d));
    }
    let (mut n, mut s) = (0.0, 0.0);
    for a in 0..8 {
        for b in 0..8 {
            let (sx, sy) = (i as f64 + (a as f64 + 0.5) / 8.0, j as f64 + (b as f64 + 0.5) / 8.0);
            let ds = (sx - c[0]).hypot(sy - c[1]);
            if ds <= r {
                n += 1.0;
                s += shade(ds);
            }
        }
    }
    if n == 0.0 { (0.0, 0.0) } else { (n / 64.0, s / n) }
}

/// The levels of frame k of a 512 × 256 film.
fn frame(look: &Look, drop: &Drop, k: i64) -> Vec<f64> {
    let (w, h) = (512u32, 256u32);
    let c = drop.centre(k);
    let mirror = [c[0], 2.0 * PLATE_ROW - c[1]];
    let mut rng =
        Rng(look.seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ (k as u64 + 1).wrapping_mul(0xD1B5_4A32_D192_ED03) | 1);
    let mut out = Vec::with_capacity((w * h) as usize);
    for j in 0..h {
        for i in 0..w {
            let top = j as f64;
            let mut bg = if top >= PLATE_ROW.ceil() {
                look.plate
            } else {
                look.pedestal
            };
            if let Some(e) = look.edge
                && top >= PLATE_ROW.ceil()
                && top < PLATE_ROW.ceil() + 3.0
            {
                bg = e;
            }
            let (f, s) = cover(i, j, c, R_PX);
            let mut v = bg * (1.0 - f) + look.granule * s * f;
            if let Some(q) = look.reflection
                && top >= PLATE_ROW.ceil()
            {
                let (fm, sm) = cover(i, j, mirror, R_PX);
                v += q * look.granule * sm * fm;
            }
            v += look.noise * rng.normal();
            out.push(v.round().clamp(0.0, look.max));
        }
    }
    out
}

/// A PNG of levels: 8-bit when `max` is 255, else 16-bit.
fn png(levels: &[f64], max: f64) -> Vec<u8> {
    let (w, h) = (512u32, 256u32);
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Grayscale);
        let data: Vec<u8> = if max <= 255.0 {
            enc.set_depth(png::BitDepth::Eight);
            levels.iter().map(|v| *v as u8).collect()
        } else {
            enc.set_depth(png::BitDepth::Sixteen);
            levels.iter().flat_map(|v| (*v as u16).to_be_bytes()).collect()
        };
        let mut writer = enc.write_header().unwrap();
        writer.write_image_data(&data).unwrap();
    }
    out
}

/// The film's PNGs, named frame_NNNN.png by their true frame numbers.
fn film(look: &Look, drop: &Drop, skip: &[i64]) -> Vec<(String, Vec<u8>)> {
    (0..drop.count())
        .filter(|k| !skip.contains(k))
        .map(|k| (format!("frame_{k:04}.png"), png(&frame(look, drop, k), look.max)))
        .collect()
}

const DROP: Drop = Drop {
    frames_before: 15,
    frames_after: 15,
};

async fn analyse(fields: &[(&str, &str)], files: &[(&str, &str, Vec<u8>)]) -> (StatusCode, Value) {
    let (ct, body) = upload::multipart(fields, files);
    let (s, _, bytes) = send(
        Request::post("/api/v1/drop/analysis")
            .header(header::CONTENT_TYPE, ct)
            .body(Body::from(body))
            .unwrap(),
    )
    .await;
    (s, serde_json::from_slice(&bytes).unwrap_or(Value::Null))
}

/// The frames as one ZIP.
async fn analyse_zip(fields: &[(&str, &str)], frames: &[(String, Vec<u8>)]) -> (StatusCode, Value) {
    let zip = upload::zip_of(frames);
    analyse(fields, &[("frames_zip", "film.zip", zip)]).await
}

fn e_of(v: &Value) -> (f64, f64) {
    let m = &v["measurement"];
    (
        m["restitution"].as_f64().unwrap_or(f64::NAN),
        m["restitution_uncertainty"].as_f64().unwrap_or(f64::NAN),
    )
}

/// e within 3σ of the truth, σ below 0.02.
fn assert_e(v: &Value, what: &str) {
    let (e, s) = e_of(v);
    assert!(
        (e - E_TRUE).abs() < 3.0 * s.max(1e-4) && s < 0.02,
        "{what}: e = {e} ± {s} against {E_TRUE}: {v}"
    );
}

fn warnings(v: &Value) -> String {
    v["warnings"]
        .as_array()
        .map(|w| {
            w.iter()
                .map(|x| x.as_str().unwrap_or(""))
                .collect::<Vec<_>>()
                .join(" | ")
        })
        .unwrap_or_default()
}

const ROW: &str = "217.6";

#[tokio::test]
async fn a_lit_plate_edge_is_background_not_the_granule() {
    let look = Look {
        edge: Some(150.0),
        plate: 60.0,
        ..Look::default()
    };
    let frames = film(&look, &DROP, &[]);
    // without the plate row: the background model removes the edge
    let (s, v) = analyse_zip(&[("fps", "4000"), ("pixel_size_m", "6e-5")], &frames).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("FilmAnalysis", &v);
    assert_e(&v, "lit edge, no plate row");
    assert_eq!(v["frames_tracked"], 30, "{v}");
    let r = v["radius_px"].as_f64().unwrap();
    assert!((r - R_PX).abs() < 0.5, "radius {r} px against {R_PX}");
    // with the plate row: evaluated where the lowest point meets it
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "lit edge, plate row");
    assert_eq!(v["evaluated"], "where the granule's lowest point meets the plate row");
}

#[tokio::test]
async fn a_dim_granule_over_a_plate_is_tracked() {
    let look = Look {
        pedestal: 25.0,
        plate: 25.0,
        granule: 120.0,
        noise: 3.0,
        seed: 3,
        ..Look::default()
    };
    let frames = film(&look, &DROP, &[]);
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "dim granule");
    let noise = v["background"]["noise_level"].as_f64().unwrap();
    assert!((noise - 3.0).abs() < 0.5, "noise {noise} against 3");
    assert_eq!(v["warnings"].as_array().unwrap().len(), 0, "{}", warnings(&v));
}

#[tokio::test]
async fn frames_without_the_granule_are_reported_as_such() {
    // the film begins 50 frames before the contact: the granule is above the view at
    // first (rows < −15), then enters through the top edge
    let drop = Drop {
        frames_before: 50,
        frames_after: 15,
    };
    let frames = film(&Look::default(), &drop, &[]);
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "granule entering the view");
    let outside = (0..drop.count()).filter(|&k| drop.centre(k)[1] < -R_PX - 1.0).count();
    // and frames showing a cap of it less than 2 px high are specks, not a granule
    let sliver = (0..drop.count()).filter(|&k| drop.centre(k)[1] < -R_PX + 2.0).count();
    let without = v["frames_without_granule"].as_u64().unwrap() as usize;
    assert!(
        outside >= 3 && (outside..=sliver).contains(&without),
        "{without} frames without the granule against {outside} with it out of view ({sliver} with a sliver)"
    );
    assert!(
        v["frames_without_granule_reasons"][0]["reason"]
            .as_str()
            .unwrap()
            .contains("nothing brighter")
    );
    // no frame is tracked as a region the size of the frame
    let r = v["radius_px"].as_f64().unwrap();
    assert!((r - R_PX).abs() < 0.5, "radius {r}");
}

#[tokio::test]
async fn a_missing_frame_is_found_from_the_names_or_warned_of() {
    let frames = film(&Look::default(), &DROP, &[12]);
    // named frames: the gap is in the numbers and the times honour it
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "missing frame, numbered names");
    assert_eq!(v["frames_missing"][0]["after_frame"], 11, "{v}");
    assert!(warnings(&v).contains("1 frames are missing"), "{}", warnings(&v));
    // the same as PNG parts without numbers: the times come from the order, and the
    // slip is warned of
    let parts: Vec<(&str, &str, Vec<u8>)> = frames.iter().map(|(_, b)| ("frame", "f.png", b.clone())).collect();
    let (s, v) = analyse(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &parts,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let w = warnings(&v);
    assert!(w.contains("missing"), "no word of the missing frame: {w}");
    // and with frame_index the gap is honoured again
    let index: Vec<String> = (0..30).filter(|k| *k != 12).map(|k| k.to_string()).collect();
    let index = format!("[{}]", index.join(","));
    let (s, v) = analyse(
        &[
            ("fps", "4000"),
            ("pixel_size_m", "6e-5"),
            ("plate_row_px", ROW),
            ("frame_index", &index),
        ],
        &parts,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "missing frame, frame_index");
    // a frame_index of the wrong length is refused at its field
    let (s, v) = analyse(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("frame_index", "[0,1,2]")],
        &parts,
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/frame_index", "{v}");
}

#[tokio::test]
async fn twelve_bit_data_in_sixteen_bit_pngs_is_tracked_at_full_depth() {
    let look = Look {
        pedestal: 200.0,
        plate: 300.0,
        granule: 3000.0,
        noise: 12.0,
        max: 4095.0,
        seed: 5,
        ..Look::default()
    };
    let frames = film(&look, &DROP, &[]);
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "12-bit");
    assert!(
        v["bit_depth"]
            .as_str()
            .unwrap()
            .starts_with("12-bit data in 16-bit PNGs"),
        "{}",
        v["bit_depth"]
    );
    assert_eq!(v["frames_tracked"], 30);
}

#[tokio::test]
async fn a_reflection_in_the_plate_is_left_out() {
    let look = Look {
        reflection: Some(0.5),
        seed: 7,
        ..Look::default()
    };
    let frames = film(&look, &DROP, &[]);
    // with the plate row: masked
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "reflection, plate row");
    assert_eq!(v["frames_with_other_objects"], 0);
    // without: seen, and left aside by the granule's track
    let (s, v) = analyse_zip(&[("fps", "4000"), ("pixel_size_m", "6e-5")], &frames).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "reflection, no plate row");
    assert!(v["frames_with_other_objects"].as_u64().unwrap() > 0, "{v}");
}

#[tokio::test]
async fn a_wrong_fps_or_diameter_is_shown_by_the_fits() {
    let frames = film(&Look::default(), &DROP, &[]);
    // half the true fps: the times are twice the true ones, the fitted gravity a quarter of g
    let (s, v) = analyse_zip(
        &[("fps", "2000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_e(&v, "wrong fps");
    let w = warnings(&v);
    assert!(w.contains("fps or pixel size is likely wrong"), "{w}");
    let g = v["implied_gravity_m_per_s2"]["value"].as_f64().unwrap();
    assert!((g / (9.81 / 4.0) - 1.0).abs() < 0.3, "implied gravity {g}");
    assert!(w.contains("taken at 4."), "the implied fps: {w}");
    // the true fps: no such warning
    let (_, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert!(!warnings(&v).contains("likely wrong"), "{}", warnings(&v));
    // twice the true diameter (1.8 mm)
    let (_, v) = analyse_zip(
        &[
            ("fps", "4000"),
            ("pixel_size_m", "6e-5"),
            ("plate_row_px", ROW),
            ("diameter_m", "3.6e-3"),
        ],
        &frames,
    )
    .await;
    assert!(warnings(&v).contains("tracked diameter"), "{}", warnings(&v));
    let (_, v) = analyse_zip(
        &[
            ("fps", "4000"),
            ("pixel_size_m", "6e-5"),
            ("plate_row_px", ROW),
            ("diameter_m", "1.8e-3"),
        ],
        &frames,
    )
    .await;
    assert!(!warnings(&v).contains("tracked diameter"), "{}", warnings(&v));
}

#[tokio::test]
async fn the_stated_plate_row_is_used_or_said_to_be_unreached() {
    let frames = film(&Look::default(), &DROP, &[]);
    let (_, at) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
        &frames,
    )
    .await;
    assert_eq!(at["evaluated"], "where the granule's lowest point meets the plate row");
    // 70 px below the true surface: the fits never reach it
    let low = (PLATE_ROW + 70.0).to_string();
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", &low)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let ev = v["evaluated"].as_str().unwrap();
    assert!(
        ev.contains("do not reach the stated plate row") && ev.contains("70."),
        "{ev}"
    );
    assert!(warnings(&v).contains("check plate_row_px"), "{}", warnings(&v));
    assert_e(&v, "plate row 70 px low");
    // 70 px above it: the granule is left out below it; never a silent answer
    let high = (PLATE_ROW - 70.0).to_string();
    let (s, v) = analyse_zip(
        &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", &high)],
        &frames,
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let silent = v["evaluated"] == "where the granule's lowest point meets the plate row" && warnings(&v).is_empty();
    assert!(
        !silent && (v["measurement"].is_null() || !warnings(&v).is_empty()),
        "{v}"
    );
}

#[tokio::test]
async fn frames_of_another_size_and_zips_without_pngs_are_refused_at_their_field() {
    let frames = film(&Look::default(), &DROP, &[]);
    let mut parts: Vec<(&str, &str, Vec<u8>)> = frames
        .iter()
        .take(5)
        .map(|(_, b)| ("frame", "f.png", b.clone()))
        .collect();
    parts.push(("frame", "small.png", upload::png(100, 100, |_, _| 20)));
    let (s, v) = analyse(&[("fps", "4000"), ("pixel_size_m", "6e-5")], &parts).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["field"], "/frame/5", "{v}");
    assert!(
        v["errors"][0]["message"].as_str().unwrap().contains("100 × 100 px"),
        "{v}"
    );
    let zip = upload::zip_of(&[("notes.txt".to_string(), b"no frames here".to_vec())]);
    let (s, v) = analyse(
        &[("fps", "4000"), ("pixel_size_m", "6e-5")],
        &[("frames_zip", "film.zip", zip)],
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["field"], "/frames_zip", "{v}");
    assert!(v["errors"][0]["message"].as_str().unwrap().contains("no PNG"), "{v}");
}

/// The stated σ of e covers the error on independent films at 4 kfps, 60 µm per pixel,
/// noise of 3 levels: the RMS of (e − e_true)/σ over 20 seeds lies in [0.8, 1.25] (with
/// 20 seeds the RMS of a true unit normal scatters by ±0.16; the seeds are fixed, so the
/// test is deterministic). Only this frame rate and pixel size are covered here.
#[tokio::test]
async fn the_stated_sigma_covers_the_error_on_independent_films_at_4_kfps() {
    let mut zs = Vec::new();
    for seed in 1..=20u64 {
        let look = Look {
            seed,
            noise: 3.0,
            ..Look::default()
        };
        let frames = film(&look, &DROP, &[]);
        let (_, v) = analyse_zip(
            &[("fps", "4000"), ("pixel_size_m", "6e-5"), ("plate_row_px", ROW)],
            &frames,
        )
        .await;
        let (e, s) = e_of(&v);
        zs.push((e - E_TRUE) / s);
    }
    let rms = (zs.iter().map(|z| z * z).sum::<f64>() / zs.len() as f64).sqrt();
    assert!((0.8..=1.25).contains(&rms), "RMS of the normalised error {rms}: {zs:?}");
}
