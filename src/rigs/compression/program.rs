//! A test method as on a real testing machine (Instron Bluehill, ZwickRoell testXpert):
//! an optional pretest to a trigger force, then ordered steps, each ending on a
//! criterion; cycles repeat a block of steps.

use crate::math::Real;

/// What a step controls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// The punch moves at a set speed.
    Position,
    /// The force changes at a set rate (or is held).
    Force,
}

/// The end criterion of a load or unload step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Until {
    /// The force reaches this value, N.
    Force(Real),
    /// The punch displacement (total, both contacts) reaches this value, m.
    Displacement(Real),
    /// The machine detects breakage.
    Break,
}

/// One step of a program.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// Press the granule.
    Load {
        /// Position or force control.
        control: Control,
        /// Punch speed, m/s (position control).
        speed: Real,
        /// Force rate, N/s (force control).
        force_rate: Real,
        /// End criterion.
        until: Until,
    },
    /// Hold the position or the force.
    Hold {
        /// Duration, s.
        duration: Real,
        /// What is held.
        control: Control,
    },
    /// Move the punch back (position control) or lower the force (force control).
    Unload {
        /// Position or force control.
        control: Control,
        /// Punch speed, m/s (position control).
        speed: Real,
        /// Force rate, N/s (force control; 0 in a position-controlled step built in code).
        force_rate: Real,
        /// End criterion (force 0: the granule is unloaded).
        until: Until,
    },
    /// Repeat a block.
    Cycle {
        /// Repetitions.
        count: u32,
        /// The block.
        steps: Vec<Step>,
    },
    /// Turn the granule: the next load presses a fresh contact (Fig. 19).
    Rotate,
}

/// The pretest: approach at a speed until the trigger force, where recording starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pretest {
    /// Approach speed, m/s.
    pub speed: Real,
    /// Trigger force, N.
    pub trigger_force: Real,
}

/// A test program.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Program {
    /// Optional pretest.
    pub pretest: Option<Pretest>,
    /// The steps.
    pub steps: Vec<Step>,
}

/// Punch speed of a load or unload step that names none, m/s (the rig's 0.02 mm/s).
pub const DEFAULT_SPEED_M_PER_S: Real = 2.0e-5;
/// Force rate of a force-controlled load that names none, N/s.
pub const DEFAULT_FORCE_RATE_N_PER_S: Real = 1.0;

/// Largest nesting depth of cycles.
pub const MAX_NESTING: usize = 3;
/// Largest number of executed steps after the cycles are expanded.
pub const MAX_EXECUTED_STEPS: u64 = 20_000;

/// A step of the expanded program with its position in the request (a JSON-pointer-like
/// path of step indices, e.g. `[2, 0]` for the first step of the cycle at index 2) and
/// its cycle repetition (1-based, 0 outside cycles).
#[derive(Clone, Debug, PartialEq)]
pub struct ExecutedStep {
    /// The step (never a cycle).
    pub step: Step,
    /// Indices of the step in the request, outermost first.
    pub path: Vec<usize>,
    /// Repetition of the innermost enclosing cycle (1-based; 0 outside cycles).
    pub repetition: u32,
}

/// Why a program cannot run.
#[derive(Clone, Debug, PartialEq)]
pub struct ProgramError {
    /// Indices of the offending step, outermost first (empty: the program).
    pub path: Vec<usize>,
    /// The field of that step (`speed_m_per_s`, `count`, …), or empty.
    pub field: &'static str,
    /// What is wrong.
    pub message: String,
}

impl ProgramError {
    /// The field path of the problem from the spec's top (`program/steps/1/steps/0/count`).
    pub fn field_path(&self) -> String {
        if let Some(rest) = self.field.strip_prefix("pretest/") {
            return format!("program/pretest/{rest}");
        }
        let mut p = "program".to_string();
        for i in &self.path {
            p.push_str(&format!("/steps/{i}"));
        }
        if self.path.is_empty() && self.field == "steps" {
            p.push_str("/steps");
        } else if !self.field.is_empty() {
            p.push('/');
            p.push_str(self.field);
        }
        p
    }
}

/// How many steps a block executes, with cycles expanded (saturating).
fn executed(steps: &[Step]) -> u64 {
    steps
        .iter()
        .map(|s| match s {
            Step::Cycle { count, steps } => (*count as u64).saturating_mul(executed(steps)),
            _ => 1,
        })
        .fold(0u64, |a, b| a.saturating_add(b))
}

