//! Creep at holds: a Kelvin–Voigt retardation element in series with the contacts, used
//! only when the program holds. The paper reports that about 5 % of the permanent
//! deformation recovers within 10 s after unloading (E_i → E'_i); the same fraction and
//! time scale are taken for the creep of the elastic displacement under a held load (a
//! choice: the paper gives no creep under load).

use crate::math::Real;

/// The fraction that creeps or recovers.
pub const CREEP_FRACTION: Real = 0.05;

/// Retardation time τ: 95 % of the creep within 10 s, τ = 10 s / ln 20.
pub const CREEP_TIME: Real = 3.338_082_006_953_340_6;

/// The retardation function 1 − e^{−t/τ}.
pub fn retardation(t: Real) -> Real {
    -(-t / CREEP_TIME).exp_m1()
}
