//! `POST /api/v1/drop` and its series, sweep and frames: the free-fall rig.

use super::AppState;
use super::drop_request::{DropEcho, DropJob, DropRequest, prepare};
use super::error::ApiError;
use super::json::{ApiJson, ApiQuery};
use super::negotiate::{Format, negotiate};
use crate::charts::{Series, line_chart_svg};
use crate::impact::ImpactResult;
use crate::impact::effects::thin_plate_warning;
use crate::math::{Real, readable};
use crate::rigs::drop::effects::Effect;
use crate::rigs::drop::measure::{FilmMeasurement, TrackedFrame};
use crate::rigs::drop::{DropError, DropResult, run};
use axum::extract::State;
use axum::http::{HeaderMap, HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// Map the rig's refusal to a problem.
pub fn drop_error(e: DropError) -> ApiError {
    match e {
        DropError::Impact(i) => super::impact_request::engine_error(i),
        DropError::Scene(l) => ApiError::field(super::impact_request::law_pointer(l.parameter), l.to_string()),
        // only a flight through a fluid is integrated (in vacuum it is a parabola)
        DropError::Flight(why) => ApiError::field(
            "/air",
            format!("the flight through this fluid was not computed: {why}; choose a less viscous or lighter fluid"),
        ),
    }
}

/// A velocity in the lab.
#[derive(Serialize)]
pub struct Velocity {
    /// Horizontal component, m/s.
    pub x_m_per_s: Real,
    /// Vertical component (up), m/s.
    pub z_m_per_s: Real,
}

impl From<[Real; 2]> for Velocity {
    fn from(v: [Real; 2]) -> Self {
        Velocity {
            x_m_per_s: v[0],
            z_m_per_s: v[1],
        }
    }
}

/// Restitution three ways.
#[derive(Serialize)]
pub struct Restitution {
    /// The true e_n (velocities at contact, normal to the plate).
    #[serde(rename = "true")]
    pub true_value: Real,
    /// The true e_t (oblique impacts).
    pub tangential_true: Option<Real>,
    /// As the camera measured it.
    pub camera: Option<Real>,
    /// The camera's standard error.
    pub camera_uncertainty: Option<Real>,
    /// e_t as the camera measured it.
    pub camera_tangential: Option<Real>,
    /// √(h_R/h) (a height drop rebounding upwards).
    pub from_heights: Option<Real>,
}

/// The film's measurement.
#[derive(Serialize)]
pub struct CameraResult {
    /// Frames in which the granule was tracked.
    pub frames_tracked: usize,
    /// Frames in which it was seen but not found (partly outside the frame).
    pub frames_lost: usize,
    /// Time of the first frame, s.
    pub first_frame_s: Real,
    /// The measurement, if the film allowed one.
    pub measurement: Option<Measurement>,
    /// Why not, otherwise.
    pub error: Option<String>,
}

/// What the film measured.
#[derive(Serialize)]
pub struct Measurement {
    /// e_n.
    pub restitution: Real,
    /// Its standard error.
    pub restitution_uncertainty: Real,
    /// e_t.
    pub tangential_restitution: Option<Real>,
    /// Its standard error.
    pub tangential_restitution_uncertainty: Option<Real>,
    /// Velocity before the impact, where the fit meets the plate.
    pub impact_velocity: Velocity,
    /// Velocity after it.
    pub rebound_velocity: Velocity,
    /// Rebound angle from the plate normal, degrees.
    pub rebound_angle_deg: Real,
    /// Its standard error, degrees.
    pub rebound_angle_uncertainty_deg: Real,
    /// Angular velocity from the marker, rad/s.
    pub angular_velocity_rad_per_s: Option<Real>,
    /// Its standard error, rad/s.
    pub angular_velocity_uncertainty_rad_per_s: Option<Real>,
    /// Times at which the fits were evaluated, s.
    pub evaluated_at_s: [Real; 2],
    /// Frames fitted before and after.
    pub frames_fitted: [usize; 2],
    /// RMS residual of the fits, m.
    pub rms_residual_m: Real,
}

impl From<&FilmMeasurement> for Measurement {
    fn from(m: &FilmMeasurement) -> Self {
        Measurement {
            restitution: m.restitution,
            restitution_uncertainty: m.restitution_uncertainty,
            tangential_restitution: m.tangential_restitution,
            tangential_restitution_uncertainty: m.tangential_restitution_uncertainty,
            impact_velocity: m.impact_velocity.into(),
            rebound_velocity: m.rebound_velocity.into(),
            rebound_angle_deg: m.rebound_angle_deg,
            rebound_angle_uncertainty_deg: m.rebound_angle_uncertainty_deg,
            angular_velocity_rad_per_s: m.angular_velocity_rad_per_s.map(|w| w.0),
            angular_velocity_uncertainty_rad_per_s: m.angular_velocity_rad_per_s.map(|w| w.1),
            evaluated_at_s: [m.evaluated_at_s.0, m.evaluated_at_s.1],
            frames_fitted: [m.frames_fitted.0, m.frames_fitted.1],
            rms_residual_m: m.rms_residual_m,
        }
    }
}

/// The sampled trajectory.
#[derive(Serialize, Default)]
pub struct Trajectory {
    /// Time, s.
    pub time_s: Vec<Real>,
    /// Horizontal position of the centre, m.
    pub x_m: Vec<Real>,
    /// Height of the centre, m.
    pub z_m: Vec<Real>,
    /// Horizontal velocity, m/s.
    pub vx_m_per_s: Vec<Real>,
    /// Vertical velocity, m/s.
    pub vz_m_per_s: Vec<Real>,
}

/// The plate's wave criteria.
#[derive(Serialize)]
pub struct TargetReport {
    /// Longitudinal wave speed (Eq. 52), m/s.
    pub longitudinal_wave_speed_m_per_s: Real,
    /// Transversal wave speed (Eq. 52), m/s.
    pub transversal_wave_speed_m_per_s: Real,
    /// Eq. 51's minimum thickness for this contact, m.
    pub minimum_thickness_m: Real,
    /// The minimum width, m.
    pub minimum_width_m: Real,
    /// Whether the plate is thick enough.
    pub thick_enough: bool,
    /// Whether it is wide enough.
    pub wide_enough: bool,
}

/// The response of one drop.
#[derive(Serialize)]
pub struct DropResponse<'a> {
    /// Impact speed, m/s.
    pub impact_velocity_m_per_s: Real,
    /// Impact velocity.
    pub impact_velocity: Velocity,
    /// Rebound speed, m/s.
    pub rebound_velocity_m_per_s: Real,
    /// Rebound velocity.
    pub rebound_velocity: Velocity,
    /// Restitution three ways.
    pub restitution: Restitution,
    /// Apex of the rebound above the contact point, m.
    pub rebound_height_m: Option<Real>,
    /// True rebound angle from the plate normal, degrees.
    pub rebound_angle_deg: Real,
    /// True angular velocity after the impact, rad/s (positive rolling down-slope).
    pub angular_velocity_rad_per_s: Real,
    /// Fall time (height drops), s.
    pub fall_time_s: Option<Real>,
    /// The camera.
    pub camera: Option<CameraResult>,
    /// The frame table.
    pub frames: Option<Vec<TrackedFrame>>,
    /// The engine's result.
    pub impact: &'a ImpactResult,
    /// The trajectory.
    pub trajectory: Trajectory,
    /// The plate's wave criteria (elastic plates).
    pub target: Option<TargetReport>,
    /// Model report.
    pub model_report: &'a [Effect],
    /// Warnings.
    pub warnings: Vec<String>,
    /// What was simulated.
    pub model: &'a DropEcho,
    /// Solver.
    pub solver: Value,
    /// Both charts, on request.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub svg: Option<Value>,
}

