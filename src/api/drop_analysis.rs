//! `POST /api/v1/drop/analysis`: a user's own film. Either `multipart/form-data` with the
//! settings as text fields and the frames as PNG files (in order), ZIPs of PNGs (sorted
//! by name) or a frame table CSV (`frame,x_px,y_px`); or JSON with the settings and a
//! frame table. Multipart bodies up to 64 MiB, JSON up to 1 MiB; each request holds a
//! share of the uploads' memory budget (`uploads`), and its parsing, unzipping, decoding
//! and tracking run in the computation pool under its deadline (`film_frames`).

use super::AppState;
use super::body::{declared_within, essence, identity_encoding, is_json, read_limited, unsupported};
use super::drop::{Measurement, json_response};
use super::error::{ApiError, excerpt};
use super::film_frames::{FilePart, MAX_FILM_FRAMES, track_parts};
use super::json::typed;
use super::uploads::{Film as FilmUpload, Upload, UploadKind};
use super::validate::Checker;
use crate::math::Real;
use crate::rigs::drop::film::checks::{implied_gravity, warnings as film_warnings};
use crate::rigs::drop::film::times::{Clock, TimeSource, clock};
use crate::rigs::drop::film::{FilmGeometry, STANDARD_GRAVITY, Tracked, analyse, from_table};
use crate::rigs::drop::tracking::mask::Rect;
use axum::body::Bytes;
use axum::extract::{Request, State};
use axum::response::Response;
use serde::Deserialize;
use serde_json::{Value, json};

/// Largest multipart body of this route, bytes (64 MiB).
pub const FILM_BODY_LIMIT: usize = FilmUpload::LIMIT;
/// Largest JSON body of this route, bytes (1 MiB: 4000 rows need about 250 KiB).
pub const FILM_JSON_LIMIT: usize = 1024 * 1024;

/// The settings of a film.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FilmSettings {
    /// Frames per second.
    pub fps: Option<f64>,
    /// Pixel size in the object plane, m.
    pub pixel_size_m: Option<f64>,
    /// Plate inclination, degrees (default 0).
    pub inclination_deg: Option<f64>,
    /// Image row of the plate's surface (a horizontal plate), px.
    pub plate_row_px: Option<f64>,
    /// Granule diameter, m (default: from the tracked area).
    pub diameter_m: Option<f64>,
    /// Frames per fit (default 10).
    pub fit_frames: Option<usize>,
    /// Frame number of each frame, in order (overrides the numbers in file names).
    pub frame_index: Option<Vec<u64>>,
    /// Time of each frame, in order, s (overrides fps for the times).
    pub frame_times_s: Option<Vec<f64>>,
    /// Region of interest [x0, y0, x1, y1], px (columns x0..x1, rows y0..y1).
    pub roi_px: Option<[f64; 4]>,
    /// Rectangles [x0, y0, x1, y1] left out of the tracking, px.
    pub masks_px: Option<Vec<[f64; 4]>>,
    /// Gravity the fitted acceleration is compared with, m/s² (default standard gravity).
    pub gravity_m_per_s2: Option<f64>,
    /// A frame table (JSON bodies).
    pub frames: Option<Vec<TableRow>>,
}

/// A row of a frame table.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableRow {
    /// Frame number.
    pub frame: u64,
    /// Centre column, px.
    pub x_px: f64,
    /// Centre row, px.
    pub y_px: f64,
}

