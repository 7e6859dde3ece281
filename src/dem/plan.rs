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

/// E2 of the second granule when the law has no E* (it does not enter), Pa.
pub const MODULUS_NOT_ENTERING_PA: Real = 1e9;

/// E2 and ν2 of the second granule of a granule–granule calibration, with its diameter
/// (m): the granule's own E1 (the law's `law.0`, else the preset's Table 3 value, else
/// route B's E1/(1−ν1²) at this diameter times (1−ν1²)) and ν1 (the law's `law.1`, else
/// the setup's); `None` when no E1 is known and the law's E* needs it (`e_star`).
pub fn twin_body(
    preset: Option<&crate::materials::Material>,
    law: (Option<Real>, Option<Real>),
    setup: &Setup,
    e_star: bool,
) -> Option<(crate::contact::geometry::ElasticBody, Real)> {
    let plate = crate::materials::library().target.elastic_body();
    let nu1 = law.1.unwrap_or(setup.granule.poisson_ratio);
    let diameter = 2.0 * setup.granule.radius;
    let e1 = law
        .0
        .or_else(|| preset.and_then(|m| m.elastic_body()).map(|b| b.youngs_modulus))
        .or_else(|| {
            preset
                .and_then(|m| m.route_b_set(plate, diameter))
                .map(|(_, reduced)| reduced * (1.0 - nu1 * nu1))
        })
        .or((!e_star).then_some(MODULUS_NOT_ENTERING_PA))?;
    let body = crate::contact::geometry::ElasticBody {
        youngs_modulus: e1,
        poisson_ratio: nu1,
    };
    Some((body, diameter))
}

/// The calibration of one contact and the export fitted to it, each failure with the
/// contact it belongs to.
pub fn run_contact(
    plan: &Plan,
    deadline: Option<Instant>,
) -> Result<(Vec<Reference>, Export), (Vec<Reference>, PlanError)> {
    let refs = calibrate(plan, deadline).map_err(|e| (Vec::new(), e))?;
    match export(plan.model, &plan.setup, &refs, plan.fit, deadline) {
        Ok(x) => Ok((refs, x)),
        Err(e) => Err((refs, e.into())),
    }
}

/// The granule as the codes see it, for a granule of diameter `d` (m) and density `rho`
/// (kg/m³), and where ν1 came from: the request's, the preset's assumed ν1, else 0.25.
pub fn setup_of(
    poisson_ratio: Option<Real>,
    preset: Option<&crate::materials::Material>,
    (d, rho): (Real, Real),
    wall: Option<crate::contact::geometry::ElasticBody>,
    check_speed: Real,
) -> (Setup, &'static str) {
    let (poisson_ratio, source) = match (poisson_ratio, preset) {
        (Some(nu), _) => (nu, "the request"),
        (None, Some(m)) => (m.poisson_ratio.value, "the preset's assumed ν1"),
        (None, None) => (0.25, "assumed 0.25 (give poisson_ratio)"),
    };
    let setup = Setup {
        granule: super::GranuleData {
            radius: 0.5 * d,
            density: rho,
            mass: crate::math::PI / 6.0 * d.powi(3) * rho,
            poisson_ratio,
        },
        wall,
        reference_speed: check_speed,
        contact: super::codes::Contact::Wall,
    };
    (setup, source)
}
