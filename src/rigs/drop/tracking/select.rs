//! The regions of a frame brighter than the background by the threshold, and the
//! granule's centroid to a fraction of a pixel.
//!
//! A pixel is foreground when its level exceeds the background's by the threshold,
//! [`THRESHOLD_SIGMAS`] times the noise (at least [`THRESHOLD_FLOOR`] levels): the
//! threshold follows the film's noise, not its brightest pixel, so a dim granule on a
//! bright plate is found and an empty frame yields only specks. The foreground's
//! 4-connected regions are the candidates. The chosen one's centroid is refined as for the
//! rig's frames: pixels well inside weighted 1, the edge zone (within 1.5 px of the radius)
//! by its excess over the background relative to the granule's (the fraction of the pixel
//! the granule covers); that sum of coverages is also the granule's area, whence its
//! radius. The marker is the region's pixels darker than 80 % of the granule's excess.

use super::background::Background;
use super::levels::Levels;
use super::mask::Mask;

/// The threshold in units of the background's noise σ.
pub const THRESHOLD_SIGMAS: f32 = 5.0;
/// The least threshold, levels (a noise-free film).
pub const THRESHOLD_FLOOR: f32 = 3.0;

/// A frame against its background and mask.
pub struct Scene<'a> {
    /// The frame.
    pub frame: &'a Levels,
    /// The background.
    pub background: &'a Background,
    /// The mask.
    pub mask: &'a Mask,
}

impl Scene<'_> {
    /// The threshold above the background, levels.
    pub fn threshold(&self) -> f32 {
        (THRESHOLD_SIGMAS * self.background.noise).max(THRESHOLD_FLOOR)
    }
    fn excess(&self, k: usize) -> f32 {
        self.frame.pixels[k] as f32 - self.background.level[k]
    }
}

/// A candidate region.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Region {
    /// Pixels above the threshold.
    pub area: f64,
    /// Sum of their excess over the background, levels.
    pub weight: f64,
    /// Excess-weighted centroid (column, row), px.
    pub centre: [f64; 2],
    /// Largest excess, levels.
    pub peak: f32,
    /// Whether it touches the frame's edge or a left-out rectangle.
    pub touches_edge: bool,
}

/// The foreground's regions (label per pixel, 0 for none) of at least `min_area` px.
pub fn regions(scene: &Scene, min_area: f64) -> (Vec<u32>, Vec<Region>) {
    let (w, h) = (scene.frame.width as usize, scene.frame.height as usize);
    let t = scene.threshold();
    let fg = |k: usize| scene.mask.allowed[k] && scene.excess(k) > t;
    let mut label = vec![0u32; w * h];
    let mut out = Vec::new();
    let mut stack = Vec::new();
    let mut members = Vec::new();
    for start in 0..w * h {
        if label[start] != 0 || !fg(start) {
            continue;
        }
        let id = out.len() as u32 + 1;
        label[start] = id;
        stack.push(start);
        members.clear();
        let mut reg = Region::default();
        let (mut si, mut sj) = (0.0, 0.0);
        while let Some(k) = stack.pop() {
            members.push(k);
            let (i, j) = (k % w, k / w);
            let v = scene.excess(k) as f64;
            reg.area += 1.0;
            reg.weight += v;
            si += v * (i as f64 + 0.5);
            sj += v * (j as f64 + 0.5);
            reg.peak = reg.peak.max(v as f32);
            reg.touches_edge |= i == 0 || j == 0 || i + 1 == w || j + 1 == h || scene.mask.border[k];
            let mut visit = |nk: usize| {
                if label[nk] == 0 && fg(nk) {
                    label[nk] = id;
                    stack.push(nk);
                }
            };
            if i > 0 {
                visit(k - 1);
            }
            if i + 1 < w {
                visit(k + 1);
            }
            if j > 0 {
                visit(k - w);
            }
            if j + 1 < h {
                visit(k + w);
            }
        }
        if reg.area < min_area {
            for &k in &members {
                label[k] = u32::MAX;
            }
            continue;
        }
        reg.centre = [si / reg.weight, sj / reg.weight];
        out.push(reg);
    }
    (label, out)
}

/// The granule's refined centre, radius and marker angle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refined {
    /// Centre (column, row), px.
    pub centre: [f64; 2],
    /// Radius from the summed coverage, px.
    pub radius_px: f64,
    /// The granule's excess over the background, levels.
    pub level: f32,
    /// Angle of the marker about the centre (counter-clockwise, rows down), rad.
    pub marker_angle: Option<f64>,
}

