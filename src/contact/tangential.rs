//! Tangential contact law: Cundall–Strack spring with Coulomb slip, stiffness
//! k_t = κ·k_n(s) (Mindlin-style ratio κ = 2(1−ν)/(2−ν) for equal materials).
//!
//! The spring force is integrated incrementally while k_t grows and scaled down with
//! k_t when it shrinks (unloading), so that no path can create energy (the flaw of a
//! purely incremental spring; docs/PHYSICS.md on LAMMPS' wall contact).

use super::error::{LawError, in_range, non_negative};
use crate::math::Real;

/// Cundall–Strack tangential law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CundallStrack {
    /// Coulomb friction coefficient μ.
    pub friction: Real,
    /// Ratio κ = k_t/k_n of tangential to normal stiffness.
    pub stiffness_ratio: Real,
}

impl CundallStrack {
    /// From μ ≥ 0 and κ in (0, 10].
    pub fn new(friction: Real, stiffness_ratio: Real) -> Result<Self, LawError> {
        let friction = non_negative("friction_coefficient", friction)?;
        if !(stiffness_ratio > 0.0 && stiffness_ratio <= 10.0) {
            return Err(LawError {
                parameter: "stiffness_ratio",
                value: stiffness_ratio,
                allowed: "a number in (0, 10]".into(),
            });
        }
        Ok(CundallStrack {
            friction,
            stiffness_ratio,
        })
    }

    /// Mindlin's ratio for two bodies of the same Poisson ratio ν: 2(1−ν)/(2−ν).
    pub fn mindlin_ratio(poisson_ratio: Real) -> Result<Real, LawError> {
        let nu = in_range("poisson_ratio", poisson_ratio, 0.0, 0.5)?;
        Ok(2.0 * (1.0 - nu) / (2.0 - nu))
    }

    /// Mindlin's ratio of a granule whose ν1 is known (law, preset) or not: ν1 = 0.25,
    /// the presets' assumption, when it is not (2(1−ν)/(2−ν) = 6/7 ≈ 0.857); the one
    /// fallback of every route.
    pub fn mindlin_ratio_or_assumed(poisson_ratio: Option<Real>) -> Real {
        const ASSUMED_POISSON_RATIO: Real = 0.25;
        const MINDLIN_AT_ASSUMED: Real = 6.0 / 7.0;
        Self::mindlin_ratio(poisson_ratio.unwrap_or(ASSUMED_POISSON_RATIO)).unwrap_or(MINDLIN_AT_ASSUMED)
    }
}

/// Stick or slip state of the tangential contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SlipState {
    /// The spring carries the tangential force.
    Stick,
    /// Coulomb slip; the force is −sign·μF_n.
    Slip(Real),
}
