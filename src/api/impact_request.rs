//! The request of `POST /api/v1/impact`: deserialized, converted to the core's
//! [`ImpactSpec`] (the granule preamble by [`granule_spec`], shared with the compression
//! routes) and planned by [`crate::impact::plan::plan`]; problems become JSON pointers.

use super::error::{ApiError, FieldError};
use super::law_echo::law_json;
use super::law_parse::{describe, parse_law};
use super::validate::Checker;
use crate::contact::assembly::Partner;
use crate::contact::field_problem::Problems;
use crate::impact::effects::Effect;
use crate::impact::plan::{ImpactEcho, plan};
use crate::impact::spec::{self, ImpactSpec};
use crate::impact::{ImpactError, ImpactScene, SolverOptions};
use crate::materials::Material;
use crate::materials::granule::{GranuleSpec, LawSpec, PartnerSpec};
use serde::{Deserialize, Serialize};
use serde_json::Value;

pub use crate::impact::spec::{MAX_CURVE_POINTS, MAX_DIAMETER_M, MAX_STEPS};

/// Tangential law of an oblique impact.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TangentialSpec {
    /// μ.
    pub friction_coefficient: f64,
    /// k_t/k_n (default: Mindlin 2(1−ν)/(2−ν) with the granule's ν).
    pub stiffness_ratio: Option<f64>,
}

/// Solver settings.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSpec {
    /// Method name (default auto).
    pub method: Option<String>,
    /// Tolerance of the adaptive methods (default 1e-8).
    pub rtol: Option<f64>,
    /// Fixed step, s (fixed-step methods; default t_c/100).
    pub dt_s: Option<f64>,
    /// Locate events (default true).
    pub events: Option<bool>,
    /// `refuse` (default) or `run`.
    pub on_unstable: Option<String>,
}

/// The request body.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImpactRequest {
    /// Preset id that fills defaults.
    pub material: Option<String>,
    /// Granule diameter, m.
    pub diameter_m: Option<f64>,
    /// Granule density, kg/m³.
    pub density_kg_m3: Option<f64>,
    /// Normal law (default: the preset's drop-rig law); read against the law table.
    pub law: Option<Value>,
    /// Target (default `steel`, the rig's plate).
    pub target: Option<Value>,
    /// Impact speed, m/s.
    pub velocity_m_per_s: Option<f64>,
    /// Impact angle from the normal, degrees (default 0).
    pub angle_deg: Option<f64>,
    /// Spin at impact about the axis normal to the plane of impact, rad/s.
    pub spin_rad_per_s: Option<f64>,
    /// Largest overlap of an earlier load of the same contact, m (history in).
    pub prior_max_overlap_m: Option<f64>,
    /// Tangential law (oblique impacts; absent: frictionless).
    pub tangential: Option<TangentialSpec>,
    /// Solver settings.
    pub solver: Option<SolverSpec>,
    /// Points of the sampled curves (default 200).
    pub curve_points: Option<usize>,
    /// Add both charts (SVG) to the JSON response.
    pub svg: Option<bool>,
    /// Distance to the target at t = 0, m (default 0: start at contact).
    pub initial_gap_m: Option<f64>,
    /// Body-force acceleration towards the target, m/s² (default 0: neglected).
    pub gravity_m_per_s2: Option<f64>,
    /// Record the free flight before and after the contact.
    pub record_flight: Option<FlightSpec>,
}

/// What free flight to record.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSpec {
    /// Time to record after separation, s.
    pub rebound_time_s: f64,
    /// Points of each trajectory (default 50).
    pub points: Option<usize>,
}

/// The model actually simulated, echoed in the response (the API's view of
/// [`ImpactEcho`]).
#[derive(Clone, Debug, Serialize)]
pub struct ModelEcho {
    /// Preset used, if any.
    pub material: Option<String>,
    /// The law with its effective constants.
    pub law: Value,
    /// Where the law's parameters came from.
    pub parameter_route: &'static str,
    /// Target description.
    pub target: String,
    /// Whether the target's compliance entered the law (Eq. 4), and why not otherwise.
    pub target_compliance: String,
    /// Effective mass m*, kg.
    pub effective_mass_kg: f64,
    /// Granule diameter, m.
    pub diameter_m: f64,
    /// Granule density, kg/m³.
    pub density_kg_m3: f64,
    /// Impact speed, m/s.
    pub velocity_m_per_s: f64,
    /// Impact angle from the normal, degrees.
    pub angle_deg: f64,
    /// Spin at impact, rad/s.
    pub spin_rad_per_s: f64,
}

