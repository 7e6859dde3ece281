//! `POST /api/v1/dem-export`: a calibration exported as a LAMMPS, LIGGGHTS or Yade
//! contact model with a runnable check script. The calibration is granulab's impact
//! engine on the request's granule and law (the impact route's fields) at each velocity;
//! the fit, the code models and the script are `crate::dem`'s.

use super::AppState;
use super::error::ApiError;
use super::impact_request::{ImpactRequest, engine_error, prepare, target};
use super::json::ApiSplit;
use super::validate::Checker;
use crate::contact::AnyLaw;
use crate::contact::assembly::Partner;
use crate::dem::codes::{Code, Contact, Convention, Model, Parameter};
use crate::dem::collision::CollisionError;
use crate::dem::export::{Mismatch, Reference, StepError, Timestep};
use crate::dem::fit::FitError;
use crate::dem::{Export, ExportError, FitMode, Plan, PlanError, Setup};
use crate::materials::{Material, library};
use crate::numerics::ode::Limit;
use axum::Json;
use axum::extract::State;
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Most velocities of one export.
pub const MAX_VELOCITIES: usize = 50;
/// Slowest impact of an export, m/s (slower contacts are resting ones, not impacts).
pub const MIN_VELOCITY_M_PER_S: f64 = 1e-3;

/// The export's own fields (the granule, law and target are the impact route's).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DemRequest {
    /// `lammps`, `liggghts` or `yade`.
    pub code: String,
    /// The code's model family.
    pub model: String,
    /// The velocity range of the user's simulation, m/s.
    pub velocities_m_per_s: Vec<f64>,
    /// The check script's velocity, one of the range's (default: the slowest).
    pub check_velocity_m_per_s: Option<f64>,
    /// `range` (least squares over the range, the default) or `check_velocity`.
    pub fit: Option<String>,
    /// ν1 for the code's Hertz models (default: the preset's assumed ν1, else 0.25).
    pub poisson_ratio: Option<f64>,
    /// A restitution measured on the free-fall rig (the drop analysis's e_n), used at
    /// every velocity instead of the law's.
    pub measured_restitution: Option<f64>,
    /// Add the mismatch chart (SVG).
    pub svg: Option<bool>,
    /// The contacts exported: `wall`, `particle` (default both).
    pub contacts: Option<Vec<String>>,
}

#[derive(Serialize)]
struct ParameterOut {
    name: String,
    value: f64,
    unit: &'static str,
    meaning: String,
}

#[derive(Serialize)]
struct PointOut {
    velocity_m_per_s: f64,
    restitution: f64,
    contact_time_s: f64,
    max_force_n: f64,
}

#[derive(Serialize)]
struct MismatchOut {
    velocity_m_per_s: f64,
    granulab: PointOut,
    code: PointOut,
    restitution_relative_difference: f64,
    contact_time_relative_difference: f64,
    max_force_relative_difference: f64,
}

#[derive(Serialize)]
struct TimestepOut {
    timestep_s: f64,
    critical_timestep_s: f64,
    stability_margin: f64,
    restitution_error_at_timestep: f64,
    contact_time_error_at_timestep: f64,
    restitution_error_order: Option<f64>,
    contact_time_error_order: Option<f64>,
    limited_by_stability: bool,
    minimum_stability_margin: f64,
    coarser: Vec<StepErrorOut>,
    basis: &'static str,
}

#[derive(Serialize)]
struct StepErrorOut {
    multiple: f64,
    timestep_s: f64,
    stability_margin: f64,
    restitution_error: Option<f64>,
    contact_time_error: Option<f64>,
}

#[derive(Serialize)]
struct FitOut {
    mode: &'static str,
    weights: &'static str,
    check_velocity_m_per_s: f64,
    iterations: u32,
}

#[derive(Serialize)]
struct ConventionOut {
    name: &'static str,
    description: String,
    relative_size: f64,
    compensated: bool,
}

#[derive(Serialize)]
struct CheckOut {
    velocity_m_per_s: f64,
    timestep_s: f64,
    steps: u64,
    file_name: &'static str,
    command: String,
    prints: &'static str,
}

