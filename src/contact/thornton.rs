//! Thornton (1997): elastic-perfectly plastic sphere, usual modulus, Hertz geometry
//! a² = Rδ, Hertzian unloading with the enlarged radius R_p = 4E a_max³/(3F_max)
//! (docs/PHYSICS.md §4). Its restitution is [`crate::closed_form::restitution::thornton`].

use super::elastic_perfectly_plastic::{ElasticPerfectlyPlastic, PlasticGeometry};
use super::error::{LawError, positive};
use super::unloading::Unloading;
use super::yield_point::YieldPoint;
use super::{History, Kinematics, NormalLaw};
use crate::math::Real;

/// Thornton's law, parameterised as in his paper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thornton {
    inner: ElasticPerfectlyPlastic,
    /// Usual effective modulus E (F = (4/3)E√R δ^{3/2}), Pa.
    pub e_usual: Real,
    /// Limiting contact pressure p_y, Pa.
    pub yield_pressure: Real,
}

impl Thornton {
    /// From the *usual* effective modulus (Pa), R* (m) and p_y (Pa).
    pub fn new(e_usual: Real, radius: Real, yield_pressure: Real) -> Result<Self, LawError> {
        let e = positive("youngs_modulus_pa", e_usual)?;
        let y = YieldPoint::new(2.0 * e, radius, yield_pressure)?;
        Ok(Thornton {
            inner: ElasticPerfectlyPlastic::with_geometry(y, PlasticGeometry::Hertz, Unloading::Hertzian)?,
            e_usual: e,
            yield_pressure,
        })
    }

    /// The equivalent elastic-perfectly plastic law (Hertz geometry, Hertzian unloading).
    pub fn as_elastic_perfectly_plastic(&self) -> &ElasticPerfectlyPlastic {
        &self.inner
    }

    /// Yield velocity v_y = (πp_y/(2E))²√(2p_y/(5ρ)) for density `rho` (kg/m³), m/s.
    pub fn yield_velocity(&self, rho: Real) -> Real {
        self.inner.yield_point.yield_velocity(rho)
    }
}

impl NormalLaw for Thornton {
    fn raw_force(&self, k: &Kinematics, h: &History) -> Real {
        self.inner.raw_force(k, h)
    }
    fn stiffness(&self, k: &Kinematics, h: &History) -> Real {
        self.inner.stiffness(k, h)
    }
    fn advance(&self, k: &Kinematics, h: &mut History) {
        self.inner.advance(k, h)
    }
    fn kink_overlap(&self) -> Option<Real> {
        Some(self.inner.yield_overlap())
    }
    fn closed_loading_work(&self, s: Real) -> Option<Real> {
        self.inner.closed_loading_work(s)
    }
    fn closed_released_work(&self, h: &History) -> Option<Real> {
        self.inner.closed_released_work(h)
    }
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
        self.inner.separation_gap(k, h)
    }
}
