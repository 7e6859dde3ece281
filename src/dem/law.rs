//! The force laws the exports are written in: a spring-dashpot ([`PowerDashpot`]) or
//! LIGGGHTS' elastic-perfectly plastic `thornton_ning` ([`ThorntonNing`]).

use super::dashpot::PowerDashpot;
use super::hysteresis::Hysteresis;
use super::rate_independent::RateIndependent;
use super::thornton_ning::ThorntonNing;
use crate::math::Real;

/// A code's normal law for a granule–wall contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CodeLaw {
    /// Spring in parallel with a dashpot.
    Dashpot(PowerDashpot),
    /// Elastic-perfectly plastic with the code's unloading.
    ThorntonNing(ThorntonNing),
    /// Walton–Braun-type linear hysteresis.
    Hysteresis(Hysteresis),
}

impl CodeLaw {
    /// Largest overlap of an impact without damping (an upper bound with it), m.
    pub fn max_overlap_bound(&self, mass: Real, speed: Real) -> Real {
        match self {
            CodeLaw::Dashpot(l) => super::dashpot::undamped_max_overlap(l, mass, speed),
            CodeLaw::ThorntonNing(l) => l.max_overlap(mass, speed),
            CodeLaw::Hysteresis(l) => l.max_overlap(mass, speed),
        }
    }
    /// Largest tangent stiffness of an impact reaching `d_max`, N/m.
    pub fn max_tangent_stiffness(&self, d_max: Real) -> Real {
        match self {
            CodeLaw::Dashpot(l) => l.spring_slope(d_max),
            CodeLaw::ThorntonNing(l) => l.max_tangent_stiffness(d_max),
            CodeLaw::Hysteresis(l) => l.unloading_stiffness(d_max),
        }
    }
    /// The spring-dashpot, if this is one.
    pub fn dashpot(&self) -> Option<&PowerDashpot> {
        match self {
            CodeLaw::Dashpot(l) => Some(l),
            CodeLaw::ThorntonNing(_) | CodeLaw::Hysteresis(_) => None,
        }
    }
}
