//! Maxwell element (Stronge): spring k and dashpot η in series, F = k(s − z) = η ż.
//! The dashpot displacement z is the law's internal variable and stays as a residual
//! displacement; the contact ends where the force returns to zero (s = z).

use super::error::{LawError, positive};
use super::{ContactEnd, History, Kinematics, NormalLaw, advance_maximum};
use crate::math::Real;

/// Maxwell point contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Maxwell {
    /// Spring stiffness k, N/m.
    pub stiffness: Real,
    /// Dashpot coefficient η, N·s/m.
    pub damping: Real,
}

impl Maxwell {
    /// From k (N/m) and η (N·s/m).
    pub fn new(stiffness: Real, damping: Real) -> Result<Self, LawError> {
        Ok(Maxwell {
            stiffness: positive("stiffness_n_per_m", stiffness)?,
            damping: positive("damping_n_s_per_m", damping)?,
        })
    }
}

impl NormalLaw for Maxwell {
    fn raw_force(&self, k: &Kinematics, _h: &History) -> Real {
        self.stiffness * (k.overlap - k.internal)
    }
    fn stiffness(&self, k: &Kinematics, _h: &History) -> Real {
        if k.overlap > k.internal { self.stiffness } else { 0.0 }
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        advance_maximum(k.overlap, k.rate, self.force(k, h), h);
        h.plastic_overlap = k.internal;
    }
    /// ż = F/η with the no-tension force.
    fn internal_rate(&self, k: &Kinematics, h: &History) -> Real {
        self.force(k, h) / self.damping
    }
    fn internal_relaxation_rate(&self) -> Real {
        self.stiffness / self.damping
    }
    fn has_internal_variable(&self) -> bool {
        true
    }
    fn contact_end(&self) -> ContactEnd {
        ContactEnd::ZeroForce
    }
    fn separation_gap(&self, k: &Kinematics, _h: &History) -> Real {
        k.overlap - k.internal
    }
}
