//! The request of `POST /api/v1/impact`: parsed, checked (every problem at once, each
//! with its JSON pointer) and turned into a scene by the core's contact assembly.

use super::error::{ApiError, FieldError};
use super::law_echo::law_json;
use super::law_parse::{describe, parse_law};
use super::spelling::respelled;
use super::validate::Checker;
use crate::contact::assembly::{Granule, ParameterProblem, Partner, assemble};
use crate::contact::geometry::ElasticBody;
use crate::contact::law_table::LawParams;
use crate::contact::tangential::CundallStrack;
use crate::contact::{History, Kinematics, NormalLaw};
use crate::impact::{ImpactError, ImpactScene, MethodChoice, OnUnstable, SolverOptions};
use crate::materials::{Material, library};
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Largest number of curve points.
pub const MAX_CURVE_POINTS: usize = 10_000;
/// Largest granule diameter, m. The laws hold at any size (their validity is the strain
/// s_max/R, checked for each impact); this bound only keeps the numbers in range, and
/// takes a DEM code's test spheres (LAMMPS' 0.2 m spinning sphere) and boulders alike.
pub const MAX_DIAMETER_M: f64 = 10.0;
/// Largest number of fixed steps one request may ask for.
pub const MAX_STEPS: f64 = 2.0e6;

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

/// The model actually simulated, echoed in the response.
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
    pub report: Vec<crate::rigs::drop::effects::Effect>,
}

/// The preset of this id, or a 422 at /material listing the known ones.
pub fn preset_by_id(id: &str) -> Result<&'static Material, ApiError> {
    library().get(id).ok_or_else(|| {
        let known: Vec<_> = library().materials.iter().map(|m| m.id.as_str()).collect();
        ApiError::field(
            "/material",
            respelled(id, known.iter().copied())
                .unwrap_or_else(|| format!("unknown preset {id:?}; known: {}", known.join(", "))),
        )
    })
}

/// The target: `"steel"` (default, the rig's plate), `"rigid"`, an elastic wall or a
/// second granule.
pub fn target(v: Option<&Value>, c: &mut Checker) -> (Partner, String) {
    let steel = library().target.elastic_body();
    let steel_name = "steel plate (E = 210 GPa, ν = 0.25), the rig's plate".to_string();
    let Some(v) = v else {
        return (Partner::Wall(steel), format!("{steel_name} (default)"));
    };
    match v {
        Value::String(s) if s == "steel" => (Partner::Wall(steel), steel_name),
        Value::String(s) if s == "rigid" => (Partner::Rigid, "rigid wall".into()),
        Value::String(s) => {
            c.push(
                "/target",
                format!(
                    "{s:?} is not a target: \"steel\", \"rigid\", or an object with youngs_modulus_pa and poisson_ratio"
                ),
            );
            (Partner::Rigid, String::new())
        }
        Value::Object(map) => {
            const KNOWN: [&str; 4] = ["youngs_modulus_pa", "poisson_ratio", "diameter_m", "density_kg_m3"];
            for k in map.keys().filter(|k| !KNOWN.contains(&k.as_str())) {
                c.push(
                    &format!("/target/{k}"),
                    format!("is not a field of a target; its fields: {}", KNOWN.join(", ")),
                );
            }
            let mut num = |key: &str, lo: f64, hi: f64, open: bool, required: bool| -> Option<f64> {
                let field = format!("/target/{key}");
                match map.get(key) {
                    None if required => {
                        c.push(&field, "is required for an elastic target");
                        None
                    }
                    None => None,
                    Some(Value::Number(n)) => Some(c.range(&field, n.as_f64().unwrap_or(f64::NAN), lo, hi, open)),
                    Some(other) => {
                        c.push(&field, format!("must be a number, got {}", describe(other)));
                        None
                    }
                }
            };
            let e = num("youngs_modulus_pa", 0.0, 1e13, true, true);
            let nu = num("poisson_ratio", 0.0, 0.4999, false, true);
            let d = num("diameter_m", 1e-6, MAX_DIAMETER_M, true, false);
            let rho = num("density_kg_m3", 1.0, 30_000.0, true, false);
            let body = ElasticBody {
                youngs_modulus: e.unwrap_or(1.0),
                poisson_ratio: nu.unwrap_or(0.0),
            };
            match (d, rho) {
                (Some(diameter), Some(density)) => (
                    Partner::Granule {
                        body,
                        diameter,
                        density,
                    },
                    "granule".into(),
                ),
                (Some(_), None) => {
                    c.push(
                        "/target/density_kg_m3",
                        "is required for a granule partner (with diameter_m)",
                    );
                    (Partner::Wall(body), String::new())
                }
                (None, Some(_)) => {
                    c.push(
                        "/target/diameter_m",
                        "is required with density_kg_m3: a wall has no density that enters an impact; give diameter_m for a granule partner, or leave density_kg_m3 out",
                    );
                    (Partner::Wall(body), String::new())
                }
                (None, None) => (Partner::Wall(body), "elastic wall".into()),
            }
        }
        other => {
            c.push(
                "/target",
                format!("must be \"steel\", \"rigid\" or an object, got {}", describe(other)),
            );
            (Partner::Rigid, String::new())
        }
    }
}

