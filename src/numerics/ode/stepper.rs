//! One event-aware stepper for every integration of granulab (the impact engine, the
//! drop rig's flight): each call of [`Stepper::step`] takes one accepted step and returns
//! why it stopped there — a plain step, an event located on the dense output (the state
//! is then the state at the event), or a limit (after diffsol's stop reasons and argmin's
//! termination reasons). The caller switches its discrete state at an event and calls
//! [`Stepper::restart`]; the step control exists here once.

use super::{Dense, Method, OdeSystem, Stats, Step, Vector, step, step_factor};
use crate::math::Real;
use crate::numerics::roots::{brent, golden_max};
use std::time::Instant;

/// A system with event functions: each is positive before its event and crosses zero
/// at it.
pub trait EventSystem<const D: usize>: OdeSystem<D> {
    /// The kind of event.
    type Event: Copy + PartialEq + std::fmt::Debug;
    /// The events that can end the current step (at most 2).
    fn active_events(&self) -> ([Self::Event; 2], usize);
    /// Value of an event function at `y`.
    fn event_value(&self, event: Self::Event, y: &Vector<D>) -> Real;
    /// The value of the event function a retried step should aim at, after a step that
    /// crossed the event was rejected (`g0` the value at the step's start): just past the
    /// event by default.
    fn retry_target(&self, _event: Self::Event, g0: Real) -> Real {
        -1e-3 * g0
    }
    /// Whether the event function may dip below zero and back within one step, positive
    /// at both ends (a brief stick or slip): the stepper then samples it on the dense
    /// output inside the step (see [`interior_crossing`]). False by default.
    fn may_dip(&self, _event: Self::Event) -> bool {
        false
    }
}

/// Why the stepper stopped without a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// The attempts (accepted and rejected) reached `max_attempts`.
    Steps,
    /// The deadline passed, or the process is shutting down.
    Time,
    /// The adaptive step fell below the floor.
    StepTooSmall,
    /// The state became non-finite.
    BlowUp,
}

/// What one call of [`Stepper::step`] did.
#[derive(Clone, Debug)]
pub enum StepOutcome<const D: usize, E> {
    /// A step from `t0` of length `h` without event.
    Accepted {
        /// Start time.
        t0: Real,
        /// Length.
        h: Real,
    },
    /// A step from `t0` that ended on an event after `h`; the stepper's state is the
    /// state at the event.
    Event {
        /// The event.
        event: E,
        /// Start time.
        t0: Real,
        /// Length up to the event.
        h: Real,
    },
    /// No step: a limit was reached.
    Limit(Limit),
}

/// Settings of a stepper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepperConfig<const D: usize> {
    /// Method.
    pub method: Method,
    /// Absolute error scales per component (adaptive methods; a pure scaled-absolute
    /// norm).
    pub atol: Vector<D>,
    /// Fixed step (fixed-step methods).
    pub dt: Real,
    /// Whether events are located (always for adaptive methods).
    pub events: bool,
    /// Largest number of attempts, accepted and rejected.
    pub max_attempts: u64,
    /// Smallest adaptive step, s.
    pub floor: Real,
    /// Largest adaptive step, s.
    pub max_step: Real,
    /// Largest growth of the step per accepted step.
    pub growth: Real,
    /// Wall-clock deadline.
    pub deadline: Option<Instant>,
}

/// The budget is checked every this many attempts.
const BUDGET_CHECK_EVERY: u64 = 64;

/// The stepper's state.
#[derive(Clone, Debug)]
pub struct Stepper<const D: usize> {
    /// Time.
    pub t: Real,
    /// State.
    pub y: Vector<D>,
    /// f(t, y).
    pub f: Vector<D>,
    /// Next step size.
    pub h: Real,
    /// Counters.
    pub stats: Stats,
    /// Settings.
    pub config: StepperConfig<D>,
    /// The last step, whose dense output [`Stepper::dense`] builds on demand.
    last: Option<Step<D>>,
    dense: Option<Dense<D>>,
    attempts: u64,
}

