//! `POST /api/v1/drop/analysis`: a user's own film. Either `multipart/form-data` with the
//! settings as text fields and the frames as PNG files (in order), one ZIP of PNGs
//! (sorted by name) or a frame table CSV (`frame,x_px,y_px`); or JSON with the settings
//! and a frame table. The route takes bodies up to 64 MiB.

use super::AppState;
use super::drop::{Measurement, json_response};
use super::error::ApiError;
use super::json::typed;
use super::validate::Checker;
use crate::math::Real;
use crate::rigs::drop::camera::{GrayImage, decode_png};
use crate::rigs::drop::film::{FilmGeometry, Tracked, analyse, from_table, track_images};
use axum::extract::{FromRequest, Multipart, Request, State};
use axum::http::{StatusCode, header};
use axum::response::Response;
use serde::Deserialize;
use serde_json::{Value, json};

/// Largest body of this route, bytes.
pub const FILM_BODY_LIMIT: usize = 64 * 1024 * 1024;
/// Most frames of a film.
pub const MAX_FILM_FRAMES: usize = 4000;
/// Largest frame, pixels.
pub const MAX_FILM_FRAME_PIXELS: u64 = 4_194_304;
/// Most pixels of a whole film once decoded (a PNG compresses black frames a thousandfold:
/// the body limit alone does not bound the work).
pub const MAX_FILM_PIXELS: u64 = 268_435_456;
/// Most bytes unpacked from a ZIP.
pub const MAX_UNZIPPED_BYTES: u64 = 268_435_456;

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
    }
}

/// Parse a CSV frame table `frame,x_px,y_px` (a header row; a units row is skipped).
fn parse_table(text: &str) -> Result<Vec<(u64, Real, Real)>, ApiError> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .map_err(|e| ApiError::field("/frame_table", format!("is not a readable CSV: {e}")))?
        .clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            ApiError::field(
                "/frame_table",
                format!("has no column {name:?}; the columns are frame,x_px,y_px"),
            )
        })
    };
    let (cf, cx, cy) = (col("frame")?, col("x_px")?, col("y_px")?);
    let mut rows = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| ApiError::field("/frame_table", format!("row {}: {e}", i + 2)))?;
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
                        "row {} is not a frame number and two finite pixel coordinates: {:?}",
                        i + 2,
                        rec.iter().collect::<Vec<_>>()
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

/// The PNG files of a ZIP, sorted by name, unpacked up to MAX_UNZIPPED_BYTES in all.
fn unzip(bytes: &[u8]) -> Result<Vec<Vec<u8>>, ApiError> {
    let bad = |m: String| ApiError::field("/frames_zip", m);
    let mut archive =
        zip::ZipArchive::new(std::io::Cursor::new(bytes)).map_err(|e| bad(format!("is not a readable ZIP: {e}")))?;
    let mut names: Vec<String> = archive
        .file_names()
        .filter_map(|n| n.ok().map(|n| n.to_string()))
        .filter(|n| n.to_lowercase().ends_with(".png"))
        .collect();
    names.sort();
    if names.len() > MAX_FILM_FRAMES {
        return Err(bad(format!(
            "holds {} PNG frames; at most {MAX_FILM_FRAMES}",
            names.len()
        )));
    }
    let mut left = MAX_UNZIPPED_BYTES;
    let mut files = Vec::with_capacity(names.len());
    for n in names {
        let f = archive.by_name(&n).map_err(|e| bad(format!("{n}: {e}")))?;
        let mut buf = Vec::new();
        // read at most what is left of the budget, whatever the entry declares
        let read = std::io::Read::read_to_end(&mut std::io::Read::take(f, left + 1), &mut buf)
            .map_err(|e| bad(format!("{n}: {e}")))? as u64;
        if read > left {
            return Err(bad(format!(
                "unpacks to more than {} MiB of PNG",
                MAX_UNZIPPED_BYTES / (1024 * 1024)
            )));
        }
        left -= read;
        files.push(buf);
    }
    Ok(files)
}

/// Decode the frames (under the deadline and a budget of MAX_FILM_PIXELS decoded pixels).
fn decode_all(pngs: &[Vec<u8>], zipped: bool, deadline: std::time::Instant) -> Result<Vec<GrayImage>, ApiError> {
    let field = |k: usize| {
        if zipped {
            "/frames_zip".to_string()
        } else {
            format!("/frame/{k}")
        }
    };
    let mut left = MAX_FILM_PIXELS;
    let mut images = Vec::with_capacity(pngs.len());
    for (k, png) in pngs.iter().enumerate() {
        if std::time::Instant::now() >= deadline || crate::numerics::budget::cancelled() {
            return Err(ApiError::new(
                StatusCode::UNPROCESSABLE_ENTITY,
                "Too large",
                format!("decoding the film ran out of the time budget after {k} frames"),
            ));
        }
        let img = decode_png(png, MAX_FILM_FRAME_PIXELS.min(left)).map_err(|e| {
            ApiError::field(
                field(k),
                format!("frame {k}: {e} (a film may have {MAX_FILM_PIXELS} px in all)"),
            )
        })?;
        left -= img.pixels.len() as u64;
        images.push(img);
    }
    Ok(images)
}

/// What the body held.
enum Film {
    /// PNG files, in order; `true` when they came from a ZIP.
    Pngs(Vec<Vec<u8>>, bool),
    Table(Vec<(u64, Real, Real)>),
}

