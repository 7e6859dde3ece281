//! `POST /api/v1/impact`: one impact from the engine.

use super::AppState;
use super::error::{ApiError, FieldError};
use super::json::ApiJson;
use super::law_spec::{ContactContext, LawSpec, law_json};
use super::negotiate::{Format, negotiate};
use super::validate::Checker;
use crate::charts::{Series, line_chart_svg};
use crate::contact::geometry::{ElasticBody, effective_mass, effective_radius, sphere_mass};
use crate::contact::tangential::CundallStrack;
use crate::impact::{ImpactError, ImpactResult, ImpactScene, MethodChoice, OnUnstable, SolverOptions, simulate};
use crate::materials::library;
use axum::extract::{Query, State};
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// Largest number of curve points.
pub const MAX_CURVE_POINTS: usize = 10_000;
/// Largest number of fixed steps one request may ask for.
pub const MAX_STEPS: f64 = 2.0e6;

/// The target of an impact.
#[derive(Clone, Debug, Deserialize)]
#[serde(untagged)]
pub enum TargetSpec {
    /// `"rigid"` or `"steel"` (the library's plate).
    Named(String),
    /// An elastic wall, or another granule when `diameter_m` is given.
    Body(TargetBody),
}

/// An elastic partner.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetBody {
    /// E2, Pa.
    pub youngs_modulus_pa: f64,
    /// ν2.
    pub poisson_ratio: f64,
    /// ρ2, kg/m³ (needed for a granule partner).
    pub density_kg_m3: Option<f64>,
    /// Partner granule diameter, m (absent: a wall).
    pub diameter_m: Option<f64>,
}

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
    /// Method name (default dop853).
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
    /// Normal law (default: the preset's drop-rig law, else Hertz).
    pub law: Option<LawSpec>,
    /// Target (default `rigid`).
    pub target: Option<TargetSpec>,
    /// Impact speed, m/s.
    pub velocity_m_per_s: Option<f64>,
    /// Impact angle from the normal, degrees (default 0).
    pub angle_deg: Option<f64>,
    /// Tangential law (oblique impacts; absent: frictionless).
    pub tangential: Option<TangentialSpec>,
    /// Solver settings.
    pub solver: Option<SolverSpec>,
    /// Points of the sampled curves (default 200).
    pub curve_points: Option<usize>,
}

/// The model actually simulated, echoed in the response.
#[derive(Clone, Debug, Serialize)]
pub struct ModelEcho {
    /// Preset used, if any.
    pub material: Option<String>,
    /// The law with its effective constants.
    pub law: Value,
    /// Target description.
    pub target: String,
    /// Effective mass m*, kg.
    pub effective_mass_kg: f64,
    /// Granule diameter, m.
    pub diameter_m: f64,
    /// Granule density, kg/m³.
    pub density_kg_m3: f64,
    /// Impact speed, m/s.
    pub velocity_m_per_s: f64,
    /// Impact angle, degrees.
    pub angle_deg: f64,
}

/// The JSON body of a response: the result and the model simulated.
#[derive(Serialize)]
struct ImpactResponse<'a> {
    #[serde(flatten)]
    result: &'a ImpactResult,
    model: &'a ModelEcho,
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
}

