//! A plastic contact whose flow pressure rises with the contact size — not a law of the
//! paper. The paper's plastic branches (Eqs. 32, 35) flow at a constant pressure p_F, so
//! the work of a load from F_{k−1} to F_k grows as F_k² − F_{k−1}²; Table 6's granule
//! dissipates markedly less at the higher amplitudes (1 : 3.2 : 5.2 : 7.8 against
//! 1 : 4.6 : 8.3 : 12.0), as a branch F ∝ s^n with n ≈ 1.2–1.3 does. The law is the
//! loading and unloading of the Edinburgh elasto-plastic model (Thakur, Morrissey et al.
//! 2014, LIGGGHTS `edinburgh`) without adhesion, with the plastic law's geometry:
//!
//! * loading, per contact: F = k₁ δⁿ with k₁ = 2πR p_F δ_ref^{1−n}, δ_ref = R/100: the mean
//!   pressure on the truncated contact (r² ≈ 2Rδ, Eq. 33) is p_F (δ/δ_ref)^{n−1}, p_F the
//!   flow pressure at δ_ref; n = 1 is Eq. 35's perfectly plastic contact;
//! * unloading and elastic reloading, either
//!   - `power` (Edinburgh): F = k₂(δⁿ − δ_pⁿ), k₂ = k₁/λ_P, with the plastic overlap
//!     δ_pⁿ = (1 − λ_P) δ_maxⁿ (λ_P the plasticity ratio: 1 nonlinear elastic, → 0
//!     rigid-plastic); its elastic energy grows with the force as the loading work does,
//!   - or `hertzian` (Thornton's construction on the truncated contact): Hertz with the
//!     granule's E* from the flattened contact of radius a_max (a² = 2Rδ − δ², Eq. 33),
//!     F = (4/3)E*√R_p (δ − δ_p)^{3/2}, R_p = 4E* a_max³/(3F_max),
//!     δ_p = δ_max − a_max²/R_p (≥ 0); its elastic energy 0.3 F_max²/(E* a_max) grows
//!     slower than the loading work, which keeps e_eq level over Table 6's amplitudes.

use super::error::{LawError, positive};
use super::{History, Kinematics, NormalLaw, advance_maximum, on_loading_curve};
use crate::math::{PI, Real};

/// Reference overlap of the flow pressure as a fraction of R.
pub const REFERENCE_OVERLAP_PER_RADIUS: Real = 0.01;

/// The unloading of the power-law plastic contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PowerUnloading {
    /// F = k₂(δⁿ − δ_pⁿ), k₂ = k₁/λ_P.
    Power {
        /// Plasticity ratio λ_P = k₁/k₂ (0 < λ_P ≤ 1).
        plasticity_ratio: Real,
    },
    /// Hertz from the flattened contact with the paper's E* at the contact radius R/10,
    /// scaled by (a_max/(R/10))^β: the contact's unloading modulus rises with its size.
    Hertzian {
        /// E* at a_max = R/10, Pa.
        e_star: Real,
        /// β ≥ 0 (0: a constant E*).
        modulus_exponent: Real,
    },
}

/// The power-law plastic point contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PowerLawPlastic {
    /// Effective radius R*, m.
    pub radius: Real,
    /// Flow pressure p_F at the reference overlap R/100, Pa.
    pub flow_pressure: Real,
    /// Exponent n of the loading branch (1 ≤ n ≤ 3).
    pub exponent: Real,
    /// The unloading.
    pub unloading: PowerUnloading,
    /// k₁, N/mⁿ.
    k1: Real,
}

impl PowerLawPlastic {
    /// A law from R (m), p_F (Pa), n and its unloading.
    pub fn new(radius: Real, flow_pressure: Real, exponent: Real, unloading: PowerUnloading) -> Result<Self, LawError> {
        let radius = positive("radius_m", radius)?;
        let flow_pressure = positive("flow_pressure_pa", flow_pressure)?;
        if !(1.0..=3.0).contains(&exponent) {
            return Err(LawError {
                parameter: "flow_exponent",
                value: exponent,
                allowed: "[1, 3]".into(),
            });
        }
        match unloading {
            PowerUnloading::Power { plasticity_ratio } if !(plasticity_ratio > 0.0 && plasticity_ratio <= 1.0) => {
                return Err(LawError {
                    parameter: "plasticity_ratio",
                    value: plasticity_ratio,
                    allowed: "(0, 1]".into(),
                });
            }
            PowerUnloading::Hertzian {
                e_star,
                modulus_exponent,
            } => {
                positive("youngs_modulus_pa", e_star)?;
                if !(0.0..=2.0).contains(&modulus_exponent) {
                    return Err(LawError {
                        parameter: "modulus_exponent",
                        value: modulus_exponent,
                        allowed: "[0, 2]".into(),
                    });
                }
            }
            _ => {}
        }
        let d_ref = REFERENCE_OVERLAP_PER_RADIUS * radius;
        Ok(PowerLawPlastic {
            radius,
            flow_pressure,
            exponent,
            unloading,
            k1: 2.0 * PI * radius * flow_pressure * d_ref.powf(1.0 - exponent),
        })
    }

    /// k₁ of the loading branch F = k₁δⁿ, N/mⁿ.
    pub fn loading_coefficient(&self) -> Real {
        self.k1
    }

    /// λ_P of the power unloading (`None` for the Hertzian).
    pub fn plasticity_ratio(&self) -> Option<Real> {
        match self.unloading {
            PowerUnloading::Power { plasticity_ratio } => Some(plasticity_ratio),
            PowerUnloading::Hertzian { .. } => None,
        }
    }

