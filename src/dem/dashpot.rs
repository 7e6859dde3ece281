//! The normal force law every DEM export is written in: a power-law spring in parallel
//! with a power-law dashpot,
//!
//! F = a·δⁿ + b·δ^q·δ̇,
//!
//! which covers the normal models of LAMMPS, LIGGGHTS and Yade that granulab exports:
//! Hooke with a linear dashpot (n = 1, q = 0), Hertz with Tsuji's damping (n = 3/2,
//! q = 1/4) and Hertz with viscoelastic damping (n = 3/2, q = 1/2, Brilliantov et al.).
//! Codes differ in whether the force may pull (tension) before the overlap closes.

use crate::math::Real;

/// A spring-dashpot point contact between a granule and a wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerDashpot {
    /// Spring constant a, N/mⁿ.
    pub stiffness: Real,
    /// Spring exponent n (1 Hooke, 3/2 Hertz).
    pub exponent: Real,
    /// Dashpot constant b, N·s/m^(1+q).
    pub damping: Real,
    /// Dashpot exponent q on the overlap (0 linear, 1/4 Tsuji, 1/2 viscoelastic Hertz).
    pub damping_exponent: Real,
    /// The code clips a pulling force to zero (the contact then ends where the force
    /// vanishes); otherwise the dashpot may pull until the overlap closes.
    pub no_tension: bool,
}

impl PowerDashpot {
    /// Normal force at overlap `delta` (m) and overlap rate `rate` (m/s), N; zero out of
    /// contact, and clipped at zero for codes without tension.
    pub fn force(&self, delta: Real, rate: Real) -> Real {
        if delta <= 0.0 {
            return 0.0;
        }
        let f =
            self.stiffness * power(delta, self.exponent) + self.damping * power(delta, self.damping_exponent) * rate;
        if self.no_tension { f.max(0.0) } else { f }
    }

    /// Force without the clip (positive while the contact pushes), N.
    pub fn unclipped_force(&self, delta: Real, rate: Real) -> Real {
        let d = delta.max(0.0);
        self.stiffness * power(d, self.exponent) + self.damping * power(d, self.damping_exponent) * rate
    }

    /// Tangent stiffness of the spring dF/dδ at `delta`, N/m.
    pub fn spring_slope(&self, delta: Real) -> Real {
        if delta <= 0.0 {
            return if self.exponent == 1.0 { self.stiffness } else { 0.0 };
        }
        self.stiffness * self.exponent * power(delta, self.exponent - 1.0)
    }

    /// The same law with the dashpot removed.
    pub fn undamped(&self) -> PowerDashpot {
        PowerDashpot { damping: 0.0, ..*self }
    }
}

/// x^q for x ≥ 0 with 0^0 = 1; the exponents of the codes' laws by square roots (a
/// quarter of the time of `powf`), others by `powf`.
pub fn power(x: Real, q: Real) -> Real {
    if q == 0.0 {
        1.0
    } else if q == 1.0 {
        x
    } else if q == 0.5 {
        x.sqrt()
    } else if q == 1.5 {
        x * x.sqrt()
    } else if q == 0.25 {
        x.sqrt().sqrt()
    } else if q == -0.5 {
        1.0 / x.sqrt()
    } else if q == -0.75 {
        1.0 / (x * x.sqrt()).sqrt()
    } else {
        x.powf(q)
    }
}

/// Largest overlap of the undamped spring at impact speed `speed` (energy balance), m.
pub fn undamped_max_overlap(law: &PowerDashpot, mass: Real, speed: Real) -> Real {
    let n = law.exponent;
    ((n + 1.0) * mass * speed * speed / (2.0 * law.stiffness)).powf(1.0 / (n + 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hooke_force_is_linear_and_clipped_without_tension() {
        let law = PowerDashpot {
            stiffness: 1000.0,
            exponent: 1.0,
            damping: 2.0,
            damping_exponent: 0.0,
            no_tension: true,
        };
        assert_eq!(law.force(1e-3, 0.1), 1.0 + 0.2);
        assert_eq!(law.force(1e-4, -1.0), 0.0);
        assert!((law.unclipped_force(1e-4, -1.0) + 1.9).abs() < 1e-12);
        assert_eq!(law.force(-1e-6, 1.0), 0.0);
    }
}