#[derive(Serialize)]
struct CalibrationOut {
    source: String,
    law: Value,
    target: String,
    diameter_m: f64,
    density_kg_m3: f64,
    mass_kg: f64,
    poisson_ratio: f64,
    poisson_ratio_source: &'static str,
    restitution_source: &'static str,
    particle_partner: &'static str,
    /// The effects of the calibration's impact (at the check velocity) and whether the
    /// engine modelled them.
    model_report: Vec<crate::rigs::drop::effects::Effect>,
}

#[derive(Serialize)]
struct ExportOut {
    code: &'static str,
    code_version: &'static str,
    model: &'static str,
    model_description: &'static str,
    stiffness_note: &'static str,
    calibration: CalibrationOut,
    fit: FitOut,
    contacts: Vec<&'static str>,
    /// The granule–wall contact, at the top level.
    #[serde(flatten)]
    wall: Option<ContactOut>,
    #[serde(skip_serializing_if = "Option::is_none")]
    particle: Option<ContactOut>,
}

/// One contact's export.
#[derive(Serialize)]
struct ContactOut {
    parameters: Vec<ParameterOut>,
    input: String,
    check: CheckOut,
    timestep_s: f64,
    timestep: TimestepOut,
    predicted: Vec<PointOut>,
    mismatch: Vec<MismatchOut>,
    conventions: Vec<ConventionOut>,
    warnings: Vec<String>,
    fit_iterations: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    chart_svg: Option<String>,
}

fn point(r: &Reference) -> PointOut {
    PointOut {
        velocity_m_per_s: r.speed,
        restitution: r.restitution,
        contact_time_s: r.contact_time_s,
        max_force_n: r.max_force_n,
    }
}

fn mismatch_out(m: &Mismatch) -> MismatchOut {
    MismatchOut {
        velocity_m_per_s: m.granulab.speed,
        granulab: point(&m.granulab),
        code: point(&m.code),
        restitution_relative_difference: m.code.restitution / m.granulab.restitution - 1.0,
        contact_time_relative_difference: m.code.contact_time_s / m.granulab.contact_time_s - 1.0,
        max_force_relative_difference: m.code.max_force_n / m.granulab.max_force_n - 1.0,
    }
}

fn timestep_out(t: &Timestep) -> TimestepOut {
    TimestepOut {
        timestep_s: t.timestep_s,
        critical_timestep_s: t.critical_timestep_s,
        stability_margin: t.stability_margin,
        restitution_error_at_timestep: t.restitution_error,
        contact_time_error_at_timestep: t.contact_time_error,
        restitution_error_order: t.restitution_order,
        contact_time_error_order: t.contact_time_order,
        limited_by_stability: t.limited_by_stability,
        minimum_stability_margin: crate::dem::export::MIN_STABILITY_MARGIN,
        coarser: t.coarser.iter().map(step_error_out).collect(),
        basis: "the shortest contact time of the range / 50, at most the critical step over the minimum stability margin; critical: velocity Verlet's 2/ω at the tangent stiffness of the largest overlap of the fastest impact; errors: granulab's velocity Verlet on the code's force law at that step (and at 2, 5 and 10 times it), at the check velocity, against the accurate collision; orders: the slope of ln|error| against ln dt over the tabulated steps with a stability margin above 2 (t_c counted in steps jumps by whole steps)",
    }
}

fn step_error_out(s: &StepError) -> StepErrorOut {
    StepErrorOut {
        multiple: s.multiple,
        timestep_s: s.timestep_s,
        stability_margin: s.stability_margin,
        restitution_error: s.restitution_error,
        contact_time_error: s.contact_time_error,
    }
}

fn convention_out(c: &Convention) -> ConventionOut {
    ConventionOut {
        name: c.name,
        description: c.description.clone(),
        relative_size: c.relative_size,
        compensated: c.compensated,
    }
}

fn parameter_out(p: &Parameter) -> ParameterOut {
    ParameterOut {
        name: p.name.clone(),
        value: p.value,
        unit: p.unit,
        meaning: p.meaning.clone(),
    }
}

