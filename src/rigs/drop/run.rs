//! One drop: the fall (or an approach at a given speed), the impact by the engine on the
//! (inclined) plate, the rebound to its apex, and the film of the camera with its
//! measurement.

use super::camera::{Camera, Exposure, GrayImage, render};
use super::flight::{Body, Flight, FlightEnd, FlightModel, Setting, State, StopAt, fly, parabola_ending_at};
use super::measure::{FilmMeasurement, MeasureError, TargetLine, TrackedFrame, measure};
use super::plate::Plate;
use super::tracking::locate;
use crate::contact::AnyLaw;
use crate::contact::error::LawError;
use crate::contact::tangential::CundallStrack;
use crate::impact::{ImpactError, ImpactResult, ImpactScene, SolverOptions, simulate};
use crate::math::Real;

/// How the granule arrives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Release {
    /// Released from rest at this height of its lowest point above the plate, m.
    Height(Real),
    /// Arriving at this speed, m/s: no fall is simulated.
    Velocity(Real),
}

/// The camera of a drop and what to do with its film.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Filming {
    /// The camera.
    pub camera: Camera,
    /// Frames per fit on each side of the impact.
    pub fit_frames: usize,
    /// Most frames one film may have.
    pub max_frames: usize,
    /// Film only this many frames on each side of the contact (`None`: every frame in
    /// the field of view).
    pub window: Option<usize>,
}

/// One drop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drop {
    /// The granule.
    pub body: Body,
    /// Point law of the contact with the plate (E* with or without its compliance).
    pub law: AnyLaw,
    /// Tangential law (`None`: frictionless).
    pub tangential: Option<CundallStrack>,
    /// How it arrives.
    pub release: Release,
    /// The flight's forces.
    pub flight: FlightModel,
    /// Gravity during the contact.
    pub gravity_during_contact: bool,
    /// The plate.
    pub plate: Plate,
    /// Tilt of the contact normal from the plate's normal by the granule's shape and
    /// roughness, rad (positive tilts it down-slope).
    pub tilt: Real,
    /// The engine's settings.
    pub solver: SolverOptions,
    /// The camera, if it films.
    pub filming: Option<Filming>,
}

/// The film.
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    /// The granule in each frame it was found in.
    pub frames: Vec<TrackedFrame>,
    /// Frames in which it was not found (partly outside, lost).
    pub frames_lost: usize,
    /// The measurement.
    pub measurement: Result<FilmMeasurement, MeasureError>,
    /// Time of the first frame after the trigger (the trigger's phase), s.
    pub first_frame_s: Real,
}

/// What one drop gives.
#[derive(Clone, Debug, PartialEq)]
pub struct DropResult {
    /// Velocity at contact (lab), m/s.
    pub impact_velocity: [Real; 2],
    /// Velocity at separation (lab), m/s.
    pub rebound_velocity: [Real; 2],
    /// True normal restitution with respect to the plate, −v_n,R/v_n.
    pub restitution_normal: Real,
    /// True tangential restitution v_t,R/v_t (oblique impacts).
    pub restitution_tangential: Option<Real>,
    /// Normal restitution along the (tilted) contact normal, −v_n',R/v_n': what the
    /// granule's law gives; it differs from `restitution_normal` by the tilt.
    pub restitution_contact_normal: Real,
    /// Rebound angle from the plate normal, degrees (positive down-slope).
    pub rebound_angle_deg: Real,
    /// Angular velocity after the impact, rad/s (positive rolling down-slope).
    pub angular_velocity: Real,
    /// Height of the apex of the rebound above the contact point, m (a rising rebound).
    pub rebound_height: Option<Real>,
    /// √(h_R/h) (a height drop onto a horizontal plate with a rising rebound; `None` on an
    /// inclined plate, where it is no measure of e).
    pub restitution_from_heights: Option<Real>,
    /// Time of contact after the release (height drops; 0 for a given speed), s.
    pub contact_start_s: Real,
    /// The approach.
    pub approach: Flight,
    /// The rebound.
    pub rebound: Flight,
    /// The engine's result.
    pub impact: ImpactResult,
    /// The film, if filmed.
    pub film: Option<Film>,
}

