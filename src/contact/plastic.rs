//! Perfectly plastic contact (Eqs. 33–36, 40): truncation geometry r² ≈ 2R s per contact,
//! F = 2πR p_F s per contact, which in compression (total s) is Eq. (35),
//! F = πR1 p_F s with k = πR1 p_F (Eq. 36).

use super::error::{LawError, positive};
use super::unloading::Unloading;
use super::{History, Kinematics, NormalLaw, advance_maximum, on_loading_curve};
use crate::math::{PI, Real};

/// Perfectly plastic point contact with a linear (or rigid) unloading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plastic {
    /// Effective radius R*, m.
    pub radius: Real,
    /// Plastic yield pressure p_F, Pa.
    pub yield_pressure: Real,
    /// Unloading: `Linear` (k_U ≥ 2πR p_F) or `Rigid`.
    pub unloading: Unloading,
}

impl Plastic {
    /// A plastic law; Hertzian unloading is not defined for it (no elastic modulus).
    pub fn new(radius: Real, yield_pressure: Real, unloading: Unloading) -> Result<Self, LawError> {
        let radius = positive("radius_m", radius)?;
        let yield_pressure = positive("yield_pressure_pa", yield_pressure)?;
        let kl = 2.0 * PI * radius * yield_pressure;
        let unloading = match unloading {
            Unloading::Linear { stiffness } => Unloading::linear(stiffness, kl)?,
            Unloading::Rigid => Unloading::Rigid,
            Unloading::Hertzian => {
                return Err(LawError {
                    parameter: "unloading",
                    value: f64::NAN,
                    allowed: "\"linear\" or \"rigid\" for the plastic law".into(),
                });
            }
        };
        Ok(Plastic {
            radius,
            yield_pressure,
            unloading,
        })
    }

    /// Loading stiffness of the point contact, 2πR p_F, N/m (the granule stiffness
    /// k_n,pl,g of Table 3).
    pub fn loading_stiffness(&self) -> Real {
        2.0 * PI * self.radius * self.yield_pressure
    }

    /// Loading force 2πR p_F s, N.
    pub fn loading_force(&self, s: Real) -> Real {
        self.loading_stiffness() * s.max(0.0)
    }

    /// Eq. (33): contact radius² r² = 2R s − s², m².
    pub fn contact_radius_sq(&self, s: Real) -> Real {
        (2.0 * self.radius * s - s * s).max(0.0)
    }
}

impl NormalLaw for Plastic {
    fn raw_force(&self, k: &Kinematics, h: &History) -> Real {
        if k.overlap >= h.max_overlap {
            self.loading_force(k.overlap)
        } else {
            self.unloading.force(0.0, k.overlap, h)
        }
    }
    fn stiffness(&self, k: &Kinematics, h: &History) -> Real {
        if on_loading_curve(k.overlap, k.rate, h) {
            return self.loading_stiffness();
        }
        match self.unloading {
            Unloading::Linear { stiffness } if k.overlap > h.plastic_overlap || k.overlap >= h.max_overlap => stiffness,
            _ => 0.0,
        }
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        let s = k.overlap;
        if advance_maximum(s, k.rate, self.loading_force(s), h) {
            self.unloading
                .set_curve(0.0, s, h.max_force, self.contact_radius_sq(s), 0.5 * h.max_force * s, h);
        }
    }
    fn closed_loading_work(&self, s: Real) -> Option<Real> {
        Some(0.5 * self.loading_force(s) * s)
    }
    fn closed_released_work(&self, h: &History) -> Option<Real> {
        Some(self.unloading.released_work(h))
    }
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
        k.overlap - h.plastic_overlap
    }
}

/// Eq. (34): contact radius in compression r = √(R1 s) with s the total displacement, m.
pub fn compression_contact_radius(radius: Real, s_total: Real) -> Real {
    (radius * s_total.max(0.0)).sqrt()
}

/// Eq. (53): granule strength σ_max = (s_B/R1) p_F at the breakage displacement s_B
/// (total), Pa.
pub fn breakage_strength(radius: Real, breakage_displacement: Real, yield_pressure: Real) -> Real {
    breakage_displacement / radius * yield_pressure
}
