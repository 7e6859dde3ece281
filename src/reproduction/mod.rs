//! The paper reproduced number by number: every row is a number of the paper, the request
//! to granulab's own HTTP API that computes it, the value read from the answer, and a
//! status judged against a tolerance stated in the row before it was computed.
//!
//! `cargo run --release --bin reproduce` writes `docs/REPRODUCTION.md` and
//! `docs/reproduction.json`; a test regenerates both and fails when the committed ones are
//! stale; `GET /api/v1/reproduction` serves the JSON.

mod render;
mod rows;

pub use render::markdown;
pub use rows::{Expect, RowSpec, rows};

use axum::body::Body;
use axum::http::{Request, header};
use http_body_util::BodyExt;
use serde::Serialize;
use serde_json::{Value, json};
use tower::ServiceExt;

/// A row as computed.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// Stable id.
    pub id: String,
    /// Section of the report.
    pub section: &'static str,
    /// Where in the paper.
    pub source: &'static str,
    /// What.
    pub quantity: String,
    /// Unit of `paper` and `granulab`.
    pub unit: &'static str,
    /// As printed.
    pub paper: f64,
    /// As computed (6 significant digits).
    pub granulab: f64,
    /// (granulab − paper)/|paper|.
    pub relative_difference: f64,
    /// The tolerance stated before computing.
    pub tolerance: f64,
    /// `reproduced`, `paper_inconsistent`, `not_reproducible`, `assumption`, or
    /// `not_reproduced` (a row expected to reproduce that fell outside its tolerance).
    pub status: &'static str,
    /// Why, where the status is not plain.
    pub note: String,
    /// The request that computes it: method, route, body, and the JSON pointer read.
    pub request: Value,
}

/// Round to 6 significant digits (the report's numbers must be the same bytes on every
/// run; the last digits of an integration are not part of the claim).
pub fn sig6(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let e = x.abs().log10().floor() as i32;
    let scale = 10f64.powi(5 - e);
    (x * scale).round() / scale
}

async fn call(app: &axum::Router, method: &str, route: &str, body: &Value) -> Value {
    let req = if method == "GET" {
        Request::get(route).body(Body::empty())
    } else {
        Request::post(route)
            .header(header::CONTENT_TYPE, "application/json")
            .body(Body::from(body.to_string()))
    };
    let Ok(req) = req else { return Value::Null };
    let Ok(resp) = app.clone().oneshot(req).await;
    let bytes = resp
        .into_body()
        .collect()
        .await
        .map(|b| b.to_bytes())
        .unwrap_or_default();
    serde_json::from_slice(&bytes).unwrap_or(Value::Null)
}

/// Compute every row through the API.
pub async fn build() -> Vec<Row> {
    let app = crate::api::app();
    let mut out = Vec::new();
    for spec in rows() {
        let answer = call(&app, spec.method, &spec.route, &spec.body).await;
        let value = answer
            .pointer(&spec.pointer)
            .and_then(Value::as_f64)
            .map(|v| (spec.transform)(v, &answer));
        let granulab = sig6(value.unwrap_or(f64::NAN));
        let rel = if spec.paper != 0.0 {
            (granulab - spec.paper) / spec.paper.abs()
        } else {
            granulab - spec.paper
        };
        let within = rel.abs() <= spec.tolerance;
        let (status, note) = match spec.expect {
            Expect::Reproduced if within => ("reproduced", spec.note.to_string()),
            Expect::Reproduced => (
                "not_reproduced",
                format!(
                    "outside the stated tolerance ({}). {}",
                    crate::math::readable(spec.tolerance),
                    spec.note
                ),
            ),
            Expect::PaperInconsistent => ("paper_inconsistent", spec.note.to_string()),
            Expect::NotReproducible => ("not_reproducible", spec.note.to_string()),
            Expect::Assumption => ("assumption", spec.note.to_string()),
        };
        out.push(Row {
            id: spec.id,
            section: spec.section,
            source: spec.source,
            quantity: spec.quantity,
            unit: spec.unit,
            paper: spec.paper,
            granulab,
            relative_difference: sig6(rel),
            tolerance: spec.tolerance,
            status,
            note,
            request: json!({"method": spec.method, "route": spec.route, "body": spec.body, "pointer": spec.pointer}),
        });
    }
    out
}

/// The JSON document of the report.
pub fn document(rows: &[Row]) -> Value {
    let count = |s: &str| rows.iter().filter(|r| r.status == s).count();
    json!({
        "title": "Antonyuk et al., Granular Matter 12 (2010) 15–47, reproduced by granulab",
        "generated_by": "cargo run --release --bin reproduce",
        "statuses": {
            "reproduced": count("reproduced"),
            "paper_inconsistent": count("paper_inconsistent"),
            "not_reproducible": count("not_reproducible"),
            "assumption": count("assumption"),
            "not_reproduced": count("not_reproduced"),
        },
        "rows": rows,
    })
}
