//! Breakage: a fall of the force while the punch still advances (during a loading run),
//! never the force falling on an unload.

use crate::math::Real;

/// The fall that counts as a break, as a fraction of the loading run's running peak.
pub const BREAK_DROP: Real = 0.5;

/// The first break in the loading run `range` of (s, F): (index of the peak before the
/// fall, index of the fall). A peak within `floor` N of zero never breaks.
pub fn find_break(s: &[Real], f: &[Real], range: std::ops::Range<usize>, floor: Real) -> Option<(usize, usize)> {
    let mut peak = range.start;
    for i in range {
        if f[i] > f[peak] {
            peak = i;
        } else if f[peak] > floor && f[i] < (1.0 - BREAK_DROP) * f[peak] && s[i] >= s[peak] {
            return Some((peak, i));
        }
    }
    None
}
