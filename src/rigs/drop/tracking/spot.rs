//! Tracking a bright granule on a dark background in one frame: the (4-)connected bright
//! regions, the one that is the granule (nearest to the prediction from earlier frames,
//! else the brightest), and its centroid to a fraction of a pixel.
//!
//! The centroid is found in two passes: first with each pixel weighted by its grey level
//! up to half the peak (robust), then with the pixels well inside the granule weighted 1
//! (so that the darker marker does not pull the centroid) and the pixels of the edge
//! zone weighted by their grey level over the granule's level, i.e. by the fraction of
//! the pixel the granule covers (sub-pixel accuracy). The marker is found as the pixels
//! of the granule darker than 80 % of its peak; its angle about the centroid gives the
//! rotation.

use crate::math::Real;
use crate::rigs::drop::camera::GrayImage;

/// Pixels below this fraction of the peak are background.
pub const THRESHOLD: Real = 0.2;
/// Weights saturate at this fraction of the peak.
pub const SATURATION: Real = 0.5;
/// Pixels of the granule darker than this fraction of the peak are the marker.
pub const MARKER_LEVEL: Real = 0.8;

/// The granule found in a frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spot {
    /// Centroid (column, row) in frame coordinates (pixel centres at i + ½), px.
    pub centre: [Real; 2],
    /// Area above the threshold, px².
    pub area: Real,
    /// Angle of the marker about the centroid, counter-clockwise from +x with rows
    /// growing downwards (the lab's sense), rad.
    pub marker_angle: Option<Real>,
    /// Whether the region touches the edge of the frame (its centroid is then biased).
    pub touches_edge: bool,
    /// Bright regions in the frame (the granule and any other, e.g. a reflection).
    pub regions: usize,
}

/// Find the granule in an image (a whole frame or a region of one). `prediction` is the
/// expected centre (frame px) from earlier frames; `min_area` rejects specks.
pub fn locate(img: &GrayImage, prediction: Option<[Real; 2]>, min_area: Real) -> Option<Spot> {
    let peak = *img.pixels.iter().max()? as Real;
    if peak < 16.0 {
        return None;
    }
    // the threshold as a grey level: a pixel is bright when its level reaches it
    let threshold = (THRESHOLD * peak).ceil().min(255.0) as u8;
    let (w, h) = (img.width as usize, img.height as usize);
    let mut label = vec![0u32; w * h];
    let mut regions: Vec<Region> = Vec::new();
    let mut stack: Vec<(usize, usize)> = Vec::new();
    let inv_saturation = 1.0 / (SATURATION * peak);
    for start in 0..w * h {
        if label[start] != 0 || img.pixels[start] < threshold {
            continue;
        }
        let id = regions.len() as u32 + 1;
        let mut reg = Region::default();
        label[start] = id;
        stack.push((start % w, start / w));
        while let Some((i, j)) = stack.pop() {
            reg.add(img, i, j, inv_saturation);
            // 4-connected: a disc, blurred or not, is 4-connected
            let k = j * w + i;
            let mut visit = |nk: usize, ni: usize, nj: usize| {
                if label[nk] == 0 && img.pixels[nk] >= threshold {
                    label[nk] = id;
                    stack.push((ni, nj));
                }
            };
            if i > 0 {
                visit(k - 1, i - 1, j);
            }
            if i + 1 < w {
                visit(k + 1, i + 1, j);
            }
            if j > 0 {
                visit(k - w, i, j - 1);
            }
            if j + 1 < h {
                visit(k + w, i, j + 1);
            }
        }
        regions.push(reg);
    }
    let count = regions.iter().filter(|r| r.area >= min_area).count();
    let candidates = regions.iter().enumerate().filter(|(_, r)| r.area >= min_area);
    let chosen = match prediction {
        Some(p) => candidates.min_by(|a, b| {
            let da = dist2(a.1.centre(img), p);
            let db = dist2(b.1.centre(img), p);
            da.total_cmp(&db)
        }),
        None => candidates.max_by(|a, b| a.1.weight.total_cmp(&b.1.weight)),
    }?;
    let (id, reg) = (chosen.0 as u32 + 1, chosen.1);
    let centre = refine(img, &label, id, reg.centre(img), reg.area, peak);
    Some(Spot {
        centre,
        area: reg.area,
        marker_angle: marker_angle(img, &label, id, centre, reg.area, peak),
        touches_edge: reg.touches_edge(img),
        regions: count,
    })
}

