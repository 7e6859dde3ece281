//! Restitution from a film: the tracked centre of the granule in each frame, quadratic
//! fits (gravity) of x(t) and z(t) over N frames before and after the impact, evaluated
//! where the fits meet the plate (or, when the plate's position is not known, where the
//! two fits meet each other), the normal restitution with its standard error from the
//! fits' covariances, the rebound angle, and the angular velocity from the marker.

use super::plate::Plate;
use super::track_fit::{Sample, TrackFit, fit_track};
use crate::math::Real;
use crate::numerics::least_squares::fit_polynomial;

/// The granule in one frame (a row of the frame table).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct TrackedFrame {
    /// Frame number.
    pub frame: u64,
    /// Time of the frame (the middle of its exposure), s.
    pub time_s: Real,
    /// Centre column, px.
    pub x_px: Real,
    /// Centre row, px (rows grow downwards).
    pub y_px: Real,
    /// Centre in the lab, m.
    pub x_m: Real,
    /// Height of the centre in the lab, m.
    pub z_m: Real,
    /// Marker angle, rad (lab sense, counter-clockwise).
    pub marker_angle_rad: Option<Real>,
    /// Whether the granule touches the frame's edge (not used in the fits).
    #[serde(skip)]
    pub touches_edge: bool,
}

impl TrackedFrame {
    /// The granule found in frame `frame` at `time` (s), at lab point `lab` (m).
    pub fn from_spot(spot: &super::tracking::Spot, frame: u64, time: Real, lab: [Real; 2]) -> Self {
        TrackedFrame {
            frame,
            time_s: time,
            x_px: spot.centre[0],
            y_px: spot.centre[1],
            x_m: lab[0],
            z_m: lab[1],
            marker_angle_rad: spot.marker_angle,
            touches_edge: spot.touches_edge,
        }
    }
}

/// Where the target is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TargetLine {
    /// The plate and the granule's radius (m): the fits are evaluated where the
    /// granule touches the plate.
    Known(Plate, Real),
    /// Only the plate's inclination (rad): the fits are evaluated where they meet.
    Unknown(Real),
}

/// What a film measures.
#[derive(Clone, Debug, PartialEq)]
pub struct FilmMeasurement {
    /// Normal restitution −v_n,after/v_n,before.
    pub restitution: Real,
    /// Its standard error from the fits.
    pub restitution_uncertainty: Real,
    /// Tangential restitution v_t,after/v_t,before (oblique impacts).
    pub tangential_restitution: Option<Real>,
    /// Its standard error from the fits.
    pub tangential_restitution_uncertainty: Option<Real>,
    /// Velocity before the impact (lab), m/s.
    pub impact_velocity: [Real; 2],
    /// Velocity after it (lab), m/s.
    pub rebound_velocity: [Real; 2],
    /// Times at which the fits were evaluated (before, after), s.
    pub evaluated_at_s: (Real, Real),
    /// Rebound angle from the plate normal, degrees (positive down-slope).
    pub rebound_angle_deg: Real,
    /// Its standard error, degrees.
    pub rebound_angle_uncertainty_deg: Real,
    /// Angular velocity after the impact (positive rolling down-slope) and its standard
    /// error, rad/s, when the marker was seen in enough frames.
    pub angular_velocity_rad_per_s: Option<(Real, Real)>,
    /// Frames fitted before and after.
    pub frames_fitted: (usize, usize),
    /// RMS residual of the fits, m.
    pub rms_residual_m: Real,
    /// Where the fits were evaluated.
    pub evaluated: Evaluated,
    /// Downward acceleration of the fits before and after the impact, each with its
    /// standard error, m/s² (gravity less or plus the drag).
    pub downward_acceleration: [(Real, Real); 2],
}

/// Where the fits were evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Evaluated {
    /// Where the granule's lowest point meets the plate, each fit at its own time.
    Plate,
    /// Where the two fits meet each other (the plate's position was not given).
    FitsMeet,
    /// Where the two fits meet each other, because they do not reach the plate between
    /// the last frame before the impact and the first after it; the granule's lowest point
    /// is then this far above the plate (negative: below it), m.
    PlateNotReached(Real),
}

impl Evaluated {
    /// In words, for the response.
    pub fn words(self, pixel_size_m: Real) -> String {
        match self {
            Evaluated::Plate => "where the granule's lowest point meets the plate row".into(),
            Evaluated::FitsMeet => "where the fits before and after the impact meet".into(),
            Evaluated::PlateNotReached(gap) => format!(
                "where the fits before and after the impact meet, because they do not reach the stated plate row between the frames around the impact: there the granule's lowest point is {:.1} px {} the stated plate row",
                (gap / pixel_size_m).abs(),
                if gap >= 0.0 { "above" } else { "below" }
            ),
        }
    }
}

