//! `POST /api/v1/drop/series` (populations), `POST /api/v1/drop/sweep` (over speed or
//! angle) and `POST /api/v1/drop/frames` (the camera's frames as PNG).

use super::AppState;
use super::drop::{drop_error, json_response};
use super::drop_request::{DropRequest, SPEED_REASON, at_least, prepare};
use super::error::ApiError;
use super::json::ApiSplit;
use super::validate::Checker;
use crate::math::{Real, readable};
use crate::rigs::drop::camera::{GrayImage, encode_png, render};
use crate::rigs::drop::effects::Warning;
use crate::rigs::drop::inputs::MIN_IMPACT_SPEED_M_PER_S;
use crate::rigs::drop::presets::{MAX_VALID_REBOUND_ANGLE_DEG, calibration};
use crate::rigs::drop::series::{Series, SeriesEnd, Variability, run_series};
use crate::rigs::drop::sweep::{SweepOver, run_sweep};
use crate::rigs::drop::{Release, run};
use axum::extract::State;
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

/// Most drops of a series.
pub const MAX_SERIES_DROPS: usize = 5000;
/// Most points of a sweep.
pub const MAX_SWEEP_POINTS: usize = 200;

/// The variability of a series.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariabilitySpec {
    /// Smallest and largest diameter, m (default: the preset's fraction).
    pub diameter_range_m: Option<[f64; 2]>,
    /// Relative standard deviation of the stiffness (default: the preset's Table 3 k_el std).
    pub stiffness_std: Option<f64>,
    /// Standard deviation of the contact normal's tilt, degrees (default: the preset's
    /// fitted value).
    pub tilt_std_deg: Option<f64>,
    /// Relative standard deviation of a Walton–Braun granule's e (default: Table 7's
    /// std over its mean; 0 for other laws).
    pub restitution_std: Option<f64>,
}

/// The series' own fields (the rest of the body is the drop of a mean granule).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesRequest {
    /// Valid drops wanted (default 50).
    pub valid_drops: Option<usize>,
    /// Most drops (default 20 × valid_drops, at most 5000).
    pub max_drops: Option<usize>,
    /// Seed of the population (default 1).
    pub seed: Option<u64>,
    /// Largest valid rebound angle, degrees (default 8).
    pub max_rebound_angle_deg: Option<f64>,
    /// The variability.
    pub variability: Option<VariabilitySpec>,
    /// Include every drop (default false).
    pub include_drops: Option<bool>,
}