impl From<&ImpactEcho> for ModelEcho {
    fn from(e: &ImpactEcho) -> Self {
        ModelEcho {
            material: e.material.clone(),
            law: law_json(&e.law),
            parameter_route: e.parameter_route,
            target: e.target.clone(),
            target_compliance: e.target_compliance.clone(),
            effective_mass_kg: e.effective_mass,
            diameter_m: e.diameter,
            density_kg_m3: e.density,
            velocity_m_per_s: e.velocity,
            angle_deg: e.angle_deg,
            spin_rad_per_s: e.spin,
        }
    }
}

/// A validated request.
pub struct ImpactJob {
    /// The scene.
    pub scene: ImpactScene,
    /// Solver options.
    pub options: SolverOptions,
    /// What was simulated.
    pub model: ModelEcho,
    /// Warnings about the request itself (options the method does not use).
    pub notes: Vec<String>,
    /// The effects of this scene, their estimated sizes and whether they are modelled.
    pub report: Vec<Effect>,
}

/// The preset of this id, or a 422 at /material listing the known ones.
pub fn preset_by_id(id: &str) -> Result<&'static Material, ApiError> {
    crate::materials::granule::preset(id).map_err(|p| ApiError::problems(vec![p]))
}

/// The target as the core's partner spec: `"steel"` (default, the rig's plate),
/// `"rigid"`, an elastic wall or a second granule; what cannot be read goes to `errors`.
pub fn partner_spec(v: Option<&Value>, errors: &mut Vec<FieldError>) -> PartnerSpec {
    let mut push = |field: String, message: String| errors.push(FieldError { field, message });
    let map = match v {
        None => return PartnerSpec::Steel { defaulted: true },
        Some(Value::String(s)) if s == "steel" => return PartnerSpec::Steel { defaulted: false },
        Some(Value::String(s)) if s == "rigid" => return PartnerSpec::Rigid,
        Some(Value::String(s)) => {
            push(
                "/target".into(),
                format!(
                    "{s:?} is not a target: \"steel\", \"rigid\", or an object with youngs_modulus_pa and poisson_ratio"
                ),
            );
            return PartnerSpec::Rigid;
        }
        Some(Value::Object(map)) => map,
        Some(other) => {
            push(
                "/target".into(),
                format!("must be \"steel\", \"rigid\" or an object, got {}", describe(other)),
            );
            return PartnerSpec::Rigid;
        }
    };
    const KNOWN: [&str; 4] = ["youngs_modulus_pa", "poisson_ratio", "diameter_m", "density_kg_m3"];
    for k in map.keys().filter(|k| !KNOWN.contains(&k.as_str())) {
        push(
            format!("/target/{k}"),
            format!("is not a field of a target; its fields: {}", KNOWN.join(", ")),
        );
    }
    let mut num = |key: &str| match map.get(key) {
        None => None,
        Some(Value::Number(n)) => Some(n.as_f64().unwrap_or(f64::NAN)),
        Some(other) => {
            push(
                format!("/target/{key}"),
                format!("must be a number, got {}", describe(other)),
            );
            Some(f64::NAN)
        }
    };
    PartnerSpec::Elastic {
        youngs_modulus: num("youngs_modulus_pa"),
        poisson_ratio: num("poisson_ratio"),
        diameter: num("diameter_m"),
        density: num("density_kg_m3"),
    }
}

/// The target resolved (for routes that read only the target); problems go to `c`.
pub fn target(v: Option<&Value>, c: &mut Checker) -> (Partner, String) {
    let spec = partner_spec(v, &mut c.errors);
    let mut p = Problems::default();
    let out = spec.resolve(MAX_DIAMETER_M, &mut p);
    let read = c.errors.clone();
    let new = p.0.into_iter().map(FieldError::from);
    c.errors
        .extend(new.filter(|e| !read.iter().any(|r| r.field == e.field)));
    out
}

/// The granule preamble of a request (`material`, `diameter_m`, `density_kg_m3`, `law`)
/// as the core's spec; a law that cannot be read leaves its problems in `errors`.
pub fn granule_spec(
    material: &Option<String>,
    diameter_m: Option<f64>,
    density_kg_m3: Option<f64>,
    law: Option<&Value>,
    partner: PartnerSpec,
    errors: &mut Vec<FieldError>,
) -> GranuleSpec {
    let law = match law.map(|v| parse_law(v, "/law")) {
        None => LawSpec::PresetDefault,
        Some(Ok(p)) => LawSpec::Given(p),
        Some(Err(e)) => {
            errors.extend(e);
            LawSpec::Unreadable
        }
    };
    GranuleSpec {
        material: material.clone(),
        diameter: diameter_m,
        density: density_kg_m3,
        law,
        partner,
    }
}