    /// k₂ = k₁/λ_P of the power unloading branch, N/mⁿ (k₁ for the Hertzian).
    pub fn unloading_coefficient(&self) -> Real {
        self.k1 / self.plasticity_ratio().unwrap_or(1.0)
    }

    /// The Hertzian unloading from δ_max: (R_p, δ_p) in m, and the modulus, Pa.
    fn hertz_unloading(&self, max_overlap: Real) -> (Real, Real, Real) {
        let PowerUnloading::Hertzian {
            e_star,
            modulus_exponent,
        } = self.unloading
        else {
            return (self.radius, max_overlap, 0.0);
        };
        let a2 = self.contact_radius_sq(max_overlap);
        let f = self.loading_force(max_overlap);
        if f <= 0.0 || a2 <= 0.0 {
            return (self.radius, max_overlap, e_star);
        }
        let e_star = e_star * (a2.sqrt() / (0.1 * self.radius)).powf(modulus_exponent);
        let r_p = 4.0 * e_star * a2 * a2.sqrt() / (3.0 * f);
        // the elastic part a²/R_p cannot exceed the overlap: then R_p = a²/δ_max, δ_p = 0
        let r_p = r_p.max(a2 / max_overlap);
        (r_p, (max_overlap - a2 / r_p).max(0.0), e_star)
    }

    /// Loading force k₁δⁿ, N.
    pub fn loading_force(&self, s: Real) -> Real {
        self.k1 * s.max(0.0).powf(self.exponent)
    }

    /// Plastic overlap after unloading from δ_max, m: δ_max (1 − λ_P)^{1/n} (power),
    /// δ_max − a_max²/R_p (Hertzian).
    pub fn plastic_overlap(&self, max_overlap: Real) -> Real {
        match self.unloading {
            PowerUnloading::Power { plasticity_ratio } => {
                max_overlap * (1.0 - plasticity_ratio).max(0.0).powf(1.0 / self.exponent)
            }
            PowerUnloading::Hertzian { .. } => self.hertz_unloading(max_overlap).1,
        }
    }

    /// Unloading force on the branch from δ_max, N.
    pub fn unloading_force(&self, s: Real, max_overlap: Real) -> Real {
        let n = self.exponent;
        let plastic = self.plastic_overlap(max_overlap);
        match self.unloading {
            PowerUnloading::Power { .. } => {
                (self.unloading_coefficient() * (s.max(0.0).powf(n) - plastic.powf(n))).max(0.0)
            }
            PowerUnloading::Hertzian { .. } => {
                let (r_p, _, e_star) = self.hertz_unloading(max_overlap);
                4.0 / 3.0 * e_star * r_p.sqrt() * (s - plastic).max(0.0).powf(1.5)
            }
        }
    }

    /// Tangent stiffness on the unloading branch from δ_max, N/m.
    fn unloading_stiffness(&self, s: Real, max_overlap: Real) -> Real {
        let plastic = self.plastic_overlap(max_overlap);
        if s <= plastic {
            return 0.0;
        }
        match self.unloading {
            PowerUnloading::Power { .. } => self.exponent * self.unloading_coefficient() * s.powf(self.exponent - 1.0),
            PowerUnloading::Hertzian { .. } => {
                let (r_p, _, e_star) = self.hertz_unloading(max_overlap);
                2.0 * e_star * r_p.sqrt() * (s - plastic).sqrt()
            }
        }
    }

    /// Eq. (33): contact radius² r² = 2R δ − δ², m².
    pub fn contact_radius_sq(&self, s: Real) -> Real {
        (2.0 * self.radius * s - s * s).max(0.0)
    }

    /// Work released from δ_max to δ_p, J: k₂[(δ_max^{n+1} − δ_p^{n+1})/(n+1) − δ_pⁿ(δ_max − δ_p)]
    /// (power), (2/5)F_max(δ_max − δ_p) (Hertzian).
    pub fn released_work(&self, max_overlap: Real) -> Real {
        let (n, m) = (self.exponent, max_overlap);
        let p = self.plastic_overlap(m);
        match self.unloading {
            PowerUnloading::Power { .. } => {
                self.unloading_coefficient() * ((m.powf(n + 1.0) - p.powf(n + 1.0)) / (n + 1.0) - p.powf(n) * (m - p))
            }
            PowerUnloading::Hertzian { .. } => 0.4 * self.loading_force(m) * (m - p),
        }
    }
}

impl NormalLaw for PowerLawPlastic {
    fn raw_force(&self, k: &Kinematics, h: &History) -> Real {
        if k.overlap >= h.max_overlap {
            self.loading_force(k.overlap)
        } else {
            self.unloading_force(k.overlap, h.max_overlap)
        }
    }
    fn stiffness(&self, k: &Kinematics, h: &History) -> Real {
        let (s, n) = (k.overlap.max(0.0), self.exponent);
        if on_loading_curve(k.overlap, k.rate, h) {
            return n * self.k1 * s.powf(n - 1.0);
        }
        self.unloading_stiffness(s, h.max_overlap)
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        let s = k.overlap;
        if advance_maximum(s, k.rate, self.loading_force(s), h) {
            h.plastic_overlap = self.plastic_overlap(s);
        }
    }
    fn closed_loading_work(&self, s: Real) -> Option<Real> {
        Some(self.loading_force(s) * s.max(0.0) / (self.exponent + 1.0))
    }
    fn closed_released_work(&self, h: &History) -> Option<Real> {
        Some(self.released_work(h.max_overlap))
    }
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
        k.overlap - h.plastic_overlap
    }
}
