//! The stated uncertainty of the camera's measurement covers its error (issue 22, item 1):
//! over 40 seeds at each of 1, 4 and 16 kfps, with pixel sizes from 15 to 240 µm, the RMS
//! of (measured − true)/σ of e, and of e_t, the rebound angle and the spin of oblique
//! drops, lies in [0.8, 1.25] — on granulab's own films (`POST /api/v1/drop` with the
//! camera, the true values from the same response's engine) and on films rendered by this
//! test (`POST /api/v1/drop/analysis`, the true values those of the test's own trajectory:
//! an instantaneous impact in vacuum).
//!
//! The tests are ignored until the property holds (issue 22, item 1, is open); `cargo
//! test --release --test drop_sigma_coverage -- --ignored --nocapture` prints the RMS of
//! every case.
//!
//! With 40 seeds the RMS of a true unit normal scatters by about ±0.11 (1σ); the seeds are
//! fixed, so the test is deterministic.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use serde_json::{Value, json};

mod common;
use common::http::{post_json, send};
#[path = "common/upload.rs"]
mod upload;

const SEEDS: u64 = 40;

/// The frame rates and the pixel sizes (least, most; m) filmed at each.
const RATES: [(f64, f64, f64); 3] = [
    (1000.0, 120e-6, 240e-6),
    (4000.0, 30e-6, 120e-6),
    (16000.0, 15e-6, 60e-6),
];

/// A normalised error's tally.
#[derive(Default, Debug)]
struct Tally {
    z: Vec<f64>,
    failed: usize,
}

impl Tally {
    fn push(&mut self, measured: Option<f64>, sigma: Option<f64>, truth: f64) {
        match (measured, sigma) {
            (Some(m), Some(s)) if s > 0.0 && m.is_finite() => self.z.push((m - truth) / s),
            _ => self.failed += 1,
        }
    }
    fn rms(&self) -> f64 {
        (self.z.iter().map(|z| z * z).sum::<f64>() / self.z.len().max(1) as f64).sqrt()
    }
    /// What is wrong, if anything.
    fn check(&self, what: &str) -> Option<String> {
        let rms = self.rms();
        let worst = self.z.iter().fold(0.0f64, |a, z| a.max(z.abs()));
        eprintln!(
            "{what}: RMS {rms:.3}, worst {worst:.2}, {} measured, {} failed",
            self.z.len(),
            self.failed
        );
        if self.failed > 0 {
            return Some(format!("{what}: {} drops without a measurement", self.failed));
        }
        (!(0.8..=1.25).contains(&rms)).then(|| format!("{what}: RMS of the normalised error {rms}: {:?}", self.z))
    }
}

/// A seed's pixel size between the rate's least and most (log-uniform, a golden-ratio
/// sequence: spread evenly, no two seeds alike).
fn pixel_of(seed: u64, lo: f64, hi: f64) -> f64 {
    let u = (seed as f64 * 0.618_033_988_75).fract();
    lo * (hi / lo).powf(u)
}

async fn post(path: &str, body: &Value) -> (StatusCode, Value) {
    let (s, _, b) = post_json(path, &body.to_string(), "application/json").await;
    (s, serde_json::from_slice(&b).unwrap_or(Value::Null))
}

