//! The integration loop: steps, step-size control, event location with restart,
//! branch switches, and the results with their diagnostics.

use super::analytic_ends;
use super::energy_quadrature;
use super::guard::stability_estimate;
use super::options::{MethodChoice, OnUnstable, SolverOptions};
use super::result::{ContactHistory, Curves, EndReason, ImpactResult, Outcome, SolverReport, TangentialResult};
use super::scene::ImpactScene;
use super::system::{Event, ImpactSystem, Phase, S, TAU, U, V, W, Z, internal};
use crate::contact::tangential::SlipState;
use crate::contact::{History, Kinematics, NormalLaw};
use crate::numerics::ode::{Dense, Limit, Method, OdeSystem, Stats, StepOutcome, Stepper, StepperConfig, Vector};
use crate::numerics::quadrature::integrate;
use crate::numerics::roots::golden_max;
use std::time::Instant;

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
        omega_dt: f64,
        /// The method's bound.
        bound: f64,
        /// Largest recommended step, s (None for explicit Euler, which has no stable step).
        suggested_dt: Option<f64>,
        /// Estimated contact time / dt.
        contact_time_over_dt: f64,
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
        value: f64,
        /// Allowed range.
        allowed: String,
    },
}

/// Largest first step after contact start, as a fraction of the estimated contact time.
/// Contact forces like s^{3/2} have a derivative singularity at s = 0 that embedded
/// error estimates underestimate; starting small and letting the controller grow the
/// step (up to ×10 a step) costs about six steps and removes the dominant global error.
const FIRST_STEP_FRACTION: f64 = 1e-6;

/// First step of a contact whose force is smooth at the contact point (linear viscous
/// laws), as a fraction of the estimated contact time.
const SMOOTH_FIRST_STEP_FRACTION: f64 = 1e-1;

/// Local error per step relative to the requested tolerance (see `run`).
const LOCAL_TOLERANCE_FACTOR: f64 = 0.25;

/// Where an approach to the analytic end aims, as a fraction of its threshold gap: just
/// past the threshold, as far from the contact point (and its singularity) as possible.
pub(crate) const LANDING_GAP: f64 = 0.8;

/// Largest step growth per accepted step (Hairer's DOP853 uses 6).
const GROWTH_LIMIT: f64 = 6.0;

/// Smallest step relative to the estimated contact time; a step below it ends the
/// integration (`step-too-small`) instead of creeping on.
const STEP_FLOOR: f64 = 1e-14;

/// A recorded step for curve sampling.
struct Segment<const D: usize> {
    t0: f64,
    h: f64,
    dense: Dense<D>,
    phase: Phase,
    history: History,
    slip: SlipState,
}

/// Simulate one impact with the method of the options (`auto`: energy-quadrature where it
/// applies, DOP853 otherwise; the result's `solver.method` and `solver.method_reason` say
/// which ran and why).
pub fn simulate(scene: &ImpactScene, opts: &SolverOptions) -> Result<ImpactResult, ImpactError> {
    super::validity::check_energy(scene).map_err(ImpactError::OutOfValidity)?;
    let (method, reason) = match opts.method {
        MethodChoice::Auto => match energy_quadrature::not_applicable(scene) {
            None => (
                MethodChoice::EnergyQuadrature,
                "auto: a normal impact of a rate-independent law is solved exactly from the energy balance of each branch (error below 1e-12, independent of rtol)".to_string(),
            ),
            Some(why) => (
                MethodChoice::Integrate(Method::Dop853),
                format!("auto: dop853 at the requested rtol, since energy-quadrature does not apply ({why})"),
            ),
        },
        m => (m, "as requested".to_string()),
    };
    let mut result = match method {
        MethodChoice::EnergyQuadrature => energy_quadrature::solve(scene, opts)?,
        MethodChoice::Integrate(m) => {
            super::validity::check_strain(scene, scene.rough_max_overlap()).map_err(ImpactError::OutOfValidity)?;
            integrate_in_time(
                scene,
                &SolverOptions {
                    method: m.into(),
                    ..*opts
                },
                m,
            )?
        }
        MethodChoice::Auto => unreachable!("auto is resolved above"),
    };
    result.solver.method_reason = reason;
    let validity = super::validity::check_strain(scene, result.max_overlap_m).unwrap_or_default();
    result.solver.warnings.extend(validity);
    Ok(result)
}