/// The request in the core's words; what cannot be read goes to `errors`.
pub fn impact_spec(req: &ImpactRequest, errors: &mut Vec<FieldError>) -> ImpactSpec {
    let partner = partner_spec(req.target.as_ref(), errors);
    let granule = granule_spec(
        &req.material,
        req.diameter_m,
        req.density_kg_m3,
        req.law.as_ref(),
        partner,
        errors,
    );
    let solver = req.solver.clone().unwrap_or_default();
    ImpactSpec {
        granule,
        velocity: req.velocity_m_per_s,
        angle_deg: req.angle_deg,
        spin: req.spin_rad_per_s,
        prior_max_overlap: req.prior_max_overlap_m,
        tangential: req.tangential.map(|t| spec::TangentialSpec {
            friction: t.friction_coefficient,
            stiffness_ratio: t.stiffness_ratio,
        }),
        solver: spec::SolverSpec {
            method: solver.method,
            rtol: solver.rtol,
            dt: solver.dt_s,
            events: solver.events,
            on_unstable: solver.on_unstable,
        },
        curve_points: req.curve_points,
        initial_gap: req.initial_gap_m,
        gravity: req.gravity_m_per_s2,
        flight: req.record_flight.map(|f| spec::FlightSpec {
            rebound_time: f.rebound_time_s,
            points: f.points,
        }),
    }
}

/// The problems of a spec and those of reading the request (which win at the same
/// field); an unknown preset is answered alone.
pub fn merged(ps: Vec<crate::contact::field_problem::FieldProblem>, read: &[FieldError]) -> ApiError {
    if ps.len() == 1 && ps[0].path == ["material"] {
        return ApiError::problems(ps);
    }
    let mut all: Vec<FieldError> = ps
        .into_iter()
        .map(FieldError::from)
        .filter(|e| !read.iter().any(|r| r.field == e.field))
        .collect();
    all.extend(read.iter().cloned());
    ApiError::invalid(all)
}

/// The JSON pointer of a core law parameter.
pub fn law_pointer(parameter: &'static str) -> String {
    format!("/{}", crate::materials::granule::law_path(parameter))
}

/// Validate a request and plan the impact, without computing.
pub fn prepare(req: &ImpactRequest) -> Result<ImpactJob, ApiError> {
    let mut errors = Vec::new();
    let spec = impact_spec(req, &mut errors);
    let planned = plan(&spec).map_err(|ps| merged(ps, &errors))?;
    if !errors.is_empty() {
        return Err(ApiError::invalid(errors));
    }
    Ok(ImpactJob {
        model: ModelEcho::from(&planned.echo),
        scene: planned.scene,
        options: planned.options,
        notes: planned.notes,
        report: planned.report,
    })
}

/// Map an engine refusal to a 422 naming the field.
pub fn engine_error(e: ImpactError) -> ApiError {
    match e {
        ImpactError::NotApplicable { method, reason } => ApiError::field(
            "/solver/method",
            format!("{method} cannot solve this scene: {reason}; use \"auto\" or an integrator"),
        ),
        ImpactError::OutOfValidity(v) => {
            let field = match v.parameter {
                "velocity_m_per_s" => "/velocity_m_per_s".to_string(),
                p => format!("/law/{p}"),
            };
            let mut err = ApiError::field(field, v.reason);
            err.title = "Outside the validity of the contact law".into();
            err
        }
        ImpactError::Unstable {
            method,
            omega_dt,
            bound,
            suggested_dt,
            contact_time_over_dt,
            advice,
        } => {
            let r = crate::math::readable;
            let mut err = ApiError::field(
                "/solver/dt_s",
                format!(
                    "{method}: ω_max·dt = {} exceeds the stability bound {} (estimated contact time / dt = {}); {advice}",
                    r(omega_dt),
                    r(bound),
                    r(contact_time_over_dt)
                ),
            );
            err.title = "Unstable step".into();
            if let Some(s) = suggested_dt {
                err.detail = format!("{}; suggested dt_s <= {} s", err.detail, r(s));
            }
            err
        }
        ImpactError::InvalidOption {
            parameter,
            value,
            allowed,
        } => ApiError::field(
            format!("/solver/{parameter}"),
            format!("{} is out of range: {allowed}", crate::math::readable(value)),
        ),
    }
}
