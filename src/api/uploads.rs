//! The process-wide bound on the memory of uploads. A route that takes large bodies
//! (a film, a measured curve) holds a share of one budget of `UPLOAD_MEMORY_MIB` from
//! before its body is read until its answer is made: the share is the route's bound on
//! one request's peak memory for the body's size (its `Content-Length`, or the route's
//! limit when the body is chunked). When the budget is spent, a new upload waits up to
//! `GATE_WAIT` and is then answered 503 with `Retry-After`: the process's peak stays
//! bounded however many clients upload at once.

use super::error::ApiError;
use axum::extract::FromRequestParts;
use axum::http::request::Parts;
use axum::http::{StatusCode, header};
use std::marker::PhantomData;
use std::sync::{Arc, OnceLock};
use std::time::Duration;
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

/// Memory all uploads in progress may hold at once, MiB.
pub const UPLOAD_MEMORY_MIB: u32 = 512;

/// Longest wait for a share of the budget before a busy answer.
pub const GATE_WAIT: Duration = Duration::from_secs(2);

const MIB: u64 = 1 << 20;

/// A kind of upload: its body limit and its bound on one request's peak memory.
pub trait UploadKind {
    /// Largest body, bytes.
    const LIMIT: usize;
    /// Peak memory of one request with a body of `bytes`, bytes.
    fn peak_bytes(bytes: u64) -> u64;
}

/// A user's film (`/api/v1/drop/analysis`): the parts held (up to twice the body while
/// they are collected) plus one frame at a time — one unzipped entry, its decoded image
/// and the tracking's labels — within 96 MiB.
pub struct Film;

impl UploadKind for Film {
    const LIMIT: usize = 64 * 1024 * 1024;
    fn peak_bytes(bytes: u64) -> u64 {
        2 * bytes + 96 * MIB
    }
}

/// A measured curve (`/api/v1/compression/analysis`): each number of the body (two bytes
/// or more) becomes a double, held up to three times, plus the fit's own arrays.
pub struct Curve;

impl UploadKind for Curve {
    const LIMIT: usize = super::json::CURVE_BODY_LIMIT;
    fn peak_bytes(bytes: u64) -> u64 {
        12 * bytes + 16 * MIB
    }
}

fn gate() -> &'static Arc<Semaphore> {
    static GATE: OnceLock<Arc<Semaphore>> = OnceLock::new();
    GATE.get_or_init(|| Arc::new(Semaphore::new(UPLOAD_MEMORY_MIB as usize)))
}

/// A held share of the upload budget (released when dropped, with the request).
pub struct Upload<K> {
    /// The share, MiB.
    pub mib: u32,
    _permit: OwnedSemaphorePermit,
    _kind: PhantomData<K>,
}

/// The share of the budget of a body of `bytes` (MiB, rounded up, at most the budget).
pub fn share_mib<K: UploadKind>(bytes: u64) -> u32 {
    K::peak_bytes(bytes.min(K::LIMIT as u64))
        .div_ceil(MIB)
        .min(UPLOAD_MEMORY_MIB as u64) as u32
}

impl<S: Send + Sync, K: UploadKind + Send> FromRequestParts<S> for Upload<K> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        let declared = parts
            .headers
            .get(header::CONTENT_LENGTH)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.trim().parse::<u64>().ok());
        let mib = share_mib::<K>(declared.unwrap_or(K::LIMIT as u64));
        let permit = tokio::time::timeout(GATE_WAIT, gate().clone().acquire_many_owned(mib))
            .await
            .map_err(|_| busy())?
            .map_err(|_| busy())?;
        Ok(Upload {
            mib,
            _permit: permit,
            _kind: PhantomData,
        })
    }
}

fn busy() -> ApiError {
    let mut e = ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        "Busy",
        format!(
            "the server is busy: other uploads hold the {UPLOAD_MEMORY_MIB} MiB it gives to uploads at once; retry in a moment"
        ),
    );
    e.retry_after = Some(2);
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_largest_films_fit_the_budget_and_a_third_waits() {
        let full = share_mib::<Film>(Film::LIMIT as u64);
        assert_eq!(full, 2 * 64 + 96);
        assert!(2 * full <= UPLOAD_MEMORY_MIB && 3 * full > UPLOAD_MEMORY_MIB);
        assert_eq!(share_mib::<Film>(1000), 97);
        assert_eq!(share_mib::<Curve>(Curve::LIMIT as u64), 12 * 8 + 16);
    }

    async fn admit(bytes: u64) -> Result<Upload<Film>, ApiError> {
        let req = axum::http::Request::post("/")
            .header(header::CONTENT_LENGTH, bytes)
            .body(())
            .unwrap();
        let (mut parts, _) = req.into_parts();
        Upload::<Film>::from_request_parts(&mut parts, &()).await
    }

    #[tokio::test]
    async fn a_third_largest_film_is_busy_until_one_ends() {
        let first = admit(Film::LIMIT as u64).await.unwrap();
        let _second = admit(Film::LIMIT as u64).await.unwrap();
        let started = std::time::Instant::now();
        let third = admit(Film::LIMIT as u64).await;
        let e = third.err().expect("the budget is spent");
        assert_eq!((e.status, e.retry_after), (503, Some(2)));
        assert!(started.elapsed() >= GATE_WAIT);
        // nor does a small one (98 MiB) beside them
        assert!(admit(1 << 20).await.is_err());
        drop(first);
        assert_eq!(admit(Film::LIMIT as u64).await.unwrap().mib, 224);
    }
}