/// The response of one drop, built from the rig's result.
pub fn response<'a>(job: &'a DropJob, r: &'a DropResult, wall: Real) -> DropResponse<'a> {
    let speed = |v: [Real; 2]| v[0].hypot(v[1]);
    let measured = r.film.as_ref().and_then(|f| f.measurement.as_ref().ok());
    let (t0, t1) = r.span();
    let n = job.trajectory_points;
    let mut trajectory = Trajectory::default();
    for i in 0..n {
        let t = if n > 1 {
            t0 + (t1 - t0) * i as Real / (n - 1) as Real
        } else {
            t0
        };
        let s = r.state(t);
        trajectory.time_s.push(t);
        trajectory.x_m.push(s.position[0]);
        trajectory.z_m.push(s.position[1]);
        trajectory.vx_m_per_s.push(s.velocity[0]);
        trajectory.vz_m_per_s.push(s.velocity[1]);
    }
    // the plate's thickness against the contact time that ran (the report's estimate came
    // before it)
    let waves = job.drop.plate.wave_check(r.impact.contact_time_s);
    let mut warnings: Vec<String> = (job.warnings.iter())
        .filter(|w| w.code != "plate_thickness")
        .map(|w| w.message.clone())
        .collect();
    warnings.extend(r.impact.solver.warnings.iter().cloned());
    if let Some(w) = waves.filter(|w| !w.thick_enough) {
        let (t, tc) = (job.drop.plate.thickness, r.impact.contact_time_s);
        warnings.push(thin_plate_warning(t, w.minimum_thickness_m, Some(tc)).message);
    }
    if let Some(f) = &r.film
        && f.frames.len() + f.frames_lost >= crate::api::drop_request::MAX_FRAMES
    {
        warnings.push(format!(
            "the film was cut at {} frames",
            crate::api::drop_request::MAX_FRAMES
        ));
    }
    DropResponse {
        impact_velocity_m_per_s: speed(r.impact_velocity),
        impact_velocity: r.impact_velocity.into(),
        rebound_velocity_m_per_s: speed(r.rebound_velocity),
        rebound_velocity: r.rebound_velocity.into(),
        restitution: Restitution {
            true_value: r.restitution_normal,
            tangential_true: r.restitution_tangential,
            camera: measured.map(|m| m.restitution),
            camera_uncertainty: measured.map(|m| m.restitution_uncertainty),
            camera_tangential: measured.and_then(|m| m.tangential_restitution),
            from_heights: r.restitution_from_heights,
        },
        rebound_height_m: r.rebound_height,
        rebound_angle_deg: r.rebound_angle_deg,
        angular_velocity_rad_per_s: r.angular_velocity,
        fall_time_s: matches!(job.drop.release, crate::rigs::drop::Release::Height(_)).then_some(r.contact_start_s),
        camera: r.film.as_ref().map(|f| CameraResult {
            frames_tracked: f.frames.len(),
            frames_lost: f.frames_lost,
            first_frame_s: f.first_frame_s,
            measurement: f.measurement.as_ref().ok().map(Measurement::from),
            error: f.measurement.as_ref().err().map(|e| e.to_string()),
        }),
        frames: r.film.as_ref().filter(|_| job.frames).map(|f| f.frames.clone()),
        impact: &r.impact,
        trajectory,
        target: job
            .drop
            .plate
            .wave_check(r.impact.contact_time_s)
            .map(|w| TargetReport {
                longitudinal_wave_speed_m_per_s: w.longitudinal_speed_m_per_s,
                transversal_wave_speed_m_per_s: w.transversal_speed_m_per_s,
                minimum_thickness_m: w.minimum_thickness_m,
                minimum_width_m: w.minimum_width_m,
                thick_enough: w.thick_enough,
                wide_enough: w.wide_enough,
            }),
        model_report: &job.report,
        warnings,
        model: &job.model,
        solver: json!({
            "wall_time_s": wall,
            "impact_method": r.impact.solver.method,
            "flight": if job.drop.flight.is_ballistic() { "closed form (no drag)" } else { "dop853 with events at contact and apex" },
            "flight_rhs_evaluations": r.approach.rhs_evaluations + r.rebound.rhs_evaluations,
        }),
        svg: None,
    }
}

