//! A small Levenberg–Marquardt least-squares solver for the analysis's few-parameter
//! models, with the heteroscedasticity-robust (sandwich) covariance of the parameters.

use crate::math::Real;

/// A converged fit of `P` parameters.
#[derive(Clone, Copy, Debug)]
pub struct LmFit<const P: usize> {
    /// The parameters.
    pub params: [Real; P],
    /// Their covariance: A⁻¹ (Σ rᵢ² JᵢᵀJᵢ) A⁻¹ · n/(n − P), A = JᵀJ.
    pub cov: [[Real; P]; P],
    /// Sum of squared residuals.
    pub sse: Real,
}

impl<const P: usize> LmFit<P> {
    /// The standard error of a linear combination `g · params` (delta method).
    pub fn std_of(&self, g: &[Real; P]) -> Real {
        let mut v = 0.0;
        for i in 0..P {
            for j in 0..P {
                v += g[i] * self.cov[i][j] * g[j];
            }
        }
        v.max(0.0).sqrt()
    }
}

type Mat<const P: usize> = [[Real; P]; P];

/// Solve `a x = b` by Gauss–Jordan elimination with partial pivoting; None if singular.
fn solve<const P: usize>(mut a: Mat<P>, mut b: [Real; P]) -> Option<[Real; P]> {
    for col in 0..P {
        let piv = (col..P).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < 1e-300 || !a[piv][col].is_finite() {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        for r in 0..P {
            if r != col {
                let m = a[r][col] / a[col][col];
                let pivot_row = a[col];
                for (x, p) in a[r].iter_mut().zip(pivot_row).skip(col) {
                    *x -= m * p;
                }
                b[r] -= m * b[col];
            }
        }
    }
    Some(std::array::from_fn(|i| b[i] / a[i][i]))
}

/// The inverse, column by column.
fn inverse<const P: usize>(a: &Mat<P>) -> Option<Mat<P>> {
    let mut cols = [[0.0; P]; P];
    for (j, col) in cols.iter_mut().enumerate() {
        *col = solve(*a, std::array::from_fn(|i| if i == j { 1.0 } else { 0.0 }))?;
    }
    Some(std::array::from_fn(|i| std::array::from_fn(|j| cols[j][i])))
}

fn product<const P: usize>(a: &Mat<P>, b: &Mat<P>) -> Mat<P> {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..P).map(|k| a[i][k] * b[k][j]).sum()))
}

/// Sum of squared residuals, JᵀJ, Jᵀr and the sandwich's meat Σ rᵢ² JᵢᵀJᵢ of the model
/// at `p`. `eval(i, p)` gives sample i's residual (data − model) and the model's gradient.
fn normal<const P: usize>(
    n: usize,
    p: &[Real; P],
    eval: &mut impl FnMut(usize, &[Real; P]) -> (Real, [Real; P]),
) -> (Real, Mat<P>, [Real; P], Mat<P>) {
    let (mut a, mut meat, mut g, mut sse) = ([[0.0; P]; P], [[0.0; P]; P], [0.0; P], 0.0);
    for i in 0..n {
        let (r, j) = eval(i, p);
        sse += r * r;
        for u in 0..P {
            g[u] += j[u] * r;
            for v in u..P {
                a[u][v] += j[u] * j[v];
                meat[u][v] += j[u] * j[v] * r * r;
            }
        }
    }
    for u in 0..P {
        for v in 0..u {
            a[u][v] = a[v][u];
            meat[u][v] = meat[v][u];
        }
    }
    (sse, a, g, meat)
}

/// Minimise Σ rᵢ² over `n` samples from `x0`, at most `max_iter` accepted or rejected
/// steps. None when the normal matrix is singular at the end or the sums are not finite.
pub fn levenberg_marquardt<const P: usize>(
    x0: [Real; P],
    n: usize,
    max_iter: usize,
    mut eval: impl FnMut(usize, &[Real; P]) -> (Real, [Real; P]),
) -> Option<LmFit<P>> {
    let mut p = x0;
    let (mut sse, mut a, mut g, mut meat) = normal(n, &p, &mut eval);
    if !sse.is_finite() {
        return None;
    }
    let mut lambda = 1e-3;
    for _ in 0..max_iter {
        let mut damped = a;
        for k in 0..P {
            damped[k][k] += lambda * a[k][k].max(1e-300);
        }
        let Some(step) = solve(damped, g) else { break };
        let trial: [Real; P] = std::array::from_fn(|k| p[k] + step[k]);
        let (s2, a2, g2, m2) = normal(n, &trial, &mut eval);
        if s2.is_finite() && s2 <= sse {
            let small = sse - s2 <= 1e-12 * sse.max(1e-300);
            (p, sse, a, g, meat) = (trial, s2, a2, g2, m2);
            lambda = (lambda * 0.3).max(1e-12);
            if small {
                break;
            }
        } else {
            lambda *= 10.0;
            if lambda > 1e12 {
                break;
            }
        }
    }
    let inv = inverse(&a)?;
    let scale = n as Real / (n.saturating_sub(P).max(1)) as Real;
    let mut cov = product(&product(&inv, &meat), &inv);
    for row in cov.iter_mut() {
        for v in row.iter_mut() {
            *v *= scale;
        }
    }
    cov.iter()
        .flatten()
        .all(|v| v.is_finite())
        .then_some(LmFit { params: p, cov, sse })
}
