//! Reading a request body: its media type (only `application/json` and
//! `application/*+json` are JSON), its `Content-Encoding` (none is decoded: any but
//! `identity` is refused with 415), and its bytes, checked against the route's limit
//! before reading (`Content-Length`) and while they stream (a chunked body).

use super::error::{ApiError, excerpt};
use axum::body::{Body, Bytes};
use axum::http::{HeaderMap, StatusCode, header};

/// The media type of `Content-Type` without parameters, in lower case (`""` if absent).
pub fn essence(headers: &HeaderMap) -> String {
    headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .unwrap_or("")
        .split(';')
        .next()
        .unwrap_or("")
        .trim()
        .to_ascii_lowercase()
}

/// `application/json` or a structured suffix `application/…+json` (RFC 6839).
pub fn is_json(essence: &str) -> bool {
    essence == "application/json"
        || essence
            .strip_prefix("application/")
            .is_some_and(|sub| sub.len() > "+json".len() && sub.ends_with("+json"))
}

/// 415 naming what was sent (an excerpt) and what the route takes.
pub fn unsupported(headers: &HeaderMap, wanted: &str) -> ApiError {
    let ct = headers
        .get(header::CONTENT_TYPE)
        .map(|v| String::from_utf8_lossy(v.as_bytes()).into_owned());
    let got = match ct {
        Some(ct) => format!("got Content-Type {}", excerpt(&ct)),
        None => "the request has no Content-Type".into(),
    };
    ApiError::new(
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
        "Unsupported media type",
        format!("send the body as {wanted}; {got}"),
    )
}

/// 415 unless the body is sent as it is (no `Content-Encoding`, or `identity`).
pub fn identity_encoding(headers: &HeaderMap) -> Result<(), ApiError> {
    let encodings: Vec<String> = headers
        .get_all(header::CONTENT_ENCODING)
        .iter()
        .flat_map(|v| {
            String::from_utf8_lossy(v.as_bytes())
                .split(',')
                .map(|s| s.trim().to_ascii_lowercase())
                .filter(|s| !s.is_empty() && s != "identity")
                .collect::<Vec<_>>()
        })
        .collect();
    if encodings.is_empty() {
        return Ok(());
    }
    Err(ApiError::new(
        StatusCode::UNSUPPORTED_MEDIA_TYPE,
        "Unsupported content encoding",
        format!(
            "the body is sent with Content-Encoding {}, which this server does not decode; send it uncompressed (no Content-Encoding)",
            excerpt(&encodings.join(", "))
        ),
    ))
}

/// 413 for a body over `limit` bytes.
pub fn too_large(limit: usize) -> ApiError {
    ApiError::new(
        StatusCode::PAYLOAD_TOO_LARGE,
        "Body too large",
        format!(
            "the request body exceeds this route's limit of {}",
            bytes_in_words(limit)
        ),
    )
}

/// `n` bytes in words: "65536 bytes (64 KiB)".
pub fn bytes_in_words(n: usize) -> String {
    match n {
        n if n >= 1 << 20 && n % (1 << 20) == 0 => format!("{n} bytes ({} MiB)", n >> 20),
        n if n >= 1 << 10 && n % (1 << 10) == 0 => format!("{n} bytes ({} KiB)", n >> 10),
        n => format!("{n} bytes"),
    }
}

/// 413 at once when the declared `Content-Length` exceeds `limit`.
pub fn declared_within(headers: &HeaderMap, limit: usize) -> Result<Option<usize>, ApiError> {
    let declared = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.trim().parse::<u64>().ok());
    match declared {
        Some(n) if n > limit as u64 => Err(too_large(limit)),
        Some(n) => Ok(Some(n as usize)),
        None => Ok(None),
    }
}

/// The whole body, refused (413) as soon as it passes `limit` bytes while it streams.
pub async fn read_limited(headers: &HeaderMap, body: Body, limit: usize) -> Result<Bytes, ApiError> {
    declared_within(headers, limit)?;
    axum::body::to_bytes(body, limit).await.map_err(|e| {
        if super::http_limits::is_body_timeout(&e) {
            return super::http_limits::body_timeout();
        }
        if e.into_inner().is::<http_body_util::LengthLimitError>() {
            too_large(limit)
        } else {
            ApiError::new(
                StatusCode::BAD_REQUEST,
                "Unreadable body",
                "the request body could not be read to its end (the upload broke off)",
            )
        }
    })
}
