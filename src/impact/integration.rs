//! Time integration of one impact: setup (error scales, analytic approach and start),
//! the loop over the event-aware stepper with the branch switches at each event, and the
//! result with its diagnostics.

use super::analytic_ends;
use super::error::ImpactError;
use super::guard::stability_estimate;
use super::options::{OnUnstable, SolverOptions};
use super::result::{ContactHistory, Curves, EndReason, ImpactResult, Outcome, SolverReport, TangentialResult};
use super::scene::ImpactScene;
use super::system::{Event, ImpactSystem, LANDING_GAP, Phase, S, TAU, U, V, W, Z, internal};
use crate::contact::tangential::SlipState;
use crate::contact::{History, Kinematics, NormalLaw};
use crate::math::Real;
use crate::numerics::ode::{Dense, Limit, Method, OdeSystem, Stats, StepOutcome, Stepper, StepperConfig, Vector};
use crate::numerics::quadrature::integrate;
use crate::numerics::roots::golden_max;
use std::time::Instant;

/// Largest first step after contact start, as a fraction of the estimated contact time.
/// Contact forces like s^{3/2} have a derivative singularity at s = 0 that embedded
/// error estimates underestimate; starting small and letting the controller grow the
/// step (up to ×10 a step) costs about six steps and removes the dominant global error.
const FIRST_STEP_FRACTION: Real = 1e-6;

/// First step of a contact whose force is smooth at the contact point (linear viscous
/// laws), as a fraction of the estimated contact time.
const SMOOTH_FIRST_STEP_FRACTION: Real = 1e-1;

/// Local error per step relative to the requested tolerance (see `run`).
const LOCAL_TOLERANCE_FACTOR: Real = 0.25;

/// Largest step growth per accepted step (Hairer's DOP853 uses 6).
const GROWTH_LIMIT: Real = 6.0;

/// Smallest step relative to the estimated contact time; a step below it ends the
/// integration (`step_too_small`) instead of creeping on.
const STEP_FLOOR: Real = 1e-14;

/// A recorded step for curve sampling.
struct Segment<const D: usize> {
    t0: Real,
    h: Real,
    dense: Dense<D>,
    phase: Phase,
    history: History,
    slip: SlipState,
}

/// Where the contact stands while it is integrated.
struct Track {
    /// Time and normal velocity at contact start.
    t_contact: Real,
    v_contact: Real,
    /// Time and normal velocity at the maximum overlap.
    t_at_max: Real,
    v_at_max: Real,
    /// Largest overlap and force so far.
    s_max: Real,
    f_max: Real,
    /// Whether the contact slipped throughout (oblique impacts).
    sliding_throughout: bool,
    /// Time and normal velocity at the start of the current stick phase (NaN while
    /// slipping).
    stick_since: (Real, Real),
    /// Normal impulse per unit mass carried in stick so far, m/s.
    stick_impulse: Real,
}

impl Track {
    /// A stick phase starts (or the contact starts in stick) at `t` with normal velocity `v`.
    fn stick_at(&mut self, t: Real, v: Real) {
        if self.stick_since.0.is_nan() {
            self.stick_since = (t, v);
        }
    }

    /// A stick phase ends at `t` with normal velocity `v` (gravity `g` acting).
    fn slip_at(&mut self, t: Real, v: Real, g: Real) {
        let (t0, v0) = self.stick_since;
        if !t0.is_nan() {
            self.stick_impulse += v0 - v + g * (t - t0);
            self.stick_since = (Real::NAN, Real::NAN);
        }
    }
}

/// Stick phases that carry less than this fraction of the normal impulse count as
/// sliding throughout: the instant of stick at contact start where a damped law's force
/// jumps to c·v_n before the spring has built any force. The friction they withhold
/// changes e_t by less than this fraction of μ(1 + e_n)v_n/v_t.
const NEGLIGIBLE_STICK: Real = 1e-6;