/// Query of the drop route.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DropQuery {
    /// CSV: `trajectory` (default) or `frames`.
    pub table: Option<String>,
    /// SVG: `trajectory` (default) or `restitution`.
    pub chart: Option<String>,
}

fn with_type(body: impl IntoResponse, mime: &'static str) -> Response {
    let mut r = body.into_response();
    r.headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static(mime));
    r
}

/// JSON bytes of a value as a response.
pub fn json_response(v: &impl Serialize) -> Result<Response, ApiError> {
    let bytes = serde_json::to_vec(v)
        .map_err(|e| ApiError::new(StatusCode::INTERNAL_SERVER_ERROR, "Internal error", e.to_string()))?;
    Ok(with_type(bytes, "application/json"))
}

/// CSV with a units row.
pub fn csv_response(head: &[&str], units: &[&str], rows: impl Iterator<Item = Vec<String>>) -> Response {
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.write_record(head);
    let _ = w.write_record(units);
    for r in rows {
        let _ = w.write_record(r);
    }
    with_type(w.into_inner().unwrap_or_default(), "text/csv; charset=utf-8")
}

/// The handler of one drop.
pub async fn post(
    State(state): State<AppState>,
    headers: HeaderMap,
    ApiQuery(q): ApiQuery<DropQuery>,
    ApiJson(req): ApiJson<DropRequest>,
) -> Result<Response, ApiError> {
    let format = negotiate(&headers, &[Format::Json, Format::Csv, Format::Svg])?;
    let table = q.table.clone().unwrap_or_else(|| "trajectory".into());
    if table != "trajectory" && table != "frames" {
        return Err(ApiError::field(
            "/table",
            format!("{table:?} is not a table: trajectory or frames"),
        ));
    }
    let chart = q.chart.clone().unwrap_or_else(|| "trajectory".into());
    if chart != "trajectory" && chart != "restitution" {
        return Err(ApiError::field(
            "/chart",
            format!("{chart:?} is not a chart: trajectory or restitution"),
        ));
    }
    let job = prepare(&req)?;
    if table == "frames" && job.drop.filming.is_none() && format == Format::Csv {
        return Err(ApiError::field(
            "/camera",
            "the frame table needs the camera (camera is false)",
        ));
    }
    let drop = job.drop;
    let started = std::time::Instant::now();
    let result = state
        .pool
        .run(move |deadline| run(&drop, Some(deadline)))
        .await?
        .map_err(drop_error)?;
    let wall = started.elapsed().as_secs_f64();
    let mut body = response(&job, &result, wall);
    if req.svg == Some(true) {
        body.svg = Some(json!({"trajectory": svg(&body, "trajectory"), "restitution": svg(&body, "restitution")}));
    }
    match format {
        Format::Csv if table == "frames" => Ok(csv_response(
            &["frame", "time_s", "x_px", "y_px", "x_m", "z_m"],
            &["-", "s", "px", "px", "m", "m"],
            body.frames.iter().flatten().map(|f| {
                vec![
                    f.frame.to_string(),
                    f.time_s.to_string(),
                    f.x_px.to_string(),
                    f.y_px.to_string(),
                    f.x_m.to_string(),
                    f.z_m.to_string(),
                ]
            }),
        )),
        Format::Csv => {
            let t = &body.trajectory;
            Ok(csv_response(
                &["time_s", "x_m", "z_m", "vx_m_per_s", "vz_m_per_s"],
                &["s", "m", "m", "m/s", "m/s"],
                (0..t.time_s.len()).map(|i| {
                    vec![
                        t.time_s[i].to_string(),
                        t.x_m[i].to_string(),
                        t.z_m[i].to_string(),
                        t.vx_m_per_s[i].to_string(),
                        t.vz_m_per_s[i].to_string(),
                    ]
                }),
            ))
        }
        Format::Svg => Ok(with_type(svg(&body, &chart), "image/svg+xml")),
        _ => json_response(&body),
    }
}