fn geometry(s: &FilmSettings, c: &mut Checker) -> FilmGeometry {
    let fps = match s.fps {
        Some(f) => c.range("/fps", f, 1.0, 1e7, false),
        None => {
            c.push("/fps", "is required: the camera's frames per second");
            1.0
        }
    };
    let pixel = match s.pixel_size_m {
        Some(p) => c.range("/pixel_size_m", p, 1e-9, 1.0, false),
        None => {
            c.push(
                "/pixel_size_m",
                "is required: the size of a pixel in the object plane, m",
            );
            1.0
        }
    };
    let fit = s.fit_frames.unwrap_or(10);
    if !(4..=200).contains(&fit) {
        c.push("/fit_frames", format!("{fit} is out of range: allowed [4, 200]"));
    }
    FilmGeometry {
        fps,
        pixel_size_m: pixel,
        inclination: c
            .range("/inclination_deg", s.inclination_deg.unwrap_or(0.0), 0.0, 80.0, false)
            .to_radians(),
        plate_row_px: s.plate_row_px.map(|r| c.range("/plate_row_px", r, -1e6, 1e6, false)),
        diameter_m: s.diameter_m.map(|d| c.range("/diameter_m", d, 1e-7, 1.0, false)),
        fit_frames: fit,
        roi_px: s.roi_px.map(|r| rect("/roi_px", r, c)),
        masks_px: s
            .masks_px
            .iter()
            .flatten()
            .enumerate()
            .map(|(k, r)| rect(&format!("/masks_px/{k}"), *r, c))
            .collect(),
        gravity: c.range(
            "/gravity_m_per_s2",
            s.gravity_m_per_s2.unwrap_or(STANDARD_GRAVITY),
            0.1,
            1000.0,
            false,
        ),
    }
}

/// A rectangle [x0, y0, x1, y1] of whole pixels, x0 < x1 and y0 < y1.
fn rect(field: &str, r: [f64; 4], c: &mut Checker) -> Rect {
    let ok = r.iter().all(|v| v.fract() == 0.0 && (0.0..=65_535.0).contains(v)) && r[0] < r[2] && r[1] < r[3];
    if !ok {
        c.push(
            field,
            format!(
                "[{}, {}, {}, {}] is not a rectangle [x0, y0, x1, y1] of whole pixels from 0 to 65535 with x0 < x1 and y0 < y1",
                r[0], r[1], r[2], r[3]
            ),
        );
    }
    r.map(|v| v.clamp(0.0, 65_535.0) as u32)
}

/// Parse a CSV frame table `frame,x_px,y_px` (a header row; a units row is skipped).
fn parse_table(text: &[u8]) -> Result<Vec<(u64, Real, Real)>, ApiError> {
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text);
    let headers = rdr
        .headers()
        .map_err(|_| {
            ApiError::field(
                "/frame_table",
                "is not a readable CSV: its header row frame,x_px,y_px is missing or not text",
            )
        })?
        .clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            ApiError::field(
                "/frame_table",
                format!("has no column {}; the columns are frame,x_px,y_px", excerpt(name)),
            )
        })
    };
    let (cf, cx, cy) = (col("frame")?, col("x_px")?, col("y_px")?);
    let mut rows = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|_| {
            ApiError::field(
                "/frame_table",
                format!("row {} is not a CSV row of the header's three columns", i + 2),
            )
        })?;
        let get = |k: usize| rec.get(k).unwrap_or("").parse::<f64>();
        match (get(cf), get(cx), get(cy)) {
            (Ok(f), Ok(x), Ok(y)) if f >= 0.0 && f.fract() == 0.0 && x.is_finite() && y.is_finite() => {
                rows.push((f as u64, x, y))
            }
            _ if i == 0 => continue, // a units row
            _ => {
                return Err(ApiError::field(
                    "/frame_table",
                    format!(
                        "row {} is not a frame number and two finite pixel coordinates: {}",
                        i + 2,
                        excerpt(&rec.iter().collect::<Vec<_>>().join(","))
                    ),
                ));
            }
        }
        if rows.len() > MAX_FILM_FRAMES {
            return Err(ApiError::field(
                "/frame_table",
                format!("has more than {MAX_FILM_FRAMES} rows"),
            ));
        }
    }
    Ok(rows)
}

/// What the body held.
enum Film {
    /// PNG frames and ZIPs of them, in order.
    Files(Vec<FilePart>),
    /// A frame table CSV, not yet parsed.
    Csv(Bytes),
    /// A frame table of a JSON body.
    Table(Vec<(u64, Real, Real)>),
}

