//! The unloading of a cycle fitted by a power law F = A·(s − s_p)^m (m free in [1, 3];
//! Hertzian unloading has m = 3/2, linear m = 1): the residual displacement s_p where the
//! force vanishes, and the unloading stiffness k_U at the start of the unloading.

use super::lm::{LmFit, levenberg_marquardt};
use crate::math::Real;

/// An unloading fit in units u = (s − s_lo)/L, φ = F/F_peak.
#[derive(Clone, Copy, Debug)]
pub struct UnloadingFit {
    /// [a, u_p, m].
    pub fit: LmFit<3>,
    /// L, m.
    pub length: Real,
    /// s_lo, m.
    pub origin: Real,
    /// F_peak, N.
    pub force: Real,
    /// u of the peak.
    pub u_peak: Real,
}

impl UnloadingFit {
    /// The residual displacement s_p, m, and its standard error.
    pub fn residual_displacement(&self) -> (Real, Real) {
        let g = [0.0, self.length, 0.0];
        (self.origin + self.fit.params[1] * self.length, self.fit.std_of(&g))
    }
    /// k_U, granule stiffness (twice the rig's slope dF/ds at the peak), N/m, and its
    /// standard error.
    pub fn stiffness(&self) -> (Real, Real) {
        let [a, up, m] = self.fit.params;
        let t = (self.u_peak - up).max(1e-12);
        let k = 2.0 * self.force / self.length;
        let v = a * m * t.powf(m - 1.0);
        let g = [
            k * m * t.powf(m - 1.0),
            -k * a * m * (m - 1.0) * t.powf(m - 2.0),
            k * a * t.powf(m - 1.0) * (1.0 + m * t.ln()),
        ];
        (k * v, self.fit.std_of(&g))
    }
}

/// Fit the unloading samples (s, F), the first at the peak. None if they hold no force.
pub fn fit_unloading(s: &[Real], f: &[Real]) -> Option<UnloadingFit> {
    let force = *f.first()?;
    let origin = s.iter().cloned().fold(Real::INFINITY, Real::min);
    let length = s[0] - origin;
    if !(force > 0.0 && length > 0.0 && s.len() >= 6) {
        return None;
    }
    let u: Vec<Real> = s.iter().map(|v| (v - origin) / length).collect();
    let phi: Vec<Real> = f.iter().map(|v| v / force).collect();
    let zero = phi.iter().position(|&p| p < 0.02).unwrap_or(phi.len() - 1);
    let up0 = u[zero].min(0.999);
    let mut p = [1.0 / (1.0 - up0).powf(1.5), up0, 1.5];
    if let Some(fit) = levenberg_marquardt(p, u.len(), 80, |i, q| {
        let m = q[2].clamp(1.0, 3.0);
        let t = u[i] - q[1];
        if t <= 0.0 {
            return (phi[i], [0.0; 3]);
        }
        let tm = t.powf(m);
        let model = q[0] * tm;
        (phi[i] - model, [tm, -q[0] * m * tm / t, model * t.ln()])
    }) {
        p = fit.params;
        if p[0] > 0.0 && (1.0..=3.0).contains(&p[2]) && p[1] < 1.0 {
            return Some(UnloadingFit {
                fit,
                length,
                origin,
                force,
                u_peak: 1.0,
            });
        }
    }
    None
}

/// The residual displacement s_p (m) and its standard error from Eq. 54's form through
/// the unloading samples (s, F), the first at the peak: F = A·[(s − s_p + b)^{3/2} −
/// b^{3/2}], the Hertz curve shifted by the plastic displacement already accumulated
/// (b ≥ 0; b = 0 is a Hertzian unloading).
pub fn residual_displacement(s: &[Real], f: &[Real]) -> Option<(Real, Real)> {
    let force = *f.first()?;
    let origin = s.iter().cloned().fold(Real::INFINITY, Real::min);
    let length = s[0] - origin;
    if !(force > 0.0 && length > 0.0 && s.len() >= 6) {
        return None;
    }
    let u: Vec<Real> = s.iter().map(|v| (v - origin) / length).collect();
    let phi: Vec<Real> = f.iter().map(|v| v / force).collect();
    let zero = phi.iter().position(|&p| p < 0.02).unwrap_or(phi.len() - 1);
    let up0 = u[zero].min(0.999);
    let b0 = 0.1 * (1.0 - up0);
    let a0 = 1.0 / ((1.0 - up0 + b0).powf(1.5) - b0.powf(1.5));
    let fit = levenberg_marquardt([a0, up0, b0], u.len(), 80, |i, q| {
        let b = q[2].max(0.0);
        let t = u[i] - q[1];
        if t <= 0.0 {
            return (phi[i], [0.0; 3]);
        }
        let (r, rb) = ((t + b).sqrt(), b.sqrt());
        let h = (t + b) * r - b * rb;
        (phi[i] - q[0] * h, [h, -1.5 * q[0] * r, 1.5 * q[0] * (r - rb)])
    })?;
    let [a, up, _] = fit.params;
    (a > 0.0 && up < 1.0).then(|| (origin + up * length, fit.std_of(&[0.0, length, 0.0])))
}
