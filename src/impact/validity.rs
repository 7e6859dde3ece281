//! The validity domain of a contact law in an impact: small strain and a finite,
//! representable contact. Every law of the core is a small-strain model (Hertz assumes
//! a contact radius much smaller than the granule radius); an impact that would press
//! the granule by a sizeable fraction of its radius is outside every one of them.

use super::scene::ImpactScene;
use crate::math::{Real, readable};

/// Largest maximum overlap relative to the granule radius that is computed at all.
pub const MAX_STRAIN: Real = 0.5;

/// Above this s_max/R the result carries a warning that names the ratio.
pub const WARN_STRAIN: Real = 0.05;

/// Why a scene lies outside the validity domain of its law.
#[derive(Clone, Debug, PartialEq)]
pub struct OutOfValidity {
    /// The law parameter that sets the stiffness (API name), or `velocity_m_per_s`.
    pub parameter: &'static str,
    /// What is wrong, with the numbers.
    pub reason: String,
}

/// Check a scene before simulating it: the impact energy must be representable and the
/// estimated maximum overlap at most [`MAX_STRAIN`] of the radius. Returns the warnings
/// of a valid scene (s_max/R above [`WARN_STRAIN`]).
pub fn check(scene: &ImpactScene) -> Result<Vec<String>, OutOfValidity> {
    check_energy(scene)?;
    check_strain(scene, scene.rough_max_overlap())
}

/// The impact energy must be a positive number in double precision.
pub fn check_energy(scene: &ImpactScene) -> Result<(), OutOfValidity> {
    let e = scene.normal_kinetic_energy();
    if !(e > 0.0 && e.is_finite()) {
        return Err(OutOfValidity {
            parameter: "velocity_m_per_s",
            reason: format!(
                "the normal impact energy ½m*v² = {} J is not a positive number in double precision (v_n = {} m/s): choose a larger velocity",
                readable(e),
                readable(scene.normal_velocity())
            ),
        });
    }
    Ok(())
}

/// The maximum overlap `s` (m) must be at most [`MAX_STRAIN`] of the radius.
pub fn check_strain(scene: &ImpactScene, s: Real) -> Result<Vec<String>, OutOfValidity> {
    let strain = s / scene.radius;
    if strain.is_nan() || strain > MAX_STRAIN {
        return Err(OutOfValidity {
            parameter: scene.law.stiffness_parameter(),
            reason: format!(
                "the estimated maximum overlap {} m is {} times the granule radius {} m; the {} law is a small-strain contact model, valid for s_max/R well below {WARN_STRAIN} and not computed above {MAX_STRAIN}: the granule is too soft for this impact (raise {} or lower the velocity)",
                readable(s),
                readable(strain),
                readable(scene.radius),
                scene.law.name(),
                scene.law.stiffness_parameter()
            ),
        });
    }
    if s.is_nan() || s <= 0.0 {
        return Err(OutOfValidity {
            parameter: "velocity_m_per_s",
            reason: format!(
                "the estimated maximum overlap underflows to {s:e} m: the impact is too weak to be represented"
            ),
        });
    }
    let mut warnings = Vec::new();
    if strain > WARN_STRAIN {
        warnings.push(format!(
            "s_max/R = {} exceeds {WARN_STRAIN}: the small-strain {} law is used beyond its range of validity",
            readable(strain),
            scene.law.name()
        ));
    }
    Ok(warnings)
}
