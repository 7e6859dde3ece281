//! `POST /api/v1/compression`: one test on the compression rig.

use super::AppState;
use super::error::{ApiError, FieldError};
use super::impact_request::{law_pointer, preset_by_id};
use super::json::{ApiJson, ApiQuery};
use super::law_echo::law_json;
use super::law_parse::{describe, parse_law};
use super::negotiate::{Format, negotiate};
use super::spelling::respelled;
use super::validate::Checker;
use crate::charts::{Series, line_chart_svg};
use crate::contact::assembly::{Granule, Partner, assemble};
use crate::contact::geometry::sphere_mass;
use crate::contact::law_table::LawParams;
use crate::materials::library;
use crate::math::{Real, readable};
use crate::rigs::compression::machine::draw_breakage_force;
use crate::rigs::compression::program::{ExecutedStep, ProgramError};
use crate::rigs::compression::run::{estimate_pretest_steps, estimate_samples_breaking};
use crate::rigs::compression::{
    Breakage, CompressionResult, Control, Machine, Pretest, Program, Specimen, Step, Until, run,
};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// The machine of a request.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MachineSpec {
    /// Sampling rate, Hz.
    pub sampling_hz: Option<f64>,
    /// Frame stiffness, N/m.
    pub frame_stiffness_n_per_m: Option<f64>,
    /// Force noise (standard deviation), N.
    pub force_noise_n: Option<f64>,
    /// Force resolution, N.
    pub force_resolution_n: Option<f64>,
    /// Seed of the noise.
    pub seed: Option<u64>,
}

/// Breakage of a request.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BreakageSpec {
    /// Whether the granule can break (default: when the preset has F_B or force_n is given).
    pub enabled: Option<bool>,
    /// F_B, N (default: drawn from the preset's mean and std).
    pub force_n: Option<f64>,
    /// Seed of the draw.
    pub seed: Option<u64>,
}

/// Break detection of a request.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DetectionSpec {
    /// Drop from the peak, %.
    pub drop_percent_of_peak: Option<f64>,
    /// Armed above, N.
    pub activation_force_n: Option<f64>,
}

/// The request.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompressionRequest {
    /// Preset id.
    pub material: Option<String>,
    /// Granule diameter, m.
    pub diameter_m: Option<f64>,
    /// Granule density, kg/m³ (for the inertia estimate).
    pub density_kg_m3: Option<f64>,
    /// Law of each contact (default: the preset's compression law).
    pub law: Option<Value>,
    /// `steel` (default) or `rigid`.
    pub plates: Option<String>,
    /// The machine.
    pub machine: Option<MachineSpec>,
    /// Breakage.
    pub breakage: Option<BreakageSpec>,
    /// Break detection.
    pub break_detection: Option<DetectionSpec>,
    /// The program.
    pub program: Value,
    /// Add both charts (SVG) to the JSON.
    pub svg: Option<bool>,
    /// Cyclic hardening (Eqs. 54–60).
    pub cyclic_hardening: Option<HardeningSpec>,
}

pub use super::compression_hardening::HardeningSpec;

use crate::rigs::model_report::Effect as ModelLine;

/// The response.
#[derive(Serialize)]
struct CompressionResponse<'a> {
    #[serde(flatten)]
    result: &'a CompressionResult,
    model_report: Vec<ModelLine>,
    model: Value,
    solver: Value,
    #[serde(skip_serializing_if = "Option::is_none")]
    svg: Option<Value>,
}

fn num(v: &Value, key: &str) -> Option<Result<f64, String>> {
    v.get(key).map(|x| {
        x.as_f64()
            .ok_or_else(|| format!("must be a number, got {}", describe(x)))
    })
}

