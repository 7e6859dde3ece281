//! One enum over every normal law of the core, for callers that choose the law at run
//! time (the rigs, the API). Static dispatch by `match`.

use super::elastic_perfectly_plastic::ElasticPerfectlyPlastic;
use super::elastic_plastic::ElasticPlastic;
use super::hertz::Hertz;
use super::hertz_damped::HertzDamped;
use super::kelvin_voigt::KelvinVoigt;
use super::maxwell::Maxwell;
use super::plastic::Plastic;
use super::power_law_plastic::PowerLawPlastic;
use super::thornton::Thornton;
use super::walton_braun::WaltonBraun;
use super::{ContactEnd, History, Kinematics, NormalLaw};
use crate::math::Real;

/// Any normal force law of the core (point contact).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AnyLaw {
    /// Eqs. 6, 8.
    Hertz(Hertz),
    /// Eqs. 22–32.
    ElasticPlastic(ElasticPlastic),
    /// Eqs. 33–36.
    Plastic(Plastic),
    /// Eq. 41, force-continuous (docs/PHYSICS.md §5.9).
    ElasticPerfectlyPlastic(ElasticPerfectlyPlastic),
    /// Eq. 46.
    WaltonBraun(WaltonBraun),
    /// Thornton 1997.
    Thornton(Thornton),
    /// Linear spring-dashpot.
    KelvinVoigt(KelvinVoigt),
    /// Spring and dashpot in series.
    Maxwell(Maxwell),
    /// Brilliantov viscoelastic Hertz.
    HertzDamped(HertzDamped),
    /// Beyond the paper: flow pressure rising with the contact size (Edinburgh-type).
    PowerLawPlastic(PowerLawPlastic),
}

impl AnyLaw {
    /// The same law with its elastic stiffness scaled by `factor` (a granule of a
    /// population stiffer or softer than the mean): E* for the Hertz-type laws (the yield
    /// pressure kept), k_L and k_U for Walton–Braun, k for the spring laws; the plastic
    /// law, which has no elastic stiffness, is returned unchanged.
    pub fn with_stiffness_factor(&self, factor: Real) -> Result<AnyLaw, super::error::LawError> {
        use super::walton_braun::WaltonBraunUnloading as Wbu;
        let f = super::error::positive("stiffness_factor", factor)?;
        let yp = |y: &super::yield_point::YieldPoint| {
            super::yield_point::YieldPoint::new(f * y.e_star, y.radius, y.yield_pressure)
        };
        let linear = |u: super::unloading::Unloading| match u {
            super::unloading::Unloading::Linear { stiffness } => super::unloading::Unloading::Linear {
                stiffness: f * stiffness,
            },
            other => other,
        };
        Ok(match *self {
            AnyLaw::Hertz(l) => AnyLaw::Hertz(Hertz::new(f * l.e_star, l.radius)?),
            AnyLaw::HertzDamped(l) => {
                AnyLaw::HertzDamped(HertzDamped::new(f * l.e_star, l.radius, l.dissipation_time, l.end)?)
            }
            AnyLaw::ElasticPlastic(l) => {
                AnyLaw::ElasticPlastic(ElasticPlastic::new(yp(&l.yield_point)?, linear(l.unloading))?)
            }
            AnyLaw::ElasticPerfectlyPlastic(l) => AnyLaw::ElasticPerfectlyPlastic(
                ElasticPerfectlyPlastic::with_geometry(yp(&l.yield_point)?, l.geometry, linear(l.unloading))?,
            ),
            AnyLaw::Thornton(l) => AnyLaw::Thornton(Thornton::new(
                f * l.e_usual,
                l.as_elastic_perfectly_plastic().yield_point.radius,
                l.yield_pressure,
            )?),
            AnyLaw::WaltonBraun(l) => AnyLaw::WaltonBraun(match l.unloading {
                Wbu::Constant(k_u) => WaltonBraun::new(f * l.loading_stiffness, f * k_u)?,
                Wbu::ForceDependent(slope) => WaltonBraun::force_dependent(f * l.loading_stiffness, slope)?,
            }),
            AnyLaw::KelvinVoigt(l) => AnyLaw::KelvinVoigt(KelvinVoigt::new(f * l.stiffness, l.damping, l.end)?),
            AnyLaw::Maxwell(l) => AnyLaw::Maxwell(Maxwell::new(f * l.stiffness, l.damping)?),
            AnyLaw::Plastic(l) => AnyLaw::Plastic(l),
            AnyLaw::PowerLawPlastic(l) => AnyLaw::PowerLawPlastic(l),
        })
    }

    /// Contact radius on the loading branch at per-contact overlap `s` (m), m: Eq. 3
    /// (r² = R s) for Hertz-geometry laws, Eq. 33 (r² = 2R s − s²) for the plastic law,
    /// the truncation or Hertz geometry of the elastic-perfectly plastic law. `None` for
    /// the spring and dashpot laws, which have no contact geometry.
    pub fn contact_radius(&self, s: Real) -> Option<Real> {
        let r_sq = match self {
            AnyLaw::Hertz(l) => return Some(l.contact_radius(s)),
            AnyLaw::HertzDamped(l) => l.radius * s.max(0.0),
            AnyLaw::ElasticPlastic(l) => l.contact_radius_sq(s),
            AnyLaw::Plastic(l) => l.contact_radius_sq(s),
            AnyLaw::PowerLawPlastic(l) => l.contact_radius_sq(s),
            AnyLaw::ElasticPerfectlyPlastic(l) => l.contact_radius_sq(s),
            AnyLaw::Thornton(l) => l.as_elastic_perfectly_plastic().contact_radius_sq(s),
            AnyLaw::WaltonBraun(_) | AnyLaw::KelvinVoigt(_) | AnyLaw::Maxwell(_) => return None,
        };
        Some(r_sq.max(0.0).sqrt())
    }