/// Validate a request and build the scene, without computing.
pub fn prepare(req: &ImpactRequest) -> Result<ImpactJob, ApiError> {
    let mut c = Checker::default();
    let preset = match &req.material {
        Some(id) => Some(library().get(id).ok_or_else(|| {
            let known: Vec<_> = library().materials.iter().map(|m| m.id.as_str()).collect();
            ApiError::field(
                "/material",
                format!("unknown preset {id:?}; known: {}", known.join(", ")),
            )
        })?),
        None => None,
    };
    let d = req.diameter_m.or(preset.map(|m| m.diameter.value));
    let rho = req.density_kg_m3.or(preset.map(|m| m.density.value));
    let (Some(d), Some(rho)) = (d, rho) else {
        let mut errs = Vec::new();
        if d.is_none() {
            errs.push(FieldError {
                field: "/diameter_m".into(),
                message: "is required without a material preset".into(),
            });
        }
        if rho.is_none() {
            errs.push(FieldError {
                field: "/density_kg_m3".into(),
                message: "is required without a material preset".into(),
            });
        }
        return Err(ApiError::invalid(errs));
    };
    c.range("/diameter_m", d, 1e-6, 0.1, true);
    c.range("/density_kg_m3", rho, 1.0, 30_000.0, true);
    let v = c.range(
        "/velocity_m_per_s",
        req.velocity_m_per_s.unwrap_or(2.0),
        0.0,
        100.0,
        true,
    );
    let angle = c.range("/angle_deg", req.angle_deg.unwrap_or(0.0), 0.0, 89.9, false);
    let points = req.curve_points.unwrap_or(200);
    if points > MAX_CURVE_POINTS {
        c.push(
            "/curve_points",
            format!("{points} is out of range: allowed [0, {MAX_CURVE_POINTS}]"),
        );
    }
    // Target.
    let steel = &library().target;
    let (partner, target_name, partner_body) = match &req.target {
        None => (
            steel.elastic_body(),
            "steel plate (E = 210 GPa, ν = 0.25), the rig's plate (default)".to_string(),
            None,
        ),
        Some(TargetSpec::Named(n)) if n == "rigid" => (ElasticBody::RIGID, "rigid wall".into(), None),
        Some(TargetSpec::Named(n)) if n == "steel" => {
            (steel.elastic_body(), "steel plate (E = 210 GPa, ν = 0.25)".into(), None)
        }
        Some(TargetSpec::Named(n)) => {
            return Err(ApiError::field(
                "/target",
                format!("{n:?} is not a target: use \"rigid\", \"steel\" or an object"),
            ));
        }
        Some(TargetSpec::Body(b)) => {
            c.range("/target/youngs_modulus_pa", b.youngs_modulus_pa, 0.0, 1e13, true);
            c.range("/target/poisson_ratio", b.poisson_ratio, 0.0, 0.4999, false);
            if let Some(dt) = b.diameter_m {
                c.range("/target/diameter_m", dt, 1e-6, 0.1, true);
                match b.density_kg_m3 {
                    Some(r) => {
                        c.range("/target/density_kg_m3", r, 1.0, 30_000.0, true);
                    }
                    None => c.push("/target/density_kg_m3", "is required for a granule partner"),
                }
            }
            let body = ElasticBody {
                youngs_modulus: b.youngs_modulus_pa,
                poisson_ratio: b.poisson_ratio,
            };
            let name = if b.diameter_m.is_some() {
                "granule"
            } else {
                "elastic wall"
            };
            (body, name.to_string(), Some(b.clone()))
        }
    };
    let solver = req.solver.clone().unwrap_or_default();
    let method = match solver.method.as_deref() {
        None => MethodChoice::Auto,
        Some(name) => match MethodChoice::from_name(name) {
            Some(m) => m,
            None => {
                c.push(
                    "/solver/method",
                    format!("unknown method {name:?}; known: {}", MethodChoice::names().join(", ")),
                );
                MethodChoice::Auto
            }
        },
    };
    // Nothing is silently ignored: options the chosen method does not use are answered
    // with a warning in the response.
    let mut notes = Vec::new();
    if solver.rtol.is_some() && !method.takes_rtol() {
        notes.push(format!("solver.rtol is not used by {} and was ignored", method.name()));
    }
    if solver.dt_s.is_some() && !method.takes_fixed_step() {
        notes.push(format!(
            "solver.dt_s is not used by {} (it chooses its own steps) and was ignored",
            method.name()
        ));
    }
    if solver.events.is_some() && !method.takes_fixed_step() {
        notes.push(format!(
            "solver.events only switches event location of the fixed-step methods; {} always locates its events",
            method.name()
        ));
    }
    if solver.on_unstable.is_some() && !method.takes_fixed_step() {
        notes.push(format!(
            "solver.on_unstable concerns fixed steps only and was not used by {}",
            method.name()
        ));
    }
    let rtol = c.range("/solver/rtol", solver.rtol.unwrap_or(1e-8), 1e-14, 0.1, false);
    if let Some(dt) = solver.dt_s {
        c.range("/solver/dt_s", dt, 0.0, 1.0, true);
    }
    let on_unstable = match solver.on_unstable.as_deref() {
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
    c.finish().map_err(ApiError::invalid)?;

    // Geometry and law.
    let r1 = 0.5 * d;
    let m1 = sphere_mass(d, rho);
    let (radius, mass) = match &partner_body {
        Some(TargetBody {
            diameter_m: Some(d2),
            density_kg_m3: Some(r2),
            ..
        }) => (
            effective_radius(r1, 0.5 * d2),
            effective_mass(m1, sphere_mass(*d2, *r2)),
        ),
        _ => (r1, m1),
    };
    let ctx = ContactContext {
        preset_youngs_modulus: preset.and_then(|m| m.youngs_modulus.as_ref().map(|e| e.value)),
        preset_poisson_ratio: preset.map(|m| m.poisson_ratio.value),
        preset_yield_pressure: preset.map(|m| m.yield_pressure.value),
        preset_walton_braun: preset.and_then(|m| match m.drop_law {
            crate::contact::AnyLaw::WaltonBraun(w) => Some((w.loading_stiffness, w.unloading_stiffness(0.0))),
            _ => None,
        }),
        preset_route_b: preset.and_then(|m| m.route_b_set(steel.elastic_body())),
        preset_yield_force: preset.and_then(|m| m.yield_force.as_ref().map(|f| (f.value, m.diameter.value))),
        plate_compliance: steel.elastic_body().compliance(),
        partner_compliance: partner.compliance(),
        radius,
    };
    let law = match (&req.law, preset) {
        (Some(spec), _) => spec.build(&ctx).map_err(ApiError::invalid)?,
        (None, Some(p)) => p.drop_law,
        (None, None) => return Err(ApiError::field("/law", "is required without a material preset")),
    };
    let mut scene = ImpactScene::normal(law, mass, r1, v)
        .map_err(|e| ApiError::field(format!("/{}", e.parameter), e.to_string()))?;
    if angle > 0.0 {
        // ν1 from whatever gives it: the law, else the preset, else the assumed 0.25.
        let nu = req
            .law
            .as_ref()
            .and_then(LawSpec::poisson_ratio)
            .or(ctx.preset_poisson_ratio)
            .unwrap_or(0.25);
        let (mu, kappa) = match req.tangential {
            Some(t) => (
                t.friction_coefficient,
                t.stiffness_ratio
                    .unwrap_or(CundallStrack::mindlin_ratio(nu).unwrap_or(0.857)),
            ),
            None => (0.0, CundallStrack::mindlin_ratio(nu).unwrap_or(0.857)),
        };
        let t = CundallStrack::new(mu, kappa).map_err(|e| ApiError::field("/tangential", e.to_string()))?;
        scene = scene
            .oblique(angle.to_radians(), t)
            .map_err(|e| ApiError::field("/angle_deg", e.to_string()))?;
    }
    let options = SolverOptions {
        method,
        rtol,
        dt: solver.dt_s,
        events: solver.events.unwrap_or(true),
        on_unstable,
        curve_points: points,
        ..Default::default()
    };
    // Refuse before computing what would take too long.
    if method.takes_fixed_step() {
        let tc = scene.contact_time_estimate();
        let dt = options.dt.unwrap_or(tc / 100.0);
        let steps = tc / dt;
        if steps > MAX_STEPS {
            return Err(ApiError::field(
                "/solver/dt_s",
                format!(
                    "{dt:e} s would take about {steps:.2e} steps for an estimated contact time of {tc:.3e} s; the limit is {MAX_STEPS:e} steps (dt >= {:.3e} s)",
                    tc / MAX_STEPS
                ),
            ));
        }
    }
    let model = ModelEcho {
        material: req.material.clone(),
        law: law_json(&law),
        target: target_name,
        effective_mass_kg: mass,
        diameter_m: d,
        density_kg_m3: rho,
        velocity_m_per_s: v,
        angle_deg: angle,
    };
    Ok(ImpactJob {
        scene,
        options,
        model,
        notes,
    })
}

/// Map an engine refusal to a 422 naming the step field.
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
            let mut err = ApiError::field(
                "/solver/dt_s",
                format!(
                    "{method}: omega_max*dt = {omega_dt:.3} exceeds the stability bound {bound:.3} (estimated contact time / dt = {contact_time_over_dt:.1}); {advice}"
                ),
            );
            err.title = "Unstable step".into();
            if let Some(s) = suggested_dt {
                err.detail = format!("{}; suggested dt_s <= {s:.3e}", err.detail);
            }
            err
        }
        ImpactError::InvalidOption {
            parameter,
            value,
            allowed,
        } => ApiError::field(
            format!("/solver/{parameter}"),
            format!("{value} is out of range: {allowed}"),
        ),
    }
}