/// One integration of an impact in time: set up, driven step by step, assembled.
struct Run<'a, const D: usize> {
    scene: &'a ImpactScene,
    opts: &'a SolverOptions,
    method: Method,
    clock: Instant,
    sys: ImpactSystem<'a, D>,
    stepper: Stepper<D>,
    track: Track,
    segments: Vec<Segment<D>>,
    warnings: Vec<String>,
    guard: FixedStepGuard,
    /// Estimated contact time, s.
    t_est: Real,
    /// Fixed step, s.
    dt: Real,
    /// Overlap at which the contact starts (an earlier load's dent), m.
    s0: Real,
    /// Whether the ends of the contact are bridged analytically.
    analytic: bool,
    /// Give up after this time (captured), s.
    t_limit: Real,
}

/// Integrate one impact in time with `method`.
pub(super) fn run<const D: usize>(
    scene: &ImpactScene,
    opts: &SolverOptions,
    method: Method,
) -> Result<ImpactResult, ImpactError> {
    let mut r = Run::<D>::setup(scene, opts, method)?;
    let end = r.drive();
    Ok(r.finish(end))
}

impl<'a, const D: usize> Run<'a, D> {
    /// Error scales, the initial state (analytic approach and start where they apply),
    /// the first step and the stepper.
    fn setup(scene: &'a ImpactScene, opts: &'a SolverOptions, method: Method) -> Result<Self, ImpactError> {
        let clock = Instant::now();
        let adaptive = method.is_adaptive();
        let events = adaptive || opts.events;
        let law = scene.law;
        let vn0 = scene.normal_velocity();
        let s_est = scene.rough_max_overlap();
        let t_est = 3.0 * s_est / vn0;
        let dt = opts.dt.unwrap_or(t_est / 100.0);
        let mut warnings = Vec::new();
        let guard = if adaptive {
            FixedStepGuard::default()
        } else {
            fixed_step_guard(scene, opts, method, t_est, dt, &mut warnings)?
        };
        let atol = error_scales::<D>(scene, s_est, opts.rtol);
        // A contact loaded before starts at its permanent overlap s_p0 (the dent).
        let s0 = scene.initial_history.plastic_overlap;
        let g = scene.normal_gravity;
        let mut y = Vector::<D>::zeros();
        y[S] = s0 - scene.initial_gap;
        y[V] = vn0;
        if D == 6 {
            y[U] = scene.tangential_velocity();
            // internal ω: contact-point velocity u + Rω; the scene's spin is positive rolling
            y[W] = -scene.spin;
        }
        let start_phase = if scene.initial_gap > 0.0 {
            Phase::Approach
        } else {
            Phase::Loading
        };
        let mut sys = ImpactSystem::<D>::new(scene, start_phase, 1e-7 * t_est);
        sys.clip_stick = !adaptive;
        sys.history = scene.initial_history;
        sys.contact_overlap = s0;
        let mut track = Track {
            t_contact: if start_phase == Phase::Approach { Real::NAN } else { 0.0 },
            v_contact: if start_phase == Phase::Approach { Real::NAN } else { vn0 },
            t_at_max: Real::NAN,
            v_at_max: Real::NAN,
            s_max: 0.0,
            f_max: 0.0,
            sliding_throughout: false,
            stick_since: (Real::NAN, Real::NAN),
            stick_impulse: 0.0,
        };
        if D == 6 && start_phase == Phase::Loading {
            sys.slip = sys.initial_slip_state(&y);
            track.sliding_throughout = matches!(sys.slip, SlipState::Slip(_));
            if sys.slip == SlipState::Stick {
                track.stick_at(0.0, vn0);
            }
        }
        // Analytic ends for rate-independent normal impacts, with or without gravity, a
        // starting gap and an earlier load (see `analytic_ends`).
        let mut analytic = D == 2 && events && rate_independent_law(scene);
        let mut t = 0.0;
        let mut segments: Vec<Segment<D>> = Vec::new();
        if analytic {
            let (t_app, v_c) = analytic_ends::approach(scene.initial_gap, vn0, g);
            // the first kink above the start: the yield point, or an earlier maximum
            let kink = [law.kink_overlap(), Some(scene.initial_history.max_overlap)]
                .into_iter()
                .flatten()
                .filter(|&k| k > s0)
                .fold(Real::INFINITY, Real::min);
            let x = (analytic_ends::END_FRACTION * s_est).min(0.5 * (kink - s0));
            match analytic_ends::start(&law, &scene.initial_history, s0, scene.mass, v_c, x, g) {
                Some((t_start, v_start)) => {
                    if opts.curve_points > 0 {
                        segments.push(bridge(&sys, t_app, t_start, [s0, v_c], [s0 + x, v_start]));
                    }
                    sys.phase = Phase::Loading;
                    track.t_contact = t_app;
                    track.v_contact = v_c;
                    t = t_app + t_start;
                    y[S] = s0 + x;
                    y[V] = v_start;
                }
                None => analytic = false,
            }
        }
        // Power-law contact forces are singular at the contact point (start small there);
        // a viscous law's start is smooth and takes a sizeable first step.
        let first_step = if analytic {
            0.5 * (t - track.t_contact)
        } else if is_viscous(scene) && law.continues_past_separation() {
            SMOOTH_FIRST_STEP_FRACTION * t_est
        } else {
            FIRST_STEP_FRACTION * t_est
        };
        let mut init_stats = Stats::default();
        let h0 = if adaptive {
            let f0 = sys.rhs(t, &y);
            initial_step(&sys, &y, &f0, method.order(), 0.0, &atol, &mut init_stats).min(first_step)
        } else {
            dt
        };
        let config = StepperConfig {
            method,
            atol,
            dt,
            events,
            max_attempts: opts.max_steps,
            floor: STEP_FLOOR * t_est,
            max_step: 0.25 * t_est,
            growth: GROWTH_LIMIT,
            deadline: opts.deadline,
        };
        let mut stepper = Stepper::new(&sys, t, y, h0, config);
        stepper.stats.rhs_evaluations += init_stats.rhs_evaluations;
        let approach = if scene.initial_gap > 0.0 {
            4.0 * scene.initial_gap / vn0
        } else {
            0.0
        };
        let t_limit = track.t_contact.max(0.0) + 1000.0 * t_est + approach;
        Ok(Run {
            scene,
            opts,
            method,
            clock,
            sys,
            stepper,
            track,
            segments,
            warnings,
            guard,
            t_est,
            dt,
            s0,
            analytic,
            t_limit,
        })
    }

