//! Scalar aliases and small helpers shared by the physics core (SI units throughout).

/// Every physical quantity in granulab is an `f64` in SI units.
pub type Real = f64;

/// π, re-exported for the formulas.
pub const PI: Real = std::f64::consts::PI;

/// Standard gravity used by the rigs, m/s² (docs/PHYSICS.md §0.10: the paper gives none).
pub const GRAVITY: Real = 9.81;

/// `x^(3/2)` for `x >= 0`, 0 for negative `x`.
#[inline]
pub fn pow3_2(x: Real) -> Real {
    if x > 0.0 { x * x.sqrt() } else { 0.0 }
}

/// `x^(5/2)` for `x >= 0`, 0 for negative `x`.
#[inline]
pub fn pow5_2(x: Real) -> Real {
    if x > 0.0 { x * x * x.sqrt() } else { 0.0 }
}

/// Relative difference `|a - b| / max(|b|, tiny)`.
#[inline]
pub fn rel_diff(a: Real, b: Real) -> Real {
    (a - b).abs() / b.abs().max(1e-300)
}

/// A number as a person writes it: plain with up to 4 significant digits between 1e-3
/// and 1e5 (`0.25`, `1.137`, `2000`), scientific outside (`2.34e38`, `1e-14`), no
/// trailing zeros.
pub fn readable(x: Real) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return if x.is_nan() {
            "NaN".into()
        } else if x > 0.0 {
            "infinity".into()
        } else {
            "-infinity".into()
        };
    }
    let a = x.abs();
    if (1e-3..1e5).contains(&a) {
        let digits = (3 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        let s = format!("{x:.3e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.')
        } else {
            m
        };
        format!("{m}e{e}")
    }
}