/// Refine region `id` (1-based) of `regions`.
pub fn refine(scene: &Scene, label: &[u32], id: u32, reg: &Region) -> Refined {
    let w = scene.frame.width as usize;
    let h = scene.frame.height as usize;
    let r = (reg.area / std::f64::consts::PI).sqrt();
    let first = reg.centre;
    let level = granule_level(scene, label, id, first, r, reg.peak);
    // a shaded granule is darker at its rim: the edge zone's coverage is its excess over
    // the rim's, the level of the ring just inside the edge zone
    let level = rim_level(scene, label, id, first, r).map_or(level, |rim| rim.min(level));
    let floor = 2.0 * scene.background.noise;
    let reach = r + 2.0;
    let (i0, i1) = (
        (first[0] - reach).floor().max(0.0) as usize,
        ((first[0] + reach).ceil().max(0.0) as usize).min(w),
    );
    let (j0, j1) = (
        (first[1] - reach).floor().max(0.0) as usize,
        ((first[1] + reach).ceil().max(0.0) as usize).min(h),
    );
    let (mut sw, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for j in j0..j1 {
        for i in i0..i1 {
            let k = j * w + i;
            if (label[k] != id && label[k] != 0) || !scene.mask.allowed[k] {
                continue;
            }
            let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
            let d2 = (x - first[0]).powi(2) + (y - first[1]).powi(2);
            let wt = if r > 1.5 && d2 < (r - 1.5).powi(2) && label[k] == id {
                1.0
            } else if d2 < (r + 1.5).powi(2) {
                let v = scene.excess(k);
                if v < floor { 0.0 } else { (v / level).min(1.0) as f64 }
            } else {
                0.0
            };
            sw += wt;
            sx += wt * x;
            sy += wt * y;
        }
    }
    let centre = if sw > 0.0 && r >= 3.0 {
        [sx / sw, sy / sw]
    } else {
        first
    };
    let radius_px = if sw > 0.0 {
        (sw / std::f64::consts::PI).sqrt()
    } else {
        r
    };
    Refined {
        centre,
        radius_px,
        level,
        marker_angle: marker(scene, label, id, centre, radius_px, level),
    }
}

/// The granule's excess: the median over its pixels within half its radius that are
/// brighter than 80 % of the peak (the marker left out).
fn granule_level(scene: &Scene, label: &[u32], id: u32, c: [f64; 2], r: f64, peak: f32) -> f32 {
    let w = scene.frame.width as usize;
    let h = scene.frame.height as usize;
    let half = 0.5 * r;
    let mut v = Vec::new();
    let (i0, i1) = (
        (c[0] - half).floor().max(0.0) as usize,
        ((c[0] + half).ceil().max(0.0) as usize).min(w),
    );
    let (j0, j1) = (
        (c[1] - half).floor().max(0.0) as usize,
        ((c[1] + half).ceil().max(0.0) as usize).min(h),
    );
    for j in j0..j1 {
        for i in i0..i1 {
            let k = j * w + i;
            let d2 = (i as f64 + 0.5 - c[0]).powi(2) + (j as f64 + 0.5 - c[1]).powi(2);
            let e = scene.excess(k);
            if label[k] == id && d2 < half * half && e >= 0.8 * peak {
                v.push(e);
            }
        }
    }
    if v.is_empty() {
        return peak;
    }
    let mid = v.len() / 2;
    *v.select_nth_unstable_by(mid, f32::total_cmp).1
}

/// The median excess of the region's pixels between 3 and 1.5 px inside its radius
/// (radii of at least 5 px).
fn rim_level(scene: &Scene, label: &[u32], id: u32, c: [f64; 2], r: f64) -> Option<f32> {
    if r < 5.0 {
        return None;
    }
    let w = scene.frame.width as usize;
    let h = scene.frame.height as usize;
    let (i0, i1) = (
        (c[0] - r).floor().max(0.0) as usize,
        ((c[0] + r).ceil().max(0.0) as usize).min(w),
    );
    let (j0, j1) = (
        (c[1] - r).floor().max(0.0) as usize,
        ((c[1] + r).ceil().max(0.0) as usize).min(h),
    );
    let mut v = Vec::new();
    for j in j0..j1 {
        for i in i0..i1 {
            let k = j * w + i;
            let d = (i as f64 + 0.5 - c[0]).hypot(j as f64 + 0.5 - c[1]);
            if label[k] == id && d >= r - 3.0 && d < r - 1.5 {
                v.push(scene.excess(k));
            }
        }
    }
    if v.len() < 8 {
        return None;
    }
    let mid = v.len() / 2;
    Some(*v.select_nth_unstable_by(mid, f32::total_cmp).1)
}

/// The marker's angle: the region's pixels darker than 80 % of the granule's excess
/// within 80 % of its radius, weighted by how much darker.
fn marker(scene: &Scene, label: &[u32], id: u32, c: [f64; 2], r: f64, level: f32) -> Option<f64> {
    let w = scene.frame.width as usize;
    let h = scene.frame.height as usize;
    let reach = 0.8 * r;
    let (i0, i1) = (
        (c[0] - reach).floor().max(0.0) as usize,
        ((c[0] + reach).ceil().max(0.0) as usize).min(w),
    );
    let (j0, j1) = (
        (c[1] - reach).floor().max(0.0) as usize,
        ((c[1] + reach).ceil().max(0.0) as usize).min(h),
    );
    let (mut count, mut n, mut sx, mut sy) = (0usize, 0.0, 0.0, 0.0);
    for j in j0..j1 {
        for i in i0..i1 {
            let k = j * w + i;
            let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
            let e = scene.excess(k);
            if label[k] == id && (x - c[0]).powi(2) + (y - c[1]).powi(2) < reach * reach && e < 0.8 * level {
                let wt = (0.8 * level - e) as f64;
                count += 1;
                n += wt;
                sx += wt * x;
                sy += wt * y;
            }
        }
    }
    if count < 3 || n <= 0.0 {
        return None;
    }
    Some((-(sy / n - c[1])).atan2(sx / n - c[0]))
}