/// Why a drop could not be run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DropError {
    /// The impact scene is not valid.
    #[error("{0}")]
    Scene(LawError),
    /// The engine refused or failed.
    #[error("{0}")]
    Impact(ImpactError),
    /// The flight's integration stopped.
    #[error("the flight's integration stopped: {0}")]
    Flight(&'static str),
}

/// Rotate (x, z) by `a` (clockwise for a > 0, as the inclination turns the normal).
fn rotated_frame(inclination: Real) -> ([Real; 2], [Real; 2]) {
    (
        [inclination.sin(), inclination.cos()],
        [inclination.cos(), -inclination.sin()],
    )
}

/// Run one drop. Times: the release at t = 0 for a height drop, the contact at t = 0
/// when the speed is given.
pub fn run(d: &Drop, deadline: Option<std::time::Instant>) -> Result<DropResult, DropError> {
    let r = d.body.radius();
    let g_eff = d.flight.ballistic_gravity(&d.body);
    let contact_z = r / d.plate.inclination.cos();
    let setting = Setting {
        model: d.flight,
        body: d.body,
        plate: d.plate,
    };
    let approach = match d.release {
        Release::Height(h) => {
            let start = State {
                position: [0.0, contact_z + h],
                velocity: [0.0, 0.0],
            };
            let t_max = super::inputs::approach_time_limit_s(h, d.body.diameter, d.flight.gravity);
            fly(&setting, start, 0.0, StopAt::Contact, t_max, deadline)
        }
        Release::Velocity(v) => {
            let end = State {
                position: [0.0, contact_z],
                velocity: [0.0, -v],
            };
            parabola_ending_at(end, 0.0, [0.0, -g_eff], (v / g_eff).min(0.05))
        }
    };
    if let FlightEnd::Limit(l) = approach.end {
        return Err(flight_error(l));
    }
    if approach.end != FlightEnd::Contact {
        return Err(DropError::Flight(
            "the granule did not reach the plate within the flight's time limit (the fluid holds it back)",
        ));
    }
    let t_contact = approach.end_time;
    let v_in = approach.end_state.velocity;
    // the contact normal, tilted by the granule's shape
    let (n, t) = rotated_frame(d.plate.inclination + d.tilt);
    let dot = |a: [Real; 2], b: [Real; 2]| a[0] * b[0] + a[1] * b[1];
    let (vn, vt) = (dot(v_in, n), dot(v_in, t));
    let sign = if vt < 0.0 { -1.0 } else { 1.0 };
    let angle = vt.abs().atan2(-vn);
    let oblique = d.tangential.is_some() && angle > 1e-9;
    let speed = if oblique { v_in[0].hypot(v_in[1]) } else { -vn };
    let mut scene = ImpactScene::normal(d.law, d.body.mass(), r, speed).map_err(DropError::Scene)?;
    if oblique && let Some(tan) = d.tangential {
        scene = scene.oblique(angle, tan).map_err(DropError::Scene)?;
    }
    if d.gravity_during_contact {
        scene.normal_gravity = g_eff * n[1];
    }
    let mut opts = d.solver;
    opts.deadline = opts.deadline.or(deadline);
    let impact = simulate(&scene, &opts).map_err(DropError::Impact)?;
    let vn_r = impact.rebound_velocity_m_per_s;
    let (vt_r, omega) = match (oblique, impact.tangential) {
        (true, Some(tr)) => (
            sign * tr.tangential_rebound_velocity_m_per_s,
            tr.angular_velocity_rad_per_s,
        ),
        _ => (vt, 0.0),
    };
    let v_out = [vn_r * n[0] + vt_r * t[0], vn_r * n[1] + vt_r * t[1]];
    let t_sep = t_contact + impact.contact_time_s;
    let start = State {
        position: approach.end_state.position,
        velocity: v_out,
    };
    let rise = (v_out[1] / g_eff).max(0.0);
    let t_max = t_sep + (1.2 * rise + 0.02).min(5.0);
    let rebound = fly(&setting, start, t_sep, StopAt::ApexOrContact, t_max, deadline);
    if let FlightEnd::Limit(l) = rebound.end {
        return Err(flight_error(l));
    }
    // restitution with respect to the plate
    let (pn, pt) = (d.plate.normal(), d.plate.tangent());
    let (vn_in_p, vt_in_p) = (dot(v_in, pn), dot(v_in, pt));
    let (vn_out_p, vt_out_p) = (dot(v_out, pn), dot(v_out, pt));
    let rebound_height = (rebound.end == FlightEnd::Apex).then(|| rebound.end_state.position[1] - start.position[1]);
    // √(h_R/h) measures e only on a horizontal plate: on an inclined one the rebound
    // keeps the tangential velocity and loses height to it (0.37 at 30° against e_n 0.74)
    let from_heights = match (d.release, rebound_height) {
        (Release::Height(h), Some(hr)) if h > 0.0 && d.plate.inclination == 0.0 => Some((hr / h).max(0.0).sqrt()),
        _ => None,
    };
    let film = d
        .filming
        .map(|f| film(d, &f, (&approach, &rebound), (t_contact, t_sep), omega * sign, deadline));
    Ok(DropResult {
        impact_velocity: v_in,
        rebound_velocity: v_out,
        restitution_normal: -vn_out_p / vn_in_p,
        restitution_tangential: (vt_in_p.abs() > 1e-9 * vn_in_p.abs()).then(|| vt_out_p / vt_in_p),
        restitution_contact_normal: -dot(v_out, n) / vn,
        rebound_angle_deg: vt_out_p.atan2(vn_out_p).to_degrees(),
        angular_velocity: omega * sign,
        rebound_height,
        restitution_from_heights: from_heights,
        contact_start_s: t_contact,
        approach,
        rebound,
        impact,
        film,
    })
}

