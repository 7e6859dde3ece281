//! `GET /api/v1/materials` and `GET /api/v1/materials/{id}`.

use super::error::ApiError;
use super::law_echo::law_json;
use crate::materials::{Material, library};
use axum::Json;
use axum::extract::Path;
use serde_json::{Value, json};

fn material_json(m: &Material) -> Value {
    let mut v = serde_json::to_value(m).unwrap_or(Value::Null);
    v["default_laws"] = json!({
        "drop": law_json(&m.drop_law),
        "compression": law_json(&m.compression_law),
        "compression_geometry": "wall-granule-wall: the point law of each contact, total displacement = 2 × contact overlap",
    });
    v
}

/// Every preset with the target and air.
pub async fn list() -> Json<Value> {
    let lib = library();
    Json(json!({
        "materials": lib.materials.iter().map(material_json).collect::<Vec<_>>(),
        "target": lib.target,
        "air": lib.air,
    }))
}

/// One preset.
pub async fn get_one(Path(id): Path<String>) -> Result<Json<Value>, ApiError> {
    library().get(&id).map(|m| Json(material_json(m))).ok_or_else(|| {
        let known: Vec<_> = library().materials.iter().map(|m| m.id.as_str()).collect();
        ApiError::not_found(
            super::spelling::respelled(&id, known.iter().copied())
                .unwrap_or_else(|| format!("no material {id:?}; known: {}", known.join(", "))),
        )
    })
}
