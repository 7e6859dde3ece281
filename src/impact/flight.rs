//! Free flight before and after the contact, recorded on request (the drop rig films
//! it): the approach over the starting gap and the rebound for a given time, under the
//! scene's body force along the normal (no drag: the drop rig adds air).

use super::scene::ImpactScene;
use crate::math::Real;
use serde::Serialize;

/// A sampled free flight along the normal.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Trajectory {
    /// Time since the start of the impact (t = 0 at the starting gap), s.
    pub time_s: Vec<Real>,
    /// Distance from the target (the contact point), m; positive away from it.
    pub height_m: Vec<Real>,
    /// Velocity along the normal, m/s; positive away from the target.
    pub velocity_m_per_s: Vec<Real>,
}

/// The approach and the rebound.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Flight {
    /// From the starting gap to contact.
    pub approach: Trajectory,
    /// From separation for the requested time.
    pub rebound: Trajectory,
}

/// What to record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightRequest {
    /// Rebound time to record after separation, s.
    pub rebound_time: Real,
    /// Points of each trajectory (at least 2).
    pub points: usize,
}

/// Uniform samples of z(t) = z0 + v0 t − ½ g t² over [0, duration] from `t_start`.
fn ballistic(t_start: Real, duration: Real, z0: Real, v0: Real, g: Real, points: usize) -> Trajectory {
    let mut tr = Trajectory::default();
    let n = points.max(2);
    for i in 0..n {
        let t = duration * i as Real / (n - 1) as Real;
        tr.time_s.push(t_start + t);
        tr.height_m.push(z0 + v0 * t - 0.5 * g * t * t);
        tr.velocity_m_per_s.push(v0 - g * t);
    }
    tr
}

/// The flight of a scene whose contact started at `t_contact` and ended at `t_end` with
/// rebound speed `v_rebound` (normal, away from the target) from the permanent dent
/// `s_end` (m of overlap).
pub fn record(
    scene: &ImpactScene,
    req: FlightRequest,
    t_contact: Real,
    t_end: Real,
    v_rebound: Real,
    s_end: Real,
) -> Flight {
    let g = scene.normal_gravity;
    let v0 = scene.normal_velocity();
    Flight {
        approach: ballistic(0.0, t_contact, scene.initial_gap, -v0, g, req.points),
        rebound: if v_rebound > 0.0 {
            ballistic(t_end, req.rebound_time, -s_end, v_rebound, g, req.points)
        } else {
            Trajectory::default()
        },
    }
}
