//! The process-wide cancellation flag of long computations.
//!
//! Every loop of the core that can run long (the integrators, the sweeps, the rigs)
//! checks [`cancelled`] together with its own work and time budget, so that a shutdown
//! stops every computation within a fraction of a second. The service sets the flag on
//! SIGINT/SIGTERM.

use std::sync::atomic::{AtomicBool, Ordering};

static CANCELLED: AtomicBool = AtomicBool::new(false);

/// Whether computations should stop now.
#[inline]
pub fn cancelled() -> bool {
    CANCELLED.load(Ordering::Relaxed)
}

/// Ask every running computation to stop (used at shutdown).
pub fn cancel_all() {
    CANCELLED.store(true, Ordering::Relaxed);
}