/// `POST /api/v1/drop/series`.
pub async fn post_series(
    State(state): State<AppState>,
    ApiSplit(req, drop_req, _): ApiSplit<SeriesRequest, DropRequest>,
) -> Result<Response, ApiError> {
    let mut c = Checker::default();
    let valid = req.valid_drops.unwrap_or(50);
    if !(1..=MAX_SERIES_DROPS).contains(&valid) {
        c.push(
            "/valid_drops",
            format!("{valid} is out of range: allowed [1, {MAX_SERIES_DROPS}]"),
        );
    }
    let max = req.max_drops.unwrap_or((20 * valid).min(MAX_SERIES_DROPS));
    if !(1..=MAX_SERIES_DROPS).contains(&max) {
        c.push(
            "/max_drops",
            format!("{max} is out of range: allowed [1, {MAX_SERIES_DROPS}]"),
        );
    } else if max < valid {
        c.push("/max_drops", format!("{max} is fewer than valid_drops ({valid})"));
    }
    let angle = c.range(
        "/max_rebound_angle_deg",
        req.max_rebound_angle_deg.unwrap_or(MAX_VALID_REBOUND_ANGLE_DEG),
        0.0,
        90.0,
        true,
    );
    let var = req.variability.unwrap_or_default();
    if let Some(std) = var.stiffness_std {
        c.range("/variability/stiffness_std", std, 0.0, 1.0, false);
    }
    if let Some(r) = var.restitution_std {
        c.range("/variability/restitution_std", r, 0.0, 0.5, false);
    }
    if let Some(t) = var.tilt_std_deg {
        c.range("/variability/tilt_std_deg", t, 0.0, 45.0, false);
    }
    if let Some([lo, hi]) = var.diameter_range_m {
        c.range("/variability/diameter_range_m/0", lo, 1e-6, 0.1, true);
        c.range("/variability/diameter_range_m/1", hi, lo.max(1e-6), 0.1, false);
    }
    // a series needs a height or speed: nothing to refuse there; the drop is checked next
    let job = prepare(&drop_req);
    c.finish().map_err(ApiError::invalid)?;
    let mut job = job?;
    // a series films the frames its fits use (the lab tracks those), without the marker
    // (a series measures e_n and the rebound angle, not the spin)
    if let Some(f) = job.drop.filming.as_mut() {
        f.window = f.window.or(Some(f.fit_frames));
        f.camera.marker = false;
    }
    let preset = job.preset;
    if preset.is_none() && (var.tilt_std_deg.is_none() || var.diameter_range_m.is_none() || var.stiffness_std.is_none())
    {
        return Err(ApiError::field(
            "/variability",
            "without a material preset, give diameter_range_m, stiffness_std and tilt_std_deg",
        ));
    }
    let cal = preset.map(calibration);
    let d50 = job.drop.body.diameter;
    let variability = Variability {
        diameter_range: var
            .diameter_range_m
            .or(preset.map(|m| m.diameter_range_m))
            .unwrap_or([d50, d50]),
        stiffness_std: var.stiffness_std.unwrap_or_else(|| {
            preset
                .and_then(|m| m.stiffness_elastic.as_ref())
                .and_then(|k| k.std.map(|s| s / k.value))
                .unwrap_or(0.0)
        }),
        tilt_std: var
            .tilt_std_deg
            .map(|t| t.to_radians())
            .or(cal.as_ref().map(|c| c.tilt_std))
            .unwrap_or(0.0),
        restitution_std: var.restitution_std.unwrap_or_else(|| {
            match (job.drop.law, preset.and_then(|m| m.restitution_normal.as_ref())) {
                (crate::contact::AnyLaw::WaltonBraun(_), Some(e)) => e.std.unwrap_or(0.0) / e.value,
                _ => 0.0,
            }
        }),
    };
    let include = req.include_drops.unwrap_or(false);
    let seed = req.seed.unwrap_or(1);
    let drop = job.drop;
    let source = job.law_source.clone();
    let started = std::time::Instant::now();
    let result = state
        .pool
        .run(move |deadline| {
            let law_for = |d: Real| source.law_for(d);
            let s = Series {
                drop,
                law_for_diameter: &law_for,
                variability,
                valid_drops: valid,
                max_drops: max,
                max_rebound_angle_deg: angle,
                seed,
            };
            run_series(&s, Some(deadline))
        })
        .await?
        .map_err(drop_error)?;
    let n = result.drops.len();
    let n_valid = result.valid().count();
    let (edges, counts) = result.histogram();
    let end_detail = match result.end {
        SeriesEnd::Complete => format!("{n_valid} valid drops after {n} drops"),
        SeriesEnd::MaxDrops => format!(
            "only {n_valid} of the {valid} valid drops wanted after the largest number of drops, {max} (valid fraction {}): widen max_rebound_angle_deg or lower the tilt",
            readable(n_valid as Real / n.max(1) as Real)
        ),
        SeriesEnd::TimeLimit => format!("the time budget ran out after {n} drops ({n_valid} valid)"),
    };
    let e = result.restitution();
    let mut calibrations = job.model.calibrations.clone();
    if let Some(c) = &cal
        && var.tilt_std_deg.is_none()
    {
        calibrations.push(format!("tilt of the contact normal: {}", c.tilt_note));
    }
    if var.restitution_std.is_none() && variability.restitution_std > 0.0 {
        calibrations.push(format!(
            "granule-to-granule spread of e: Table 7's std over its mean, {} (so the series' std of e_n reproduces Table 7's by construction: a calibration round trip)",
            readable(variability.restitution_std)
        ));
    }
    let body = json!({
        "drops": n,
        "valid_drops": n_valid,
        "valid_fraction": n_valid as Real / n.max(1) as Real,
        "end_reason": result.end,
        "end_detail": end_detail,
        "restitution_normal": e,
        "restitution_normal_measured_by": if job.drop.filming.is_some() { "camera" } else { "the true velocities (camera: false)" },
        "rebound_angle_deg": result.rebound_angle(),
        "tilt_bias": result.tilt_bias().map(|(b, c)| json!({
            "restitution_normal": b,
            "relative": b / c,
            "note": crate::rigs::drop::series::tilt_bias_note(b, c, variability.tilt_std),
        })),
        "histogram": {"bin_lower_edges": edges, "bin_width": 0.01, "counts": counts},
        "paper": preset.and_then(|m| m.restitution_normal.as_ref().map(|p| json!({"restitution_normal": {"mean": p.value, "std": p.std}, "valid_fraction": cal.as_ref().map(|c| c.valid_fraction), "source": "Table 7, §3.2"}))),
        "variability": {
            "diameter_range_m": variability.diameter_range,
            "stiffness_std": variability.stiffness_std,
            "tilt_std_deg": variability.tilt_std.to_degrees(),
            "restitution_std": variability.restitution_std,
        },
        "seed": seed,
        "single_drops": include.then(|| result.drops.iter().map(|d| json!({
            "index": d.index, "diameter_m": d.diameter, "stiffness_factor": d.stiffness_factor,
            "tilt_deg": d.tilt.to_degrees(), "restitution_normal": d.restitution,
            "restitution_true": d.result.restitution_normal,
            "rebound_angle_deg": d.rebound_angle_deg, "valid": d.valid,
        })).collect::<Vec<_>>()),
        "model_report": job.report,
        "warnings": Warning::messages(&job.warnings),
        "model": {"calibrations": calibrations, "drop": job.model},
        "solver": {"wall_time_s": started.elapsed().as_secs_f64()},
    });
    json_response(&body)
}

