//! Hertz elastic contact (Eqs. 6–8, 10–12).

use super::error::{LawError, positive};
use super::{History, Kinematics, NormalLaw, advance_maximum};
use crate::math::{Real, pow3_2, pow5_2};

/// Hertz's law for a point contact: F = (2/3)E*√R* s^{3/2} with the paper's E* (Eq. 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hertz {
    /// The paper's effective modulus E* (with the factor 2 of Eq. 4), Pa.
    pub e_star: Real,
    /// Effective radius R*, m.
    pub radius: Real,
    /// (2/3)E*√R*, N/m^{3/2}.
    coefficient: Real,
}

impl Hertz {
    /// A Hertz contact from the paper's E* (Pa) and R* (m).
    pub fn new(e_star: Real, radius: Real) -> Result<Self, LawError> {
        let e_star = positive("youngs_modulus_pa", e_star)?;
        let radius = positive("radius_m", radius)?;
        Ok(Hertz {
            e_star,
            radius,
            coefficient: 2.0 / 3.0 * e_star * radius.sqrt(),
        })
    }

    /// Eq. (6): elastic force, N, at overlap `s` (m).
    #[inline]
    pub fn force_at(&self, s: Real) -> Real {
        self.coefficient * pow3_2(s)
    }

    /// Eq. (8): contact stiffness k = E*√(R* s), N/m.
    #[inline]
    pub fn stiffness_at(&self, s: Real) -> Real {
        self.e_star * (self.radius * s.max(0.0)).sqrt()
    }

    /// Eq. (12): elastic work W = (4/15)E*√R* s^{5/2} = (2/5)F s, J.
    pub fn work_to(&self, s: Real) -> Real {
        4.0 / 15.0 * self.e_star * self.radius.sqrt() * pow5_2(s)
    }

    /// Inverse of Eq. (6): overlap at which the force is `f` (N), m.
    pub fn overlap_at_force(&self, f: Real) -> Real {
        (1.5 * f.max(0.0) / (self.e_star * self.radius.sqrt())).powf(2.0 / 3.0)
    }

    /// Eq. (3): contact radius r = (3R*F/(2E*))^{1/3} = √(R* s), m.
    pub fn contact_radius(&self, s: Real) -> Real {
        (self.radius * s.max(0.0)).sqrt()
    }
}

impl NormalLaw for Hertz {
    #[inline]
    fn raw_force(&self, k: &Kinematics, _h: &History) -> Real {
        self.force_at(k.overlap)
    }
    fn stiffness(&self, k: &Kinematics, _h: &History) -> Real {
        self.stiffness_at(k.overlap)
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        advance_maximum(k.overlap, k.rate, self.force_at(k.overlap), h);
    }
    fn separation_gap(&self, k: &Kinematics, _h: &History) -> Real {
        k.overlap
    }
    fn permanent_overlap(&self, _h: &History) -> Real {
        0.0
    }
    fn closed_loading_work(&self, s: Real) -> Option<Real> {
        Some(self.work_to(s))
    }
    fn closed_released_work(&self, h: &History) -> Option<Real> {
        Some(self.work_to(h.max_overlap))
    }
}