    /// The law's API name (`type` in JSON).
    pub fn name(&self) -> &'static str {
        match self {
            AnyLaw::Hertz(_) => "hertz",
            AnyLaw::ElasticPlastic(_) => "elastic_plastic",
            AnyLaw::Plastic(_) => "plastic",
            AnyLaw::ElasticPerfectlyPlastic(_) => "elastic_perfectly_plastic",
            AnyLaw::WaltonBraun(_) => "walton_braun",
            AnyLaw::Thornton(_) => "thornton",
            AnyLaw::KelvinVoigt(_) => "kelvin_voigt",
            AnyLaw::Maxwell(_) => "maxwell",
            AnyLaw::HertzDamped(_) => "hertz_damped",
            AnyLaw::PowerLawPlastic(_) => "power_law_plastic",
        }
    }

    /// The parameter that sets the law's stiffness (its API name), the one to change when
    /// a scene leaves the law's validity domain.
    pub fn stiffness_parameter(&self) -> &'static str {
        match self {
            AnyLaw::Hertz(_) | AnyLaw::HertzDamped(_) => "youngs_modulus_pa",
            AnyLaw::ElasticPlastic(_)
            | AnyLaw::ElasticPerfectlyPlastic(_)
            | AnyLaw::Thornton(_)
            | AnyLaw::Plastic(_) => "yield_pressure_pa",
            AnyLaw::PowerLawPlastic(_) => "flow_pressure_pa",
            AnyLaw::WaltonBraun(_) => "loading_stiffness_n_per_m",
            AnyLaw::KelvinVoigt(_) | AnyLaw::Maxwell(_) => "stiffness_n_per_m",
        }
    }
}

macro_rules! dispatch {
    ($self:ident, $l:ident => $e:expr) => {
        match $self {
            AnyLaw::Hertz($l) => $e,
            AnyLaw::ElasticPlastic($l) => $e,
            AnyLaw::Plastic($l) => $e,
            AnyLaw::ElasticPerfectlyPlastic($l) => $e,
            AnyLaw::WaltonBraun($l) => $e,
            AnyLaw::Thornton($l) => $e,
            AnyLaw::KelvinVoigt($l) => $e,
            AnyLaw::Maxwell($l) => $e,
            AnyLaw::HertzDamped($l) => $e,
            AnyLaw::PowerLawPlastic($l) => $e,
        }
    };
}

impl NormalLaw for AnyLaw {
    #[inline]
    fn raw_force(&self, k: &Kinematics, h: &History) -> Real {
        dispatch!(self, l => l.raw_force(k, h))
    }
    #[inline]
    fn force(&self, k: &Kinematics, h: &History) -> Real {
        dispatch!(self, l => l.force(k, h))
    }
    fn forces_into(&self, overlaps: &[Real], rate: Real, h: &History, out: &mut Vec<Real>) {
        dispatch!(self, l => l.forces_into(overlaps, rate, h, out))
    }
    #[inline]
    fn stiffness(&self, k: &Kinematics, h: &History) -> Real {
        dispatch!(self, l => l.stiffness(k, h))
    }
    #[inline]
    fn advance(&self, k: &Kinematics, h: &mut History) {
        dispatch!(self, l => l.advance(k, h))
    }
    #[inline]
    fn internal_rate(&self, k: &Kinematics, h: &History) -> Real {
        dispatch!(self, l => l.internal_rate(k, h))
    }
    #[inline]
    fn damping(&self, k: &Kinematics, h: &History) -> Real {
        dispatch!(self, l => l.damping(k, h))
    }
    fn internal_relaxation_rate(&self) -> Real {
        dispatch!(self, l => l.internal_relaxation_rate())
    }
    fn has_internal_variable(&self) -> bool {
        dispatch!(self, l => l.has_internal_variable())
    }
    fn is_rate_dependent(&self) -> bool {
        dispatch!(self, l => l.is_rate_dependent())
    }
    fn contact_end(&self) -> ContactEnd {
        dispatch!(self, l => l.contact_end())
    }
    #[inline]
    fn separation_gap(&self, k: &Kinematics, h: &History) -> Real {
        dispatch!(self, l => l.separation_gap(k, h))
    }
    fn permanent_overlap(&self, h: &History) -> Real {
        dispatch!(self, l => l.permanent_overlap(h))
    }
    fn continues_past_separation(&self) -> bool {
        dispatch!(self, l => l.continues_past_separation())
    }
    fn max_displacement(&self, h: &History) -> Real {
        dispatch!(self, l => l.max_displacement(h))
    }
    fn kink_overlap(&self) -> Option<Real> {
        dispatch!(self, l => l.kink_overlap())
    }
    fn closed_loading_work(&self, s: Real) -> Option<Real> {
        dispatch!(self, l => l.closed_loading_work(s))
    }
    fn closed_released_work(&self, h: &History) -> Option<Real> {
        dispatch!(self, l => l.closed_released_work(h))
    }
    fn can_create_energy(&self) -> bool {
        dispatch!(self, l => l.can_create_energy())
    }
}
