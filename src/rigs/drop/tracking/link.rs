//! The granule from frame to frame: among a frame's regions the one of the granule's size
//! (the stated diameter, else the size tracked so far) and, once the track has begun,
//! the one nearest the position predicted from the last two frames, within a gate of
//! three radii plus two frame steps; a frame with no such region is a frame without the
//! granule, said so with the reason.

use super::background::Background;
use super::levels::Levels;
use super::mask::Mask;
use super::select::{Refined, Region, Scene, refine, regions};

/// Why a frame has no granule.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Absent {
    /// Nothing brighter than the background by the threshold (the granule has left the
    /// view, or is too dim).
    Nothing,
    /// Bright regions, none of the granule's size.
    WrongSize,
    /// Regions of its size, none near the predicted track.
    OffTrack,
}

impl Absent {
    /// The reason in words.
    pub fn words(self) -> &'static str {
        match self {
            Absent::Nothing => {
                "nothing brighter than the background by the threshold (the granule out of view or too dim)"
            }
            Absent::WrongSize => "bright regions, none of the granule's size",
            Absent::OffTrack => "regions of the granule's size, none near its predicted track",
        }
    }
}

/// The granule in a frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Found {
    /// Centre, radius and marker.
    pub refined: Refined,
    /// Whether it touches the frame's edge or a left-out rectangle (its centroid is then
    /// biased: not fitted).
    pub touches_edge: bool,
    /// Candidate regions in the frame (the granule and any other).
    pub regions: usize,
}

/// The state of the tracking over a film.
#[derive(Clone, Debug)]
pub struct Linker {
    /// The background.
    pub background: Background,
    /// The mask.
    pub mask: Mask,
    /// The granule's radius the stated diameter gives, px.
    pub expected_radius_px: Option<f64>,
    track: Vec<(f64, [f64; 2])>,
    areas: Vec<f64>,
}

impl Linker {
    /// A linker for a film with this background and mask.
    pub fn new(background: Background, mask: Mask, expected_radius_px: Option<f64>) -> Linker {
        Linker {
            background,
            mask,
            expected_radius_px,
            track: Vec::new(),
            areas: Vec::new(),
        }
    }

    /// The granule's expected area, px² (the stated size, else the median so far).
    fn expected_area(&self) -> Option<f64> {
        if let Some(r) = self.expected_radius_px {
            return Some(std::f64::consts::PI * r * r);
        }
        if self.areas.len() < 3 {
            return None;
        }
        let mut a = self.areas.clone();
        let mid = a.len() / 2;
        Some(*a.select_nth_unstable_by(mid, f64::total_cmp).1)
    }

    /// Where the track predicts the granule at `time` and the gate around it, px.
    fn prediction(&self, time: f64, frame_dt: f64) -> Option<([f64; 2], f64)> {
        let [.., (ta, a), (tb, b)] = self.track[..] else {
            return None;
        };
        if time - tb > 3.5 * frame_dt || tb <= ta {
            return None;
        }
        let s = (time - tb) / (tb - ta);
        let step = ((b[0] - a[0]).hypot(b[1] - a[1])) * s;
        let r = self.expected_area().map_or(10.0, |a| (a / std::f64::consts::PI).sqrt());
        let p = [b[0] + s * (b[0] - a[0]), b[1] + s * (b[1] - a[1])];
        Some((p, (3.0 * r).max(15.0) + 2.0 * step))
    }

    /// Find the granule in `frame` taken at `time` (frames `frame_dt` apart), s.
    pub fn find(&mut self, frame: &Levels, time: f64, frame_dt: f64) -> Result<Found, Absent> {
        let scene = Scene {
            frame,
            background: &self.background,
            mask: &self.mask,
        };
        let expected = self.expected_area();
        let min_area = expected.map_or(12.0, |a| (0.2 * a).max(4.0));
        let max_area = match expected {
            Some(a) => 4.0 * (a.sqrt() + 2.0 * std::f64::consts::PI.sqrt()).powi(2),
            None => 0.25 * (frame.width as f64 * frame.height as f64),
        };
        let (label, all) = regions(&scene, min_area);
        if all.is_empty() {
            return Err(Absent::Nothing);
        }
        let sized: Vec<(usize, &Region)> = all.iter().enumerate().filter(|(_, r)| r.area <= max_area).collect();
        if sized.is_empty() {
            return Err(Absent::WrongSize);
        }
        let d2 = |r: &Region, p: [f64; 2]| (r.centre[0] - p[0]).powi(2) + (r.centre[1] - p[1]).powi(2);
        let chosen = match self.prediction(time, frame_dt) {
            Some((p, gate)) => sized
                .iter()
                .filter(|(_, r)| d2(r, p) <= gate * gate)
                .min_by(|a, b| d2(a.1, p).total_cmp(&d2(b.1, p)))
                .ok_or(Absent::OffTrack)?,
            None => match expected {
                Some(a) => sized
                    .iter()
                    .min_by(|x, y| (x.1.area / a).ln().abs().total_cmp(&(y.1.area / a).ln().abs()))
                    .ok_or(Absent::WrongSize)?,
                None => sized
                    .iter()
                    .max_by(|x, y| x.1.weight.total_cmp(&y.1.weight))
                    .ok_or(Absent::WrongSize)?,
            },
        };
        let (id, reg) = (chosen.0 as u32 + 1, chosen.1);
        let refined = refine(&scene, &label, id, reg);
        self.track.push((time, refined.centre));
        if !reg.touches_edge {
            self.areas.push(reg.area);
        }
        Ok(Found {
            refined,
            touches_edge: reg.touches_edge,
            regions: all.len(),
        })
    }
}
