//! The results of one specimen as a lab reports them (Table 3's columns): F_B, s_B, F_F,
//! s_F, W_B, the granule stiffnesses k_el,g at the yield point and k_el-pl,g at 0.98 F_B,
//! κ_A at 0.98 s_B (Eq. 23), the contact diameter at breakage, e_eq (Eq. 61) and s_pl
//! per cycle. Stiffnesses are granule stiffnesses, twice the slope of the rig's curve
//! (docs/PHYSICS.md §0.4: the two contacts in series).

use super::result::CompressionResult;
use super::run::Specimen;
use crate::contact::yield_point::area_coefficient;
use crate::contact::{Compressed, History, Kinematics, NormalLaw};
use crate::math::Real;
use crate::numerics::roots::brent;
use serde::Serialize;

/// One cycle's row of the results.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CycleResult {
    /// e_eq = √(W_el/W_L), Eq. 61.
    pub equivalent_restitution: Real,
    /// Permanent displacement added in the cycle, m.
    pub plastic_displacement_m: Real,
}

/// The results of one specimen (None: the test did not reach it, or the law has none).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct SpecimenResults {
    /// F_B, N.
    pub breakage_force_n: Option<Real>,
    /// s_B (both contacts), m.
    pub breakage_displacement_m: Option<Real>,
    /// F_F of the model's yield point, N.
    pub yield_force_n: Option<Real>,
    /// s_F (both contacts), m.
    pub yield_displacement_m: Option<Real>,
    /// W_B, J.
    pub work_to_breakage_j: Option<Real>,
    /// k_el,g: twice the slope of the elastic loading at the yield point, N/m.
    pub elastic_stiffness_n_per_m: Option<Real>,
    /// k_el-pl,g: twice the slope of the loading at 0.98 F_B, N/m.
    pub elastic_plastic_stiffness_n_per_m: Option<Real>,
    /// κ_A at 0.98 s_B (Eq. 23).
    pub area_coefficient_at_breakage: Option<Real>,
    /// Diameter of each contact at breakage, m.
    pub breakage_contact_diameter_m: Option<Real>,
    /// e_eq and s_pl per cycle.
    pub cycles: Vec<CycleResult>,
}

/// Relative step of the difference quotients.
const H: Real = 1e-7;

/// The results of a test of `spec`.
pub fn specimen_results(spec: &Specimen, r: &CompressionResult) -> SpecimenResults {
    let law = Compressed(spec.law);
    let virgin = |s: Real| law.force(&Kinematics::at(s), &History::default());
    let sm = &r.summary;
    let s_f = law.kink_overlap().filter(|s| *s > 0.0);
    // the elastic side of the yield point: the slope just below s_F
    let k_el = s_f.map(|s| 2.0 * (virgin(s) - virgin(s * (1.0 - 2.0 * H))) / (2.0 * H * s));
    let broken = sm.breakage_force_n.zip(sm.breakage_displacement_m);
    let k_el_pl = broken.and_then(|(fb, sb)| {
        let s98 = brent(|s| virgin(s) - 0.98 * fb, 0.0, sb, 1e-15 * sb)?.x;
        Some(2.0 * (virgin(s98 * (1.0 + H)) - virgin(s98 * (1.0 - H))) / (2.0 * H * s98))
    });
    let kappa = match (s_f, sm.breakage_displacement_m) {
        (Some(s_f), Some(sb)) if 0.98 * sb >= s_f => Some(area_coefficient(s_f, 0.98 * sb)),
        _ => None,
    };
    SpecimenResults {
        breakage_force_n: sm.breakage_force_n,
        breakage_displacement_m: sm.breakage_displacement_m,
        yield_force_n: s_f.map(&virgin),
        yield_displacement_m: s_f,
        work_to_breakage_j: sm.work_to_breakage_j,
        elastic_stiffness_n_per_m: k_el,
        elastic_plastic_stiffness_n_per_m: k_el_pl,
        area_coefficient_at_breakage: kappa,
        breakage_contact_diameter_m: sm.breakage_contact_diameter_m,
        cycles: r
            .cycles
            .iter()
            .map(|c| CycleResult {
                equivalent_restitution: c.equivalent_restitution,
                plastic_displacement_m: c.plastic_displacement_m,
            })
            .collect(),
    }
}
