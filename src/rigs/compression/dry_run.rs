//! The dry run of a program: each step's target checked against the state the step
//! starts from, before anything is computed. A load cannot lower the force nor an
//! unload raise it, an unload needs a load to release, a rotate needs an unloaded
//! granule, a break criterion needs breakage on, and a target the law reaches only past
//! its validity (each contact pressed beyond [`MAX_STRAIN`] of the radius, the law
//! table's small-strain limit) is refused at the step's pointer, in words.

use super::program::{ExecutedStep, ProgramError, Step, Until};
use super::run::Specimen;
use crate::contact::{Compressed, History, Kinematics, NormalLaw};
use crate::impact::validity::MAX_STRAIN;
use crate::math::{Real, readable};

/// What the dry run knows of the machine when a step starts.
#[derive(Clone, Copy, Debug)]
struct State {
    /// The force, N (None: not known before running, e.g. after a displacement target).
    force: Option<Real>,
    /// Whether the granule carries a load (None: not known).
    loaded: Option<bool>,
    /// The punch displacement, m (None: not known).
    x: Option<Real>,
}

/// What the dry run is told of the test.
#[derive(Clone, Copy, Debug)]
pub struct DryRun<'a> {
    /// Whether the granule can break.
    pub breakage_on: bool,
    /// Its breakage force, N, where known before running (one test; a series draws it).
    pub breakage_force: Option<Real>,
    /// The granule, where known (one test): the law's validity is checked on it.
    pub specimen: Option<&'a Specimen>,
    /// The pretest's trigger force, N, if there is a pretest.
    pub trigger_force: Option<Real>,
}

/// Where a step sits, for the messages: its repetition inside a cycle.
fn repetition(es: &ExecutedStep) -> String {
    if es.repetition > 0 {
        format!(" (in repetition {} of its cycle)", es.repetition)
    } else {
        String::new()
    }
}

fn problem(es: &ExecutedStep, field: &'static str, message: String) -> ProgramError {
    ProgramError {
        path: es.path.clone(),
        field,
        message,
    }
}

