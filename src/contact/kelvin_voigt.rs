//! Linear spring-dashpot in parallel (Kelvin–Voigt; Schäfer et al. 1996):
//! F = k s + η ṡ, ending at zero overlap (tension allowed) or at zero force (no tension).

use super::error::{LawError, non_negative, positive};
use super::{ContactEnd, History, Kinematics, NormalLaw, advance_maximum};
use crate::math::Real;

/// Kelvin–Voigt point contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KelvinVoigt {
    /// Spring stiffness k, N/m.
    pub stiffness: Real,
    /// Damping coefficient η, N·s/m.
    pub damping: Real,
    /// Where the contact ends.
    pub end: ContactEnd,
}

impl KelvinVoigt {
    /// From k (N/m), η (N·s/m) and the contact end.
    pub fn new(stiffness: Real, damping: Real, end: ContactEnd) -> Result<Self, LawError> {
        Ok(KelvinVoigt {
            stiffness: positive("stiffness_n_per_m", stiffness)?,
            damping: non_negative("damping_n_s_per_m", damping)?,
            end,
        })
    }
}

impl NormalLaw for KelvinVoigt {
    fn raw_force(&self, k: &Kinematics, _h: &History) -> Real {
        self.stiffness * k.overlap + self.damping * k.rate
    }
    fn stiffness(&self, _k: &Kinematics, _h: &History) -> Real {
        self.stiffness
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        advance_maximum(k.overlap, k.rate, self.force(k, h), h);
    }
    fn damping(&self, _k: &Kinematics, _h: &History) -> Real {
        self.damping
    }
    fn is_rate_dependent(&self) -> bool {
        true
    }
    fn contact_end(&self) -> ContactEnd {
        self.end
    }
    fn continues_past_separation(&self) -> bool {
        true
    }
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
        match self.end {
            ContactEnd::ZeroOverlap => k.overlap,
            ContactEnd::ZeroForce => self.raw_force(k, h),
        }
    }
    fn permanent_overlap(&self, _h: &History) -> Real {
        0.0
    }
}