/// Read one `until` object.
fn until(v: Option<&Value>, at: &str, errors: &mut Vec<FieldError>) -> Until {
    let err = |field: String, message: String| FieldError { field, message };
    match v {
        None => {
            errors.push(err(
                format!("{at}/until"),
                "is required: {\"force_n\": …}, {\"displacement_m\": …} or {\"break\": true}".into(),
            ));
            Until::Force(0.0)
        }
        Some(Value::Object(o)) if o.len() == 1 => {
            let (k, x) = o.iter().next().expect("one entry");
            match (k.as_str(), x) {
                ("force_n", Value::Number(n)) => Until::Force(n.as_f64().unwrap_or(Real::NAN)),
                ("displacement_m", Value::Number(n)) => Until::Displacement(n.as_f64().unwrap_or(Real::NAN)),
                ("break", Value::Bool(true)) => Until::Break,
                _ => {
                    errors.push(err(
                        format!("{at}/until/{k}"),
                        format!("is not an end criterion: force_n (a number), displacement_m (a number) or break (true); got {}", describe(x)),
                    ));
                    Until::Force(0.0)
                }
            }
        }
        Some(other) => {
            errors.push(err(
                format!("{at}/until"),
                format!(
                    "must be an object with exactly one of force_n, displacement_m, break; got {}",
                    describe(other)
                ),
            ));
            Until::Force(0.0)
        }
    }
}

/// Read a list of steps at `at` (e.g. `/program/steps`).
fn steps(v: &Value, at: &str, depth: usize, errors: &mut Vec<FieldError>) -> Vec<Step> {
    let Value::Array(list) = v else {
        errors.push(FieldError {
            field: at.into(),
            message: format!("must be a list of steps, got {}", describe(v)),
        });
        return Vec::new();
    };
    let mut out = Vec::new();
    for (i, s) in list.iter().enumerate() {
        let p = format!("{at}/{i}");
        let Value::Object(o) = s else {
            errors.push(FieldError {
                field: p,
                message: format!("must be a step object with a \"type\", got {}", describe(s)),
            });
            continue;
        };
        let ty = o.get("type").and_then(Value::as_str).unwrap_or("");
        let allowed: &[&str] = match ty {
            "load" => &["type", "control", "speed_m_per_s", "force_rate_n_per_s", "until"],
            "unload" => &["type", "speed_m_per_s", "until"],
            "hold" => &["type", "duration_s", "control"],
            "cycle" => &["type", "count", "steps"],
            "rotate" => &["type"],
            _ => {
                errors.push(FieldError {
                    field: format!("{p}/type"),
                    message: "is required: one of load, unload, hold, cycle, rotate".into(),
                });
                continue;
            }
        };
        for k in o.keys().filter(|k| !allowed.contains(&k.as_str())) {
            errors.push(FieldError {
                field: format!("{p}/{k}"),
                message: format!("is not a field of a {ty} step; its fields: {}", allowed.join(", ")),
            });
        }
        let mut number = |key: &str, default: f64| match num(s, key) {
            None => default,
            Some(Ok(x)) => x,
            Some(Err(m)) => {
                errors.push(FieldError {
                    field: format!("{p}/{key}"),
                    message: m,
                });
                default
            }
        };
        let speed = number("speed_m_per_s", 2e-5);
        let rate = number("force_rate_n_per_s", 1.0);
        // a hold without duration_s is refused as "required" by the program's check
        let duration = number("duration_s", Real::NAN);
        let control = match o.get("control").map(|c| c.as_str()) {
            None | Some(Some("position")) => Control::Position,
            Some(Some("force")) => Control::Force,
            Some(_) => {
                errors.push(FieldError {
                    field: format!("{p}/control"),
                    message: "must be \"position\" or \"force\"".into(),
                });
                Control::Position
            }
        };
        out.push(match ty {
            "load" => Step::Load {
                control,
                speed,
                force_rate: rate,
                until: until(o.get("until"), &p, errors),
            },
            "unload" => Step::Unload {
                speed,
                until: o.get("until").map_or(Until::Force(0.0), |u| until(Some(u), &p, errors)),
            },
            "hold" => Step::Hold { duration, control },
            "cycle" => {
                let count = match o.get("count") {
                    Some(Value::Number(n)) if n.as_u64().is_some() => {
                        n.as_u64().unwrap_or(0).min(u32::MAX as u64) as u32
                    }
                    // a whole number written `88.0` (JSON and JSON Schema's integer)
                    Some(Value::Number(n)) if n.as_f64().is_some_and(|x| x.fract() == 0.0 && x >= 0.0) => {
                        n.as_f64().unwrap_or(0.0).min(u32::MAX as f64) as u32
                    }
                    other => {
                        errors.push(FieldError {
                            field: format!("{p}/count"),
                            message: format!(
                                "must be a whole number of repetitions ≥ 1, got {}",
                                other.map_or("nothing".into(), describe)
                            ),
                        });
                        1
                    }
                };
                let inner = if depth >= crate::rigs::compression::program::MAX_NESTING {
                    errors.push(FieldError {
                        field: format!("{p}/steps"),
                        message: format!(
                            "cycles are nested more than {} deep",
                            crate::rigs::compression::program::MAX_NESTING
                        ),
                    });
                    Vec::new()
                } else {
                    match o.get("steps") {
                        Some(v) => steps(v, &format!("{p}/steps"), depth + 1, errors),
                        None => {
                            errors.push(FieldError {
                                field: format!("{p}/steps"),
                                message: "is required for a cycle".into(),
                            });
                            Vec::new()
                        }
                    }
                };
                Step::Cycle { count, steps: inner }
            }
            _ => Step::Rotate,
        });
    }
    out
}

