//! The planner of a compression test and of a series: a spec checked (every problem at
//! once, each at its field), the granule and its law against the plates, the machine,
//! the breakage policy, the program expanded and sized against the budget, the model
//! report and the echo of what will run.

use super::dry_run::DryRun;
use super::hardening_spec::HardeningReport;
use super::machine::draw_breakage_force;
use super::program::{ExecutedStep, Program, Step, Until};
use super::run::{MAX_SAMPLES, estimate_pretest_steps, estimate_samples_breaking};
use super::spec::{
    CompressionSpec, DENSITY_WITHOUT_PRESET_KG_M3, MAX_BREAKAGE_FORCE_N, MAX_DIAMETER_M, MAX_FALL_TIME_S,
};
use super::{Breakage, Machine, Specimen};
use crate::contact::AnyLaw;
use crate::contact::field_problem::{FieldProblem, Problems};
use crate::contact::geometry::sphere_mass;
use crate::impact::effects::Effect;
use crate::materials::Material;
use crate::materials::granule::{GranuleRules, LawSpec, ResolvedGranule};
use crate::math::{Real, readable};

/// A test ready to run, with what it reports about itself.
#[derive(Clone, Debug)]
pub struct CompressionPlan {
    /// The granule.
    pub specimen: Specimen,
    /// The program.
    pub program: Program,
    /// Its steps, cycles expanded.
    pub steps: Vec<ExecutedStep>,
    /// The machine.
    pub machine: Machine,
    /// Breakage and its detection.
    pub breakage: Breakage,
    /// What will run.
    pub echo: CompressionEcho,
    /// The model report.
    pub report: Vec<Effect>,
}

/// The model of a test, for the echo.
#[derive(Clone, Debug, PartialEq)]
pub struct CompressionEcho {
    /// Preset used, if any.
    pub material: Option<String>,
    /// The law of each contact with its effective constants.
    pub law: AnyLaw,
    /// Where the law's parameters came from.
    pub parameter_route: &'static str,
    /// The plates in words.
    pub plates: &'static str,
    /// d1, m.
    pub diameter: Real,
    /// ρ1, kg/m³.
    pub density: Real,
    /// The machine.
    pub machine: Machine,
    /// Breakage and its detection.
    pub breakage: Breakage,
    /// Cyclic hardening.
    pub hardening: HardeningReport,
    /// Which granule the test is: (F_B − mean)/std of the preset's breakage force (Table 3).
    pub breakage_force_z: Option<Real>,
}

/// The words for the plates.
fn plates_name(steel: bool) -> &'static str {
    if steel {
        "steel plates (E = 210 GPa, ν = 0.25), the rig's"
    } else {
        "rigid plates"
    }
}