/// The settings and the film of a multipart body.
async fn from_multipart(req: Request) -> Result<(FilmSettings, Film), ApiError> {
    let parts = super::film_upload::read(req, FILM_BODY_LIMIT).await?;
    let settings: FilmSettings = typed(&Value::Object(parts.settings))?;
    let film = match (parts.files.is_empty(), parts.table) {
        (false, None) => Film::Files(parts.files),
        (true, Some(t)) => Film::Csv(t),
        (true, None) => {
            return Err(ApiError::field(
                "/frame",
                "no frames: send PNG frames, a ZIP of them or a frame table",
            ));
        }
        (false, Some(_)) => {
            return Err(ApiError::field(
                "/frame_table",
                "send frames or a frame table, not both",
            ));
        }
    };
    Ok((settings, film))
}

/// The settings and the frame table of a JSON body.
fn from_json(bytes: &[u8]) -> Result<(FilmSettings, Film), ApiError> {
    let s: FilmSettings = super::json::parse(bytes)?;
    let rows = s
        .frames
        .as_ref()
        .ok_or_else(|| ApiError::field("/frames", "is required: the frame table [{frame, x_px, y_px}]"))?;
    if rows.len() > MAX_FILM_FRAMES {
        return Err(ApiError::field(
            "/frames",
            format!("has {} rows; at most {MAX_FILM_FRAMES}", rows.len()),
        ));
    }
    let table = rows.iter().map(|r| (r.frame, r.x_px, r.y_px)).collect();
    Ok((s, Film::Table(table)))
}

/// The settings' frame times.
fn timing(s: &FilmSettings) -> super::film_frames::Timing<'_> {
    super::film_frames::Timing {
        index: s.frame_index.as_deref(),
        times: s.frame_times_s.as_deref(),
    }
}

/// Track the film (in the pool, under `deadline`).
fn track(
    film: Film,
    g: &FilmGeometry,
    s: &FilmSettings,
    deadline: std::time::Instant,
) -> Result<(Tracked, Clock, String), ApiError> {
    let table = |rows: Vec<(u64, Real, Real)>, field: &'static str| {
        if let Some(k) = rows.windows(2).position(|w| w[1].0 <= w[0].0) {
            return Err(ApiError::field(
                field,
                format!(
                    "the frame numbers must increase from row to row: row {} has frame {} after {}",
                    k + 1,
                    rows[k + 1].0,
                    rows[k].0
                ),
            ));
        }
        let numbers: Vec<Option<u64>> = rows.iter().map(|r| Some(r.0)).collect();
        let t = timing(s);
        let mut clk =
            clock(rows.len(), g.fps, &numbers, None, t.times).map_err(|e| ApiError::field(e.field, e.message))?;
        if clk.source != TimeSource::FrameTimes {
            clk.source = TimeSource::Table;
        }
        for (given, field) in [
            (s.frame_index.is_some(), "/frame_index"),
            (s.roi_px.is_some(), "/roi_px"),
            (s.masks_px.is_some(), "/masks_px"),
        ] {
            if given {
                return Err(ApiError::field(
                    field,
                    "is for PNG frames: a frame table is already tracked and numbers its frames in its frame column",
                ));
            }
        }
        let n = rows.len();
        let tracked = Tracked {
            frames: from_table(&rows, &clk.times, g),
            ..Tracked::default()
        };
        Ok((tracked, clk, format!("a frame table of {n} rows")))
    };
    match film {
        Film::Files(files) => track_parts(&files, g, timing(s), deadline),
        Film::Csv(text) => table(parse_table(&text)?, "/frame_table"),
        Film::Table(rows) => table(rows, "/frames"),
    }
}