/// The JSON pointer of a program error.
fn program_pointer(e: &ProgramError) -> String {
    let mut p = "/program".to_string();
    if let Some(rest) = e.field.strip_prefix("pretest/") {
        return format!("/program/pretest/{rest}");
    }
    for i in &e.path {
        p.push_str("/steps/");
        p.push_str(&i.to_string());
    }
    if !e.field.is_empty() {
        if e.path.is_empty() && e.field == "steps" {
            p.push_str("/steps");
        } else {
            p.push('/');
            p.push_str(e.field);
        }
    }
    p
}

/// A validated request.
struct Job {
    spec: Specimen,
    program: Program,
    steps: Vec<ExecutedStep>,
    machine: Machine,
    breakage: Breakage,
    model: Value,
    report: Vec<ModelLine>,
}

fn machine(m: &MachineSpec, c: &mut Checker) -> Machine {
    Machine {
        sampling_hz: c.range("/machine/sampling_hz", m.sampling_hz.unwrap_or(1000.0), 1.0, 1e5, false),
        frame_stiffness: m
            .frame_stiffness_n_per_m
            .map(|k| c.range("/machine/frame_stiffness_n_per_m", k, 1.0, 1e12, false)),
        force_noise: c.range(
            "/machine/force_noise_n",
            m.force_noise_n.unwrap_or(0.0),
            0.0,
            100.0,
            false,
        ),
        force_resolution: c.range(
            "/machine/force_resolution_n",
            m.force_resolution_n.unwrap_or(0.0),
            0.0,
            10.0,
            false,
        ),
        seed: m.seed.unwrap_or(1),
    }
}

/// Break detection from a request: (drop % of peak, activation force N).
fn detection(det: &DetectionSpec, c: &mut Checker) -> (f64, f64) {
    (
        c.range(
            "/break_detection/drop_percent_of_peak",
            det.drop_percent_of_peak.unwrap_or(80.0),
            0.0,
            100.0,
            true,
        ),
        c.range(
            "/break_detection/activation_force_n",
            det.activation_force_n.unwrap_or(0.1),
            0.0,
            1e4,
            false,
        ),
    )
}

