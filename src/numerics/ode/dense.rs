//! Dense output of a step: y(t0 + θh) for θ ∈ [0, 1].

use super::Vector;
use crate::math::Real;

/// Continuous extension of one step.
#[derive(Clone, Debug, PartialEq)]
pub enum Dense<const D: usize> {
    /// Cubic Hermite interpolation from the values and derivatives at both ends
    /// (fixed-step methods and implicit midpoint; third order).
    Hermite {
        /// y at θ = 0.
        y0: Vector<D>,
        /// h·y' at θ = 0.
        hd0: Vector<D>,
        /// y at θ = 1.
        y1: Vector<D>,
        /// h·y' at θ = 1.
        hd1: Vector<D>,
    },
    /// Shampine's fourth-order continuous extension of Dormand–Prince 5(4).
    Dopri5([Vector<D>; 5]),
    /// Hairer's seventh-order continuous extension of DOP853.
    Dop853([Vector<D>; 8]),
}

impl<const D: usize> Dense<D> {
    /// Value at θ ∈ [0, 1].
    #[inline]
    pub fn eval(&self, theta: Real) -> Vector<D> {
        let s = theta;
        let s1 = 1.0 - theta;
        match self {
            Dense::Hermite { y0, hd0, y1, hd1 } => {
                let h00 = (1.0 + 2.0 * s) * s1 * s1;
                let h10 = s * s1 * s1;
                let h01 = s * s * (3.0 - 2.0 * s);
                let h11 = -s * s * s1;
                y0 * h00 + hd0 * h10 + y1 * h01 + hd1 * h11
            }
            Dense::Dopri5(r) => r[0] + (r[1] + (r[2] + (r[3] + r[4] * s1) * s) * s1) * s,
            Dense::Dop853(r) => {
                let conpar = r[4] + (r[5] + (r[6] + r[7] * s) * s1) * s;
                r[0] + (r[1] + (r[2] + (r[3] + conpar * s1) * s) * s1) * s
            }
        }
    }
}
