//! Which pixels may show the granule: those inside the region of interest, above the
//! plate's surface row (the plate, its lit edge and any reflection in it lie on or below
//! it) and outside the user's rectangles (a bracket, a scale, a second lamp).

/// A rectangle of pixels, columns x0..x1 and rows y0..y1 (x1, y1 excluded).
pub type Rect = [u32; 4];

/// The mask of a film.
#[derive(Clone, Debug, PartialEq)]
pub struct Mask {
    /// Frame width, px.
    pub width: u32,
    /// Frame height, px.
    pub height: u32,
    /// Whether each pixel may show the granule.
    pub allowed: Vec<bool>,
    /// Whether each pixel borders a left-out pixel other than the plate (a region touching
    /// one may be cut by it: its centroid is biased).
    pub border: Vec<bool>,
}

impl Mask {
    /// The mask of a `width` × `height` film: `roi` (None: the whole frame), the pixel rows
    /// whose top edge is at or below `plate_row` (px from the top) left out, and `rects`.
    pub fn new(width: u32, height: u32, roi: Option<Rect>, plate_row: Option<f64>, rects: &[Rect]) -> Mask {
        let (w, h) = (width as usize, height as usize);
        let inside = |r: &Rect, i: usize, j: usize| {
            (r[0] as usize..r[2] as usize).contains(&i) && (r[1] as usize..r[3] as usize).contains(&j)
        };
        let mut allowed = vec![true; w * h];
        let mut cut = vec![false; w * h];
        for j in 0..h {
            for i in 0..w {
                let out_roi = roi.is_some_and(|r| !inside(&r, i, j));
                let out_rect = rects.iter().any(|r| inside(r, i, j));
                let below = plate_row.is_some_and(|p| j as f64 >= p);
                allowed[j * w + i] = !(out_roi || out_rect || below);
                cut[j * w + i] = out_roi || out_rect;
            }
        }
        let mut border = vec![false; w * h];
        for j in 0..h {
            for i in 0..w {
                let k = j * w + i;
                border[k] = allowed[k]
                    && ((i > 0 && cut[k - 1])
                        || (i + 1 < w && cut[k + 1])
                        || (j > 0 && cut[k - w])
                        || (j + 1 < h && cut[k + w]));
            }
        }
        Mask {
            width,
            height,
            allowed,
            border,
        }
    }
}
