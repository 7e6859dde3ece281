//! Fixed-step explicit methods: Euler, symplectic Euler, velocity Verlet, RK4.

use super::step::Step;
use super::{OdeSystem, Stats, Vector};
use crate::math::Real;

fn finish<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    y1: Vector<D>,
    stats: &mut Stats,
) -> Step<D> {
    let f1 = sys.rhs(t + h, &y1);
    stats.rhs_evaluations += 1;
    Step::hermite(t, h, *y, *f0, y1, f1)
}

/// Explicit Euler: y1 = y0 + h f0.
pub(super) fn euler<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    stats: &mut Stats,
) -> Step<D> {
    finish(sys, t, y, f0, h, y + f0 * h, stats)
}

/// Symplectic Euler: every non-position component by Euler, then the positions with the
/// new velocities.
pub(super) fn symplectic_euler<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    stats: &mut Stats,
) -> Step<D> {
    let mut y1 = y + f0 * h;
    for &(p, v) in sys.second_order_pairs() {
        y1[p] = y[p] + h * y1[v];
    }
    finish(sys, t, y, f0, h, y1, stats)
}

/// Velocity Verlet (LAMMPS' scheme): q1 = q0 + h v0 + ½h² a0, v½ = v0 + ½h a0, forces
/// at (q1, v½), v1 = v½ + ½h a1. One force evaluation per step; the evaluation at
/// (q1, v½) is reused as the next step's a0, as in DEM codes.
pub(super) fn verlet<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    stats: &mut Stats,
) -> Step<D> {
    let pairs = sys.second_order_pairs();
    // Non-position components (velocities get their half step, others a full Euler step).
    let mut half = y + f0 * h;
    for &(p, v) in pairs {
        half[v] = y[v] + 0.5 * h * f0[v];
        half[p] = y[p] + h * y[v] + 0.5 * h * h * f0[v];
    }
    for &v in sys.free_velocities() {
        half[v] = y[v] + 0.5 * h * f0[v];
    }
    let mut f1 = sys.rhs(t + h, &half);
    stats.rhs_evaluations += 1;
    let mut y1 = half;
    for &(p, v) in pairs {
        y1[v] = half[v] + 0.5 * h * f1[v];
        f1[p] = y1[v];
    }
    for &v in sys.free_velocities() {
        y1[v] = half[v] + 0.5 * h * f1[v];
    }
    Step::hermite(t, h, *y, *f0, y1, f1)
}

/// Classical RK4.
pub(super) fn rk4<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    stats: &mut Stats,
) -> Step<D> {
    let k1 = f0;
    let k2 = sys.rhs(t + 0.5 * h, &(y + k1 * (0.5 * h)));
    let k3 = sys.rhs(t + 0.5 * h, &(y + k2 * (0.5 * h)));
    let k4 = sys.rhs(t + h, &(y + k3 * h));
    stats.rhs_evaluations += 3;
    let y1 = y + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
    finish(sys, t, y, f0, h, y1, stats)
}
