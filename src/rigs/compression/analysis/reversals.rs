//! Loading and unloading runs of a curve: the displacement's reversals found with a
//! hysteresis, so that noise (a few nm) cannot make a phantom cycle: a reversal counts
//! only when the displacement comes back by more than the hysteresis from its extreme.

use crate::math::Real;

/// The hysteresis in noise standard deviations of the displacement.
pub const HYSTERESIS_SIGMAS: Real = 10.0;

/// Its floor, as a fraction of the displacement's range.
pub const HYSTERESIS_FLOOR: Real = 1e-4;

/// The hysteresis of `s` with displacement noise `sigma`, m.
pub fn hysteresis(s: &[Real], sigma: Real) -> Real {
    let (lo, hi) = s
        .iter()
        .fold((Real::INFINITY, Real::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    (HYSTERESIS_SIGMAS * sigma).max(HYSTERESIS_FLOOR * (hi - lo))
}

/// The indices of the turning points: maxima and minima alternating, the first a
/// maximum (the curve starts loading), the last the final extreme.
pub fn turning_points(s: &[Real], h: Real) -> Vec<usize> {
    let mut out = Vec::new();
    let (mut ext, mut up) = (0, true);
    for i in 1..s.len() {
        if up {
            if s[i] > s[ext] {
                ext = i;
            } else if s[ext] - s[i] > h {
                out.push(ext);
                (ext, up) = (i, false);
            }
        } else if s[i] < s[ext] {
            ext = i;
        } else if s[i] - s[ext] > h {
            out.push(ext);
            (ext, up) = (i, true);
        }
    }
    out.push(ext);
    out
}
