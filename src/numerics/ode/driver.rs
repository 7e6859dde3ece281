//! A plain adaptive driver: integrate y' = f(t, y) from t0 to t1 with step-size control
//! (Hairer's controller, factors in [0.2, 6], safety 0.9). The impact engine has its own
//! loop for events; this one serves smooth problems and the cross-checks.

use super::{Method, OdeSystem, Stats, Vector, step};
use crate::math::Real;

/// Why an integration stopped (after argmin's termination reasons).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriverOutcome {
    /// Reached t1.
    Completed,
    /// The step limit was reached first.
    StepLimit,
    /// The step size underflowed or the state became non-finite.
    Unstable,
}

/// Result of [`integrate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriverResult<const D: usize> {
    /// Time reached.
    pub t: Real,
    /// State there.
    pub y: Vector<D>,
    /// Counters.
    pub stats: Stats,
    /// Termination reason.
    pub outcome: DriverOutcome,
}

/// Step-size factor after an error estimate `err` for a method of error order `q`
/// (err^(1/q) with q = 5 for DOPRI5 and 8 for DOP853).
pub fn step_factor(method: Method, err: Real, max_growth: Real) -> Real {
    if !err.is_finite() {
        return 0.2;
    }
    if err <= 0.0 {
        return max_growth;
    }
    let root = if method == Method::Dopri5 {
        err.powf(0.2)
    } else {
        err.sqrt().sqrt().sqrt()
    };
    (0.9 / root).clamp(0.2, max_growth)
}

/// Integrate from `(t0, y0)` to `t1` with `method` (adaptive: tolerance `rtol`/`atol`,
/// first step `h0`; fixed-step: step `h0`), at most `max_steps` steps.
#[allow(clippy::too_many_arguments)]
pub fn integrate<const D: usize, S: OdeSystem<D>>(
    method: Method,
    sys: &S,
    t0: Real,
    y0: Vector<D>,
    t1: Real,
    h0: Real,
    rtol: Real,
    atol: &Vector<D>,
    max_steps: u64,
) -> DriverResult<D> {
    let mut stats = Stats::default();
    let (mut t, mut y) = (t0, y0);
    let mut f = sys.rhs(t, &y);
    stats.rhs_evaluations += 1;
    let mut h = h0;
    while t < t1 {
        if stats.steps >= max_steps {
            return DriverResult {
                t,
                y,
                stats,
                outcome: DriverOutcome::StepLimit,
            };
        }
        let h_try = h.min(t1 - t);
        let st = step(method, sys, t, &y, &f, h_try, rtol, atol, &mut stats);
        if method.is_adaptive() {
            if st.error.is_nan() || st.error > 1.0 {
                stats.rejected_steps += 1;
                h = h_try * step_factor(method, st.error, 1.0);
                if h <= 1e-300 || h < 1e-14 * (t1 - t0).abs() {
                    return DriverResult {
                        t,
                        y,
                        stats,
                        outcome: DriverOutcome::Unstable,
                    };
                }
                continue;
            }
            h = h_try * step_factor(method, st.error, 6.0);
        }
        if !st.y1.iter().all(|x| x.is_finite()) {
            return DriverResult {
                t,
                y,
                stats,
                outcome: DriverOutcome::Unstable,
            };
        }
        stats.steps += 1;
        t += h_try;
        y = st.y1;
        f = st.f1;
    }
    DriverResult {
        t,
        y,
        stats,
        outcome: DriverOutcome::Completed,
    }
}
