//! `POST /api/v1/compression/fit`: a law fitted to a user's cyclic test given as per-cycle
//! rows or as its curve (arrays or CSV, read and separated into cycles by the analysis;
//! the core's `rigs::compression::fit`).

use super::AppState;
use super::error::ApiError;
use super::json::ApiJson;
use super::spelling::respelled;
use super::validate::Checker;
use crate::contact::AnyLaw;
use crate::contact::geometry::sphere_mass;
use crate::contact::power_law_plastic::PowerUnloading;
use crate::materials::library;
use crate::rigs::compression::fit::{Family, Problem, Row, Scales, fit};
use axum::extract::State;
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use serde_json::{Value, json};

/// One row: an amplitude, its cycles, the first cycle's measurements.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RowSpec {
    /// N.
    pub amplitude_n: f64,
    /// Cycles at the amplitude (default 1).
    pub repeats: Option<u32>,
    /// J.
    pub loading_work_j: Option<f64>,
    /// J.
    pub elastic_work_j: Option<f64>,
    /// Eq. 61.
    pub equivalent_restitution: Option<f64>,
    /// m.
    pub plastic_displacement_m: Option<f64>,
}

/// The request.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitRequest {
    /// Granule diameter, m.
    pub diameter_m: f64,
    /// Density, kg/m³ (for W/m only; default 1000).
    pub density_kg_m3: Option<f64>,
    /// `power_law_plastic` (power unloading) or `power_law_plastic_hertzian`.
    pub family: String,
    /// α of the repeats' hardening (Eq. 57); absent: the repeats do not harden.
    pub saturation_alpha: Option<f64>,
    /// Relative uncertainty of the works and displacements (default 0.05).
    pub relative_uncertainty: Option<f64>,
    /// Uncertainty of e_eq (default 0.01).
    pub restitution_uncertainty: Option<f64>,
    /// The rows, in the order run.
    #[serde(default)]
    pub rows: Vec<RowSpec>,
    /// The test as a curve (arrays), instead of rows.
    pub curve: Option<super::compression_analysis::CurveSpec>,
    /// The test as CSV text, instead of rows.
    pub csv: Option<String>,
    /// Units of the curve (as the analysis takes them).
    pub units: Option<super::compression_analysis::UnitsSpec>,
    /// `steel` (default) or `rigid` plates of the curve.
    pub plates: Option<String>,
    /// The frame's compliance of the curve, m/N (default 0).
    pub frame_compliance_m_per_n: Option<f64>,
}

/// Largest number of rows, and of cycles in all.
const MAX_ROWS: usize = 50;
const MAX_CYCLES: u32 = 200;
/// Rig runs of one fit.
const MAX_EVALUATIONS: usize = 800;

fn rows(req: &FitRequest, c: &mut Checker) -> Vec<Row> {
    if req.rows.is_empty() || req.rows.len() > MAX_ROWS {
        c.push("/rows", format!("{} rows; give 1 to {MAX_ROWS}", req.rows.len()));
    }
    let total: u32 = req.rows.iter().map(|r| r.repeats.unwrap_or(1)).sum();
    if total > MAX_CYCLES {
        c.push("/rows", format!("{total} cycles in all; at most {MAX_CYCLES}"));
    }
    let mut measured = 0;
    let out = req
        .rows
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let at = |k: &str| format!("/rows/{i}/{k}");
            let amplitude = c.range(&at("amplitude_n"), r.amplitude_n, 0.0, 1e4, true);
            let repeats = r.repeats.unwrap_or(1);
            if !(1..=50).contains(&repeats) {
                c.push(&at("repeats"), format!("{repeats} is out of range: allowed [1, 50]"));
            }
            let pos = |c: &mut Checker, k: &str, v: Option<f64>| v.map(|x| c.range(&at(k), x, 0.0, 1e3, true));
            let row = Row {
                amplitude,
                repeats,
                loading_work: pos(c, "loading_work_j", r.loading_work_j),
                elastic_work: pos(c, "elastic_work_j", r.elastic_work_j),
                restitution: r
                    .equivalent_restitution
                    .map(|e| c.range(&at("equivalent_restitution"), e, 0.0, 1.0, false)),
                plastic_displacement: pos(c, "plastic_displacement_m", r.plastic_displacement_m),
            };
            measured += [
                row.loading_work,
                row.elastic_work,
                row.restitution,
                row.plastic_displacement,
            ]
            .iter()
            .filter(|x| x.is_some())
            .count();
            row
        })
        .collect();
    if measured < 4 && !req.rows.is_empty() {
        c.push(
            "/rows",
            format!("{measured} measured values; the fit needs at least 4 (it has up to 4 parameters)"),
        );
    }
    out
}

