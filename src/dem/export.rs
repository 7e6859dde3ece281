//! One export: the code's inputs fitted to granulab's calibration (over the velocity
//! range by least squares, or exactly at the check velocity), the check script, the step
//! to use with its errors, what the code will compute across the user's velocity range,
//! and the mismatch between the code's model and granulab's law there.

use super::codes::{self, CheckRun, Contact, Convention, Inputs, Model, Parameter, Setup};
use super::collision::{Collision, CollisionError, collide_law, collide_law_verlet};
use super::conventions::conventions;
use super::fit::{Aim, FitError, fit};
use super::range_fit::fit_range;
use crate::math::Real;
use std::time::Instant;

/// Steps per contact time of the check scripts (their discretisation error in e and t_c
/// stays below 3e-4 in every code; tests/dem_codes.rs).
pub const CHECK_STEPS_PER_CONTACT: f64 = 10000.0;
/// Steps per shortest contact time of the recommended production step.
pub const PRODUCTION_STEPS_PER_CONTACT: f64 = 50.0;
/// The recommended step is at most the stability limit over this margin.
pub const MIN_STABILITY_MARGIN: f64 = 5.0;
/// The coarser steps whose errors are tabulated, as multiples of the recommended step.
pub const COARSER_STEPS: [f64; 4] = [1.0, 2.0, 5.0, 10.0];

/// How the code's two inputs are fitted to the calibration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitMode {
    /// Least squares over every velocity of the range (relative errors of e and t_c,
    /// all weighted equally): `crate::dem::range_fit`.
    Range,
    /// Exactly at the check velocity (e and t_c there to 1e-12); the rest of the range
    /// follows the model.
    CheckVelocity,
}
/// A convention is a warning when it changes a number by more than this.
pub const WARNING_THRESHOLD: f64 = 1e-3;

/// granulab's result at one velocity: what the export is calibrated on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// Impact speed, m/s.
    pub speed: Real,
    /// Restitution.
    pub restitution: Real,
    /// Contact time, s.
    pub contact_time_s: Real,
    /// Peak force, N.
    pub max_force_n: Real,
}

/// The step a production run should use.
#[derive(Clone, Debug, PartialEq)]
pub struct Timestep {
    /// Recommended step: the shortest contact time over the range / 50, s.
    pub timestep_s: Real,
    /// Velocity Verlet's stability limit 2/ω at the stiffest point of the range (the
    /// tangent stiffness at the largest overlap of the fastest impact), s.
    pub critical_timestep_s: Real,
    /// critical / recommended.
    pub stability_margin: Real,
    /// Relative error of the restitution at the check velocity stepped by velocity
    /// Verlet at the recommended step.
    pub restitution_error: Real,
    /// The same for the contact time.
    pub contact_time_error: Real,
    /// Whether the stability limit set the step (shorter than the contact time / 50).
    pub limited_by_stability: bool,
    /// The errors at the multiples [`COARSER_STEPS`] of the recommended step.
    pub coarser: Vec<StepError>,
    /// The order p of the restitution's error in the step (err ∝ dt^p): the slope of
    /// ln|err| against ln dt over the tabulated steps with a stability margin above 2;
    /// `None` with fewer than two such rows above 1e-9.
    pub restitution_order: Option<Real>,
    /// The same for the contact time.
    pub contact_time_order: Option<Real>,
}

/// The errors of one step, stepped by velocity Verlet on the code's force law at the
/// check velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepError {
    /// Multiple of the recommended step.
    pub multiple: Real,
    /// Step, s.
    pub timestep_s: Real,
    /// Stability limit over this step.
    pub stability_margin: Real,
    /// Relative error of the restitution (`None`: the stepped collision blew up or
    /// never ended).
    pub restitution_error: Option<Real>,
    /// Relative error of the contact time.
    pub contact_time_error: Option<Real>,
}

/// The code's model against granulab's law at one velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mismatch {
    /// granulab's law.
    pub granulab: Reference,
    /// The code's model.
    pub code: Reference,
}

