//! The contact-model core: normal force laws with history, their stiffnesses, the
//! compression geometry and the works along any load path.
//!
//! Sign convention: overlap `s > 0` in contact, force `F > 0` compressive (repulsive).
//! A law is a value with SI parameters; its [`History`] is a small state the caller owns
//! and advances with [`NormalLaw::advance`] after each accepted point of a path, so that
//! any path (load, unload, reload, cycle) gives the right force.

pub mod any_law;
pub mod assembly;
pub mod compression;
pub mod cyclic_hardening;
pub mod elastic_perfectly_plastic;
pub mod elastic_plastic;
pub mod error;
pub mod field_problem;
pub mod geometry;
pub mod hertz;
pub mod hertz_damped;
pub mod kelvin_voigt;
pub mod law_table;
pub mod maxwell;
pub mod path_work;
pub mod plastic;
pub mod power_law_plastic;
pub mod tangential;
pub mod thornton;
pub mod unloading;
pub mod walton_braun;
pub mod yield_point;
mod yield_then_unload;

pub use any_law::AnyLaw;
pub use compression::Compressed;
pub use error::LawError;

use crate::math::Real;

/// Kinematic state of one contact.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Kinematics {
    /// Overlap (approach of centres) s, m.
    pub overlap: Real,
    /// Overlap rate ds/dt, m/s (positive while approaching).
    pub rate: Real,
    /// Internal variable of laws that have one (Maxwell: dashpot displacement), m.
    pub internal: Real,
}

impl Kinematics {
    /// Quasi-static kinematics: overlap only.
    pub fn at(overlap: Real) -> Self {
        Kinematics {
            overlap,
            rate: 0.0,
            internal: 0.0,
        }
    }
    /// Overlap and rate, no internal variable.
    pub fn moving(overlap: Real, rate: Real) -> Self {
        Kinematics {
            overlap,
            rate,
            internal: 0.0,
        }
    }
}

/// Which branch of a hysteretic law the contact is on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Branch {
    /// Not loaded yet.
    #[default]
    Virgin,
    /// On the loading curve (at or beyond the previous maximum overlap).
    Loading,
    /// Below the previous maximum: unloading or elastic reloading on the unloading curve.
    Unloading,
}

/// History of one contact, in per-contact coordinates (for the compression geometry the
/// overlap of one of the two contacts).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct History {
    /// Largest overlap reached so far, m.
    pub max_overlap: Real,
    /// Force at the largest overlap, N.
    pub max_force: Real,
    /// Overlap at which the current unloading curve reaches zero force (permanent
    /// overlap after full unloading), m.
    pub plastic_overlap: Real,
    /// The unloading curve from the maximum.
    pub unloading: UnloadingCurve,
    /// Branch of the last accepted point.
    pub branch: Branch,
}

/// The unloading curve a history has recorded.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum UnloadingCurve {
    /// None recorded (virgin, elastic, or rigid-plastic: no recovery).
    #[default]
    None,
    /// Hertzian from the flattened contact with radius of curvature R_p, m.
    Hertz {
        /// R_p, m.
        radius: Real,
    },
    /// Linear with stiffness k_U, N/m.
    Linear {
        /// k_U, N/m.
        stiffness: Real,
    },
}

impl UnloadingCurve {
    /// R_p of a Hertzian curve, m (0 otherwise).
    pub fn radius(&self) -> Real {
        match self {
            UnloadingCurve::Hertz { radius } => *radius,
            _ => 0.0,
        }
    }
    /// k_U of a linear curve, N/m (0 otherwise).
    pub fn stiffness(&self) -> Real {
        match self {
            UnloadingCurve::Linear { stiffness } => *stiffness,
            _ => 0.0,
        }
    }
}

/// How a contact ends (docs/PHYSICS.md §4, §5.8).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ContactEnd {
    /// The contact ends when the overlap returns to zero; the force may become tensile.
    ZeroOverlap,
    /// No tension: the force is clipped at zero and the contact ends where it vanishes.
    #[default]
    ZeroForce,
}

/// A normal contact force law.
///
/// Implementations are rate-independent hysteretic laws (force from overlap and history)
/// or viscous laws (force also from the rate, and for Maxwell an internal variable whose
/// rate the law gives).
pub trait NormalLaw {
    /// The law's force formula, N, before the contact-end rule is applied: it may be
    /// negative (tensile) for viscous laws.
    fn raw_force(&self, k: &Kinematics, h: &History) -> Real;

