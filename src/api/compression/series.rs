//! `POST /api/v1/compression/series`: granules drawn from a preset's variability, each
//! tested by the same program — the request converted to a spec, planned by
//! [`crate::rigs::compression::series_plan::plan_series`] and run on the pool.

use super::super::AppState;
use super::super::error::{ApiError, FieldError};
use super::super::impact_request::merged;
use super::super::json::ApiJson;
use super::super::negotiate::{Format, negotiate};
use super::request::{SeriesRequest, series_spec};
use super::test::{CSV, with_type};
use crate::rigs::compression::series::series;
use crate::rigs::compression::series_plan::plan_series;
use crate::rigs::compression::series_table::{lab_units, series_table, table_csv};
use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::{IntoResponse, Response};
use serde_json::{Value, json};

/// `POST /api/v1/compression/series`.
pub async fn post_series(
    State(state): State<AppState>,
    headers: HeaderMap,
    ApiJson(req): ApiJson<SeriesRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Csv])?;
    let lab = lab_units(req.units.as_deref(), format == Format::Csv).map_err(|m| ApiError::field("/units", m))?;
    let mut errors: Vec<FieldError> = Vec::new();
    let spec = series_spec(&req, &mut errors);
    let plan = plan_series(&spec).map_err(|ps| merged(ps, &errors))?;
    if !errors.is_empty() {
        return Err(ApiError::invalid(errors));
    }
    let clock = std::time::Instant::now();
    let p = plan.clone();
    let result = state
        .pool
        .run(move |deadline| {
            let (m, n, seed) = (p.material, p.repeats, p.seed);
            series(
                m,
                n,
                seed,
                &p.steps,
                &p.machine,
                &p.detection,
                p.breakage,
                Some(deadline),
            )
        })
        .await?;
    if result.repeats < plan.repeats {
        return Err(super::super::compute::over_budget(state.pool.budget));
    }
    if format == Format::Csv {
        return Ok(with_type(table_csv(&series_table(&result.granules, lab)), CSV));
    }
    let statistics: serde_json::Map<String, Value> = result
        .statistics
        .iter()
        .map(|(k, s)| ((*k).to_string(), json!({"mean": s.mean, "std": s.std, "n": s.n})))
        .collect();
    let mut body = json!({
        "material": req.material,
        "repeats": result.repeats,
        "seed": plan.seed,
        "statistics": statistics,
        "variability": "each granule: diameter uniform in the material's range; yield force and displacement (or plastic stiffness) and breakage force normal with Table 3's means and standard deviations; route B per granule",
        "solver": {"wall_time_s": clock.elapsed().as_secs_f64()},
    });
    if req.include_granules.unwrap_or(false) {
        body["granules"] = serde_json::to_value(&result.granules).unwrap_or(Value::Null);
    }
    Ok(axum::Json(body).into_response())
}
