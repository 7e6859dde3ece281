//! `POST /api/v1/compression/analysis`: the analysis of a measured force–displacement
//! curve, sent as JSON (arrays or CSV text) or as a raw `text/csv` body with the other
//! fields as query parameters. Thin: reads, checks the fields, calls
//! `rigs::compression::analysis`.

use super::AppState;
use super::body::{essence, identity_encoding, is_json, read_limited, unsupported};
use super::error::ApiError;
use super::json::{ApiQuery, CURVE_BODY_LIMIT, parse};
use super::uploads::{Curve, Upload};
use super::validate::Checker;
use crate::materials::library;
use crate::rigs::compression::analysis::csv_reading::read_csv;
use crate::rigs::compression::analysis::units::{DISPLACEMENT_UNITS, FORCE_UNITS, allowed, factor};
use crate::rigs::compression::analysis::{Setup, analyse};
use axum::body::Body;
use axum::extract::State;
use axum::http::HeaderMap;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

/// Largest number of samples of a curve.
pub const MAX_SAMPLES: usize = 2_000_000;

/// A curve to analyse: `displacement_m`/`force_n` in m and N, or `displacement`/`force`
/// in the request's `units`.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveSpec {
    /// Times, s (optional, checked for length only).
    pub time_s: Option<Vec<f64>>,
    /// Displacements (total of both contacts, or the punch's), m.
    pub displacement_m: Option<Vec<f64>>,
    /// Forces, N.
    pub force_n: Option<Vec<f64>>,
    /// Displacements in `units.displacement`.
    pub displacement: Option<Vec<f64>>,
    /// Forces in `units.force`.
    pub force: Option<Vec<f64>>,
}

/// The units of a curve.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UnitsSpec {
    /// m, mm, µm, um, nm.
    pub displacement: Option<String>,
    /// N, kN, mN, µN, uN.
    pub force: Option<String>,
}

/// A curve given once: as arrays (`curve`) or as CSV text (`csv`), with `units`.
#[derive(Clone, Debug, Default)]
pub struct CurveSource<'a> {
    /// Arrays.
    pub curve: Option<&'a CurveSpec>,
    /// CSV text.
    pub csv: Option<&'a str>,
    /// Units.
    pub units: Option<&'a UnitsSpec>,
    /// Pointer prefix of `curve` and `csv` (`""` or `/…`).
    pub at: &'a str,
    /// Pointer of the units' fields (`/units/displacement` or the query's).
    pub unit_fields: (&'a str, &'a str),
}

/// A curve read, in m and N, with what the reading found.
#[derive(Clone, Debug, Default)]
pub struct ReadCurve {
    /// m.
    pub s: Vec<f64>,
    /// N.
    pub f: Vec<f64>,
    /// What the reading found (CSV metadata lines, separator, units).
    pub input: Value,
}

fn unit(c: &mut Checker, table: &[(&str, f64)], given: Option<&str>, at: &str, what: &str) -> Option<f64> {
    let g = given?;
    let f = factor(table, g);
    if f.is_none() {
        c.push(
            at,
            format!("{g:?} is not a {what} unit the analysis knows: {}", allowed(table)),
        );
    }
    f
}

