//! One compression test: the punch follows the program, the granule's two contacts in
//! series carry the force (Eqs. 10–11), the frame is in series with them. At 0.02 mm/s
//! inertia is negligible, so each sample solves force equilibrium along the path
//! (x = s + F(s)/k_frame) instead of an ODE.

use super::hardening::{Cycle, Hardening};
use super::machine::{Breakage, Machine, Sensor};
use super::program::{Control, ExecutedStep, Pretest, Step, Until};
use super::result::{CompressionResult, Curve, CycleRow, EndReason, Event, EventKind, Summary};
use crate::contact::{AnyLaw, Compressed, History, Kinematics, NormalLaw};
use crate::impact::validity::{MAX_STRAIN, WARN_STRAIN};
use crate::math::Real;
use crate::numerics::roots::brent;

/// A granule on the rig.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Specimen {
    /// Point law of each contact (granule against a plate), with the plates' E*.
    pub law: AnyLaw,
    /// Diameter d1, m.
    pub diameter: Real,
    /// Mass m1, kg.
    pub mass: Real,
    /// Cyclic hardening (Eqs. 54–60), if the granule hardens.
    pub hardening: Option<Hardening>,
}

/// Why a test could not be run.
#[derive(Clone, Debug, PartialEq)]
pub struct TooLarge {
    /// Estimated samples.
    pub samples: Real,
    /// The limit.
    pub limit: Real,
}

/// Largest number of samples of one test.
pub const MAX_SAMPLES: Real = 2.0e6;

/// The machine's state along the test.
struct State {
    /// Time since the trigger, s.
    t: Real,
    /// Punch displacement (granule + frame), m.
    x: Real,
    /// Granule displacement (total of both contacts), m.
    s: Real,
    /// True force, N.
    f: Real,
    /// Contact history (per contact).
    h: History,
    /// Whether the granule has broken.
    broken: bool,
    /// Time of the breakage, s.
    t_break: Real,
}

/// Drives one test.
struct Rig<'a> {
    law: Compressed<AnyLaw>,
    machine: &'a Machine,
    breakage: &'a Breakage,
    sensor: Sensor,
    st: State,
    curve: Curve,
    events: Vec<Event>,
    cycles: Vec<CycleRow>,
    open_cycle: Option<CycleRow>,
    peak_reading: Real,
    armed: bool,
    yielded: bool,
    x_max: Real,
    /// Largest granule displacement reached, m.
    s_max: Real,
    summary: Summary,
    step_index: Vec<usize>,
    samples: u64,
    /// Whether samples are recorded (not during the pretest).
    recording: bool,
    hardening: Option<Hardening>,
    /// The hardening cycle under way (cycle ≥ 2 at an amplitude).
    cycle: Option<Cycle>,
    /// Shift of the law's curve by the plastic displacement of the hardening cycles, m.
    shift: Real,
    /// Largest force of the contact so far, N.
    f_hist: Real,
    /// First-cycle plastic displacement at the current amplitude, m.
    s_pl1: Real,
    /// Cycles completed at the current amplitude.
    z: u32,
    /// A full unload just ended: the next load starts a hardening cycle.
    reload_pending: bool,
    /// How the result may be wrong.
    warnings: Vec<String>,
    /// Whether the pretest's approach is under way.
    in_pretest: bool,
    /// Work on the granule during the pretest (before the first cycle), J.
    pretest_work: Real,

    deadline: Option<std::time::Instant>,
}

/// Stop reasons inside a step.
enum StepEnd {
    Done,
    Test((EndReason, String)),
}

