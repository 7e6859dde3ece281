//! Unloading branches shared by the plastic laws (docs/PHYSICS.md §5.7).
//!
//! Reloading below the previous maximum follows the same curve (elastic reloading).

use super::error::{LawError, positive};
use super::{History, UnloadingCurve};
use crate::math::{Real, pow3_2};

/// How a plastically deformed contact unloads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Unloading {
    /// Hertzian unloading of the flattened contact with the enlarged radius
    /// R_p = (2/3)E* a_max³/F_max (Thornton's construction, docs/PHYSICS.md §5.7a):
    /// F = (2/3)E*√R_p (s − s_p)^{3/2}.
    Hertzian,
    /// Linear unloading F = F_max − k_U (s_max − s) (Walton–Braun style, §5.7b).
    Linear {
        /// Unloading stiffness k_U of the contact, N/m.
        stiffness: Real,
    },
    /// Rigid-plastic: no elastic recovery, the force drops to zero at once.
    Rigid,
}

impl Unloading {
    /// Linear unloading with stiffness `k_u` (N/m), which must be at least `min_stiffness`
    /// so that the released work never exceeds the loading work.
    pub fn linear(k_u: Real, min_stiffness: Real) -> Result<Self, LawError> {
        let k = positive("unloading_stiffness_n_per_m", k_u)?;
        if k < min_stiffness {
            return Err(LawError {
                parameter: "unloading_stiffness_n_per_m",
                value: k_u,
                allowed: format!(
                    ">= {min_stiffness:.6e} N/m (the plastic loading stiffness; a softer unloading would release more work than the loading put in)"
                ),
            });
        }
        Ok(Unloading::Linear { stiffness: k })
    }

    /// Set the unloading curve of `h` from the maximum (`s_max`, `f_max`) with contact
    /// radius² `a_max_sq` (m²) there and the loading work `loading_work` (J) stored up to
    /// it. `e_star` is the paper's E*, Pa.
    ///
    /// Hertzian unloading recovers the flat-contact elastic displacement
    /// s_e = 3F_max/(2E* a_max) (Thornton's construction), bounded so that the curve
    /// passes through the maximum (force continuity), leaves 0 ≤ s_p ≤ s_max and never
    /// releases more work than the loading stored: s_e ≤ min(s_max, (5/2)W_L/F_max).
    /// The bound is active only where the law's plastic stiffness exceeds the elastic
    /// unloading stiffness E*a of its contact (the truncation geometry of Eqs. 33–36 just
    /// above yield, docs/PHYSICS.md §0.7): there the contact returns all the work it stored.
    pub fn set_curve(
        &self,
        e_star: Real,
        s_max: Real,
        f_max: Real,
        a_max_sq: Real,
        loading_work: Real,
        h: &mut History,
    ) {
        if f_max <= 0.0 {
            h.plastic_overlap = s_max;
            h.unloading = UnloadingCurve::None;
            return;
        }
        match *self {
            Unloading::Hertzian => {
                let a = a_max_sq.sqrt();
                let recovery = 1.5 * f_max / (e_star * a);
                let elastic = recovery.min(s_max).min(2.5 * loading_work / f_max);
                // F_max = (2/3)E*√R_p s_e^{3/2} through the maximum.
                let root = 1.5 * f_max / (e_star * pow3_2(elastic));
                h.unloading = UnloadingCurve::Hertz { radius: root * root };
                h.plastic_overlap = s_max - elastic;
            }
            Unloading::Linear { stiffness } => {
                h.unloading = UnloadingCurve::Linear { stiffness };
                h.plastic_overlap = (s_max - f_max / stiffness).max(0.0);
            }
            Unloading::Rigid => {
                h.unloading = UnloadingCurve::None;
                h.plastic_overlap = s_max;
            }
        }
    }

    /// Force on the unloading curve of `h` at overlap `s`, N.
    #[inline]
    pub fn force(&self, e_star: Real, s: Real, h: &History) -> Real {
        let x = s - h.plastic_overlap;
        if x <= 0.0 {
            return 0.0;
        }
        match self {
            Unloading::Hertzian => 2.0 / 3.0 * e_star * h.unloading.radius().sqrt() * pow3_2(x),
            Unloading::Linear { .. } => h.unloading.stiffness() * x,
            Unloading::Rigid => 0.0,
        }
    }

    /// Stiffness on the unloading curve of `h` at overlap `s`, N/m.
    #[inline]
    pub fn stiffness(&self, e_star: Real, s: Real, h: &History) -> Real {
        let x = s - h.plastic_overlap;
        if x <= 0.0 {
            return 0.0;
        }
        match self {
            Unloading::Hertzian => e_star * (h.unloading.radius() * x).sqrt(),
            Unloading::Linear { .. } => h.unloading.stiffness(),
            Unloading::Rigid => 0.0,
        }
    }

    /// Work released by unloading from the maximum of `h` to full separation, J
    /// (Hertzian: (2/5)F_max(s_max − s_p); linear: F_max²/(2k_U); rigid: 0).
    pub fn released_work(&self, h: &History) -> Real {
        match self {
            Unloading::Hertzian => 0.4 * h.max_force * (h.max_overlap - h.plastic_overlap),
            Unloading::Linear { .. } => 0.5 * h.max_force * (h.max_overlap - h.plastic_overlap),
            Unloading::Rigid => 0.0,
        }
    }

    /// API name of the unloading law.
    pub fn name(&self) -> &'static str {
        match self {
            Unloading::Hertzian => "hertzian",
            Unloading::Linear { .. } => "linear",
            Unloading::Rigid => "rigid",
        }
    }
}
