//! The paper reproduced number by number: every row is a number of the paper, the request
//! to granulab's own HTTP API that computes it, the value read from the answer, and a
//! status judged against a tolerance stated in the row before it was computed.
//!
//! `cargo run --release --bin reproduce` writes `docs/REPRODUCTION.md` and
//! `docs/reproduction.json`; a test regenerates both and fails when the committed ones are
//! stale; `GET /api/v1/reproduction` serves the JSON.

mod figures;
mod render;
mod rows;

pub use figures::Figure;

pub use render::markdown;
pub use rows::{Class, Expect, RowSpec, rows};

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
    /// The tolerance stated before computing (the paper's printed precision or its ±).
    pub tolerance: f64,
    /// `prediction`, `calibration`, `identity` or `paper_check`.
    pub class: &'static str,
    /// `reproduced` (within the tolerance), `not_reproduced` (outside it: the note says by
    /// how much and why), `not_reproducible` (the note names the unpublished inputs) or
    /// `paper_inconsistent` (the note shows both sides).
    pub status: &'static str,
    /// Why, in a sentence that stands on its own.
    pub note: String,
    /// The figure of docs/figures/ that draws this row's curve, if any.
    pub figure: Option<&'static str>,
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

/// A row's status and note: by its tolerance, or as stated for it before computing.
fn judge(spec: &RowSpec, granulab: f64, rel: f64) -> (&'static str, String) {
    let (status, note) = match spec.expect {
        Expect::Tolerance if rel.abs() <= spec.tolerance => ("reproduced", spec.note.to_string()),
        Expect::Tolerance => (
            "not_reproduced",
            format!(
                "granulab {} {u} against the paper's {} {u}: {} % off, outside the stated ±{} %: {}",
                crate::math::readable(granulab),
                crate::math::readable(spec.paper),
                crate::math::readable(sig6(100.0 * rel)),
                crate::math::readable(sig6(100.0 * spec.tolerance)),
                spec.note,
                u = spec.unit,
            ),
        ),
        Expect::PaperInconsistent => ("paper_inconsistent", spec.note.to_string()),
        Expect::NotReproducible => ("not_reproducible", spec.note.to_string()),
    };
    match spec.printed_precision {
        Some(p) => (
            status,
            format!(
                "{note}. At the paper's printed precision (±{} %) it is {} % off, {} it",
                crate::math::readable(sig6(100.0 * p)),
                crate::math::readable(sig6(100.0 * rel)),
                if rel.abs() <= p { "within" } else { "outside" }
            ),
        ),
        None => (status, note),
    }
}

/// The statuses, in the report's order.
pub const STATUSES: [&str; 4] = ["reproduced", "not_reproduced", "not_reproducible", "paper_inconsistent"];
/// The classes, in the report's order.
pub const CLASSES: [&str; 4] = ["prediction", "calibration", "identity", "paper_check"];

/// The counts by class and status, and the headline: the predictions.
pub fn summary(rows: &[Row]) -> Value {
    let count = |c: &str, s: &str| rows.iter().filter(|r| r.class == c && r.status == s).count();
    let mut by_class = serde_json::Map::new();
    for c in CLASSES {
        let mut m = serde_json::Map::new();
        for s in STATUSES {
            m.insert(s.into(), json!(count(c, s)));
        }
        by_class.insert(c.into(), Value::Object(m));
    }
    json!({
        "rows": rows.len(),
        "predictions": by_class["prediction"],
        "by_class": by_class,
    })
}

/// Draw every figure of docs/figures/ through the API.
pub async fn figures() -> Vec<Figure> {
    figures::figures(&crate::api::app()).await
}

/// Compute one row through `app`.
async fn compute(app: &axum::Router, spec: RowSpec) -> Row {
    let answer = call(app, spec.method, &spec.route, &spec.body).await;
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
    let (status, note) = judge(&spec, granulab, rel);
    Row {
        id: spec.id,
        section: spec.section,
        source: spec.source,
        quantity: spec.quantity,
        unit: spec.unit,
        paper: spec.paper,
        granulab,
        relative_difference: sig6(rel),
        tolerance: spec.tolerance,
        class: spec.class.name(),
        status,
        note,
        figure: spec.figure,
        request: json!({"method": spec.method, "route": spec.route, "body": spec.body, "pointer": spec.pointer}),
    }
}

/// Compute every row through the API.
pub async fn build() -> Vec<Row> {
    let app = crate::api::app();
    let mut out = Vec::new();
    for spec in rows() {
        out.push(compute(&app, spec).await);
    }
    out
}

/// The router the page's "run" sends its rows' requests to, built once (building one
/// warms the presets and the OpenAPI document).
fn row_app() -> &'static axum::Router {
    static APP: std::sync::OnceLock<axum::Router> = std::sync::OnceLock::new();
    APP.get_or_init(crate::api::app)
}

/// Compute the row `id` through the API now (the page's "run"), if there is one.
pub async fn build_one(id: &str) -> Option<Row> {
    let spec = rows().into_iter().find(|r| r.id == id)?;
    Some(compute(row_app(), spec).await)
}

/// The JSON document of the report.
pub fn document(rows: &[Row]) -> Value {
    let count = |s: &str| rows.iter().filter(|r| r.status == s).count();
    let mut statuses = serde_json::Map::new();
    for s in STATUSES {
        statuses.insert(s.into(), json!(count(s)));
    }
    json!({
        "title": "Antonyuk et al., Granular Matter 12 (2010) 15–47, reproduced by granulab",
        "generated_by": "cargo run --release --bin reproduce",
        "summary": summary(rows),
        "statuses": statuses,
        "rows": rows,
    })
}