/// The trajectory with the camera's samples, or e three ways.
fn svg(b: &DropResponse, which: &str) -> String {
    let scene = format!(
        "{}{} m/s",
        b.model
            .material
            .as_deref()
            .map(|m| format!("{m}, "))
            .unwrap_or_default(),
        readable(b.impact_velocity_m_per_s)
    );
    if which == "restitution" {
        let mut series = vec![Series::new("true", vec![(1.0, b.restitution.true_value)])];
        if let Some(e) = b.restitution.camera {
            let s = b.restitution.camera_uncertainty.unwrap_or(0.0);
            series.push(Series::new("camera ± σ", vec![(2.0, e - s), (2.0, e), (2.0, e + s)]));
        }
        if let Some(e) = b.restitution.from_heights {
            series.push(Series::new("from heights √(h_R/h)", vec![(3.0, e)]));
        }
        return line_chart_svg(
            &format!("Restitution three ways (1 true, 2 camera, 3 heights): {scene}"),
            "route",
            "e_n",
            &series,
            false,
            false,
            720,
            420,
        );
    }
    let t = &b.trajectory;
    let mut series = vec![Series::new(
        "trajectory",
        t.time_s.iter().zip(&t.z_m).map(|(t, z)| (*t, z * 1e3)).collect(),
    )];
    if let Some(f) = &b.frames {
        series.push(Series::new(
            "camera samples",
            f.iter().map(|f| (f.time_s, f.z_m * 1e3)).collect(),
        ));
    }
    line_chart_svg(
        &format!("Height of the centre against time: {scene}"),
        "time, s",
        "z, mm",
        &series,
        false,
        false,
        720,
        420,
    )
}