impl DryRun<'_> {
    /// Check the expanded program; the first problem found, at its step's field.
    pub fn check(&self, steps: &[ExecutedStep]) -> Result<(), ProgramError> {
        let mut st = match self.trigger_force {
            Some(f) => State {
                force: Some(f),
                loaded: Some(true),
                x: None,
            },
            None => State {
                force: Some(0.0),
                loaded: Some(false),
                x: Some(0.0),
            },
        };
        if self.breaks_at(self.trigger_force) {
            return Ok(());
        }
        for es in steps {
            match self.step(es, &mut st)? {
                Next::Go => {}
                Next::Broken => return Ok(()),
            }
        }
        Ok(())
    }

    /// Whether the granule breaks on the way to force `f` (known F_B at most `f`).
    fn breaks_at(&self, f: Option<Real>) -> bool {
        matches!((f, self.breakage_force), (Some(f), Some(fb)) if self.breakage_on && f >= fb)
    }

    fn step(&self, es: &ExecutedStep, st: &mut State) -> Result<Next, ProgramError> {
        let at = repetition(es);
        match es.step {
            Step::Load { until, .. } => self.load(es, until, st, &at),
            Step::Unload { until, .. } => unload(es, until, st, &at).map(|_| Next::Go),
            Step::Rotate => {
                if st.loaded == Some(true) {
                    return Err(problem(
                        es,
                        "type",
                        format!(
                            "the granule is under load ({} N) when this rotate step starts{at}: it can be turned only unloaded; put an unload step (to 0 N) before it",
                            st.force.map_or("a force".into(), readable)
                        ),
                    ));
                }
                *st = State {
                    force: Some(0.0),
                    loaded: Some(false),
                    x: Some(0.0),
                };
                Ok(Next::Go)
            }
            Step::Hold { .. } | Step::Cycle { .. } => Ok(Next::Go),
        }
    }

    fn load(&self, es: &ExecutedStep, until: Until, st: &mut State, at: &str) -> Result<Next, ProgramError> {
        match until {
            Until::Break if !self.breakage_on => Err(problem(
                es,
                "until",
                format!(
                    "breakage is off for this test, so a load until break{at} would press the granule to the rig's position limit, past the law's validity: switch breakage on, or end the step on force_n or displacement_m"
                ),
            )),
            Until::Break => {
                self.within_validity(es, "until", self.breakage_force, at)?;
                Ok(Next::Broken)
            }
            Until::Force(f) => {
                if let Some(cur) = st.force
                    && f < cur * (1.0 - 1e-12)
                {
                    return Err(problem(
                        es,
                        "until/force_n",
                        format!(
                            "a load step raises the force, but the force is already {} N when this step starts{at}: its target of {} N cannot be reached by loading; lower the force with an unload step (until force_n {})",
                            readable(cur),
                            readable(f),
                            readable(f)
                        ),
                    ));
                }
                let reached = match self.breakage_force.filter(|_| self.breakage_on) {
                    Some(fb) => f.min(fb),
                    None => f,
                };
                self.within_validity(es, "until/force_n", Some(reached), at)?;
                if self.breaks_at(Some(f)) {
                    return Ok(Next::Broken);
                }
                *st = State {
                    force: Some(f),
                    loaded: Some(f > 0.0 || st.loaded == Some(true)),
                    x: None,
                };
                Ok(Next::Go)
            }
            Until::Displacement(d) => self.load_to(es, d, st, at),
        }
    }

    /// A load to a punch displacement `d`, m.
    fn load_to(&self, es: &ExecutedStep, d: Real, st: &mut State, at: &str) -> Result<Next, ProgramError> {
        if let Some(x) = st.x
            && d < x
        {
            return Err(problem(
                es,
                "until/displacement_m",
                format!(
                    "a load step moves the punch forward, but it is already at {} m when this step starts{at}: a target of {} m cannot be reached by loading; move back with an unload step",
                    readable(x),
                    readable(d)
                ),
            ));
        }
        if let Some(sp) = self.specimen {
            let x_max = 0.5 * sp.diameter;
            let broken_first = self.breakage_on
                && self
                    .breakage_force
                    .is_some_and(|fb| virgin_force(sp, d.min(x_max)) >= fb);
            if broken_first {
                return Ok(Next::Broken);
            }
            if d > x_max {
                return Err(problem(
                    es,
                    "until/displacement_m",
                    format!(
                        "a displacement of {} m is more than half of the granule's {} m diameter{at}: each contact would be pressed past {MAX_STRAIN} of the granule radius, beyond the {} law's validity (small strain: warned above s/R = 0.05, refused above {MAX_STRAIN}); ask for at most {} m",
                        readable(d),
                        readable(sp.diameter),
                        sp.law.name(),
                        readable(x_max)
                    ),
                ));
            }
        }
        *st = State {
            force: None,
            loaded: if d > 0.0 { Some(true) } else { st.loaded },
            x: Some(d),
        };
        Ok(Next::Go)
    }

    /// A force `f` (N) must be reached within the law's validity: at a displacement of
    /// each contact of at most [`MAX_STRAIN`] of the radius.
    fn within_validity(
        &self,
        es: &ExecutedStep,
        field: &'static str,
        f: Option<Real>,
        at: &str,
    ) -> Result<(), ProgramError> {
        let (Some(sp), Some(f)) = (self.specimen, f) else {
            return Ok(());
        };
        let x_max = 0.5 * sp.diameter;
        let most = virgin_force(sp, x_max);
        if most >= f {
            return Ok(());
        }
        Err(problem(
            es,
            field,
            format!(
                "the {} law reaches {} N{at} only with each contact pressed past {MAX_STRAIN} of the granule radius (it carries {} N there), beyond its validity (small strain: warned above s/R = 0.05, refused above {MAX_STRAIN}): ask for at most {} N",
                sp.law.name(),
                readable(f),
                readable(most),
                readable(most)
            ),
        ))
    }
}

/// Whether the dry run goes on after a step.
enum Next {
    Go,
    Broken,
}

/// The force of the virgin loading at a granule displacement `s` (both contacts), N.
fn virgin_force(sp: &Specimen, s: Real) -> Real {
    Compressed(sp.law).force(&Kinematics::at(s), &History::default())
}

fn unload(es: &ExecutedStep, until: Until, st: &mut State, at: &str) -> Result<(), ProgramError> {
    if st.loaded == Some(false) {
        return Err(problem(
            es,
            "type",
            format!(
                "there is nothing to unload{at}: the granule carries no load when this step starts (no load step before it, or the force is already back at 0 N)"
            ),
        ));
    }
    match until {
        Until::Force(f) => {
            if let Some(cur) = st.force
                && f > cur * (1.0 + 1e-12)
            {
                return Err(problem(
                    es,
                    "until/force_n",
                    format!(
                        "an unload step lowers the force, but the force is {} N when this step starts{at}: its target of {} N cannot be reached by unloading; raise the force with a load step (until force_n {})",
                        readable(cur),
                        readable(f),
                        readable(f)
                    ),
                ));
            }
            *st = State {
                force: Some(f),
                loaded: Some(f > 0.0),
                x: None,
            };
        }
        Until::Displacement(d) => {
            if let Some(x) = st.x
                && d > x
            {
                return Err(problem(
                    es,
                    "until/displacement_m",
                    format!(
                        "an unload step moves the punch back, but it is at {} m when this step starts{at}: a target of {} m cannot be reached by unloading",
                        readable(x),
                        readable(d)
                    ),
                ));
            }
            *st = State {
                force: None,
                loaded: None,
                x: Some(d),
            };
        }
        Until::Break => {}
    }
    Ok(())
}