/// Run a program (expanded) on a specimen.
pub fn run(
    spec: &Specimen,
    pretest: Option<Pretest>,
    steps: &[ExecutedStep],
    machine: &Machine,
    breakage: &Breakage,
    deadline: Option<std::time::Instant>,
) -> CompressionResult {
    let clock = std::time::Instant::now();
    let mut rig = Rig {
        law: Compressed(spec.law),
        machine,
        breakage,
        sensor: Sensor::new(machine),
        st: State {
            t: 0.0,
            x: 0.0,
            s: 0.0,
            f: 0.0,
            h: History::default(),
            broken: false,
            t_break: 0.0,
        },
        curve: Curve::default(),
        events: Vec::new(),
        cycles: Vec::new(),
        open_cycle: None,
        peak_reading: 0.0,
        armed: false,
        yielded: false,
        x_max: 0.5 * spec.diameter,
        s_max: 0.0,
        summary: Summary::default(),
        step_index: Vec::new(),
        samples: 0,
        recording: true,
        hardening: spec.hardening,
        cycle: None,
        shift: 0.0,
        f_hist: 0.0,
        s_pl1: 0.0,
        z: 0,
        reload_pending: false,
        warnings: Vec::new(),
        in_pretest: false,
        pretest_work: 0.0,
        deadline,
    };
    if pretest.is_none() {
        rig.sample();
    }
    let mut end = (
        EndReason::ProgramComplete,
        "every step of the program ran to its end criterion".to_string(),
    );
    if let Some(p) = pretest {
        rig.recording = false;
        rig.in_pretest = true;
        let e = rig.load_position(p.speed, Until::Force(p.trigger_force));
        rig.in_pretest = false;
        // a granule broken during the approach started the recording at its breakage
        if !rig.recording {
            rig.recording = true;
            rig.st.t = 0.0;
            rig.sample();
        }
        if let StepEnd::Test(mut e) = e {
            if let (true, Some(fb)) = (rig.st.broken, breakage.force) {
                e.1 = format!(
                    "the granule broke during the pretest, at {} N below the trigger force of {} N (recording started at the breakage); {}",
                    crate::math::readable(fb),
                    crate::math::readable(p.trigger_force),
                    e.1
                );
            }
            end = e;
        }
    }
    for es in steps.iter().take_while(|_| end.0 == EndReason::ProgramComplete) {
        rig.step_index = es.path.clone();
        match rig.execute(&es.step) {
            StepEnd::Done => {}
            StepEnd::Test(e) => {
                end = e;
                break;
            }
        }
    }
    rig.close_cycle();
    rig.warn_strain(spec);
    rig.summary.max_force_n = rig.curve.force_n.iter().copied().fold(0.0, Real::max);
    rig.summary.max_contact_diameter_m = rig.law.contact_diameter(rig.s_max);
    CompressionResult {
        end_reason: end.0,
        end_detail: end.1,
        curve: rig.curve,
        events: rig.events,
        cycles: rig.cycles,
        summary: rig.summary,
        warnings: rig.warnings,
        samples: rig.samples,
        wall_time_s: clock.elapsed().as_secs_f64(),
    }
}