/// The program of a request (with a pretest where `pretest_allowed`) and its expanded
/// steps; every problem goes to `c` with its pointer.
fn parse_program(v: &Value, pretest_allowed: bool, c: &mut Checker) -> (Program, Vec<ExecutedStep>) {
    let mut errors = Vec::new();
    let fields: &[&str] = if pretest_allowed {
        &["steps", "pretest"]
    } else {
        &["steps"]
    };
    if let Value::Object(o) = v {
        for k in o.keys().filter(|k| !fields.contains(&k.as_str())) {
            errors.push(FieldError {
                field: format!("/program/{k}"),
                message: format!("is not a field of this program; its fields: {}", fields.join(", ")),
            });
        }
    }
    let pretest = match v.get("pretest").filter(|_| pretest_allowed) {
        None => None,
        Some(p) => {
            let get = |k: &str| p.get(k).and_then(Value::as_f64);
            match (get("speed_m_per_s"), get("trigger_force_n")) {
                (Some(speed), Some(trigger_force)) => Some(Pretest { speed, trigger_force }),
                _ => {
                    errors.push(FieldError {
                        field: "/program/pretest".into(),
                        message: "needs speed_m_per_s and trigger_force_n (numbers)".into(),
                    });
                    None
                }
            }
        }
    };
    let list = match v.get("steps") {
        Some(s) => steps(s, "/program/steps", 0, &mut errors),
        None => {
            errors.push(FieldError {
                field: "/program/steps".into(),
                message: "is required: the ordered steps of the test".into(),
            });
            Vec::new()
        }
    };
    c.errors.extend(errors);
    let program = Program { pretest, steps: list };
    let expanded = program.expand().unwrap_or_else(|es| {
        c.errors.extend(es.iter().map(|e| FieldError {
            field: program_pointer(e),
            message: e.message.clone(),
        }));
        Vec::new()
    });
    (program, expanded)
}