/// Fields of the impact route that an export does not use, refused by name.
const NOT_USED: [(&str, &str); 10] = [
    ("velocity_m_per_s", "give the range as velocities_m_per_s"),
    ("angle_deg", "the export calibrates normal impacts"),
    ("spin_rad_per_s", "the export calibrates normal impacts"),
    ("tangential", "the export calibrates the normal contact (frictionless)"),
    ("prior_max_overlap_m", "the export calibrates a virgin contact"),
    ("curve_points", "the export returns no curves"),
    ("initial_gap_m", "the export starts at contact"),
    ("gravity_m_per_s2", "the export neglects gravity during the contact"),
    ("record_flight", "the export records no flight"),
    ("solver", "the calibration runs the impact engine's auto method"),
];

/// Check the export's own fields: the model, the fit's mode, the check velocity and the
/// contacts.
fn check(req: &DemRequest, keys: &[String]) -> Result<(Model, FitMode, f64, Vec<Contact>), ApiError> {
    let mut c = Checker::default();
    let contacts = contacts(req.contacts.as_deref(), &mut c);
    for (field, why) in NOT_USED {
        if keys.iter().any(|k| k == field) {
            c.push(&format!("/{field}"), format!("is not used by the DEM export: {why}"));
        }
    }
    let code = Code::from_name(&req.code);
    if code.is_none() {
        c.push(
            "/code",
            format!(
                "{:?} is not a DEM code granulab exports to: lammps, liggghts or yade",
                req.code
            ),
        );
    }
    let model = code.and_then(|code| {
        let m = Model::from_names(code, &req.model);
        if m.is_none() && req.model == "edinburgh" {
            c.push(
                "/model",
                "\"edinburgh\" (LIGGGHTS' Edinburgh elasto-plastic model, the code that runs the power_law_plastic law's family) is not exported yet: its inputs are not checked against the code; export the power_law_plastic law to hooke, hertz, thornton_ning or hooke/hysteresis, which are fitted to its impacts".to_string(),
            );
        } else if m.is_none() {
            let known: Vec<_> = code.models().iter().map(|m| m.name()).collect();
            c.push(
                "/model",
                format!(
                    "{:?} is not a model of {}: {}",
                    req.model,
                    code.name(),
                    known.join(", ")
                ),
            );
        }
        m
    });
    let n = req.velocities_m_per_s.len();
    if n == 0 || n > MAX_VELOCITIES {
        c.push(
            "/velocities_m_per_s",
            format!("has {n} velocities: give 1 to {MAX_VELOCITIES}"),
        );
    }
    for (i, v) in req.velocities_m_per_s.iter().enumerate().take(MAX_VELOCITIES) {
        c.range(
            &format!("/velocities_m_per_s/{i}"),
            *v,
            MIN_VELOCITY_M_PER_S,
            100.0,
            false,
        );
    }
    let slowest = req.velocities_m_per_s.iter().copied().fold(f64::INFINITY, f64::min);
    let check_speed = req.check_velocity_m_per_s.unwrap_or(slowest);
    if req.check_velocity_m_per_s.is_some() && !req.velocities_m_per_s.contains(&check_speed) {
        c.push(
            "/check_velocity_m_per_s",
            format!("{check_speed} m/s is not one of velocities_m_per_s: the check runs at a velocity of the range"),
        );
    }
    let mode = match req.fit.as_deref() {
        None | Some("range") => FitMode::Range,
        Some("check_velocity") => FitMode::CheckVelocity,
        Some(other) => {
            c.push(
                "/fit",
                format!("{other:?} is not a fit: \"range\" (least squares over every velocity) or \"check_velocity\" (exact at the check velocity)"),
            );
            FitMode::Range
        }
    };
    if let Some(nu) = req.poisson_ratio {
        c.range("/poisson_ratio", nu, 0.0, 0.4999, false);
    }
    if let Some(e) = req.measured_restitution {
        c.range("/measured_restitution", e, 0.0, 1.0, true);
    }
    c.finish().map_err(ApiError::invalid)?;
    Ok((model.expect("checked above"), mode, check_speed, contacts))
}

