//! Tracking a user's film frame by frame, so that it need not be held decoded: the
//! background is modelled first from a sample of its frames, then each frame is tracked
//! against it and only the centres found are kept.

use super::FilmGeometry;
use crate::math::Real;
use crate::rigs::drop::measure::TrackedFrame;
use crate::rigs::drop::tracking::background::Background;
use crate::rigs::drop::tracking::levels::{Levels, depth_in_words};
use crate::rigs::drop::tracking::link::{Absent, Linker};
use crate::rigs::drop::tracking::mask::Mask;
use crate::rigs::drop::tracking::select::{THRESHOLD_FLOOR, THRESHOLD_SIGMAS};

/// The background model, in the response's terms.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct BackgroundSummary {
    /// Frames the per-pixel median was taken over.
    pub frames_sampled: usize,
    /// Median level of the background, levels.
    pub pedestal_level: f64,
    /// Standard deviation of the sensor noise, levels.
    pub noise_level: f64,
    /// Threshold above the background, levels.
    pub threshold_level: f64,
}

/// What tracking a film found.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Tracked {
    /// The granule per frame.
    pub frames: Vec<TrackedFrame>,
    /// Frames without a granule.
    pub frames_without: usize,
    /// Their numbers (the first 100).
    pub without_numbers: Vec<u64>,
    /// How many frames lacked the granule for each reason.
    pub without_reasons: Vec<(Absent, usize)>,
    /// Frames with more than one candidate region (the others ignored).
    pub frames_with_other_objects: usize,
    /// Mean radius of the tracked granule, px (frames clear of the edges).
    pub radius_px: Option<Real>,
    /// The film's bit depth in words.
    pub bit_depth: Option<String>,
    /// The background model.
    pub background: Option<BackgroundSummary>,
    /// Frame size (width, height), px.
    pub frame_size: Option<(u32, u32)>,
}

/// The state of tracking a film.
#[derive(Clone, Debug)]
pub struct FilmTracker {
    linker: Linker,
    out: Tracked,
    radius: (Real, usize),
    pushed: usize,
    max_level: u16,
    bits: (u8, Option<u8>),
    dt: Real,
    geometry: FilmGeometry,
}

impl FilmTracker {
    /// A tracker for a film whose background is modelled from `samples` (frames of its
    /// size spread over it; at least one).
    pub fn new(samples: &[Levels], g: &FilmGeometry) -> FilmTracker {
        let background = Background::from_samples(samples);
        let (w, h) = (background.width, background.height);
        let mask = Mask::new(
            w,
            h,
            g.roi_px,
            g.plate_row_px.filter(|_| g.uses_plate_row()),
            &g.masks_px,
        );
        let expected = g.diameter_m.map(|d| 0.5 * d / g.pixel_size_m);
        let summary = BackgroundSummary {
            frames_sampled: background.samples,
            pedestal_level: background.pedestal as f64,
            noise_level: background.noise as f64,
            threshold_level: (THRESHOLD_SIGMAS * background.noise).max(THRESHOLD_FLOOR) as f64,
        };
        FilmTracker {
            linker: Linker::new(background, mask, expected),
            out: Tracked {
                background: Some(summary),
                frame_size: Some((w, h)),
                ..Tracked::default()
            },
            radius: (0.0, 0),
            pushed: 0,
            max_level: 0,
            bits: (samples[0].png_bits, samples[0].significant_bits),
            dt: 1.0 / g.fps,
            geometry: g.clone(),
        }
    }

    /// Track the granule in the next frame, numbered `number`, taken at `time` (s). The
    /// frame must be of the film's size (checked by the caller, where the field is known).
    pub fn push(&mut self, frame: &Levels, number: u64, time: Real) {
        self.pushed += 1;
        self.max_level = self.max_level.max(frame.pixels.iter().copied().max().unwrap_or(0));
        self.bits.0 = self.bits.0.max(frame.png_bits);
        match self.linker.find(frame, time, self.dt) {
            Ok(found) => {
                let c = found.refined.centre;
                self.out.frames_with_other_objects += (found.regions > 1) as usize;
                if !found.touches_edge {
                    self.radius.0 += found.refined.radius_px;
                    self.radius.1 += 1;
                }
                let lab = self.geometry.to_lab(c);
                self.out.frames.push(TrackedFrame {
                    frame: number,
                    time_s: time,
                    x_px: c[0],
                    y_px: c[1],
                    x_m: lab[0],
                    z_m: lab[1],
                    marker_angle_rad: found.refined.marker_angle,
                    touches_edge: found.touches_edge,
                });
            }
            Err(why) => self.without(number, why),
        }
    }

    fn without(&mut self, number: u64, why: Absent) {
        self.out.frames_without += 1;
        if self.out.without_numbers.len() < 100 {
            self.out.without_numbers.push(number);
        }
        match self.out.without_reasons.iter_mut().find(|(a, _)| *a == why) {
            Some((_, n)) => *n += 1,
            None => self.out.without_reasons.push((why, 1)),
        }
    }

    /// Frames pushed so far.
    pub fn pushed(&self) -> usize {
        self.pushed
    }

    /// What tracking found.
    pub fn finish(mut self) -> Tracked {
        self.out.radius_px = (self.radius.1 > 0).then(|| self.radius.0 / self.radius.1 as Real);
        self.out.bit_depth = Some(depth_in_words(self.bits.0, self.bits.1, self.max_level));
        self.out.without_reasons.sort();
        self.out
    }
}

/// Track a film held decoded (tests, benchmarks): the background from frames spread over
/// it, then every frame at the clock's numbers and times.
pub fn track_levels(frames: &[Levels], numbers: &[u64], times: &[Real], g: &FilmGeometry) -> Tracked {
    let px = frames.first().map_or(1, |f| f.width as u64 * f.height as u64);
    let idx = crate::rigs::drop::tracking::background::sample_indices(frames.len(), px);
    let samples: Vec<Levels> = idx.iter().map(|&k| frames[k].clone()).collect();
    if samples.is_empty() {
        return Tracked::default();
    }
    let mut t = FilmTracker::new(&samples, g);
    for ((f, &n), &time) in frames.iter().zip(numbers).zip(times) {
        t.push(f, n, time);
    }
    t.finish()
}
