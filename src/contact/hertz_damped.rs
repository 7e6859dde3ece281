//! Hertz with nonlinear viscous damping (Brilliantov et al. 1996; Schwager & Pöschel
//! 1998): F = (2/3)E*√R (s^{3/2} + (3/2)A √s ṡ), paper E* (docs/PHYSICS.md §4).

use super::error::{LawError, non_negative, positive};
use super::{ContactEnd, History, Kinematics, NormalLaw, advance_maximum};
use crate::math::{Real, pow3_2};

/// Viscoelastic Hertz point contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzDamped {
    /// The paper's effective modulus E*, Pa.
    pub e_star: Real,
    /// Effective radius R*, m.
    pub radius: Real,
    /// Dissipative constant A, s.
    pub dissipation_time: Real,
    /// Where the contact ends.
    pub end: ContactEnd,
}

impl HertzDamped {
    /// From E* (Pa), R* (m), A (s) and the contact end.
    pub fn new(e_star: Real, radius: Real, dissipation_time: Real, end: ContactEnd) -> Result<Self, LawError> {
        Ok(HertzDamped {
            e_star: positive("youngs_modulus_pa", e_star)?,
            radius: positive("radius_m", radius)?,
            dissipation_time: non_negative("dissipation_time_s", dissipation_time)?,
            end,
        })
    }

    /// Elastic coefficient (2/3)E*√R, N/m^{3/2}.
    pub fn coefficient(&self) -> Real {
        2.0 / 3.0 * self.e_star * self.radius.sqrt()
    }
}

impl NormalLaw for HertzDamped {
    fn raw_force(&self, k: &Kinematics, _h: &History) -> Real {
        let s = k.overlap.max(0.0);
        self.coefficient() * (pow3_2(s) + 1.5 * self.dissipation_time * s.sqrt() * k.rate)
    }
    fn stiffness(&self, k: &Kinematics, _h: &History) -> Real {
        let s = k.overlap.max(1e-300);
        self.coefficient() * (1.5 * s.sqrt() + 0.75 * self.dissipation_time * k.rate / s.sqrt())
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        advance_maximum(k.overlap, k.rate, self.force(k, h), h);
    }
    fn damping(&self, k: &Kinematics, _h: &History) -> Real {
        self.coefficient() * 1.5 * self.dissipation_time * k.overlap.max(0.0).sqrt()
    }
    fn is_rate_dependent(&self) -> bool {
        true
    }
    fn contact_end(&self) -> ContactEnd {
        self.end
    }
    fn separation_gap(&self, k: &Kinematics, _h: &History) -> Real {
        match self.end {
            ContactEnd::ZeroOverlap => k.overlap,
            ContactEnd::ZeroForce => k.overlap + 1.5 * self.dissipation_time * k.rate,
        }
    }
    fn permanent_overlap(&self, _h: &History) -> Real {
        0.0
    }
}