fn prepare(req: &CompressionRequest) -> Result<Job, ApiError> {
    let preset = req.material.as_deref().map(preset_by_id).transpose()?;
    let mut c = Checker::default();
    let d = match req.diameter_m.or(preset.map(|m| m.diameter.value)) {
        Some(d) => c.range("/diameter_m", d, 1e-6, 0.1, true),
        None => {
            c.push("/diameter_m", "is required without a material preset");
            1e-3
        }
    };
    let rho = c.range(
        "/density_kg_m3",
        req.density_kg_m3.or(preset.map(|m| m.density.value)).unwrap_or(1000.0),
        1.0,
        30_000.0,
        true,
    );
    let steel = library().target.elastic_body();
    let (partner, plates) = match req.plates.as_deref() {
        None | Some("steel") => (Partner::Wall(steel), "steel plates (E = 210 GPa, ν = 0.25), the rig's"),
        Some("rigid") => (Partner::Rigid, "rigid plates"),
        Some(other) => {
            c.push("/plates", format!("{other:?} is not allowed: \"steel\" or \"rigid\""));
            (Partner::Rigid, "")
        }
    };
    let machine = machine(&req.machine.unwrap_or_default(), &mut c);
    let (drop, activation) = detection(&req.break_detection.unwrap_or_default(), &mut c);
    let bspec = req.breakage.unwrap_or_default();
    if let Some(f) = bspec.force_n {
        c.range("/breakage/force_n", f, 0.0, 1e4, true);
    }
    let law_params: Option<LawParams> = match &req.law {
        Some(v) => parse_law(v, "/law").map_err(|e| c.errors.extend(e)).ok(),
        None if preset.is_none() => {
            c.push("/law", "is required without a material preset");
            None
        }
        None => None,
    };
    let (program, steps) = parse_program(&req.program, true, &mut c);
    c.finish().map_err(ApiError::invalid)?;

    // the contact: the preset's compression law by default, against the plates
    let plate = library().target.elastic_body();
    let mut preset_values = preset.map(|m| m.preset_values(plate, d)).unwrap_or_default();
    if let Some(m) = preset {
        // the preset's compression law rebuilt at this diameter (route B)
        preset_values.default_law = Some(m.compression_law_at_mean(d));
    }
    let contact = assemble(
        Granule {
            diameter: d,
            density: rho,
        },
        partner,
        law_params.as_ref(),
        &preset_values,
        plate,
    )
    .map_err(|ps| {
        ApiError::invalid(
            ps.into_iter()
                .map(|p| FieldError {
                    field: law_pointer(p.parameter),
                    message: p.message,
                })
                .collect(),
        )
    })?;
    let enabled = bspec.enabled.unwrap_or(bspec.force_n.is_some() || preset.is_some());
    let breakage_force = if enabled {
        bspec.force_n.or(preset.map(|m| {
            draw_breakage_force(
                m.breakage_force.value,
                m.breakage_force.std.unwrap_or(0.0),
                bspec.seed.unwrap_or(1),
            )
        }))
    } else {
        None
    };
    if enabled && breakage_force.is_none() {
        return Err(ApiError::field(
            "/breakage/force_n",
            "is required for breakage without a material preset",
        ));
    }
    let first_force = force_criteria(&program.steps, "").first().map(|c| c.1);
    let (hardening, hardening_report) =
        super::compression_hardening::resolve(req.cyclic_hardening, preset, &contact.law, d, first_force)?;
    let spec = Specimen {
        law: contact.law,
        diameter: d,
        mass: sphere_mass(d, rho),
        hardening,
    };
    let breakage = Breakage {
        force: breakage_force,
        drop_percent_of_peak: drop,
        activation_force: activation,
    };
    // the pretest's approach is computed at the sampling rate too (not recorded)
    if let Some(p) = &program.pretest {
        let n = estimate_pretest_steps(&spec, p, &machine);
        if n > crate::rigs::compression::run::MAX_SAMPLES {
            return Err(ApiError::field(
                "/program/pretest/speed_m_per_s",
                format!(
                    "a pretest at {} m/s to {} N would take about {} machine steps at {} Hz; one test may take at most {} (a faster approach, a lower trigger force or a lower sampling rate)",
                    readable(p.speed),
                    readable(p.trigger_force),
                    readable(n),
                    readable(machine.sampling_hz),
                    readable(crate::rigs::compression::run::MAX_SAMPLES)
                ),
            ));
        }
    }
    let samples = estimate_samples_breaking(&spec, &steps, &machine, &breakage);
    if samples > crate::rigs::compression::run::MAX_SAMPLES {
        return Err(ApiError::field(
            "/program",
            format!(
                "the program would record about {} samples at {} Hz; one test may record at most {} (fewer cycles, a lower sampling rate or a higher speed)",
                readable(samples),
                readable(machine.sampling_hz),
                readable(crate::rigs::compression::run::MAX_SAMPLES)
            ),
        ));
    }
    // a force criterion above breakage with breakage off is refused: the granule would
    // have broken there
    if !enabled && let Some(m) = preset {
        let fb = m.breakage_force.value + 3.0 * m.breakage_force.std.unwrap_or(0.0);
        if let Some((ptr, f)) = force_criteria(&program.steps, "/program/steps")
            .into_iter()
            .find(|(_, f)| *f > fb)
        {
            return Err(ApiError::field(
                ptr,
                format!(
                    "{} N is above the breakage force of this material ({} ± {} N, Table 3): switch breakage on, or ask for less",
                    readable(f),
                    readable(m.breakage_force.value),
                    readable(m.breakage_force.std.unwrap_or(0.0))
                ),
            ));
        }
    }
    let report = model_report(
        &spec,
        &program,
        &machine,
        plates,
        breakage_force,
        req.plates.as_deref() != Some("rigid"),
    );
    let model = json!({
        "material": req.material,
        "law": law_json(&contact.law),
        "parameter_route": contact.parameter_route,
        "plates": plates,
        "diameter_m": d,
        "density_kg_m3": rho,
        "breakage_force_n": breakage_force,
        "sampling_hz": machine.sampling_hz,
        "frame_stiffness_n_per_m": machine.frame_stiffness,
        "force_noise_n": machine.force_noise,
        "force_resolution_n": machine.force_resolution,
        "seed": machine.seed,
        "break_detection": {"drop_percent_of_peak": drop, "activation_force_n": activation},
        "cyclic_hardening": hardening_report,
    });
    Ok(Job {
        spec,
        program,
        steps,
        machine,
        breakage,
        model,
        report,
    })
}