    /// Contact force, N: [`NormalLaw::raw_force`] clipped at zero unless the law ends its
    /// contacts at zero overlap, and zero for a non-positive overlap.
    #[inline]
    fn force(&self, k: &Kinematics, h: &History) -> Real {
        match self.contact_end() {
            ContactEnd::ZeroOverlap => {
                if k.overlap > 0.0 {
                    self.raw_force(k, h)
                } else {
                    0.0
                }
            }
            ContactEnd::ZeroForce => {
                if k.overlap > 0.0 {
                    self.raw_force(k, h).max(0.0)
                } else {
                    0.0
                }
            }
        }
    }

    /// [`NormalLaw::force`] at each of `overlaps` (m) at one rate (m/s) and one history,
    /// N, appended to `out`: a whole branch of a curve in one call, so that a wrapper
    /// ([`AnyLaw`]) chooses the law once, not once a point.
    #[inline]
    fn forces_into(&self, overlaps: &[Real], rate: Real, h: &History, out: &mut Vec<Real>)
    where
        Self: Sized,
    {
        out.extend(overlaps.iter().map(|&s| self.force(&Kinematics::moving(s, rate), h)));
    }

    /// Tangent stiffness dF/ds at fixed rate and history, N/m. At the previous maximum the
    /// sign of the rate selects the branch (loading for `rate >= 0`).
    fn stiffness(&self, k: &Kinematics, h: &History) -> Real;

    /// Advance the history to the accepted point `k`.
    fn advance(&self, k: &Kinematics, h: &mut History);

    /// Rate of the internal variable, m/s (0 for laws without one).
    fn internal_rate(&self, _k: &Kinematics, _h: &History) -> Real {
        0.0
    }

    /// Viscous coefficient ∂F/∂ṡ at fixed overlap, N·s/m (0 for rate-independent laws).
    fn damping(&self, _k: &Kinematics, _h: &History) -> Real {
        0.0
    }

    /// Relaxation rate |∂ż/∂z| of the internal variable, 1/s (Maxwell: k/η).
    fn internal_relaxation_rate(&self) -> Real {
        0.0
    }

    /// Whether the law has an internal variable the caller must integrate.
    fn has_internal_variable(&self) -> bool {
        false
    }

    /// Whether the force depends on the overlap rate.
    fn is_rate_dependent(&self) -> bool {
        false
    }

    /// How the law's contacts end.
    fn contact_end(&self) -> ContactEnd {
        ContactEnd::ZeroForce
    }

    /// A gap function that is positive while the contact carries load and crosses zero
    /// where it ends (overlap for [`ContactEnd::ZeroOverlap`], the unclipped force or the
    /// distance to the permanent overlap otherwise). Used for event location.
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real;

    /// Permanent overlap left after full unloading from the history's maximum, m.
    fn permanent_overlap(&self, h: &History) -> Real {
        h.plastic_overlap
    }

    /// Closed-form work of the loading curve from 0 to `s`, J, where the law has one.
    fn closed_loading_work(&self, _s: Real) -> Option<Real> {
        None
    }

    /// Closed-form work released by unloading from the maximum of `h` to zero force, J,
    /// where the law has one.
    fn closed_released_work(&self, _h: &History) -> Option<Real> {
        None
    }

    /// The largest displacement of the history in this law's own coordinates, m (the
    /// history keeps per-contact overlaps; in compression the displacement is twice it).
    fn max_displacement(&self, h: &History) -> Real {
        h.max_overlap
    }

    /// Overlap where the loading curve has a kink (the yield point), m, if any.
    fn kink_overlap(&self) -> Option<Real> {
        None
    }

    /// Whether [`NormalLaw::raw_force`] is a smooth formula beyond the end of the contact
    /// (negative overlap or force), so that an integrator may step across the end with it
    /// and locate the end as an event on its dense output (linear spring-dashpot).
    fn continues_past_separation(&self) -> bool {
        false
    }

    /// Whether the law can create energy along some path (none of the built-in laws can).
    fn can_create_energy(&self) -> bool {
        false
    }
}

/// Update the common part of a history for a rate-independent law whose loading force at
/// `s` is `loading_force`: the maximum and the branch. Returns true when a new maximum
/// was reached (the caller then recomputes its unloading curve).
pub(crate) fn advance_maximum(s: Real, rate: Real, loading_force: Real, h: &mut History) -> bool {
    if s >= h.max_overlap && s > 0.0 {
        h.max_overlap = s;
        h.max_force = loading_force;
        h.branch = if rate < 0.0 { Branch::Unloading } else { Branch::Loading };
        true
    } else {
        if s > 0.0 || h.branch != Branch::Virgin {
            h.branch = Branch::Unloading;
        }
        false
    }
}

/// True when the point `(s, rate)` lies on the loading curve of history `h`.
#[inline]
pub(crate) fn on_loading_curve(s: Real, rate: Real, h: &History) -> bool {
    s > h.max_overlap || (s == h.max_overlap && rate >= 0.0)
}