/// Check a spec and plan the test, without running it. An empty list of problems means
/// a part could not be read (its reader reported why).
pub fn plan(spec: &CompressionSpec) -> Result<CompressionPlan, Vec<FieldProblem>> {
    let mut p = Problems::default();
    let rules = GranuleRules {
        max_diameter: MAX_DIAMETER_M,
        density_default: Some(DENSITY_WITHOUT_PRESET_KG_M3),
        compression_law: true,
    };
    let g = spec.granule.resolve(&rules, &mut p).map_err(|e| vec![e])?;
    let machine = spec.machine.machine(&mut p);
    let detection = spec.detection.detection(&mut p);
    if let Some(f) = spec.breakage.force {
        p.range("breakage/force_n", f, 0.0, MAX_BREAKAGE_FORCE_N, true);
    }
    let fall_time = (spec.breakage.fall_time).map_or(detection.fall_time, |t| {
        p.range("breakage/fall_time_s", t, 0.0, MAX_FALL_TIME_S, false)
    });
    let residual_fraction = (spec.breakage.residual_fraction).map_or(detection.residual_fraction, |r| {
        p.range("breakage/residual_fraction", r, 0.0, 0.99, false)
    });
    let steps = expand(&spec.program, &mut p);
    if !p.0.is_empty() || spec.granule.law == LawSpec::Unreadable {
        return Err(p.0);
    }
    let contact = g.assemble()?;
    let d = g.granule.diameter;
    let breakage = Breakage {
        force: breakage_force(spec, g.preset)?,
        fall_time,
        residual_fraction,
        ..detection
    };
    let first_force = force_criteria(&spec.program.steps, "").first().map(|c| c.1);
    let (hardening, hardening_report) = (spec.hardening)
        .resolve(g.preset, &contact.law, d, first_force)
        .map_err(|e| vec![e])?;
    let specimen = Specimen {
        law: contact.law,
        diameter: d,
        mass: sphere_mass(d, g.granule.density),
        hardening,
    };
    let dry = DryRun {
        breakage_on: breakage.force.is_some(),
        breakage_force: breakage.force,
        specimen: Some(&specimen),
        trigger_force: spec.program.pretest.map(|p| p.trigger_force),
    };
    dry.check(&steps)
        .map_err(|e| vec![FieldProblem::at(&e.field_path(), e.message)])?;
    within_budget(&specimen, &spec.program, &steps, &machine, &breakage).map_err(|e| vec![e])?;
    if !enabled(spec, g.preset) {
        above_breakage(&spec.program, g.preset).map_err(|e| vec![e])?;
    }
    let steel = g.partner != crate::contact::assembly::Partner::Rigid;
    let report = super::model_report::report(&specimen, &spec.program, &machine, &g, &contact, breakage.force);
    let echo = echo(spec, &g, &contact, steel, machine, breakage, hardening_report);
    Ok(CompressionPlan {
        specimen,
        program: spec.program.clone(),
        steps,
        machine,
        breakage,
        echo,
        report,
    })
}

fn echo(
    spec: &CompressionSpec,
    g: &ResolvedGranule,
    contact: &crate::contact::assembly::Contact,
    steel: bool,
    machine: Machine,
    breakage: Breakage,
    hardening: HardeningReport,
) -> CompressionEcho {
    CompressionEcho {
        material: spec.granule.material.clone(),
        law: contact.law,
        parameter_route: contact.parameter_route,
        plates: plates_name(steel),
        diameter: g.granule.diameter,
        density: g.granule.density,
        machine,
        breakage,
        hardening,
        breakage_force_z: g.preset.zip(breakage.force).and_then(|(m, f)| {
            let s = m.breakage_force.std.filter(|s| *s > 0.0)?;
            Some((f - m.breakage_force.value) / s)
        }),
    }
}

/// The program's steps with cycles expanded; problems at their fields.
pub fn expand(program: &Program, p: &mut Problems) -> Vec<ExecutedStep> {
    program.expand().unwrap_or_else(|es| {
        p.0.extend(es.iter().map(|e| FieldProblem::at(&e.field_path(), e.message.clone())));
        Vec::new()
    })
}

/// Whether the granule can break: as asked, else when a force is given or a preset has one.
fn enabled(spec: &CompressionSpec, preset: Option<&Material>) -> bool {
    let b = &spec.breakage;
    b.enabled.unwrap_or(b.force.is_some() || preset.is_some())
}

/// The breakage force: as given, else drawn from the preset's mean and standard
/// deviation (seeded); `None` with breakage off.
fn breakage_force(spec: &CompressionSpec, preset: Option<&Material>) -> Result<Option<Real>, Vec<FieldProblem>> {
    let b = &spec.breakage;
    // the granule's name is checked whether or not the granule can break
    let mean = mean_granule(b)?;
    if !enabled(spec, preset) {
        return Ok(None);
    }
    let seed = b.seed.unwrap_or(super::spec::DEFAULT_SEED);
    let drawn = preset.map(|m| {
        let f = &m.breakage_force;
        if mean {
            f.value
        } else {
            draw_breakage_force(f.value, f.std.unwrap_or(0.0), seed)
        }
    });
    match b.force.or(drawn) {
        Some(f) => Ok(Some(f)),
        None => Err(vec![FieldProblem::at(
            "breakage/force_n",
            "is required for breakage without a material preset",
        )]),
    }
}