fn dist2(a: [Real; 2], b: [Real; 2]) -> Real {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

#[derive(Default)]
struct Region {
    area: Real,
    weight: Real,
    sum_i: Real,
    sum_j: Real,
    min: [usize; 2],
    max: [usize; 2],
}

impl Region {
    fn add(&mut self, img: &GrayImage, i: usize, j: usize, inv_saturation: Real) {
        let v = img.pixels[j * img.width as usize + i] as Real;
        let w = (v * inv_saturation).min(1.0);
        if self.area == 0.0 {
            self.min = [i, j];
            self.max = [i, j];
        }
        self.area += 1.0;
        self.weight += w;
        self.sum_i += w * (i as Real + 0.5);
        self.sum_j += w * (j as Real + 0.5);
        self.min = [self.min[0].min(i), self.min[1].min(j)];
        self.max = [self.max[0].max(i), self.max[1].max(j)];
    }
    fn centre(&self, img: &GrayImage) -> [Real; 2] {
        [
            img.x0 as Real + self.sum_i / self.weight,
            img.y0 as Real + self.sum_j / self.weight,
        ]
    }
    fn touches_edge(&self, img: &GrayImage) -> bool {
        let (x0, y0) = (img.x0 as usize, img.y0 as usize);
        x0 + self.min[0] == 0
            || y0 + self.min[1] == 0
            || x0 + self.max[0] + 1 >= img.frame_width as usize
            || y0 + self.max[1] + 1 >= img.frame_height as usize
    }
}

/// The second pass of the centroid: interior pixels weighted 1, the edge zone (within
/// 1.5 px of the radius from the area) by grey level over the granule's level (the
/// median of the interior).
fn refine(img: &GrayImage, label: &[u32], id: u32, first: [Real; 2], area: Real, peak: Real) -> [Real; 2] {
    let r = (area / crate::math::PI).sqrt();
    let w = img.width as usize;
    let h = img.height as usize;
    let pos = |i: usize, j: usize| (img.x0 as Real + i as Real + 0.5, img.y0 as Real + j as Real + 0.5);
    // the granule's level: the median of the pixels within half its radius (a histogram)
    let mut histogram = [0u32; 256];
    let mut count = 0u32;
    let half = 0.5 * r;
    let (ci, cj) = (first[0] - img.x0 as Real, first[1] - img.y0 as Real);
    let (hi0, hi1) = (
        (ci - half).floor().max(0.0) as usize,
        ((ci + half).ceil().max(0.0) as usize).min(w),
    );
    let (hj0, hj1) = (
        (cj - half).floor().max(0.0) as usize,
        ((cj + half).ceil().max(0.0) as usize).min(h),
    );
    for j in hj0..hj1 {
        for i in hi0..hi1 {
            let k = j * w + i;
            let (x, y) = pos(i, j);
            if label[k] == id
                && (x - first[0]).powi(2) + (y - first[1]).powi(2) < half * half
                && img.pixels[k] as Real >= MARKER_LEVEL * peak
            {
                histogram[img.pixels[k] as usize] += 1;
                count += 1;
            }
        }
    }
    if count == 0 || r < 3.0 {
        return first;
    }
    let mut seen = 0;
    let level = histogram
        .iter()
        .position(|n| {
            seen += n;
            2 * seen > count
        })
        .unwrap_or(255) as Real;
    // the edge zone reaches past the thresholded region: scan the box around it
    let reach = r + 2.0;
    let (i0, i1) = (
        ((first[0] - reach - img.x0 as Real).floor().max(0.0)) as usize,
        ((first[0] + reach - img.x0 as Real).ceil().min(w as Real)) as usize,
    );
    let (j0, j1) = (
        ((first[1] - reach - img.y0 as Real).floor().max(0.0)) as usize,
        ((first[1] + reach - img.y0 as Real).ceil().min(h as Real)) as usize,
    );
    let (mut sw, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for j in j0..j1 {
        for i in i0..i1 {
            let k = j * w + i;
            if label[k] != id && label[k] != 0 {
                continue;
            }
            let (x, y) = pos(i, j);
            let d2 = (x - first[0]).powi(2) + (y - first[1]).powi(2);
            let wt = if r > 1.5 && d2 < (r - 1.5) * (r - 1.5) {
                1.0
            } else if d2 < (r + 1.5) * (r + 1.5) {
                let v = img.pixels[k] as Real;
                if v < 0.5 * THRESHOLD * peak {
                    0.0
                } else {
                    (v / level).min(1.0)
                }
            } else {
                0.0
            };
            sw += wt;
            sx += wt * x;
            sy += wt * y;
        }
    }
    if sw > 0.0 { [sx / sw, sy / sw] } else { first }
}

/// The marker's angle: the centroid of the region's pixels darker than MARKER_LEVEL of
/// the peak inside 80 % of the granule's radius.
fn marker_angle(img: &GrayImage, label: &[u32], id: u32, centre: [Real; 2], area: Real, peak: Real) -> Option<Real> {
    let r = (area / crate::math::PI).sqrt();
    let w = img.width as usize;
    let (mut count, mut n, mut si, mut sj) = (0usize, 0.0, 0.0, 0.0);
    let h = img.height as usize;
    for j in 0..h {
        let y = img.y0 as Real + j as Real + 0.5;
        if (y - centre[1]).abs() >= 0.8 * r {
            continue;
        }
        for i in 0..w {
            let k = j * w + i;
            if label[k] != id {
                continue;
            }
            let v = img.pixels[k] as Real;
            let x = img.x0 as Real + i as Real + 0.5;
            if v < MARKER_LEVEL * peak && (x - centre[0]).powi(2) + (y - centre[1]).powi(2) < 0.64 * r * r {
                let wt = MARKER_LEVEL * peak - v;
                count += 1;
                n += wt;
                si += wt * x;
                sj += wt * y;
            }
        }
    }
    if count < 3 || n <= 0.0 {
        return None;
    }
    let (mx, my) = (si / n, sj / n);
    Some((-(my - centre[1])).atan2(mx - centre[0]))
}