/// Why a film could not be measured.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MeasureError {
    /// Too few usable frames on one side of the impact.
    #[error(
        "the granule was tracked in {before} frames before the impact and {after} after it; each fit needs at least {needed} (raise fps, widen the field of view or lower the frames' noise)"
    )]
    TooFewFrames {
        /// Usable frames before.
        before: usize,
        /// After.
        after: usize,
        /// Needed on each side.
        needed: usize,
    },
    /// The fits do not meet: no impact between the two sets of frames.
    #[error("the fitted trajectories before and after do not meet: no impact between frames {0} and {1}")]
    NoImpact(u64, u64),
}

/// Where the fits meet within this fraction of the granule's radius of the plate, they
/// are taken to meet at the plate (the tracked radius is known no better).
pub const REACH_TOLERANCE: Real = 0.02;

/// Fewest frames per fit (a quadratic and a residual to estimate its uncertainty).
pub const MIN_FIT_FRAMES: usize = 4;

/// Root of c0 + c1 x + c2 x² (x = t − t0) in [lo, hi] nearest `near`.
fn root_in(c: [Real; 3], t0: Real, lo: Real, hi: Real, near: Real) -> Option<Real> {
    let roots: Vec<Real> = if c[2].abs() < 1e-300 {
        if c[1] == 0.0 { vec![] } else { vec![-c[0] / c[1]] }
    } else {
        let disc = c[1] * c[1] - 4.0 * c[2] * c[0];
        if disc < 0.0 {
            vec![]
        } else {
            let q = -0.5 * (c[1] + if c[1] >= 0.0 { disc.sqrt() } else { -disc.sqrt() });
            let mut r = vec![q / c[2]];
            if q != 0.0 {
                r.push(c[0] / q);
            }
            r
        }
    };
    let margin = 1e-9 * (hi - lo).abs().max(1e-12);
    roots
        .into_iter()
        .map(|x| x + t0)
        .filter(|t| *t >= lo - margin && *t <= hi + margin)
        .min_by(|a, b| (a - near).abs().total_cmp(&(b - near).abs()))
}