async fn read_multipart(req: Request, state: &AppState) -> Result<(FilmSettings, Film), ApiError> {
    let mut mp = Multipart::from_request(req, state)
        .await
        .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, "Malformed multipart body", e.body_text()))?;
    let mut settings = serde_json::Map::new();
    let mut pngs: Vec<Vec<u8>> = Vec::new();
    let mut zipped = false;
    let mut table = None;
    let too_large = |e: axum::extract::multipart::MultipartError| {
        ApiError::new(
            StatusCode::from_u16(e.status().as_u16()).unwrap_or(StatusCode::BAD_REQUEST),
            "Unreadable part",
            format!(
                "{} (this route takes bodies up to {} MiB)",
                e.body_text(),
                FILM_BODY_LIMIT / (1024 * 1024)
            ),
        )
    };
    while let Some(field) = mp.next_field().await.map_err(too_large)? {
        let name = field.name().unwrap_or("").to_string();
        let is_file = field.file_name().is_some();
        let bytes = field.bytes().await.map_err(too_large)?;
        match name.as_str() {
            "frame" | "frames" => {
                if pngs.len() >= MAX_FILM_FRAMES {
                    return Err(ApiError::field("/frame", format!("at most {MAX_FILM_FRAMES} frames")));
                }
                pngs.push(bytes.to_vec());
            }
            "frames_zip" => {
                pngs.extend(unzip(&bytes)?);
                zipped = true;
            }
            "frame_table" => table = Some(parse_table(&String::from_utf8_lossy(&bytes))?),
            _ if is_file => {
                return Err(ApiError::field(
                    format!("/{name}"),
                    "is not a file part of this route: frame (PNG, repeated), frames_zip (ZIP of PNGs) or frame_table (CSV)",
                ));
            }
            _ => {
                let text = String::from_utf8_lossy(&bytes).trim().to_string();
                let v = match name.as_str() {
                    "fit_frames" => text.parse::<u64>().map(Value::from).ok(),
                    _ => text
                        .parse::<f64>()
                        .ok()
                        .and_then(|x| serde_json::Number::from_f64(x).map(Value::Number)),
                };
                settings.insert(name.clone(), v.unwrap_or(Value::String(text)));
            }
        }
    }
    let settings: FilmSettings = typed(&Value::Object(settings))?;
    let film = match (pngs.is_empty(), table) {
        (false, None) => Film::Pngs(pngs, zipped),
        (true, Some(t)) => Film::Table(t),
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

/// `POST /api/v1/drop/analysis`.
pub async fn post(State(state): State<AppState>, req: Request) -> Result<Response, ApiError> {
    let ct = req
        .headers()
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .to_string();
    let (settings, film) = if ct.starts_with("multipart/form-data") {
        read_multipart(req, &state).await?
    } else if ct.starts_with("application/json") {
        let super::json::ApiJson(v): super::json::ApiJson<Value, FILM_BODY_LIMIT> =
            super::json::ApiJson::from_request(req, &state).await?;
        let s: FilmSettings = typed(&v)?;
        let rows = s
            .frames
            .clone()
            .ok_or_else(|| ApiError::field("/frames", "is required: the frame table [{frame, x_px, y_px}]"))?;
        if rows.len() > MAX_FILM_FRAMES {
            return Err(ApiError::field(
                "/frames",
                format!("has {} rows; at most {MAX_FILM_FRAMES}", rows.len()),
            ));
        }
        (s, Film::Table(rows.iter().map(|r| (r.frame, r.x_px, r.y_px)).collect()))
    } else {
        return Err(ApiError::new(
            StatusCode::UNSUPPORTED_MEDIA_TYPE,
            "Unsupported media type",
            format!(
                "send multipart/form-data (PNG frames, a ZIP or a frame table CSV) or application/json (a frame table); got {ct:?}"
            ),
        ));
    };
    let mut c = Checker::default();
    let g = geometry(&settings, &mut c);
    c.finish().map_err(ApiError::invalid)?;
    let started = std::time::Instant::now();
    let (tracked, source) = state
        .pool
        .run(move |deadline| match film {
            Film::Pngs(pngs, zipped) => {
                let images = decode_all(&pngs, zipped, deadline)?;
                let n = images.len();
                Ok((track_images(&images, &g, Some(deadline)), format!("{n} PNG frames")))
            }
            Film::Table(rows) => {
                let n = rows.len();
                Ok((
                    Tracked {
                        frames: from_table(&rows, &g),
                        frames_without: 0,
                        frames_with_other_objects: 0,
                        radius_px: None,
                    },
                    format!("a frame table of {n} rows"),
                ))
            }
        })
        .await??;
    let measured = analyse(&tracked.frames, &g, tracked.radius_px);
    let mut warnings = Vec::new();
    if tracked.frames_with_other_objects > 0 {
        warnings.push(format!(
            "{} frames showed more than one bright region; the granule was followed by its predicted position and the others ignored",
            tracked.frames_with_other_objects
        ));
    }
    json_response(&json!({
        "source": source,
        "frames": tracked.frames,
        "frames_tracked": tracked.frames.len(),
        "frames_without_granule": tracked.frames_without,
        "frames_with_other_objects": tracked.frames_with_other_objects,
        "radius_px": tracked.radius_px,
        "evaluated": if g.plate_row_px.is_some() && g.inclination == 0.0 && (g.diameter_m.is_some() || tracked.radius_px.is_some()) {
            "where the fits touch the plate row"
        } else {
            "where the fits before and after the impact meet"
        },
        "measurement": measured.as_ref().ok().map(Measurement::from),
        "error": measured.as_ref().err().map(|e| e.to_string()),
        "warnings": warnings,
        "settings": {
            "fps": g.fps, "pixel_size_m": g.pixel_size_m, "inclination_deg": g.inclination.to_degrees(),
            "plate_row_px": g.plate_row_px, "diameter_m": g.diameter_m, "fit_frames": g.fit_frames,
        },
        "solver": {"wall_time_s": started.elapsed().as_secs_f64()},
    }))
}
