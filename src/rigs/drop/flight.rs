//! The granule's flight through air before and after the impact (the paper's Fig. 13,
//! Eqs. 48–50 with the ½ of the standard drag, docs/PHYSICS.md row 48): gravity, buoyancy
//! (ρ1 − ρ_f), the added mass of a sphere (½ρ_f V) and Kaskas' drag. In the lab frame,
//! x horizontal and z up; the state is (x, z, v_x, v_z).
//!
//! Without drag the acceleration is constant and the flight is a parabola written in
//! closed form; with drag it is integrated by DOP853 on the shared event-aware stepper,
//! with an event where the granule touches the plate and one at the apex of the rebound.

use super::plate::Plate;
use crate::closed_form::drag::drag_force;
use crate::math::{PI, Real};
use crate::numerics::ode::{Dense, EventSystem, Limit, Method, OdeSystem, StepOutcome, Stepper, StepperConfig, Vector};

/// The fluid the granule flies through.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    /// Density ρ_f, kg/m³.
    pub density: Real,
    /// Dynamic viscosity η_f, Pa·s.
    pub viscosity: Real,
}

/// Which forces act in flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightModel {
    /// Gravitational acceleration g, m/s².
    pub gravity: Real,
    /// The fluid (`None`: vacuum).
    pub fluid: Option<Fluid>,
    /// Drag (Eqs. 48–50).
    pub drag: bool,
    /// Buoyancy: weight (ρ1 − ρ_f)V g.
    pub buoyancy: bool,
    /// Added mass ½ρ_f V of a sphere accelerated in a fluid.
    pub added_mass: bool,
}

/// The flying body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Diameter d1, m.
    pub diameter: Real,
    /// Density ρ1, kg/m³.
    pub density: Real,
}

impl Body {
    /// Volume, m³.
    pub fn volume(&self) -> Real {
        PI / 6.0 * self.diameter.powi(3)
    }
    /// Mass, kg.
    pub fn mass(&self) -> Real {
        self.density * self.volume()
    }
    /// Radius, m.
    pub fn radius(&self) -> Real {
        0.5 * self.diameter
    }
}

impl FlightModel {
    /// Vacuum: gravity only.
    pub fn vacuum(gravity: Real) -> Self {
        FlightModel {
            gravity,
            fluid: None,
            drag: false,
            buoyancy: false,
            added_mass: false,
        }
    }

    fn fluid_density(&self) -> Real {
        self.fluid.map_or(0.0, |f| f.density)
    }

    /// Mass that the forces accelerate (with the added mass), kg.
    fn inertial_mass(&self, body: &Body) -> Real {
        body.mass()
            + if self.added_mass {
                0.5 * self.fluid_density() * body.volume()
            } else {
                0.0
            }
    }

    /// Net weight (with buoyancy), N.
    fn net_weight(&self, body: &Body) -> Real {
        let rho_f = if self.buoyancy { self.fluid_density() } else { 0.0 };
        (body.density - rho_f) * body.volume() * self.gravity
    }

    /// Whether the flight is a parabola (no drag acts).
    pub fn is_ballistic(&self) -> bool {
        !self.drag || self.fluid.is_none()
    }

    /// Downward acceleration without drag, g(ρ1 − ρ_f)/(ρ1 + ½ρ_f) with the effects
    /// included, m/s².
    pub fn ballistic_gravity(&self, body: &Body) -> Real {
        self.net_weight(body) / self.inertial_mass(body)
    }

    /// Acceleration at velocity (v_x, v_z), m/s².
    pub fn acceleration(&self, body: &Body, v: [Real; 2]) -> [Real; 2] {
        let m = self.inertial_mass(body);
        let mut a = [0.0, -self.net_weight(body) / m];
        if let (true, Some(f)) = (self.drag, self.fluid) {
            let speed = v[0].hypot(v[1]);
            if speed > 0.0 {
                let fd = drag_force(speed, body.diameter, f.density, f.viscosity);
                a[0] -= fd / m * v[0] / speed;
                a[1] -= fd / m * v[1] / speed;
            }
        }
        a
    }
}

