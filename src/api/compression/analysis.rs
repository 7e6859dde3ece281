//! `POST /api/v1/compression/analysis`: the analysis of a measured curve (moved here
//! unchanged from the former `api/compression.rs`).

use super::super::AppState;
use super::super::error::ApiError;
use super::super::json::ApiJson;
use super::super::validate::Checker;
use crate::materials::library;
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;

/// A curve to analyse.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveSpec {
    /// Times, s (optional).
    pub time_s: Option<Vec<f64>>,
    /// Displacements (total of both contacts, or the punch's), m.
    pub displacement_m: Vec<f64>,
    /// Forces, N.
    pub force_n: Vec<f64>,
}

/// The request of an analysis.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisRequest {
    /// Granule diameter, m.
    pub diameter_m: f64,
    /// ν1 (needed for E1; the paper gives none: 0.25 is the presets' assumption).
    pub poisson_ratio: f64,
    /// `steel` (default) or `rigid` plates.
    pub plates: Option<String>,
    /// The curve as arrays.
    pub curve: Option<CurveSpec>,
    /// The curve as CSV `time_s,displacement_m,force_n` (a units row is skipped).
    pub csv: Option<String>,
}

/// Read a CSV curve: a header with displacement_m and force_n, an optional units row.
fn csv_curve(text: &str) -> Result<(Vec<f64>, Vec<f64>), String> {
    let mut r = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = r.headers().map_err(|e| format!("the CSV has no header: {e}"))?.clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            format!(
                "the CSV needs a column {name:?} (has: {})",
                headers.iter().collect::<Vec<_>>().join(", ")
            )
        })
    };
    let (is, iff) = (col("displacement_m")?, col("force_n")?);
    let (mut s, mut f) = (Vec::new(), Vec::new());
    for (n, rec) in r.records().enumerate() {
        let rec = rec.map_err(|e| format!("row {}: {e}", n + 2))?;
        match (rec.get(is).map(str::parse::<f64>), rec.get(iff).map(str::parse::<f64>)) {
            (Some(Ok(a)), Some(Ok(b))) => {
                s.push(a);
                f.push(b);
            }
            _ if n == 0 => {} // a units row
            _ => return Err(format!("row {}: displacement_m and force_n must be numbers", n + 2)),
        }
    }
    Ok((s, f))
}

/// `POST /api/v1/compression/analysis`.
pub async fn post_analysis(
    State(state): State<AppState>,
    _upload: super::super::uploads::Upload<super::super::uploads::Curve>,
    ApiJson(req): ApiJson<AnalysisRequest, { super::super::json::CURVE_BODY_LIMIT }>,
) -> Result<Response, ApiError> {
    let mut c = Checker::default();
    let d = c.range("/diameter_m", req.diameter_m, 1e-6, 0.1, true);
    let nu = c.range("/poisson_ratio", req.poisson_ratio, 0.0, 0.4999, false);
    let compliance = match req.plates.as_deref() {
        None | Some("steel") => library().target.elastic_body().compliance(),
        Some("rigid") => 0.0,
        Some(other) => {
            c.push("/plates", format!("{other:?} is not allowed: \"steel\" or \"rigid\""));
            0.0
        }
    };
    let (s, f) = match (&req.curve, &req.csv) {
        (Some(cv), None) => {
            if let Some(t) = &cv.time_s
                && t.len() != cv.force_n.len()
            {
                c.push("/curve/time_s", "must have as many samples as force_n");
            }
            (cv.displacement_m.clone(), cv.force_n.clone())
        }
        (None, Some(text)) => match csv_curve(text) {
            Ok(x) => x,
            Err(m) => {
                c.push("/csv", m);
                (Vec::new(), Vec::new())
            }
        },
        _ => {
            c.push("/curve", "give the curve once: as arrays (curve) or as CSV text (csv)");
            (Vec::new(), Vec::new())
        }
    };
    if s.len() > 2_000_000 {
        c.push("/curve", format!("{} samples; at most 2000000", s.len()));
    }
    c.finish().map_err(ApiError::invalid)?;
    let result = state
        .pool
        .run(move |_| crate::rigs::compression::analysis::analyse(&s, &f, d, nu, compliance))
        .await?
        .map_err(|e| ApiError::field(format!("/{}", e.field), e.message))?;
    Ok(axum::Json(result).into_response())
}