/// What to sweep.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Impact speeds, m/s.
    pub velocities_m_per_s: Option<Vec<f64>>,
    /// Impact angles from the normal (plate inclinations), degrees.
    pub angles_deg: Option<Vec<f64>>,
}

/// The sweep's own field (the rest of the body is the drop).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepRequest {
    /// What to sweep.
    pub sweep: SweepSpec,
}

/// `POST /api/v1/drop/sweep`.
pub async fn post_sweep(
    State(state): State<AppState>,
    ApiSplit(req, drop, _): ApiSplit<SweepRequest, DropRequest>,
) -> Result<Response, ApiError> {
    drop.refuse_single_drop_fields("a sweep")?;
    let mut c = Checker::default();
    let over = match (&req.sweep.velocities_m_per_s, &req.sweep.angles_deg) {
        (Some(v), None) => {
            for (i, x) in v.iter().enumerate() {
                at_least(
                    &mut c,
                    &format!("/sweep/velocities_m_per_s/{i}"),
                    *x,
                    MIN_IMPACT_SPEED_M_PER_S,
                    SPEED_REASON,
                );
            }
            SweepOver::Velocity(v.clone())
        }
        (None, Some(a)) => {
            for (i, x) in a.iter().enumerate() {
                c.range(&format!("/sweep/angles_deg/{i}"), *x, 0.0, 80.0, false);
            }
            SweepOver::Angle(a.iter().map(|x| x.to_radians()).collect())
        }
        _ => {
            c.push("/sweep", "give velocities_m_per_s or angles_deg (one of them)");
            SweepOver::Velocity(Vec::new())
        }
    };
    let n = match &over {
        SweepOver::Velocity(v) | SweepOver::Angle(v) => v.len(),
    };
    if !(1..=MAX_SWEEP_POINTS).contains(&n) && c.errors.is_empty() {
        c.push(
            "/sweep",
            format!("{n} points is out of range: allowed [1, {MAX_SWEEP_POINTS}]"),
        );
    }
    let mut drop_req = drop.clone();
    if let SweepOver::Velocity(v) = &over
        && drop_req.height_m.is_none()
    {
        drop_req.impact_velocity_m_per_s = v.first().copied().or(Some(1.0));
    }
    let job = prepare(&drop_req);
    c.finish().map_err(ApiError::invalid)?;
    let mut job = job?;
    if matches!(over, SweepOver::Velocity(_)) && drop.height_m.is_some() {
        return Err(ApiError::field(
            "/height_m",
            "a sweep over velocities sets the impact speed itself: leave height_m out",
        ));
    }
    if let SweepOver::Velocity(v) = &over {
        job.drop.release = Release::Velocity(v[0]);
    }
    let base = job.drop;
    let kind = if matches!(over, SweepOver::Velocity(_)) {
        "velocity_m_per_s"
    } else {
        "angle_deg"
    };
    let is_angle = kind == "angle_deg";
    let started = std::time::Instant::now();
    let (points, complete) = state
        .pool
        .run(move |deadline| run_sweep(&base, &over, Some(deadline)))
        .await?
        .map_err(drop_error)?;
    let rows: Vec<Value> = points
        .iter()
        .map(|p| {
            json!({
                kind: if is_angle { p.value.to_degrees() } else { p.value },
                "restitution_normal": p.restitution_normal,
                "restitution_tangential": p.restitution_tangential,
                "rebound_angle_deg": p.rebound_angle_deg,
                "angular_velocity_rad_per_s": p.angular_velocity,
                "camera_restitution": p.camera.map(|c| c.0),
                "camera_uncertainty": p.camera.map(|c| c.1),
                "contact_time_s": p.contact_time,
                "max_force_n": p.max_force,
            })
        })
        .collect();
    json_response(&json!({
        "over": kind,
        "points": rows,
        "complete": complete,
        "model_report": job.report,
        "warnings": Warning::messages(&job.warnings),
        "model": job.model,
        "solver": {"wall_time_s": started.elapsed().as_secs_f64()},
    }))
}

