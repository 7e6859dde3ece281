//! One step of an integration method: its end state, error estimate and the stage data its
//! dense output is built from (the builders live with the methods, in `method.rs`).

use super::Vector;
use crate::math::Real;

/// Stage data kept for a lazily built dense output.
#[derive(Clone, Debug)]
pub(super) enum Stages<const D: usize> {
    /// Cubic Hermite from the end values and derivatives.
    Hermite,
    /// The seven stages of DOPRI5 (the last is f(t+h, y1)).
    Dopri5([Vector<D>; 7]),
    /// Stages 1–12 of DOP853 and f(t+h, y1).
    Dop853([Vector<D>; 13]),
}

/// One step of a method.
#[derive(Clone, Debug)]
pub struct Step<const D: usize> {
    /// Start time.
    pub t0: Real,
    /// Step size.
    pub h: Real,
    /// Start state.
    pub y0: Vector<D>,
    /// f at the start.
    pub f0: Vector<D>,
    /// End state.
    pub y1: Vector<D>,
    /// f at the end (reused as the next step's f0).
    pub f1: Vector<D>,
    /// Scaled error estimate (adaptive methods; 0 otherwise). Accept when ≤ 1.
    pub error: Real,
    pub(super) stages: Stages<D>,
}

impl<const D: usize> Step<D> {
    /// A step without error estimate, with the cubic Hermite dense output.
    pub(super) fn hermite(t0: Real, h: Real, y0: Vector<D>, f0: Vector<D>, y1: Vector<D>, f1: Vector<D>) -> Self {
        Step {
            t0,
            h,
            y0,
            f0,
            y1,
            f1,
            error: 0.0,
            stages: Stages::Hermite,
        }
    }
}
