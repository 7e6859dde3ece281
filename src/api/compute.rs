//! Every computation runs off the async workers, a few at a time, each under its own
//! wall-time budget, so that no request stalls the others and none runs without bound.
//!
//! The answers when it cannot be done:
//! * **busy** (503 `Busy` with `Retry-After`), decided at once: when every slot is taken
//!   and the expected wait — the jobs ahead at the pool's measured drain rate (its slots
//!   divided by the mean run time of the recent computations) — exceeds
//!   [`ComputePool::max_queue_time`], or [`ComputePool::max_waiting`] jobs already wait.
//!   `Retry-After` is that expected wait, rounded up, at least 1 s. A job admitted to the
//!   queue that still has not started after [`ComputePool::max_wait`] gets the same answer.
//!   Time spent waiting never counts against a job's budget.
//! * **too large** (422, before computing): each route estimates all of its work and
//!   refuses a request that exceeds the limit of one request (see the routes' `prepare`).
//! * **over budget** (503, [`over_budget`]): a job whose estimate was within the limit
//!   but that did not finish within its wall time: the server's limit (a loaded machine).
//! * **shutting down** (503 `Shutting down` with `Retry-After`, [`shutting_down`]): the
//!   process-wide cancellation flag was set (SIGTERM/SIGINT); whatever the job computed
//!   is discarded, never answered as a result.
//!
//! A running job receives its deadline and stops by itself when it passes (the core's
//! loops check it, and the cancellation flag).

use super::error::ApiError;
use axum::http::StatusCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};
use tokio::sync::Semaphore;

/// Mean run time assumed before the first computation finishes, s.
const FIRST_GUESS_S: f64 = 0.25;
/// Weight of the newest run time in the mean.
const WEIGHT: f64 = 0.2;

/// The pool of computation slots and the budget of each job.
#[derive(Clone, Debug)]
pub struct ComputePool {
    slots: Arc<Semaphore>,
    size: usize,
    waiting: Arc<AtomicUsize>,
    mean_run_s: Arc<Mutex<Option<f64>>>,
    /// Largest number of jobs waiting for a slot; more are answered busy at once.
    pub max_waiting: usize,
    /// Longest expected wait for a slot at which a job is still queued.
    pub max_queue_time: Duration,
    /// Longest actual wait of a queued job before a busy answer.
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
    /// `slots` concurrent jobs, each with `budget`; queued while the expected wait is at
    /// most 1 s (at most 64 jobs), each queued job at most 2 s.
    pub fn new(slots: usize, budget: Duration) -> Self {
        ComputePool {
            slots: Arc::new(Semaphore::new(slots.max(1))),
            size: slots.max(1),
            waiting: Arc::new(AtomicUsize::new(0)),
            mean_run_s: Arc::new(Mutex::new(None)),
            max_waiting: 64,
            max_queue_time: Duration::from_secs(1),
            max_wait: Duration::from_secs(2),
            budget,
        }
    }

    /// Mean run time of the recent jobs, s (a first guess before any finished).
    pub fn mean_run_time_s(&self) -> f64 {
        self.mean_run_s
            .lock()
            .map_or(FIRST_GUESS_S, |m| m.unwrap_or(FIRST_GUESS_S))
    }

    /// Expected wait, s, of a job with `ahead` jobs queued before it and every slot busy.
    pub fn expected_wait_s(&self, ahead: usize) -> f64 {
        (ahead + 1) as f64 * self.mean_run_time_s() / self.size as f64
    }

    fn record(mean: &Mutex<Option<f64>>, run: Duration) {
        if let Ok(mut m) = mean.lock() {
            let t = run.as_secs_f64();
            *m = Some(m.map_or(t, |old| old + WEIGHT * (t - old)));
        }
    }

