//! A user's own film: real high-speed frames (grayscale PNGs at their bit depth, a granule
//! brighter than the background) or a frame table of tracked centres, measured with the
//! same fits as the simulated films.
//!
//! [`times`] gives each frame its number and time, [`track`] follows the granule through
//! the frames against the film's background, [`checks`] compares what the fits imply
//! (gravity, the granule's size, the residuals) with what the user stated.

pub mod checks;
pub mod times;
pub mod track;

use super::measure::{FilmMeasurement, MeasureError, TargetLine, TrackedFrame, measure};
use super::plate::{Plate, PlateMaterial};
use super::tracking::mask::Rect;
use crate::math::Real;

pub use track::{FilmTracker, Tracked, track_levels};

/// Standard gravity, m/s² (what a film's fitted acceleration is compared with unless
/// the user states another).
pub const STANDARD_GRAVITY: Real = 9.80665;

/// How a film was taken.
#[derive(Clone, Debug, PartialEq)]
pub struct FilmGeometry {
    /// Frames per second.
    pub fps: Real,
    /// Pixel size in the object plane, m.
    pub pixel_size_m: Real,
    /// Inclination of the plate, rad.
    pub inclination: Real,
    /// Image row of the plate's surface (a horizontal plate), px from the top; the pixels
    /// below it are left out of the tracking, and the impact is where the granule's lowest
    /// point meets it.
    pub plate_row_px: Option<Real>,
    /// Granule diameter, m (default: from the tracked area).
    pub diameter_m: Option<Real>,
    /// Frames per fit.
    pub fit_frames: usize,
    /// Region of interest (columns x0..x1, rows y0..y1), px; `None`: the whole frame.
    pub roi_px: Option<Rect>,
    /// Rectangles left out of the tracking, px.
    pub masks_px: Vec<Rect>,
    /// Gravity, m/s² (what the fitted acceleration is compared with).
    pub gravity: Real,
}

impl FilmGeometry {
    /// Lab coordinates (x, z) of an image point: x along the columns, z up from the
    /// plate row (or from row 0).
    pub fn to_lab(&self, c: [Real; 2]) -> [Real; 2] {
        [
            c[0] * self.pixel_size_m,
            (self.plate_row_px.unwrap_or(0.0) - c[1]) * self.pixel_size_m,
        ]
    }

    /// Whether the plate row is used (a horizontal plate whose row is stated).
    pub fn uses_plate_row(&self) -> bool {
        self.plate_row_px.is_some() && self.inclination == 0.0
    }
}

/// A frame table (frame number, column, row) at the clock's times.
pub fn from_table(rows: &[(u64, Real, Real)], times: &[Real], g: &FilmGeometry) -> Vec<TrackedFrame> {
    rows.iter()
        .zip(times)
        .map(|(&(frame, x, y), &time_s)| {
            let lab = g.to_lab([x, y]);
            TrackedFrame {
                frame,
                time_s,
                x_px: x,
                y_px: y,
                x_m: lab[0],
                z_m: lab[1],
                marker_angle_rad: None,
                touches_edge: false,
            }
        })
        .collect()
}

/// Measure a tracked film: against the plate where its row and the granule's size are
/// known (a horizontal plate), else where the two fits meet.
pub fn analyse(
    frames: &[TrackedFrame],
    g: &FilmGeometry,
    radius_px: Option<Real>,
) -> Result<FilmMeasurement, MeasureError> {
    let radius = g.diameter_m.map(|d| 0.5 * d).or(radius_px.map(|r| r * g.pixel_size_m));
    let target = match radius {
        Some(r) if g.uses_plate_row() => TargetLine::Known(
            Plate {
                material: PlateMaterial::Rigid,
                inclination: 0.0,
                thickness: 1.0,
                width: 1.0,
            },
            r,
        ),
        _ => TargetLine::Unknown(g.inclination),
    };
    measure(frames, target, g.fit_frames)
}
