//! Content negotiation on `Accept`: JSON by default, CSV for curves, SVG for charts.

use super::error::ApiError;
use axum::http::{HeaderMap, StatusCode, header};

/// Response formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// application/json
    Json,
    /// text/csv
    Csv,
    /// image/svg+xml
    Svg,
    /// image/png
    Png,
}

impl Format {
    fn mime(self) -> &'static str {
        match self {
            Format::Json => "application/json",
            Format::Csv => "text/csv",
            Format::Svg => "image/svg+xml",
            Format::Png => "image/png",
        }
    }
}

/// The first of `offered` the client accepts (in its order of preference); JSON when
/// `Accept` is absent or `*/*`; 406 otherwise.
pub fn negotiate(headers: &HeaderMap, offered: &[Format]) -> Result<Format, ApiError> {
    let Some(accept) = headers.get(header::ACCEPT).and_then(|v| v.to_str().ok()) else {
        return Ok(Format::Json);
    };
    let mut wanted: Vec<(f32, &str)> = accept
        .split(',')
        .map(|part| {
            let mut it = part.split(';');
            let mime = it.next().unwrap_or("").trim();
            let q = it
                .find_map(|p| p.trim().strip_prefix("q="))
                .and_then(|q| q.parse().ok())
                .unwrap_or(1.0);
            (q, mime)
        })
        .collect();
    wanted.sort_by(|a, b| b.0.total_cmp(&a.0));
    for (q, mime) in wanted {
        if q <= 0.0 {
            continue;
        }
        if mime == "*/*" || mime == "application/problem+json" {
            return Ok(Format::Json);
        }
        // a type wildcard (`text/*`, `image/*`, `application/*`) takes the first offered
        // format of that type
        if let Some(kind) = mime.strip_suffix("/*")
            && let Some(f) = offered.iter().find(|f| f.mime().split('/').next() == Some(kind))
        {
            return Ok(*f);
        }
        if let Some(f) = offered.iter().find(|f| f.mime() == mime) {
            return Ok(*f);
        }
    }
    let names: Vec<_> = offered.iter().map(|f| f.mime()).collect();
    Err(ApiError::new(
        StatusCode::NOT_ACCEPTABLE,
        "Not acceptable",
        format!("this route answers {}; Accept was {accept:?}", names.join(", ")),
    ))
}