fn arrays(cv: &CurveSpec, src: &CurveSource, c: &mut Checker) -> ReadCurve {
    let units = src.units.cloned().unwrap_or_default();
    let p = |k: &str| format!("{}/curve/{k}", src.at);
    let sf = unit(
        c,
        &DISPLACEMENT_UNITS,
        units.displacement.as_deref(),
        src.unit_fields.0,
        "displacement",
    );
    let ff = unit(c, &FORCE_UNITS, units.force.as_deref(), src.unit_fields.1, "force");
    let pick = |c: &mut Checker,
                si: &Option<Vec<f64>>,
                other: &Option<Vec<f64>>,
                si_name: &str,
                name: &str,
                fac: Option<f64>,
                unit_at: &str|
     -> Vec<f64> {
        match (si, other) {
            (Some(v), None) => {
                if fac.is_some() {
                    c.push(
                        unit_at,
                        format!("{si_name} is in SI already; give the samples as {name} to use this unit"),
                    );
                }
                v.clone()
            }
            (None, Some(v)) => match fac {
                Some(k) => v.iter().map(|x| x * k).collect(),
                None => {
                    c.push(
                        unit_at,
                        format!("{name} needs its unit: {}", unit_at.trim_start_matches('/')),
                    );
                    Vec::new()
                }
            },
            _ => {
                c.push(
                    &p(si_name),
                    format!("give the samples once: as {si_name} or as {name} with units"),
                );
                Vec::new()
            }
        }
    };
    let s = pick(
        c,
        &cv.displacement_m,
        &cv.displacement,
        "displacement_m",
        "displacement",
        sf,
        src.unit_fields.0,
    );
    let f = pick(c, &cv.force_n, &cv.force, "force_n", "force", ff, src.unit_fields.1);
    if let Some(t) = &cv.time_s
        && t.len() != f.len()
    {
        c.push(&p("time_s"), "must have as many samples as the forces");
    }
    let input = json!({"format": "arrays", "units": {"displacement": units.displacement.as_deref().unwrap_or("m"), "force": units.force.as_deref().unwrap_or("N")}});
    ReadCurve { s, f, input }
}

/// Read the curve of `src`, every problem pushed at its pointer.
pub fn read_curve(src: &CurveSource, c: &mut Checker) -> ReadCurve {
    let out = match (src.curve, src.csv) {
        (Some(cv), None) => arrays(cv, src, c),
        (None, Some(text)) => {
            let u = src.units.cloned().unwrap_or_default();
            match read_csv(text, (u.displacement.as_deref(), u.force.as_deref())) {
                Ok(r) => ReadCurve {
                    input: json!({"format": "csv", "separator": r.separator.to_string(), "decimal_comma": r.decimal_comma,
                        "units": {"displacement": r.units.0, "force": r.units.1}, "metadata": r.metadata}),
                    s: r.displacement,
                    f: r.force,
                },
                Err(m) => {
                    c.push(&format!("{}/csv", src.at), m);
                    ReadCurve::default()
                }
            }
        }
        _ => {
            c.push(
                &format!("{}/curve", src.at),
                "give the curve once: as arrays (curve) or as CSV text (csv)",
            );
            ReadCurve::default()
        }
    };
    if out.s.len() > MAX_SAMPLES {
        c.push(
            &format!("{}/curve", src.at),
            format!("{} samples; at most {MAX_SAMPLES}", out.s.len()),
        );
    }
    out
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
    /// The machine frame's compliance, m/N (default 0).
    pub frame_compliance_m_per_n: Option<f64>,
    /// Units of `curve.displacement`/`curve.force` or of CSV columns that state none.
    pub units: Option<UnitsSpec>,
    /// The curve as arrays.
    pub curve: Option<CurveSpec>,
    /// The curve as CSV text.
    pub csv: Option<String>,
}

/// The query of a raw `text/csv` body.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisQuery {
    diameter_m: Option<String>,
    poisson_ratio: Option<String>,
    plates: Option<String>,
    frame_compliance_m_per_n: Option<String>,
    displacement_unit: Option<String>,
    force_unit: Option<String>,
}

/// The granule and machine of a request.
pub fn setup(c: &mut Checker, d: f64, nu: f64, plates: Option<&str>, frame: Option<f64>) -> Setup {
    let diameter = c.range("/diameter_m", d, 1e-6, 0.1, true);
    let poisson_ratio = c.range("/poisson_ratio", nu, 0.0, 0.4999, false);
    let plate_compliance = match plates {
        None | Some("steel") => library().target.elastic_body().compliance(),
        Some("rigid") => 0.0,
        Some(other) => {
            c.push("/plates", format!("{other:?} is not allowed: \"steel\" or \"rigid\""));
            0.0
        }
    };
    let frame_compliance = c.range("/frame_compliance_m_per_n", frame.unwrap_or(0.0), 0.0, 1e-3, false);
    Setup {
        diameter,
        poisson_ratio,
        plate_compliance,
        frame_compliance,
    }
}