/// Everything an export answers.
#[derive(Clone, Debug, PartialEq)]
pub struct Export {
    /// The model.
    pub model: Model,
    /// The contact.
    pub contact: Contact,
    /// The fitted inputs.
    pub inputs: Inputs,
    /// The code's parameters in its names.
    pub parameters: Vec<Parameter>,
    /// The check script.
    pub script: String,
    /// How the check runs.
    pub check: CheckRun,
    /// The step to use.
    pub timestep: Timestep,
    /// The code's model at every velocity of the range (the first is the check).
    pub predicted: Vec<Reference>,
    /// Per velocity, granulab against the code.
    pub mismatch: Vec<Mismatch>,
    /// The code's conventions with their sizes.
    pub conventions: Vec<Convention>,
    /// Plain-language warnings.
    pub warnings: Vec<String>,
    /// Outer iterations of the fit.
    pub fit_iterations: u32,
}

/// Why an export failed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum ExportError {
    /// The fit failed.
    #[error(transparent)]
    Fit(#[from] FitError),
    /// A collision ran out of budget.
    #[error(transparent)]
    Budget(#[from] CollisionError),
}

fn reference(speed: Real, c: &Collision) -> Reference {
    Reference {
        speed,
        restitution: c.restitution,
        contact_time_s: c.contact_time_s,
        max_force_n: c.max_force_n,
    }
}

/// Export `model` for `setup`, calibrated on `references` (in the user's order;
/// `setup.reference_speed`, the check velocity, must be one of their speeds).
pub fn export(
    model: Model,
    setup: &Setup,
    references: &[Reference],
    mode: FitMode,
    deadline: Option<Instant>,
) -> Result<Export, ExportError> {
    let aims: Vec<Aim> = references.iter().map(aim).collect();
    let check_ref = *references
        .iter()
        .find(|r| r.speed == setup.reference_speed)
        .expect("the check velocity is one of the range's");
    let fitted = match mode {
        FitMode::Range => fit_range(model, setup, &aims, deadline)?,
        FitMode::CheckVelocity => fit(model, setup, aim(&check_ref), deadline)?,
    };
    let inputs = fitted.inputs;
    let law = model.law(setup, inputs);
    let m = setup.contact_mass();
    let mut predicted = Vec::with_capacity(references.len());
    for r in references {
        predicted.push(reference(r.speed, &collide_law(&law, m, r.speed, deadline)?));
    }
    let mismatch = references
        .iter()
        .zip(&predicted)
        .map(|(g, c)| Mismatch { granulab: *g, code: *c })
        .collect::<Vec<_>>();
    let at_check = collide_law(&law, m, check_ref.speed, deadline)?;
    let timestep = timestep(&law, m, &predicted, check_ref.speed, &at_check, deadline)?;
    let check_dt = at_check.contact_time_s / CHECK_STEPS_PER_CONTACT;
    let check = CheckRun {
        speed: check_ref.speed,
        dt: check_dt,
        steps: (1.5 * CHECK_STEPS_PER_CONTACT).ceil() as u64,
    };
    let conventions = conventions(model, setup, inputs, check_ref.speed, deadline)?;
    let mut warnings = warnings(&conventions, &mismatch, &timestep);
    if let Some(w) = undamped_end(model, inputs, &mismatch) {
        warnings.insert(0, w);
    }
    if setup.contact == Contact::Particle {
        warnings.push(pair_note(model).into());
    }
    Ok(Export {
        model,
        contact: setup.contact,
        inputs,
        parameters: codes::parameters(model, setup, inputs, &check),
        script: codes::script(model, setup, inputs, &check),
        check,
        timestep,
        predicted,
        mismatch,
        conventions,
        warnings,
        fit_iterations: fitted.iterations,
    })
}

fn aim(r: &Reference) -> Aim {
    Aim {
        speed: r.speed,
        restitution: r.restitution,
        contact_time_s: r.contact_time_s,
    }
}

/// How the particle export's inputs sit beside the wall export's in one simulation.
fn pair_note(model: Model) -> &'static str {
    match model.code() {
        codes::Code::Lammps => {
            "these are the pair_coeff inputs; LAMMPS takes the wall's (fix wall/gran) separately, so the wall export's inputs go there unchanged"
        }
        codes::Code::Liggghts => {
            "these inputs are fitted for granule–granule contacts; LIGGGHTS has one youngsModulus per atom type for the pair and the wall contact, so with the wall export's type-1 modulus the pair contact departs from these numbers (and with these the wall contact from the wall export's): choose which contact to match, or give the wall its own type whose modulus restores the wall export's Y*; granulab does not combine the two sets yet"
        }
        codes::Code::Yade => {
            "these inputs are fitted for sphere–sphere contacts; Yade's wall contact uses the same sphere material, so with these the wall contact departs from the wall export's numbers: choose which contact to match, or set the wall contact's values per material pair (MatchMaker); granulab does not combine the two sets yet"
        }
    }
}

