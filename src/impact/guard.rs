//! The stability guard of fixed-step methods: ω_max·dt against the method's bound on
//! the imaginary axis (Euler: none; symplectic Euler, Verlet: 2; RK4: 2.83; DOPRI5: ≈1.0;
//! DOP853: 5.96 — computed from the methods themselves).

use super::scene::ImpactScene;
use crate::contact::{History, Kinematics, NormalLaw};
use crate::math::Real;
use crate::numerics::ode::{Method, imaginary_axis_bound};
use serde::Serialize;

/// The guard's estimate for one scene and step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StabilityEstimate {
    /// Largest eigenvalue magnitude of the contact (stiffness, damping, tangential), 1/s.
    pub omega_max: Real,
    /// ω_max·dt.
    pub omega_dt: Real,
    /// The method's bound (None: unconditionally stable).
    pub bound: Option<Real>,
    /// Estimated contact time over dt.
    pub contact_time_over_dt: Real,
    /// Suggested largest step (80 % of the bound), s.
    pub suggested_dt: Option<Real>,
    /// Whether ω_max·dt is within the bound.
    pub stable: bool,
}

/// Estimate ω_max and compare ω_max·dt with the bound of `method`.
pub fn stability_estimate(scene: &ImpactScene, method: Method, dt: Real) -> StabilityEstimate {
    let s = scene.max_overlap_estimate();
    let law = &scene.law;
    let mut h = History::default();
    let k_load = law.stiffness(&Kinematics::at(s), &h);
    law.advance(&Kinematics::moving(s, -1e-300), &mut h);
    let k_unload = law.stiffness(&Kinematics::moving(s * (1.0 - 1e-9), -1.0), &h);
    let k = k_load.max(k_unload).max(0.0);
    let m = scene.mass;
    let mut omega = (k / m).sqrt();
    if let (true, Some(t)) = (scene.is_oblique(), scene.tangential) {
        let inv_mass = 1.0 / m + scene.radius * scene.radius / scene.inertia();
        omega = omega.max((t.stiffness_ratio * k * inv_mass).sqrt());
    }
    let c = law.damping(&Kinematics::moving(s, scene.normal_velocity()), &History::default());
    omega = omega.max(c / m).max(law.internal_relaxation_rate());
    let bound = imaginary_axis_bound(method);
    let omega_dt = omega * dt;
    let stable = bound.is_none_or(|b| omega_dt <= b);
    let suggested_dt = bound.filter(|b| *b > 0.0).map(|b| 0.8 * b / omega);
    StabilityEstimate {
        omega_max: omega,
        omega_dt,
        bound,
        contact_time_over_dt: 3.0 * s / scene.normal_velocity() / dt,
        suggested_dt,
        stable,
    }
}