/// The fitted law as a `law` object for /impact, /drop, /compression and /dem-export:
/// E* (granule against the rig's steel plate) as E1 with ν1 = 0.25.
fn law_request(law: &AnyLaw) -> Value {
    let AnyLaw::PowerLawPlastic(l) = law else {
        return Value::Null;
    };
    let base = json!({"type": "power_law_plastic", "flow_pressure_pa": l.flow_pressure, "flow_exponent": l.exponent});
    let mut m = base.as_object().cloned().unwrap_or_default();
    match l.unloading {
        PowerUnloading::Power { plasticity_ratio } => {
            m.insert("unloading".into(), json!("power"));
            m.insert("plasticity_ratio".into(), json!(plasticity_ratio));
        }
        PowerUnloading::Hertzian {
            e_star,
            modulus_exponent,
        } => {
            let plate = library().target.elastic_body().compliance();
            let c1 = 2.0 / e_star - plate;
            m.insert("unloading".into(), json!("hertzian"));
            m.insert("youngs_modulus_pa".into(), json!((1.0 - 0.0625) / c1));
            m.insert("poisson_ratio".into(), json!(0.25));
            m.insert("modulus_exponent".into(), json!(modulus_exponent));
        }
    }
    Value::Object(m)
}

/// The longest a fit runs before it is refused as asking too much (8 s).
pub const FIT_WALL_TIME: std::time::Duration = std::time::Duration::from_secs(8);

/// `POST /api/v1/compression/fit`.
pub async fn post(
    State(state): State<AppState>,
    _upload: super::uploads::Upload<super::uploads::Curve>,
    ApiJson(req): ApiJson<FitRequest, { super::json::CURVE_BODY_LIMIT }>,
) -> Result<Response, ApiError> {
    let mut c = Checker::default();
    let d = c.range("/diameter_m", req.diameter_m, 1e-6, 0.1, true);
    let rho = c.range(
        "/density_kg_m3",
        req.density_kg_m3.unwrap_or(1000.0),
        1.0,
        30_000.0,
        true,
    );
    let family = match req.family.as_str() {
        "power_law_plastic" => Family::PowerLawPlastic,
        "power_law_plastic_hertzian" => Family::PowerLawPlasticHertzian,
        other => {
            c.push(
                "/family",
                respelled(other, ["power_law_plastic", "power_law_plastic_hertzian"]).unwrap_or_else(|| {
                    format!(
                        "{other:?} is not a law family the fit knows: power_law_plastic, power_law_plastic_hertzian"
                    )
                }),
            );
            Family::PowerLawPlastic
        }
    };
    let alpha = req
        .saturation_alpha
        .map(|a| c.range("/saturation_alpha", a, 0.1, 10.0, false));
    let relative = c.range(
        "/relative_uncertainty",
        req.relative_uncertainty.unwrap_or(0.05),
        1e-4,
        1.0,
        false,
    );
    let restitution = c.range(
        "/restitution_uncertainty",
        req.restitution_uncertainty.unwrap_or(0.01),
        1e-4,
        1.0,
        false,
    );
    let from_curve = req.curve.is_some() || req.csv.is_some();
    if from_curve && !req.rows.is_empty() {
        c.push("/rows", "give the test once: as rows, or as a curve (curve or csv)");
    }
    let (rows, found) = if from_curve {
        curve_rows(&state, &req, d, &mut c).await?
    } else {
        (rows(&req, &mut c), Value::Null)
    };
    c.finish().map_err(ApiError::invalid)?;
    let problem = Problem {
        rows,
        diameter: d,
        mass: sphere_mass(d, rho),
        family,
        alpha,
        scales: Scales { relative, restitution },
        max_evaluations: MAX_EVALUATIONS,
        deadline: None,
    };
    let mut p = problem.clone();
    let (result, out_of_time) = state
        .pool
        .run(move |deadline| {
            // the fit stops early enough that its refusal arrives within the clients'
            // usual 10 s timeout
            let deadline = deadline.min(std::time::Instant::now() + FIT_WALL_TIME);
            p.deadline = Some(deadline);
            (fit(&p), std::time::Instant::now() >= deadline)
        })
        .await?;
    if out_of_time {
        return Err(ApiError::field(
            "/rows",
            format!(
                "the fit's rig runs (up to {MAX_EVALUATIONS}) need more than the fit's wall-time budget ({} s) for these rows: give fewer rows or repeats, or smaller amplitudes",
                FIT_WALL_TIME.as_secs()
            ),
        ));
    }
    let result = result.ok_or_else(|| {
        ApiError::field(
            "/rows",
            "the rig could not run the rows' program with any law of the family (an amplitude beyond the granule?)",
        )
    })?;
    refuse_outside_the_law_table(&result)?;
    if !result.chi_square.is_finite() {
        return Err(ApiError::field(
            "/rows",
            "the fit's residuals are not finite: a measured work, displacement or restitution is too small for its log ratio (give values the rig can reach)",
        ));
    }
    let residuals: Vec<Value> = problem
        .rows
        .iter()
        .zip(&result.rows)
        .enumerate()
        .map(|(i, (row, m))| {
            let rel = |meas: Option<f64>, model: f64| meas.map(|x| model / x - 1.0);
            json!({"row": i, "amplitude_n": row.amplitude,
                "model": {"loading_work_j": m.loading_work, "elastic_work_j": m.elastic_work, "equivalent_restitution": m.restitution, "plastic_displacement_m": m.plastic_displacement},
                "relative_residual": {"loading_work_j": rel(row.loading_work, m.loading_work), "elastic_work_j": rel(row.elastic_work, m.elastic_work), "plastic_displacement_m": rel(row.plastic_displacement, m.plastic_displacement)},
                "restitution_residual": row.restitution.map(|e| m.restitution - e)})
        })
        .collect();
    let dof = result.observations.saturating_sub(result.parameters.len());
    Ok(axum::Json(json!({
        "rows_from_curve": found,
        "law": law_request(&result.law),
        "parameters": result.parameters.iter().map(|p| json!({"name": p.name, "value": p.value, "std": p.std})).collect::<Vec<_>>(),
        "residuals": residuals,
        "quality": {"chi_square": result.chi_square, "observations": result.observations, "degrees_of_freedom": dof,
            "reduced_chi_square": if dof > 0 { Some(result.chi_square / dof as f64) } else { None },
            "evaluations": result.evaluations, "max_evaluations": MAX_EVALUATIONS, "converged": result.converged},
        "method": "Nelder–Mead over the rig's own quasi-static cycles (200 Hz, 0.02 mm/s, stiff frame), residuals as log ratios over relative_uncertainty and e_eq differences over restitution_uncertainty; std from s²(JᵀJ)⁻¹",
        "warnings": if result.converged { Vec::<String>::new() } else { vec![format!("the fit stopped at its budget of {MAX_EVALUATIONS} rig runs before the simplex converged")] },
    }))
    .into_response())
}

