//! One export: the code's inputs fitted to granulab's calibration at the check velocity,
//! the check script, the step to use, what the code will compute across the user's
//! velocity range, and the mismatch between the code's model and granulab's law there.

use super::codes::{self, CheckRun, Convention, Inputs, Model, Parameter, Setup};
use super::collision::{Collision, CollisionError, collide_law, collide_law_verlet};
use super::conventions::conventions;
use super::fit::{Aim, FitError, fit};
use crate::math::Real;
use std::time::Instant;

/// Steps per contact time of the check scripts (their discretisation error in e and t_c
/// stays below 3e-4 in every code; tests/dem_codes.rs).
pub const CHECK_STEPS_PER_CONTACT: f64 = 10000.0;
/// Steps per shortest contact time of the recommended production step.
pub const PRODUCTION_STEPS_PER_CONTACT: f64 = 50.0;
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
#[derive(Clone, Copy, Debug, PartialEq)]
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

/// Export `model` for `setup`, calibrated on `references` (the first is the check
/// velocity; `setup.reference_speed` must be its speed).
pub fn export(
    model: Model,
    setup: &Setup,
    references: &[Reference],
    deadline: Option<Instant>,
) -> Result<Export, ExportError> {
    let first = references[0];
    let fitted = fit(
        model,
        setup,
        Aim {
            speed: first.speed,
            restitution: first.restitution,
            contact_time_s: first.contact_time_s,
        },
        deadline,
    )?;
    let inputs = fitted.inputs;
    let law = model.law(setup, inputs);
    let m = setup.granule.mass;
    let mut predicted = Vec::with_capacity(references.len());
    for r in references {
        predicted.push(reference(r.speed, &collide_law(&law, m, r.speed, deadline)?));
    }
    let mismatch = references
        .iter()
        .zip(&predicted)
        .map(|(g, c)| Mismatch { granulab: *g, code: *c })
        .collect::<Vec<_>>();
    // the step
    let tc_min = predicted
        .iter()
        .map(|p| p.contact_time_s)
        .fold(Real::INFINITY, Real::min);
    let v_max = predicted.iter().map(|p| p.speed).fold(0.0, Real::max);
    let k_max = law.max_tangent_stiffness(law.max_overlap_bound(m, v_max));
    let critical = 2.0 * (m / k_max).sqrt();
    let dt = tc_min / PRODUCTION_STEPS_PER_CONTACT;
    let stepped = collide_law_verlet(&law, m, first.speed, dt, deadline)?;
    let timestep = Timestep {
        timestep_s: dt,
        critical_timestep_s: critical,
        stability_margin: critical / dt,
        restitution_error: stepped.restitution / fitted.collision.restitution - 1.0,
        contact_time_error: stepped.contact_time_s / fitted.collision.contact_time_s - 1.0,
    };
    let check_dt = fitted.collision.contact_time_s / CHECK_STEPS_PER_CONTACT;
    let check = CheckRun {
        speed: first.speed,
        dt: check_dt,
        steps: (1.5 * CHECK_STEPS_PER_CONTACT).ceil() as u64,
    };
    let conventions = conventions(model, setup, inputs, first.speed, deadline)?;
    let warnings = warnings(&conventions, &fitted.collision, &first, &mismatch, &timestep);
    Ok(Export {
        model,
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

fn warnings(
    conventions: &[Convention],
    fitted: &Collision,
    aim: &Reference,
    mismatch: &[Mismatch],
    timestep: &Timestep,
) -> Vec<String> {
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
    let e_miss = fitted.restitution / aim.restitution - 1.0;
    if e_miss.abs() > 1e-9 {
        w.push(format!(
            "the model cannot give the calibrated restitution {:.4} (the undamped end gives {:.4}); the export uses its undamped end",
            aim.restitution, fitted.restitution
        ));
    }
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
    if timestep.restitution_error.abs() > WARNING_THRESHOLD {
        w.push(format!(
            "at the recommended step velocity Verlet changes the restitution by {:+.2} %; a smaller step reduces it as dt²",
            100.0 * timestep.restitution_error
        ));
    }
    w
}
