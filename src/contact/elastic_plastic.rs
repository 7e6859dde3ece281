//! The Antonyuk–Tomas elastic-plastic model (Eqs. 22–32): Hertz up to the yield overlap
//! s_F, then F = πR p_F κ_A(s) s; unloading Hertzian (R_p) or linear (k_U).

use super::error::LawError;
use super::unloading::Unloading;
use super::yield_point::YieldPoint;
use super::yield_then_unload::{YieldThenUnload, yield_then_unload_law};
use super::{History, Kinematics, NormalLaw};
use crate::math::{PI, Real, pow3_2};

/// Elastic-plastic point contact of the paper. For compression wrap it in
/// [`super::Compressed`] (Eq. 32: F = πR1 p_F κ_A s/2 with total s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticPlastic {
    /// E*, R*, p_F.
    pub yield_point: YieldPoint,
    /// Unloading and elastic reloading below the previous maximum.
    pub unloading: Unloading,
    yield_overlap: Real,
}

impl ElasticPlastic {
    /// A law from its yield point and unloading. Linear unloading needs
    /// k_U ≥ πR p_F (the large-overlap loading stiffness).
    pub fn new(yield_point: YieldPoint, unloading: Unloading) -> Result<Self, LawError> {
        let unloading = match unloading {
            Unloading::Linear { stiffness } => Unloading::linear(stiffness, Self::min_linear_unloading(&yield_point))?,
            u => u,
        };
        Ok(ElasticPlastic {
            yield_point,
            unloading,
            yield_overlap: yield_point.yield_overlap(),
        })
    }

    /// Smallest linear unloading stiffness that cannot release more than the loading
    /// work: πR p_F, N/m.
    pub fn min_linear_unloading(y: &YieldPoint) -> Real {
        PI * y.radius * y.yield_pressure
    }

    /// Yield overlap s_F (Eq. 27), m.
    pub fn yield_overlap(&self) -> Real {
        self.yield_overlap
    }

    fn hertz_coefficient(&self) -> Real {
        2.0 / 3.0 * self.yield_point.e_star * self.yield_point.radius.sqrt()
    }

    /// Eqs. (6) and (25): loading force, N.
    #[inline]
    pub fn loading_force(&self, s: Real) -> Real {
        if s <= self.yield_overlap {
            self.hertz_coefficient() * pow3_2(s)
        } else {
            let y = &self.yield_point;
            PI * y.radius * y.yield_pressure * (1.0 - (self.yield_overlap / s).cbrt() / 3.0) * s
        }
    }

    /// Eqs. (8) and (30): loading stiffness, N/m.
    #[inline]
    pub fn loading_stiffness(&self, s: Real) -> Real {
        if s <= self.yield_overlap {
            self.yield_point.e_star * (self.yield_point.radius * s.max(0.0)).sqrt()
        } else {
            self.yield_point.elastic_plastic_stiffness(s)
        }
    }

    /// Eq. (39) for a point contact plus Eq. (12) below yield: loading work to `s`, J.
    pub fn loading_work(&self, s: Real) -> Real {
        let y = &self.yield_point;
        let sf = self.yield_overlap;
        if s <= sf {
            0.4 * self.loading_force(s) * s
        } else {
            let w_el = 0.4 * y.yield_force() * sf;
            let c = 0.5 * PI * y.radius * y.yield_pressure;
            w_el + c * (s * s - 0.6 * sf * sf - 0.4 * sf.cbrt() * s.powf(5.0 / 3.0))
        }
    }

    /// Contact radius², m² (Hertz geometry, r² = R s).
    pub fn contact_radius_sq(&self, s: Real) -> Real {
        self.yield_point.radius * s.max(0.0)
    }
}

impl YieldThenUnload for ElasticPlastic {
    fn e_star(&self) -> Real {
        self.yield_point.e_star
    }
    fn radius(&self) -> Real {
        self.yield_point.radius
    }
    fn yield_overlap(&self) -> Real {
        ElasticPlastic::yield_overlap(self)
    }
    fn unloading(&self) -> &Unloading {
        &self.unloading
    }
    fn loading_force(&self, s: Real) -> Real {
        ElasticPlastic::loading_force(self, s)
    }
    fn loading_stiffness(&self, s: Real) -> Real {
        ElasticPlastic::loading_stiffness(self, s)
    }
    fn loading_work(&self, s: Real) -> Real {
        ElasticPlastic::loading_work(self, s)
    }
    fn contact_radius_sq(&self, s: Real) -> Real {
        ElasticPlastic::contact_radius_sq(self, s)
    }
}

yield_then_unload_law!(ElasticPlastic);