fn number(c: &mut Checker, at: &str, v: Option<&str>) -> f64 {
    match v.map(str::parse::<f64>) {
        Some(Ok(x)) if x.is_finite() => x,
        Some(_) => {
            c.push(at, format!("{:?} is not a number", v.unwrap_or("")));
            f64::NAN
        }
        None => {
            c.push(at, "is required (as a query parameter with a text/csv body)");
            f64::NAN
        }
    }
}

/// A raw CSV body and its query as an analysis request.
fn from_query(q: &AnalysisQuery, text: String, c: &mut Checker) -> AnalysisRequest {
    let frame = q
        .frame_compliance_m_per_n
        .as_deref()
        .map(|v| number(c, "/frame_compliance_m_per_n", Some(v)));
    AnalysisRequest {
        diameter_m: number(c, "/diameter_m", q.diameter_m.as_deref()),
        poisson_ratio: number(c, "/poisson_ratio", q.poisson_ratio.as_deref()),
        plates: q.plates.clone(),
        frame_compliance_m_per_n: frame,
        units: Some(UnitsSpec {
            displacement: q.displacement_unit.clone(),
            force: q.force_unit.clone(),
        }),
        curve: None,
        csv: Some(text),
    }
}

/// `POST /api/v1/compression/analysis`.
pub async fn post_analysis(
    State(state): State<AppState>,
    _upload: Upload<Curve>,
    ApiQuery(query): ApiQuery<AnalysisQuery>,
    headers: HeaderMap,
    body: Body,
) -> Result<Response, ApiError> {
    identity_encoding(&headers)?;
    let kind = essence(&headers);
    let raw_csv = kind == "text/csv";
    if !raw_csv && !is_json(&kind) {
        return Err(unsupported(&headers, "application/json or text/csv"));
    }
    let bytes = read_limited(&headers, body, CURVE_BODY_LIMIT).await?;
    let mut c = Checker::default();
    let (req, fields) = if raw_csv {
        let text =
            String::from_utf8(bytes.to_vec()).map_err(|_| ApiError::field("", "the CSV body is not UTF-8 text"))?;
        (from_query(&query, text, &mut c), ("/displacement_unit", "/force_unit"))
    } else {
        if let Some(k) = first_query_field(&query) {
            c.push(
                &format!("/{k}"),
                "query parameters are read only with a text/csv body; put the field in the JSON body",
            );
        }
        (
            parse::<AnalysisRequest>(&bytes)?,
            ("/units/displacement", "/units/force"),
        )
    };
    let setup = setup(
        &mut c,
        req.diameter_m,
        req.poisson_ratio,
        req.plates.as_deref(),
        req.frame_compliance_m_per_n,
    );
    let src = CurveSource {
        curve: req.curve.as_ref(),
        csv: req.csv.as_deref(),
        units: req.units.as_ref(),
        at: "",
        unit_fields: fields,
    };
    let curve = read_curve(&src, &mut c);
    c.finish().map_err(ApiError::invalid)?;
    let ReadCurve { s, f, input } = curve;
    let result = state
        .pool
        .run(move |_| analyse(&s, &f, &setup))
        .await?
        .map_err(|e| ApiError::field(format!("/{}", e.field), e.message))?;
    let mut body = serde_json::to_value(result).unwrap_or(Value::Null);
    body["input"] = input;
    Ok(axum::Json(body).into_response())
}

fn first_query_field(q: &AnalysisQuery) -> Option<&'static str> {
    [
        ("diameter_m", q.diameter_m.is_some()),
        ("poisson_ratio", q.poisson_ratio.is_some()),
        ("plates", q.plates.is_some()),
        ("frame_compliance_m_per_n", q.frame_compliance_m_per_n.is_some()),
        ("displacement_unit", q.displacement_unit.is_some()),
        ("force_unit", q.force_unit.is_some()),
    ]
    .into_iter()
    .find(|(_, given)| *given)
    .map(|(k, _)| k)
}