    /// Step until the contact ends or a limit is reached.
    fn drive(&mut self) -> EndReason {
        loop {
            if self.stepper.t > self.t_limit {
                return EndReason::Captured;
            }
            let y_start = self.stepper.y;
            let (t0, h_taken, mut event) = match self.stepper.step(&self.sys) {
                StepOutcome::Limit(limit) => {
                    return match limit {
                        Limit::Steps => EndReason::StepLimit,
                        Limit::Time => EndReason::TimeLimit,
                        Limit::StepTooSmall => EndReason::StepTooSmall,
                        Limit::BlowUp => EndReason::BlowUp,
                    };
                }
                StepOutcome::Accepted { t0, h } => (t0, h, None),
                StepOutcome::Event { event, t0, h } => (t0, h, Some(event)),
            };
            self.record_step(&y_start, t0, h_taken);
            if !self.stepper.config.events {
                let mut y = self.stepper.y;
                let friction = self.scene.tangential.map_or(0.0, |t| t.friction);
                event = step_end_switch(&mut self.sys, &mut y, friction);
                if event.is_none() && y != self.stepper.y {
                    self.stepper.y = y;
                    self.stepper.restart(&self.sys);
                }
            }
            if let Some(ev) = event
                && let Some(end) = self.on_event(ev)
            {
                return end;
            }
            self.land_before_the_end();
        }
    }

