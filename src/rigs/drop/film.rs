//! A user's own film: real high-speed frames (grayscale images, a bright granule on a dark
//! background) or a frame table of tracked centres, measured with the same tracking and
//! fits as the simulated films.

use super::camera::GrayImage;
use super::measure::{FilmMeasurement, MeasureError, TargetLine, TrackedFrame, measure};
use super::plate::{Plate, PlateMaterial};
use super::run::predict;
use super::tracking::locate;
use crate::math::{PI, Real};

/// How a film was taken.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilmGeometry {
    /// Frames per second.
    pub fps: Real,
    /// Pixel size in the object plane, m.
    pub pixel_size_m: Real,
    /// Inclination of the plate, rad.
    pub inclination: Real,
    /// Image row of the plate's surface (a horizontal plate), px; without it the fits are
    /// evaluated where they meet each other.
    pub plate_row_px: Option<Real>,
    /// Granule diameter, m (default: from the tracked area).
    pub diameter_m: Option<Real>,
    /// Frames per fit.
    pub fit_frames: usize,
}

/// What tracking a film found.
#[derive(Clone, Debug, PartialEq)]
pub struct Tracked {
    /// The granule per frame.
    pub frames: Vec<TrackedFrame>,
    /// Frames without a granule.
    pub frames_without: usize,
    /// Frames with more than one bright region (the others ignored).
    pub frames_with_other_objects: usize,
    /// Mean radius of the tracked granule from its area, px.
    pub radius_px: Option<Real>,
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
}

/// Tracking frame by frame, so that a film need not be held decoded: only the centres
/// found so far are kept (the prediction of the next position follows them).
#[derive(Clone, Debug, Default)]
pub struct Tracker {
    frames: Vec<TrackedFrame>,
    history: Vec<[Real; 2]>,
    without: usize,
    others: usize,
    radius_sum: Real,
    next: u64,
}

impl Tracker {
    /// Track the granule in the next image (frame k at time k/fps).
    pub fn push(&mut self, img: &GrayImage, g: &FilmGeometry) {
        let k = self.next;
        self.next += 1;
        // specks below 12 px are noise, not a granule
        match locate(img, predict(&self.history), 12.0) {
            Some(spot) => {
                self.others += (spot.regions > 1) as usize;
                self.history.push(spot.centre);
                self.radius_sum += (spot.area / PI).sqrt();
                self.frames.push(TrackedFrame::from_spot(
                    &spot,
                    k,
                    k as Real / g.fps,
                    g.to_lab(spot.centre),
                ));
            }
            None => self.without += 1,
        }
    }

    /// Frames pushed so far.
    pub fn pushed(&self) -> u64 {
        self.next
    }

    /// What tracking found; `untracked` frames after the last push count as without
    /// granule.
    pub fn finish(self, untracked: usize) -> Tracked {
        Tracked {
            radius_px: (!self.frames.is_empty()).then(|| self.radius_sum / self.frames.len() as Real),
            frames: self.frames,
            frames_without: self.without + untracked,
            frames_with_other_objects: self.others,
        }
    }
}

/// Track the granule in each image (frame k at time k/fps), up to the deadline (the
/// frames after it count as without granule).
pub fn track_images(images: &[GrayImage], g: &FilmGeometry, deadline: Option<std::time::Instant>) -> Tracked {
    let mut tracker = Tracker::default();
    for (k, img) in images.iter().enumerate() {
        if deadline.is_some_and(|d| std::time::Instant::now() >= d) {
            return tracker.finish(images.len() - k);
        }
        tracker.push(img, g);
    }
    tracker.finish(0)
}

/// A frame table (frame number, column, row) as tracked frames.
pub fn from_table(rows: &[(u64, Real, Real)], g: &FilmGeometry) -> Vec<TrackedFrame> {
    rows.iter()
        .map(|&(frame, x, y)| {
            let lab = g.to_lab([x, y]);
            TrackedFrame {
                frame,
                time_s: frame as Real / g.fps,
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
    let target = match (g.plate_row_px, radius) {
        (Some(_), Some(r)) if g.inclination == 0.0 => TargetLine::Known(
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