/// granulab's own films: a γ-Al₂O₃ granule (1.8 mm) arriving at 1.25 m/s, the camera's
/// field of view scaled with the pixel size.
async fn own_films(fps: f64, lo: f64, hi: f64, oblique: bool) -> [Tally; 4] {
    let mut t: [Tally; 4] = Default::default();
    for seed in 1..=SEEDS {
        let pixel = pixel_of(seed, lo, hi);
        let mut body = json!({
            "material": "gamma_alumina", "impact_velocity_m_per_s": 1.25, "air": "vacuum",
            "frames": false, "trajectory_points": 2,
            "camera": {"fps": fps, "pixel_size_m": pixel, "seed": seed, "noise": 2.0, "marker": oblique},
        });
        if oblique {
            body["target"] = json!({"inclination_deg": 30.0});
        }
        let (s, v) = post("/api/v1/drop", &body).await;
        assert_eq!(s, StatusCode::OK, "{v}");
        let m = &v["camera"]["measurement"];
        let f = |k: &str| m[k].as_f64();
        t[0].push(
            f("restitution"),
            f("restitution_uncertainty"),
            v["restitution"]["true"].as_f64().unwrap(),
        );
        if oblique {
            let et = v["restitution"]["tangential_true"].as_f64().unwrap();
            t[1].push(f("tangential_restitution"), f("tangential_restitution_uncertainty"), et);
            let a = v["rebound_angle_deg"].as_f64().unwrap();
            t[2].push(f("rebound_angle_deg"), f("rebound_angle_uncertainty_deg"), a);
            let w = v["angular_velocity_rad_per_s"].as_f64().unwrap();
            t[3].push(
                f("angular_velocity_rad_per_s"),
                f("angular_velocity_uncertainty_rad_per_s"),
                w,
            );
        }
    }
    t
}

