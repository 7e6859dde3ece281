//! The parts of a film sent as `multipart/form-data`, read as they stream: the settings
//! (text fields, each at most `MAX_SETTING_BYTES`, each given once), the frames (PNG files
//! `frame`, in order, or ZIPs `frames_zip`) or one frame table (`frame_table`, a CSV of at
//! most `MAX_TABLE_BYTES`), the whole body within the route's limit. Nothing is decoded
//! here: that runs in the computation pool (see `film_frames`).

use super::error::{ApiError, excerpt};
use super::film_frames::{FilePart, MAX_FILM_FRAMES};
use axum::body::Bytes;
use axum::extract::multipart::{Field, MultipartError};
use axum::extract::{FromRequest, Multipart, Request};
use axum::http::StatusCode;
use serde_json::{Map, Value};

/// Largest text field (a setting), bytes.
pub const MAX_SETTING_BYTES: usize = 256;
/// Largest list setting (`frame_index`, `frame_times_s`, `masks_px`: a JSON array), bytes.
pub const MAX_LIST_SETTING_BYTES: usize = 128 * 1024;
/// Largest frame table, bytes (4000 rows need about 100 KiB).
pub const MAX_TABLE_BYTES: usize = 1024 * 1024;

/// What the parts held.
#[derive(Default)]
pub struct FilmParts {
    /// The settings, by name (numbers where they read as numbers).
    pub settings: Map<String, Value>,
    /// The file parts with frames, in order.
    pub files: Vec<FilePart>,
    /// The frame table's text.
    pub table: Option<Bytes>,
}

fn unreadable(e: MultipartError, limit: usize) -> ApiError {
    let status = StatusCode::from_u16(e.status().as_u16()).unwrap_or(StatusCode::BAD_REQUEST);
    if status == StatusCode::PAYLOAD_TOO_LARGE {
        return super::body::too_large(limit);
    }
    ApiError::new(
        status,
        "Unreadable part",
        "the multipart/form-data body could not be read: it is malformed or cut short",
    )
}

/// A part's bytes, refused at `field` once they pass `max`.
async fn collect(mut part: Field<'_>, field: &str, max: usize, limit: usize) -> Result<Bytes, ApiError> {
    // the chunks kept as they came and joined once: at most twice the part in memory
    let (mut chunks, mut len) = (Vec::<Bytes>::new(), 0usize);
    while let Some(chunk) = part.chunk().await.map_err(|e| unreadable(e, limit))? {
        len += chunk.len();
        if len > max {
            return Err(ApiError::field(
                field,
                format!("is larger than the {} allowed for it", super::body::bytes_in_words(max)),
            ));
        }
        chunks.push(chunk);
    }
    Ok(match chunks.len() {
        1 => chunks.pop().unwrap_or_default(),
        _ => Bytes::from(chunks.concat()),
    })
}

/// A setting's text as a JSON value: a number where it reads as one.
fn setting(name: &str, text: &str) -> Value {
    let v = match name {
        "fit_frames" => text.parse::<u64>().map(Value::from).ok(),
        // lists, written as JSON arrays
        "frame_index" | "frame_times_s" | "roi_px" | "masks_px" => {
            serde_json::from_str::<Value>(text).ok().filter(Value::is_array)
        }
        _ => text
            .parse::<f64>()
            .ok()
            .and_then(|x| serde_json::Number::from_f64(x).map(Value::Number)),
    };
    v.unwrap_or_else(|| Value::String(text.to_string()))
}

/// Read the parts of a `multipart/form-data` body of at most `limit` bytes.
pub async fn read(req: Request, limit: usize) -> Result<FilmParts, ApiError> {
    let mut mp = Multipart::from_request(req, &())
        .await
        .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, "Malformed multipart body", e.body_text()))?;
    let mut out = FilmParts::default();
    let mut frames = 0usize;
    while let Some(part) = mp.next_field().await.map_err(|e| unreadable(e, limit))? {
        let name = part.name().unwrap_or("").to_string();
        let is_file = part.file_name().is_some();
        let pointer = format!("/{}", super::json_check::segment(&name));
        match name.as_str() {
            "frame" | "frames" => {
                frames += 1;
                if frames > MAX_FILM_FRAMES {
                    return Err(ApiError::field(
                        "/frame",
                        format!("a film has at most {MAX_FILM_FRAMES} frames"),
                    ));
                }
                let file = part.file_name().map(str::to_string);
                out.files
                    .push(FilePart::Png(collect(part, &pointer, limit, limit).await?, file));
            }
            "frames_zip" => out
                .files
                .push(FilePart::Zip(collect(part, &pointer, limit, limit).await?)),
            "frame_table" if out.table.is_some() => {
                return Err(ApiError::field(pointer, "is given twice; send one frame table"));
            }
            "frame_table" => out.table = Some(collect(part, &pointer, MAX_TABLE_BYTES, limit).await?),
            _ if is_file => {
                return Err(ApiError::field(
                    pointer,
                    "is not a file part of this route: frame (PNG, repeated), frames_zip (ZIP of PNGs) or frame_table (CSV)",
                ));
            }
            _ if out.settings.contains_key(&name) => {
                return Err(ApiError::field(pointer, "is given twice; give each setting once"));
            }
            _ => {
                let max = match name.as_str() {
                    "frame_index" | "frame_times_s" | "masks_px" => MAX_LIST_SETTING_BYTES,
                    _ => MAX_SETTING_BYTES,
                };
                let bytes = collect(part, &pointer, max, limit).await?;
                let text = String::from_utf8_lossy(&bytes).trim().to_string();
                if text.chars().any(char::is_control) {
                    return Err(ApiError::field(
                        pointer,
                        format!(
                            "{} is not a setting's value (it holds control characters)",
                            excerpt(&text)
                        ),
                    ));
                }
                out.settings.insert(name.clone(), setting(&name, &text));
            }
        }
    }
    Ok(out)
}
