//! The requests of `POST /api/v1/compression` and `/compression/series`: deserialized,
//! the program read from its JSON (every problem at its pointer), and converted to the
//! core's [`CompressionSpec`] and [`SeriesSpec`].

use super::super::error::FieldError;
use super::super::impact_request::granule_spec;
use super::super::json_check::segment;
use super::super::law_parse::describe;
use crate::materials::granule::PartnerSpec;
use crate::math::Real;
use crate::rigs::compression::hardening_spec;
use crate::rigs::compression::program::{DEFAULT_FORCE_RATE_N_PER_S, DEFAULT_SPEED_M_PER_S, MAX_NESTING};
use crate::rigs::compression::spec::{self as core, CompressionSpec, SeriesSpec};
use crate::rigs::compression::{Control, Pretest, Program, Step, Until};
use serde::Deserialize;
use serde_json::{Map, Value};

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
    /// Pause at each reversal, s.
    pub reversal_pause_s: Option<f64>,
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
    /// Fall time of the force at breakage, s.
    pub fall_time_s: Option<f64>,
    /// Residual force after breakage, fraction of F_B.
    pub residual_fraction: Option<f64>,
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

/// Cyclic hardening of a request.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HardeningSpec {
    /// Whether the granule hardens (default: when the preset gives α).
    pub enabled: Option<bool>,
    /// Saturation exponent α of Eq. 57 (default: the preset's).
    pub alpha: Option<f64>,
    /// Plastic displacement of the first cycle s_pl,1 (both contacts), m.
    pub first_cycle_plastic_displacement_m: Option<f64>,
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
    /// Which granule of the preset: `drawn` (default) or `mean`.
    pub granule: Option<String>,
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
    /// Units of the CSV of the specimens: `si` (default) or `lab` (mm, µm, N, mJ, N/mm).
    pub units: Option<String>,
}

/// Breakage of a series.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeriesBreakage {
    /// Whether the granules can break (default true).
    pub enabled: Option<bool>,
}

impl From<MachineSpec> for core::MachineSpec {
    fn from(m: MachineSpec) -> Self {
        core::MachineSpec {
            sampling_hz: m.sampling_hz,
            frame_stiffness: m.frame_stiffness_n_per_m,
            force_noise: m.force_noise_n,
            force_resolution: m.force_resolution_n,
            seed: m.seed,
            reversal_pause: m.reversal_pause_s,
        }
    }
}

impl From<DetectionSpec> for core::DetectionSpec {
    fn from(d: DetectionSpec) -> Self {
        core::DetectionSpec {
            drop_percent_of_peak: d.drop_percent_of_peak,
            activation_force: d.activation_force_n,
        }
    }
}

/// The plates of a request; an unknown name goes to `errors`.
fn plates(name: Option<&str>, errors: &mut Vec<FieldError>) -> PartnerSpec {
    match name {
        None | Some("steel") => PartnerSpec::Steel { defaulted: false },
        Some("rigid") => PartnerSpec::Rigid,
        Some(other) => {
            errors.push(FieldError {
                field: "/plates".into(),
                message: format!("{other:?} is not allowed: \"steel\" or \"rigid\""),
            });
            PartnerSpec::Rigid
        }
    }
}

/// The request in the core's words; what cannot be read goes to `errors`.
pub fn compression_spec(req: &CompressionRequest, errors: &mut Vec<FieldError>) -> CompressionSpec {
    let partner = plates(req.plates.as_deref(), errors);
    let granule = granule_spec(
        &req.material,
        req.diameter_m,
        req.density_kg_m3,
        req.law.as_ref(),
        partner,
        errors,
    );
    let b = req.breakage.unwrap_or_default();
    let h = req.cyclic_hardening.unwrap_or_default();
    CompressionSpec {
        granule,
        machine: req.machine.unwrap_or_default().into(),
        breakage: core::BreakageSpec {
            enabled: b.enabled,
            force: b.force_n,
            seed: b.seed,
            granule: req.granule.clone(),
            fall_time: b.fall_time_s,
            residual_fraction: b.residual_fraction,
        },
        detection: req.break_detection.unwrap_or_default().into(),
        program: read_program(&req.program, true, errors),
        hardening: hardening_spec::HardeningSpec {
            enabled: h.enabled,
            alpha: h.alpha,
            first_cycle_plastic_displacement: h.first_cycle_plastic_displacement_m,
        },
    }
}

