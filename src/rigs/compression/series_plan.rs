//! The planner of a series: a [`SeriesSpec`] checked, its defaults (100 granules, seed 1,
//! breakage on) applied and its size refused before running beyond the samples of one
//! request (each granule as drawn, to its own breakage force).

use super::dry_run::DryRun;
use super::plan::expand;
use super::program::ExecutedStep;
use super::run::{MAX_SAMPLES, estimate_samples_breaking};
use super::spec::{DEFAULT_SEED, SERIES_DEFAULT_REPEATS, SERIES_REPEATS, SeriesSpec};
use super::{Breakage, Machine};
use crate::contact::field_problem::{FieldProblem, Problems};
use crate::materials::Material;
use crate::materials::granule::preset;
use crate::math::readable;

/// Samples one series may record, as a multiple of one test's.
const SERIES_SAMPLE_FACTOR: f64 = 2.0;

/// A series ready to run.
#[derive(Clone, Debug)]
pub struct SeriesPlan {
    /// The preset whose variability is drawn.
    pub material: &'static Material,
    /// Granules.
    pub repeats: usize,
    /// Seed of the draws.
    pub seed: u64,
    /// The program's steps.
    pub steps: Vec<ExecutedStep>,
    /// The machine.
    pub machine: Machine,
    /// Break detection (each granule's force is drawn).
    pub detection: Breakage,
    /// Whether the granules can break.
    pub breakage: bool,
}

/// Check a series and plan it, without running it.
pub fn plan_series(spec: &SeriesSpec) -> Result<SeriesPlan, Vec<FieldProblem>> {
    let material = preset(&spec.material).map_err(|e| vec![e])?;
    let mut p = Problems::default();
    let (lo, hi) = SERIES_REPEATS;
    let repeats = p.count("repeats", spec.repeats.unwrap_or(SERIES_DEFAULT_REPEATS), lo, hi);
    let machine = spec.machine.machine(&mut p);
    let detection = spec.detection.detection(&mut p);
    let steps = expand(&spec.program, &mut p);
    p.finish()?;
    let plan = SeriesPlan {
        material,
        repeats,
        seed: spec.seed.unwrap_or(DEFAULT_SEED),
        steps,
        machine,
        detection,
        breakage: spec.breakage.unwrap_or(true),
    };
    let dry = DryRun {
        breakage_on: plan.breakage,
        breakage_force: None,
        specimen: None,
        trigger_force: None,
    };
    dry.check(&plan.steps)
        .map_err(|e| vec![FieldProblem::at(&e.field_path(), e.message)])?;
    within_budget(&plan).map_err(|e| vec![e])?;
    Ok(plan)
}

fn within_budget(s: &SeriesPlan) -> Result<(), FieldProblem> {
    let samples: f64 = (0..s.repeats)
        .map(|i| {
            let (spec, fb) = super::series::draw(s.material, s.seed, i, s.breakage);
            let b = Breakage {
                force: fb,
                ..s.detection
            };
            estimate_samples_breaking(&spec, &s.steps, &s.machine, &b)
        })
        .sum();
    let most = SERIES_SAMPLE_FACTOR * MAX_SAMPLES;
    if samples <= most {
        return Ok(());
    }
    Err(FieldProblem::at(
        "repeats",
        format!(
            "{} granules of this program would record about {} samples; one series may record at most {} (fewer granules or cycles, or a lower sampling rate)",
            s.repeats,
            readable(samples),
            readable(most)
        ),
    ))
}