/// Position and velocity in the lab frame (m, m/s).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct State {
    /// (x, z), m.
    pub position: [Real; 2],
    /// (v_x, v_z), m/s.
    pub velocity: [Real; 2],
}

/// A piece of a flight path.
#[derive(Clone, Debug, PartialEq)]
enum Piece {
    /// Constant acceleration from `start` at `t0`.
    Parabola {
        t0: Real,
        start: State,
        acceleration: [Real; 2],
    },
    /// A DOP853 step from `t0` of length `h` with its dense output.
    Step { t0: Real, h: Real, dense: Box<Dense<4>> },
}

/// A flight path that can be evaluated at any time inside it.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Path {
    pieces: Vec<Piece>,
    /// Start and end time, s.
    pub span: (Real, Real),
}

impl Path {
    /// The state at time t (clamped to the span).
    pub fn state(&self, t: Real) -> State {
        let t = t.clamp(self.span.0, self.span.1);
        let i = self.pieces.partition_point(|p| match p {
            Piece::Parabola { t0, .. } | Piece::Step { t0, .. } => *t0 <= t,
        });
        match &self.pieces[i.saturating_sub(1).min(self.pieces.len() - 1)] {
            Piece::Parabola {
                t0,
                start,
                acceleration: a,
            } => {
                let dt = t - t0;
                State {
                    position: [
                        start.position[0] + start.velocity[0] * dt + 0.5 * a[0] * dt * dt,
                        start.position[1] + start.velocity[1] * dt + 0.5 * a[1] * dt * dt,
                    ],
                    velocity: [start.velocity[0] + a[0] * dt, start.velocity[1] + a[1] * dt],
                }
            }
            Piece::Step { t0, h, dense } => {
                let y = dense.eval(((t - t0) / h).clamp(0.0, 1.0));
                State {
                    position: [y[0], y[1]],
                    velocity: [y[2], y[3]],
                }
            }
        }
    }
}

/// How a flight ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FlightEnd {
    /// The granule touched the plate.
    Contact,
    /// The rebound reached its apex.
    Apex,
    /// The requested time was reached.
    Time,
    /// The stepper hit a limit (steps, time budget, step floor, blow-up).
    Limit(Limit),
}

/// One flight.
#[derive(Clone, Debug, PartialEq)]
pub struct Flight {
    /// The path.
    pub path: Path,
    /// The state at the end.
    pub end_state: State,
    /// The time at the end, s.
    pub end_time: Real,
    /// Why it ended.
    pub end: FlightEnd,
    /// Right-hand-side evaluations (0 for a parabola).
    pub rhs_evaluations: u64,
}

/// What the flight stops at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StopAt {
    /// Contact with the plate (the fall).
    Contact,
    /// The apex of a rising granule, else contact, else the time limit (the rebound).
    ApexOrContact,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Event {
    Contact,
    Apex,
}

struct FlightOde<'a> {
    model: &'a FlightModel,
    body: &'a Body,
    plate: &'a Plate,
    apex: bool,
}

impl OdeSystem<4> for FlightOde<'_> {
    fn rhs(&self, _t: Real, y: &Vector<4>) -> Vector<4> {
        let a = self.model.acceleration(self.body, [y[2], y[3]]);
        Vector::<4>::new(y[2], y[3], a[0], a[1])
    }
}

impl EventSystem<4> for FlightOde<'_> {
    type Event = Event;
    fn active_events(&self) -> ([Event; 2], usize) {
        if self.apex {
            ([Event::Apex, Event::Contact], 2)
        } else {
            ([Event::Contact, Event::Contact], 1)
        }
    }
    fn event_value(&self, event: Event, y: &Vector<4>) -> Real {
        match event {
            Event::Contact => self.plate.gap([y[0], y[1]], self.body.radius()),
            Event::Apex => y[3],
        }
    }
}