/// A warning when the damping input sits at its undamped end and the calibration asks
/// for more restitution than the model gives there.
fn undamped_end(model: Model, inputs: Inputs, mismatch: &[Mismatch]) -> Option<String> {
    let at_end = match model.damping_range() {
        codes::DampingRange::Coefficient => inputs.damping == 0.0,
        codes::DampingRange::StiffnessRatio => inputs.damping == 1.0,
        codes::DampingRange::Restitution { .. } => inputs.damping >= 1.0,
        codes::DampingRange::YieldRatio => false,
    };
    let short = mismatch
        .iter()
        .find(|m| m.code.restitution < m.granulab.restitution * (1.0 - 1e-9))?;
    at_end.then(|| {
        format!(
            "the model cannot give the calibrated restitution {:.4} at {} m/s (its undamped end gives {:.4}); the export uses its undamped end",
            short.granulab.restitution, short.granulab.speed, short.code.restitution
        )
    })
}

/// The recommended step, its stability margin and its errors (and those of coarser
/// steps), stepped by velocity Verlet on the code's law at the check velocity.
fn timestep(
    law: &super::law::CodeLaw,
    m: Real,
    predicted: &[Reference],
    speed: Real,
    accurate: &Collision,
    deadline: Option<Instant>,
) -> Result<Timestep, CollisionError> {
    let tc_min = predicted
        .iter()
        .map(|p| p.contact_time_s)
        .fold(Real::INFINITY, Real::min);
    let v_max = predicted.iter().map(|p| p.speed).fold(0.0, Real::max);
    let k_max = law.max_tangent_stiffness(law.max_overlap_bound(m, v_max));
    let critical = 2.0 * (m / k_max).sqrt();
    let by_contact = tc_min / PRODUCTION_STEPS_PER_CONTACT;
    let dt = by_contact.min(critical / MIN_STABILITY_MARGIN);
    let mut coarser = Vec::with_capacity(COARSER_STEPS.len());
    for k in COARSER_STEPS {
        let h = k * dt;
        let (de, dtc) = match collide_law_verlet(law, m, speed, h, deadline) {
            Ok(c) => (
                Some(c.restitution / accurate.restitution - 1.0),
                Some(c.contact_time_s / accurate.contact_time_s - 1.0),
            ),
            Err(CollisionError::Budget(crate::numerics::ode::Limit::Time)) => {
                return Err(CollisionError::Budget(crate::numerics::ode::Limit::Time));
            }
            Err(_) => (None, None),
        };
        coarser.push(StepError {
            multiple: k,
            timestep_s: h,
            stability_margin: critical / h,
            restitution_error: de,
            contact_time_error: dtc,
        });
    }
    // the slope of ln|error| against ln dt over the stable rows (t_c counted in steps
    // jumps by whole steps, so two rows alone can show any slope)
    let order = |f: &dyn Fn(&StepError) -> Option<Real>| -> Option<Real> {
        let pts: Vec<(Real, Real)> = coarser
            .iter()
            .filter(|r| r.stability_margin > 2.0)
            .filter_map(|r| f(r).filter(|e| e.abs() > 1e-9).map(|e| (r.multiple.ln(), e.abs().ln())))
            .collect();
        if pts.len() < 2 {
            return None;
        }
        let n = pts.len() as Real;
        let (mx, my) = (
            pts.iter().map(|p| p.0).sum::<Real>() / n,
            pts.iter().map(|p| p.1).sum::<Real>() / n,
        );
        let sxx: Real = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
        let sxy: Real = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        Some(sxy / sxx)
    };
    Ok(Timestep {
        timestep_s: dt,
        critical_timestep_s: critical,
        stability_margin: critical / dt,
        restitution_error: coarser[0].restitution_error.unwrap_or(Real::NAN),
        contact_time_error: coarser[0].contact_time_error.unwrap_or(Real::NAN),
        limited_by_stability: dt < by_contact,
        restitution_order: order(&|s| s.restitution_error),
        contact_time_order: order(&|s| s.contact_time_error),
        coarser,
    })
}