/// What frames to return.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FramesSpec {
    /// One whole frame: its number in the frame table.
    pub frame: Option<u64>,
    /// A contact sheet of the frames around the impact: how many on each side (default 4).
    pub around_impact: Option<usize>,
    /// Size of each tile of the sheet, px (default 96).
    pub tile_px: Option<u32>,
}

/// The frames' own field (the rest of the body is the drop).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FramesRequest {
    /// Which frames.
    pub frames_png: Option<FramesSpec>,
}

/// `POST /api/v1/drop/frames`: PNG.
pub async fn post_frames(
    State(state): State<AppState>,
    ApiSplit(req, drop_req, _): ApiSplit<FramesRequest, DropRequest>,
) -> Result<Response, ApiError> {
    drop_req.refuse_single_drop_fields("the frames route")?;
    let spec = req.frames_png.unwrap_or_default();
    let mut c = Checker::default();
    let around = spec.around_impact.unwrap_or(4);
    if around > 20 {
        c.push(
            "/frames_png/around_impact",
            format!("{around} is out of range: allowed [0, 20]"),
        );
    }
    let tile = spec.tile_px.unwrap_or(96);
    if !(16..=512).contains(&tile) {
        c.push(
            "/frames_png/tile_px",
            format!("{tile} is out of range: allowed [16, 512]"),
        );
    }
    let job = prepare(&drop_req);
    c.finish().map_err(ApiError::invalid)?;
    let job = job?;
    if job.drop.filming.is_none() {
        return Err(ApiError::field("/camera", "frames need the camera (camera is false)"));
    }
    let drop = job.drop;
    let png = state
        .pool
        .run(move |deadline| -> Result<Result<Vec<u8>, ApiError>, ApiError> {
            let r = run(&drop, Some(deadline)).map_err(drop_error)?;
            let f = drop.filming.expect("filming");
            let film = r.film.as_ref().expect("a film");
            let cam = f.camera;
            let r_px = drop.body.radius() / cam.pixel_size_m;
            let image_of = |frame: u64, roi: bool| {
                let time = film.first_frame_s + frame as Real / cam.fps;
                let exposure = crate::rigs::drop::run::exposure_at(&r, &cam, time, r_px);
                render(&cam, &exposure, frame, cam.marker, roi)
            };
            if let Some(n) = spec.frame {
                if !film.frames.iter().any(|t| t.frame == n) {
                    let known = film
                        .frames
                        .first()
                        .map(|a| a.frame)
                        .zip(film.frames.last().map(|b| b.frame));
                    return Ok(Err(ApiError::field(
                        "/frames_png/frame",
                        match known {
                            Some((a, b)) => {
                                format!("{n} is not a frame of this film: the granule is in frames {a} to {b}")
                            }
                            None => "the granule was in no frame".to_string(),
                        },
                    )));
                }
                return Ok(Ok(encode_png(&image_of(n, false))));
            }
            // the sheet: the frames nearest the contact
            let t_c = r.contact_start_s;
            let k = film.frames.partition_point(|t| t.time_s < t_c);
            let lo = k.saturating_sub(around);
            let hi = (k + around).min(film.frames.len());
            let chosen: Vec<u64> = film.frames[lo..hi].iter().map(|t| t.frame).collect();
            let origin = cam.to_image(r.approach.end_state.position);
            let tiles: Vec<GrayImage> = chosen
                .iter()
                .map(|n| crop(&image_of(*n, false), origin, tile))
                .collect();
            Ok(Ok(encode_png(&sheet(&tiles, tile))))
        })
        .await??;
    let png = png?;
    let mut resp = png.into_response();
    resp.headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static("image/png"));
    Ok(resp)
}

