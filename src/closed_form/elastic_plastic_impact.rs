//! Impact of an elastic-plastic granule: yield velocity (Eq. 63), maximum force
//! (Eq. 64) and the corrected Eq. (66).

use crate::contact::yield_point::{YieldPoint, area_coefficient};
use crate::math::{PI, Real};

/// Eq. (63): yield velocity v_F = (πp_F/E*)²√(2p_F/(5ρ)), m/s (paper E*).
pub fn yield_velocity(yield_pressure: Real, e_star: Real, density: Real) -> Real {
    (PI * yield_pressure / e_star).powi(2) * (2.0 * yield_pressure / (5.0 * density)).sqrt()
}

/// Eq. (64): maximum force for v ≥ v_F, F_max = F_F √((6/5)(v/v_F)² − 1/5), N; the Hertz
/// value (Eq. 16) below v_F. Derived for F = F_F + πR p_F (s − s_F) (PHYSICS.md §1).
pub fn max_force(y: &YieldPoint, density: Real, velocity: Real) -> Real {
    let vf = y.yield_velocity(density);
    let ff = y.yield_force();
    if velocity <= vf {
        ff * (velocity / vf).powf(1.2)
    } else {
        ff * (1.2 * (velocity / vf).powi(2) - 0.2).sqrt()
    }
}

/// Eq. (66) corrected (PHYSICS.md §1): maximum overlap from the measured restitution,
/// s_max = R v √(8ρ(1−e²)/(3p_F)), m.
pub fn max_overlap_from_restitution(
    radius: Real,
    velocity: Real,
    density: Real,
    restitution: Real,
    yield_pressure: Real,
) -> Real {
    radius * velocity * (8.0 * density * (1.0 - restitution * restitution) / (3.0 * yield_pressure)).sqrt()
}

/// Eq. (66) corrected: maximum force F = πR p_F κ_A(s_max) s_max, N.
pub fn max_force_from_restitution(y: &YieldPoint, velocity: Real, density: Real, restitution: Real) -> Real {
    let s = max_overlap_from_restitution(y.radius, velocity, density, restitution, y.yield_pressure);
    PI * y.radius * y.yield_pressure * area_coefficient(y.yield_overlap(), s) * s
}