impl Rig<'_> {
    /// A warning where the largest displacement leaves the law's small-strain range:
    /// each contact pressed by s/2 against the radius d/2, above [`WARN_STRAIN`].
    fn warn_strain(&mut self, spec: &Specimen) {
        let strain = self.s_max / spec.diameter;
        if strain > WARN_STRAIN {
            self.warnings.push(format!(
                "the largest displacement, {} m, presses each contact by s/R = {} of the granule radius, above {WARN_STRAIN}: the small-strain {} law is used beyond its range of validity (warned above {WARN_STRAIN}, refused above {MAX_STRAIN})",
                crate::math::readable(self.s_max),
                crate::math::readable(strain),
                spec.law.name()
            ));
        }
    }

    fn dt(&self) -> Real {
        1.0 / self.machine.sampling_hz
    }

    fn compliance(&self) -> Real {
        self.machine.frame_stiffness.map_or(0.0, |k| 1.0 / k)
    }

    /// Force of the granule at displacement s on the current history (true force).
    fn force_at(&self, s: Real, rate: Real) -> Real {
        if self.st.broken {
            return 0.0;
        }
        match (self.hardening, &self.cycle) {
            (Some(h), Some(c)) => h.force(c, s),
            _ => self.law.force(&Kinematics::moving(s - self.shift, rate), &self.st.h),
        }
    }

    /// Permanent displacement of the contact now, m.
    fn permanent(&self) -> Real {
        match &self.cycle {
            Some(c) => Hardening::permanent(c),
            None => self.law.permanent_overlap(&self.st.h) + self.shift,
        }
    }

    /// Granule displacement for a punch displacement x: x = s + F(s)/k_frame.
    fn solve_position(&self, x: Real, rate: Real) -> Real {
        let c = self.compliance();
        if c == 0.0 || self.st.broken {
            return x;
        }
        let g = |s: Real| s + self.force_at(s, rate) * c - x;
        let lo = (x - 2.0 * (self.st.f.max(1.0) * c + (x - self.st.x).abs())).min(self.st.s) - 1e-12;
        brent(g, lo, x, 1e-15 * x.abs().max(1e-9)).map_or(x, |r| r.x)
    }

    /// Granule displacement where the force equals `f` on the branch of `rate`.
    fn solve_force(&self, f: Real, rate: Real) -> Option<Real> {
        let lo = self.permanent().min(self.st.s);
        let g = |s: Real| self.force_at(s, rate) - f;
        let mut hi = self.st.s.max(lo) + 1e-9;
        let mut n = 0;
        while g(hi) < 0.0 {
            hi = lo + 2.0 * (hi - lo);
            n += 1;
            if n > 80 || hi > self.x_max * 4.0 {
                return None;
            }
        }
        brent(g, lo, hi, 1e-15 * hi).map(|r| r.x)
    }

    /// Move to (x, s) at time t, update the history, record a sample.
    fn move_to(&mut self, t: Real, x: Real, s: Real, rate: Real) {
        let f_before = self.st.f;
        let s_before = self.st.s;
        // the fragments of a broken granule: the fall to the residual force
        let mut f = if self.st.broken {
            self.breakage.after_break(t - self.st.t_break)
        } else {
            self.force_at(s, rate)
        };
        if let (Some(h), Some(c)) = (self.hardening, self.cycle)
            && c.top.is_none()
            && f > self.f_hist * (1.0 + 1e-9)
        {
            // beyond the contact's largest force: plastic flow resumes on the law's
            // loading curve, shifted by the plastic displacement of the cycles
            let s_star = h.loading_displacement(&c, self.f_hist);
            self.shift = s_star - self.law.max_displacement(&self.st.h);
            self.cycle = None;
            f = self.force_at(s, rate);
        }
        if self.cycle.is_none() {
            self.law
                .advance(&Kinematics::moving(s - self.shift, rate), &mut self.st.h);
        }
        self.f_hist = self.f_hist.max(f);
        self.st.t = t;
        self.st.x = x;
        self.st.s = s;
        self.st.f = f;
        // work on the granule (trapezoid along its displacement); the fragments of a
        // broken granule take none
        let dw = if self.st.broken {
            0.0
        } else {
            0.5 * (f + f_before) * (s - s_before)
        };
        if self.in_pretest {
            self.pretest_work += dw;
        }
        if let Some(c) = self.open_cycle.as_mut() {
            if dw > 0.0 {
                c.loading_work_j += dw;
            } else {
                c.elastic_work_j -= dw;
            }
            c.max_force_n = c.max_force_n.max(f);
            c.max_displacement_m = c.max_displacement_m.max(s);
        }
        if s > self.s_max && !self.st.broken {
            self.s_max = s;
        }
        if !self.yielded
            && let Some(k) = self.law.kink_overlap()
            && s >= k
            && s_before < k
        {
            self.yielded = true;
            let fk = self.law.force(&Kinematics::at(k), &History::default());
            self.summary.yield_force_n = Some(fk);
            self.summary.yield_displacement_m = Some(k);
            self.event(EventKind::Yield, t, k, fk);
        }
        self.sample();
    }

    fn position_limit(&self) -> (EndReason, String) {
        (
            EndReason::PositionLimit,
            format!(
                "the punch reached the rig's largest displacement, {} m (half the granule diameter), before the step's end criterion",
                crate::math::readable(self.x_max)
            ),
        )
    }

    /// The sample limit, the deadline, or a shutdown.
    fn over_budget(&self) -> Option<(EndReason, String)> {
        if self.samples as Real > MAX_SAMPLES {
            return Some((
                EndReason::Aborted,
                format!("the sample limit of {MAX_SAMPLES:e} was reached"),
            ));
        }
        if self.samples.is_multiple_of(1024)
            && (crate::numerics::budget::cancelled() || self.deadline.is_some_and(|d| std::time::Instant::now() >= d))
        {
            return Some((EndReason::Aborted, "the wall-clock budget ran out".into()));
        }
        None
    }

    fn sample(&mut self) {
        if !self.recording {
            return;
        }
        let reading = self.sensor.read(self.st.f);
        self.curve.time_s.push(self.st.t);
        self.curve.displacement_m.push(self.st.x);
        self.curve.force_n.push(reading);
        self.samples += 1;
        self.peak_reading = self.peak_reading.max(reading);
        if self.peak_reading > self.breakage.activation_force {
            self.armed = true;
        }
    }

    fn event(&mut self, kind: EventKind, t: Real, s: Real, f: Real) {
        self.events.push(Event {
            kind,
            time_s: t,
            displacement_m: s,
            force_n: f,
            step_index: self.step_index.clone(),
        });
    }

    fn open_cycle_if_none(&mut self) {
        if self.open_cycle.is_none() {
            self.open_cycle = Some(CycleRow {
                index: self.cycles.len() as u32 + 1,
                ..Default::default()
            });
        }
    }

    fn close_cycle(&mut self) {
        if let Some(mut c) = self.open_cycle.take() {
            c.dissipated_work_j = c.loading_work_j - c.elastic_work_j;
            c.max_contact_diameter_m = self.law.contact_diameter(c.max_displacement_m);
            c.equivalent_restitution = if c.loading_work_j > 0.0 {
                (c.elastic_work_j / c.loading_work_j).max(0.0).sqrt()
            } else {
                0.0
            };
            let permanent = self.permanent();
            let before = self.cycles.last().map_or(0.0, |p| p.accumulated_plastic_displacement_m);
            c.accumulated_plastic_displacement_m = permanent;
            c.plastic_displacement_m = permanent - before;
            self.cycles.push(c);
        }
    }

    /// A hold with creep (`creep.rs`): under load the elastic part of the displacement
    /// creeps by up to CREEP_FRACTION (the force relaxes at a held position, the punch
    /// advances at a held force); unloaded, the permanent deformation recovers by that
    /// fraction. Both with the retardation time CREEP_TIME.
    fn hold(&mut self, duration: Real, control: Control) {
        let n = (duration * self.machine.sampling_hz).round().max(1.0) as u64;
        let (t0, x0, f0) = (self.st.t, self.st.x, self.st.f);
        let permanent0 = self.permanent();
        let elastic = (self.st.s - permanent0).max(0.0);
        let c = self.compliance();
        // creep of the elastic displacement under load, recovery of the permanent one
        // unloaded; applied as a shift of the contact's curves
        let amount = if f0 > 0.0 { elastic } else { -permanent0 };
        let mut applied = 0.0;
        for i in 1..=n {
            let t = t0 + duration * i as Real / n as Real;
            let target = super::creep::CREEP_FRACTION * amount * super::creep::retardation(t - t0);
            let step = target - applied;
            applied = target;
            self.shift_permanent(step);
            match control {
                Control::Force => {
                    // the force stays (0 N included: unloaded, the punch follows the
                    // granule's recovery), the punch advances by the creep
                    let s = self.st.s + step;
                    self.move_to(t, s + f0 * c, s, 0.0);
                }
                _ => {
                    // the punch stays: the force relaxes (or rises as the granule recovers)
                    let s = self.solve_position(x0, -1.0);
                    self.move_to(t, x0, s, -1.0);
                }
            }
        }
    }

    /// The machine's pause at a reversal under load: the punch stands still for
    /// [`Machine::reversal_pause`] and the granule creeps (the force relaxes).
    fn reversal_pause(&mut self) {
        if self.machine.reversal_pause > 0.0 && self.st.f > 0.0 && !self.st.broken {
            self.hold(self.machine.reversal_pause, Control::Position);
        }
    }

    /// Move the permanent displacement (and the curves resting on it) by `delta`, m.
    fn shift_permanent(&mut self, delta: Real) {
        match self.cycle.as_mut() {
            Some(c) => {
                c.prior += delta;
                if let Some(top) = c.top.as_mut() {
                    top.s += delta;
                    top.permanent += delta;
                }
            }
            None => self.shift += delta,
        }
    }

    /// The force is back at zero: the event, the cycle closed, the hardening's count.
    fn unloaded_to_zero(&mut self) {
        self.event(EventKind::Unloaded, self.st.t, self.st.s, 0.0);
        self.close_cycle();
        self.fully_unloaded();
    }

    /// After a full unload: the cycle count at the amplitude, and a hardening reload next.
    fn fully_unloaded(&mut self) {
        if self.hardening.is_none() {
            return;
        }
        match self.cycle {
            None => {
                // the law's cycle: a first cycle at a (new) amplitude
                self.s_pl1 = self.cycles.last().map_or(0.0, |c| c.plastic_displacement_m);
                self.z = 1;
            }
            // the cycle stays until the next load replaces it: its elastic branch and
            // permanent displacement hold meanwhile
            Some(c) => self.z = c.z,
        }
        self.reload_pending = self.s_pl1 > 0.0;
    }

    /// At a load after a full unload: the next hardening cycle z + 1.
    fn start_hardening_cycle(&mut self) {
        let Some(h) = self.hardening else { return };
        if !self.reload_pending {
            return;
        }
        self.reload_pending = false;
        let z = self.z + 1;
        let amplitude = self.cycles.last().map_or(self.f_hist, |c| c.max_force_n).max(1e-12);
        self.cycle = Some(Cycle {
            z,
            prior: self.permanent(),
            amplitude,
            plastic: h.plastic_displacement(self.s_pl1, z),
            yield_force: h.yield_force.min(amplitude),
            top: None,
        });
        let prior = self.permanent();
        if let Some(row) = self.open_cycle.as_mut() {
            row.reload_stiffness_n_per_m = Some(h.elastic_stiffness(0.0, prior));
        }
    }

    /// At the first reversal of a fresh contact with s_pl,1 given: the unloading ends at it.
    fn reverse_first_cycle(&mut self, h: Hardening) {
        let Some(first) = h.first_plastic else { return };
        match h.first_cycle_top(self.shift, self.st.s, self.st.f) {
            Some(c) => {
                self.cycle = Some(c);
                self.s_pl1 = first;
            }
            None => self.warnings.push(format!(
                "the given first-cycle plastic displacement {} m is not below the displacement reached in the first cycle, {} m: the first unloading follows the law instead",
                crate::math::readable(first),
                crate::math::readable(self.st.s - self.shift)
            )),
        }
    }

    fn execute(&mut self, step: &Step) -> StepEnd {
        match *step {
            Step::Load {
                control,
                speed,
                force_rate,
                until,
            } => {
                if self.open_cycle.as_ref().is_some_and(|c| c.elastic_work_j > 0.0) {
                    self.close_cycle();
                }
                self.open_cycle_if_none();
                self.start_hardening_cycle();
                match control {
                    Control::Position => self.load_position(speed, until),
                    Control::Force => self.load_force(force_rate, until),
                }
            }
            Step::Unload {
                control,
                speed,
                force_rate,
                until,
            } => {
                self.event(EventKind::Reversal, self.st.t, self.st.s, self.st.f);
                if let (Some(h), Some(c)) = (self.hardening, self.cycle.as_mut())
                    && c.top.is_none()
                {
                    h.reverse(c, self.st.s, self.st.f);
                } else if let Some(h) = self.hardening
                    && self.cycle.is_none()
                    && self.z == 0
                    && self.st.f > 0.0
                {
                    self.reverse_first_cycle(h);
                }
                self.reversal_pause();
                match control {
                    Control::Position => self.unload(speed, until),
                    Control::Force => self.unload_force(force_rate, until),
                }
            }
            Step::Hold { duration, control } => {
                self.event(EventKind::HoldStart, self.st.t, self.st.s, self.st.f);
                self.hold(duration, control);
                self.event(EventKind::HoldEnd, self.st.t, self.st.s, self.st.f);
                match self.over_budget() {
                    Some(end) => StepEnd::Test(end),
                    None => StepEnd::Done,
                }
            }
            Step::Rotate => {
                self.close_cycle();
                self.cycle = None;
                self.shift = 0.0;
                self.f_hist = 0.0;
                self.z = 0;
                self.reload_pending = false;
                self.st.h = History::default();
                self.st.x = 0.0;
                self.st.s = 0.0;
                self.st.f = 0.0;
                self.yielded = false;
                self.event(EventKind::Rotated, self.st.t, 0.0, 0.0);
                self.sample();
                StepEnd::Done
            }
            Step::Cycle { .. } => StepEnd::Done,
        }
    }

    /// Whether the granule breaks between the current state and displacement s: then
    /// move to the breakage point and drop the force.
    fn breaks_before(&mut self, s: Real, x: Real, t_of: &dyn Fn(Real) -> Real) -> bool {
        let Some(fb) = self.breakage.force else { return false };
        if self.st.broken || self.force_at(s, 1.0) < fb {
            return false;
        }
        let sb = self.solve_force(fb, 1.0).unwrap_or(s).min(s);
        let xb = sb + fb * self.compliance();
        // broken during the pretest: the recording starts at the breakage
        let tb = if self.recording {
            t_of(xb.min(x))
        } else {
            self.recording = true;
            0.0
        };
        self.move_to(tb, xb.min(x), sb, 1.0);
        self.summary.breakage_force_n = Some(fb);
        self.summary.breakage_displacement_m = Some(sb);
        self.summary.breakage_contact_diameter_m = self.law.contact_diameter(sb);
        self.summary.work_to_breakage_j = Some(
            self.pretest_work
                + self.cycles.iter().map(|c| c.loading_work_j).sum::<Real>()
                + self.open_cycle.as_ref().map_or(0.0, |c| c.loading_work_j),
        );
        self.event(EventKind::Break, tb, sb, fb);
        self.st.broken = true;
        self.st.t_break = tb;
        true
    }

    fn detected(&self) -> (EndReason, String) {
        (
            EndReason::BreakDetected,
            format!(
                "the force fell by more than {} % of its peak {} N (armed above {} N): breakage detected",
                crate::math::readable(self.breakage.drop_percent_of_peak),
                crate::math::readable(self.peak_reading),
                crate::math::readable(self.breakage.activation_force)
            ),
        )
    }

    /// The machine's break detection on the last reading.
    fn break_detected(&self) -> bool {
        let last = *self.curve.force_n.last().unwrap_or(&0.0);
        self.armed && last < (1.0 - self.breakage.drop_percent_of_peak / 100.0) * self.peak_reading
    }

    fn load_position(&mut self, speed: Real, until: Until) -> StepEnd {
        let dt = self.dt();
        if let Until::Force(f) = until
            && self.st.f >= f
        {
            // already there (a position hold may relax the force only below it)
            return StepEnd::Done;
        }
        loop {
            let (t0, x0) = (self.st.t, self.st.x);
            let mut x = x0 + speed * dt;
            if let Until::Displacement(d) = until
                && x >= d
            {
                x = d.max(x0);
            }
            if x > self.x_max {
                let s = self.solve_position(self.x_max, 1.0);
                self.move_to(t0 + (self.x_max - x0) / speed, self.x_max, s, 1.0);
                return StepEnd::Test(self.position_limit());
            }
            let s = self.solve_position(x, 1.0);
            let t_of = |xx: Real| t0 + (xx - x0) / speed;
            if self.breaks_before(s, x, &t_of) {
                // the fragments carry nothing: the next sample shows the drop
                let t = self.st.t + dt;
                let x = self.st.x + speed * dt;
                self.move_to(t, x, x, 1.0);
                if self.break_detected() {
                    self.event(EventKind::BreakDetected, self.st.t, self.st.s, self.st.f);
                    return StepEnd::Test(self.detected());
                }
                continue;
            }
            if let Until::Force(f) = until
                && self.force_at(s, 1.0) >= f
            {
                let sf = self.solve_force(f, 1.0).unwrap_or(s);
                let xf = sf + f * self.compliance();
                self.move_to(t_of(xf), xf, sf, 1.0);
                return StepEnd::Done;
            }
            self.move_to(t_of(x), x, s, 1.0);
            if self.st.broken && self.break_detected() {
                self.event(EventKind::BreakDetected, self.st.t, self.st.s, self.st.f);
                return StepEnd::Test(self.detected());
            }
            if let Until::Displacement(d) = until
                && self.st.x >= d
            {
                return StepEnd::Done;
            }
            if let Some(end) = self.over_budget() {
                return StepEnd::Test(end);
            }
        }
    }

    fn load_force(&mut self, rate: Real, until: Until) -> StepEnd {
        let dt = self.dt();
        let target = match until {
            Until::Force(f) => f,
            _ => Real::INFINITY,
        };
        if self.st.f >= target {
            return StepEnd::Done;
        }
        loop {
            let f = (self.st.f + rate * dt).min(target);
            if let Some(fb) = self.breakage.force
                && f >= fb
            {
                let sb = self.solve_force(fb, 1.0).unwrap_or(self.st.s);
                let tb = self.st.t + (fb - self.st.f) / rate;
                let t_of = move |_: Real| tb;
                let _ = self.breaks_before(sb, sb + fb * self.compliance(), &t_of);
                // under force control the broken granule gives way: the punch runs on
                let t = self.st.t + dt;
                let x = self.st.x;
                self.move_to(t, x, x, 1.0);
                self.event(EventKind::BreakDetected, self.st.t, self.st.s, self.st.f);
                return StepEnd::Test(self.detected());
            }
            let c = self.compliance();
            let Some(s) = self
                .solve_force(f, 1.0)
                .filter(|s| *s <= self.x_max && s + f * c <= self.x_max)
            else {
                let s = self.solve_position(self.x_max, 1.0);
                self.move_to(self.st.t + dt, self.x_max, s, 1.0);
                return StepEnd::Test(self.position_limit());
            };
            let t = self.st.t + (f - self.st.f) / rate;
            self.move_to(t, s + f * self.compliance(), s, 1.0);
            if let Until::Displacement(d) = until
                && self.st.x >= d
            {
                return StepEnd::Done;
            }
            if f >= target {
                return StepEnd::Done;
            }
            if let Some(end) = self.over_budget() {
                return StepEnd::Test(end);
            }
        }
    }

    /// A force-controlled unload: the force falls at `rate` (N/s) on the unloading branch
    /// until the criterion (force, or the punch back at a displacement).
    fn unload_force(&mut self, rate: Real, until: Until) -> StepEnd {
        let dt = self.dt();
        let f_end = match until {
            Until::Force(f) => f,
            _ => 0.0,
        };
        if self.st.f <= f_end && f_end > 0.0 {
            return StepEnd::Done;
        }
        let c = self.compliance();
        loop {
            let f = (self.st.f - rate * dt).max(f_end);
            let s = if f > 0.0 {
                self.solve_force(f, -1.0).unwrap_or(self.st.s).min(self.st.s)
            } else {
                self.permanent().min(self.st.s)
            };
            let t = self.st.t + (self.st.f - f) / rate;
            self.move_to(t, s + f * c, s, -1.0);
            if let Until::Displacement(d) = until
                && self.st.x <= d
            {
                return StepEnd::Done;
            }
            if f <= f_end {
                if f_end == 0.0 {
                    self.unloaded_to_zero();
                }
                return StepEnd::Done;
            }
            if let Some(end) = self.over_budget() {
                return StepEnd::Test(end);
            }
        }
    }

    fn unload(&mut self, speed: Real, until: Until) -> StepEnd {
        let dt = self.dt();
        let f_end = match until {
            Until::Force(f) => f,
            _ => 0.0,
        };
        let x_end = match until {
            Until::Displacement(d) => d,
            _ => Real::NEG_INFINITY,
        };
        if f_end > 0.0 && self.st.f <= f_end {
            // already at or below the target: the punch does not move back
            return StepEnd::Done;
        }
        loop {
            let (t0, x0) = (self.st.t, self.st.x);
            let x = (x0 - speed * dt).max(x_end).max(0.0);
            let s = self.solve_position(x, -1.0);
            let f = self.force_at(s, -1.0);
            let t_of = |xx: Real| t0 + (x0 - xx) / speed;
            if matches!(until, Until::Force(_)) && f <= f_end {
                // the exact point where the force reaches the criterion
                let sf = if f_end > 0.0 {
                    self.solve_force(f_end, -1.0).unwrap_or(s)
                } else {
                    self.permanent().max(s)
                };
                let xf = sf + f_end * self.compliance();
                self.move_to(t_of(xf), xf, sf, -1.0);
                if f_end == 0.0 {
                    self.unloaded_to_zero();
                }
                return StepEnd::Done;
            }
            self.move_to(t_of(x), x, s, -1.0);
            if x <= x_end || x <= 0.0 {
                if self.st.f == 0.0 {
                    self.unloaded_to_zero();
                }
                return StepEnd::Done;
            }
            if let Some(end) = self.over_budget() {
                return StepEnd::Test(end);
            }
        }
    }
}