#[tokio::test]
#[ignore = "issue 22 item 1 is open: the stated σ does not yet cover the error at every rate (RMS up to 1.6, the spin on independent films 6–15); run with --ignored to see the numbers"]
async fn the_sigma_covers_the_error_on_granulabs_own_films_at_1_4_and_16_kfps() {
    let mut wrong = Vec::new();
    for (fps, lo, hi) in RATES {
        let [e, ..] = own_films(fps, lo, hi, false).await;
        wrong.extend(e.check(&format!("own films, e, {fps} fps")));
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

#[tokio::test]
#[ignore = "issue 22 item 1 is open: the stated σ does not yet cover the error at every rate (RMS up to 1.6, the spin on independent films 6–15); run with --ignored to see the numbers"]
async fn the_sigma_covers_the_error_of_oblique_drops_on_granulabs_own_films() {
    let mut wrong = Vec::new();
    for (fps, lo, hi) in RATES {
        let [e, et, angle, spin] = own_films(fps, lo, hi, true).await;
        wrong.extend(e.check(&format!("own films at 30°, e_n, {fps} fps")));
        wrong.extend(et.check(&format!("own films at 30°, e_t, {fps} fps")));
        wrong.extend(angle.check(&format!("own films at 30°, rebound angle, {fps} fps")));
        wrong.extend(spin.check(&format!("own films at 30°, spin, {fps} fps")));
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

// ---- films rendered by this test ----------------------------------------------------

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

/// An instantaneous impact in vacuum on a horizontal plate, in pixels and frames: the
/// granule (radius `r` px) arrives at `v` px/frame downwards and `u` px/frame sideways,
/// leaves at e·v up and e_t·u sideways spinning at `w` rad/frame; g px/frame²; frame k at
/// time k + phase − before (frames after the contact).
struct Flight {
    r: f64,
    v: f64,
    u: f64,
    g: f64,
    e: f64,
    et: f64,
    w: f64,
    phase: f64,
    before: i64,
    after: i64,
    column: f64,
    plate_row: f64,
}

impl Flight {
    /// Centre (column, row) and marker angle (counter-clockwise, rad) at frame k.
    fn at(&self, k: i64) -> ([f64; 2], f64) {
        let t = (k - self.before) as f64 + self.phase;
        let (x, z, a) = if t < 0.0 {
            (self.u * t, -self.v * t - 0.5 * self.g * t * t, 0.3)
        } else {
            (
                self.et * self.u * t,
                self.e * self.v * t - 0.5 * self.g * t * t,
                0.3 - self.w * t,
            )
        };
        ([self.column + x, self.plate_row - self.r - z], a)
    }
}

/// Fraction of pixel (i, j) the disc (centre c, radius r) covers and its mean shade
/// there (75 % at the rim), the marker (radius 0.22 r at 0.55 r from the centre, at
/// angle `a`) at 60 %; 8 × 8 samples in the pixels the rims cross.
fn cover(i: u32, j: u32, c: [f64; 2], r: f64, marker: Option<f64>) -> (f64, f64) {
    let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
    let d = (x - c[0]).hypot(y - c[1]);
    if d > r + 0.8 {
        return (0.0, 0.0);
    }
    let m = marker.map(|a| ([c[0] + 0.55 * r * a.cos(), c[1] - 0.55 * r * a.sin()], 0.22 * r));
    let shade = |sx: f64, sy: f64| {
        let ds = (sx - c[0]).hypot(sy - c[1]);
        let s = 0.75 + 0.25 * (1.0 - (ds / r).powi(2)).max(0.0).sqrt();
        match m {
            Some((mc, mr)) if (sx - mc[0]).hypot(sy - mc[1]) <= mr => 0.6 * s,
            _ => s,
        }
    };
    let near_marker = m.is_some_and(|(mc, mr)| ((x - mc[0]).hypot(y - mc[1]) - mr).abs() < 0.8);
    if d < r - 0.8 && !near_marker {
        return (1.0, shade(x, y));
    }
    let (mut n, mut s) = (0.0, 0.0);
    for a in 0..8 {
        for b in 0..8 {
            let (sx, sy) = (i as f64 + (a as f64 + 0.5) / 8.0, j as f64 + (b as f64 + 0.5) / 8.0);
            if (sx - c[0]).hypot(sy - c[1]) <= r {
                n += 1.0;
                s += shade(sx, sy);
            }
        }
    }
    if n == 0.0 { (0.0, 0.0) } else { (n / 64.0, s / n) }
}

/// An 8-bit PNG of frame k: a pedestal of 20 with noise, the plate at 40 below its row,
/// the granule at 200 shaded; the noise not clipped at 0 (the pedestal holds it).
fn frame_png(f: &Flight, k: i64, size: (u32, u32), noise: f64, seed: u64, marker: bool) -> Vec<u8> {
    let (c, a) = f.at(k);
    let rng = std::cell::RefCell::new(Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (k as u64 + 1).wrapping_mul(0xD1B5_4A32_D192_ED03)
        | 1));
    let (r, row) = (f.r, f.plate_row.ceil() as u32);
    let (i0, i1) = ((c[0] - r - 2.0).max(0.0) as u32, (c[0] + r + 2.0).max(0.0) as u32);
    let (j0, j1) = ((c[1] - r - 2.0).max(0.0) as u32, (c[1] + r + 2.0).max(0.0) as u32);
    upload::png(size.0, size.1, |i, j| {
        let bg = if j >= row { 40.0 } else { 20.0 };
        let (cov, s) = if (i0..=i1).contains(&i) && (j0..=j1).contains(&j) {
            cover(i, j, c, r, marker.then_some(a))
        } else {
            (0.0, 0.0)
        };
        let v = bg * (1.0 - cov) + 200.0 * s * cov + noise * rng.borrow_mut().normal();
        v.round().clamp(0.0, 255.0) as u8
    })
}

/// e, e_t, the angle and the spin measured by the analysis route on a film of this test.
async fn independent_films(fps: f64, lo: f64, hi: f64, oblique: bool) -> [Tally; 4] {
    let mut t: [Tally; 4] = Default::default();
    for seed in 1..=SEEDS {
        let mut rng = Rng(seed * 7919 + fps as u64);
        let pixel = pixel_of(seed, lo, hi);
        // 1.25 m/s down, 0.6 m/s sideways (oblique), g = 9.81 m/s², in px and frames
        let per = |x: f64| x / pixel / fps;
        let f = Flight {
            r: 9.0 + 6.0 * rng.uniform(),
            v: per(1.25),
            u: if oblique { per(0.6) } else { 0.0 },
            g: per(9.81) / fps,
            e: 0.73,
            et: 0.6,
            w: if oblique { 0.05 + 0.1 * rng.uniform() } else { 0.0 },
            phase: rng.uniform(),
            before: 12,
            after: 12,
            column: 40.0 + 10.0 * rng.uniform(),
            plate_row: 0.0,
        };
        // the film's height: the first frame's granule in view, the plate near the bottom
        let top = f.v * (f.before as f64) + 0.5 * f.g * (f.before * f.before) as f64 + 3.0 * f.r;
        let plate_row = top.ceil() + 0.4 + rng.uniform() * 0.2;
        let f = Flight { plate_row, ..f };
        let width = (f.column + f.r + 10.0 + if oblique { f.u * 13.0 } else { 0.0 }).ceil() as u32 + 40;
        let size = (width, (plate_row + 12.0) as u32);
        let noise = 2.0 + rng.uniform();
        let frames: Vec<(String, Vec<u8>)> = (0..f.before + f.after)
            .map(|k| {
                (
                    format!("frame_{k:04}.png"),
                    frame_png(&f, k, size, noise, seed, oblique),
                )
            })
            .collect();
        let zip = upload::zip_of(&frames);
        let fields = [
            ("fps", fps.to_string()),
            ("pixel_size_m", pixel.to_string()),
            ("plate_row_px", plate_row.to_string()),
        ];
        let fields: Vec<(&str, &str)> = fields.iter().map(|(k, v)| (*k, v.as_str())).collect();
        let (ct, body) = upload::multipart(&fields, &[("frames_zip", "film.zip", zip)]);
        let (s, _, bytes) = send(
            Request::post("/api/v1/drop/analysis")
                .header(header::CONTENT_TYPE, ct)
                .body(Body::from(body))
                .unwrap(),
        )
        .await;
        let v: Value = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
        assert_eq!(s, StatusCode::OK, "{v}");
        let m = &v["measurement"];
        let g = |k: &str| m[k].as_f64();
        t[0].push(g("restitution"), g("restitution_uncertainty"), f.e);
        if oblique {
            t[1].push(
                g("tangential_restitution"),
                g("tangential_restitution_uncertainty"),
                f.et,
            );
            let angle = (f.et * f.u).atan2(f.e * f.v).to_degrees();
            t[2].push(g("rebound_angle_deg"), g("rebound_angle_uncertainty_deg"), angle);
            // rolling towards +x is clockwise in the image: positive spin, rad/s
            t[3].push(
                g("angular_velocity_rad_per_s"),
                g("angular_velocity_uncertainty_rad_per_s"),
                f.w * fps,
            );
        }
    }
    t
}

#[tokio::test]
#[ignore = "issue 22 item 1 is open: the stated σ does not yet cover the error at every rate (RMS up to 1.6, the spin on independent films 6–15); run with --ignored to see the numbers"]
async fn the_sigma_covers_the_error_on_independent_films_at_1_4_and_16_kfps() {
    let mut wrong = Vec::new();
    for (fps, lo, hi) in RATES {
        let [e, ..] = independent_films(fps, lo, hi, false).await;
        wrong.extend(e.check(&format!("independent films, e, {fps} fps")));
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

#[tokio::test]
#[ignore = "issue 22 item 1 is open: the stated σ does not yet cover the error at every rate (RMS up to 1.6, the spin on independent films 6–15); run with --ignored to see the numbers"]
async fn the_sigma_covers_the_error_of_oblique_drops_on_independent_films() {
    let mut wrong = Vec::new();
    for (fps, lo, hi) in RATES {
        let [e, et, angle, spin] = independent_films(fps, lo, hi, true).await;
        wrong.extend(e.check(&format!("independent oblique films, e_n, {fps} fps")));
        wrong.extend(et.check(&format!("independent oblique films, e_t, {fps} fps")));
        wrong.extend(angle.check(&format!("independent oblique films, rebound angle, {fps} fps")));
        wrong.extend(spin.check(&format!("independent oblique films, spin, {fps} fps")));
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}
