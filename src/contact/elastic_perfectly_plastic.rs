//! Elastic-perfectly plastic contact in its force-continuous form (docs/PHYSICS.md §5.9):
//! Hertz up to s_F, then F = F_F + k_p (s − s_F) with a constant plastic stiffness.
//! The paper's Eq. (41) uses the truncation geometry (k_p = 2πR p_F per contact, i.e.
//! πR1 p_F per total compression displacement); Thornton (1997) uses the Hertz
//! geometry a² = R s (k_p = πR p_F), see [`super::thornton`].

use super::error::LawError;
use super::unloading::Unloading;
use super::yield_point::YieldPoint;
use super::yield_then_unload::{YieldThenUnload, yield_then_unload_law};
use super::{History, Kinematics, NormalLaw};
use crate::math::{PI, Real, pow3_2};

/// Contact geometry of the plastic range.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlasticGeometry {
    /// a² = R s: plastic stiffness πR p_F (Thornton 1997).
    Hertz,
    /// a² ≈ 2R s (Eq. 33): plastic stiffness 2πR p_F (Eqs. 35, 41).
    Truncation,
}

impl PlasticGeometry {
    fn factor(self) -> Real {
        match self {
            PlasticGeometry::Hertz => 1.0,
            PlasticGeometry::Truncation => 2.0,
        }
    }
}

/// Elastic-perfectly plastic point contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticPerfectlyPlastic {
    /// E*, R*, p_F.
    pub yield_point: YieldPoint,
    /// Geometry of the plastic range.
    pub geometry: PlasticGeometry,
    /// Unloading branch.
    pub unloading: Unloading,
    yield_overlap: Real,
    yield_force: Real,
}

impl ElasticPerfectlyPlastic {
    /// The paper's law (truncation geometry, Eq. 41 made force-continuous).
    pub fn new(yield_point: YieldPoint, unloading: Unloading) -> Result<Self, LawError> {
        Self::with_geometry(yield_point, PlasticGeometry::Truncation, unloading)
    }

    /// A law with an explicit plastic geometry. Linear unloading needs k_U ≥ k_p.
    pub fn with_geometry(
        yield_point: YieldPoint,
        geometry: PlasticGeometry,
        unloading: Unloading,
    ) -> Result<Self, LawError> {
        let kp = geometry.factor() * PI * yield_point.radius * yield_point.yield_pressure;
        let unloading = match unloading {
            Unloading::Linear { stiffness } => Unloading::linear(stiffness, kp)?,
            u => u,
        };
        Ok(ElasticPerfectlyPlastic {
            yield_point,
            geometry,
            unloading,
            yield_overlap: yield_point.yield_overlap(),
            yield_force: yield_point.yield_force(),
        })
    }

    /// Plastic stiffness k_p, N/m.
    pub fn plastic_stiffness(&self) -> Real {
        self.geometry.factor() * PI * self.yield_point.radius * self.yield_point.yield_pressure
    }

    /// Yield overlap s_F, m.
    pub fn yield_overlap(&self) -> Real {
        self.yield_overlap
    }

    /// Loading force, N: Hertz (Eq. 6) below s_F, F_F + k_p(s − s_F) above.
    #[inline]
    pub fn loading_force(&self, s: Real) -> Real {
        if s <= self.yield_overlap {
            2.0 / 3.0 * self.yield_point.e_star * self.yield_point.radius.sqrt() * pow3_2(s)
        } else {
            self.yield_force + self.plastic_stiffness() * (s - self.yield_overlap)
        }
    }

    /// Loading stiffness, N/m.
    #[inline]
    pub fn loading_stiffness(&self, s: Real) -> Real {
        if s <= self.yield_overlap {
            self.yield_point.e_star * (self.yield_point.radius * s.max(0.0)).sqrt()
        } else {
            self.plastic_stiffness()
        }
    }

    /// Loading work to `s`, J: (2/5)F_F s_F + F_F x + ½k_p x², x = s − s_F.
    pub fn loading_work(&self, s: Real) -> Real {
        if s <= self.yield_overlap {
            0.4 * self.loading_force(s) * s
        } else {
            let x = s - self.yield_overlap;
            0.4 * self.yield_force * self.yield_overlap + self.yield_force * x + 0.5 * self.plastic_stiffness() * x * x
        }
    }

    /// Contact radius², m²: R s below yield, R s_F + (k_p/(πp_F))(s − s_F) above.
    pub fn contact_radius_sq(&self, s: Real) -> Real {
        let r = self.yield_point.radius;
        if s <= self.yield_overlap {
            r * s.max(0.0)
        } else {
            r * self.yield_overlap + self.geometry.factor() * r * (s - self.yield_overlap)
        }
    }
}

impl YieldThenUnload for ElasticPerfectlyPlastic {
    fn e_star(&self) -> Real {
        self.yield_point.e_star
    }
    fn radius(&self) -> Real {
        self.yield_point.radius
    }
    fn yield_overlap(&self) -> Real {
        ElasticPerfectlyPlastic::yield_overlap(self)
    }
    fn unloading(&self) -> &Unloading {
        &self.unloading
    }
    fn loading_force(&self, s: Real) -> Real {
        ElasticPerfectlyPlastic::loading_force(self, s)
    }
    fn loading_stiffness(&self, s: Real) -> Real {
        ElasticPerfectlyPlastic::loading_stiffness(self, s)
    }
    fn loading_work(&self, s: Real) -> Real {
        ElasticPerfectlyPlastic::loading_work(self, s)
    }
    fn contact_radius_sq(&self, s: Real) -> Real {
        ElasticPerfectlyPlastic::contact_radius_sq(self, s)
    }
}

yield_then_unload_law!(ElasticPerfectlyPlastic);