impl<const D: usize> Stepper<D> {
    /// A stepper at (t, y) with first step `h`.
    pub fn new<S: OdeSystem<D>>(sys: &S, t: Real, y: Vector<D>, h: Real, config: StepperConfig<D>) -> Self {
        let mut stats = Stats::default();
        let f = sys.rhs(t, &y);
        stats.rhs_evaluations += 1;
        Stepper {
            t,
            y,
            f,
            h,
            stats,
            config,
            last: None,
            dense: None,
            attempts: 0,
        }
    }

    /// After the caller changed the system's discrete state (or the state itself) at an
    /// event: recompute f there.
    pub fn restart<S: OdeSystem<D>>(&mut self, sys: &S) {
        self.f = sys.rhs(self.t, &self.y);
        self.stats.rhs_evaluations += 1;
    }

    /// The dense output of the last step and that step's full length (for a landing on
    /// an event by DOP853 the step reaches past the event), built on demand.
    pub fn dense<S: OdeSystem<D>>(&mut self, sys: &S) -> Option<(&Dense<D>, Real)> {
        let last = self.last.as_ref()?;
        let h = last.h;
        if self.dense.is_none() {
            self.dense = Some(last.dense(sys, &mut self.stats));
        }
        self.dense.as_ref().map(|d| (d, h))
    }

