//! Contact geometry and effective properties (Eqs. 4, 5, 14; docs/PHYSICS.md §0.1, §0.4, §0.8).

use super::error::{LawError, in_range};
use crate::math::{PI, Real};

/// Elastic properties of one body. `youngs_modulus = ∞` is a rigid body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticBody {
    /// Young's modulus E, Pa (`f64::INFINITY` for a rigid wall).
    pub youngs_modulus: Real,
    /// Poisson ratio ν, dimensionless, in [0, 0.5).
    pub poisson_ratio: Real,
}

impl ElasticBody {
    /// A body with E (Pa, > 0, `f64::INFINITY` for rigid) and ν in [0, 0.5).
    pub fn new(youngs_modulus: Real, poisson_ratio: Real) -> Result<Self, LawError> {
        if youngs_modulus.is_nan() || youngs_modulus <= 0.0 {
            return Err(LawError {
                parameter: "youngs_modulus_pa",
                value: youngs_modulus,
                allowed: "a number > 0".into(),
            });
        }
        Ok(ElasticBody {
            youngs_modulus,
            poisson_ratio: in_range("poisson_ratio", poisson_ratio, 0.0, 0.5)?,
        })
    }

    /// A rigid wall (no compliance).
    pub const RIGID: ElasticBody = ElasticBody {
        youngs_modulus: Real::INFINITY,
        poisson_ratio: 0.0,
    };

    /// Compliance term (1 − ν²)/E, 1/Pa (0 for a rigid body).
    pub fn compliance(&self) -> Real {
        if self.youngs_modulus.is_infinite() {
            0.0
        } else {
            (1.0 - self.poisson_ratio * self.poisson_ratio) / self.youngs_modulus
        }
    }
}

/// Eq. (4): the paper's effective modulus **with its factor 2**,
/// E* = 2·[(1−ν1²)/E1 + (1−ν2²)/E2]⁻¹, Pa. Used by every body equation of the paper
/// (Hertz reads F = (2/3)E*√R* s^{3/2} with it).
///
/// ```
/// use granulab::contact::geometry::{ElasticBody, effective_modulus_paper};
/// let g = ElasticBody { youngs_modulus: 14.5e9, poisson_ratio: 0.25 };
/// let steel = ElasticBody { youngs_modulus: 210e9, poisson_ratio: 0.25 };
/// assert!((effective_modulus_paper(g, ElasticBody::RIGID) - 3.0933e10).abs() < 1e6);
/// assert!((effective_modulus_paper(g, steel) - 2.8935e10).abs() < 1e6);
/// ```
pub fn effective_modulus_paper(a: ElasticBody, b: ElasticBody) -> Real {
    2.0 * effective_modulus_usual(a, b)
}

/// The usual Hertz effective modulus E_usual = [(1−ν1²)/E1 + (1−ν2²)/E2]⁻¹, Pa, with
/// F = (4/3)E_usual√R s^{3/2} (Table 1's Thornton row). Equals half of Eq. (4).
pub fn effective_modulus_usual(a: ElasticBody, b: ElasticBody) -> Real {
    1.0 / (a.compliance() + b.compliance())
}

/// Eq. (5): effective radius R* = (1/R1 + 1/R2)⁻¹, m. A wall has R2 = ∞.
pub fn effective_radius(r1: Real, r2: Real) -> Real {
    if r2.is_infinite() { r1 } else { r1 * r2 / (r1 + r2) }
}

/// Eq. (14): effective mass m* = m1·m2/(m1 + m2), kg. A wall has m2 = ∞.
pub fn effective_mass(m1: Real, m2: Real) -> Real {
    if m2.is_infinite() { m1 } else { m1 * m2 / (m1 + m2) }
}

/// Mass of a sphere of diameter `d` (m) and density `rho` (kg/m³): (π/6)d³ρ, kg.
pub fn sphere_mass(d: Real, rho: Real) -> Real {
    PI / 6.0 * d * d * d * rho
}