impl DropResult {
    /// Time of separation, s.
    pub fn separation_s(&self) -> Real {
        self.contact_start_s + self.impact.contact_time_s
    }
    /// The granule's state at time t (at the contact point while in contact).
    pub fn state(&self, t: Real) -> State {
        state_at(
            &self.approach,
            &self.rebound,
            self.contact_start_s,
            self.separation_s(),
            self.angular_velocity,
            t,
        )
        .0
    }
    /// First and last time of the drop, s.
    pub fn span(&self) -> (Real, Real) {
        (self.approach.path.span.0, self.rebound.end_time)
    }
}

fn flight_error(l: crate::numerics::ode::Limit) -> DropError {
    use crate::numerics::ode::Limit;
    DropError::Flight(match l {
        Limit::Time => "the time budget ran out",
        Limit::Steps => "the step budget ran out",
        Limit::StepTooSmall => "the step fell below its floor",
        Limit::BlowUp => "the state became non-finite",
    })
}

/// The state of the granule at time t along the whole drop (at the contact point while
/// in contact), with its rotation angle (lab, counter-clockwise), rad.
fn state_at(
    approach: &Flight,
    rebound: &Flight,
    t_contact: Real,
    t_sep: Real,
    omega_down_slope: Real,
    t: Real,
) -> (State, Real) {
    // rolling down-slope is clockwise in the camera's view
    let spin = -omega_down_slope;
    if t <= t_contact {
        (approach.path.state(t), 0.0)
    } else if t < t_sep {
        (approach.end_state, 0.0)
    } else {
        (rebound.path.state(t), spin * (t - t_sep))
    }
}