/// `contacts`: "wall" and/or "particle", each once (default both).
fn contacts(asked: Option<&[String]>, c: &mut Checker) -> Vec<Contact> {
    let Some(asked) = asked else {
        return vec![Contact::Wall, Contact::Particle];
    };
    let mut out = Vec::new();
    for (i, name) in asked.iter().enumerate() {
        match [Contact::Wall, Contact::Particle]
            .into_iter()
            .find(|k| k.name() == name)
        {
            Some(k) if !out.contains(&k) => out.push(k),
            Some(_) => c.push(&format!("/contacts/{i}"), format!("{name:?} is listed twice")),
            None => c.push(
                &format!("/contacts/{i}"),
                format!("{name:?} is not a contact: \"wall\" (granule–wall) or \"particle\" (granule–granule)"),
            ),
        }
    }
    if asked.is_empty() {
        c.push("/contacts", "is empty: give \"wall\", \"particle\" or both");
    }
    out
}

/// The wall of the export, from the impact route's target.
fn wall(imp: &ImpactRequest) -> Result<Option<crate::contact::geometry::ElasticBody>, ApiError> {
    let mut c = Checker::default();
    let (partner, _) = target(imp.target.as_ref(), &mut c);
    c.finish().map_err(ApiError::invalid)?;
    match partner {
        Partner::Rigid => Ok(None),
        Partner::Wall(b) => Ok(Some(b)),
        Partner::Granule { .. } => Err(ApiError::field(
            "/target",
            "the DEM export calibrates granule–wall contacts: give \"steel\", \"rigid\" or a wall (youngs_modulus_pa and poisson_ratio without diameter_m)",
        )),
    }
}

fn plan_error(
    e: PlanError,
    model: Model,
    cause: &Cause,
    refs: Option<&Reference>,
    budget: std::time::Duration,
) -> ApiError {
    let fit_failed = |why: &str| {
        let aim = refs.map_or(String::new(), |a| {
            format!(
                " (restitution {:.4}, contact time {:.3e} s at {} m/s)",
                a.restitution, a.contact_time_s, a.speed
            )
        });
        ApiError::field(
            &cause.field,
            format!(
                "{} = {}: {} {} cannot be fitted to this calibration{aim}: {why}; the same request fails the same way on every retry: give another value, another law or another model",
                cause.field,
                cause.value,
                model.code().name(),
                model.name()
            ),
        )
    };
    match e {
        PlanError::Engine { index, error } => {
            let mut err = engine_error(error);
            for f in &mut err.errors {
                if f.field == "/velocity_m_per_s" {
                    f.field = format!("/velocities_m_per_s/{index}");
                }
            }
            err
        }
        PlanError::OutOfTime => super::compute::over_budget(budget),
        PlanError::Export(ExportError::Fit(FitError::TooLow { lowest, asked })) => fit_failed(&format!(
            "the model's lowest restitution is {lowest:.4}, the calibration asks for {asked:.4}"
        )),
        PlanError::Export(ExportError::Fit(FitError::NoConvergence)) => {
            fit_failed("the alternation of the damping and stiffness inputs did not settle")
        }
        // the wall-clock budget: the server's limit; the shutdown: its own answer
        PlanError::Export(ExportError::Fit(FitError::Budget(CollisionError::Budget(Limit::Time))))
        | PlanError::Export(ExportError::Budget(CollisionError::Budget(Limit::Time))) => {
            super::compute::over_budget(budget)
        }
        // a step limit, a vanishing step or a blow-up: the same on every retry
        PlanError::Export(ExportError::Fit(FitError::Budget(CollisionError::Budget(limit))))
        | PlanError::Export(ExportError::Budget(CollisionError::Budget(limit))) => fit_failed(&format!(
            "a collision of the code's force law at a trial input {}, so the model cannot reproduce a restitution this low or a contact this short",
            why_limit(limit)
        )),
    }
}

/// The field a calibration the code's model cannot follow comes from, with its value:
/// the measured restitution if given, else the law, else the preset (its diameter when
/// the request gives one).
struct Cause {
    field: String,
    value: String,
}