/// Every force criterion of a program with its pointer.
fn force_criteria(steps: &[Step], at: &str) -> Vec<(String, f64)> {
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

/// Which effects the test models, with their estimated size.
fn model_report(
    spec: &Specimen,
    program: &Program,
    m: &Machine,
    plates: &str,
    breakage: Option<f64>,
    steel: bool,
) -> Vec<ModelLine> {
    // kinetic energy of the granule at the punch speed over the work of a test to 1 N
    let v = program_speed(&program.steps).unwrap_or(2e-5);
    let ke = 0.5 * spec.mass * v * v;
    let law = crate::contact::Compressed(spec.law);
    let s1 = crate::numerics::roots::brent(
        |s| {
            crate::contact::NormalLaw::force(
                &law,
                &crate::contact::Kinematics::at(s),
                &crate::contact::History::default(),
            ) - 1.0
        },
        0.0,
        0.5 * spec.diameter,
        1e-15,
    )
    .map_or(1e-6, |r| r.x);
    let work = crate::contact::NormalLaw::closed_loading_work(&law, s1).unwrap_or(0.5 * s1);
    let holds = has_hold(&program.steps);
    vec![
        ModelLine {
            effect: "inertia",
            estimate: ke / work.max(1e-300),
            included: false,
            reason: format!(
                "quasi-static: the granule's kinetic energy at the punch speed is {} of the work of loading it to 1 N, so each sample solves force equilibrium instead of an ODE",
                readable(ke / work.max(1e-300))
            ),
        },
        ModelLine {
            effect: "plate_compliance",
            estimate: if steel { 0.0646 } else { 0.0 },
            included: steel,
            reason: format!(
                "{plates}: the plates' compliance enters E* by Eq. 4 (it lowers E* by a few per cent for the paper's granules)"
            ),
        },
        ModelLine {
            effect: "frame_compliance",
            estimate: m.frame_stiffness.map_or(0.0, |k| 1.0 / k),
            included: m.frame_stiffness.is_some(),
            reason: match m.frame_stiffness {
                Some(k) => format!(
                    "a frame of {} N/m in series: the punch displacement includes F/k_frame",
                    readable(k)
                ),
                None => "no frame stiffness given: a stiff frame (the recorded displacement is the granule's)".into(),
            },
        },
        ModelLine {
            effect: "breakage",
            estimate: breakage.unwrap_or(0.0),
            included: breakage.is_some(),
            reason: match breakage {
                Some(f) => format!(
                    "the granule breaks at F_B = {} N; detection by a drop from the peak",
                    readable(f)
                ),
                None => "breakage switched off".into(),
            },
        },
        ModelLine {
            effect: "sensor_noise",
            estimate: m.force_noise,
            included: m.force_noise > 0.0 || m.force_resolution > 0.0,
            reason: format!(
                "force readings with noise σ = {} N and resolution {} N (seed {})",
                readable(m.force_noise),
                readable(m.force_resolution),
                m.seed
            ),
        },
        ModelLine {
            effect: "cyclic_hardening",
            estimate: spec.hardening.map_or(0.0, |h| h.alpha),
            included: spec.hardening.is_some(),
            reason: match spec.hardening {
                Some(h) => format!(
                    "Eqs. 54–60: each reload after a full unload adds s_pl,1/z^α (α = {}) and stiffens the elastic branch; the estimate is α",
                    readable(h.alpha)
                ),
                None => {
                    "off: reloading below the previous maximum follows the law's unloading curve elastically".into()
                }
            },
        },
        ModelLine {
            effect: "creep",
            estimate: if holds {
                crate::rigs::compression::creep::CREEP_FRACTION
            } else {
                0.0
            },
            included: holds,
            reason: if holds {
                format!(
                    "at holds: a retardation element in series, {} % of the elastic displacement creeps under load (the force relaxes at a held position, the punch advances at a held force) and {} % of the permanent deformation recovers unloaded, with τ = {} s (95 % within 10 s, the paper's recovery after unloading)",
                    readable(100.0 * crate::rigs::compression::creep::CREEP_FRACTION),
                    readable(100.0 * crate::rigs::compression::creep::CREEP_FRACTION),
                    readable(crate::rigs::compression::creep::CREEP_TIME)
                )
            } else {
                "the program has no hold: creep does not enter".into()
            },
        },
    ]
}

fn program_speed(steps: &[Step]) -> Option<f64> {
    steps.iter().find_map(|s| match s {
        Step::Load {
            control: Control::Position,
            speed,
            ..
        } => Some(*speed),
        Step::Cycle { steps, .. } => program_speed(steps),
        _ => None,
    })
}

fn has_hold(steps: &[Step]) -> bool {
    steps.iter().any(|s| match s {
        Step::Hold { .. } => true,
        Step::Cycle { steps, .. } => has_hold(steps),
        _ => false,
    })
}

/// Query parameters.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompressionQuery {
    /// SVG chart: `force_displacement` (default) or `force_time`.
    pub chart: Option<String>,
}