/// Whether every number of a result is finite (non-finite numbers never reach the output).
pub fn all_finite(r: &ImpactResult) -> bool {
    let scalars = [
        r.restitution,
        r.restitution_from_impulse,
        r.restitution_from_energies,
        r.contact_time_s,
        r.max_force_n,
        r.max_overlap_m,
        r.permanent_overlap_m,
        r.dissipated_energy_j,
        r.impact_energy_j,
        r.rebound_velocity_m_per_s,
        r.solver.wall_time_s,
    ];
    let tangential = r.tangential.is_none_or(|t| {
        [
            t.tangential_restitution,
            t.rebound_angle_rad,
            t.angular_velocity_rad_per_s,
            t.tangential_rebound_velocity_m_per_s,
        ]
        .iter()
        .all(|x| x.is_finite())
    });
    let curve = r.curve.as_ref().is_none_or(|c| {
        c.time_s
            .iter()
            .chain(&c.overlap_m)
            .chain(&c.force_n)
            .chain(c.tangential_force_n.iter().flatten())
            .all(|x| x.is_finite())
    });
    let solver = [
        r.solver.rtol,
        r.solver.dt_s,
        r.solver.omega_dt,
        r.solver.stability_bound,
    ]
    .iter()
    .flatten()
    .all(|x| x.is_finite());
    scalars.iter().all(|x| x.is_finite()) && tangential && curve && solver
}

