//! Hertz impact (Eqs. 13–17, 20, 62), paper E* (factor 2) throughout.

use crate::math::Real;

/// Exact contact-time constant in the paper's E* convention, 2·(2/5)B(2/5,1/2)(15/8)^{2/5}.
/// Eq. (17) prints the rounded 3.78 (0.124 % low).
pub const CONTACT_TIME_CONSTANT: Real = 3.784_699_280_286_786;
/// The same constant in the usual-modulus convention (F = (4/3)E√R s^{3/2}).
pub const CONTACT_TIME_CONSTANT_USUAL: Real = 2.868_265_699_195_331;
/// Eq. (17) as printed.
pub const CONTACT_TIME_CONSTANT_PAPER_ROUNDED: Real = 3.78;
/// Exact constant of Eq. (62), (3.784699/2)·4^{−1/5}; the paper prints 1.43.
pub const CRITICAL_TIME_CONSTANT: Real = 1.434_132_849_597_665_7;

/// Hertz impact of effective mass `m` (kg) at normal velocity `v` (m/s) with the paper's
/// E* (Pa) and R* (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzImpact {
    /// m*, kg.
    pub mass: Real,
    /// Impact velocity, m/s.
    pub velocity: Real,
    /// Paper E*, Pa.
    pub e_star: Real,
    /// R*, m.
    pub radius: Real,
}

impl HertzImpact {
    /// Eq. (15): maximum overlap s_max = (15 m v²/(8E*√R))^{2/5}, m.
    pub fn max_overlap(&self) -> Real {
        (15.0 * self.mass * self.velocity.powi(2) / (8.0 * self.e_star * self.radius.sqrt())).powf(0.4)
    }
    /// Eq. (16): maximum force F_max = (2/3)E*√R s_max^{3/2}, N.
    pub fn max_force(&self) -> Real {
        2.0 / 3.0 * self.e_star * self.radius.sqrt() * self.max_overlap().powf(1.5)
    }
    /// Eq. (17) with the exact constant: t_el = 3.784699 (m²/(v R E*²))^{1/5}, s.
    pub fn contact_time(&self) -> Real {
        CONTACT_TIME_CONSTANT * self.time_scale()
    }
    /// Eq. (17) with the paper's rounded 3.78, s.
    pub fn contact_time_paper_rounded(&self) -> Real {
        CONTACT_TIME_CONSTANT_PAPER_ROUNDED * self.time_scale()
    }
    fn time_scale(&self) -> Real {
        (self.mass.powi(2) / (self.velocity * self.radius * self.e_star.powi(2))).powf(0.2)
    }
}

/// Eqs. (18–19): bar-wave transit time through the granule t_w = d√(ρ/E), s.
pub fn wave_transit_time(diameter: Real, density: Real, youngs_modulus: Real) -> Real {
    diameter * (density / youngs_modulus).sqrt()
}

/// Eq. (20): critical time ratio t_el/t_w = t_el √(E/(4R²ρ)), dimensionless. Above 1
/// the contact lasts longer than a wave transit (quasi-static Hertz is valid).
pub fn critical_time_ratio(contact_time: Real, radius: Real, density: Real, youngs_modulus: Real) -> Real {
    contact_time * (youngs_modulus / (4.0 * radius * radius * density)).sqrt()
}

/// Eq. (62) in closed form for a granule (E, ν, ρ, R, m) on a rigid wall at `v`:
/// 1.43413 [m² E^{1/2}(1−ν²)²/(v R⁶ ρ^{5/2})]^{1/5}, dimensionless.
pub fn critical_time_ratio_closed_form(
    mass: Real,
    youngs_modulus: Real,
    poisson: Real,
    velocity: Real,
    radius: Real,
    density: Real,
) -> Real {
    let nu2 = 1.0 - poisson * poisson;
    CRITICAL_TIME_CONSTANT
        * (mass * mass * youngs_modulus.sqrt() * nu2 * nu2 / (velocity * radius.powi(6) * density.powf(2.5))).powf(0.2)
}