fn cause_of(req: &DemRequest, imp: &ImpactRequest) -> Cause {
    match (req.measured_restitution, &imp.law, imp.diameter_m, &imp.material) {
        (Some(e), _, _, _) => Cause {
            field: "/measured_restitution".into(),
            value: format!("{e}"),
        },
        (None, Some(law), _, _) => Cause {
            field: "/law".into(),
            value: law.to_string(),
        },
        (None, None, Some(d), _) => Cause {
            field: "/diameter_m".into(),
            value: format!("{d} m"),
        },
        (None, None, None, m) => Cause {
            field: "/material".into(),
            value: format!("{:?}", m.as_deref().unwrap_or("")),
        },
    }
}

fn why_limit(limit: Limit) -> &'static str {
    match limit {
        Limit::Steps => "did not end within its step limit",
        Limit::StepTooSmall => "needed ever smaller steps",
        Limit::BlowUp => "blew up",
        Limit::Time => "ran out of time",
    }
}

/// The handler.
pub async fn post(
    State(state): State<AppState>,
    ApiSplit(req, imp, keys): ApiSplit<DemRequest, ImpactRequest>,
) -> Result<Json<Value>, ApiError> {
    let (model, mode, check_speed, contacts) = check(&req, &keys)?;
    let wall = wall(&imp)?;
    let jobs = jobs_of(&req, &imp, None)?;
    let echo = jobs[0].model.clone();
    let preset = imp.material.as_deref().and_then(|id| library().get(id));
    let dims = (echo.diameter_m, echo.density_kg_m3);
    let (setup, poisson_ratio_source) = crate::dem::plan::setup_of(req.poisson_ratio, preset, dims, wall, check_speed);
    let mut plans = Vec::new();
    for contact in &contacts {
        let scenes = match contact {
            Contact::Wall => jobs.iter().map(|j| (j.scene, j.options)).collect(),
            Contact::Particle => {
                let pair = jobs_of(&req, &imp, Some(twin(&imp, preset, &setup, &jobs[0].scene.law)?))?;
                pair.iter().map(|j| (j.scene, j.options)).collect()
            }
        };
        plans.push(Plan {
            model,
            setup: setup.with_contact(*contact),
            scenes,
            measured_restitution: req.measured_restitution,
            fit: mode,
        });
    }
    let budget = state.pool.budget;
    let cause = cause_of(&req, &imp);
    let outcome = state
        .pool
        .run(move |deadline| -> Result<Vec<Export>, ApiError> {
            let mut out = Vec::new();
            for plan in &plans {
                let (_, x) = crate::dem::plan::run_contact(plan, Some(deadline)).map_err(|(refs, e)| {
                    let check = refs.iter().find(|r| r.speed == check_speed).copied();
                    plan_error(e, model, &cause, check.as_ref(), budget)
                })?;
                out.push(x);
            }
            Ok(out)
        })
        .await??;
    let mut out = response(&req, &imp, &echo, &setup, poisson_ratio_source, mode, &outcome);
    let at_check = jobs.iter().find(|j| j.scene.velocity == check_speed);
    out.calibration.model_report = at_check.unwrap_or(&jobs[0]).report.clone();
    Ok(Json(serde_json::to_value(out).map_err(|_| {
        ApiError::field("", "the export produced a number that JSON cannot carry")
    })?))
}

/// The impact route's job at each velocity, against the request's target or `twin`.
fn jobs_of(
    req: &DemRequest,
    imp: &ImpactRequest,
    twin: Option<Value>,
) -> Result<Vec<super::impact_request::ImpactJob>, ApiError> {
    req.velocities_m_per_s
        .iter()
        .map(|v| {
            prepare(&ImpactRequest {
                velocity_m_per_s: Some(*v),
                curve_points: Some(0),
                target: twin.clone().or(imp.target.clone()),
                ..imp.clone()
            })
        })
        .collect()
}

