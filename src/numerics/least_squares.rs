//! Linear least squares for polynomials in one variable, with the covariance of the
//! coefficients (the camera's trajectory fits).

use crate::math::Real;
use nalgebra::{DMatrix, DVector};

/// A fitted polynomial c0 + c1 t + c2 t² + … about the origin `t0`, with the covariance
/// of its coefficients from the residual variance.
#[derive(Clone, Debug, PartialEq)]
pub struct PolynomialFit {
    /// The abscissa the powers are taken about.
    pub t0: Real,
    /// Coefficients c0, c1, ….
    pub coefficients: Vec<Real>,
    /// Covariance of the coefficients: σ²(AᵀA)⁻¹ with σ² the residual variance.
    pub covariance: Vec<Vec<Real>>,
    /// Root-mean-square residual.
    pub rms_residual: Real,
}

impl PolynomialFit {
    /// Value at t.
    pub fn value(&self, t: Real) -> Real {
        let x = t - self.t0;
        self.coefficients.iter().rev().fold(0.0, |acc, c| acc * x + c)
    }

    /// Derivative at t.
    pub fn slope(&self, t: Real) -> Real {
        let x = t - self.t0;
        self.coefficients
            .iter()
            .enumerate()
            .skip(1)
            .rev()
            .fold(0.0, |acc, (k, c)| acc * x + k as Real * c)
    }

    /// Standard deviation of a linear functional Σ w_k c_k of the coefficients.
    pub fn std_of(&self, weights: &[Real]) -> Real {
        let mut var = 0.0;
        for (i, wi) in weights.iter().enumerate() {
            for (j, wj) in weights.iter().enumerate() {
                var += wi * wj * self.covariance[i][j];
            }
        }
        var.max(0.0).sqrt()
    }

    /// Standard deviation of the derivative at t.
    pub fn slope_std(&self, t: Real) -> Real {
        let x = t - self.t0;
        let w: Vec<Real> = (0..self.coefficients.len())
            .map(|k| if k == 0 { 0.0 } else { k as Real * x.powi(k as i32 - 1) })
            .collect();
        self.std_of(&w)
    }
}

/// Fit a polynomial of `degree` to (t, y) about `t0` by least squares (solved by SVD).
/// `None` with fewer points than coefficients + 1 (no residual to estimate the
/// uncertainty from), or a singular design.
pub fn fit_polynomial(t: &[Real], y: &[Real], degree: usize, t0: Real) -> Option<PolynomialFit> {
    let n = t.len().min(y.len());
    let p = degree + 1;
    if n < p + 1 {
        return None;
    }
    let a = DMatrix::from_fn(n, p, |i, k| (t[i] - t0).powi(k as i32));
    let b = DVector::from_iterator(n, y.iter().take(n).copied());
    let svd = a.clone().svd(true, true);
    let c = svd.solve(&b, 1e-14).ok()?;
    let r = &a * &c - &b;
    let dof = (n - p) as Real;
    let sigma2 = r.norm_squared() / dof;
    let ata = a.transpose() * &a;
    let inv = ata.try_inverse()?;
    let covariance = (0..p).map(|i| (0..p).map(|j| sigma2 * inv[(i, j)]).collect()).collect();
    Some(PolynomialFit {
        t0,
        coefficients: c.iter().copied().collect(),
        covariance,
        rms_residual: (r.norm_squared() / n as Real).sqrt(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quadratic_is_fitted_exactly_and_noise_gives_its_standard_error() {
        let t: Vec<Real> = (0..20).map(|i| i as Real * 0.01).collect();
        let y: Vec<Real> = t.iter().map(|t| 1.0 + 2.0 * t - 4.9 * t * t).collect();
        let f = fit_polynomial(&t, &y, 2, 0.1).unwrap();
        assert!((f.value(0.05) - (1.0 + 0.1 - 4.9 * 0.0025)).abs() < 1e-12);
        assert!((f.slope(0.05) - (2.0 - 9.8 * 0.05)).abs() < 1e-10);
        assert!(f.rms_residual < 1e-12);
        // a straight line with alternating ±1e-3 noise: σ of the slope
        // = σ/√(Σ(t − t̄)²) with σ² = Σr²/(n − 2)
        let y: Vec<Real> = t
            .iter()
            .enumerate()
            .map(|(i, t)| 3.0 * t + if i % 2 == 0 { 1e-3 } else { -1e-3 })
            .collect();
        let f = fit_polynomial(&t, &y, 1, 0.095).unwrap();
        let sxx: Real = t.iter().map(|t| (t - 0.095).powi(2)).sum();
        let r2: Real = t.iter().zip(&y).map(|(t, y)| (f.value(*t) - y).powi(2)).sum();
        let expect = (r2 / 18.0 / sxx).sqrt();
        assert!((f.slope_std(0.0) / expect - 1.0).abs() < 1e-9);
    }
}
