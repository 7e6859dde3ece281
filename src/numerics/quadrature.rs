//! Adaptive Gauss–Kronrod (7/15) quadrature.
//!
//! Used for works along arbitrary load paths and as the independent check of every
//! closed-form energy. Written here rather than taken from a crate because it is a
//! dozen lines, allocation-free on the common path and must be deterministic.

use crate::math::Real;

const XGK: [Real; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [Real; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const WG: [Real; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One 15-point Kronrod estimate of `∫_a^b f` with its error estimate |K15 − G7|.
fn kronrod15(f: &mut impl FnMut(Real) -> Real, a: Real, b: Real) -> (Real, Real) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let fc = f(c);
    let mut k = WGK[7] * fc;
    let mut g = WG[3] * fc;
    for j in 0..7 {
        let x = h * XGK[j];
        let s = f(c - x) + f(c + x);
        k += WGK[j] * s;
        if j % 2 == 1 {
            g += WG[j / 2] * s;
        }
    }
    (k * h, ((k - g) * h).abs())
}

/// Result of an adaptive quadrature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quadrature {
    /// The integral estimate.
    pub value: Real,
    /// Estimated absolute error.
    pub error: Real,
    /// Function evaluations used.
    pub evaluations: usize,
}

/// `∫_a^b f(x) dx` by adaptive bisection of Gauss–Kronrod 7/15 panels until the summed
/// error estimate is below `max(abs_tol, rel_tol·|I|)` (at most 2000 panels).
///
/// ```
/// use granulab::numerics::quadrature::integrate;
/// let q = integrate(|x| x * x.sqrt(), 0.0, 1.0, 1e-12, 0.0);
/// assert!((q.value - 0.4).abs() < 1e-12);
/// ```
pub fn integrate(mut f: impl FnMut(Real) -> Real, a: Real, b: Real, rel_tol: Real, abs_tol: Real) -> Quadrature {
    if a == b {
        return Quadrature {
            value: 0.0,
            error: 0.0,
            evaluations: 0,
        };
    }
    let mut panels: Vec<(Real, Real, Real, Real)> = Vec::with_capacity(64);
    let (v, e) = kronrod15(&mut f, a, b);
    panels.push((a, b, v, e));
    let mut evaluations = 15;
    loop {
        let total: Real = panels.iter().map(|p| p.2).sum();
        let error: Real = panels.iter().map(|p| p.3).sum();
        if error <= abs_tol.max(rel_tol * total.abs()) || panels.len() >= 2000 {
            return Quadrature {
                value: total,
                error,
                evaluations,
            };
        }
        // Split the panel with the largest error.
        let (worst, _) = panels
            .iter()
            .enumerate()
            .fold((0, -1.0), |acc, (i, p)| if p.3 > acc.1 { (i, p.3) } else { acc });
        let (pa, pb, _, _) = panels.swap_remove(worst);
        let m = 0.5 * (pa + pb);
        let (v1, e1) = kronrod15(&mut f, pa, m);
        let (v2, e2) = kronrod15(&mut f, m, pb);
        evaluations += 30;
        panels.push((pa, m, v1, e1));
        panels.push((m, pb, v2, e2));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_and_singular_integrands() {
        let q = integrate(|x| 3.0 * x * x, 0.0, 2.0, 1e-14, 0.0);
        assert!((q.value - 8.0).abs() < 1e-13);
        // integrable derivative singularity at 0 (like Hertz s^{3/2})
        let q = integrate(|x: Real| x.sqrt(), 0.0, 1.0, 1e-12, 0.0);
        assert!((q.value - 2.0 / 3.0).abs() < 1e-11, "{q:?}");
        let q = integrate(|x: Real| x.sin(), 0.0, std::f64::consts::PI, 1e-13, 0.0);
        assert!((q.value - 2.0).abs() < 1e-12);
    }
}