    /// After a step: the force peak of viscous laws, the curve segment, the maxima.
    fn record_step(&mut self, y_start: &Vector<D>, t0: Real, h_taken: Real) {
        let sys = &self.sys;
        if sys.phase == Phase::Approach {
            return;
        }
        if is_viscous(self.scene)
            && sys.normal_force_rate(y_start) > 0.0
            && sys.normal_force_rate(&self.stepper.y) <= 0.0
            && let Some((d, h_full)) = self.stepper.dense(sys)
        {
            // The force of a viscous law peaks inside a step, before the maximum overlap:
            // locate the peak on the dense output where dF/dt changes sign.
            let (_, peak) = golden_max(|th| sys.normal_force(&d.eval(th)), 0.0, h_taken / h_full, 1e-10);
            self.track.f_max = self.track.f_max.max(peak);
        }
        if self.opts.curve_points > 0
            && let Some((d, h_full)) = self.stepper.dense(sys)
        {
            self.segments.push(Segment {
                t0,
                h: h_full,
                dense: d.clone(),
                phase: sys.phase,
                history: sys.history,
                slip: sys.slip,
            });
        }
        let y = self.stepper.y;
        self.track.s_max = self.track.s_max.max(y[S]);
        self.track.f_max = self.track.f_max.max(sys.normal_force(&y));
    }

    /// Switch the discrete state at an event; the end reason when the contact ends there.
    fn on_event(&mut self, ev: Event) -> Option<EndReason> {
        let (scene, law) = (self.scene, self.scene.law);
        let mut y = self.stepper.y;
        let t = self.stepper.t;
        match ev {
            Event::ContactStart => {
                self.sys.phase = Phase::Loading;
                self.track.t_contact = t;
                self.track.v_contact = y[V];
                y[S] = y[S].max(self.s0);
                self.stepper.h = self.stepper.h.min(FIRST_STEP_FRACTION * self.t_est);
                if D == 6 {
                    self.sys.slip = self.sys.initial_slip_state(&y);
                    self.track.sliding_throughout = matches!(self.sys.slip, SlipState::Slip(_));
                    if self.sys.slip == SlipState::Stick {
                        self.track.stick_at(t, y[V]);
                    }
                }
            }
            Event::MaxOverlap => {
                self.track.v_at_max = y[V];
                self.track.t_at_max = t;
                self.track.s_max = self.track.s_max.max(y[S]);
                let mut hist = scene.initial_history;
                law.advance(
                    &Kinematics {
                        overlap: self.track.s_max,
                        rate: -0.0,
                        internal: internal(&y),
                    },
                    &mut hist,
                );
                self.sys.history = hist;
                self.sys.phase = Phase::Unloading;
                self.track.f_max = self.track.f_max.max(self.sys.normal_force(&y));
                if self.sys.event_value(Event::Separation, &y) <= 0.0 {
                    // no elastic recovery (rigid-plastic unloading): the granule stays
                    self.warnings.push("the unloading curve has no elastic recovery: the granule stops on the target at the maximum overlap (captured, e = 0)".into());
                    return Some(EndReason::Captured);
                }
                if self.analytic {
                    self.sys.end_gap =
                        analytic_ends::END_FRACTION * (self.track.s_max - self.sys.history.plastic_overlap);
                }
            }
            Event::Separation => return Some(EndReason::Separated),
            Event::NearSeparation => {
                let gap = self.sys.event_value(Event::Separation, &y);
                let g = scene.normal_gravity;
                let Some((dt_end, v_sep)) =
                    analytic_ends::finish(&law, &self.sys.history, scene.mass, y[S], gap, y[V], g)
                else {
                    // Not a power law there: integrate the rest numerically.
                    self.sys.end_gap = 0.0;
                    self.stepper.restart(&self.sys);
                    return None;
                };
                let s_sep = y[S] - gap;
                if self.opts.curve_points > 0 {
                    self.segments
                        .push(bridge(&self.sys, t, dt_end, [y[S], y[V]], [s_sep, v_sep]));
                }
                self.stepper.t = t + dt_end;
                y[S] = s_sep;
                y[V] = v_sep;
                self.stepper.y = y;
                return Some(EndReason::Separated);
            }
            Event::StickToSlip => {
                self.sys.slip = SlipState::Slip(y[TAU].signum());
                self.track.slip_at(t, y[V], scene.normal_gravity);
            }
            Event::SlipToStick => {
                if let SlipState::Slip(sigma) = self.sys.slip {
                    y[TAU] = sigma * self.sys.friction_limit(self.sys.contact_force(&y));
                }
                self.sys.slip = SlipState::Stick;
                self.track.stick_at(t, y[V]);
            }
        }
        self.stepper.y = y;
        self.stepper.restart(&self.sys);
        None
    }

