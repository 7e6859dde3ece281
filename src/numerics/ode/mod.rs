//! Integrators of the impact engine, hand-written behind one small interface: a step of
//! a method from `(t, y, f(t, y))` with step `h`, an error estimate for the embedded
//! pairs, and a dense output for event location and curve sampling.
//!
//! Methods: explicit Euler (kept to show failure), symplectic Euler and velocity Verlet
//! (the DEM schemes, for second-order systems), classical RK4, Dormand–Prince 5(4) and
//! 8(5,3) with dense output, and the implicit midpoint rule.

use crate::math::Real;
mod dense;
mod dop853;
mod dopri5;
mod driver;
mod explicit;
mod implicit_midpoint;
mod method;
mod stability;
mod step;
mod stepper;

pub use dense::Dense;
pub use driver::{DriverOutcome, DriverResult, integrate, step_factor};
pub use method::{Method, step};
pub use stability::imaginary_axis_bound;
pub use step::Step;
pub use stepper::{EventSystem, Limit, StepOutcome, Stepper, StepperConfig};

use nalgebra::SVector;

/// State vector of dimension `D`.
pub type Vector<const D: usize> = SVector<Real, D>;

/// A first-order system y' = f(t, y).
pub trait OdeSystem<const D: usize> {
    /// Right-hand side f(t, y).
    fn rhs(&self, t: Real, y: &Vector<D>) -> Vector<D>;
    /// Pairs (position index, velocity index) with `y[pos]' = y[vel]`, used by the
    /// second-order DEM schemes (Verlet, symplectic Euler). Other components are
    /// advanced by an explicit Euler step with the force evaluation, as DEM codes do.
    fn second_order_pairs(&self) -> &[(usize, usize)] {
        &[]
    }
    /// Velocity components without a tracked position (e.g. tangential velocity, spin):
    /// the DEM schemes give them the same half-step kicks as paired velocities.
    fn free_velocities(&self) -> &[usize] {
        &[]
    }
}

/// Counters of one integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps (adaptive methods).
    pub rejected_steps: u64,
    /// Right-hand-side evaluations (including dense output and Jacobians).
    pub rhs_evaluations: u64,
}

/// Weighted RMS norm of `e` with scales `atol + rtol·max(|y0|, |y1|)`.
pub fn error_norm<const D: usize>(e: &Vector<D>, y0: &Vector<D>, y1: &Vector<D>, rtol: Real, atol: &Vector<D>) -> Real {
    let mut sum = 0.0;
    for i in 0..D {
        let sc = atol[i] + rtol * y0[i].abs().max(y1[i].abs());
        let r = e[i] / sc;
        sum += r * r;
    }
    (sum / D as Real).sqrt()
}