/// A tile × tile crop of a frame centred on `centre` (px), black outside.
fn crop(img: &GrayImage, centre: [Real; 2], tile: u32) -> GrayImage {
    let x0 = centre[0].round() as i64 - tile as i64 / 2;
    let y0 = centre[1].round() as i64 - tile as i64 * 3 / 4;
    let mut pixels = vec![0u8; (tile * tile) as usize];
    for j in 0..tile as i64 {
        for i in 0..tile as i64 {
            let (x, y) = (x0 + i, y0 + j);
            if x >= 0 && y >= 0 && (x as u32) < img.width && (y as u32) < img.height {
                pixels[(j * tile as i64 + i) as usize] = img.at(x as u32, y as u32);
            }
        }
    }
    GrayImage {
        x0: 0,
        y0: 0,
        width: tile,
        height: tile,
        frame_width: tile,
        frame_height: tile,
        pixels,
    }
}

/// Tiles side by side with a 2 px grey gap.
fn sheet(tiles: &[GrayImage], tile: u32) -> GrayImage {
    let n = tiles.len().max(1) as u32;
    let w = n * tile + (n - 1) * 2;
    let mut pixels = vec![96u8; (w * tile) as usize];
    for (k, t) in tiles.iter().enumerate() {
        let x0 = k as u32 * (tile + 2);
        for j in 0..tile {
            for i in 0..tile {
                pixels[(j * w + x0 + i) as usize] = t.at(i, j);
            }
        }
    }
    GrayImage {
        x0: 0,
        y0: 0,
        width: w,
        height: tile,
        frame_width: w,
        frame_height: tile,
        pixels,
    }
}