    /// Land the approach to the analytic end between its threshold and separation,
    /// where the force is still smooth, instead of overshooting into the kink.
    fn land_before_the_end(&mut self) {
        let y = self.stepper.y;
        if self.method.is_adaptive() && self.sys.phase == Phase::Unloading && self.sys.end_gap > 0.0 && y[V] < 0.0 {
            let gap = self.sys.event_value(Event::Separation, &y);
            let landing = (gap - LANDING_GAP * self.sys.end_gap) / -y[V];
            if landing > 0.0 {
                self.stepper.h = self.stepper.h.min(landing);
            }
        }
    }

    /// The result with its diagnostics.
    fn finish(mut self, end_reason: EndReason) -> ImpactResult {
        let (scene, opts, law) = (self.scene, self.opts, self.scene.law);
        let (t, y, stats) = (self.stepper.t, self.stepper.y, self.stepper.stats);
        let wall_time_s = self.clock.elapsed().as_secs_f64();
        let adaptive = self.method.is_adaptive();
        let (m, g, vn0, vt0) = (
            scene.mass,
            scene.normal_gravity,
            scene.normal_velocity(),
            scene.tangential_velocity(),
        );
        let tr = &mut self.track;
        let t_contact = if tr.t_contact.is_nan() { t } else { tr.t_contact };
        let contact_time = t - t_contact;
        if D == 6 && self.stepper.config.events && self.scene.tangential.is_some() {
            tr.slip_at(t, y[V], scene.normal_gravity);
            let normal_impulse = tr.v_contact - y[V] + scene.normal_gravity * contact_time;
            tr.sliding_throughout = tr.stick_impulse <= NEGLIGIBLE_STICK * normal_impulse.abs();
        }
        let separated = end_reason == EndReason::Separated;
        let vn_end = y[V];
        let v_contact = if tr.v_contact.is_nan() { vn0 } else { tr.v_contact };
        let restitution = if separated { (-vn_end / v_contact).max(0.0) } else { 0.0 };
        if tr.v_at_max.is_nan() {
            tr.v_at_max = 0.0;
            tr.t_at_max = t;
        }
        // Impulses of the contact force on each branch: m Δv + m g Δt.
        let restitution_from_impulse = if separated {
            (tr.v_at_max - vn_end + g * (t - tr.t_at_max)) / (v_contact - tr.v_at_max + g * (tr.t_at_max - t_contact))
        } else {
            0.0
        };
        let (ut, w) = if D == 6 { (y[U], y[W]) } else { (vt0, 0.0) };
        let ke0 = 0.5 * m * (v_contact * v_contact + vt0 * vt0) + 0.5 * scene.inertia() * scene.spin * scene.spin;
        // the work of gravity over the contact belongs to the energy available
        let ke0 = ke0 + m * g * (y[S] - self.s0).max(0.0);
        let ke_end = 0.5 * m * (vn_end * vn_end + ut * ut) + 0.5 * scene.inertia() * w * w;
        let virgin = scene.initial_history == History::default();
        let restitution_from_energies = if separated && rate_independent_law(scene) && D < 6 && g == 0.0 && virgin {
            energy_restitution(scene, tr.s_max, y[S], &self.sys.history)
        } else {
            (ke_end / ke0).sqrt()
        };
        let permanent_overlap = if law.has_internal_variable() {
            internal(&y)
        } else {
            law.permanent_overlap(&self.sys.history)
        };
        // Energy checks (no built-in law can create energy).
        let gain = (ke_end - ke0) / ke0;
        let energy_tol = if adaptive { (100.0 * opts.rtol).max(1e-12) } else { 1e-6 };
        let drift = !law.can_create_energy() && gain > energy_tol;
        if drift {
            self.warnings.push(format!(
                "the kinetic energy grew by {:.3e} % although {} cannot create energy",
                100.0 * gain,
                law.name()
            ));
        }
        let verdict = Verdict {
            unstable: self.guard.unstable || (drift && gain > 1e-2),
            energy_drift: gain > energy_tol,
            too_few_steps: !adaptive && contact_time / self.dt < 20.0,
            max_steps: opts.max_steps,
            t_est: self.t_est,
        };
        let outcome = verdict.outcome(end_reason, &mut self.warnings);
        let tangential = (D == 6).then(|| TangentialResult {
            tangential_restitution: (vt0 != 0.0).then(|| ut / vt0),
            rebound_angle_deg: ut.atan2(-vn_end).to_degrees(),
            angular_velocity_rad_per_s: -w,
            tangential_rebound_velocity_m_per_s: ut,
            sliding_throughout: tr.sliding_throughout,
        });
        let curve = (opts.curve_points > 0).then(|| {
            sample_curves(
                scene,
                &self.segments,
                (t_contact, contact_time),
                opts.curve_points,
                !adaptive,
            )
        });
        ImpactResult {
            restitution,
            restitution_from_impulse,
            restitution_from_energies,
            contact_time_s: contact_time,
            max_force_n: tr.f_max,
            max_overlap_m: tr.s_max,
            permanent_overlap_m: permanent_overlap,
            dissipated_energy_j: ke0 - ke_end,
            impact_energy_j: ke0,
            rebound_velocity_m_per_s: -vn_end,
            tangential,
            history_after: (!is_viscous(scene)).then(|| ContactHistory::from_history(&self.sys.history)),
            flight: opts
                .flight
                .map(|req| super::flight::record(scene, req, t_contact, t, -vn_end, y[S])),
            curve,
            solver: SolverReport {
                method: self.method.name(),
                rtol: adaptive.then_some(opts.rtol),
                dt_s: (!adaptive).then_some(self.dt),
                events: self.stepper.config.events,
                steps: stats.steps,
                rejected_steps: stats.rejected_steps,
                rhs_evaluations: stats.rhs_evaluations,
                wall_time_s,
                outcome,
                end_reason,
                omega_dt: self.guard.omega_dt,
                stability_bound: self.guard.stability_bound,
                warnings: self.warnings,
                method_reason: String::new(),
            },
        }
    }
}