/// What flies, through what, towards which plate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setting {
    /// The forces.
    pub model: FlightModel,
    /// The granule.
    pub body: Body,
    /// The plate.
    pub plate: Plate,
}

/// Fly from `start` at `t0` until the stop criterion or `t_max` (s), under a budget of
/// steps and an optional deadline.
pub fn fly(
    setting: &Setting,
    start: State,
    t0: Real,
    stop: StopAt,
    t_max: Real,
    deadline: Option<std::time::Instant>,
) -> Flight {
    let (model, body, plate) = (&setting.model, &setting.body, &setting.plate);
    if model.is_ballistic() {
        return fly_parabola(model, body, plate, start, t0, stop, t_max);
    }
    let sys = FlightOde {
        model,
        body,
        plate,
        apex: stop == StopAt::ApexOrContact && start.velocity[1] > 0.0,
    };
    // error scales: a nanometre and a nanometre per second on the scale of the flight
    let v_scale = start.velocity[0]
        .hypot(start.velocity[1])
        .max((model.gravity * body.diameter).sqrt());
    let l_scale = body.diameter;
    let atol = Vector::<4>::new(1e-9 * l_scale, 1e-9 * l_scale, 1e-9 * v_scale, 1e-9 * v_scale);
    let config = StepperConfig {
        method: Method::Dop853,
        atol,
        dt: 0.0,
        events: true,
        max_attempts: 100_000,
        floor: 1e-14,
        max_step: (t_max - t0).max(1e-6) / 4.0,
        growth: 5.0,
        deadline,
    };
    let y0 = Vector::<4>::new(
        start.position[0],
        start.position[1],
        start.velocity[0],
        start.velocity[1],
    );
    let h0 = 1e-3 * l_scale / v_scale;
    let mut stepper = Stepper::new(&sys, t0, y0, h0, config);
    let mut path = Path {
        pieces: Vec::new(),
        span: (t0, t0),
    };
    let end = loop {
        let outcome = stepper.step(&sys);
        let (t_step, h_step) = match outcome {
            StepOutcome::Accepted { t0, h } | StepOutcome::Event { t0, h, .. } => (t0, h),
            StepOutcome::Limit(l) => break FlightEnd::Limit(l),
        };
        if let Some((dense, h_full)) = stepper.dense(&sys) {
            path.pieces.push(Piece::Step {
                t0: t_step,
                h: h_full,
                dense: Box::new(dense.clone()),
            });
        }
        path.span.1 = t_step + h_step;
        match outcome {
            StepOutcome::Event {
                event: Event::Contact, ..
            } => break FlightEnd::Contact,
            StepOutcome::Event { event: Event::Apex, .. } => break FlightEnd::Apex,
            _ if stepper.t >= t_max => break FlightEnd::Time,
            _ => {}
        }
    };
    let end_time = path.span.1.min(t_max);
    let end_state = if path.pieces.is_empty() {
        start
    } else {
        path.state(end_time)
    };
    Flight {
        path,
        end_state,
        end_time,
        end,
        rhs_evaluations: stepper.stats.rhs_evaluations,
    }
}

/// A parabola under `acceleration` lasting `duration` (s) that ends in `end` at `t_end`
/// (an approach at a given speed: no fall is simulated).
pub fn parabola_ending_at(end: State, t_end: Real, acceleration: [Real; 2], duration: Real) -> Flight {
    let dt = -duration;
    let a = acceleration;
    let start = State {
        position: [
            end.position[0] + end.velocity[0] * dt + 0.5 * a[0] * dt * dt,
            end.position[1] + end.velocity[1] * dt + 0.5 * a[1] * dt * dt,
        ],
        velocity: [end.velocity[0] + a[0] * dt, end.velocity[1] + a[1] * dt],
    };
    Flight {
        path: Path {
            pieces: vec![Piece::Parabola {
                t0: t_end - duration,
                start,
                acceleration: a,
            }],
            span: (t_end - duration, t_end),
        },
        end_state: end,
        end_time: t_end,
        end: FlightEnd::Contact,
        rhs_evaluations: 0,
    }
}