/// The method and its options, with a warning for each option the method does not use.
fn solver(spec: &SolverSpec, c: &mut Checker) -> (MethodChoice, f64, OnUnstable, Vec<String>) {
    let method = match spec.method.as_deref() {
        None => MethodChoice::Auto,
        Some(name) => MethodChoice::from_name(name).unwrap_or_else(|| {
            c.push(
                "/solver/method",
                respelled(name, MethodChoice::names())
                    .unwrap_or_else(|| format!("unknown method {name:?}; known: {}", MethodChoice::names().join(", "))),
            );
            MethodChoice::Auto
        }),
    };
    let rtol = c.range("/solver/rtol", spec.rtol.unwrap_or(1e-8), 1e-14, 0.1, false);
    if let Some(dt) = spec.dt_s {
        c.range("/solver/dt_s", dt, 0.0, 1.0, true);
    }
    let on_unstable = match spec.on_unstable.as_deref() {
        None | Some("refuse") => OnUnstable::Refuse,
        Some("run") => OnUnstable::Run,
        Some(other) => {
            c.push(
                "/solver/on_unstable",
                format!("{other:?} is not allowed: \"refuse\" or \"run\""),
            );
            OnUnstable::Refuse
        }
    };
    // Nothing is silently ignored.
    let mut notes = Vec::new();
    if spec.rtol.is_some() && !method.takes_rtol() {
        notes.push(format!("solver.rtol is not used by {} and was ignored", method.name()));
    }
    if spec.dt_s.is_some() && !method.takes_fixed_step() {
        notes.push(format!(
            "solver.dt_s is not used by {} (it chooses its own steps) and was ignored",
            method.name()
        ));
    }
    if spec.events.is_some() && !method.takes_fixed_step() {
        notes.push(format!(
            "solver.events switches event location of the fixed-step methods only; {} was not affected",
            method.name()
        ));
    }
    if spec.on_unstable.is_some() && !method.takes_fixed_step() {
        notes.push(format!(
            "solver.on_unstable concerns fixed steps only and was not used by {}",
            method.name()
        ));
    }
    (method, rtol, on_unstable, notes)
}

