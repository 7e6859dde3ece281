//! Why an impact was not computed: the error of every method of the engine.

use crate::math::Real;

/// Why an impact was not computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ImpactError {
    /// The fixed step exceeds the method's stability bound and the request asked to refuse.
    #[error(
        "{method}: omega_max*dt = {omega_dt:.3} exceeds the stability bound {bound:.3} on the imaginary axis; {advice}"
    )]
    Unstable {
        /// Method name.
        method: &'static str,
        /// ω_max·dt of the request.
        omega_dt: Real,
        /// The method's bound.
        bound: Real,
        /// Largest recommended step, s (None for explicit Euler, which has no stable step).
        suggested_dt: Option<Real>,
        /// Estimated contact time / dt.
        contact_time_over_dt: Real,
        /// What to do.
        advice: String,
    },
    /// The scene lies outside the validity domain of its law (see [`super::validity`]).
    #[error("{}", .0.reason)]
    OutOfValidity(super::validity::OutOfValidity),
    /// The requested method cannot solve this scene.
    #[error("{method} cannot solve this scene: {reason}")]
    NotApplicable {
        /// Method name.
        method: &'static str,
        /// Why.
        reason: &'static str,
    },
    /// A solver option out of range.
    #[error("{parameter} = {value} is out of range: {allowed}")]
    InvalidOption {
        /// Option name.
        parameter: &'static str,
        /// Its value.
        value: Real,
        /// Allowed range.
        allowed: String,
    },
}
