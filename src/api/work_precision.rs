//! `POST /api/v1/work-precision`: a sweep of methods × tolerances or steps on a scene.

use super::AppState;
use super::error::ApiError;
use super::json::ApiJson;
use super::negotiate::{Format, negotiate};
use super::spelling::respelled;
use super::validate::Checker;
use crate::charts::work_precision_svg;
use crate::impact::MethodChoice;
use crate::impact::work_precision::{ChartScene, SweepConfig, sweep};
use axum::http::{HeaderMap, HeaderValue, header};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;

/// Largest number of runs (points) of one sweep.
pub const MAX_POINTS: usize = 120;
/// Largest total number of fixed steps of one sweep (all points and repeats).
pub const MAX_TOTAL_STEPS: f64 = 5.0e6;

/// The request body.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorkPrecisionRequest {
    /// `hertz`, `kelvin_voigt`, `walton_braun`, `thornton` or `elastic_plastic`.
    pub scene: String,
    /// Methods (default: all seven).
    pub methods: Option<Vec<String>>,
    /// Tolerances of the adaptive methods (default 1e-3 … 1e-12).
    pub tolerances: Option<Vec<f64>>,
    /// Steps per contact time of the fixed-step methods (default 5 … 10000).
    pub steps_per_contact: Option<Vec<f64>>,
    /// Events for fixed-step methods (default true).
    pub events: Option<bool>,
    /// Timing repeats, the minimum is kept (default 3, at most 10).
    pub repeats: Option<usize>,
    /// Include the chart as an SVG string.
    pub svg: Option<bool>,
}

fn config(req: &WorkPrecisionRequest) -> Result<(ChartScene, SweepConfig), ApiError> {
    let mut c = Checker::default();
    let scene = ChartScene::from_name(&req.scene);
    if scene.is_none() {
        let known: Vec<_> = ChartScene::ALL.iter().map(|s| s.name()).collect();
        c.push(
            "/scene",
            respelled(&req.scene, known.iter().copied())
                .unwrap_or_else(|| format!("unknown scene {:?}; known: {}", req.scene, known.join(", "))),
        );
    }
    let defaults = SweepConfig::default();
    let mut methods = Vec::new();
    if let Some(names) = &req.methods {
        if names.is_empty() {
            c.push("/methods", "must name at least one method");
        }
        for (i, n) in names.iter().enumerate() {
            match MethodChoice::from_name(n) {
                Some(MethodChoice::Auto) => c.push(
                    &format!("/methods/{i}"),
                    "\"auto\" is a choice between methods, not a line of the chart: name energy_quadrature or an integrator",
                ),
                Some(m) => methods.push(m),
                None => c.push(
                    &format!("/methods/{i}"),
                    respelled(n, MethodChoice::names()).unwrap_or_else(|| {
                        format!("unknown method {n:?}; known: {}", MethodChoice::names()[1..].join(", "))
                    }),
                ),
            }
        }
    } else {
        methods = defaults.methods.clone();
    }
    let tolerances = req.tolerances.clone().unwrap_or(defaults.tolerances.clone());
    for (i, t) in tolerances.iter().enumerate() {
        c.range(&format!("/tolerances/{i}"), *t, 1e-14, 0.1, false);
    }
    let steps = req
        .steps_per_contact
        .clone()
        .unwrap_or(defaults.steps_per_contact.clone());
    for (i, n) in steps.iter().enumerate() {
        c.range(&format!("/steps_per_contact/{i}"), *n, 1.0, 1e5, false);
    }
    let repeats = req.repeats.unwrap_or(3);
    if !(1..=10).contains(&repeats) {
        c.push("/repeats", format!("{repeats} is out of range: allowed [1, 10]"));
    }
    c.finish().map_err(ApiError::invalid)?;
    let adaptive = methods.iter().filter(|m| m.takes_rtol()).count();
    let fixed = methods.iter().filter(|m| m.takes_fixed_step()).count();
    let quadrature = methods.len() - adaptive - fixed;
    let points = adaptive * tolerances.len() + fixed * steps.len() + quadrature * 7;
    if points > MAX_POINTS {
        return Err(ApiError::field(
            "/methods",
            format!("{points} points requested; at most {MAX_POINTS} per sweep"),
        ));
    }
    let total = fixed as f64 * steps.iter().sum::<f64>() * repeats as f64;
    if total > MAX_TOTAL_STEPS {
        return Err(ApiError::field(
            "/steps_per_contact",
            format!(
                "{total:.2e} fixed steps in all (methods × steps × repeats); at most {MAX_TOTAL_STEPS:e} per sweep"
            ),
        ));
    }
    let scene = scene.expect("checked");
    Ok((
        scene,
        SweepConfig {
            methods,
            tolerances,
            steps_per_contact: steps,
            events: req.events.unwrap_or(true),
            repeats,
            deadline: None,
        },
    ))
}

/// The handler.
pub async fn post(
    axum::extract::State(state): axum::extract::State<AppState>,
    headers: HeaderMap,
    ApiJson(req): ApiJson<WorkPrecisionRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Svg])?;
    let (scene, cfg) = config(&req)?;
    let budget = state.pool.budget;
    let wp = state
        .pool
        .run(move |deadline| {
            sweep(
                scene,
                &SweepConfig {
                    deadline: Some(deadline),
                    ..cfg
                },
            )
        })
        .await?;
    if !wp.complete {
        return Err(super::compute::over_budget(budget));
    }
    if format == Format::Svg {
        let mut r = work_precision_svg(&wp).into_response();
        r.headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static("image/svg+xml"));
        return Ok(r);
    }
    let mut body = serde_json::to_value(&wp).map_err(|e| {
        ApiError::new(
            axum::http::StatusCode::INTERNAL_SERVER_ERROR,
            "Internal error",
            e.to_string(),
        )
    })?;
    if req.svg.unwrap_or(false) {
        body["svg"] = serde_json::Value::String(work_precision_svg(&wp));
    }
    Ok(axum::Json(body).into_response())
}