fn integrate_in_time(scene: &ImpactScene, opts: &SolverOptions, method: Method) -> Result<ImpactResult, ImpactError> {
    if method.is_adaptive() && !(opts.rtol >= 1e-14 && opts.rtol <= 0.1) {
        return Err(ImpactError::InvalidOption {
            parameter: "rtol",
            value: opts.rtol,
            allowed: "[1e-14, 0.1]".into(),
        });
    }
    if let Some(dt) = opts.dt
        && !(dt.is_finite() && dt > 0.0)
    {
        return Err(ImpactError::InvalidOption {
            parameter: "dt_s",
            value: dt,
            allowed: "a finite number > 0".into(),
        });
    }
    if scene.is_oblique() {
        run::<6>(scene, opts, method)
    } else if scene.law.has_internal_variable() {
        run::<3>(scene, opts, method)
    } else {
        run::<2>(scene, opts, method)
    }
}

fn initial_step<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    y: &Vector<D>,
    f: &Vector<D>,
    order: u32,
    rtol: f64,
    atol: &Vector<D>,
    stats: &mut Stats,
) -> f64 {
    let rms = |v: &Vector<D>| {
        let mut sum = 0.0;
        for i in 0..D {
            let sc = atol[i] + rtol * y[i].abs();
            sum += (v[i] / sc).powi(2);
        }
        (sum / D as f64).sqrt()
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
        (0.01 / dm).powf(1.0 / (order as f64 + 1.0))
    };
    (100.0 * h0).min(h1)
}

/// What the stability guard found for a fixed step.
#[derive(Default)]
struct FixedStepGuard {
    unstable: bool,
    omega_dt: Option<f64>,
    stability_bound: Option<f64>,
}

