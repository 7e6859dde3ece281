//! One granule hitting a wall under a [`PowerDashpot`] law: restitution, contact time (the
//! duration of the contact force: first touch until the overlap closes, or until the force
//! vanishes for codes without tension) and peak force, integrated on the shared event-aware stepper (DOP853 with events at the
//! force maximum and at the contact's end), and the same impact stepped the way a DEM
//! code steps it (velocity Verlet at a fixed step, the end found at step ends).

use super::dashpot::{PowerDashpot, power, undamped_max_overlap};
use super::law::CodeLaw;
use crate::math::Real;
use crate::numerics::ode::{EventSystem, Method, OdeSystem, StepOutcome, Stepper, StepperConfig, Vector};
use std::time::Instant;

pub use super::collision_common::{Collision, CollisionError, impact_config};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Event {
    /// dF/dt = 0.
    MaxForce,
    /// The overlap closes.
    Separation,
    /// The unclipped force reaches zero (codes without tension).
    ForceZero,
}

struct Ode {
    law: PowerDashpot,
    mass: Real,
    rising: bool,
}

impl Ode {
    fn acceleration(&self, y: &Vector<2>) -> Real {
        -self.law.force(y[0], y[1]) / self.mass
    }
    /// dF/dt along the motion (before the force's maximum, where F > 0).
    fn force_rate(&self, y: &Vector<2>) -> Real {
        let (d, v) = (y[0].max(1e-300), y[1]);
        let l = &self.law;
        let acc = self.acceleration(y);
        let spring = l.stiffness * l.exponent * power(d, l.exponent - 1.0) * v;
        let q = l.damping_exponent;
        let dash = if q == 0.0 {
            l.damping * acc
        } else {
            l.damping * (q * power(d, q - 1.0) * v * v + power(d, q) * acc)
        };
        spring + dash
    }
}

impl OdeSystem<2> for Ode {
    fn rhs(&self, _t: Real, y: &Vector<2>) -> Vector<2> {
        Vector::<2>::new(y[1], self.acceleration(y))
    }
    fn second_order_pairs(&self) -> &[(usize, usize)] {
        &[(0, 1)]
    }
}

impl EventSystem<2> for Ode {
    type Event = Event;
    fn active_events(&self) -> ([Event; 2], usize) {
        match (self.rising, self.law.no_tension) {
            (true, _) => ([Event::MaxForce, Event::Separation], 2),
            (false, true) => ([Event::ForceZero, Event::Separation], 2),
            (false, false) => ([Event::Separation, Event::Separation], 1),
        }
    }
    fn event_value(&self, event: Event, y: &Vector<2>) -> Real {
        match event {
            Event::MaxForce => self.force_rate(y),
            Event::Separation => y[0],
            Event::ForceZero => self.law.unclipped_force(y[0], y[1]),
        }
    }
}

/// One impact on any code law, to high accuracy.
pub fn collide_law(
    law: &CodeLaw,
    mass: Real,
    speed: Real,
    deadline: Option<Instant>,
) -> Result<Collision, CollisionError> {
    match law {
        CodeLaw::Dashpot(l) => collide(l, mass, speed, deadline),
        CodeLaw::ThorntonNing(l) => super::rate_independent::collide(l, mass, speed, deadline),
        CodeLaw::Hysteresis(l) => super::rate_independent::collide(l, mass, speed, deadline),
    }
}

/// One impact on any code law stepped as the code steps it.
pub fn collide_law_verlet(
    law: &CodeLaw,
    mass: Real,
    speed: Real,
    dt: Real,
    deadline: Option<Instant>,
) -> Result<Collision, CollisionError> {
    match law {
        CodeLaw::Dashpot(l) => collide_verlet(l, mass, speed, dt, deadline),
        CodeLaw::ThorntonNing(l) => super::rate_independent::collide_verlet(l, mass, speed, dt, deadline),
        CodeLaw::Hysteresis(l) => super::rate_independent::collide_verlet(l, mass, speed, dt, deadline),
    }
}

/// Simulate the impact of mass `mass` (kg) at normal speed `speed` (m/s) to high accuracy.
pub fn collide(
    law: &PowerDashpot,
    mass: Real,
    speed: Real,
    deadline: Option<Instant>,
) -> Result<Collision, CollisionError> {
    let s_max = undamped_max_overlap(law, mass, speed);
    let t_scale = s_max / speed;
    let mut sys = Ode {
        law: *law,
        mass,
        rising: true,
    };
    let y0 = Vector::<2>::new(0.0, speed);
    // the linear dashpot may start at its largest force (F(0+) = b·v, falling at once)
    let f0 = law.force(1e-300, speed);
    if law.damping_exponent == 0.0 && sys.force_rate(&Vector::<2>::new(1e-300, speed)) <= 0.0 {
        sys.rising = false;
    }
    let mut stepper = Stepper::new(&sys, 0.0, y0, 1e-4 * t_scale, impact_config(s_max, speed, deadline));
    let mut max_force: Real = if law.damping_exponent == 0.0 { f0 } else { 0.0 };
    loop {
        match stepper.step(&sys) {
            StepOutcome::Limit(l) => return Err(CollisionError::Budget(l)),
            StepOutcome::Accepted { .. } => {
                max_force = max_force.max(law.force(stepper.y[0], stepper.y[1]));
            }
            StepOutcome::Event { event, .. } => {
                let (d, v) = (stepper.y[0], stepper.y[1]);
                match event {
                    Event::MaxForce => {
                        max_force = max_force.max(law.force(d, v));
                        sys.rising = false;
                        stepper.restart(&sys);
                    }
                    Event::Separation => {
                        return Ok(Collision {
                            restitution: -v / speed,
                            contact_time_s: stepper.t,
                            max_force_n: max_force,
                        });
                    }
                    Event::ForceZero => {
                        // the force has ended; free flight from here
                        return Ok(Collision {
                            restitution: -v / speed,
                            contact_time_s: stepper.t,
                            max_force_n: max_force,
                        });
                    }
                }
            }
        }
    }
}

