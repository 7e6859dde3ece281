//! Bracketed scalar root finding (Brent's method), used for calibration, inverse force
//! laws and, in the impact engine, event location on dense output.

use crate::math::Real;

/// Why a root search stopped (after argmin's `TerminationReason`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RootOutcome {
    /// |bracket| below tolerance or an exact zero was hit.
    Converged,
    /// The iteration limit was reached; the best estimate is returned.
    IterationLimit,
}

/// A located root.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// Abscissa of the root.
    pub x: Real,
    /// Function value there.
    pub f: Real,
    /// Iterations used.
    pub iterations: usize,
    /// Termination reason.
    pub outcome: RootOutcome,
}

/// Brent's method on a bracket `[a, b]` with `f(a)·f(b) <= 0`; `None` when the bracket
/// does not enclose a sign change. `xtol` is the absolute tolerance on x.
///
/// ```
/// use granulab::numerics::roots::brent;
/// let r = brent(|x| x * x - 2.0, 0.0, 2.0, 1e-14).unwrap();
/// assert!((r.x - 2f64.sqrt()).abs() < 1e-13);
/// ```
pub fn brent(mut f: impl FnMut(Real) -> Real, a: Real, b: Real, xtol: Real) -> Option<Root> {
    let (mut a, mut b) = (a, b);
    let (mut fa, mut fb) = (f(a), f(b));
    if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 {
        return None;
    }
    if fa == 0.0 {
        return Some(Root {
            x: a,
            f: 0.0,
            iterations: 0,
            outcome: RootOutcome::Converged,
        });
    }
    if fb == 0.0 {
        return Some(Root {
            x: b,
            f: 0.0,
            iterations: 0,
            outcome: RootOutcome::Converged,
        });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for iterations in 1..=200 {
        if fb * fc > 0.0 {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * Real::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Some(Root {
                x: b,
                f: fb,
                iterations,
                outcome: RootOutcome::Converged,
            });
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
    }
    Some(Root {
        x: b,
        f: fb,
        iterations: 200,
        outcome: RootOutcome::IterationLimit,
    })
}

/// Root of an increasing function `f` on `[lo, ∞)` with `f(lo) <= 0`: the bracket is
/// grown geometrically from `guess` (at most 200 doublings), then refined by [`brent`].
pub fn solve_increasing(mut f: impl FnMut(Real) -> Real, lo: Real, guess: Real, xtol: Real) -> Option<Root> {
    let mut hi = guess.max(lo + xtol.max(Real::MIN_POSITIVE));
    let mut n = 0;
    while f(hi) < 0.0 {
        hi = lo + 2.0 * (hi - lo);
        n += 1;
        if n > 200 || !hi.is_finite() {
            return None;
        }
    }
    brent(f, lo, hi, xtol)
}

/// A bracket `[lo, hi]` (both > 0) with `f(lo) <= 0 < f(hi)` for a function increasing
/// on (0, ∞), found by moving geometrically (factor 4) from `x0 > 0` in either direction,
/// at most 520 moves (from x0 to 1e-313·x0 or 1e313·x0); `None` when there is none there.
pub fn bracket_increasing(mut f: impl FnMut(Real) -> Real, x0: Real) -> Option<(Real, Real)> {
    let (mut lo, mut hi) = (x0, x0);
    let f0 = f(x0);
    if f0 > 0.0 {
        for _ in 0..520 {
            lo *= 0.25;
            if lo <= 0.0 {
                return None;
            }
            if f(lo) <= 0.0 {
                return Some((lo, 4.0 * lo));
            }
        }
        None
    } else if f0 <= 0.0 {
        for _ in 0..520 {
            hi *= 4.0;
            if !hi.is_finite() {
                return None;
            }
            if f(hi) > 0.0 {
                return Some((0.25 * hi, hi));
            }
        }
        None
    } else {
        None
    }
}

/// Maximum of a unimodal `f` on `[a, b]` by golden-section search to `xtol`: (x, f(x)).
pub fn golden_max(mut f: impl FnMut(Real) -> Real, a: Real, b: Real, xtol: Real) -> (Real, Real) {
    const R: Real = 0.618_033_988_749_894_8;
    let (mut a, mut b) = (a, b);
    let mut c = b - R * (b - a);
    let mut d = a + R * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..200 {
        if (b - a).abs() <= xtol {
            break;
        }
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - R * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + R * (b - a);
            fd = f(d);
        }
    }
    if fc > fd { (c, fc) } else { (d, fd) }
}
