//! The travel time along a conservative power-law branch, in the quadrature's variable,
//! once for every branch of the same exponent.
//!
//! On a branch F = c x^n (x the travel from the branch's start) without gravity the
//! kinetic energy is ½m v² = E(1 − (x/x_m)^{n+1}), E = ½m v_m² its largest value (at the
//! contact start for loading, at separation for unloading). With x = x_m sin²φ,
//! dt/dφ = (2x_m/v_m)·σ_n(φ), σ_n(φ) = sinφ cosφ / √(1 − sin^{2(n+1)}φ), so the time from the
//! branch's start to φ is (2x_m/v_m)·τ_n(φ) with τ_n(φ) = ∫_0^φ σ_n: a function of n alone.
//! A curve of m intervals equally spaced in φ therefore needs τ_n at φ_j = jπ/(2m) once per
//! (n, m); each impact then scales it (one multiplication a point, nothing solved again).

use crate::math::{PI, Real};
use crate::numerics::quadrature::integrate;
use std::sync::{Arc, Mutex};

/// τ_n(φ_j)/τ_n(π/2) and sin²φ_j at φ_j = jπ/(2m), j = 0..=m.
#[derive(Debug)]
pub(super) struct BranchShape {
    /// The fraction of the branch's travel time spent up to φ_j (0 at j = 0, 1 at j = m).
    pub time_fraction: Vec<Real>,
    /// sin²φ_j: the fraction x/x_m of the branch's travel.
    pub sin2: Vec<Real>,
}

/// Relative tolerance of each interval's integral (the fractions are good to a few ulp).
const TOLERANCE: Real = 1e-15;

impl BranchShape {
    fn new(n: Real, m: usize) -> Self {
        let m = m.max(1);
        let phi = |j: usize| 0.5 * PI * j as Real / m as Real;
        // 1 − sin^{2(n+1)}φ as −expm1((n+1)·ln(1 − cos²φ)): no cancellation near π/2
        let sigma = |p: Real| {
            let (s, c) = p.sin_cos();
            let rest = -((n + 1.0) * (-c * c).ln_1p()).exp_m1();
            if rest > 0.0 {
                s * c / rest.sqrt()
            } else {
                1.0 / (n + 1.0).sqrt()
            }
        };
        let mut tau = Vec::with_capacity(m + 1);
        let (mut sum, mut carry) = (0.0, 0.0);
        tau.push(0.0);
        for j in 1..=m {
            // Kahan summation of the intervals' integrals
            let piece = integrate(sigma, phi(j - 1), phi(j), TOLERANCE, 0.0).value - carry;
            let next = sum + piece;
            carry = (next - sum) - piece;
            sum = next;
            tau.push(sum);
        }
        let total = sum;
        let time_fraction = tau.iter().map(|t| t / total).collect();
        let sin2 = (0..=m)
            .map(|j| if j == m { 1.0 } else { phi(j).sin().powi(2) })
            .collect();
        BranchShape { time_fraction, sin2 }
    }
}

/// Shapes kept for reuse (the last few (exponent, intervals) asked for).
const KEPT: usize = 16;

/// Shapes of more intervals than this are built for the call and not kept.
const LARGEST_KEPT: usize = 2048;

type Kept = Vec<((u64, usize), Arc<BranchShape>)>;

/// The shape of a power-law branch of exponent `n` on `m` intervals, built once and shared.
pub(super) fn branch_shape(n: Real, m: usize) -> Arc<BranchShape> {
    static CACHE: Mutex<Kept> = Mutex::new(Vec::new());
    if m > LARGEST_KEPT {
        return Arc::new(BranchShape::new(n, m));
    }
    let key = (n.to_bits(), m);
    let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, s)) = cache.iter().find(|(k, _)| *k == key) {
        return s.clone();
    }
    let shape = Arc::new(BranchShape::new(n, m));
    if cache.len() >= KEPT {
        cache.remove(0);
    }
    cache.push((key, shape.clone()));
    shape
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_branch_is_a_quarter_of_a_sine() {
        // n = 1: x = x_m sin(ωt), so t/t_branch = (2/π)·asin(x/x_m), x/x_m = sin²φ_j
        let s = branch_shape(1.0, 50);
        for (j, f) in s.time_fraction.iter().enumerate() {
            let x = (0.5 * PI * j as Real / 50.0).sin().powi(2);
            let expected = 2.0 / PI * x.min(1.0).asin();
            assert!((f - expected).abs() < 1e-14, "{j}: {f} vs {expected}");
        }
    }

    #[test]
    fn hertz_branch_fractions_follow_the_incomplete_beta_function() {
        // n = 3/2: t(x)/t_branch = ∫_0^{x/x_m} du/√(1 − u^{5/2}) over its value at 1, by
        // Simpson in u = w² (du/√(1 − u^{5/2}) = 2w dw/√(1 − w⁵), smooth below w = 1) with
        // 2·10⁵ intervals up to each point, over the whole by Euler's Beta function.
        let s = branch_shape(1.5, 10);
        let f = |w: f64| 2.0 * w / (1.0 - w.powi(5)).sqrt();
        let simpson = |b: f64| {
            let n = 200_000;
            let h = b / n as f64;
            let mut sum = f(0.0) + f(b);
            for i in 1..n {
                sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h);
            }
            sum * h / 3.0
        };
        // total: ∫_0^1 2w dw/√(1 − w⁵) = (2/5)B(2/5, 1/2)
        let total = 0.4 * beta(0.4, 0.5);
        for j in 1..10 {
            let w = s.sin2[j].sqrt();
            let expected = simpson(w) / total;
            assert!(
                (s.time_fraction[j] - expected).abs() < 1e-11,
                "{j}: {} vs {expected}",
                s.time_fraction[j]
            );
        }
        assert_eq!(s.time_fraction[10], 1.0);
    }

    /// B(a, b) = Γ(a)Γ(b)/Γ(a + b) by Lanczos' Γ (g = 7, 9 terms; 1e-15).
    fn beta(a: f64, b: f64) -> f64 {
        fn gamma(x: f64) -> f64 {
            const C: [f64; 9] = [
                0.999_999_999_999_809_9,
                676.520_368_121_885_1,
                -1_259.139_216_722_402_8,
                771.323_428_777_653_1,
                -176.615_029_162_140_6,
                12.507_343_278_686_905,
                -0.138_571_095_265_720_12,
                9.984_369_578_019_572e-6,
                1.505_632_735_149_311_6e-7,
            ];
            if x < 0.5 {
                return PI / ((PI * x).sin() * gamma(1.0 - x));
            }
            let x = x - 1.0;
            let t = x + 7.5;
            let sum = C[0] + (1..9).map(|i| C[i] / (x + i as f64)).sum::<f64>();
            (2.0 * PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * sum
        }
        gamma(a) * gamma(b) / gamma(a + b)
    }
}
