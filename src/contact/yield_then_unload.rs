//! The history logic shared by the laws that load elastically (Hertz) up to a yield
//! point, flow plastically beyond it and unload along an [`Unloading`] branch: the
//! elastic-plastic law (Eqs. 22–32) and the elastic-perfectly plastic law (Eq. 41).

use super::unloading::Unloading;
use super::{History, Kinematics, UnloadingCurve, advance_maximum, on_loading_curve};
use crate::math::Real;

/// What such a law provides; the [`super::NormalLaw`] methods follow from it.
pub(crate) trait YieldThenUnload {
    /// E* (paper convention), Pa.
    fn e_star(&self) -> Real;
    /// R*, m.
    fn radius(&self) -> Real;
    /// Yield overlap s_F, m.
    fn yield_overlap(&self) -> Real;
    /// The unloading branch.
    fn unloading(&self) -> &Unloading;
    /// Loading force, N.
    fn loading_force(&self, s: Real) -> Real;
    /// Loading stiffness, N/m.
    fn loading_stiffness(&self, s: Real) -> Real;
    /// Loading work from 0 to s, J.
    fn loading_work(&self, s: Real) -> Real;
    /// Contact radius² at s on the loading curve, m².
    fn contact_radius_sq(&self, s: Real) -> Real;
}

fn elastic<L: YieldThenUnload>(l: &L, h: &History) -> bool {
    h.max_overlap <= l.yield_overlap()
}

/// [`super::NormalLaw::raw_force`]: the loading curve at or beyond the maximum (or below yield),
/// the unloading curve otherwise.
pub(crate) fn raw_force<L: YieldThenUnload>(l: &L, k: &Kinematics, h: &History) -> Real {
    let s = k.overlap;
    if s >= h.max_overlap || elastic(l, h) {
        l.loading_force(s)
    } else {
        l.unloading().force(l.e_star(), s, h)
    }
}

/// [`super::NormalLaw::stiffness`].
pub(crate) fn stiffness<L: YieldThenUnload>(l: &L, k: &Kinematics, h: &History) -> Real {
    let s = k.overlap;
    if on_loading_curve(s, k.rate, h) {
        return l.loading_stiffness(s);
    }
    let mut hh = *h;
    if s > h.max_overlap {
        advance(l, k, &mut hh);
    }
    if elastic(l, &hh) {
        l.loading_stiffness(s)
    } else {
        l.unloading().stiffness(l.e_star(), s, &hh)
    }
}

/// [`super::NormalLaw::advance`]: a new maximum beyond yield sets the unloading curve.
pub(crate) fn advance<L: YieldThenUnload>(l: &L, k: &Kinematics, h: &mut History) {
    let s = k.overlap;
    if advance_maximum(s, k.rate, l.loading_force(s), h) {
        if s <= l.yield_overlap() {
            h.plastic_overlap = 0.0;
            h.unloading = UnloadingCurve::Hertz { radius: l.radius() };
        } else {
            l.unloading()
                .set_curve(l.e_star(), s, h.max_force, l.contact_radius_sq(s), l.loading_work(s), h);
        }
    }
}

/// [`super::NormalLaw::closed_released_work`].
pub(crate) fn released_work<L: YieldThenUnload>(l: &L, h: &History) -> Real {
    if elastic(l, h) {
        l.loading_work(h.max_overlap)
    } else {
        l.unloading().released_work(h)
    }
}

/// The [`super::NormalLaw`] implementation of a [`YieldThenUnload`] law.
macro_rules! yield_then_unload_law {
    ($law:ty) => {
        impl NormalLaw for $law {
            fn raw_force(&self, k: &Kinematics, h: &History) -> Real {
                super::yield_then_unload::raw_force(self, k, h)
            }
            fn stiffness(&self, k: &Kinematics, h: &History) -> Real {
                super::yield_then_unload::stiffness(self, k, h)
            }
            fn advance(&self, k: &Kinematics, h: &mut History) {
                super::yield_then_unload::advance(self, k, h)
            }
            fn kink_overlap(&self) -> Option<Real> {
                Some(<Self as super::yield_then_unload::YieldThenUnload>::yield_overlap(self))
            }
            fn closed_loading_work(&self, s: Real) -> Option<Real> {
                Some(<Self as super::yield_then_unload::YieldThenUnload>::loading_work(
                    self, s,
                ))
            }
            fn closed_released_work(&self, h: &History) -> Option<Real> {
                Some(super::yield_then_unload::released_work(self, h))
            }
            fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
                k.overlap - h.plastic_overlap
            }
        }
    };
}
pub(crate) use yield_then_unload_law;