/// Absolute error scales of the state components (error control on scaled variables):
/// the request's rtol targets the results (e, t_c); each step's local error is held at
/// LOCAL_TOLERANCE_FACTOR·rtol of the component's scale (a pure scaled-absolute norm) so
/// that the errors accumulated over a contact stay within a few rtol.
fn error_scales<const D: usize>(scene: &ImpactScene, s_est: Real, rtol: Real) -> Vector<D> {
    let friction = scene.tangential.map_or(0.0, |t| t.friction);
    let f_est = scene.loading_force(s_est);
    let mut scales = [
        s_est,
        scene.normal_velocity(),
        s_est,
        (friction * f_est).max(1e-300),
        scene.velocity,
        scene.velocity / scene.radius,
    ];
    if scene.law.has_internal_variable() {
        scales[Z] = s_est;
    }
    let local_tol = LOCAL_TOLERANCE_FACTOR * rtol;
    Vector::<D>::from_fn(|i, _| local_tol * scales[i])
}

/// Whether the law's force depends on the rate or an internal variable.
fn is_viscous(scene: &ImpactScene) -> bool {
    scene.law.is_rate_dependent() || scene.law.has_internal_variable()
}

fn initial_step<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    y: &Vector<D>,
    f: &Vector<D>,
    order: u32,
    rtol: Real,
    atol: &Vector<D>,
    stats: &mut Stats,
) -> Real {
    let rms = |v: &Vector<D>| {
        let mut sum = 0.0;
        for i in 0..D {
            let sc = atol[i] + rtol * y[i].abs();
            sum += (v[i] / sc).powi(2);
        }
        (sum / D as Real).sqrt()
    };
    let d0 = rms(y);
    let d1 = rms(f);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 } else { 0.01 * d0 / d1 };
    let y1 = y + f * h0;
    let f1 = sys.rhs(h0, &y1);
    stats.rhs_evaluations += 1;
    let d2 = rms(&(f1 - f)) / h0;
    let dm = d1.max(d2);
    let h1 = if dm <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / dm).powf(1.0 / (order as Real + 1.0))
    };
    (100.0 * h0).min(h1)
}