/// The series in the core's words; what cannot be read goes to `errors`.
pub fn series_spec(req: &SeriesRequest, errors: &mut Vec<FieldError>) -> SeriesSpec {
    SeriesSpec {
        material: req.material.clone(),
        repeats: req.repeats,
        seed: req.seed,
        machine: req.machine.unwrap_or_default().into(),
        breakage: req.breakage.and_then(|b| b.enabled),
        detection: req.break_detection.unwrap_or_default().into(),
        program: read_program(&req.program, false, errors),
    }
}

fn push(errors: &mut Vec<FieldError>, field: String, message: String) {
    errors.push(FieldError { field, message });
}

/// Read one `until` object.
fn until(v: Option<&Value>, at: &str, errors: &mut Vec<FieldError>) -> Until {
    let Some(v) = v else {
        push(
            errors,
            format!("{at}/until"),
            "is required: {\"force_n\": …}, {\"displacement_m\": …} or {\"break\": true}".into(),
        );
        return Until::Force(0.0);
    };
    match v {
        Value::Object(o) if o.len() == 1 => {
            let (k, x) = o.iter().next().expect("one entry");
            match (k.as_str(), x) {
                ("force_n", Value::Number(n)) => Until::Force(n.as_f64().unwrap_or(Real::NAN)),
                ("displacement_m", Value::Number(n)) => Until::Displacement(n.as_f64().unwrap_or(Real::NAN)),
                ("break", Value::Bool(true)) => Until::Break,
                _ => {
                    push(
                        errors,
                        format!("{at}/until/{k}"),
                        format!(
                            "is not an end criterion: force_n (a number), displacement_m (a number) or break (true); got {}",
                            describe(x)
                        ),
                    );
                    Until::Force(0.0)
                }
            }
        }
        other => {
            push(
                errors,
                format!("{at}/until"),
                format!(
                    "must be an object with exactly one of force_n, displacement_m, break; got {}",
                    describe(other)
                ),
            );
            Until::Force(0.0)
        }
    }
}

/// The fields a step of this type may have.
fn step_fields(ty: &str) -> Option<&'static [&'static str]> {
    Some(match ty {
        "load" => &["type", "control", "speed_m_per_s", "force_rate_n_per_s", "until"],
        "unload" => &["type", "control", "speed_m_per_s", "force_rate_n_per_s", "until"],
        "hold" => &["type", "duration_s", "control"],
        "cycle" => &["type", "count", "steps"],
        "rotate" => &["type"],
        _ => return None,
    })
}

/// Read a list of steps at `at` (e.g. `/program/steps`).
fn steps(v: &Value, at: &str, depth: usize, errors: &mut Vec<FieldError>) -> Vec<Step> {
    let Value::Array(list) = v else {
        push(
            errors,
            at.into(),
            format!("must be a list of steps, got {}", describe(v)),
        );
        return Vec::new();
    };
    let mut out = Vec::new();
    for (i, s) in list.iter().enumerate() {
        let p = format!("{at}/{i}");
        let Value::Object(o) = s else {
            push(
                errors,
                p,
                format!("must be a step object with a \"type\", got {}", describe(s)),
            );
            continue;
        };
        let ty = o.get("type").and_then(Value::as_str).unwrap_or("");
        let Some(allowed) = step_fields(ty) else {
            let message = match o.get("type") {
                None => "is required: one of load, unload, hold, cycle, rotate".into(),
                Some(t) => format!(
                    "{} is not a step type: one of load, unload, hold, cycle, rotate",
                    describe(t)
                ),
            };
            push(errors, format!("{p}/type"), message);
            continue;
        };
        for k in o.keys().filter(|k| !allowed.contains(&k.as_str())) {
            push(
                errors,
                format!("{p}/{}", segment(k)),
                format!("is not a field of a {ty} step; its fields: {}", allowed.join(", ")),
            );
        }
        out.push(step(o, ty, &p, depth, errors));
    }
    out
}

/// A number of a step (its default when absent).
fn number(o: &Map<String, Value>, key: &str, default: f64, p: &str, errors: &mut Vec<FieldError>) -> f64 {
    match o.get(key) {
        None => default,
        Some(x) => x.as_f64().unwrap_or_else(|| {
            push(
                errors,
                format!("{p}/{key}"),
                format!("must be a number, got {}", describe(x)),
            );
            default
        }),
    }
}