/// Whether the test is of the preset's mean granule (`granule: mean`): its breakage force
/// the preset's mean instead of a draw.
fn mean_granule(b: &super::spec::BreakageSpec) -> Result<bool, Vec<FieldProblem>> {
    let problem = |m: String| Err(vec![FieldProblem::at("granule", m)]);
    match b.granule.as_deref() {
        None | Some("drawn") => Ok(false),
        Some("mean") if b.force.is_some() => problem(
            "the mean granule takes the preset's mean breakage force, but breakage.force_n is given: send one of them"
                .into(),
        ),
        Some("mean") => Ok(true),
        Some(o) => problem(format!(
            "{o:?} is not a granule: drawn (the breakage force drawn from the preset's spread, seeded by breakage.seed) or mean (the preset's mean granule)"
        )),
    }
}

/// Refuse before running what would take more samples than one test may record.
fn within_budget(
    specimen: &Specimen,
    program: &Program,
    steps: &[ExecutedStep],
    machine: &Machine,
    breakage: &Breakage,
) -> Result<(), FieldProblem> {
    // the pretest's approach is computed at the sampling rate too (not recorded)
    if let Some(pt) = &program.pretest {
        let n = estimate_pretest_steps(specimen, pt, machine);
        if n > MAX_SAMPLES {
            return Err(FieldProblem::at(
                "program/pretest/speed_m_per_s",
                format!(
                    "a pretest at {} m/s to {} N would take about {} machine steps at {} Hz; one test may take at most {} (a faster approach, a lower trigger force or a lower sampling rate)",
                    readable(pt.speed),
                    readable(pt.trigger_force),
                    readable(n),
                    readable(machine.sampling_hz),
                    readable(MAX_SAMPLES)
                ),
            ));
        }
    }
    let samples = estimate_samples_breaking(specimen, steps, machine, breakage);
    if samples > MAX_SAMPLES {
        return Err(FieldProblem::at(
            "program",
            format!(
                "the program would record about {} samples at {} Hz; one test may record at most {} (fewer cycles, a lower sampling rate or a higher speed)",
                readable(samples),
                readable(machine.sampling_hz),
                readable(MAX_SAMPLES)
            ),
        ));
    }
    Ok(())
}

/// With breakage off, a force criterion above the preset's breakage force (mean + 3σ) is
/// refused: the granule would have broken there.
fn above_breakage(program: &Program, preset: Option<&Material>) -> Result<(), FieldProblem> {
    let Some(m) = preset else { return Ok(()) };
    let (mean, std) = (m.breakage_force.value, m.breakage_force.std.unwrap_or(0.0));
    let Some((path, f)) = force_criteria(&program.steps, "program/steps")
        .into_iter()
        .find(|(_, f)| *f > mean + 3.0 * std)
    else {
        return Ok(());
    };
    Err(FieldProblem::at(
        &path,
        format!(
            "{} N is above the breakage force of this material ({} ± {} N, Table 3): switch breakage on, or ask for less",
            readable(f),
            readable(mean),
            readable(std)
        ),
    ))
}

/// Every force criterion of a program with its field path.
pub fn force_criteria(steps: &[Step], at: &str) -> Vec<(String, Real)> {
    let mut out = Vec::new();
    for (i, s) in steps.iter().enumerate() {
        match s {
            Step::Load {
                until: Until::Force(f), ..
            } => out.push((format!("{at}/{i}/until/force_n"), *f)),
            Step::Cycle { steps, .. } => out.extend(force_criteria(steps, &format!("{at}/{i}/steps"))),
            _ => {}
        }
    }
    out
}