/// Upper bound of the samples a program takes on a specimen that does not break (refused
/// before computing beyond [`MAX_SAMPLES`]).
pub fn estimate_samples(spec: &Specimen, steps: &[ExecutedStep], machine: &Machine) -> Real {
    estimate_samples_breaking(spec, steps, machine, &Breakage::default())
}

/// The punch displacement, m, at which the virgin loading reaches `f` (with the frame's
/// compliance), at most half the diameter.
fn virgin_displacement(spec: &Specimen, machine: &Machine, f: Real) -> Real {
    let law = Compressed(spec.law);
    let x_max = 0.5 * spec.diameter;
    let g = |s: Real| law.force(&Kinematics::at(s), &History::default()) - f;
    let s = brent(g, 0.0, x_max, 1e-12 * x_max).map_or(x_max, |r| r.x);
    (s + f * machine.frame_stiffness.map_or(0.0, |k| 1.0 / k)).min(x_max)
}

/// Upper bound of the machine steps of a pretest (not recorded, but computed at the
/// sampling rate): the approach to the trigger force at the pretest's speed.
pub fn estimate_pretest_steps(spec: &Specimen, pretest: &Pretest, machine: &Machine) -> Real {
    virgin_displacement(spec, machine, pretest.trigger_force) / pretest.speed * machine.sampling_hz + 1.0
}

