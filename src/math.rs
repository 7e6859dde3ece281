//! Scalar aliases and small helpers shared by the physics core (SI units throughout).

/// Every physical quantity in granulab is an `f64` in SI units.
pub type Real = f64;

/// π, re-exported for the formulas.
pub const PI: Real = std::f64::consts::PI;

/// Standard gravity used by the rigs, m/s² (PHYSICS.md §0.10: the paper gives none).
pub const GRAVITY: Real = 9.81;

/// `x^(3/2)` for `x >= 0`, 0 for negative `x`.
#[inline]
pub fn pow3_2(x: Real) -> Real {
    if x > 0.0 { x * x.sqrt() } else { 0.0 }
}

/// `x^(5/2)` for `x >= 0`, 0 for negative `x`.
#[inline]
pub fn pow5_2(x: Real) -> Real {
    if x > 0.0 { x * x * x.sqrt() } else { 0.0 }
}

/// Relative difference `|a - b| / max(|b|, tiny)`.
#[inline]
pub fn rel_diff(a: Real, b: Real) -> Real {
    (a - b).abs() / b.abs().max(1e-300)
}