/// The rows of a test given as a curve: read as the analysis reads it, its cycles found
/// by the analysis and grouped into rows (`rigs::compression::fit::rows_from_cycles`).
async fn curve_rows(
    state: &AppState,
    req: &FitRequest,
    d: f64,
    c: &mut Checker,
) -> Result<(Vec<Row>, Value), ApiError> {
    use super::compression_analysis::{CurveSource, read_curve, setup};
    if !c.errors.is_empty() {
        return Ok((Vec::new(), Value::Null));
    }
    let setup = setup(c, d, 0.25, req.plates.as_deref(), req.frame_compliance_m_per_n);
    let src = CurveSource {
        curve: req.curve.as_ref(),
        csv: req.csv.as_deref(),
        units: req.units.as_ref(),
        at: "",
        unit_fields: ("/units/displacement", "/units/force"),
    };
    let curve = read_curve(&src, c);
    if !c.errors.is_empty() {
        return Ok((Vec::new(), Value::Null));
    }
    let analysis = state
        .pool
        .run(move |_| crate::rigs::compression::analysis::analyse(&curve.s, &curve.f, &setup))
        .await?
        .map_err(|e| ApiError::field(format!("/{}", e.field), e.message))?;
    let rows = crate::rigs::compression::fit::rows_from_cycles(&analysis.cycles);
    let measured = rows.iter().filter(|r| r.plastic_displacement.is_some()).count() + 2 * rows.len();
    if rows.is_empty() || rows.len() > MAX_ROWS || measured < 4 {
        let at = if req.curve.is_some() { "/curve" } else { "/csv" };
        c.push(at, format!("the curve holds {} cycles in {} rows of amplitude; the fit needs 1 to {MAX_ROWS} rows and at least 4 measured values (two cycles of different amplitude, or one with a plastic displacement)", analysis.cycles.len(), rows.len()));
    }
    let found = json!({"rows": rows.iter().map(|r| json!({"amplitude_n": r.amplitude, "repeats": r.repeats, "loading_work_j": r.loading_work, "elastic_work_j": r.elastic_work, "plastic_displacement_m": r.plastic_displacement})).collect::<Vec<_>>(),
        "cycles": analysis.cycles.len(), "warnings": analysis.warnings});
    Ok((rows, found))
}

/// 422 when a fitted parameter left its law's range in the law table (the rows are then
/// no granule of the family: its law could not be sent to another route).
fn refuse_outside_the_law_table(fit: &crate::rigs::compression::fit::Fit) -> Result<(), ApiError> {
    use crate::contact::law_table::{ParamKind, law};
    let Some(entry) = law("power_law_plastic") else {
        return Ok(());
    };
    for p in &fit.parameters {
        let Some(spec) = entry.params.iter().find(|s| s.name == p.name) else {
            continue;
        };
        if let ParamKind::Number {
            min,
            max,
            min_open,
            max_open,
        } = spec.kind
        {
            let inside = p.value.is_finite()
                && (if min_open { p.value > min } else { p.value >= min })
                && (if max_open { p.value < max } else { p.value <= max });
            if !inside {
                return Err(ApiError::field(
                    "/rows",
                    format!(
                        "the best fit puts {} at {}, outside the law's range [{}, {}]: these rows are not a granule of this family",
                        p.name,
                        crate::math::readable(p.value),
                        crate::math::readable(min),
                        crate::math::readable(max)
                    ),
                ));
            }
        }
    }
    Ok(())
}