/// Upper bound of the samples a program takes on a specimen that breaks as `breakage`
/// says, following the real path: a loading step whose target lies beyond the breakage
/// force (or that runs until breakage) ends at the breakage force, and where the machine's
/// detection is armed by then (F_B above its activation force) the test ends there.
pub fn estimate_samples_breaking(
    spec: &Specimen,
    steps: &[ExecutedStep],
    machine: &Machine,
    breakage: &Breakage,
) -> Real {
    let x_max = 0.5 * spec.diameter;
    let virgin = |f: Real| virgin_displacement(spec, machine, f);
    let fb = breakage.force.filter(|f| f.is_finite() && *f > 0.0);
    let ends = fb.is_some_and(|f| f > breakage.activation_force) && breakage.detectable();
    // the samples of the force's fall after a breakage
    let fall = breakage.fall_time * machine.sampling_hz + 2.0;
    let hz = machine.sampling_hz;
    // the first sample, at contact
    let mut total = 1.0;
    // an upper bound of the force when a step starts, N
    let mut peak: Real = 0.0;
    for es in steps {
        // the force this loading step reaches, if it reaches the breakage force
        let broken = match (&es.step, fb) {
            (
                Step::Load {
                    until: Until::Break, ..
                },
                Some(f),
            ) => Some(f),
            (
                Step::Load {
                    until: Until::Force(t), ..
                },
                Some(f),
            ) if *t >= f => Some(f),
            _ => None,
        };
        // a breakage the detection cannot see (the residual force above its threshold):
        // the punch runs on to the position limit
        let undetected = broken.is_some() && !breakage.detectable();
        total += match (&es.step, broken) {
            (
                Step::Load {
                    control: Control::Position,
                    speed,
                    ..
                },
                Some(_),
            ) if undetected => x_max / speed * hz + fall,
            (
                Step::Load {
                    control: Control::Position,
                    speed,
                    ..
                },
                Some(f),
            ) => virgin(f) / speed * hz + fall,
            (
                Step::Load {
                    control: Control::Force,
                    force_rate,
                    ..
                },
                Some(f),
            ) => f / force_rate * hz + fall,
            (
                Step::Unload {
                    control: Control::Force,
                    force_rate,
                    ..
                },
                _,
            ) => peak / force_rate * hz + 1.0,
            _ => step_samples(&es.step, x_max, hz, &virgin),
        };
        peak = peak_after(&es.step, peak, spec, fb);
        if matches!(es.step, Step::Unload { .. }) {
            // the machine's pause at the reversal
            total += machine.reversal_pause * hz;
        }
        if broken.is_some() && ends {
            break;
        }
    }
    total
}