fn warnings(conventions: &[Convention], mismatch: &[Mismatch], timestep: &Timestep) -> Vec<String> {
    let mut w: Vec<String> = conventions
        .iter()
        .filter(|c| c.relative_size.abs() > WARNING_THRESHOLD)
        .map(|c| {
            format!(
                "{} ({}: {:+.2} %{})",
                c.description,
                c.name,
                100.0 * c.relative_size,
                if c.compensated {
                    ", compensated in the export"
                } else {
                    ""
                }
            )
        })
        .collect();
    let worst = |f: &dyn Fn(&Mismatch) -> Real| {
        mismatch.iter().map(|m| (f(m), m.granulab.speed)).fold(
            (0.0, 0.0),
            |a: (Real, Real), b| if b.0.abs() > a.0.abs() { b } else { a },
        )
    };
    let (de, ve) = worst(&|m| m.code.restitution / m.granulab.restitution - 1.0);
    let (dt, vt) = worst(&|m| m.code.contact_time_s / m.granulab.contact_time_s - 1.0);
    let (df, vf) = worst(&|m| m.code.max_force_n / m.granulab.max_force_n - 1.0);
    let parts: Vec<String> = [
        ("restitution", de, ve),
        ("contact time", dt, vt),
        ("peak force", df, vf),
    ]
    .iter()
    .filter(|(_, d, _)| d.abs() > WARNING_THRESHOLD)
    .map(|(name, d, v)| format!("{name} by up to {:+.1} % (at {v} m/s)", 100.0 * d))
    .collect();
    if !parts.is_empty() {
        w.push(format!(
            "across the velocity range the code's model departs from granulab's law: {}; see mismatch",
            parts.join(", ")
        ));
    }
    w.extend(step_warnings(timestep));
    w
}

/// What the recommended step does to e and t_c, in words.
fn step_warnings(t: &Timestep) -> Vec<String> {
    let mut w = Vec::new();
    if t.limited_by_stability {
        w.push(format!(
            "the recommended step {:.3e} s is the stability limit {:.3e} s over a margin of {MIN_STABILITY_MARGIN} (the contact time / {PRODUCTION_STEPS_PER_CONTACT} would be above it)",
            t.timestep_s, t.critical_timestep_s
        ));
    }
    let order = |p: Option<Real>| match p {
        Some(p) => format!("it scales as dt^{p:.1} (measured over the tabulated steps)"),
        None => "its order could not be measured".into(),
    };
    for (name, err, p) in [
        ("restitution", t.restitution_error, t.restitution_order),
        ("contact time", t.contact_time_error, t.contact_time_order),
    ] {
        if !err.is_finite() {
            w.push(format!(
                "at the recommended step velocity Verlet does not complete the impact; its {name} is not defined there: use a smaller step"
            ));
        } else if err.abs() > WARNING_THRESHOLD {
            w.push(format!(
                "at the recommended step velocity Verlet changes the {name} by {:+.2} %; {}; see timestep.coarser",
                100.0 * err,
                order(p)
            ));
        }
    }
    w
}
