//! `GET /api/v1/reproduction/rows/{id}`: one row of the reproduction report, computed now
//! (its request sent to this API, its transform applied), for the page's "run".

use super::error::ApiError;
use axum::Json;
use axum::extract::Path;
use serde_json::Value;

/// One row, recomputed.
pub async fn get_one(Path(id): Path<String>) -> Result<Json<Value>, ApiError> {
    match crate::reproduction::build_one(&id).await {
        Some(row) => Ok(Json(serde_json::to_value(row).unwrap_or(Value::Null))),
        None => Err(ApiError::not_found(format!(
            "no row {id:?} in the reproduction report; the ids are those of GET /api/v1/reproduction"
        ))),
    }
}
