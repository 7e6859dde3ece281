//! Every computation runs off the async workers, a few at a time, each under its own
//! wall-time budget, so that no request stalls the others and none runs without bound.
//!
//! Two different answers when it cannot be done:
//! * **busy** (503 with `Retry-After`): the queue of waiting computations is full, or no
//!   slot freed up in time. Time spent waiting never counts against a job's budget.
//! * **too large** (422, before computing): each route estimates its work and refuses a
//!   request that exceeds the limit of one request (see the routes' `prepare`).
//!
//! A running job receives its deadline and stops by itself when it passes (the core's
//! loops check it, and the process-wide cancellation flag set at shutdown).

use super::error::ApiError;
use axum::http::StatusCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};
use tokio::sync::Semaphore;

/// The pool of computation slots and the budget of each job.
#[derive(Clone, Debug)]
pub struct ComputePool {
    slots: Arc<Semaphore>,
    waiting: Arc<AtomicUsize>,
    /// Largest number of jobs waiting for a slot; more are answered busy at once.
    pub max_waiting: usize,
    /// Longest wait for a slot before a busy answer.
    pub max_wait: Duration,
    /// Wall-time budget of one job once it runs.
    pub budget: Duration,
}

/// Leaves the waiting count when dropped (also when the request is abandoned).
struct Waiting(Arc<AtomicUsize>);

impl Drop for Waiting {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::Relaxed);
    }
}

impl ComputePool {
    /// `slots` concurrent jobs, each with `budget`; at most 64 waiting, each at most 20 s.
    pub fn new(slots: usize, budget: Duration) -> Self {
        ComputePool {
            slots: Arc::new(Semaphore::new(slots.max(1))),
            waiting: Arc::new(AtomicUsize::new(0)),
            max_waiting: 64,
            max_wait: Duration::from_secs(20),
            budget,
        }
    }

    /// Run `job` on the blocking pool with its deadline. Busy (503 with `Retry-After`)
    /// when the queue is full or no slot frees up within `max_wait`.
    pub async fn run<T: Send + 'static>(&self, job: impl FnOnce(Instant) -> T + Send + 'static) -> Result<T, ApiError> {
        let queued = self.waiting.fetch_add(1, Ordering::Relaxed) + 1;
        let waiting = Waiting(self.waiting.clone());
        if queued > self.max_waiting {
            return Err(busy(format!(
                "the server is busy: {} computations are already waiting for a free slot; retry in a moment",
                queued - 1
            )));
        }
        let permit = tokio::time::timeout(self.max_wait, self.slots.clone().acquire_owned())
            .await
            .map_err(|_| {
                busy(format!(
                    "the server is busy: no computation slot freed up within {:.0} s; retry in a moment",
                    self.max_wait.as_secs_f64()
                ))
            })?
            .map_err(|_| busy("the server is shutting down".into()))?;
        drop(waiting);
        let deadline = Instant::now() + self.budget;
        let handle = tokio::task::spawn_blocking(move || {
            let out = job(deadline);
            drop(permit);
            out
        });
        // The job stops itself at its deadline; the grace covers the last check.
        match tokio::time::timeout(self.budget + Duration::from_secs(2), handle).await {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(_)) => Err(ApiError::new(
                StatusCode::INTERNAL_SERVER_ERROR,
                "Computation failed",
                "the computation failed unexpectedly (a defect of granulab; please report the request)",
            )),
            Err(_) => Err(over_budget(self.budget)),
        }
    }
}

/// 503 for a job that ran out of its own budget (the machine may be loaded).
pub fn over_budget(budget: Duration) -> ApiError {
    if crate::numerics::budget::cancelled() {
        return ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "Shutting down",
            "the server is shutting down; the computation was cancelled",
        );
    }
    let mut e = ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        "Computation budget exceeded",
        format!(
            "the computation did not finish within its budget of {:.0} s of wall time; the server may be loaded: retry, or ask for less work (fewer steps, points or repeats)",
            budget.as_secs_f64()
        ),
    );
    e.retry_after = Some(2);
    e
}

fn busy(detail: String) -> ApiError {
    let mut e = ApiError::new(StatusCode::SERVICE_UNAVAILABLE, "Busy", detail);
    e.retry_after = Some(1);
    e
}