/// What the stability guard found for a fixed step.
#[derive(Default)]
struct FixedStepGuard {
    unstable: bool,
    omega_dt: Option<Real>,
    stability_bound: Option<Real>,
}

/// The stability guard of a fixed step: refuse beyond the bound (or run and report
/// `unstable` when asked), warn below 20 steps per contact.
fn fixed_step_guard(
    scene: &ImpactScene,
    opts: &SolverOptions,
    method: Method,
    t_est: Real,
    dt: Real,
    warnings: &mut Vec<String>,
) -> Result<FixedStepGuard, ImpactError> {
    let est = stability_estimate(scene, method, dt);
    let mut guard = FixedStepGuard {
        unstable: false,
        omega_dt: Some(est.omega_dt),
        stability_bound: est.bound,
    };
    if !est.stable {
        let bound = est.bound.unwrap_or(0.0);
        let advice = match est.suggested_dt {
            Some(s) => format!(
                "use dt <= {s:.3e} s (estimated contact time / {:.0}), or on_unstable = \"run\" to see it fail",
                t_est / s
            ),
            None => "explicit Euler gains energy at every step on an oscillator: no step is stable; choose another method, or on_unstable = \"run\" to see it fail".into(),
        };
        if opts.on_unstable == OnUnstable::Refuse {
            return Err(ImpactError::Unstable {
                method: method.name(),
                omega_dt: est.omega_dt,
                bound,
                suggested_dt: est.suggested_dt,
                contact_time_over_dt: est.contact_time_over_dt,
                advice,
            });
        }
        guard.unstable = true;
        warnings.push(format!(
            "ω_max·dt = {:.3} exceeds the {} stability bound {bound:.3}: {advice}",
            est.omega_dt,
            method.name()
        ));
    }
    if est.contact_time_over_dt < 20.0 {
        warnings.push(format!(
            "only {:.1} steps per contact time: expect large errors",
            est.contact_time_over_dt
        ));
    }
    Ok(guard)
}

/// The checks behind a result's outcome.
struct Verdict {
    /// Beyond the stability bound, or energy created.
    unstable: bool,
    /// Kinetic energy grew beyond the tolerance.
    energy_drift: bool,
    /// Fewer than 20 fixed steps per contact.
    too_few_steps: bool,
    max_steps: u64,
    t_est: Real,
}

impl Verdict {
    /// The outcome for an end reason, with the warning that explains it.
    fn outcome(&self, end_reason: EndReason, warnings: &mut Vec<String>) -> Outcome {
        match end_reason {
            EndReason::BlowUp => {
                warnings.push("the solution blew up (non-finite state)".into());
                Outcome::Unstable
            }
            _ if self.unstable => Outcome::Unstable,
            EndReason::StepLimit => {
                warnings.push(format!("step limit of {} reached before separation", self.max_steps));
                Outcome::Inaccurate
            }
            EndReason::StepTooSmall => {
                warnings.push(format!(
                    "the adaptive step fell below {STEP_FLOOR:e} of the estimated contact time ({:.3e} s) before separation",
                    self.t_est
                ));
                Outcome::Inaccurate
            }
            EndReason::TimeLimit => {
                warnings.push("the wall-clock budget ran out before separation".into());
                Outcome::Inaccurate
            }
            EndReason::Captured => {
                if !warnings.iter().any(|w| w.contains("captured")) {
                    warnings.push(
                        "no separation within 1000 estimated contact times: the granule is captured (e = 0)".into(),
                    );
                }
                Outcome::Ok
            }
            EndReason::Separated if self.energy_drift || self.too_few_steps => Outcome::Inaccurate,
            EndReason::Separated => Outcome::Ok,
        }
    }
}

/// Whether the normal force depends on the overlap and the history only.
fn rate_independent_law(scene: &ImpactScene) -> bool {
    !scene.law.is_rate_dependent() && !scene.law.has_internal_variable()
}

