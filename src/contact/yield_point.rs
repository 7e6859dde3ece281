//! The yield point of the Antonyuk–Tomas elastic-plastic model (Eqs. 22–31) and the
//! routes from measured data to the micro-yield pressure p_F (docs/PHYSICS.md §2.1, §2.8).

use super::error::{LawError, positive};
use crate::math::{PI, Real};

/// Elastic constants and micro-yield pressure of a point contact: everything the
/// elastic-plastic family needs. All derived quantities are per contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YieldPoint {
    /// The paper's effective modulus E* (Eq. 4, factor 2), Pa.
    pub e_star: Real,
    /// Effective radius R*, m.
    pub radius: Real,
    /// Micro-yield (contact) pressure p_F, Pa.
    pub yield_pressure: Real,
}

impl YieldPoint {
    /// From E* (Pa), R* (m) and p_F (Pa).
    pub fn new(e_star: Real, radius: Real, yield_pressure: Real) -> Result<Self, LawError> {
        Ok(YieldPoint {
            e_star: positive("youngs_modulus_pa", e_star)?,
            radius: positive("radius_m", radius)?,
            yield_pressure: positive("yield_pressure_pa", yield_pressure)?,
        })
    }

    /// Route B (docs/PHYSICS.md §2.1): from a yield point measured in compression, F_F (N)
    /// and the *total* displacement s_F (m) of a granule of diameter `d` (m):
    /// p_F = 6F_F/(π d s_F), and the E* that makes Hertz pass through the same point
    /// (Eq. 26 inverted, E* = π p_F √(d/s_F)), so that the force is continuous at yield.
    pub fn from_compression_yield(
        yield_force: Real,
        yield_displacement_total: Real,
        diameter: Real,
    ) -> Result<Self, LawError> {
        let f = positive("yield_force_n", yield_force)?;
        let s = positive("yield_displacement_m", yield_displacement_total)?;
        let d = positive("diameter_m", diameter)?;
        let p_f = 6.0 * f / (PI * d * s);
        let e_star = PI * p_f * (d / s).sqrt();
        Self::new(e_star, 0.5 * d, p_f)
    }

    /// Route A, Eq. (26) in compression: p_F = (E*/π)√(s_F,tot/d), Pa.
    pub fn yield_pressure_route_a(e_star: Real, yield_displacement_total: Real, diameter: Real) -> Real {
        e_star / PI * (yield_displacement_total / diameter).sqrt()
    }

    /// Route C, Eq. (28) inverted: p_F = (3E*²F_F/(2π³R²))^{1/3}, Pa.
    pub fn yield_pressure_route_c(e_star: Real, yield_force: Real, radius: Real) -> Real {
        (3.0 * e_star * e_star * yield_force / (2.0 * PI.powi(3) * radius * radius)).cbrt()
    }

    /// Eq. (27): yield overlap of one contact, s_F = π²R p_F²/E*², m.
    pub fn yield_overlap(&self) -> Real {
        PI * PI * self.radius * self.yield_pressure.powi(2) / self.e_star.powi(2)
    }

    /// Eq. (28): yield force F_F = 2π³R²p_F³/(3E*²), N.
    pub fn yield_force(&self) -> Real {
        2.0 * PI.powi(3) * self.radius.powi(2) * self.yield_pressure.powi(3) / (3.0 * self.e_star.powi(2))
    }

    /// Eq. (29): contact radius at yield r_k,F = πR p_F/E*, m.
    pub fn yield_contact_radius(&self) -> Real {
        PI * self.radius * self.yield_pressure / self.e_star
    }

    /// Eq. (26): p_F = (E*/π)√(s_F/R) — the Hertz maximum pressure at s_F, Pa. Equals
    /// `yield_pressure` by construction; kept as a check of Eqs. (26)/(27).
    pub fn hertz_pressure_at_yield(&self) -> Real {
        self.e_star / PI * (self.yield_overlap() / self.radius).sqrt()
    }

    /// Eq. (23): contact area coefficient κ_A = 1 − (1/3)(s_F/s)^{1/3} for s ≥ s_F.
    pub fn area_coefficient(&self, s: Real) -> Real {
        area_coefficient(self.yield_overlap(), s)
    }

    /// Eq. (30): elastic-plastic stiffness k = πR p_F (1 − (2/9)(s_F/s)^{1/3}), N/m.
    pub fn elastic_plastic_stiffness(&self, s: Real) -> Real {
        PI * self.radius * self.yield_pressure * (1.0 - 2.0 / 9.0 * (self.yield_overlap() / s).cbrt())
    }

    /// Eq. (8) at yield: elastic stiffness E*√(R s_F), N/m.
    pub fn elastic_stiffness_at_yield(&self) -> Real {
        self.e_star * (self.radius * self.yield_overlap()).sqrt()
    }

    /// Eq. (31): ratio of the elastic-plastic to the elastic stiffness at yield (7/9).
    pub fn stiffness_ratio_at_yield(&self) -> Real {
        self.elastic_plastic_stiffness(self.yield_overlap()) / self.elastic_stiffness_at_yield()
    }

    /// Eq. (63): yield velocity of an impact on a wall for a granule of density `rho`
    /// (kg/m³), v_F = (πp_F/E*)²√(2p_F/(5ρ)), m/s.
    pub fn yield_velocity(&self, rho: Real) -> Real {
        (PI * self.yield_pressure / self.e_star).powi(2) * (2.0 * self.yield_pressure / (5.0 * rho)).sqrt()
    }
}

/// Eq. (23): κ_A = 1 − (1/3)(s_F/s)^{1/3} (cube root, docs/PHYSICS.md §1), for s ≥ s_F.
pub fn area_coefficient(yield_overlap: Real, s: Real) -> Real {
    1.0 - (yield_overlap / s).cbrt() / 3.0
}