    fn budget_exhausted(&self) -> bool {
        crate::numerics::budget::cancelled() || self.config.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// One accepted step (retrying rejected ones), with event location.
    pub fn step<S: EventSystem<D>>(&mut self, sys: &S) -> StepOutcome<D, S::Event> {
        let c = self.config;
        let adaptive = c.method.is_adaptive();
        let events = adaptive || c.events;
        loop {
            self.attempts += 1;
            if self.stats.steps + self.stats.rejected_steps >= c.max_attempts {
                return StepOutcome::Limit(Limit::Steps);
            }
            if self.attempts.is_multiple_of(BUDGET_CHECK_EVERY) && self.budget_exhausted() {
                return StepOutcome::Limit(Limit::Time);
            }
            let h = if adaptive { self.h } else { c.dt };
            if adaptive && (h.is_nan() || h <= c.floor) {
                return StepOutcome::Limit(Limit::StepTooSmall);
            }
            let st = step(
                c.method,
                sys,
                self.t,
                &self.y,
                &self.f,
                h,
                0.0,
                &c.atol,
                &mut self.stats,
            );
            let mut h_next = c.dt;
            if adaptive {
                let err = st.error;
                if err.is_nan() || err > 1.0 {
                    self.stats.rejected_steps += 1;
                    let fac = step_factor(c.method, err, 1.0);
                    // A step that crosses an event is usually rejected for the kink of the
                    // force beyond it: aim the retry just past the event instead.
                    self.h *= match crossing_fraction(sys, &st.y0, &st.y1) {
                        Some(theta) if theta < 0.9 => theta,
                        _ => fac,
                    };
                    continue;
                }
                h_next = (st.h * step_factor(c.method, err, c.growth)).min(c.max_step);
            }
            if !st.y1.iter().all(|x| x.is_finite()) {
                return StepOutcome::Limit(Limit::BlowUp);
            }
            self.stats.steps += 1;
            self.dense = None;
            let t0 = self.t;
            // Event location on the dense output, then a restart at the event.
            if events {
                let (active, n) = sys.active_events();
                let mut best: Option<(Real, S::Event)> = None;
                for &ev in &active[..n] {
                    let g0 = sys.event_value(ev, &st.y0);
                    if g0.is_nan() || g0 <= 0.0 {
                        continue;
                    }
                    let g1 = sys.event_value(ev, &st.y1);
                    if !(g1 <= 0.0 || sys.may_dip(ev)) {
                        continue;
                    }
                    let d = self.dense.get_or_insert_with(|| st.dense(sys, &mut self.stats));
                    let g = |th: Real| sys.event_value(ev, &d.eval(th));
                    let bracket = if g1 <= 0.0 {
                        Some((0.0, 1.0))
                    } else {
                        interior_crossing(g, g0, g1)
                    };
                    if let Some((a, b)) = bracket
                        && let Some(root) = brent(g, a, b, 1e-13)
                        && best.is_none_or(|b| root.x < b.0)
                    {
                        best = Some((root.x, ev));
                    }
                }
                if let Some((theta, ev)) = best {
                    let h_taken = if theta < 1.0 && c.method == Method::Dop853 {
                        // DOP853's 7th-order dense output is as accurate as its steps:
                        // restart from the interpolated state at the event.
                        let d = self.dense.as_ref().expect("dense output of the event step");
                        self.y = d.eval(theta);
                        self.last = Some(st);
                        theta * self.last.as_ref().map_or(0.0, |l| l.h)
                    } else if theta < 1.0 {
                        // Lower-order dense outputs: redo the step to land on the event.
                        let h_event = (theta * st.h).max(1e-300);
                        let landed = step(
                            c.method,
                            sys,
                            t0,
                            &self.y,
                            &self.f,
                            h_event,
                            0.0,
                            &c.atol,
                            &mut self.stats,
                        );
                        self.y = landed.y1;
                        self.dense = None;
                        self.last = Some(landed);
                        h_event
                    } else {
                        self.y = st.y1;
                        let h = st.h;
                        self.last = Some(st);
                        h
                    };
                    self.t = t0 + h_taken;
                    self.h = if adaptive { h_next } else { c.dt };
                    return StepOutcome::Event {
                        event: ev,
                        t0,
                        h: h_taken,
                    };
                }
            }
            self.t = t0 + st.h;
            self.y = st.y1;
            self.f = st.f1;
            self.h = if adaptive { h_next } else { c.dt };
            let h = st.h;
            self.last = Some(st);
            return StepOutcome::Accepted { t0, h };
        }
    }
}

/// Fraction of a step at which it reaches just past an active event (the system's retry
/// target), by linear interpolation of the event function.
fn crossing_fraction<const D: usize, S: EventSystem<D>>(sys: &S, y0: &Vector<D>, y1: &Vector<D>) -> Option<Real> {
    let (active, n) = sys.active_events();
    let mut best: Option<Real> = None;
    for &ev in &active[..n] {
        let g0 = sys.event_value(ev, y0);
        let g1 = sys.event_value(ev, y1);
        if g0 > 0.0 && g1 <= 0.0 && g1.is_finite() {
            let target = sys.retry_target(ev, g0);
            let theta = ((g0 - target) / (g0 - g1)).clamp(1e-3, 1.0);
            best = Some(best.map_or(theta, |b: Real| b.min(theta)));
        }
    }
    best
}

/// Interior samples of an event function that may dip within a step (see
/// [`EventSystem::may_dip`]).
const DIP_SAMPLES: usize = 8;

/// A sampled interior minimum below this fraction of the smaller end value is refined by a
/// golden-section search between its neighbours (a dip below zero between two samples).
const DIP_REFINE_FRACTION: Real = 0.5;

/// A bracket [θ_a, θ_b] of the first sign change of `g` inside a step whose ends are both
/// positive (`g0`, `g1`), or None: `g` is sampled at DIP_SAMPLES interior points of the
/// dense output, and where the lowest sample is a local minimum well below the ends, the
/// minimum between its neighbours is located (a brief stick or slip that lies between two
/// samples). g(θ_a) > 0 ≥ g(θ_b).
pub(crate) fn interior_crossing(mut g: impl FnMut(Real) -> Real, g0: Real, g1: Real) -> Option<(Real, Real)> {
    let at = |i: usize| i as Real / (DIP_SAMPLES + 1) as Real;
    let mut values = [g0; DIP_SAMPLES + 2];
    values[DIP_SAMPLES + 1] = g1;
    for (i, value) in values.iter_mut().enumerate().take(DIP_SAMPLES + 1).skip(1) {
        *value = g(at(i));
        if value.is_nan() || *value <= 0.0 {
            return Some((at(i - 1), at(i)));
        }
    }
    let k = (1..=DIP_SAMPLES).min_by(|&a, &b| values[a].total_cmp(&values[b]))?;
    let dips = values[k] < values[k - 1] && values[k] < values[k + 1];
    if !dips || values[k] >= DIP_REFINE_FRACTION * g0.min(g1) {
        return None;
    }
    let (th, neg_min) = golden_max(|th| -g(th), at(k - 1), at(k + 1), 1e-12);
    (-neg_min <= 0.0).then(|| (at(k - 1), th.max(at(k - 1))))
}
