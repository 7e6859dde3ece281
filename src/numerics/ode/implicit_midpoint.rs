//! Implicit midpoint rule y1 = y0 + h f(t + h/2, (y0 + y1)/2), solved by Newton's
//! method with a finite-difference Jacobian (A-stable and symplectic).

use super::step::Step;
use super::{OdeSystem, Stats, Vector};
use crate::math::Real;
use nalgebra::SMatrix;

pub(super) fn step<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    stats: &mut Stats,
) -> Step<D> {
    let tm = t + 0.5 * h;
    // Unknown: the midpoint state Y = y0 + (h/2) f(tm, Y). Start from the explicit guess.
    let mut ym = y + f0 * (0.5 * h);
    let mut fm = sys.rhs(tm, &ym);
    stats.rhs_evaluations += 1;
    let mut jac = SMatrix::<Real, D, D>::zeros();
    let mut have_jacobian = false;
    for iteration in 0..50 {
        let g = ym - y - fm * (0.5 * h);
        let scale = ym.amax().max(1e-300);
        if g.amax() <= 1e-15 * scale && iteration > 0 {
            break;
        }
        if !have_jacobian || iteration % 8 == 7 {
            for j in 0..D {
                let dj = 1e-7 * ym[j].abs().max(1e-12 * scale).max(1e-300);
                let mut yp = ym;
                yp[j] += dj;
                let fp = sys.rhs(tm, &yp);
                jac.set_column(j, &((fp - fm) / dj));
            }
            stats.rhs_evaluations += D as u64;
            have_jacobian = true;
        }
        let m = SMatrix::<Real, D, D>::identity() - jac * (0.5 * h);
        let Some(delta) = solve(m, g) else { break };
        ym -= delta;
        fm = sys.rhs(tm, &ym);
        stats.rhs_evaluations += 1;
        if delta.amax() <= 1e-15 * scale {
            break;
        }
    }
    let y1 = ym * 2.0 - y;
    let f1 = sys.rhs(t + h, &y1);
    stats.rhs_evaluations += 1;
    Step::hermite(t, h, *y, *f0, y1, f1)
}

/// Gaussian elimination with partial pivoting for the small Newton systems (nalgebra's
/// LU needs type-level dimensions that a const-generic `D` does not provide).
fn solve<const D: usize>(mut m: SMatrix<Real, D, D>, mut b: Vector<D>) -> Option<Vector<D>> {
    for col in 0..D {
        let pivot = (col..D).max_by(|&i, &j| m[(i, col)].abs().total_cmp(&m[(j, col)].abs()))?;
        if m[(pivot, col)] == 0.0 || !m[(pivot, col)].is_finite() {
            return None;
        }
        m.swap_rows(pivot, col);
        b.swap_rows(pivot, col);
        for row in col + 1..D {
            let f = m[(row, col)] / m[(col, col)];
            for c in col..D {
                m[(row, c)] -= f * m[(col, c)];
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = Vector::<D>::zeros();
    for row in (0..D).rev() {
        let mut acc = b[row];
        for c in row + 1..D {
            acc -= m[(row, c)] * x[c];
        }
        x[row] = acc / m[(row, row)];
    }
    Some(x)
}