/// Measure the impact in a film with up to `fit_frames` frames on each side.
pub fn measure(
    frames: &[TrackedFrame],
    target: TargetLine,
    fit_frames: usize,
) -> Result<FilmMeasurement, MeasureError> {
    let (n, t_dir) = match target {
        TargetLine::Known(p, _) => (p.normal(), p.tangent()),
        TargetLine::Unknown(inc) => ([inc.sin(), inc.cos()], [inc.cos(), -inc.sin()]),
    };
    let usable: Vec<&TrackedFrame> = frames.iter().filter(|f| !f.touches_edge).collect();
    let q = |f: &TrackedFrame| n[0] * f.x_m + n[1] * f.z_m;
    let k_min = (0..usable.len()).min_by(|a, b| q(usable[*a]).total_cmp(&q(usable[*b])));
    let needed = MIN_FIT_FRAMES;
    let Some(k_min) = k_min else {
        return Err(MeasureError::TooFewFrames {
            before: 0,
            after: 0,
            needed,
        });
    };
    // the frame nearest the plate may show the granule in contact: fitted on neither side
    let before: Vec<&TrackedFrame> = usable[..k_min].iter().rev().take(fit_frames).rev().copied().collect();
    let after: Vec<&TrackedFrame> = usable[k_min + 1..].iter().take(fit_frames).copied().collect();
    if before.len() < needed || after.len() < needed {
        return Err(MeasureError::TooFewFrames {
            before: before.len(),
            after: after.len(),
            needed,
        });
    }
    let t0 = usable[k_min].time_s;
    let (lo, hi) = (before[before.len() - 1].time_s, after[0].time_s);
    let fail = || MeasureError::NoImpact(before[before.len() - 1].frame, after[0].frame);
    let fit = fit_sides(&before, &after, t0).ok_or_else(fail)?;
    let normal = |side: usize| {
        let (cx, cz) = (fit.coefficients[0][side], fit.coefficients[1][side]);
        [0, 1, 2].map(|k| n[0] * cx[k] + n[1] * cz[k])
    };
    let (cp, cq) = (normal(0), normal(1));
    let meet = || {
        let d = [cp[0] - cq[0], cp[1] - cq[1], cp[2] - cq[2]];
        root_in(d, t0, lo, hi, t0)
    };
    let (t_in, t_out, evaluated) = match target {
        TargetLine::Known(_, radius) => {
            let touch = |c: [Real; 3], near| root_in([c[0] - radius, c[1], c[2]], t0, lo, hi, near);
            match (touch(cp, lo), touch(cq, hi)) {
                (Some(a), Some(b)) if a <= b => (a, b, Evaluated::Plate),
                _ => {
                    let t = meet().ok_or_else(fail)?;
                    let x = t - t0;
                    let gap = cp[0] + cp[1] * x + cp[2] * x * x - radius;
                    // an instantaneous impact: the fits meet at the plate, within the
                    // precision of the granule's radius
                    if gap.abs() <= REACH_TOLERANCE * radius {
                        (t, t, Evaluated::Plate)
                    } else {
                        (t, t, Evaluated::PlateNotReached(gap))
                    }
                }
            }
        }
        TargetLine::Unknown(_) => meet().map(|t| (t, t, Evaluated::FitsMeet)).ok_or_else(fail)?,
    };
    let velocity = |side: usize, t: Real| [fit.velocity(0, side, t, t0), fit.velocity(1, side, t, t0)];
    let (v_in, v_out) = (velocity(0, t_in), velocity(1, t_out));
    let comp = |v: [Real; 2], u: [Real; 2]| u[0] * v[0] + u[1] * v[1];
    let (vn_in, vn_out) = (comp(v_in, n), comp(v_out, n));
    let (vt_in, vt_out) = (comp(v_in, t_dir), comp(v_out, t_dir));
    let e = -vn_out / vn_in;
    let finite = |v: [Real; 2]| v[0].is_finite() && v[1].is_finite();
    if !(e.is_finite() && finite(v_in) && finite(v_out) && vn_in != 0.0) {
        return Err(fail());
    }
    let cov = |a: (usize, Real, [Real; 2]), b: (usize, Real, [Real; 2])| fit.velocity_cov(a, b, t0);
    let (inn, outn, int, outt) = ((0, t_in, n), (1, t_out, n), (0, t_in, t_dir), (1, t_out, t_dir));
    // a ratio's relative variance: both relative variances less twice their covariance
    let ratio_std = |r: Real, a: Real, b: Real, (va, vb, vab): (Real, Real, Real)| {
        r.abs() * (va / (a * a) + vb / (b * b) - 2.0 * vab / (a * b)).max(0.0).sqrt()
    };
    let e_std = ratio_std(e, vn_out, vn_in, (cov(outn, outn), cov(inn, inn), cov(outn, inn)));
    let tangential = (vt_in.abs() > 1e-3 * vn_in.abs()).then(|| {
        let et = vt_out / vt_in;
        (
            et,
            ratio_std(et, vt_out, vt_in, (cov(outt, outt), cov(int, int), cov(outt, int))),
        )
    });
    let angle = vt_out.atan2(vn_out);
    let speed2 = vn_out * vn_out + vt_out * vt_out;
    let angle_var =
        vn_out * vn_out * cov(outt, outt) - 2.0 * vn_out * vt_out * cov(outt, outn) + vt_out * vt_out * cov(outn, outn);
    Ok(FilmMeasurement {
        restitution: e,
        restitution_uncertainty: e_std,
        tangential_restitution: tangential.map(|t| t.0),
        tangential_restitution_uncertainty: tangential.map(|t| t.1),
        impact_velocity: v_in,
        rebound_velocity: v_out,
        evaluated_at_s: (t_in, t_out),
        rebound_angle_deg: angle.to_degrees(),
        rebound_angle_uncertainty_deg: (angle_var.max(0.0).sqrt() / speed2).to_degrees(),
        angular_velocity_rad_per_s: spin(&after),
        frames_fitted: (before.len(), after.len()),
        rms_residual_m: fit.rms_residual_m,
        evaluated,
        downward_acceleration: [0, 1].map(|s| {
            (
                -2.0 * fit.coefficients[1][s][2],
                2.0 * fit.z_curvature_var(s).max(0.0).sqrt(),
            )
        }),
    })
}

/// The track's fit: x and z of the frames before (side 0) and after (side 1) the impact.
fn fit_sides(before: &[&TrackedFrame], after: &[&TrackedFrame], t0: Real) -> Option<TrackFit> {
    let samples = |axis: usize| -> Vec<Sample> {
        [before, after]
            .iter()
            .enumerate()
            .flat_map(|(side, frames)| {
                frames.iter().map(move |f| Sample {
                    side,
                    t: f.time_s,
                    value_m: if axis == 0 { f.x_m } else { f.z_m },
                })
            })
            .collect()
    };
    let (x, z) = (samples(0), samples(1));
    fit_track([&x, &z], t0)
}

/// Angular velocity from the marker angles of the frames after the impact (unwrapped,
/// a straight line), positive rolling down-slope (clockwise in the camera's view).
fn spin(after: &[&TrackedFrame]) -> Option<(Real, Real)> {
    let seen: Vec<(Real, Real)> = after
        .iter()
        .filter_map(|f| f.marker_angle_rad.map(|a| (f.time_s, a)))
        .collect();
    if seen.len() < MIN_FIT_FRAMES {
        return None;
    }
    let mut unwrapped = vec![seen[0].1];
    for w in seen.windows(2) {
        let mut d = w[1].1 - w[0].1;
        d -= (d / std::f64::consts::TAU).round() * std::f64::consts::TAU;
        unwrapped.push(unwrapped.last().copied().unwrap_or(0.0) + d);
    }
    let t: Vec<Real> = seen.iter().map(|s| s.0).collect();
    let fit = fit_polynomial(&t, &unwrapped, 1, t[0])?;
    Some((-fit.coefficients[1], fit.slope_std(t[0])))
}