fn chart(r: &CompressionResult, model: &Value, which: &str) -> String {
    let c = &r.curve;
    let scene = format!(
        "{}{} at {} Hz",
        model["material"].as_str().map(|m| format!("{m}, ")).unwrap_or_default(),
        model["law"]["type"].as_str().unwrap_or("law"),
        readable(model["sampling_hz"].as_f64().unwrap_or(0.0))
    );
    let (what, xl, pts): (&str, &str, Vec<(f64, f64)>) = if which == "force_time" {
        (
            "Force against time",
            "time, s",
            c.time_s.iter().copied().zip(c.force_n.iter().copied()).collect(),
        )
    } else {
        (
            "Force against displacement",
            "displacement, µm",
            c.displacement_m
                .iter()
                .map(|s| s * 1e6)
                .zip(c.force_n.iter().copied())
                .collect(),
        )
    };
    line_chart_svg(
        &format!("{what}: {scene}"),
        xl,
        "force, N",
        &[Series::new("force", pts)],
        false,
        false,
        640,
        400,
    )
}

/// The handler.
pub async fn post(
    State(state): State<AppState>,
    headers: HeaderMap,
    ApiQuery(q): ApiQuery<CompressionQuery>,
    ApiJson(req): ApiJson<CompressionRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Csv, Format::Svg])?;
    let which = q.chart.unwrap_or_else(|| "force_displacement".into());
    if which != "force_displacement" && which != "force_time" {
        return Err(ApiError::field(
            "/chart",
            respelled(&which, ["force_displacement", "force_time"])
                .unwrap_or_else(|| format!("{which:?} is not a chart: force_displacement or force_time")),
        ));
    }
    let job = prepare(&req)?;
    let Job {
        spec,
        program,
        steps,
        machine,
        breakage,
        model,
        report,
    } = job;
    let (result, late) = state
        .pool
        .run(move |deadline| {
            let r = run(&spec, program.pretest, &steps, &machine, &breakage, Some(deadline));
            (r, std::time::Instant::now() >= deadline)
        })
        .await?;
    // within the estimate but out of wall time: the server's limit, not a result
    if late && result.end_reason == crate::rigs::compression::EndReason::Aborted {
        return Err(super::compute::over_budget(state.pool.budget));
    }
    match format {
        Format::Csv => {
            let mut w = csv::Writer::from_writer(Vec::new());
            let _ = w.write_record(["time_s", "displacement_m", "force_n"]);
            let _ = w.write_record(["s", "m", "N"]);
            for i in 0..result.curve.time_s.len() {
                let _ = w.write_record([
                    result.curve.time_s[i].to_string(),
                    result.curve.displacement_m[i].to_string(),
                    result.curve.force_n[i].to_string(),
                ]);
            }
            let mut r = w.into_inner().unwrap_or_default().into_response();
            r.headers_mut().insert(
                header::CONTENT_TYPE,
                HeaderValue::from_static("text/csv; charset=utf-8"),
            );
            Ok(r)
        }
        Format::Svg => {
            let mut r = chart(&result, &model, &which).into_response();
            r.headers_mut()
                .insert(header::CONTENT_TYPE, HeaderValue::from_static("image/svg+xml"));
            Ok(r)
        }
        Format::Json | Format::Png => {
            let svg = req.svg.unwrap_or(false).then(|| {
                json!({"force_displacement": chart(&result, &model, "force_displacement"), "force_time": chart(&result, &model, "force_time")})
            });
            let body = CompressionResponse {
                result: &result,
                model_report: report,
                solver: json!({"wall_time_s": result.wall_time_s, "samples": result.samples, "method": "quasi-static force equilibrium at every sample"}),
                model,
                svg,
            };
            let bytes = serde_json::to_vec(&body).map_err(|e| {
                ApiError::new(
                    axum::http::StatusCode::INTERNAL_SERVER_ERROR,
                    "Internal error",
                    e.to_string(),
                )
            })?;
            let mut r = bytes.into_response();
            r.headers_mut()
                .insert(header::CONTENT_TYPE, HeaderValue::from_static("application/json"));
            Ok(r)
        }
    }
}