/// `POST /api/v1/drop/analysis`.
pub async fn post(
    State(state): State<AppState>,
    _upload: Upload<FilmUpload>,
    req: Request,
) -> Result<Response, ApiError> {
    identity_encoding(req.headers())?;
    let ct = essence(req.headers());
    let started = std::time::Instant::now();
    let (settings, film) = if ct == "multipart/form-data" {
        declared_within(req.headers(), FILM_BODY_LIMIT)?;
        from_multipart(req).await?
    } else if is_json(&ct) {
        let (parts, body) = req.into_parts();
        let bytes = read_limited(&parts.headers, body, FILM_JSON_LIMIT).await?;
        state.pool.run(move |_| from_json(&bytes)).await??
    } else {
        return Err(unsupported(
            req.headers(),
            "multipart/form-data (PNG frames, ZIPs of them or a frame table CSV) or application/json (a frame table)",
        ));
    };
    let mut c = Checker::default();
    let g = geometry(&settings, &mut c);
    c.finish().map_err(ApiError::invalid)?;
    let g2 = g.clone();
    let (tracked, clk, source) = state
        .pool
        .run(move |deadline| track(film, &g2, &settings, deadline))
        .await??;
    let measured = analyse(&tracked.frames, &g, tracked.radius_px);
    let mut warnings = film_warnings(&g, &clk, &tracked.frames, measured.as_ref().ok(), tracked.radius_px);
    if tracked.frames_with_other_objects > 0 {
        warnings.push(format!(
            "{} frames showed more than one bright region; the granule was followed by its size and its predicted position and the others ignored",
            tracked.frames_with_other_objects
        ));
    }
    json_response(&response(&g, &tracked, &clk, &source, &measured, warnings, started))
}

/// The response's body.
fn response(
    g: &FilmGeometry,
    tracked: &Tracked,
    clk: &Clock,
    source: &str,
    measured: &Result<crate::rigs::drop::measure::FilmMeasurement, crate::rigs::drop::measure::MeasureError>,
    warnings: Vec<String>,
    started: std::time::Instant,
) -> Value {
    let m = measured.as_ref().ok();
    json!({
        "source": source,
        "frames": tracked.frames,
        "frames_tracked": tracked.frames.len(),
        "frames_without_granule": tracked.frames_without,
        "frames_without_granule_numbers": tracked.without_numbers,
        "frames_without_granule_reasons": tracked.without_reasons.iter().map(|(a, n)| json!({"frames": n, "reason": a.words()})).collect::<Vec<_>>(),
        "frames_with_other_objects": tracked.frames_with_other_objects,
        "frames_missing": clk.gaps.iter().map(|(n, k)| json!({"after_frame": n, "missing": k})).collect::<Vec<_>>(),
        "frame_times": clk.source.words(),
        "radius_px": tracked.radius_px,
        "tracked_diameter_m": tracked.radius_px.map(|r| 2.0 * r * g.pixel_size_m),
        "frame_size_px": tracked.frame_size.map(|(w, h)| [w, h]),
        "bit_depth": tracked.bit_depth,
        "background": tracked.background,
        "evaluated": match m {
            Some(m) => m.evaluated.words(g.pixel_size_m),
            None => "not evaluated: the film could not be measured".to_string(),
        },
        "implied_gravity_m_per_s2": m.map(|m| {
            let (a, s) = implied_gravity(m);
            json!({"value": a, "std": s})
        }),
        "measurement": m.map(Measurement::from),
        "error": measured.as_ref().err().map(|e| e.to_string()),
        "warnings": warnings,
        "settings": {
            "fps": g.fps, "pixel_size_m": g.pixel_size_m, "inclination_deg": g.inclination.to_degrees(),
            "plate_row_px": g.plate_row_px, "diameter_m": g.diameter_m, "fit_frames": g.fit_frames,
            "roi_px": g.roi_px, "masks_px": g.masks_px, "gravity_m_per_s2": g.gravity,
        },
        "solver": {"wall_time_s": started.elapsed().as_secs_f64()},
    })
}