/// Film the drop, track every frame and measure.
fn film(
    d: &Drop,
    f: &Filming,
    (approach, rebound): (&Flight, &Flight),
    (t_contact, t_sep): (Real, Real),
    omega: Real,
    deadline: Option<std::time::Instant>,
) -> Film {
    let cam = &f.camera;
    let r_px = d.body.radius() / cam.pixel_size_m;
    let (t_begin, t_end) = (approach.path.span.0, rebound.end_time);
    // the trigger's phase: frames at t_first + k/fps, seeded
    let phase = {
        use rand::{Rng, SeedableRng};
        rand_chacha::ChaCha8Rng::seed_from_u64(cam.seed).random::<Real>()
    };
    let dt = 1.0 / cam.fps;
    let first = t_begin + phase * dt;
    let n_total = (((t_end - first) / dt).floor() as i64 + 1).max(0) as usize;
    let mut frames = Vec::new();
    let mut lost = 0;
    let mut prediction: Option<[Real; 2]> = None;
    let mut history: Vec<[Real; 2]> = Vec::new();
    let (k_lo, k_hi) = match f.window {
        Some(n) => {
            // n + 1 frames up to the contact and n + 1 after it: n for each fit and the
            // frame nearest the plate, which neither fit uses
            let k_c = ((t_contact - first) / dt).floor().max(0.0) as usize;
            (k_c.saturating_sub(n), (k_c + n + 2).min(n_total))
        }
        None => (0, n_total),
    };
    for k in k_lo..k_hi {
        if k % 64 == 0
            && (deadline.is_some_and(|d| std::time::Instant::now() >= d) || crate::numerics::budget::cancelled())
        {
            break;
        }
        let time = first + k as Real * dt;
        let (s, _) = state_at(approach, rebound, t_contact, t_sep, omega, time);
        let c = cam.to_image(s.position);
        if !cam.sees_part(c, r_px) {
            continue;
        }
        if frames.len() + lost >= f.max_frames {
            break;
        }
        let exposure = exposure_of(cam, approach, rebound, t_contact, t_sep, omega, time, r_px);
        let img = render(cam, &exposure, k as u64, cam.marker, true);
        match track(cam, &img, prediction, r_px, k as u64, time) {
            Some(row) => {
                history.push([row.x_px, row.y_px]);
                prediction = predict(&history);
                frames.push(row);
            }
            None => lost += 1,
        }
    }
    let measurement = measure(&frames, TargetLine::Known(d.plate, d.body.radius()), f.fit_frames);
    Film {
        frames,
        frames_lost: lost,
        measurement,
        first_frame_s: first,
    }
}

/// The granule's positions over one exposure centred on `time`: one instant for a blur
/// below a quarter pixel, else instants at most half a pixel apart (at most 64).
#[allow(clippy::too_many_arguments)]
pub(super) fn exposure_of(
    cam: &Camera,
    approach: &Flight,
    rebound: &Flight,
    t_contact: Real,
    t_sep: Real,
    omega: Real,
    time: Real,
    r_px: Real,
) -> Exposure {
    let (s, _) = state_at(approach, rebound, t_contact, t_sep, omega, time);
    let blur_px = s.velocity[0].hypot(s.velocity[1]) * cam.exposure_s / cam.pixel_size_m;
    // a blur below a quarter pixel is one instant; above, instants half a pixel apart
    let k = if blur_px < 0.25 {
        1
    } else {
        ((2.0 * blur_px).ceil() as usize + 1).clamp(2, 64)
    };
    let instants = (0..k)
        .map(|i| {
            let ti = if k == 1 {
                time
            } else {
                time + cam.exposure_s * (i as Real / (k - 1) as Real - 0.5)
            };
            let (si, angle) = state_at(approach, rebound, t_contact, t_sep, omega, ti);
            let c = cam.to_image(si.position);
            (c[0], c[1], angle)
        })
        .collect();
    Exposure {
        instants,
        radius_px: r_px,
    }
}

/// The exposure of a frame at `time` of a drop already run.
pub fn exposure_at(r: &DropResult, cam: &Camera, time: Real, r_px: Real) -> Exposure {
    exposure_of(
        cam,
        &r.approach,
        &r.rebound,
        r.contact_start_s,
        r.separation_s(),
        r.angular_velocity,
        time,
        r_px,
    )
}

/// Track the granule in one rendered frame.
pub fn track(
    cam: &Camera,
    img: &GrayImage,
    prediction: Option<[Real; 2]>,
    r_px: Real,
    frame: u64,
    time: Real,
) -> Option<TrackedFrame> {
    let spot = locate(img, prediction, 0.3 * crate::math::PI * r_px * r_px)?;
    Some(TrackedFrame::from_spot(&spot, frame, time, cam.to_lab(spot.centre)))
}

/// Linear prediction of the next centre from the last two.
pub fn predict(history: &[[Real; 2]]) -> Option<[Real; 2]> {
    match history {
        [.., a, b] => Some([2.0 * b[0] - a[0], 2.0 * b[1] - a[1]]),
        [b] => Some(*b),
        [] => None,
    }
}