/// The request of a series.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesRequest {
    /// Preset id (its variability: diameter range, yield point, stiffness and breakage
    /// force with their standard deviations).
    pub material: String,
    /// Granules to test (1–1000).
    pub repeats: Option<usize>,
    /// Seed of the draws.
    pub seed: Option<u64>,
    /// The machine.
    pub machine: Option<MachineSpec>,
    /// Breakage on or off (default on).
    pub breakage: Option<SeriesBreakage>,
    /// Break detection.
    pub break_detection: Option<DetectionSpec>,
    /// The program (as for one test).
    pub program: Value,
    /// Return every granule's results too.
    pub include_granules: Option<bool>,
}

/// Breakage of a series.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesBreakage {
    /// Whether the granules can break (default true).
    pub enabled: Option<bool>,
}

/// `POST /api/v1/compression/series`.
pub async fn post_series(
    State(state): State<AppState>,
    ApiJson(req): ApiJson<SeriesRequest>,
) -> Result<Response, ApiError> {
    let material = preset_by_id(&req.material)?;
    let mut c = Checker::default();
    let repeats = req.repeats.unwrap_or(100);
    if !(1..=1000).contains(&repeats) {
        c.push("/repeats", format!("{repeats} is out of range: allowed [1, 1000]"));
    }
    let machine = machine(&req.machine.unwrap_or_default(), &mut c);
    let (drop, activation) = detection(&req.break_detection.unwrap_or_default(), &mut c);
    let (_, steps) = parse_program(&req.program, false, &mut c);
    c.finish().map_err(ApiError::invalid)?;
    // refused before computing beyond the samples of one request: each granule as drawn,
    // to its own breakage force
    let breakage = req.breakage.and_then(|b| b.enabled).unwrap_or(true);
    let samples: f64 = (0..repeats)
        .map(|i| {
            let (spec, fb) = crate::rigs::compression::series::draw(material, req.seed.unwrap_or(1), i, breakage);
            let b = Breakage {
                force: fb,
                drop_percent_of_peak: drop,
                activation_force: activation,
            };
            estimate_samples_breaking(&spec, &steps, &machine, &b)
        })
        .sum();
    if samples > 2.0 * crate::rigs::compression::run::MAX_SAMPLES {
        return Err(ApiError::field(
            "/repeats",
            format!(
                "{repeats} granules of this program would record about {} samples; one series may record at most {} (fewer granules or cycles, or a lower sampling rate)",
                readable(samples),
                readable(2.0 * crate::rigs::compression::run::MAX_SAMPLES)
            ),
        ));
    }
    let detection = Breakage {
        force: None,
        drop_percent_of_peak: drop,
        activation_force: activation,
    };
    let seed = req.seed.unwrap_or(1);
    let clock = std::time::Instant::now();
    let result = state
        .pool
        .run(move |deadline| {
            crate::rigs::compression::series::series(
                material,
                repeats,
                seed,
                &steps,
                &machine,
                &detection,
                breakage,
                Some(deadline),
            )
        })
        .await?;
    if result.repeats < repeats {
        return Err(super::compute::over_budget(state.pool.budget));
    }
    let statistics: serde_json::Map<String, Value> = result
        .statistics
        .iter()
        .map(|(k, s)| ((*k).to_string(), json!({"mean": s.mean, "std": s.std, "n": s.n})))
        .collect();
    let mut body = json!({
        "material": req.material,
        "repeats": result.repeats,
        "seed": seed,
        "statistics": statistics,
        "variability": "each granule: diameter uniform in the material's range; yield force and displacement (or plastic stiffness) and breakage force normal with Table 3's means and standard deviations; route B per granule",
        "solver": {"wall_time_s": clock.elapsed().as_secs_f64()},
    });
    if req.include_granules.unwrap_or(false) {
        body["granules"] = serde_json::to_value(&result.granules).unwrap_or(Value::Null);
    }
    Ok(axum::Json(body).into_response())
}
