//! Gauss–Legendre rules of any order, computed once (Newton on the Legendre
//! polynomials, nodes to machine precision) and cached.

use crate::math::{PI, Real};
use std::sync::OnceLock;

/// Nodes and weights of the n-point rule on [-1, 1] (nodes ascending).
#[derive(Clone, Debug)]
pub struct Rule {
    /// Nodes.
    pub nodes: Vec<Real>,
    /// Weights.
    pub weights: Vec<Real>,
}

impl Rule {
    /// The n-point rule (n ≥ 1).
    pub fn new(n: usize) -> Rule {
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            // Tricomi's initial guess, then Newton.
            let mut x = (PI * (i as Real + 0.75) / (n as Real + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (p, d) = legendre(n, x);
                dp = d;
                let dx = p / d;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let (_, d) = legendre(n, x);
            dp = if d != 0.0 { d } else { dp };
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            nodes[i] = -x;
            nodes[n - 1 - i] = x;
            weights[i] = w;
            weights[n - 1 - i] = w;
        }
        Rule { nodes, weights }
    }

    /// ∫_a^b f by this rule.
    #[inline]
    pub fn integrate(&self, mut f: impl FnMut(Real) -> Real, a: Real, b: Real) -> Real {
        let c = 0.5 * (a + b);
        let h = 0.5 * (b - a);
        let mut sum = 0.0;
        for (x, w) in self.nodes.iter().zip(&self.weights) {
            sum += w * f(c + h * x);
        }
        sum * h
    }
}

/// P_n(x) and P_n'(x).
fn legendre(n: usize, x: Real) -> (Real, Real) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as Real;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let n = n as Real;
    (p1, n * (x * p1 - p0) / (x * x - 1.0))
}

/// The n-point rule mapped to φ ∈ [0, π/2]: (sin φ_i, cos φ_i, w_i) with the weights
/// scaled to the interval, cached (the energy_quadrature method's substitution).
pub fn quarter_circle(n: usize) -> &'static [(Real, Real, Real)] {
    static TABLES: [OnceLock<Vec<(Real, Real, Real)>>; 65] = [const { OnceLock::new() }; 65];
    let n = n.clamp(1, 64);
    TABLES[n].get_or_init(|| {
        let r = rule(n);
        let h = 0.25 * PI;
        r.nodes
            .iter()
            .zip(&r.weights)
            .map(|(x, w)| {
                let (s, c) = (h * (1.0 + x)).sin_cos();
                (s, c, w * h)
            })
            .collect()
    })
}

/// The cached n-point rule for n in 1..=64.
pub fn rule(n: usize) -> &'static Rule {
    static RULES: [OnceLock<Rule>; 65] = [const { OnceLock::new() }; 65];
    let n = n.clamp(1, 64);
    RULES[n].get_or_init(|| Rule::new(n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials_and_known_nodes() {
        let r = Rule::new(4);
        assert!((r.nodes[3] - 0.861_136_311_594_052_6).abs() < 1e-15);
        assert!((r.weights[3] - 0.347_854_845_137_453_9).abs() < 1e-15);
        // exact to degree 2n − 1
        let i = rule(10).integrate(|x| x.powi(19) + x.powi(18), -1.0, 1.0);
        assert!((i - 2.0 / 19.0).abs() < 1e-14);
        let e = rule(20).integrate(|x: Real| x.exp(), 0.0, 1.0);
        assert!((e - (1f64.exp() - 1.0)).abs() < 1e-15);
    }
}
