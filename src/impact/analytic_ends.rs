//! Analytic treatment of the two ends of a contact of a rate-independent law.
//!
//! Near the contact point the force of every rate-independent branch of the core is a
//! power law of the distance x to the point where it vanishes, F = c x^n (n = 3/2 for
//! Hertzian branches, 1 for linear ones), whose derivatives are singular at x = 0.
//! Embedded error estimates underestimate the error of steps near such a point, and
//! the step size must shrink geometrically towards it. The engine therefore starts the
//! integration at x = ε s_max and stops it at the gap ε (s_max − s_p) before separation
//! (ε = 5 %), and bridges both stretches exactly: on a conservative branch the energy
//! balance gives v(x), and the travel time ∫dx/v(x) is a smooth integral evaluated by
//! 8-point Gauss–Legendre quadrature (error below 1e-14 of the contact time). The
//! exponent n = kx/F is read off the law, and the power law is checked at x/2; where
//! it does not hold the engine integrates the ends numerically instead.

use crate::contact::{History, Kinematics, NormalLaw};
use crate::math::Real;

/// Fraction of the maximum overlap bridged at each end.
pub(crate) const END_FRACTION: Real = 5e-2;

#[allow(clippy::excessive_precision)]
const GL_X: [Real; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329_0,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_2,
];
#[allow(clippy::excessive_precision)]
const GL_W: [Real; 4] = [
    0.362_683_783_378_362_0,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

/// y^p for y ≥ 0, with the exponents of the built-in laws (1, 3/2, 2, 5/2) done
/// without `powf`.
#[inline]
fn power(y: Real, p: Real) -> Real {
    if p == 2.5 {
        y * y * y.sqrt()
    } else if p == 2.0 {
        y * y
    } else if p == 1.5 {
        y * y.sqrt()
    } else if p == 1.0 {
        y
    } else {
        y.powf(p)
    }
}

/// ∫₀^δ f(x) dx by 8-point Gauss–Legendre.
fn gauss8(f: impl Fn(Real) -> Real, delta: Real) -> Real {
    let half = 0.5 * delta;
    let mut sum = 0.0;
    for (x, w) in GL_X.iter().zip(GL_W) {
        sum += w * (f(half * (1.0 - x)) + f(half * (1.0 + x)));
    }
    sum * half
}

/// Exponent n and coefficient c of F = c x^n from the force and stiffness at distance
/// `x`, if the power law holds at x/2 to the relative tolerance `tol`.
pub(crate) fn power_law(f: Real, k: Real, f_half: Real, x: Real, tol: Real) -> Option<(Real, Real)> {
    if !(f > 0.0 && k > 0.0 && x > 0.0) {
        return None;
    }
    let n = k * x / f;
    // Snap to the exact exponents of the built-in branches (3/2, 1) within rounding.
    let n = if (n - 1.5).abs() < 1e-9 {
        1.5
    } else if (n - 1.0).abs() < 1e-9 {
        1.0
    } else {
        n
    };
    let c = f / power(x, n);
    let predicted = c * power(0.5 * x, n);
    ((predicted - f_half).abs() <= tol * f_half.abs().max(1e-300) && (0.5..=4.0).contains(&n)).then_some((n, c))
}

/// Free flight over `gap` (m) from speed `v0` towards the target with `gravity`:
/// (time, speed at contact).
pub(crate) fn approach(gap: Real, v0: Real, gravity: Real) -> (Real, Real) {
    let v_c = (v0 * v0 + 2.0 * gravity * gap).sqrt();
    let t = if gravity > 0.0 { (v_c - v0) / gravity } else { gap / v0 };
    (t, v_c)
}

/// From contact start to the overlap `x` on the loading curve: (time, velocity), if the
/// loading curve is a power law on [0, x]; `gravity` (m/s², towards the target) enters
/// the energy balance ½m v² = ½m v0² − W(y) + m g y.
/// A contact with an earlier history `h` starts at its permanent overlap `s0` and
/// reloads along its unloading curve, again a power law of x = s − s0.
pub(crate) fn start<L: NormalLaw>(
    law: &L,
    h: &History,
    s0: Real,
    mass: Real,
    v0: Real,
    x: Real,
    gravity: Real,
) -> Option<(Real, Real)> {
    let f = law.force(&Kinematics::at(s0 + x), h);
    let k = law.stiffness(&Kinematics::moving(s0 + x, 1.0), h);
    let (n, c) = power_law(f, k, law.force(&Kinematics::at(s0 + 0.5 * x), h), x, 1e-9)?;
    let work = |y: Real| c * power(y, n + 1.0) / (n + 1.0);
    let speed = |y: Real| (v0 * v0 - 2.0 * work(y) / mass + 2.0 * gravity * y).sqrt();
    let v = speed(x);
    v.is_finite().then(|| (gauss8(|y| 1.0 / speed(y), x), v))
}

/// From the overlap `s` at the gap `x` = s − s_p before separation, moving with normal
/// velocity `v` (< 0), to separation on the unloading curve of `h`: (time, velocity at
/// separation), if the unloading curve is a power law on [s_p, s]; `gravity` as in
/// [`start`]. None also when gravity stops the granule before separation.
pub(crate) fn finish<L: NormalLaw>(
    law: &L,
    h: &History,
    mass: Real,
    s: Real,
    x: Real,
    v: Real,
    gravity: Real,
) -> Option<(Real, Real)> {
    let at = |ss: Real| Kinematics::moving(ss, -1.0);
    let f = law.force(&at(s), h);
    let k = law.stiffness(&at(s), h);
    let (n, c) = power_law(f, k, law.force(&at(s - 0.5 * x), h), x, 1e-9)?;
    let work = |y: Real| c * power(y, n + 1.0) / (n + 1.0);
    let speed = |y: Real| (v * v + 2.0 * (work(x) - work(y)) / mass - 2.0 * gravity * (x - y)).sqrt();
    let v_sep = speed(0.0);
    (v_sep.is_finite() && v_sep > 0.0).then(|| (gauss8(|y| 1.0 / speed(y), x), -v_sep))
}
