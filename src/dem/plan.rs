//! One export from start to end: granulab's impact engine on the granule's law at each
//! velocity of the user's range (the calibration), then the code's inputs fitted to it
//! and everything [`export`] answers. The API only parses, calls this and serializes.

use super::codes::{Model, Setup};
use super::export::{Export, ExportError, FitMode, Reference, export};
use crate::impact::{EndReason, ImpactError, ImpactScene, SolverOptions, simulate};
use crate::math::Real;
use std::time::Instant;

/// What an export is asked for.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The code's model.
    pub model: Model,
    /// The granule and wall as the codes see them.
    pub setup: Setup,
    /// granulab's impact at each velocity of the range, in the user's order.
    pub scenes: Vec<(ImpactScene, SolverOptions)>,
    /// A restitution measured on the free-fall rig, used at every velocity instead of
    /// the law's (the law still gives the contact time and peak force).
    pub measured_restitution: Option<Real>,
    /// How the inputs are fitted to the calibration.
    pub fit: FitMode,
}

/// Why a plan failed.
#[derive(Clone, Debug, thiserror::Error)]
pub enum PlanError {
    /// granulab's impact engine refused the calibration's impact at velocity `index`.
    #[error("the calibration's impact at velocity {index} failed: {error}")]
    Engine {
        /// Index into the range.
        index: usize,
        /// The engine's error.
        error: ImpactError,
    },
    /// The calibration's impact ran past the deadline.
    #[error("the calibration ran out of time")]
    OutOfTime,
    /// The fit or the export failed.
    #[error(transparent)]
    Export(#[from] ExportError),
}

/// granulab's impact engine at each velocity: the calibration the export is fitted to.
pub fn calibrate(plan: &Plan, deadline: Option<Instant>) -> Result<Vec<Reference>, PlanError> {
    let mut refs = Vec::with_capacity(plan.scenes.len());
    for (index, (scene, options)) in plan.scenes.iter().enumerate() {
        let r = simulate(scene, &SolverOptions { deadline, ..*options })
            .map_err(|error| PlanError::Engine { index, error })?;
        if r.solver.end_reason == EndReason::TimeLimit {
            return Err(PlanError::OutOfTime);
        }
        refs.push(Reference {
            speed: scene.velocity,
            restitution: plan.measured_restitution.unwrap_or(r.restitution),
            contact_time_s: r.contact_time_s,
            max_force_n: r.max_force_n,
        });
    }
    Ok(refs)
}

/// The calibration and the export fitted to it.
pub fn run(plan: &Plan, deadline: Option<Instant>) -> Result<(Vec<Reference>, Export), PlanError> {
    let refs = calibrate(plan, deadline)?;
    let x = export(plan.model, &plan.setup, &refs, plan.fit, deadline)?;
    Ok((refs, x))
}