/// The stability guard of a fixed step: refuse beyond the bound (or run and report
/// `unstable` when asked), warn below 20 steps per contact.
fn fixed_step_guard(
    scene: &ImpactScene,
    opts: &SolverOptions,
    method: Method,
    t_est: f64,
    dt: f64,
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

fn run<const D: usize>(scene: &ImpactScene, opts: &SolverOptions, method: Method) -> Result<ImpactResult, ImpactError> {
    let clock = Instant::now();
    let adaptive = method.is_adaptive();
    let events = adaptive || opts.events;
    let law = scene.law;
    let m = scene.mass;
    let vn0 = scene.normal_velocity();
    let vt0 = scene.tangential_velocity();
    let s_est = scene.rough_max_overlap();
    let t_est = 3.0 * s_est / vn0;
    let f_est = scene.loading_force(s_est);
    let dt = opts.dt.unwrap_or(t_est / 100.0);
    let mut warnings = Vec::new();
    let guard = if adaptive {
        FixedStepGuard::default()
    } else {
        fixed_step_guard(scene, opts, method, t_est, dt, &mut warnings)?
    };

    // Error scales of the state components (error control on scaled variables).
    let friction = scene.tangential.map_or(0.0, |t| t.friction);
    let mut scales = [
        s_est,
        vn0,
        s_est,
        (friction * f_est).max(1e-300),
        scene.velocity,
        scene.velocity / scene.radius,
    ];
    if law.has_internal_variable() {
        scales[Z] = s_est;
    }
    // The request's rtol targets the results (e, t_c); each step's local error is held
    // at LOCAL_TOLERANCE_FACTOR·rtol of the component's scale (a pure scaled-absolute
    // norm) so that the errors accumulated over a contact stay within a few rtol.
    let local_tol = LOCAL_TOLERANCE_FACTOR * opts.rtol;
    let atol = Vector::<D>::from_fn(|i, _| local_tol * scales[i]);

    // A contact loaded before starts at its permanent overlap s_p0 (the dent).
    let s0 = scene.initial_history.plastic_overlap;
    let virgin = scene.initial_history == History::default();
    let g = scene.normal_gravity;
    let mut y = Vector::<D>::zeros();
    y[S] = s0 - scene.initial_gap;
    y[V] = vn0;
    if D == 6 {
        y[U] = vt0;
        // internal ω: contact-point velocity u + Rω; the scene's spin is positive rolling
        y[W] = -scene.spin;
    }
    let start_phase = if scene.initial_gap > 0.0 {
        Phase::Approach
    } else {
        Phase::Loading
    };
    let mut sys = ImpactSystem::<D>::new(scene, start_phase, 1e-7 * t_est);
    sys.history = scene.initial_history;
    sys.contact_overlap = s0;
    let mut sliding_throughout = false;
    if D == 6 && start_phase == Phase::Loading {
        sys.slip = sys.initial_slip_state(&y);
        sliding_throughout = matches!(sys.slip, SlipState::Slip(_));
    }
    // Analytic ends for rate-independent normal impacts of a virgin contact, with or
    // without gravity and a starting gap (see `analytic_ends`).
    let mut analytic = D == 2 && events && rate_independent_law(scene);
    let mut t = 0.0;
    let mut segments: Vec<Segment<D>> = Vec::new();
    let keep_curves = opts.curve_points > 0;
    let mut t_contact = if start_phase == Phase::Approach { f64::NAN } else { 0.0 };
    let mut v_contact = if start_phase == Phase::Approach { f64::NAN } else { vn0 };
    if analytic {
        let (t_app, v_c) = analytic_ends::approach(scene.initial_gap, vn0, g);
        // the first kink above the start: the yield point, or an earlier maximum
        let kink = [law.kink_overlap(), Some(scene.initial_history.max_overlap)]
            .into_iter()
            .flatten()
            .filter(|&k| k > s0)
            .fold(f64::INFINITY, f64::min);
        let x = (analytic_ends::END_FRACTION * s_est).min(0.5 * (kink - s0));
        if let Some((t_start, v_start)) = analytic_ends::start(&law, &scene.initial_history, s0, m, v_c, x, g) {
            if keep_curves {
                segments.push(bridge(&sys, t_app, t_start, [s0, v_c], [s0 + x, v_start]));
            }
            sys.phase = Phase::Loading;
            t_contact = t_app;
            v_contact = v_c;
            t = t_app + t_start;
            y[S] = s0 + x;
            y[V] = v_start;
        } else {
            analytic = false;
        }
    }
    let viscous = law.is_rate_dependent() || law.has_internal_variable();
    // Power-law contact forces are singular at the contact point (start small there);
    // a viscous law's start is smooth and takes a sizeable first step.
    let first_step = if analytic {
        0.5 * (t - t_contact)
    } else if viscous && law.continues_past_separation() {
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
    let t_limit = t_contact.max(0.0)
        + 1000.0 * t_est
        + if scene.initial_gap > 0.0 {
            4.0 * scene.initial_gap / vn0
        } else {
            0.0
        };
    let mut s_max = 0.0f64;
    let mut f_max = 0.0f64;
    let mut v_at_max = f64::NAN;
    let mut t_at_max = f64::NAN;
    let end_reason;

    loop {
        if stepper.t > t_limit {
            end_reason = EndReason::Captured;
            break;
        }
        let y_start = stepper.y;
        let (t0, h_taken, mut event) = match stepper.step(&sys) {
            StepOutcome::Limit(limit) => {
                end_reason = match limit {
                    Limit::Steps => EndReason::StepLimit,
                    Limit::Time => EndReason::TimeLimit,
                    Limit::StepTooSmall => EndReason::StepTooSmall,
                    Limit::BlowUp => EndReason::BlowUp,
                };
                break;
            }
            StepOutcome::Accepted { t0, h } => (t0, h, None),
            StepOutcome::Event { event, t0, h } => (t0, h, Some(event)),
        };
        if viscous && sys.phase != Phase::Approach {
            // The force of a viscous law peaks inside a step, before the maximum overlap:
            // locate the peak on the dense output where dF/dt changes sign.
            if sys.normal_force_rate(&y_start) > 0.0
                && sys.normal_force_rate(&stepper.y) <= 0.0
                && let Some((d, h_full)) = stepper.dense(&sys)
            {
                let (_, peak) = golden_max(|th| sys.normal_force(&d.eval(th)), 0.0, h_taken / h_full, 1e-10);
                f_max = f_max.max(peak);
            }
        }
        if keep_curves
            && sys.phase != Phase::Approach
            && let Some((d, h_full)) = stepper.dense(&sys)
        {
            segments.push(Segment {
                t0,
                h: h_full,
                dense: d.clone(),
                phase: sys.phase,
                history: sys.history,
                slip: sys.slip,
            });
        }
        let mut y = stepper.y;
        let t = stepper.t;
        if sys.phase != Phase::Approach {
            s_max = s_max.max(y[S]);
            f_max = f_max.max(sys.normal_force(&y));
        }
        if !events {
            let before = y;
            event = step_end_switch(&mut sys, &mut y, friction);
            if event.is_none() && y != before {
                stepper.y = y;
                stepper.restart(&sys);
            }
        }
        if let Some(ev) = event {
            match ev {
                Event::ContactStart => {
                    sys.phase = Phase::Loading;
                    t_contact = t;
                    v_contact = y[V];
                    y[S] = y[S].max(s0);
                    stepper.h = stepper.h.min(FIRST_STEP_FRACTION * t_est);
                    if D == 6 {
                        sys.slip = sys.initial_slip_state(&y);
                        sliding_throughout = matches!(sys.slip, SlipState::Slip(_));
                    }
                }
                Event::MaxOverlap => {
                    v_at_max = y[V];
                    t_at_max = t;
                    s_max = s_max.max(y[S]);
                    let mut hist = scene.initial_history;
                    law.advance(
                        &Kinematics {
                            overlap: s_max,
                            rate: -0.0,
                            internal: internal(&y),
                        },
                        &mut hist,
                    );
                    sys.history = hist;
                    sys.phase = Phase::Unloading;
                    f_max = f_max.max(sys.normal_force(&y));
                    if sys.event_value(Event::Separation, &y) <= 0.0 {
                        // no elastic recovery (rigid-plastic unloading): the granule stays
                        warnings.push("the unloading curve has no elastic recovery: the granule stops on the target at the maximum overlap (captured, e = 0)".into());
                        end_reason = EndReason::Captured;
                        break;
                    }
                    if analytic {
                        sys.end_gap = analytic_ends::END_FRACTION * (s_max - sys.history.plastic_overlap);
                    }
                }
                Event::Separation => {
                    end_reason = EndReason::Separated;
                    break;
                }
                Event::NearSeparation => {
                    let gap = sys.event_value(Event::Separation, &y);
                    let Some((dt_end, v_sep)) = analytic_ends::finish(&law, &sys.history, m, y[S], gap, y[V], g) else {
                        // Not a power law there: integrate the rest numerically.
                        sys.end_gap = 0.0;
                        stepper.restart(&sys);
                        continue;
                    };
                    let s_sep = y[S] - gap;
                    if keep_curves {
                        segments.push(bridge(&sys, t, dt_end, [y[S], y[V]], [s_sep, v_sep]));
                    }
                    stepper.t = t + dt_end;
                    y[S] = s_sep;
                    y[V] = v_sep;
                    stepper.y = y;
                    end_reason = EndReason::Separated;
                    break;
                }
                Event::StickToSlip => sys.slip = SlipState::Slip(y[TAU].signum()),
                Event::SlipToStick => {
                    if let SlipState::Slip(sigma) = sys.slip {
                        let fn_ = sys.normal_force(&y);
                        y[TAU] = sigma * friction * fn_;
                    }
                    sys.slip = SlipState::Stick;
                    sliding_throughout = false;
                }
            }
            stepper.y = y;
            stepper.restart(&sys);
        }
        if adaptive && sys.phase == Phase::Unloading && sys.end_gap > 0.0 && y[V] < 0.0 {
            // Land the approach to the analytic end between its threshold and separation,
            // where the force is still smooth, instead of overshooting into the kink.
            let gap = sys.event_value(Event::Separation, &y);
            let landing = (gap - LANDING_GAP * sys.end_gap) / -y[V];
            if landing > 0.0 {
                stepper.h = stepper.h.min(landing);
            }
        }
    }
    let (t, y, stats) = (stepper.t, stepper.y, stepper.stats);
    let wall_time_s = clock.elapsed().as_secs_f64();

    // Results.
    let t_contact = if t_contact.is_nan() { t } else { t_contact };
    let contact_time = t - t_contact;
    let separated = end_reason == EndReason::Separated;
    let vn_end = y[V];
    let v_contact = if v_contact.is_nan() { vn0 } else { v_contact };
    let restitution = if separated { (-vn_end / v_contact).max(0.0) } else { 0.0 };
    if v_at_max.is_nan() {
        v_at_max = 0.0;
        t_at_max = t;
    }
    // Impulses of the contact force on each branch: m Δv + m g Δt.
    let restitution_from_impulse = if separated {
        (v_at_max - vn_end + g * (t - t_at_max)) / (v_contact - v_at_max + g * (t_at_max - t_contact))
    } else {
        0.0
    };
    let (ut, w) = if D == 6 { (y[U], y[W]) } else { (vt0, 0.0) };
    let ke0 = 0.5 * m * (v_contact * v_contact + vt0 * vt0) + 0.5 * scene.inertia() * scene.spin * scene.spin;
    // the work of gravity over the contact belongs to the energy available
    let ke0 = ke0 + m * g * (y[S] - s0).max(0.0);
    let ke_end = 0.5 * m * (vn_end * vn_end + ut * ut) + 0.5 * scene.inertia() * w * w;
    let restitution_from_energies = if separated && rate_independent_law(scene) && D < 6 && g == 0.0 && virgin {
        energy_restitution(scene, s_max, y[S], &sys.history)
    } else {
        (ke_end / ke0).sqrt()
    };
    let permanent_overlap = if law.has_internal_variable() {
        internal(&y)
    } else {
        law.permanent_overlap(&sys.history)
    };
    // Energy checks (no built-in law can create energy).
    let mut unstable_energy = false;
    let gain = (ke_end - ke0) / ke0;
    let energy_tol = if adaptive { (100.0 * opts.rtol).max(1e-12) } else { 1e-6 };
    if !law.can_create_energy() && gain > energy_tol {
        warnings.push(format!(
            "the kinetic energy grew by {:.3e} % although {} cannot create energy",
            100.0 * gain,
            law.name()
        ));
        if gain > 1e-2 {
            unstable_energy = true;
        }
    }
    let verdict = Verdict {
        unstable: guard.unstable || unstable_energy,
        energy_drift: gain > energy_tol,
        too_few_steps: !adaptive && contact_time / dt < 20.0,
        max_steps: opts.max_steps,
        t_est,
    };
    let outcome = verdict.outcome(end_reason, &mut warnings);
    let tangential = (D == 6).then(|| TangentialResult {
        tangential_restitution: (vt0 != 0.0).then(|| ut / vt0),
        rebound_angle_deg: ut.atan2(-vn_end).to_degrees(),
        angular_velocity_rad_per_s: -w,
        tangential_rebound_velocity_m_per_s: ut,
        sliding_throughout,
    });
    let curve = keep_curves.then(|| sample_curves(scene, &segments, t_contact, contact_time, opts.curve_points));
    Ok(ImpactResult {
        restitution,
        restitution_from_impulse,
        restitution_from_energies,
        contact_time_s: contact_time,
        max_force_n: f_max,
        max_overlap_m: s_max,
        permanent_overlap_m: permanent_overlap,
        dissipated_energy_j: ke0 - ke_end,
        impact_energy_j: ke0,
        rebound_velocity_m_per_s: -vn_end,
        tangential,
        history_after: (!viscous).then(|| ContactHistory::from_history(&sys.history)),
        flight: opts
            .flight
            .map(|req| super::flight::record(scene, req, t_contact, t, -vn_end, y[S])),
        curve,
        solver: SolverReport {
            method: method.name(),
            rtol: adaptive.then_some(opts.rtol),
            dt_s: (!adaptive).then_some(dt),
            events,
            steps: stats.steps,
            rejected_steps: stats.rejected_steps,
            rhs_evaluations: stats.rhs_evaluations,
            wall_time_s,
            outcome,
            end_reason,
            omega_dt: guard.omega_dt,
            stability_bound: guard.stability_bound,
            warnings,
            method_reason: String::new(),
        },
    })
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
    t_est: f64,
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
fn bridge<const D: usize>(sys: &ImpactSystem<'_, D>, t0: f64, h: f64, a: [f64; 2], b: [f64; 2]) -> Segment<D> {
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
fn step_end_switch<const D: usize>(sys: &mut ImpactSystem<'_, D>, y: &mut Vector<D>, friction: f64) -> Option<Event> {
    if D == 6 && sys.phase != Phase::Approach {
        let cap = friction * sys.normal_force(y);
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
fn energy_restitution(scene: &ImpactScene, s_max: f64, s_sep: f64, unloading: &History) -> f64 {
    let law = &scene.law;
    let w_l = law.closed_loading_work(s_max).unwrap_or_else(|| {
        let fl = |x: f64| law.force(&Kinematics::at(x), &History::default());
        match law.kink_overlap() {
            Some(k) if k < s_max => integrate(fl, 0.0, k, 1e-13, 0.0).value + integrate(fl, k, s_max, 1e-13, 0.0).value,
            _ => integrate(fl, 0.0, s_max, 1e-13, 0.0).value,
        }
    });
    let w_el = law.closed_released_work(unloading).unwrap_or_else(|| {
        let fu = |x: f64| law.force(&Kinematics::moving(x, -1.0), unloading);
        integrate(fu, s_sep.max(0.0), s_max, 1e-13, 0.0).value
    });
    (w_el / w_l).max(0.0).sqrt()
}

fn sample_curves<const D: usize>(scene: &ImpactScene, segments: &[Segment<D>], t0: f64, tc: f64, n: usize) -> Curves {
    let mut sys = ImpactSystem::<D>::new(scene, Phase::Loading, 0.0);
    let mut c = Curves {
        tangential_force_n: (D == 6).then(Vec::new),
        ..Default::default()
    };
    if segments.is_empty() {
        return c;
    }
    for i in 0..n {
        let t = t0 + if n > 1 { tc * i as f64 / (n - 1) as f64 } else { 0.0 };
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
