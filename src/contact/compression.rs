//! The compression geometry (docs/PHYSICS.md §0.4): a granule between two walls, two equal
//! contacts in series carrying the same force. With total displacement s each contact
//! has s/2, so F_wgw(s) = F_point(s/2) (Eq. 10) and k_wgw(s) = ½ k_point(s/2) (Eq. 11).

use super::{ContactEnd, History, Kinematics, NormalLaw};
use crate::math::Real;

/// A point law `L` seen through the wall–granule–wall geometry. Overlaps and rates are
/// total displacements; the history stays in per-contact coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Compressed<L>(pub L);

impl<L> Compressed<L> {
    #[inline]
    fn contact(k: &Kinematics) -> Kinematics {
        Kinematics {
            overlap: 0.5 * k.overlap,
            rate: 0.5 * k.rate,
            internal: k.internal,
        }
    }
    /// The point law of one contact.
    pub fn point_law(&self) -> &L {
        &self.0
    }
}

impl Compressed<super::AnyLaw> {
    /// Contact diameter of each contact at total displacement `s` (m), on the loading
    /// geometry of the point law at s/2 (for the plastic law Eq. 34, d_k² = 4R1 s), m.
    pub fn contact_diameter(&self, s: Real) -> Option<Real> {
        self.0.contact_radius(0.5 * s).map(|r| 2.0 * r)
    }
}

impl<L: NormalLaw> NormalLaw for Compressed<L> {
    fn raw_force(&self, k: &Kinematics, h: &History) -> Real {
        self.0.raw_force(&Self::contact(k), h)
    }
    fn force(&self, k: &Kinematics, h: &History) -> Real {
        self.0.force(&Self::contact(k), h)
    }
    fn stiffness(&self, k: &Kinematics, h: &History) -> Real {
        0.5 * self.0.stiffness(&Self::contact(k), h)
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        self.0.advance(&Self::contact(k), h)
    }
    fn internal_rate(&self, k: &Kinematics, h: &History) -> Real {
        self.0.internal_rate(&Self::contact(k), h)
    }
    fn damping(&self, k: &Kinematics, h: &History) -> Real {
        0.5 * self.0.damping(&Self::contact(k), h)
    }
    fn internal_relaxation_rate(&self) -> Real {
        self.0.internal_relaxation_rate()
    }
    fn has_internal_variable(&self) -> bool {
        self.0.has_internal_variable()
    }
    fn is_rate_dependent(&self) -> bool {
        self.0.is_rate_dependent()
    }
    fn contact_end(&self) -> ContactEnd {
        self.0.contact_end()
    }
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
        self.0.separation_gap(&Self::contact(k), h)
    }
    /// Permanent total displacement (both contacts), m.
    fn permanent_overlap(&self, h: &History) -> Real {
        2.0 * self.0.permanent_overlap(h)
    }
    fn kink_overlap(&self) -> Option<Real> {
        self.0.kink_overlap().map(|s| 2.0 * s)
    }
    /// Largest total displacement (both contacts), m.
    fn max_displacement(&self, h: &History) -> Real {
        2.0 * h.max_overlap
    }
    fn closed_loading_work(&self, s: Real) -> Option<Real> {
        self.0.closed_loading_work(0.5 * s).map(|w| 2.0 * w)
    }
    fn closed_released_work(&self, h: &History) -> Option<Real> {
        self.0.closed_released_work(h).map(|w| 2.0 * w)
    }
    fn can_create_energy(&self) -> bool {
        self.0.can_create_energy()
    }
}
