//! Walton & Braun (1986) bilinear hysteretic spring (Eq. 46): loading F = k_L s,
//! unloading F = k_U (s − s_p), with constant k_U or k_U = k_L + S F_max.

use super::error::{LawError, non_negative, positive};
use super::{History, Kinematics, NormalLaw, UnloadingCurve, advance_maximum, on_loading_curve};
use crate::math::Real;

/// The unloading stiffness rule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WaltonBraunUnloading {
    /// Constant k_U ≥ k_L, N/m: e = √(k_L/k_U).
    Constant(Real),
    /// k_U = k_L + S·F_max with S ≥ 0 in 1/m: e = (1 + S v√(m*/k_L))^{−1/2}.
    ForceDependent(Real),
}

/// Walton–Braun point contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaltonBraun {
    /// Loading stiffness k_L, N/m.
    pub loading_stiffness: Real,
    /// Unloading rule.
    pub unloading: WaltonBraunUnloading,
}

impl WaltonBraun {
    /// Constant unloading stiffness; requires k_U ≥ k_L (otherwise the law creates energy).
    pub fn new(k_l: Real, k_u: Real) -> Result<Self, LawError> {
        let k_l = positive("loading_stiffness_n_per_m", k_l)?;
        let k_u = positive("unloading_stiffness_n_per_m", k_u)?;
        if k_u < k_l {
            return Err(LawError {
                parameter: "unloading_stiffness_n_per_m",
                value: k_u,
                allowed: format!(">= loading_stiffness_n_per_m = {k_l} N/m"),
            });
        }
        Ok(WaltonBraun {
            loading_stiffness: k_l,
            unloading: WaltonBraunUnloading::Constant(k_u),
        })
    }

    /// Force-dependent unloading stiffness k_U = k_L + S F_max, S in 1/m.
    pub fn force_dependent(k_l: Real, s_coefficient: Real) -> Result<Self, LawError> {
        Ok(WaltonBraun {
            loading_stiffness: positive("loading_stiffness_n_per_m", k_l)?,
            unloading: WaltonBraunUnloading::ForceDependent(non_negative("unloading_slope_per_m", s_coefficient)?),
        })
    }

    /// Unloading stiffness from a maximum force `f_max` (N), N/m.
    pub fn unloading_stiffness(&self, f_max: Real) -> Real {
        match self.unloading {
            WaltonBraunUnloading::Constant(k) => k,
            WaltonBraunUnloading::ForceDependent(s) => self.loading_stiffness + s * f_max,
        }
    }
}

impl NormalLaw for WaltonBraun {
    fn raw_force(&self, k: &Kinematics, h: &History) -> Real {
        let s = k.overlap;
        if s >= h.max_overlap {
            self.loading_stiffness * s
        } else {
            (h.unloading.stiffness() * (s - h.plastic_overlap)).max(0.0)
        }
    }
    fn stiffness(&self, k: &Kinematics, h: &History) -> Real {
        let s = k.overlap;
        if on_loading_curve(s, k.rate, h) {
            self.loading_stiffness
        } else if s >= h.max_overlap {
            self.unloading_stiffness(self.loading_stiffness * s)
        } else if s > h.plastic_overlap {
            h.unloading.stiffness()
        } else {
            0.0
        }
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        let s = k.overlap;
        if advance_maximum(s, k.rate, self.loading_stiffness * s, h) {
            let ku = self.unloading_stiffness(h.max_force);
            h.unloading = UnloadingCurve::Linear { stiffness: ku };
            h.plastic_overlap = s - h.max_force / ku;
        }
    }
    fn closed_loading_work(&self, s: Real) -> Option<Real> {
        Some(0.5 * self.loading_stiffness * s * s)
    }
    fn closed_released_work(&self, h: &History) -> Option<Real> {
        Some(0.5 * h.max_force * (h.max_overlap - h.plastic_overlap))
    }
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
        k.overlap - h.plastic_overlap
    }
}
