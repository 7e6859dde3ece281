//! The fits of a film's track on both sides of the impact at once, with the tracking
//! error's correlation from frame to frame taken into account.
//!
//! A tracked centre is off by the sensor's noise (independent from frame to frame) and by
//! errors of the pixel grid and the tracker that change slowly along the track (where the
//! centre falls within its pixel, which edge pixels pass the threshold): these are
//! correlated from frame to frame, the quadratic fits absorb part of them into the
//! velocity, and σ² from the residuals alone understates the velocities' error. Each axis
//! (x, z) is fitted with its own quadratic on each side, c₀ + c₁τ + c₂τ² (τ = t − t₀); the
//! noise's σ² of an axis is pooled over both sides (the residuals over its rows less six
//! coefficients; the axes differ: a still axis's error is constant and absorbed), and inflated by (1 + ρ)/(1 − ρ), the variance factor of an AR(1)
//! error of lag-one correlation ρ, ρ from the successive residuals (at most 9/11, a
//! tenfold inflation). The velocities' covariance is σ²(AᵀA)⁻¹ of the coefficients.

use crate::math::Real;
use nalgebra::{DMatrix, DVector};

/// Largest lag-one correlation of the residuals taken (a tenfold variance).
pub const MAX_CORRELATION: Real = 9.0 / 11.0;

/// One tracked centre on one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// 0 before the impact, 1 after it.
    pub side: usize,
    /// Time, s.
    pub t: Real,
    /// Position on the axis, m.
    pub value_m: Real,
}

/// The fit of both axes.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackFit {
    /// Polynomial coefficients about t₀ per axis (x, z) and side: c₀ (m), c₁ (m/s), c₂ (m/s²).
    pub coefficients: [[[Real; 3]; 2]; 2],
    /// Covariance of each axis's six polynomial coefficients (before, then after).
    pub covariance: [DMatrix<Real>; 2],
    /// The noise's standard deviation per axis (x, z), the correlation's inflation
    /// included, m.
    pub sigma_m: [Real; 2],
    /// RMS residual over both axes, m.
    pub rms_residual_m: Real,
    /// The larger axis's lag-one correlation of successive residuals (0 when negative).
    pub correlation: Real,
}

impl TrackFit {
    /// Velocity on `axis` on `side` at time t, m/s.
    pub fn velocity(&self, axis: usize, side: usize, t: Real, t0: Real) -> Real {
        let c = self.coefficients[axis][side];
        c[1] + 2.0 * c[2] * (t - t0)
    }

    /// Covariance of the velocity components u·v on side a at t_a and w·v on side b at
    /// t_b (u, w unit vectors in (x, z)), m²/s².
    pub fn velocity_cov(
        &self,
        (a, ta, u): (usize, Real, [Real; 2]),
        (b, tb, w): (usize, Real, [Real; 2]),
        t0: Real,
    ) -> Real {
        let g = |side: usize, t: Real| {
            let mut v = [0.0; 6];
            v[3 * side + 1] = 1.0;
            v[3 * side + 2] = 2.0 * (t - t0);
            v
        };
        let (ga, gb) = (g(a, ta), g(b, tb));
        (0..2)
            .map(|axis| {
                let c = &self.covariance[axis];
                let mut s = 0.0;
                for i in 0..6 {
                    for j in 0..6 {
                        s += ga[i] * c[(i, j)] * gb[j];
                    }
                }
                u[axis] * w[axis] * s
            })
            .sum()
    }

    /// Covariance of the downward accelerations' coefficient c₂ of z on `side`, (m/s²)².
    pub fn z_curvature_var(&self, side: usize) -> Real {
        self.covariance[1][(3 * side + 2, 3 * side + 2)]
    }
}

/// One axis's design: before's and after's quadratic columns, time scaled by `scale`, s.
fn design(samples: &[Sample], t0: Real, scale: Real) -> DMatrix<Real> {
    DMatrix::from_fn(samples.len(), 6, |i, k| {
        let s = &samples[i];
        if k / 3 == s.side {
            ((s.t - t0) / scale).powi((k % 3) as i32)
        } else {
            0.0
        }
    })
}

/// Fit both axes (samples of x, of z) about t₀. `None` when a side has too few frames for
/// its quadratic.
pub fn fit_track(axes: [&[Sample]; 2], t0: Real) -> Option<TrackFit> {
    for side in 0..2 {
        if axes.iter().any(|a| a.iter().filter(|s| s.side == side).count() < 3) {
            return None;
        }
    }
    let scale = axes
        .iter()
        .flat_map(|a| a.iter())
        .map(|s| (s.t - t0).abs())
        .fold(0.0, Real::max)
        .max(1e-12);
    let rows: usize = axes.iter().map(|a| a.len()).sum();
    let (mut rss_all, mut rho_max) = (0.0, 0.0);
    let mut solved = Vec::new();
    for a in axes {
        let m = design(a, t0, scale);
        let y = DVector::from_iterator(a.len(), a.iter().map(|s| s.value_m));
        let inv = (m.transpose() * &m).try_inverse()?;
        let c = &inv * (m.transpose() * &y);
        let r = &m * &c - y;
        let rss = r.norm_squared();
        // successive residuals of one side (the one pair across the sides' seam aside)
        let lag: Real = (1..a.len())
            .filter(|&i| a[i].side == a[i - 1].side)
            .map(|i| r[i] * r[i - 1])
            .sum();
        let rho = if rss > 0.0 {
            (lag / rss).clamp(0.0, MAX_CORRELATION)
        } else {
            0.0
        };
        let dof = a.len().saturating_sub(6).max(1) as Real;
        let s2 = (rss / dof).max(Real::MIN_POSITIVE) * (1.0 + rho) / (1.0 - rho);
        rss_all += rss;
        rho_max = Real::max(rho_max, rho);
        solved.push((c, inv, s2));
    }
    let unscale = |k: usize| scale.powi((k % 3) as i32);
    let mut coefficients = [[[0.0; 3]; 2]; 2];
    let mut covariance = [DMatrix::zeros(6, 6), DMatrix::zeros(6, 6)];
    for (axis, (c, inv, s2)) in solved.iter().enumerate() {
        for i in 0..6 {
            coefficients[axis][i / 3][i % 3] = c[i] / unscale(i);
            for j in 0..6 {
                covariance[axis][(i, j)] = s2 * inv[(i, j)] / (unscale(i) * unscale(j));
            }
        }
    }
    Some(TrackFit {
        coefficients,
        covariance,
        sigma_m: [solved[0].2.sqrt(), solved[1].2.sqrt()],
        rms_residual_m: (rss_all / rows as Real).sqrt(),
        correlation: rho_max,
    })
}