/// A curve segment over an analytic end: cubic Hermite through the end states.
fn bridge<const D: usize>(sys: &ImpactSystem<'_, D>, t0: Real, h: Real, a: [Real; 2], b: [Real; 2]) -> Segment<D> {
    let mut y0 = Vector::<D>::zeros();
    let mut y1 = Vector::<D>::zeros();
    y0[S] = a[0];
    y0[V] = a[1];
    y1[S] = b[0];
    y1[V] = b[1];
    let hd0 = sys.rhs(t0, &y0) * h;
    let hd1 = sys.rhs(t0 + h, &y1) * h;
    Segment {
        t0,
        h,
        dense: Dense::Hermite { y0, hd0, y1, hd1 },
        phase: sys.phase,
        history: sys.history,
        slip: sys.slip,
    }
}

/// Branch switches at the end of a step when events are off (the DEM way), and the
/// Coulomb clip of the tangential spring.
fn step_end_switch<const D: usize>(sys: &mut ImpactSystem<'_, D>, y: &mut Vector<D>, friction: Real) -> Option<Event> {
    if D == 6 && sys.phase != Phase::Approach {
        let cap = friction * sys.normal_force(y).max(0.0);
        if y[TAU].abs() > cap {
            y[TAU] = y[TAU].signum() * cap;
        }
    }
    match sys.phase {
        Phase::Approach if y[S] >= 0.0 => Some(Event::ContactStart),
        Phase::Loading if y[V] <= 0.0 => Some(Event::MaxOverlap),
        Phase::Unloading if sys.event_value(Event::Separation, y) <= 0.0 => Some(Event::Separation),
        _ => None,
    }
}

/// Eq. (43) from the law's works: √(W_el/W_L) with the loading work to s_max and the
/// work released from s_max down to the separation overlap (closed forms where the law
/// has them, adaptive quadrature otherwise).
fn energy_restitution(scene: &ImpactScene, s_max: Real, s_sep: Real, unloading: &History) -> Real {
    let law = &scene.law;
    let w_l = law.closed_loading_work(s_max).unwrap_or_else(|| {
        let fl = |x: Real| law.force(&Kinematics::at(x), &History::default());
        match law.kink_overlap() {
            Some(k) if k < s_max => integrate(fl, 0.0, k, 1e-13, 0.0).value + integrate(fl, k, s_max, 1e-13, 0.0).value,
            _ => integrate(fl, 0.0, s_max, 1e-13, 0.0).value,
        }
    });
    let w_el = law.closed_released_work(unloading).unwrap_or_else(|| {
        let fu = |x: Real| law.force(&Kinematics::moving(x, -1.0), unloading);
        integrate(fu, s_sep.max(0.0), s_max, 1e-13, 0.0).value
    });
    (w_el / w_l).max(0.0).sqrt()
}

/// The curves at `n` equally spaced times from the recorded steps' dense outputs, with the
/// forces the equations of motion used (`clip_stick` as in the integration).
fn sample_curves<const D: usize>(
    scene: &ImpactScene,
    segments: &[Segment<D>],
    (t0, tc): (Real, Real),
    n: usize,
    clip_stick: bool,
) -> Curves {
    let mut sys = ImpactSystem::<D>::new(scene, Phase::Loading, 0.0);
    sys.clip_stick = clip_stick;
    let mut c = Curves {
        tangential_force_n: (D == 6).then(Vec::new),
        ..Default::default()
    };
    if segments.is_empty() {
        return c;
    }
    for i in 0..n {
        let t = t0 + if n > 1 { tc * i as Real / (n - 1) as Real } else { 0.0 };
        let k = segments.partition_point(|sg| sg.t0 <= t).saturating_sub(1);
        let sg = &segments[k];
        let theta = ((t - sg.t0) / sg.h).clamp(0.0, 1.0);
        let y = sg.dense.eval(theta);
        sys.phase = sg.phase;
        sys.history = sg.history;
        sys.slip = sg.slip;
        let fn_ = sys.normal_force(&y);
        c.time_s.push(t - t0);
        c.overlap_m.push(y[S]);
        c.force_n.push(fn_);
        if let Some(ft) = c.tangential_force_n.as_mut() {
            ft.push(sys.tangential_force(&y, fn_));
        }
    }
    c
}
