//! Special functions the rigs need: the error function and its inverse.

use crate::math::{PI, Real};

/// erf(x) by its Taylor series for |x| ≤ 3 (error below 1e-13 there) and the leading
/// terms of the asymptotic series of erfc beyond (error below 1e-6 at |x| = 3).
pub fn erf(x: Real) -> Real {
    let a = x.abs();
    let v = if a <= 3.0 {
        let mut term = a;
        let mut sum = a;
        let mut n = 0.0;
        while term.abs() > 1e-17 * sum.abs() && n < 200.0 {
            n += 1.0;
            term *= -a * a / n;
            sum += term / (2.0 * n + 1.0);
        }
        2.0 / PI.sqrt() * sum
    } else {
        let x2 = a * a;
        let series = 1.0 - 1.0 / (2.0 * x2) + 3.0 / (4.0 * x2 * x2) - 15.0 / (8.0 * x2 * x2 * x2);
        1.0 - (-x2).exp() / (a * PI.sqrt()) * series
    };
    v.copysign(x)
}

/// The inverse of erf on (−1, 1), by bisection to 1e-14.
pub fn erf_inv(y: Real) -> Real {
    if !(y > -1.0 && y < 1.0) {
        return if y >= 1.0 { Real::INFINITY } else { Real::NEG_INFINITY };
    }
    let (mut lo, mut hi) = (-6.0, 6.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if erf(mid) < y {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-14 {
            break;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erf_against_tabulated_values() {
        // Abramowitz & Stegun Table 7.1
        for (x, v) in [
            (0.5, 0.520_499_877_8),
            (1.0, 0.842_700_792_9),
            (2.0, 0.995_322_265_0),
            (3.0, 0.999_977_909_5),
        ] {
            assert!((erf(x) - v).abs() < 1e-9, "{x}");
            assert!((erf(-x) + v).abs() < 1e-9);
            assert!((erf_inv(v) - x).abs() < 1e-7, "{x}");
        }
    }
}