    /// The busy answer for a job with `ahead` jobs before it.
    fn busy(&self, ahead: usize) -> ApiError {
        let mean = self.mean_run_time_s();
        let wait = self.expected_wait_s(ahead);
        let mut e = ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "Busy",
            format!(
                "the server is busy: all {} computation slots are taken and {ahead} computations wait; at the measured pace (recent computations took {mean:.2} s each, {:.1} finish per second) this one would start in about {wait:.1} s, later than the {:.1} s the server queues for: retry after {} s",
                self.size,
                self.size as f64 / mean,
                self.max_queue_time.as_secs_f64(),
                retry_after(wait)
            ),
        );
        e.retry_after = Some(retry_after(wait));
        e
    }

    /// Run `job` on the blocking pool with its deadline. Busy (503 with `Retry-After`)
    /// when it cannot start soon (see the module), shutting down (503) when the process
    /// is stopping.
    pub async fn run<T: Send + 'static>(&self, job: impl FnOnce(Instant) -> T + Send + 'static) -> Result<T, ApiError> {
        if crate::numerics::budget::cancelled() {
            return Err(shutting_down());
        }
        let ahead = self.waiting.fetch_add(1, Ordering::Relaxed);
        let waiting = Waiting(self.waiting.clone());
        if self.slots.available_permits() == 0
            && (ahead >= self.max_waiting || self.expected_wait_s(ahead) > self.max_queue_time.as_secs_f64())
        {
            return Err(self.busy(ahead));
        }
        let permit = match tokio::time::timeout(self.max_wait, self.slots.clone().acquire_owned()).await {
            Ok(Ok(p)) => p,
            Ok(Err(_)) => return Err(shutting_down()),
            Err(_) => return Err(self.busy(self.waiting.load(Ordering::Relaxed).saturating_sub(1))),
        };
        drop(waiting);
        if crate::numerics::budget::cancelled() {
            return Err(shutting_down());
        }
        let start = Instant::now();
        let deadline = start + self.budget;
        let mean = self.mean_run_s.clone();
        let handle = tokio::task::spawn_blocking(move || {
            let out = job(deadline);
            Self::record(&mean, start.elapsed());
            drop(permit);
            out
        });
        // The job stops itself at its deadline; the grace covers the last check.
        let out = match tokio::time::timeout(self.budget + Duration::from_secs(2), handle).await {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(_)) => Err(ApiError::new(
                StatusCode::INTERNAL_SERVER_ERROR,
                "Computation failed",
                "the computation failed unexpectedly (a defect of granulab; please report the request)",
            )),
            Err(_) => Err(over_budget(self.budget)),
        };
        // a job cut short by a shutdown has no result to give, whatever it returned
        if crate::numerics::budget::cancelled() {
            return Err(shutting_down());
        }
        out
    }
}

/// Seconds for `Retry-After` from an expected wait: rounded up, at least 1.
fn retry_after(wait_s: f64) -> u64 {
    (wait_s.ceil() as u64).max(1)
}

/// 503 `Shutting down` with `Retry-After: 5`: the computation was cancelled by SIGTERM
/// or SIGINT and its partial work discarded.
pub fn shutting_down() -> ApiError {
    let mut e = ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        "Shutting down",
        "the server is shutting down; the computation was cancelled and nothing of it is answered: send the request again when the server is back",
    );
    e.retry_after = Some(5);
    e
}

/// 503 for a job whose work was within the limit of one request but that did not finish
/// within its wall-time budget: the server's limit (the machine is loaded), not the
/// request's. A shutdown gives [`shutting_down`] instead.
pub fn over_budget(budget: Duration) -> ApiError {
    if crate::numerics::budget::cancelled() {
        return shutting_down();
    }
    let mut e = ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        "Computation budget exceeded",
        format!(
            "the computation did not finish within its budget of {:.0} s of wall time although its estimated work is within the limit of one request: the server is loaded (its limit, not the request's); retry, or ask for less work (fewer steps, points or repeats)",
            budget.as_secs_f64()
        ),
    );
    e.retry_after = Some(2);
    e
}
