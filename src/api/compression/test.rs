//! `POST /api/v1/compression`: one test on the compression rig — the request converted
//! to a spec, planned by [`crate::rigs::compression::plan::plan`], run on the pool under
//! its budget, and answered as JSON, CSV or SVG through the API's own view types.

use super::super::AppState;
use super::super::error::{ApiError, FieldError};
use super::super::impact_request::merged;
use super::super::json::{ApiJson, ApiQuery};
use super::super::law_echo::law_json;
use super::super::negotiate::{Format, negotiate};
use super::super::spelling::respelled;
use super::request::{CompressionRequest, compression_spec};
use super::view::{ReportLine, hardening_json};
use crate::charts::{CURVE_CHART_PX, MICRO, Series, line_chart_svg};
use crate::math::readable;
use crate::rigs::compression::plan::{CompressionEcho, CompressionPlan, plan};
use crate::rigs::compression::specimen_results::{SpecimenResults, specimen_results};
use crate::rigs::compression::{CompressionResult, EndReason, run};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// The response.
#[derive(Serialize)]
struct CompressionResponse<'a> {
    #[serde(flatten)]
    result: &'a CompressionResult,
    results: SpecimenResults,
    model_report: Vec<ReportLine>,
    model: Value,
    solver: Value,
    #[serde(skip_serializing_if = "Option::is_none")]
    svg: Option<Value>,
}

/// Query parameters.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompressionQuery {
    /// SVG chart: `force_displacement` (default) or `force_time`.
    pub chart: Option<String>,
}

/// The echo of a test as the API's JSON.
fn model_json(e: &CompressionEcho) -> Value {
    let m = &e.machine;
    json!({
        "material": e.material,
        "law": law_json(&e.law),
        "parameter_route": e.parameter_route,
        "plates": e.plates,
        "diameter_m": e.diameter,
        "density_kg_m3": e.density,
        "breakage_force_n": e.breakage.force,
        "breakage_force_z": e.breakage_force_z,
        "breakage_fall_time_s": e.breakage.fall_time,
        "breakage_residual_fraction": e.breakage.residual_fraction,
        "sampling_hz": m.sampling_hz,
        "frame_stiffness_n_per_m": m.frame_stiffness,
        "force_noise_n": m.force_noise,
        "force_resolution_n": m.force_resolution,
        "seed": m.seed,
        "reversal_pause_s": m.reversal_pause,
        "break_detection": {"drop_percent_of_peak": e.breakage.drop_percent_of_peak, "activation_force_n": e.breakage.activation_force},
        "cyclic_hardening": hardening_json(&e.hardening),
    })
}

/// Validate a request and plan the test, without running it.
fn prepare(req: &CompressionRequest) -> Result<CompressionPlan, ApiError> {
    let mut errors: Vec<FieldError> = Vec::new();
    let spec = compression_spec(req, &mut errors);
    let planned = plan(&spec).map_err(|ps| merged(ps, &errors))?;
    if !errors.is_empty() {
        return Err(ApiError::invalid(errors));
    }
    Ok(planned)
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
        let um = |s: &f64| s * MICRO;
        let pts = c.displacement_m.iter().map(um).zip(c.force_n.iter().copied()).collect();
        ("Force against displacement", "displacement, µm", pts)
    };
    let title = format!("{what}: {scene}");
    let (w, h) = CURVE_CHART_PX;
    line_chart_svg(&title, xl, "force, N", &[Series::new("force", pts)], false, false, w, h)
}

/// The content type of CSV answers.
pub const CSV: &str = "text/csv; charset=utf-8";

/// A body with its content type.
pub fn with_type(body: impl IntoResponse, content_type: &'static str) -> Response {
    let mut r = body.into_response();
    r.headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static(content_type));
    r
}

fn csv(result: &CompressionResult) -> Response {
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(["time_s", "displacement_m", "force_n"]);
    let _ = w.write_record(["s", "m", "N"]);
    let c = &result.curve;
    for i in 0..c.time_s.len() {
        let row = [c.time_s[i], c.displacement_m[i], c.force_n[i]].map(|x| x.to_string());
        let _ = w.write_record(row);
    }
    with_type(w.into_inner().unwrap_or_default(), "text/csv; charset=utf-8")
}

fn json_body(result: &CompressionResult, plan: &CompressionPlan, svg: bool) -> Result<Response, ApiError> {
    let model = model_json(&plan.echo);
    let svg = svg.then(|| {
        json!({"force_displacement": chart(result, &model, "force_displacement"), "force_time": chart(result, &model, "force_time")})
    });
    let body = CompressionResponse {
        result,
        results: specimen_results(&plan.specimen, result),
        model_report: plan.report.iter().map(ReportLine::from).collect(),
        solver: json!({"wall_time_s": result.wall_time_s, "samples": result.samples, "method": "quasi-static force equilibrium at every sample"}),
        model,
        svg,
    };
    let bytes = serde_json::to_vec(&body)
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, "Internal error", e.to_string()))?;
    Ok(with_type(bytes, "application/json"))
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
    let planned = prepare(&req)?;
    let job = planned.clone();
    let (result, late) = state
        .pool
        .run(move |deadline| {
            let p = &job;
            let r = run(
                &p.specimen,
                p.program.pretest,
                &p.steps,
                &p.machine,
                &p.breakage,
                Some(deadline),
            );
            (r, std::time::Instant::now() >= deadline)
        })
        .await?;
    // within the estimate but out of wall time: the server's limit, not a result
    if late && result.end_reason == EndReason::Aborted {
        return Err(super::super::compute::over_budget(state.pool.budget));
    }
    match format {
        Format::Csv => Ok(csv(&result)),
        Format::Svg => Ok(with_type(
            chart(&result, &model_json(&planned.echo), &which),
            "image/svg+xml",
        )),
        Format::Json | Format::Png => json_body(&result, &planned, req.svg.unwrap_or(false)),
    }
}