/// Query parameters of the impact route.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImpactQuery {
    /// SVG chart: `force-overlap` (default) or `force-time`.
    pub chart: Option<String>,
}

/// The handler.
pub async fn post_impact(
    State(state): State<AppState>,
    headers: HeaderMap,
    Query(q): Query<ImpactQuery>,
    ApiJson(req): ApiJson<ImpactRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Csv, Format::Svg])?;
    let chart = q.chart.unwrap_or_else(|| "force-overlap".into());
    if chart != "force-overlap" && chart != "force-time" {
        return Err(ApiError::field(
            "/chart",
            format!("{chart:?} is not a chart: force-overlap or force-time"),
        ));
    }
    let mut job = prepare(&req)?;
    if format != Format::Json && job.options.curve_points == 0 {
        job.options.curve_points = 200;
    }
    let ImpactJob {
        scene,
        options,
        model,
        notes,
    } = job;
    // Every computation goes to the pool under its budget, whatever its method.
    let budget = state.pool.budget;
    let mut result = state
        .pool
        .run(move |deadline| {
            simulate(
                &scene,
                &SolverOptions {
                    deadline: Some(deadline),
                    ..options
                },
            )
        })
        .await?
        .map_err(engine_error)?;
    if result.solver.end_reason == crate::impact::EndReason::TimeLimit {
        return Err(super::compute::over_budget(budget));
    }
    result.solver.warnings.extend(notes);
    if !all_finite(&result) {
        return Err(ApiError::field(
            "/solver",
            format!(
                "the integration with {} blew up (non-finite state, end reason {:?}); choose a smaller dt_s or an adaptive method",
                result.solver.method, result.solver.end_reason
            ),
        ));
    }
    match format {
        Format::Csv => Ok(csv_response(&result)),
        Format::Svg => Ok(svg_response(&result, &chart)),
        Format::Json => {
            let body = serde_json::to_vec(&ImpactResponse {
                result: &result,
                model: &model,
            })
            .map_err(internal)?;
            let mut r = body.into_response();
            r.headers_mut()
                .insert(header::CONTENT_TYPE, HeaderValue::from_static("application/json"));
            Ok(r)
        }
    }
}

fn internal(e: impl std::fmt::Display) -> ApiError {
    ApiError::new(
        axum::http::StatusCode::INTERNAL_SERVER_ERROR,
        "Internal error",
        e.to_string(),
    )
}

/// The curve as CSV with units in the header.
pub fn csv_response(r: &ImpactResult) -> Response {
    let mut w = csv::Writer::from_writer(Vec::new());
    let c = r.curve.clone().unwrap_or_default();
    let tangential = c.tangential_force_n.as_ref();
    let mut header = vec!["time_s", "overlap_m", "force_n"];
    if tangential.is_some() {
        header.push("tangential_force_n");
    }
    let _ = w.write_record(&header);
    for i in 0..c.time_s.len() {
        let mut row = vec![
            c.time_s[i].to_string(),
            c.overlap_m[i].to_string(),
            c.force_n[i].to_string(),
        ];
        if let Some(t) = tangential {
            row.push(t[i].to_string());
        }
        let _ = w.write_record(&row);
    }
    let body = w.into_inner().unwrap_or_default();
    let mut resp = body.into_response();
    resp.headers_mut().insert(
        header::CONTENT_TYPE,
        HeaderValue::from_static("text/csv; charset=utf-8"),
    );
    resp
}

fn svg_response(r: &ImpactResult, chart: &str) -> Response {
    let c = r.curve.clone().unwrap_or_default();
    let (title, xl, pts): (&str, &str, Vec<(f64, f64)>) = if chart == "force-time" {
        (
            "Contact force against time",
            "time, µs",
            c.time_s.iter().zip(&c.force_n).map(|(t, f)| (t * 1e6, *f)).collect(),
        )
    } else {
        (
            "Contact force against overlap",
            "overlap, µm",
            c.overlap_m.iter().zip(&c.force_n).map(|(s, f)| (s * 1e6, *f)).collect(),
        )
    };
    let svg = line_chart_svg(
        title,
        xl,
        "force, N",
        &[Series {
            label: "normal force".into(),
            points: pts,
        }],
        false,
        false,
        640,
        400,
    );
    let mut resp = svg.into_response();
    resp.headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static("image/svg+xml"));
    resp
}