/// One step of type `ty` at `p`.
fn step(o: &Map<String, Value>, ty: &str, p: &str, depth: usize, errors: &mut Vec<FieldError>) -> Step {
    let speed = number(o, "speed_m_per_s", DEFAULT_SPEED_M_PER_S, p, errors);
    let rate = number(o, "force_rate_n_per_s", DEFAULT_FORCE_RATE_N_PER_S, p, errors);
    // a hold without duration_s is refused as "required" by the program's check
    let duration = number(o, "duration_s", Real::NAN, p, errors);
    let control = match o.get("control").map(|c| c.as_str()) {
        None | Some(Some("position")) => Control::Position,
        Some(Some("force")) => Control::Force,
        Some(_) => {
            push(
                errors,
                format!("{p}/control"),
                "must be \"position\" or \"force\"".into(),
            );
            Control::Position
        }
    };
    // a rate sent is checked under position control too (the core lets a step built in
    // code leave it at 0: no rate)
    if rate == 0.0 && o.contains_key("force_rate_n_per_s") && control == Control::Position {
        let message = "0 N/s is out of range: allowed (0, 10000] N/s".to_string();
        push(errors, format!("{p}/force_rate_n_per_s"), message);
    }
    match ty {
        "load" => Step::Load {
            control,
            speed,
            force_rate: rate,
            until: until(o.get("until"), p, errors),
        },
        "unload" => Step::Unload {
            control,
            speed,
            force_rate: rate,
            until: o.get("until").map_or(Until::Force(0.0), |u| until(Some(u), p, errors)),
        },
        "hold" => Step::Hold { duration, control },
        "cycle" => cycle(o, p, depth, errors),
        _ => Step::Rotate,
    }
}

/// A cycle: its count and its inner steps.
fn cycle(o: &Map<String, Value>, p: &str, depth: usize, errors: &mut Vec<FieldError>) -> Step {
    let count = match o.get("count") {
        Some(Value::Number(n)) if n.as_u64().is_some() => n.as_u64().unwrap_or(0).min(u32::MAX as u64) as u32,
        // a whole number written `88.0` (JSON and JSON Schema's integer)
        Some(Value::Number(n)) if n.as_f64().is_some_and(|x| x.fract() == 0.0 && x >= 0.0) => {
            n.as_f64().unwrap_or(0.0).min(u32::MAX as f64) as u32
        }
        other => {
            push(
                errors,
                format!("{p}/count"),
                format!(
                    "must be a whole number of repetitions ≥ 1, got {}",
                    other.map_or("nothing".into(), describe)
                ),
            );
            1
        }
    };
    let inner = if depth >= MAX_NESTING {
        push(
            errors,
            format!("{p}/steps"),
            format!("cycles are nested more than {MAX_NESTING} deep"),
        );
        Vec::new()
    } else {
        match o.get("steps") {
            Some(v) => steps(v, &format!("{p}/steps"), depth + 1, errors),
            None => {
                push(errors, format!("{p}/steps"), "is required for a cycle".into());
                Vec::new()
            }
        }
    };
    Step::Cycle { count, steps: inner }
}

/// The program of a request (with a pretest where `pretest_allowed`).
fn read_program(v: &Value, pretest_allowed: bool, errors: &mut Vec<FieldError>) -> Program {
    let fields: &[&str] = if pretest_allowed {
        &["steps", "pretest"]
    } else {
        &["steps"]
    };
    if let Value::Object(o) = v {
        for k in o.keys().filter(|k| !fields.contains(&k.as_str())) {
            push(
                errors,
                format!("/program/{}", segment(k)),
                format!("is not a field of this program; its fields: {}", fields.join(", ")),
            );
        }
    }
    let pretest = v.get("pretest").filter(|_| pretest_allowed).and_then(|p| {
        // a key the pretest does not have is refused at its own pointer (it was ignored)
        let known = ["speed_m_per_s", "trigger_force_n"];
        for k in p.as_object().into_iter().flat_map(|o| o.keys()) {
            if !known.contains(&k.as_str()) {
                let message = format!("is not a field of the pretest; its fields: {}", known.join(", "));
                push(errors, format!("/program/pretest/{}", segment(k)), message);
            }
        }
        let get = |k: &str| p.get(k).and_then(Value::as_f64);
        let read = get("speed_m_per_s").zip(get("trigger_force_n"));
        if read.is_none() {
            push(
                errors,
                "/program/pretest".into(),
                "needs speed_m_per_s and trigger_force_n (numbers)".into(),
            );
        }
        read.map(|(speed, trigger_force)| Pretest { speed, trigger_force })
    });
    let list = match v.get("steps") {
        Some(s) => steps(s, "/program/steps", 0, errors),
        None => {
            push(
                errors,
                "/program/steps".into(),
                "is required: the ordered steps of the test".into(),
            );
            Vec::new()
        }
    };
    Program { pretest, steps: list }
}
