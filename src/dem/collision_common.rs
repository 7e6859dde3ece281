//! What the collision integrators of the DEM codes' laws share: what one collision gives,
//! why it may not be computed, and the stepper of one accurate impact.

use crate::math::Real;
use crate::numerics::ode::{Limit, Method, StepperConfig, Vector};
use std::time::Instant;

/// What one collision gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Collision {
    /// Rebound over impact normal speed.
    pub restitution: Real,
    /// Duration of the contact force: from first touch until the overlap closes (codes
    /// with tension) or the force vanishes (codes that clip it, plastic laws), s.
    pub contact_time_s: Real,
    /// Largest normal force, N.
    pub max_force_n: Real,
}

/// Why a collision could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CollisionError {
    /// The time or step budget ran out.
    #[error("the collision did not end within its budget ({0:?})")]
    Budget(Limit),
}

/// The stepper of one accurate impact: DOP853 to 1e-12 of the overlap scale `s_max` (m)
/// and the impact speed (m/s), steps of at most 1/20 of the time scale s_max/speed.
pub fn impact_config(s_max: Real, speed: Real, deadline: Option<Instant>) -> StepperConfig<2> {
    let t_scale = s_max / speed;
    StepperConfig {
        method: Method::Dop853,
        atol: Vector::<2>::new(1e-12 * s_max, 1e-12 * speed),
        dt: 0.0,
        events: true,
        max_attempts: 200_000,
        floor: 1e-16 * t_scale,
        max_step: 0.05 * t_scale,
        growth: 5.0,
        deadline,
    }
}
