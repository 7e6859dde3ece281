//! Limits of a request's head, answered as problem+json: a URL over [`MAX_URI_BYTES`]
//! (414), headers over [`MAX_HEADER_BYTES`] or more than [`MAX_HEADERS`] of them (431);
//! and the statuses of a body that could not be read (408 late, 413 too large).
//! Far beyond these (a URL over 64 KiB, headers over about 400 KiB or more than
//! [`crate::serve::limits::HYPER_MAX_HEADERS`] lines) the HTTP layer answers the bare
//! status without a body before the router sees the request.

use super::error::ApiError;
use axum::extract::Request;
use axum::http::StatusCode;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

/// Longest path and query, bytes.
pub const MAX_URI_BYTES: usize = 8 * 1024;
/// Largest total of header names and values, bytes.
pub const MAX_HEADER_BYTES: usize = 32 * 1024;
/// Most header lines.
pub const MAX_HEADERS: usize = 100;

/// The middleware: refuse an over-long URL or over-large headers before routing.
pub async fn check(req: Request, next: Next) -> Response {
    let uri = req.uri().path_and_query().map_or(0, |p| p.as_str().len());
    if uri > MAX_URI_BYTES {
        return ApiError::new(
            StatusCode::URI_TOO_LONG,
            "URL too long",
            format!(
                "the URL is {uri} bytes long; at most {MAX_URI_BYTES} are allowed (the parameters of a computation go in its JSON body)"
            ),
        )
        .into_response();
    }
    let h = req.headers();
    let bytes: usize = h.iter().map(|(k, v)| k.as_str().len() + v.len() + 4).sum();
    if bytes > MAX_HEADER_BYTES || h.len() > MAX_HEADERS {
        return ApiError::new(
            StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
            "Headers too large",
            format!(
                "the request has {} header lines of {bytes} bytes in all; at most {MAX_HEADERS} lines and {MAX_HEADER_BYTES} bytes are allowed",
                h.len()
            ),
        )
        .into_response();
    }
    next.run(req).await
}

/// Whether a body error (from any layer) is the server's body-read deadline.
pub fn is_body_timeout(e: &(dyn std::error::Error + 'static)) -> bool {
    let mut cur = Some(e);
    while let Some(x) = cur {
        if x.is::<tower_http::timeout::TimeoutError>() {
            return true;
        }
        cur = x.source();
    }
    false
}

/// 408: the server's body-read deadline passed before the body was complete.
pub fn body_timeout() -> ApiError {
    ApiError::new(
        StatusCode::REQUEST_TIMEOUT,
        "Request timeout",
        "the request body did not arrive within the server's body-read time (30 s from the end of the headers by default): send it again, faster",
    )
}
