//! Dormand–Prince 5(4) (Hairer's DOPRI5) with Shampine's dense output.
#![allow(clippy::excessive_precision)]

use crate::math::Real;

use super::step::{Stages, Step};
use super::{Dense, OdeSystem, Stats, Vector, error_norm};

const C2: Real = 1.0 / 5.0;
const C3: Real = 3.0 / 10.0;
const C4: Real = 4.0 / 5.0;
const C5: Real = 8.0 / 9.0;
const A21: Real = 1.0 / 5.0;
const A31: Real = 3.0 / 40.0;
const A32: Real = 9.0 / 40.0;
const A41: Real = 44.0 / 45.0;
const A42: Real = -56.0 / 15.0;
const A43: Real = 32.0 / 9.0;
const A51: Real = 19372.0 / 6561.0;
const A52: Real = -25360.0 / 2187.0;
const A53: Real = 64448.0 / 6561.0;
const A54: Real = -212.0 / 729.0;
const A61: Real = 9017.0 / 3168.0;
const A62: Real = -355.0 / 33.0;
const A63: Real = 46732.0 / 5247.0;
const A64: Real = 49.0 / 176.0;
const A65: Real = -5103.0 / 18656.0;
const A71: Real = 35.0 / 384.0;
const A73: Real = 500.0 / 1113.0;
const A74: Real = 125.0 / 192.0;
const A75: Real = -2187.0 / 6784.0;
const A76: Real = 11.0 / 84.0;
const E1: Real = 71.0 / 57600.0;
const E3: Real = -71.0 / 16695.0;
const E4: Real = 71.0 / 1920.0;
const E5: Real = -17253.0 / 339200.0;
const E6: Real = 22.0 / 525.0;
const E7: Real = -1.0 / 40.0;
const D1: Real = -12715105075.0 / 11282082432.0;
const D3: Real = 87487479700.0 / 32700410799.0;
const D4: Real = -10690763975.0 / 1880347072.0;
const D5: Real = 701980252875.0 / 199316789632.0;
const D6: Real = -1453857185.0 / 822651844.0;
const D7: Real = 69997945.0 / 29380423.0;

#[allow(clippy::too_many_arguments)]
pub(super) fn step<const D: usize, S: OdeSystem<D>>(
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    rtol: Real,
    atol: &Vector<D>,
    stats: &mut Stats,
) -> Step<D> {
    let k1 = *f0;
    let k2 = sys.rhs(t + C2 * h, &(y + k1 * (h * A21)));
    let k3 = sys.rhs(t + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
    let k4 = sys.rhs(t + C4 * h, &(y + (k1 * A41 + k2 * A42 + k3 * A43) * h));
    let k5 = sys.rhs(t + C5 * h, &(y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h));
    let k6 = sys.rhs(t + h, &(y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h));
    let y1 = y + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
    let k7 = sys.rhs(t + h, &y1);
    stats.rhs_evaluations += 6;
    let e = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
    let error = error_norm(&e, y, &y1, rtol, atol);
    Step {
        t0: t,
        h,
        y0: *y,
        f0: *f0,
        y1,
        f1: k7,
        error,
        stages: Stages::Dopri5([k1, k2, k3, k4, k5, k6, k7]),
    }
}

pub(super) fn dense<const D: usize>(s: &Step<D>, k: &[Vector<D>; 7]) -> Dense<D> {
    let h = s.h;
    let ydiff = s.y1 - s.y0;
    let bspl = k[0] * h - ydiff;
    let r4 = ydiff - k[6] * h - bspl;
    let r5 = (k[0] * D1 + k[2] * D3 + k[3] * D4 + k[4] * D5 + k[5] * D6 + k[6] * D7) * h;
    Dense::Dopri5([s.y0, ydiff, bspl, r4, r5])
}