/// An upper bound of the force after a step that started below `peak` (N): a load's
/// target, the virgin curve at a displacement target, the breakage force.
fn peak_after(step: &Step, peak: Real, spec: &Specimen, fb: Option<Real>) -> Real {
    let law = Compressed(spec.law);
    let virgin = |s: Real| law.force(&Kinematics::at(s.min(0.5 * spec.diameter)), &History::default());
    let reached = match *step {
        Step::Load {
            until: Until::Force(f), ..
        } => f,
        Step::Load {
            until: Until::Displacement(d),
            ..
        } => virgin(d),
        Step::Load { .. } => fb.unwrap_or_else(|| virgin(0.5 * spec.diameter)),
        Step::Rotate => return 0.0,
        _ => 0.0,
    };
    peak.max(reached)
}

/// Upper bound of the samples of one step on an unbroken specimen.
fn step_samples(step: &Step, x_max: Real, hz: Real, virgin: &dyn Fn(Real) -> Real) -> Real {
    match *step {
        Step::Load {
            control: Control::Position,
            speed,
            until,
            ..
        } => {
            let x = match until {
                Until::Force(f) => virgin(f),
                Until::Displacement(d) => d.min(x_max),
                Until::Break => x_max,
            };
            x / speed * hz + 1.0
        }
        Step::Load {
            control: Control::Force,
            force_rate,
            until,
            ..
        } => match until {
            Until::Force(f) => f / force_rate * hz + 1.0,
            _ => 1e4 / force_rate * hz,
        },
        Step::Unload { speed, .. } => x_max.min(virgin(1e4)) / speed * hz + 1.0,
        Step::Hold { duration, .. } => duration * hz + 1.0,
        _ => 1.0,
    }
}
