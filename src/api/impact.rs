//! `POST /api/v1/impact`: one impact from the engine.

use super::AppState;
use super::error::ApiError;
use super::impact_request::{ImpactJob, ImpactRequest, ModelEcho, engine_error, prepare};
use super::json::{ApiJson, ApiQuery};
use super::negotiate::{Format, negotiate};
use super::spelling::respelled;
use crate::charts::{CURVE_CHART_PX, MICRO, Series, line_chart_svg};
use crate::impact::effects::Effect;
use crate::impact::{ImpactResult, ImpactScene, MethodChoice, SolverOptions, simulate};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};

pub use super::impact_request::{MAX_CURVE_POINTS, MAX_STEPS};

/// The JSON body of a response: the result and the model simulated.
#[derive(Serialize)]
struct ImpactResponse<'a> {
    #[serde(flatten)]
    result: &'a ImpactResult,
    model: &'a ModelEcho,
    model_report: &'a [Effect],
    #[serde(skip_serializing_if = "Option::is_none")]
    svg: Option<Charts>,
}

/// Both charts of an impact as SVG.
#[derive(Serialize)]
struct Charts {
    force_overlap: String,
    force_time: String,
}

/// Whether every number of a result is finite (non-finite numbers never reach the output).
pub fn all_finite(r: &ImpactResult) -> bool {
    let scalars = [
        r.restitution,
        r.restitution_from_impulse,
        r.restitution_from_energies,
        r.history_after
            .map_or(0.0, |h| h.max_overlap_m + h.max_force_n + h.permanent_overlap_m),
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
            t.tangential_restitution.unwrap_or(0.0),
            t.rebound_angle_deg,
            t.angular_velocity_rad_per_s,
            t.tangential_rebound_velocity_m_per_s,
        ]
        .iter()
        .all(|x| x.is_finite())
    });
    let flight = r.flight.as_ref().is_none_or(|f| {
        [&f.approach, &f.rebound].iter().all(|t| {
            t.time_s
                .iter()
                .chain(&t.height_m)
                .chain(&t.velocity_m_per_s)
                .all(|x| x.is_finite())
        })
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
    scalars.iter().all(|x| x.is_finite()) && tangential && curve && solver && flight
}

/// Query parameters of the impact route.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImpactQuery {
    /// SVG chart: `force_overlap` (default) or `force_time`.
    pub chart: Option<String>,
}

/// Run a planned impact: inline where its work is bounded, else on the pool under the
/// budget; a time limit is the server's, not a result.
async fn compute(state: &AppState, scene: ImpactScene, options: SolverOptions) -> Result<ImpactResult, ApiError> {
    // Every integration goes to the pool under its budget. Energy-quadrature alone is
    // computed inline: its work is bounded by construction (at most a few thousand force
    // evaluations plus ten per curve point, tens of microseconds), less than the hop to
    // the pool costs.
    let budget = state.pool.budget;
    let bounded = matches!(options.method, MethodChoice::Auto | MethodChoice::EnergyQuadrature)
        && crate::impact::energy_quadrature::not_applicable(&scene).is_none();
    let result = if bounded {
        simulate(&scene, &options)
    } else {
        let run = move |deadline| {
            let options = SolverOptions {
                deadline: Some(deadline),
                ..options
            };
            simulate(&scene, &options)
        };
        state.pool.run(run).await?
    }
    .map_err(engine_error)?;
    if result.solver.end_reason == crate::impact::EndReason::TimeLimit {
        return Err(super::compute::over_budget(budget));
    }
    Ok(result)
}

/// The JSON body: the result, the model, its report and, with `svg`, both charts (so that
/// a page needs one request per run).
fn json_response(result: &ImpactResult, model: &ModelEcho, report: &[Effect], svg: bool) -> Result<Response, ApiError> {
    let svg = svg.then(|| Charts {
        force_overlap: chart_svg(result, model, "force_overlap"),
        force_time: chart_svg(result, model, "force_time"),
    });
    let body = ImpactResponse {
        result,
        model,
        model_report: report,
        svg,
    };
    let mut r = serde_json::to_vec(&body).map_err(internal)?.into_response();
    r.headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static("application/json"));
    Ok(r)
}

/// The handler.
pub async fn post_impact(
    State(state): State<AppState>,
    headers: HeaderMap,
    ApiQuery(q): ApiQuery<ImpactQuery>,
    ApiJson(req): ApiJson<ImpactRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Csv, Format::Svg])?;
    let chart = q.chart.unwrap_or_else(|| "force_overlap".into());
    if chart != "force_overlap" && chart != "force_time" {
        return Err(ApiError::field(
            "/chart",
            respelled(&chart, ["force_overlap", "force_time"])
                .unwrap_or_else(|| format!("{chart:?} is not a chart: force_overlap or force_time")),
        ));
    }
    let mut job = prepare(&req)?;
    if format != Format::Json && job.options.curve_points == 0 {
        job.options.curve_points = crate::impact::spec::defaults::CURVE_POINTS;
    }
    let ImpactJob {
        scene,
        options,
        model,
        notes,
        report,
    } = job;
    let mut result = compute(&state, scene, options).await?;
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
        Format::Svg => {
            let mut resp = chart_svg(&result, &model, &chart).into_response();
            resp.headers_mut()
                .insert(header::CONTENT_TYPE, HeaderValue::from_static("image/svg+xml"));
            Ok(resp)
        }
        Format::Json | Format::Png => json_response(&result, &model, &report, req.svg.unwrap_or(false)),
    }
}

fn internal(e: impl std::fmt::Display) -> ApiError {
    ApiError::new(
        axum::http::StatusCode::INTERNAL_SERVER_ERROR,
        "Internal error",
        e.to_string(),
    )
}

/// A number for CSV: the shortest exact form, and 0 for a negative zero.
fn csv_number(x: f64) -> String {
    if x == 0.0 { "0".into() } else { x.to_string() }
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
            csv_number(c.time_s[i]),
            csv_number(c.overlap_m[i]),
            csv_number(c.force_n[i]),
        ];
        if let Some(t) = tangential {
            row.push(csv_number(t[i]));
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

/// A chart of the curve; the title names the scene (material, law, velocity, target).
fn chart_svg(r: &ImpactResult, model: &ModelEcho, chart: &str) -> String {
    let c = r.curve.clone().unwrap_or_default();
    let scene = format!(
        "{}{} at {} m/s on {}",
        model.material.as_deref().map(|m| format!("{m}, ")).unwrap_or_default(),
        model.law["type"].as_str().unwrap_or("law"),
        crate::math::readable(model.velocity_m_per_s),
        model.target.split(" (").next().unwrap_or("the target"),
    );
    let (what, xl, pts): (&str, &str, Vec<(f64, f64)>) = if chart == "force_time" {
        (
            "Contact force against time",
            "time, µs",
            c.time_s.iter().zip(&c.force_n).map(|(t, f)| (t * MICRO, *f)).collect(),
        )
    } else {
        (
            "Contact force against overlap",
            "overlap, µm",
            c.overlap_m
                .iter()
                .zip(&c.force_n)
                .map(|(s, f)| (s * MICRO, *f))
                .collect(),
        )
    };
    line_chart_svg(
        &format!("{what}: {scene}"),
        xl,
        "force, N",
        &[Series::new("normal force", pts)],
        false,
        false,
        CURVE_CHART_PX.0,
        CURVE_CHART_PX.1,
    )
}