fn problems(pointer_of: impl Fn(&'static str) -> String, ps: Vec<ParameterProblem>) -> Vec<FieldError> {
    ps.into_iter()
        .map(|p| FieldError {
            field: pointer_of(p.parameter),
            message: p.message,
        })
        .collect()
}

/// The JSON pointer of a core law parameter.
pub fn law_pointer(parameter: &'static str) -> String {
    match parameter {
        "radius_m" => "/diameter_m".to_string(),
        "type" => "/law".to_string(),
        p => format!("/law/{p}"),
    }
}

/// Validate a request and build the scene, without computing.
pub fn prepare(req: &ImpactRequest) -> Result<ImpactJob, ApiError> {
    let preset = req.material.as_deref().map(preset_by_id).transpose()?;
    let mut c = Checker::default();
    let d = req.diameter_m.or(preset.map(|m| m.diameter.value));
    let rho = req.density_kg_m3.or(preset.map(|m| m.density.value));
    if d.is_none() {
        c.push("/diameter_m", "is required without a material preset");
    }
    if rho.is_none() {
        c.push("/density_kg_m3", "is required without a material preset");
    }
    let d = d
        .map(|d| c.range("/diameter_m", d, 1e-6, MAX_DIAMETER_M, true))
        .unwrap_or(1e-3);
    let rho = rho
        .map(|r| c.range("/density_kg_m3", r, 1.0, 30_000.0, true))
        .unwrap_or(1000.0);
    let v = c.range(
        "/velocity_m_per_s",
        req.velocity_m_per_s.unwrap_or(2.0),
        0.0,
        100.0,
        true,
    );
    let angle = c.range("/angle_deg", req.angle_deg.unwrap_or(0.0), 0.0, 89.9, false);
    let spin = c.range("/spin_rad_per_s", req.spin_rad_per_s.unwrap_or(0.0), -1e6, 1e6, false);
    let points = req.curve_points.unwrap_or(200);
    if points > MAX_CURVE_POINTS {
        c.push(
            "/curve_points",
            format!("{points} is out of range: allowed [0, {MAX_CURVE_POINTS}]"),
        );
    }
    let (partner, target_name) = target(req.target.as_ref(), &mut c);
    let (method, rtol, on_unstable, notes) = solver(&req.solver.clone().unwrap_or_default(), &mut c);
    if let Some(t) = &req.tangential {
        c.range(
            "/tangential/friction_coefficient",
            t.friction_coefficient,
            0.0,
            2.0,
            false,
        );
        if let Some(k) = t.stiffness_ratio {
            c.range("/tangential/stiffness_ratio", k, 0.0, 10.0, true);
        }
    }
    let gap = c.range("/initial_gap_m", req.initial_gap_m.unwrap_or(0.0), 0.0, 10.0, false);
    let gravity = c.range(
        "/gravity_m_per_s2",
        req.gravity_m_per_s2.unwrap_or(0.0),
        0.0,
        1e4,
        false,
    );
    if let Some(f) = req.record_flight {
        c.range("/record_flight/rebound_time_s", f.rebound_time_s, 0.0, 10.0, false);
        let n = f.points.unwrap_or(50);
        if !(2..=10_000).contains(&n) {
            c.push(
                "/record_flight/points",
                format!("{n} is out of range: allowed [2, 10000]"),
            );
        }
    }
    if let Some(s) = req.prior_max_overlap_m {
        c.range("/prior_max_overlap_m", s, 0.0, 0.5 * d, false);
    }
    let law_params: Option<LawParams> = match &req.law {
        Some(v) => match parse_law(v, "/law") {
            Ok(p) => Some(p),
            Err(errs) => {
                c.errors.extend(errs);
                None
            }
        },
        None if preset.is_none() => {
            c.push("/law", "is required without a material preset");
            None
        }
        None => None,
    };
    c.finish().map_err(ApiError::invalid)?;

    let plate = library().target.elastic_body();
    let preset_values = preset.map(|m| m.preset_values(plate, d)).unwrap_or_default();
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
    .map_err(|ps| ApiError::invalid(problems(law_pointer, ps)))?;
    let mut scene = scene(req, &contact, v, angle, spin)?;
    scene.initial_gap = gap;
    scene.normal_gravity = gravity;
    let options = SolverOptions {
        method,
        rtol,
        dt: req.solver.as_ref().and_then(|s| s.dt_s),
        events: req.solver.as_ref().and_then(|s| s.events).unwrap_or(true),
        on_unstable,
        curve_points: points,
        flight: req.record_flight.map(|f| crate::impact::flight::FlightRequest {
            rebound_time: f.rebound_time_s,
            points: f.points.unwrap_or(50),
        }),
        ..Default::default()
    };
    refuse_too_long(&scene, &options)?;
    let model = ModelEcho {
        material: req.material.clone(),
        law: law_json(&contact.law),
        parameter_route: contact.parameter_route,
        target_compliance: match (partner, contact.partner_compliance_entered) {
            (Partner::Rigid, _) => "none: a rigid wall".into(),
            (_, true) => "included in E* by Eq. 4".into(),
            (_, false) => format!(
                "did not enter: the {} law's stiffnesses are given directly and do not use E*",
                contact.law.name()
            ),
        },
        target: target_name,
        effective_mass_kg: contact.effective_mass,
        diameter_m: d,
        density_kg_m3: rho,
        velocity_m_per_s: v,
        angle_deg: angle,
        spin_rad_per_s: spin,
    };
    let rigid_law = match partner {
        Partner::Wall(_) => assemble(
            Granule {
                diameter: d,
                density: rho,
            },
            Partner::Rigid,
            law_params.as_ref(),
            &preset_values,
            plate,
        )
        .ok()
        .map(|c| c.law),
        _ => None,
    };
    let report = impact_report(&scene, &contact, partner, rigid_law, preset, (d, rho), gravity);
    Ok(ImpactJob {
        scene,
        options,
        model,
        notes,
        report,
    })
}

/// The model report of an impact: the rig's estimates of gravity during the contact,
/// the target's compliance, elastic waves and the plate's thickness (the rig's steel
/// plate), yield and rotation, each with whether this scene models it (the impact route
/// models what the request asks: gravity when `gravity_m_per_s2` is given, the target as
/// chosen).
fn impact_report(
    scene: &ImpactScene,
    contact: &crate::contact::assembly::Contact,
    partner: Partner,
    rigid_law: Option<crate::contact::AnyLaw>,
    preset: Option<&Material>,
    (d, rho): (f64, f64),
    gravity: f64,
) -> Vec<crate::rigs::drop::effects::Effect> {
    use crate::rigs::drop::effects::{Scene, decide, impact_estimates, law_yields, yield_velocity_of};
    use crate::rigs::drop::flight::Body;
    use crate::rigs::drop::plate::{Plate, PlateMaterial};
    let steel = library().target.elastic_body();
    let mut plate = crate::rigs::drop::presets::steel_plate();
    if !matches!(partner, Partner::Wall(b) if b == steel) {
        plate.material = PlateMaterial::Rigid;
    }
    let plate = Plate {
        inclination: 0.0,
        ..plate
    };
    let v = scene.normal_velocity();
    let (max_force, contact_time, change) =
        impact_estimates(contact.law, rigid_law, scene.mass, contact.granule_radius, v);
    let yield_velocity = yield_velocity_of(&contact.law, preset.map(|m| m.yield_pressure.value), rho);
    let s = Scene {
        body: Body {
            diameter: d,
            density: rho,
        },
        fluid: None,
        gravity: if gravity > 0.0 { gravity } else { crate::math::GRAVITY },
        height: None,
        impact_speed: v,
        plate,
        max_force,
        contact_time,
        compliance_change: change,
        law_yields: law_yields(&contact.law),
        yield_velocity,
        oblique: scene.is_oblique(),
    };
    let mut report = decide(&s, 1e-3, false).report;
    report.retain(|l| {
        [
            "gravity_during_contact",
            "target_compliance",
            "elastic_waves",
            "plate_thickness",
            "yield",
            "rotation",
        ]
        .contains(&l.effect)
    });
    for l in &mut report {
        match l.effect {
            "gravity_during_contact" => {
                l.included = gravity > 0.0;
                l.reason = format!(
                    "{}: m g/F_max = {} with F_max ≈ {} N",
                    if gravity > 0.0 {
                        "included, as gravity_m_per_s2 asks"
                    } else {
                        "neglected (gravity_m_per_s2 = 0, the default)"
                    },
                    crate::math::readable(l.estimate),
                    crate::math::readable(max_force)
                );
            }
            "target_compliance" => {
                l.included = contact.partner_compliance_entered && !matches!(partner, Partner::Rigid);
                l.reason = match partner {
                    Partner::Rigid => "a rigid target has none".into(),
                    Partner::Granule { .. } => "a granule partner: its compliance is in E* (Eq. 4)".into(),
                    Partner::Wall(_) if l.included => format!(
                        "included in E* by Eq. 4: against a rigid wall F_max would be {} higher (relative)",
                        crate::math::readable(l.estimate)
                    ),
                    Partner::Wall(_) => format!(
                        "did not enter: the {} law's stiffnesses are given directly and do not use E*",
                        contact.law.name()
                    ),
                };
            }
            "elastic_waves" | "plate_thickness" if !matches!(partner, Partner::Wall(b) if b == steel) => {
                l.reason = "estimated for the rig's steel plate only".into();
            }
            _ => {}
        }
    }
    report
}

/// The scene of an assembled contact: normal, oblique or spinning, with a history.
fn scene(
    req: &ImpactRequest,
    contact: &crate::contact::assembly::Contact,
    v: f64,
    angle: f64,
    spin: f64,
) -> Result<ImpactScene, ApiError> {
    let mut scene = ImpactScene::normal(contact.law, contact.effective_mass, contact.granule_radius, v)
        .map_err(|e| ApiError::field(law_pointer(e.parameter), e.to_string()))?;
    if let Some(s) = req.prior_max_overlap_m.filter(|s| *s > 0.0) {
        if contact.law.is_rate_dependent() || contact.law.has_internal_variable() {
            return Err(ApiError::field(
                "/prior_max_overlap_m",
                format!(
                    "a load history applies to rate-independent laws; the {} law keeps none",
                    contact.law.name()
                ),
            ));
        }
        let mut h = History::default();
        contact.law.advance(&Kinematics::moving(s, 1.0), &mut h);
        contact.law.advance(&Kinematics::moving(s, -0.0), &mut h);
        scene.initial_history = h;
    }
    if angle > 0.0 || spin != 0.0 {
        // ν1 from whatever gives it: the law, else the preset, else the assumed 0.25.
        let nu = contact.poisson_ratio.unwrap_or(0.25);
        let mindlin = CundallStrack::mindlin_ratio(nu).unwrap_or(0.857);
        let (mu, kappa) = match req.tangential {
            Some(t) => (t.friction_coefficient, t.stiffness_ratio.unwrap_or(mindlin)),
            None => (0.0, mindlin),
        };
        let t = CundallStrack::new(mu, kappa).map_err(|e| ApiError::field("/tangential", e.to_string()))?;
        scene = scene
            .oblique(angle.to_radians(), t)
            .map_err(|e| ApiError::field("/angle_deg", e.to_string()))?;
        scene.spin = spin;
    }
    Ok(scene)
}

/// Refuse before computing what would take too long for one request.
fn refuse_too_long(scene: &ImpactScene, options: &SolverOptions) -> Result<(), ApiError> {
    if options.method.takes_fixed_step() {
        let tc = scene.contact_time_estimate();
        let dt = options.dt.unwrap_or(tc / 100.0);
        let steps = tc / dt;
        if steps > MAX_STEPS {
            return Err(ApiError::field(
                "/solver/dt_s",
                format!(
                    "{} s would take about {} steps for an estimated contact time of {} s; one request may take at most {} steps (dt_s >= {} s)",
                    crate::math::readable(dt),
                    crate::math::readable(steps),
                    crate::math::readable(tc),
                    crate::math::readable(MAX_STEPS),
                    crate::math::readable(tc / MAX_STEPS)
                ),
            ));
        }
    }
    Ok(())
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
