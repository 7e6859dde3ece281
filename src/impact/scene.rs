//! What hits what, and how fast.

use crate::contact::error::{LawError, non_negative, positive};
use crate::contact::tangential::CundallStrack;
use crate::contact::{AnyLaw, History, Kinematics, NormalLaw};
use crate::math::Real;
use crate::numerics::quadrature::integrate;
use crate::numerics::roots::{bracket_increasing, brent};

/// One impact. The law is the point-contact law between the granule and its partner,
/// already built with the effective modulus (Eq. 4, including the target's compliance
/// where wanted) and the effective radius (Eq. 5); `mass` is m* (Eq. 14).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImpactScene {
    /// Normal force law of the contact.
    pub law: AnyLaw,
    /// Effective mass m*, kg.
    pub mass: Real,
    /// Radius of the granule (lever arm of the tangential force), m.
    pub radius: Real,
    /// Moment of inertia factor, I = factor·m R² (0.4 for a solid sphere).
    pub inertia_factor: Real,
    /// Impact speed |v|, m/s.
    pub velocity: Real,
    /// Impact angle Θ from the normal, rad (0 = normal impact).
    pub angle: Real,
    /// Tangential law for oblique impacts (`None`: frictionless).
    pub tangential: Option<CundallStrack>,
    /// Distance to the target at t = 0, m (0: start at contact).
    pub initial_gap: Real,
    /// Body-force acceleration towards the target, m/s² (0: neglected).
    pub normal_gravity: Real,
    /// Spin at impact about the axis normal to the plane of impact, rad/s; positive is
    /// the sense of rolling in the direction of the tangential motion (ω = v_t/R rolls
    /// without slip).
    pub spin: Real,
    /// Load history of the contact before this impact (a granule compressed or hit
    /// before); the default is a virgin contact.
    pub initial_history: History,
}

impl ImpactScene {
    /// A normal impact at `velocity` (m/s) of effective mass `mass` (kg), radius `radius` (m).
    pub fn normal(law: AnyLaw, mass: Real, radius: Real, velocity: Real) -> Result<Self, LawError> {
        Ok(ImpactScene {
            law,
            mass: positive("mass_kg", mass)?,
            radius: positive("radius_m", radius)?,
            inertia_factor: 0.4,
            velocity: positive("velocity_m_per_s", velocity)?,
            angle: 0.0,
            tangential: None,
            initial_gap: 0.0,
            normal_gravity: 0.0,
            spin: 0.0,
            initial_history: History::default(),
        })
    }

    /// The same scene at an impact angle `angle` (rad, in [0, π/2)) with a tangential law.
    pub fn oblique(self, angle: Real, tangential: CundallStrack) -> Result<Self, LawError> {
        let angle = non_negative("angle_rad", angle)?;
        if angle >= std::f64::consts::FRAC_PI_2 {
            return Err(LawError {
                parameter: "angle_deg",
                value: angle.to_degrees(),
                allowed: "[0, 90)".into(),
            });
        }
        Ok(ImpactScene {
            angle,
            tangential: Some(tangential),
            ..self
        })
    }

    /// Normal component of the impact velocity, m/s.
    pub fn normal_velocity(&self) -> Real {
        self.velocity * self.angle.cos()
    }

    /// Tangential component of the impact velocity, m/s.
    pub fn tangential_velocity(&self) -> Real {
        self.velocity * self.angle.sin()
    }

    /// Whether the tangential degrees of freedom are integrated (an oblique impact, or
    /// a spinning granule).
    pub fn is_oblique(&self) -> bool {
        self.tangential.is_some() && (self.angle > 0.0 || self.spin != 0.0)
    }

    /// Moment of inertia, kg m².
    pub fn inertia(&self) -> Real {
        self.inertia_factor * self.mass * self.radius * self.radius
    }

    /// Normal kinetic energy at impact, J.
    pub fn normal_kinetic_energy(&self) -> Real {
        0.5 * self.mass * self.normal_velocity().powi(2)
    }

    /// Loading force of the law at zero rate, N.
    pub(crate) fn loading_force(&self, s: Real) -> Real {
        self.law.force(&Kinematics::at(s), &History::default())
    }

    /// Cheap estimate of the maximum overlap from F(s)·s ≈ 2.25 E_kin (between the linear
    /// 2 and the Hertzian 2.5), m; 0 when the impact energy is not representable. Used
    /// for error scales and budgets.
    pub(crate) fn rough_max_overlap(&self) -> Real {
        let e = self.normal_kinetic_energy();
        if e.is_nan() || e <= 0.0 {
            return 0.0;
        }
        let g = |s: Real| self.loading_force(s) * s - 2.25 * e;
        match bracket_increasing(g, 1e-3 * self.radius) {
            Some((lo, hi)) => brent(g, lo, hi, 1e-4 * lo).map_or(hi, |r| r.x),
            None => Real::INFINITY,
        }
    }

    /// Maximum overlap of the loading (zero rate), from the energy balance
    /// ∫F ds = E_kin (closed-form works where the law has them, quadrature otherwise), m.
    pub fn max_overlap_estimate(&self) -> Real {
        let e = self.normal_kinetic_energy();
        let rough = self.rough_max_overlap();
        if !(rough > 0.0 && rough.is_finite()) {
            return rough;
        }
        let kink = self.law.kink_overlap();
        let work = |s: Real| match (self.law.closed_loading_work(s), kink) {
            (Some(w), _) => w,
            (None, Some(k)) if k < s => {
                integrate(|x| self.loading_force(x), 0.0, k, 1e-12, 0.0).value
                    + integrate(|x| self.loading_force(x), k, s, 1e-12, 0.0).value
            }
            (None, _) => integrate(|x| self.loading_force(x), 0.0, s, 1e-12, 0.0).value,
        };
        match bracket_increasing(|s| work(s) - e, rough) {
            Some((lo, hi)) => brent(|s| work(s) - e, lo, hi, 1e-15 * lo).map_or(rough, |r| r.x),
            None => rough,
        }
    }

    /// Estimated contact time 3 s_max/v (π for a linear spring, 2.94 for Hertz), s.
    pub fn contact_time_estimate(&self) -> Real {
        3.0 * self.rough_max_overlap() / self.normal_velocity()
    }
}
