//! Stability bounds on the imaginary axis, computed from each method's own step applied
//! to the harmonic oscillator x' = v, v' = −x (eigenvalues ±i): the largest ω·dt below
//! which the step's amplification does not exceed 1.

use super::{Method, OdeSystem, Stats, Vector, step};
use crate::math::Real;
use std::sync::OnceLock;

struct Oscillator;

impl OdeSystem<2> for Oscillator {
    fn rhs(&self, _t: Real, y: &Vector<2>) -> Vector<2> {
        Vector::<2>::new(y[1], -y[0])
    }
    fn second_order_pairs(&self) -> &[(usize, usize)] {
        &[(0, 1)]
    }
}

/// Spectral radius of the step map of `method` at ω·dt = `h` on the oscillator.
fn amplification(method: Method, h: Real) -> Real {
    let atol = Vector::<2>::repeat(1.0);
    let col = |y: Vector<2>| {
        let mut st = Stats::default();
        let f0 = Oscillator.rhs(0.0, &y);
        step(method, &Oscillator, 0.0, &y, &f0, h, 1.0, &atol, &mut st).y1
    };
    let c0 = col(Vector::<2>::new(1.0, 0.0));
    let c1 = col(Vector::<2>::new(0.0, 1.0));
    let m = nalgebra::Matrix2::from_columns(&[c0, c1]);
    // eigenvalues of a real 2×2 matrix
    let tr = m.trace();
    let det = m.determinant();
    let disc = tr * tr / 4.0 - det;
    if disc >= 0.0 {
        let r = disc.sqrt();
        (tr / 2.0 + r).abs().max((tr / 2.0 - r).abs())
    } else {
        det.abs().sqrt()
    }
}

/// Largest ω·dt on the imaginary axis for which `method` is stable (amplification ≤ 1),
/// scanning (0, 10] in steps of 1e-3 then bisecting. `None` for A-stable methods
/// (no bound), `Some(0.0)` for methods never stable there (explicit Euler).
pub fn imaginary_axis_bound(method: Method) -> Option<Real> {
    static BOUNDS: OnceLock<Vec<(Method, Option<Real>)>> = OnceLock::new();
    let table = BOUNDS.get_or_init(|| Method::ALL.iter().map(|&m| (m, compute(m))).collect());
    table.iter().find(|(m, _)| *m == method).and_then(|(_, b)| *b)
}

fn compute(method: Method) -> Option<Real> {
    if method == Method::ImplicitMidpoint {
        return None;
    }
    let stable = |h: Real| amplification(method, h) <= 1.0 + 1e-12;
    let mut h = 1e-3;
    if !stable(h) {
        return Some(0.0);
    }
    while h < 10.0 {
        let next = h + 1e-3;
        if !stable(next) {
            let (mut lo, mut hi) = (h, next);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if stable(mid) { lo = mid } else { hi = mid }
            }
            return Some(lo);
        }
        h = next;
    }
    None
}
