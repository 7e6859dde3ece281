//! The noise of a sampled signal, robustly: 1.4826·MAD of the second differences / √6,
//! which a smooth curve sampled densely leaves to the noise alone (a reversal or a break
//! touches a few differences, which the median ignores).

use crate::math::Real;

/// The standard deviation of white noise on `y`.
pub fn noise_std(y: &[Real]) -> Real {
    if y.len() < 3 {
        return 0.0;
    }
    let mut d: Vec<Real> = y.windows(3).map(|w| (w[2] - 2.0 * w[1] + w[0]).abs()).collect();
    let mid = d.len() / 2;
    let (_, m, _) = d.select_nth_unstable_by(mid, |a, b| a.total_cmp(b));
    1.4826 * *m / 6f64.sqrt()
}