/// The closed-form flight under constant acceleration.
fn fly_parabola(
    model: &FlightModel,
    body: &Body,
    plate: &Plate,
    start: State,
    t0: Real,
    stop: StopAt,
    t_max: Real,
) -> Flight {
    let a = [0.0, -model.ballistic_gravity(body)];
    let path = Path {
        pieces: vec![Piece::Parabola {
            t0,
            start,
            acceleration: a,
        }],
        span: (t0, t_max),
    };
    // gap(t) = g0 + ġ t + ½ g̈ t² along the plate normal
    let n = plate.normal();
    let g0 = plate.gap(start.position, body.radius());
    let g1 = n[0] * start.velocity[0] + n[1] * start.velocity[1];
    let g2 = n[0] * a[0] + n[1] * a[1];
    let contact = first_positive_root(0.5 * g2, g1, g0);
    let apex =
        (stop == StopAt::ApexOrContact && start.velocity[1] > 0.0 && a[1] < 0.0).then(|| -start.velocity[1] / a[1]);
    let (dt, end) = match (apex, contact) {
        (Some(ta), Some(tc)) if ta <= tc => (ta, FlightEnd::Apex),
        (Some(ta), None) => (ta, FlightEnd::Apex),
        (_, Some(tc)) => (tc, FlightEnd::Contact),
        (None, None) => (t_max - t0, FlightEnd::Time),
    };
    let (dt, end) = if t0 + dt > t_max {
        (t_max - t0, FlightEnd::Time)
    } else {
        (dt, end)
    };
    let mut path = path;
    path.span.1 = t0 + dt;
    let end_state = path.state(t0 + dt);
    Flight {
        path,
        end_state,
        end_time: t0 + dt,
        end,
        rhs_evaluations: 0,
    }
}

/// Smallest t > 0 with a t² + b t + c = 0 for a gap c ≥ 0 that closes there (0 if the
/// gap is already closed and closing); `None` if it never closes. A root at round-off
/// distance from 0 (a flight starting on the plate) is not a contact.
fn first_positive_root(a: Real, b: Real, c: Real) -> Option<Real> {
    if c <= 0.0 && b < 0.0 {
        return Some(0.0);
    }
    if a.abs() < 1e-300 {
        return (b < 0.0).then(|| -c / b);
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    // numerically stable pair of roots
    let q = -0.5 * (b + if b >= 0.0 { sq } else { -sq });
    let roots = [q / a, if q != 0.0 { c / q } else { 0.0 }];
    let scale = roots[0].abs().max(roots[1].abs());
    roots
        .into_iter()
        .filter(|t| *t > 1e-12 * scale && t.is_finite())
        .min_by(Real::total_cmp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stable_root_of_a_fall() {
        // z = 1 − ½ 9.81 t²: t = √(2/9.81)
        let t = first_positive_root(-0.5 * 9.81, 0.0, 1.0).unwrap();
        assert!((t - (2.0 / 9.81f64).sqrt()).abs() < 1e-15);
        // leaving the plate at 2 m/s: back after 2·2/9.81 s, not at once
        let t = first_positive_root(-0.5 * 9.81, 2.0, 0.0).unwrap();
        assert!((t - 2.0 * 2.0 / 9.81).abs() < 1e-12);
        // rising away for ever (no gravity)
        assert_eq!(first_positive_root(0.0, 2.0, 0.0), None);
        // already touching and approaching
        assert_eq!(first_positive_root(-1.0, -1.0, 0.0), Some(0.0));
    }
}