/// Check a block: positive speeds and rates, finite durations, nesting, counts.
fn check(steps: &[Step], path: &[usize], depth: usize, errors: &mut Vec<ProgramError>) {
    let err = |i: usize, field: &'static str, message: String| {
        let mut p = path.to_vec();
        p.push(i);
        ProgramError {
            path: p,
            field,
            message,
        }
    };
    if steps.is_empty() {
        errors.push(ProgramError {
            path: path.to_vec(),
            field: "steps",
            message: "must list at least one step".into(),
        });
    }
    for (i, s) in steps.iter().enumerate() {
        match s {
            Step::Load {
                control,
                speed,
                force_rate,
                until,
            } => {
                // both are range-checked whatever the control (a value sent is never ignored
                // unchecked; the API fills an absent one with its default); each drives the
                // step of its own control, and a position-controlled step built in code may
                // leave the force rate at 0 (no rate)
                if !((1e-9..=1e-2).contains(speed)) {
                    errors.push(err(
                        i,
                        "speed_m_per_s",
                        format!(
                            "{} m/s is out of range: allowed [1e-9, 0.01] m/s, 1 nm/s to 10 mm/s (the rig moves at 2e-5 m/s)",
                            crate::math::readable(*speed)
                        ),
                    ));
                }
                check_force_rate(*control, *force_rate, i, &err, errors);
                check_until(until, i, &err, errors);
            }
            Step::Unload {
                control,
                speed,
                force_rate,
                until,
            } => {
                check_force_rate(*control, *force_rate, i, &err, errors);
                if !((1e-9..=1e-2).contains(speed)) {
                    errors.push(err(
                        i,
                        "speed_m_per_s",
                        format!(
                            "{} m/s is out of range: allowed [1e-9, 0.01] m/s, 1 nm/s to 10 mm/s",
                            crate::math::readable(*speed)
                        ),
                    ));
                }
                if *until == Until::Break {
                    errors.push(err(i, "until", "an unload step cannot end on breakage".into()));
                }
                check_until(until, i, &err, errors);
            }
            Step::Hold { duration, .. } => {
                if duration.is_nan() {
                    errors.push(err(
                        i,
                        "duration_s",
                        "is required for a hold: a duration in (0, 3600] s".into(),
                    ));
                } else if !(*duration > 0.0 && *duration <= 3600.0) {
                    errors.push(err(
                        i,
                        "duration_s",
                        format!(
                            "{} s is out of range: allowed (0, 3600] s",
                            crate::math::readable(*duration)
                        ),
                    ));
                }
            }
            Step::Cycle { count, steps } => {
                if depth + 1 > MAX_NESTING {
                    errors.push(err(
                        i,
                        "steps",
                        format!("cycles are nested more than {MAX_NESTING} deep"),
                    ));
                    continue;
                }
                if *count == 0 || *count > 10_000 {
                    errors.push(err(i, "count", format!("{count} is out of range: allowed [1, 10000]")));
                }
                let mut p = path.to_vec();
                p.push(i);
                check(steps, &p, depth + 1, errors);
            }
            Step::Rotate => {}
        }
    }
}

/// A force rate is checked where it is used: under force control, or given at all.
fn check_force_rate(
    control: Control,
    force_rate: Real,
    i: usize,
    err: &dyn Fn(usize, &'static str, String) -> ProgramError,
    errors: &mut Vec<ProgramError>,
) {
    let rate_used = matches!(control, Control::Force) || force_rate != 0.0;
    if rate_used && !(force_rate > 0.0 && force_rate <= 1e4) {
        errors.push(err(
            i,
            "force_rate_n_per_s",
            format!(
                "{} N/s is out of range: allowed (0, 10000] N/s",
                crate::math::readable(force_rate)
            ),
        ));
    }
}

fn check_until(
    until: &Until,
    i: usize,
    err: &dyn Fn(usize, &'static str, String) -> ProgramError,
    errors: &mut Vec<ProgramError>,
) {
    match until {
        Until::Force(f) if !(f.is_finite() && *f >= 0.0 && *f <= 1e4) => errors.push(err(
            i,
            "until",
            format!(
                "a force of {} N is out of range: allowed [0, 10000] N",
                crate::math::readable(*f)
            ),
        )),
        Until::Displacement(d) if !(d.is_finite() && *d >= 0.0 && *d <= 0.05) => errors.push(err(
            i,
            "until",
            format!(
                "a displacement of {} m is out of range: allowed [0, 0.05] m",
                crate::math::readable(*d)
            ),
        )),
        _ => {}
    }
}

impl Program {
    /// Check the program and expand its cycles (refused before computing beyond
    /// [`MAX_EXECUTED_STEPS`] executed steps).
    pub fn expand(&self) -> Result<Vec<ExecutedStep>, Vec<ProgramError>> {
        let mut errors = Vec::new();
        if let Some(p) = self.pretest {
            if !((1e-9..=1e-2).contains(&p.speed)) {
                errors.push(ProgramError {
                    path: vec![],
                    field: "pretest/speed_m_per_s",
                    message: format!(
                        "{} m/s is out of range: allowed [1e-9, 0.01] m/s, 1 nm/s to 10 mm/s",
                        crate::math::readable(p.speed)
                    ),
                });
            }
            if !(p.trigger_force > 0.0 && p.trigger_force <= 100.0) {
                errors.push(ProgramError {
                    path: vec![],
                    field: "pretest/trigger_force_n",
                    message: format!(
                        "{} N is out of range: allowed (0, 100] N",
                        crate::math::readable(p.trigger_force)
                    ),
                });
            }
        }
        check(&self.steps, &[], 0, &mut errors);
        if !errors.is_empty() {
            return Err(errors);
        }
        let n = executed(&self.steps);
        if n > MAX_EXECUTED_STEPS {
            return Err(vec![ProgramError {
                path: vec![],
                field: "steps",
                message: format!(
                    "the program would execute {} steps with its cycles expanded; one test may execute at most {MAX_EXECUTED_STEPS}",
                    crate::math::readable(n as Real)
                ),
            }]);
        }
        let mut out = Vec::with_capacity(n as usize);
        expand_into(&self.steps, &[], 0, &mut out);
        Ok(out)
    }
}

fn expand_into(steps: &[Step], path: &[usize], repetition: u32, out: &mut Vec<ExecutedStep>) {
    for (i, s) in steps.iter().enumerate() {
        let mut p = path.to_vec();
        p.push(i);
        match s {
            Step::Cycle { count, steps } => {
                for z in 1..=*count {
                    expand_into(steps, &p, z, out);
                }
            }
            other => out.push(ExecutedStep {
                step: other.clone(),
                path: p,
                repetition,
            }),
        }
    }
}
