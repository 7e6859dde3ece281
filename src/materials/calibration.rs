//! Calibrated values of the presets: what was fitted, to what, and how.

use crate::contact::elastic_plastic::ElasticPlastic;
use crate::math::Real;
use serde::Serialize;

/// One calibrated parameter of a preset, reported to the user.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Calibration {
    /// Parameter name as in the API.
    pub parameter: &'static str,
    /// Calibrated value, SI.
    pub value: Real,
    /// SI unit.
    pub unit: &'static str,
    /// How it was obtained.
    pub method: String,
}

/// Linear unloading stiffness k_U of one contact (N/m) that makes the equivalent
/// restitution e_eq = √(W_el/W_L) (Eq. 61) of a compression test loaded to `force` (N)
/// equal to `restitution`, for an elastic-plastic point law.
///
/// In compression both contacts carry F, each at s/2: W_L = 2 W_point(s_U/2) and the
/// linear unloading of both releases W_el = F²/k_U, so k_U = F²/(e² W_L).
pub fn compression_unloading_for_restitution(law: &ElasticPlastic, force: Real, restitution: Real) -> Option<Real> {
    let s_contact =
        crate::numerics::roots::solve_increasing(|s| law.loading_force(s) - force, 0.0, law.yield_overlap(), 1e-18)?.x;
    let w_l = 2.0 * law.loading_work(s_contact);
    Some(force * force / (restitution * restitution * w_l))
}
