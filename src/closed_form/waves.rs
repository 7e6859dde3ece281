//! Elastic waves in the target (Eqs. 51–52, PHYSICS.md §2.6).

use crate::math::Real;

/// Eq. (52): longitudinal wave speed v_l = √(E(1−ν)/(ρ(1+ν)(1−2ν))), m/s.
pub fn longitudinal_speed(youngs_modulus: Real, poisson: Real, density: Real) -> Real {
    (youngs_modulus * (1.0 - poisson) / (density * (1.0 + poisson) * (1.0 - 2.0 * poisson))).sqrt()
}

/// Eq. (52): transversal wave speed v_t = √(E/(2ρ(1+ν))), m/s.
pub fn transversal_speed(youngs_modulus: Real, poisson: Real, density: Real) -> Real {
    (youngs_modulus / (2.0 * density * (1.0 + poisson))).sqrt()
}

/// Eq. (51): minimum plate thickness δ > v_l t/2 (a round trip of the longitudinal wave
/// lasts longer than the contact), m.
pub fn minimum_thickness(longitudinal_speed: Real, contact_time: Real) -> Real {
    0.5 * longitudinal_speed * contact_time
}

/// Minimum lateral size for an impact at the plate centre, B ≥ v_t t (PHYSICS.md §1,
/// Eq. 51 [AMBIG]; the paper prints the half as strict v_t t/2), m.
pub fn minimum_lateral_size(transversal_speed: Real, contact_time: Real) -> Real {
    transversal_speed * contact_time
}

/// Eq. (51) lateral size as printed, B ≥ v_t t/2, m.
pub fn minimum_lateral_size_as_printed(transversal_speed: Real, contact_time: Real) -> Real {
    0.5 * transversal_speed * contact_time
}
