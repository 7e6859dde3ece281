//! Sweeps of one drop over impact velocities (Fig. 31) or impact angles (Figs. 36–37).

use super::run::{Drop, DropError, Release, run};
use crate::math::Real;

/// What a sweep varies.
#[derive(Clone, Debug, PartialEq)]
pub enum SweepOver {
    /// Impact speeds, m/s (no fall is simulated).
    Velocity(Vec<Real>),
    /// Inclinations of the plate (impact angles from the normal), rad.
    Angle(Vec<Real>),
}

/// One point of a sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// The swept value (m/s or rad).
    pub value: Real,
    /// True normal restitution.
    pub restitution_normal: Real,
    /// True tangential restitution (oblique impacts).
    pub restitution_tangential: Option<Real>,
    /// Rebound angle from the normal, degrees.
    pub rebound_angle_deg: Real,
    /// Angular velocity after the impact, rad/s.
    pub angular_velocity: Real,
    /// The camera's e and its standard error, if it filmed and measured.
    pub camera: Option<(Real, Real)>,
    /// Contact time, s.
    pub contact_time: Real,
    /// Peak force, N.
    pub max_force: Real,
}

/// Run a sweep; stops at the deadline with the points so far and `false`.
pub fn run_sweep(
    base: &Drop,
    over: &SweepOver,
    deadline: Option<std::time::Instant>,
) -> Result<(Vec<SweepPoint>, bool), DropError> {
    let values: Vec<Real> = match over {
        SweepOver::Velocity(v) | SweepOver::Angle(v) => v.clone(),
    };
    let mut points = Vec::with_capacity(values.len());
    for value in values {
        if deadline.is_some_and(|d| std::time::Instant::now() >= d) || crate::numerics::budget::cancelled() {
            return Ok((points, false));
        }
        let mut d = *base;
        match over {
            SweepOver::Velocity(_) => d.release = Release::Velocity(value),
            SweepOver::Angle(_) => d.plate.inclination = value,
        }
        let r = run(&d, deadline)?;
        points.push(SweepPoint {
            value,
            restitution_normal: r.restitution_normal,
            restitution_tangential: r.restitution_tangential,
            rebound_angle_deg: r.rebound_angle_deg,
            angular_velocity: r.angular_velocity,
            camera: r
                .film
                .as_ref()
                .and_then(|f| f.measurement.as_ref().ok())
                .map(|m| (m.restitution, m.restitution_uncertainty)),
            contact_time: r.impact.contact_time_s,
            max_force: r.impact.max_force_n,
        });
    }
    Ok((points, true))
}
