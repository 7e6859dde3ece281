//! The scene without the granule: the per-pixel median of frames spread evenly over the
//! film (the granule, moving, covers a pixel in few of them; the plate, its lit edge, a
//! pedestal and fixed patterns are in all), and the sensor's noise σ from the differences
//! of successive samples (1.4826 × their median absolute value / √2: robust to the granule
//! and independent of any structure that stays still).

use super::levels::Levels;

/// Most frames sampled for the background.
pub const MAX_SAMPLES: usize = 15;
/// Most pixels held for the background, over all samples (32 MiB of levels).
pub const MAX_SAMPLE_PIXELS: u64 = 16 * 1024 * 1024;

/// The background model of a film.
#[derive(Clone, Debug, PartialEq)]
pub struct Background {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Level of each pixel without the granule.
    pub level: Vec<f32>,
    /// Standard deviation of the sensor noise, levels.
    pub noise: f32,
    /// Frames the model was taken from.
    pub samples: usize,
    /// Median level of the whole background (its pedestal), levels.
    pub pedestal: f32,
}

/// Indices of the frames to sample from a film of `n` frames of `pixels` each.
pub fn sample_indices(n: usize, pixels: u64) -> Vec<usize> {
    let cap = (MAX_SAMPLE_PIXELS / pixels.max(1)).max(1) as usize;
    let k = n.min(MAX_SAMPLES).min(cap).max(1);
    if k == 1 {
        return vec![0];
    }
    let mut v: Vec<usize> = (0..k).map(|i| (i * (n - 1) + (k - 1) / 2) / (k - 1)).collect();
    v.dedup();
    v
}

fn median(v: &mut [f32]) -> f32 {
    if v.is_empty() {
        return 0.0;
    }
    let mid = v.len() / 2;
    let (_, m, _) = v.select_nth_unstable_by(mid, f32::total_cmp);
    *m
}

impl Background {
    /// The model from frames of one size (at least one).
    pub fn from_samples(samples: &[Levels]) -> Background {
        let (w, h) = (samples[0].width, samples[0].height);
        let n = (w * h) as usize;
        let mut column = vec![0f32; samples.len()];
        let level: Vec<f32> = (0..n)
            .map(|k| {
                for (c, s) in column.iter_mut().zip(samples) {
                    *c = s.pixels[k] as f32;
                }
                median(&mut column)
            })
            .collect();
        let noise = if samples.len() >= 2 {
            temporal_noise(samples)
        } else {
            spatial_noise(&samples[0])
        };
        let mut all = level.clone();
        let pedestal = median(&mut all);
        Background {
            width: w,
            height: h,
            level,
            noise,
            samples: samples.len(),
            pedestal,
        }
    }
}

/// σ from successive samples' differences (at most 2^18 pixels of each pair).
fn temporal_noise(samples: &[Levels]) -> f32 {
    let n = samples[0].pixels.len();
    let step = (n / (1 << 18)).max(1);
    let mut d: Vec<f32> = samples
        .windows(2)
        .flat_map(|p| {
            (0..n)
                .step_by(step)
                .map(move |k| (p[1].pixels[k] as f32 - p[0].pixels[k] as f32).abs())
        })
        .collect();
    1.4826 * median(&mut d) / std::f32::consts::SQRT_2
}

/// σ from neighbouring pixels' differences in one frame (a film of one frame).
fn spatial_noise(s: &Levels) -> f32 {
    let w = s.width as usize;
    let mut d: Vec<f32> = s
        .pixels
        .chunks(w)
        .flat_map(|row| row.windows(2).map(|p| (p[1] as f32 - p[0] as f32).abs()))
        .collect();
    1.4826 * median(&mut d) / std::f32::consts::SQRT_2
}