/// The second granule of the granule–granule calibration: the same granule.
fn twin(imp: &ImpactRequest, preset: Option<&Material>, setup: &Setup, wall_law: &AnyLaw) -> Result<Value, ApiError> {
    let law = |k: &str| imp.law.as_ref().and_then(|l| l.get(k)).and_then(Value::as_f64);
    let e_star = crate::contact::assembly::uses_modulus(wall_law);
    let body = crate::dem::plan::twin_body(preset, (law("youngs_modulus_pa"), law("poisson_ratio")), setup, e_star);
    let msg = "the granule–granule calibration needs the granule's Young's modulus for its partner granule: give law.youngs_modulus_pa, or leave \"particle\" out of contacts";
    let (body, d) = body.ok_or_else(|| ApiError::field("/contacts", msg))?;
    let (e, nu, rho) = (body.youngs_modulus, body.poisson_ratio, setup.granule.density);
    Ok(serde_json::json!({"youngs_modulus_pa": e, "poisson_ratio": nu, "diameter_m": d, "density_kg_m3": rho}))
}

/// The response body.
fn response(
    req: &DemRequest,
    imp: &ImpactRequest,
    echo: &super::impact_request::ModelEcho,
    setup: &Setup,
    poisson_ratio_source: &'static str,
    mode: FitMode,
    outcome: &[Export],
) -> ExportOut {
    let first = &outcome[0];
    let model = first.model;
    let measured = req.measured_restitution;
    let (d, rho, poisson_ratio) = (echo.diameter_m, echo.density_kg_m3, setup.granule.poisson_ratio);
    let of = |k: Contact| outcome.iter().find(|x| x.contact == k).map(|x| contact_out(req, x));
    ExportOut {
        code: model.code().name(),
        code_version: model.code().version(),
        model: model.name(),
        model_description: model.description(),
        stiffness_note: model.stiffness_note(),
        fit: FitOut {
            mode: match mode {
                FitMode::Range => "range",
                FitMode::CheckVelocity => "check_velocity",
            },
            weights: match mode {
                FitMode::Range => {
                    "least squares of the relative errors of the restitution and of the contact time at every velocity of the range, all weighted equally"
                }
                FitMode::CheckVelocity => "the restitution and the contact time at the check velocity, exactly",
            },
            check_velocity_m_per_s: first.check.speed,
            iterations: first.fit_iterations,
        },
        calibration: CalibrationOut {
            source: match (&imp.material, imp.law.is_some()) {
                (Some(m), false) => format!("the preset {m}'s drop-rig law"),
                (Some(m), true) => format!("the request's law with the preset {m}'s defaults"),
                (None, _) => "the request's law".into(),
            },
            law: echo.law.clone(),
            target: echo.target.clone(),
            diameter_m: d,
            density_kg_m3: rho,
            mass_kg: setup.granule.mass,
            poisson_ratio,
            poisson_ratio_source,
            restitution_source: if measured.is_some() {
                "measured_restitution at every velocity (the law gives the contact time and peak force)"
            } else {
                "granulab's impact engine on the law at each velocity"
            },
            particle_partner: "an identical granule (its E1, ν1, diameter and density; E1 from the law, else the preset's Table 3 value, else route B's): granulab's granule-on-granule impact at the relative approach speed, m* = m/2, R* = R/2",
            model_report: Vec::new(),
        },
        contacts: outcome.iter().map(|x| x.contact.name()).collect(),
        wall: of(Contact::Wall),
        particle: of(Contact::Particle),
    }
}

/// One contact's export.
fn contact_out(req: &DemRequest, x: &Export) -> ContactOut {
    let code = x.model.code();
    ContactOut {
        parameters: x.parameters.iter().map(parameter_out).collect(),
        input: x.script.clone(),
        check: CheckOut {
            velocity_m_per_s: x.check.speed,
            timestep_s: x.check.dt,
            steps: x.check.steps,
            file_name: code.input_file(x.contact),
            command: code.run_command(code.input_file(x.contact)),
            prints: "granulab_check e=<restitution> tc=<contact time, s>",
        },
        timestep_s: x.timestep.timestep_s,
        timestep: timestep_out(&x.timestep),
        predicted: x.predicted.iter().map(point).collect(),
        mismatch: x.mismatch.iter().map(mismatch_out).collect(),
        conventions: x.conventions.iter().map(convention_out).collect(),
        warnings: x.warnings.clone(),
        fit_iterations: x.fit_iterations,
        chart_svg: req.svg.unwrap_or(false).then(|| crate::dem::chart::mismatch_chart(x)),
    }
}
