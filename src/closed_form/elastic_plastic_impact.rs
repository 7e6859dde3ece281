//! Impact of an elastic-plastic granule: yield velocity (Eq. 63), maximum force
//! (Eq. 64 and its truncation-geometry counterpart) and Eq. (66) in its single-contact
//! form (docs/PHYSICS.md row 66) beside the printed one.

use crate::contact::yield_point::{YieldPoint, area_coefficient};
use crate::math::{PI, Real};

/// Eq. (63): yield velocity v_F = (πp_F/E*)²√(2p_F/(5ρ)), m/s (paper E*).
pub fn yield_velocity(yield_pressure: Real, e_star: Real, density: Real) -> Real {
    (PI * yield_pressure / e_star).powi(2) * (2.0 * yield_pressure / (5.0 * density)).sqrt()
}

/// Eq. (64): maximum force for v ≥ v_F, F_max = F_F √((6/5)(v/v_F)² − 1/5), N; the Hertz
/// value (Eq. 16) below v_F. Derived for F = F_F + πR p_F (s − s_F) (docs/PHYSICS.md §1).
pub fn max_force(y: &YieldPoint, density: Real, velocity: Real) -> Real {
    max_force_beyond_yield(y, density, velocity, 1.2, 0.2)
}

/// F_F √(a (v/v_F)² − b) beyond the yield velocity, Hertz (Eq. 16) below it, N.
fn max_force_beyond_yield(y: &YieldPoint, density: Real, velocity: Real, a: Real, b: Real) -> Real {
    let vf = y.yield_velocity(density);
    let ff = y.yield_force();
    if velocity <= vf {
        ff * (velocity / vf).powf(1.2)
    } else {
        ff * (a * (velocity / vf).powi(2) - b).sqrt()
    }
}

/// The truncation-geometry counterpart of Eq. (64), derived here from the same energy
/// balance with F = F_F + 2πR p_F (s − s_F) (Eqs. 33, 41; docs/PHYSICS.md §0.7):
/// ½m v² = (2/5)F_F s_F + (F² − F_F²)/(2k_p) with k_p = 2πR p_F = 3F_F/s_F gives
/// F_max = F_F √((12/5)(v/v_F)² − 7/5), N, for v ≥ v_F; Hertz (Eq. 16) below.
pub fn max_force_truncation(y: &YieldPoint, density: Real, velocity: Real) -> Real {
    max_force_beyond_yield(y, density, velocity, 2.4, 1.4)
}

/// Eq. (66) for the single contact of an impact (docs/PHYSICS.md §1, row 66): the energy
/// balance ½m1v1²(1−e²) = ∫πR1p_F s ds with m1 = (4/3)πR1³ρ1 gives
/// s_max = R1 v1 √(4ρ1(1−e²)/(3p_F)), m.
pub fn max_overlap_from_restitution(
    radius: Real,
    velocity: Real,
    density: Real,
    restitution: Real,
    yield_pressure: Real,
) -> Real {
    radius * velocity * (4.0 * density * (1.0 - restitution * restitution) / (3.0 * yield_pressure)).sqrt()
}

/// Eq. (66) as printed (with (1−e)v1 read as (1−e²)v1²): s_max = R1 v1 √(8ρ1(1−e²)/(3p_F)),
/// the total-displacement (compression) form, m. Kept for the reproduction report.
pub fn max_overlap_from_restitution_printed(
    radius: Real,
    velocity: Real,
    density: Real,
    restitution: Real,
    yield_pressure: Real,
) -> Real {
    std::f64::consts::SQRT_2 * max_overlap_from_restitution(radius, velocity, density, restitution, yield_pressure)
}

/// Eq. (66) corrected: maximum force F = πR p_F κ_A(s_max) s_max, N.
pub fn max_force_from_restitution(y: &YieldPoint, velocity: Real, density: Real, restitution: Real) -> Real {
    let s = max_overlap_from_restitution(y.radius, velocity, density, restitution, y.yield_pressure);
    PI * y.radius * y.yield_pressure * area_coefficient(y.yield_overlap(), s) * s
}