/// The same impact stepped as a DEM code steps it: velocity Verlet at the fixed step `dt`
/// (s), the rebound read once the overlap is negative, the contact time counted as the
/// steps with a force, as the exported check scripts count it.
pub fn collide_verlet(
    law: &PowerDashpot,
    mass: Real,
    speed: Real,
    dt: Real,
    deadline: Option<Instant>,
) -> Result<Collision, CollisionError> {
    let sys = Ode {
        law: *law,
        mass,
        rising: false,
    };
    let config = StepperConfig {
        method: Method::Verlet,
        atol: Vector::<2>::new(1.0, 1.0),
        dt,
        events: false,
        max_attempts: 10_000_000,
        floor: 0.0,
        max_step: dt,
        growth: 1.0,
        deadline,
    };
    let mut stepper = Stepper::new(&sys, 0.0, Vector::<2>::new(0.0, speed), dt, config);
    let mut max_force: Real = 0.0;
    let mut with_force: u64 = 0;
    loop {
        match stepper.step(&sys) {
            StepOutcome::Limit(l) => return Err(CollisionError::Budget(l)),
            _ => {
                let (d, v) = (stepper.y[0], stepper.y[1]);
                if d < 0.0 && v < 0.0 {
                    return Ok(Collision {
                        restitution: -v / speed,
                        contact_time_s: with_force as Real * dt,
                        max_force_n: max_force,
                    });
                }
                let f = law.force(d, v);
                if f != 0.0 {
                    with_force += 1;
                }
                max_force = max_force.max(f);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::PI;

    /// Linear spring-dashpot with tension: e = exp(−γπ/ω_d), t_c = π/ω_d.
    #[test]
    fn linear_dashpot_matches_its_closed_form() {
        let (m, k, c) = (1e-5, 1e4, 2e-3);
        let law = PowerDashpot {
            stiffness: k,
            exponent: 1.0,
            damping: c,
            damping_exponent: 0.0,
            no_tension: false,
        };
        let r = collide(&law, m, 1.0, None).unwrap();
        let gamma = c / (2.0 * m);
        let wd = (k / m - gamma * gamma).sqrt();
        assert!((r.contact_time_s / (PI / wd) - 1.0).abs() < 1e-9, "{r:?}");
        assert!((r.restitution / (-gamma * PI / wd).exp() - 1.0).abs() < 1e-9, "{r:?}");
    }

    /// Undamped Hertz: e = 1 and t_c = 2.94328 s_max/v (the exact constant of Eq. 17).
    #[test]
    fn undamped_hertz_is_elastic_with_the_exact_contact_time() {
        let law = PowerDashpot {
            stiffness: 2e8,
            exponent: 1.5,
            damping: 0.0,
            damping_exponent: 0.25,
            no_tension: true,
        };
        let (m, v) = (3e-6, 1.0);
        let r = collide(&law, m, v, None).unwrap();
        let s = undamped_max_overlap(&law, m, v);
        assert!((r.restitution - 1.0).abs() < 1e-9, "{r:?}");
        assert!(
            (r.contact_time_s / (2.943_275_184_324_706 * s / v) - 1.0).abs() < 1e-8,
            "{r:?}"
        );
        assert!(
            (r.max_force_n / (law.stiffness * s.powf(1.5)) - 1.0).abs() < 1e-9,
            "{r:?}"
        );
    }

    #[test]
    fn verlet_converges_to_the_accurate_collision() {
        let law = PowerDashpot {
            stiffness: 2e8,
            exponent: 1.5,
            damping: 0.5,
            damping_exponent: 0.25,
            no_tension: false,
        };
        let r = collide(&law, 3e-6, 1.0, None).unwrap();
        let v = collide_verlet(&law, 3e-6, 1.0, r.contact_time_s / 4000.0, None).unwrap();
        assert!((v.restitution / r.restitution - 1.0).abs() < 1e-5, "{r:?} {v:?}");
        // the steps with a force, counted: within a step (1/4000)
        assert!((v.contact_time_s / r.contact_time_s - 1.0).abs() < 3e-4, "{r:?} {v:?}");
    }
}
