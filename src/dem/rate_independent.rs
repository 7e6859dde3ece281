//! Rate-independent code laws with a history (a loading curve, an unloading branch from
//! the largest overlap, detachment where the force vanishes): one impact on the shared
//! stepper, and the same impact stepped as the code steps it.

use super::collision_common::{Collision, CollisionError};
use crate::math::Real;
use crate::numerics::ode::{EventSystem, Limit, OdeSystem, StepOutcome, Stepper, Vector};
use std::time::Instant;

/// A law of loading, unloading and detachment.
pub trait RateIndependent: Copy {
    /// Force on first loading at overlap `d`, N.
    fn loading_force(&self, d: Real) -> Real;
    /// Force on unloading from `d_max` at `d` (clipped at zero), N.
    fn unloading_force(&self, d_max: Real, d: Real) -> Real;
    /// Where the unloading force reaches zero, m.
    fn detach_overlap(&self, d_max: Real) -> Real;
    /// Largest overlap of an impact of `mass` (kg) at `speed` (m/s), m.
    fn max_overlap(&self, mass: Real, speed: Real) -> Real;
    /// The code's force after a step to overlap `d`, updating its history.
    fn stepped_force(&self, s: &mut Stepped, d: Real) -> Real;
}

/// The history a code keeps between steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stepped {
    /// Overlap at the last step, m.
    pub overlap: Real,
    /// Largest overlap so far, m.
    pub max_overlap: Real,
    /// Force at the last step, N.
    pub force: Real,
    /// Whether the law has yielded.
    pub yielded: bool,
    /// Whether the force has vanished on unloading (free flight since).
    pub detached: bool,
}

/// One impact on the law: the shared stepper (DOP853) with events at the largest
/// overlap and where the unloading force vanishes, then free flight to zero overlap.
pub fn collide<L: RateIndependent>(
    law: &L,
    mass: Real,
    speed: Real,
    deadline: Option<Instant>,
) -> Result<Collision, CollisionError> {
    let d_max = law.max_overlap(mass, speed);
    let t_scale = d_max / speed;
    let mut sys = Ode {
        law: *law,
        mass,
        unloading_from: None,
        detach: 0.0,
    };
    let config = super::collision_common::impact_config(d_max, speed, deadline);
    let mut stepper = Stepper::new(&sys, 0.0, Vector::<2>::new(0.0, speed), 1e-4 * t_scale, config);
    loop {
        match stepper.step(&sys) {
            StepOutcome::Limit(l) => return Err(CollisionError::Budget(l)),
            StepOutcome::Accepted { .. } => {}
            StepOutcome::Event { event, .. } => match event {
                Event::MaxOverlap => {
                    sys.unloading_from = Some(stepper.y[0]);
                    sys.detach = law.detach_overlap(stepper.y[0]);
                    stepper.y[1] = 0.0;
                    stepper.restart(&sys);
                }
                Event::Detach => {
                    let v = stepper.y[1];
                    return Ok(Collision {
                        restitution: -v / speed,
                        contact_time_s: stepper.t,
                        max_force_n: law.loading_force(sys.unloading_from.unwrap_or(d_max)),
                    });
                }
            },
        }
    }
}

/// The impact stepped as the code steps it: velocity Verlet at `dt` with the code's own
/// force update ([`RateIndependent::stepped_force`]), detaching where the force reaches
/// zero on unloading; the rebound read once the overlap is negative, the contact time
/// counted as the steps with a force.
pub fn collide_verlet<L: RateIndependent>(
    law: &L,
    mass: Real,
    speed: Real,
    dt: Real,
    deadline: Option<Instant>,
) -> Result<Collision, CollisionError> {
    let (mut d, mut v) = (0.0_f64, speed);
    let mut s = Stepped::default();
    let mut f_max: Real = 0.0;
    let mut n: u64 = 0;
    let mut with_force: u64 = 0;
    loop {
        n += 1;
        if n.is_multiple_of(4096)
            && (crate::numerics::budget::cancelled() || deadline.is_some_and(|dl| Instant::now() >= dl))
        {
            return Err(CollisionError::Budget(Limit::Time));
        }
        if n > 100_000_000 {
            return Err(CollisionError::Budget(Limit::Steps));
        }
        // velocity Verlet: half kick, drift, force, half kick (the overlap rate is −v_z)
        v -= 0.5 * dt * s.force / mass;
        d += dt * v;
        if d < 0.0 && v < 0.0 {
            return Ok(Collision {
                restitution: -v / speed,
                contact_time_s: with_force as Real * dt,
                max_force_n: f_max,
            });
        }
        let f = if s.detached { 0.0 } else { law.stepped_force(&mut s, d) };
        if f <= 0.0 && s.max_overlap > 0.0 && d < s.max_overlap {
            s.detached = true;
            s.force = 0.0;
        }
        if f != 0.0 {
            with_force += 1;
        }
        f_max = f_max.max(f);
        v -= 0.5 * dt * s.force / mass;
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Event {
    MaxOverlap,
    Detach,
}

struct Ode<L> {
    law: L,
    mass: Real,
    unloading_from: Option<Real>,
    /// Where the unloading force vanishes (set with `unloading_from`), m.
    detach: Real,
}

impl<L: RateIndependent> Ode<L> {
    fn force(&self, d: Real) -> Real {
        match self.unloading_from {
            None => self.law.loading_force(d),
            Some(dm) => self.law.unloading_force(dm, d),
        }
    }
}

impl<L: RateIndependent> OdeSystem<2> for Ode<L> {
    fn rhs(&self, _t: Real, y: &Vector<2>) -> Vector<2> {
        Vector::<2>::new(y[1], -self.force(y[0]) / self.mass)
    }
}

impl<L: RateIndependent> EventSystem<2> for Ode<L> {
    type Event = Event;
    fn active_events(&self) -> ([Event; 2], usize) {
        match self.unloading_from {
            None => ([Event::MaxOverlap, Event::MaxOverlap], 1),
            Some(_) => ([Event::Detach, Event::Detach], 1),
        }
    }
    fn event_value(&self, event: Event, y: &Vector<2>) -> Real {
        match (event, self.unloading_from) {
            (Event::MaxOverlap, _) => y[1],
            (Event::Detach, Some(_)) => y[0] - self.detach,
            (Event::Detach, None) => 1.0,
        }
    }
}
