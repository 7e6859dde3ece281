//! Results of one impact.

use crate::math::Real;
use serde::Serialize;

/// How much the result can be trusted.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Within the requested accuracy as far as the checks can tell.
    Ok,
    /// Finished, but a check failed (too few steps per contact, energy drift, step limit).
    Inaccurate,
    /// Beyond the stability bound, or energy created by a law that cannot create it.
    Unstable,
}

/// Why the integration stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EndReason {
    /// The contact ended (separation event).
    Separated,
    /// The granule did not separate within 1000 estimated contact times (e = 0).
    Captured,
    /// The step limit was reached.
    StepLimit,
    /// The solution blew up (non-finite state).
    BlowUp,
    /// The adaptive step fell below 1e-14 of the estimated contact time.
    StepTooSmall,
    /// The wall-clock budget ran out (or the server is shutting down).
    TimeLimit,
}

/// Solver statistics and diagnostics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SolverReport {
    /// Method that ran.
    pub method: &'static str,
    /// Why this method ran (`auto` names its choice).
    pub method_reason: String,
    /// Relative tolerance (adaptive methods).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rtol: Option<Real>,
    /// Fixed step, s (fixed-step methods).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dt_s: Option<Real>,
    /// Whether events were located.
    pub events: bool,
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected_steps: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Wall time of the computation, s.
    pub wall_time_s: Real,
    /// Outcome.
    pub outcome: Outcome,
    /// End reason.
    pub end_reason: EndReason,
    /// Largest |λ|·dt of the contact (fixed-step methods).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub omega_dt: Option<Real>,
    /// The method's stability bound on the imaginary axis.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stability_bound: Option<Real>,
    /// Human-readable warnings.
    pub warnings: Vec<String>,
}

/// Tangential results of an oblique impact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TangentialResult {
    /// Eq. (45): e_t = v_t,R/v_t (centre velocities); absent for a normal impact of a
    /// spinning granule (v_t = 0).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tangential_restitution: Option<Real>,
    /// Rebound angle of the centre's velocity from the normal, degrees (positive in the
    /// direction of the tangential impact velocity).
    pub rebound_angle_deg: Real,
    /// Angular velocity after rebound, rad/s; positive is the sense of rolling in the
    /// direction of the tangential motion (ω = v_t/R for rolling without slip).
    pub angular_velocity_rad_per_s: Real,
    /// Tangential velocity after rebound, m/s.
    pub tangential_rebound_velocity_m_per_s: Real,
    /// Whether the contact slipped during the whole impact.
    pub sliding_throughout: bool,
}

/// The load history of the contact after the impact (history out), for a later load
/// of the same contact (rate-independent laws).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ContactHistory {
    /// Largest overlap reached, m.
    pub max_overlap_m: Real,
    /// Force there, N.
    pub max_force_n: Real,
    /// Overlap at which the unloading curve reaches zero force, m.
    pub permanent_overlap_m: Real,
}

impl ContactHistory {
    /// From the core's history.
    pub fn from_history(h: &crate::contact::History) -> Self {
        ContactHistory {
            max_overlap_m: h.max_overlap,
            max_force_n: h.max_force,
            permanent_overlap_m: h.plastic_overlap,
        }
    }
}

/// Sampled curves of the contact.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Curves {
    /// Time since contact start, s.
    pub time_s: Vec<Real>,
    /// Normal overlap, m.
    pub overlap_m: Vec<Real>,
    /// Normal force, N.
    pub force_n: Vec<Real>,
    /// Tangential force, N (oblique impacts).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tangential_force_n: Option<Vec<Real>>,
}

/// Result of one impact.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ImpactResult {
    /// Eq. (44): normal restitution, rebound/impact normal velocity.
    pub restitution: Real,
    /// Restitution from the impulse ratio J_restitution/J_compression.
    pub restitution_from_impulse: Real,
    /// Eq. (43): restitution from energies (rate-independent laws: √(W_el/W_L) by
    /// quadrature of the law along the computed maximum; otherwise kinetic energies).
    pub restitution_from_energies: Real,
    /// Contact time, s.
    pub contact_time_s: Real,
    /// Maximum normal force, N.
    pub max_force_n: Real,
    /// Maximum overlap, m.
    pub max_overlap_m: Real,
    /// Permanent overlap after the contact, m.
    pub permanent_overlap_m: Real,
    /// Kinetic energy lost, J.
    pub dissipated_energy_j: Real,
    /// Kinetic energy at impact, J.
    pub impact_energy_j: Real,
    /// Normal rebound velocity (positive away from the target), m/s.
    pub rebound_velocity_m_per_s: Real,
    /// Oblique impacts.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tangential: Option<TangentialResult>,
    /// History of the contact after the impact (rate-independent laws).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub history_after: Option<ContactHistory>,
    /// Free flight before and after the contact, if requested.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flight: Option<super::flight::Flight>,
    /// Sampled curves, if requested.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curve: Option<Curves>,
    /// Solver statistics.
    pub solver: SolverReport,
}
