//! Heavy work runs off the async workers, a few jobs at a time, under a time budget, so
//! that one request never stalls the others.

use super::error::ApiError;
use axum::http::StatusCode;
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Semaphore;

/// The pool of computation slots and the budget of each job.
#[derive(Clone, Debug)]
pub struct ComputePool {
    slots: Arc<Semaphore>,
    /// Wall-time budget of one job.
    pub budget: Duration,
}

impl ComputePool {
    /// `slots` concurrent jobs, each with `budget`.
    pub fn new(slots: usize, budget: Duration) -> Self {
        ComputePool {
            slots: Arc::new(Semaphore::new(slots.max(1))),
            budget,
        }
    }

    /// Run `job` on the blocking pool; 503 when the budget runs out.
    pub async fn run<T: Send + 'static>(&self, job: impl FnOnce() -> T + Send + 'static) -> Result<T, ApiError> {
        let permit = tokio::time::timeout(self.budget, self.slots.clone().acquire_owned())
            .await
            .map_err(|_| busy(self.budget))?
            .map_err(|_| busy(self.budget))?;
        let handle = tokio::task::spawn_blocking(move || {
            let out = job();
            drop(permit);
            out
        });
        match tokio::time::timeout(self.budget, handle).await {
            Ok(Ok(v)) => Ok(v),
            Ok(Err(_)) => Err(ApiError::new(
                StatusCode::INTERNAL_SERVER_ERROR,
                "Computation failed",
                "the computation panicked",
            )),
            Err(_) => Err(busy(self.budget)),
        }
    }
}

fn busy(budget: Duration) -> ApiError {
    ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        "Time budget exceeded",
        format!(
            "the computation did not finish within {:.1} s; ask for fewer steps or points",
            budget.as_secs_f64()
        ),
    )
}
