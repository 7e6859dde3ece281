//! Works along any displacement path of any law: loading work W_L, released elastic
//! work W_el, dissipated work W_diss and the equivalent restitution e_eq = √(W_el/W_L)
//! (Eq. 61). This is what the compression rig reports for a test program.

use super::{History, Kinematics, NormalLaw};
use crate::math::Real;
use crate::numerics::quadrature::integrate;
use crate::numerics::roots::brent;

/// Relative tolerance of the quadrature of each path segment.
const SEGMENT_RTOL: Real = 1e-12;
/// Implicit steps per segment for laws with an internal variable.
const INTERNAL_STEPS: usize = 2000;

/// Works of a path, J.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PathWorks {
    /// W_L: work received while the displacement increases, J.
    pub loading: Real,
    /// W_el: work released while the displacement decreases, J.
    pub released: Real,
    /// Elastic energy still stored at the end of the path (released by a full unloading), J.
    pub stored: Real,
    /// History at the end of the path.
    pub history: History,
    /// Internal variable at the end (Maxwell dashpot), m.
    pub internal: Real,
    /// Force at the end of the path, N.
    pub final_force: Real,
}

impl PathWorks {
    /// W_diss = W_L − W_el − stored, J.
    pub fn dissipated(&self) -> Real {
        self.loading - self.released - self.stored
    }
    /// Eq. (61): e_eq = √(W_el/W_L).
    pub fn equivalent_restitution(&self) -> Real {
        if self.loading > 0.0 {
            (self.released / self.loading).max(0.0).sqrt()
        } else {
            0.0
        }
    }
}

/// Works along the piecewise-linear displacement path `path` (m, starting anywhere ≥ 0),
/// traversed at the constant speed `speed` (m/s, used by rate-dependent laws; 0 for a
/// quasi-static path).
pub fn works_along_path<L: NormalLaw>(law: &L, path: &[Real], speed: Real) -> PathWorks {
    let mut h = History::default();
    let mut w = PathWorks::default();
    let mut z = 0.0;
    let Some(&first) = path.first() else { return w };
    law.advance(&Kinematics::at(first), &mut h);
    for pair in path.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if a == b {
            continue;
        }
        let rate = if b > a { speed } else { -speed };
        let work = if law.has_internal_variable() {
            implicit_segment(law, a, b, rate, &mut z, &mut h)
        } else {
            quadrature_segment(law, a, b, rate, &mut h)
        };
        if b > a {
            w.loading += work;
        } else {
            w.released -= work;
        }
    }
    let end = *path.last().unwrap_or(&first);
    let k_end = Kinematics {
        overlap: end,
        rate: 0.0,
        internal: z,
    };
    w.final_force = law.force(&k_end, &h);
    w.stored = stored_energy(law, end, z, &h);
    w.history = h;
    w.internal = z;
    w
}

/// ∫_a^b F ds for a law without internal variable, splitting at the previous maximum.
fn quadrature_segment<L: NormalLaw>(law: &L, a: Real, b: Real, rate: Real, h: &mut History) -> Real {
    let seg = |h: &History, lo: Real, hi: Real| {
        let f = |s: Real| law.force(&Kinematics::moving(s, rate), h);
        integrate(f, lo, hi, SEGMENT_RTOL, 1e-300).value
    };
    let mut total = 0.0;
    if b > a {
        // Reloading below the maximum follows the unloading curve, beyond it the loading law.
        let knee = law.max_displacement(h).clamp(a, b);
        total += seg(h, a, knee);
        match law.kink_overlap() {
            Some(y) if y > knee && y < b => total += seg(h, knee, y) + seg(h, y, b),
            _ => total += seg(h, knee, b),
        }
    } else {
        total -= seg(h, b, a);
    }
    law.advance(&Kinematics::moving(b, rate), h);
    total
}

/// Backward-Euler steps of the internal variable with trapezoidal work, for Maxwell-type
/// laws (unconditionally stable, so a stiff dashpot at a slow punch speed is fine).
fn implicit_segment<L: NormalLaw>(law: &L, a: Real, b: Real, rate: Real, z: &mut Real, h: &mut History) -> Real {
    let n = INTERNAL_STEPS;
    let ds = (b - a) / n as Real;
    let dt = if rate != 0.0 { ds.abs() / rate.abs() } else { 0.0 };
    let mut f_prev = law.force(
        &Kinematics {
            overlap: a,
            rate,
            internal: *z,
        },
        h,
    );
    let mut work = 0.0;
    for i in 1..=n {
        let s_new = a + ds * i as Real;
        let z0 = *z;
        let g = |zn: Real| {
            zn - z0
                - dt * law.internal_rate(
                    &Kinematics {
                        overlap: s_new,
                        rate,
                        internal: zn,
                    },
                    h,
                )
        };
        let upper = z0
            + dt * law.internal_rate(
                &Kinematics {
                    overlap: s_new,
                    rate,
                    internal: z0,
                },
                h,
            );
        *z = if upper > z0 {
            brent(g, z0, upper, 1e-16).map_or(upper, |r| r.x)
        } else {
            z0
        };
        let k = Kinematics {
            overlap: s_new,
            rate,
            internal: *z,
        };
        let f = law.force(&k, h);
        work += 0.5 * (f + f_prev) * ds;
        law.advance(&k, h);
        f_prev = f;
    }
    work
}

/// Elastic energy released by unloading quasi-statically from `s` to zero force, J.
fn stored_energy<L: NormalLaw>(law: &L, s: Real, z: Real, h: &History) -> Real {
    if s <= 0.0 {
        return 0.0;
    }
    let mut hh = *h;
    law.advance(
        &Kinematics {
            overlap: s,
            rate: -0.0,
            internal: z,
        },
        &mut hh,
    );
    let f = |x: Real| {
        law.force(
            &Kinematics {
                overlap: x,
                rate: 0.0,
                internal: z,
            },
            &hh,
        )
        .max(0.0)
    };
    integrate(f, 0.0, s, SEGMENT_RTOL, 1e-300).value
}
