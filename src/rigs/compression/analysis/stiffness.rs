//! k_el-pl of Table 3 from the loading samples alone: twice the slope at 0.98 of the
//! largest force of the first loading, from a quadratic through the loading samples at
//! 0.94–1.0 of it (an unload never enters).

use crate::math::Real;
use crate::numerics::least_squares::fit_polynomial;

/// The band of the fit, fractions of the largest force.
pub const BAND: (Real, Real) = (0.94, 1.0);

/// (k_el-pl, its standard error, displacement at 0.98 F_top) from loading samples (s, F)
/// up to the largest force, or None with fewer than 5 samples in the band.
pub fn elastic_plastic_stiffness(s: &[Real], f: &[Real]) -> Option<(Real, Real, Real)> {
    let top = f.iter().cloned().fold(0.0, Real::max);
    let (x, y): (Vec<Real>, Vec<Real>) = s
        .iter()
        .zip(f)
        .filter(|(_, fi)| **fi >= BAND.0 * top && **fi <= BAND.1 * top)
        .map(|(a, b)| (*a, *b))
        .unzip();
    if x.len() < 5 {
        return None;
    }
    let at = s[f.iter().position(|&fi| fi >= 0.98 * top)?];
    let fit = fit_polynomial(&x, &y, 2, at)?;
    Some((2.0 * fit.slope(at), 2.0 * fit.slope_std(at), at))
}
