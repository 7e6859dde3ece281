//! Cyclic hardening tied to the history (Eqs. 54–60), in total displacement.
//!
//! Cycle 1 at an amplitude is the contact law's own loading and unloading, except that a
//! given first-cycle plastic displacement s_pl,1 sets where the first unloading of a fresh
//! contact ends (a straight unloading from the top to s_pl,1). Each later cycle z reloads
//! a contact flattened by the plastic displacement P accumulated so far:
//! * elastically up to the granule's yield force F_F, which stays the same in every cycle
//!   (§4.3: "at the beginning of each cycle the granule behaves elastic only until the
//!   yield point"): for the Hertz-type laws Eq. 54, F = c[(s_el + P)^{3/2} − P^{3/2}] with
//!   c = E*√d/6 (the paper's E*), whose stiffness (Eq. 55/60) at the start of the reload
//!   is ¼E*√(dP); for the plastic law the straight line of its unloading stiffness;
//! * above F_F it flows plastically, the plastic displacement of the cycle
//!   s_pl,z = s_pl,1/z^α (Eq. 57) taken up in proportion to F − F_F up to the cycle's
//!   amplitude (a choice: the paper gives only the total per cycle). The plastic branch
//!   is then steeper than in cycle 1 (Fig. 27) and steepens as s_pl,z shrinks;
//! * it unloads elastically along the same elastic curve to the new permanent
//!   displacement P + s_pl,z.
//!
//! A load beyond the largest force of the contact leaves the cycles: plastic flow resumes
//! on the law's loading curve at the previous maximum (Figs. 29–30), and the next unloading
//! starts a new first cycle at the new amplitude.

use crate::contact::AnyLaw;
use crate::math::Real;

/// The elastic curve of the reloads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ElasticBranch {
    /// Eq. 54, F = c[(s_el + P)^e − P^e]: e = 3/2 and c = E*√d/6 (N/m^{3/2}) for the
    /// Hertz-type laws; e = n and c = k₂/2ⁿ for the power-law plastic law (its unloading
    /// branch in total displacement).
    Power {
        /// c, N/m^e.
        coefficient: Real,
        /// e.
        exponent: Real,
    },
    /// A straight line of this stiffness (the plastic law's unloading, both contacts in
    /// series), N/m.
    Linear {
        /// Stiffness, N/m.
        stiffness: Real,
    },
}

/// The parameters of the hardening.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hardening {
    /// The elastic curve of the reloads.
    pub elastic: ElasticBranch,
    /// Saturation exponent α (Eq. 57).
    pub alpha: Real,
    /// The granule's yield force F_F, N: the reloads are elastic up to it.
    pub yield_force: Real,
    /// The first cycle's plastic displacement s_pl,1 when given (m); `None`: the law's own.
    pub first_plastic: Option<Real>,
}

/// The top of a cycle, where it was reversed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Top {
    /// Displacement at the top, m.
    pub s: Real,
    /// Force at the top, N.
    pub f: Real,
    /// The permanent displacement the unloading ends at, m.
    pub permanent: Real,
    /// A straight unloading of this stiffness (the first cycle with s_pl,1 given), N/m.
    pub linear: Option<Real>,
}

/// One cycle z ≥ 2 under way (or a first cycle unloading to a given s_pl,1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// Cycle number at this amplitude.
    pub z: u32,
    /// Permanent displacement at the start of the cycle, m.
    pub prior: Real,
    /// The amplitude: the previous cycle's largest force, N.
    pub amplitude: Real,
    /// Plastic displacement of this cycle, s_pl,1/z^α, m.
    pub plastic: Real,
    /// The force up to which the reload is elastic, min(F_F, amplitude), N.
    pub yield_force: Real,
    /// After the reversal.
    pub top: Option<Top>,
}

impl Hardening {
    /// The plastic displacement of cycle z, m.
    pub fn plastic_displacement(&self, first: Real, z: u32) -> Real {
        first / (z.max(1) as Real).powf(self.alpha)
    }

    /// Eq. 54 inverted: the elastic displacement at force f on a contact flattened by P.
    pub fn elastic_displacement(&self, f: Real, prior: Real) -> Real {
        match self.elastic {
            ElasticBranch::Power { coefficient, exponent } => {
                let pe = prior.max(0.0).powf(exponent);
                (f.max(0.0) / coefficient + pe).powf(1.0 / exponent) - prior.max(0.0)
            }
            ElasticBranch::Linear { stiffness } => f.max(0.0) / stiffness,
        }
    }

    /// Eq. 54: the elastic force at elastic displacement s_el, N.
    pub fn elastic_force(&self, s_el: Real, prior: Real) -> Real {
        if s_el <= 0.0 {
            return 0.0;
        }
        match self.elastic {
            ElasticBranch::Power { coefficient, exponent } => {
                let p = prior.max(0.0);
                coefficient * ((s_el + p).powf(exponent) - p.powf(exponent))
            }
            ElasticBranch::Linear { stiffness } => stiffness * s_el,
        }
    }

    /// Eqs. 55/60: the elastic stiffness at elastic displacement s_el on a contact
    /// flattened by P, ¼E*√(d(s_el + P)) = (3/2)c√(s_el + P), N/m.
    pub fn elastic_stiffness(&self, s_el: Real, prior: Real) -> Real {
        match self.elastic {
            ElasticBranch::Power { coefficient, exponent } => {
                exponent * coefficient * (s_el.max(0.0) + prior.max(0.0)).powf(exponent - 1.0)
            }
            ElasticBranch::Linear { stiffness } => stiffness,
        }
    }

    /// The share of the cycle's plastic displacement taken up at force f (0 below the
    /// yield force, 1 at the amplitude; a step at the amplitude when F_F reaches it).
    fn plastic_fraction(c: &Cycle, f: Real) -> Real {
        let span = c.amplitude - c.yield_force;
        if span <= 1e-12 * c.amplitude {
            return if f >= c.amplitude { 1.0 } else { 0.0 };
        }
        ((f - c.yield_force) / span).clamp(0.0, 1.0)
    }

    /// Displacement on the loading branch of a cycle at force f, m.
    pub fn loading_displacement(&self, c: &Cycle, f: Real) -> Real {
        c.prior + self.elastic_displacement(f, c.prior) + c.plastic * Self::plastic_fraction(c, f)
    }

    /// Force of a cycle at displacement s (loading branch before the top, the elastic
    /// branch after it), N.
    pub fn force(&self, c: &Cycle, s: Real) -> Real {
        match c.top {
            Some(t) if s <= t.s => match t.linear {
                Some(k) => (k * (s - t.permanent)).max(0.0),
                None => self.elastic_force(s - t.permanent, c.prior),
            },
            _ => {
                // invert the increasing s(F) of the loading branch
                if s <= c.prior {
                    return 0.0;
                }
                let g = |f: Real| self.loading_displacement(c, f) - s;
                let mut hi = c.amplitude.max(1e-6);
                let mut n = 0;
                while g(hi) < 0.0 && n < 200 {
                    hi *= 2.0;
                    n += 1;
                }
                crate::numerics::roots::brent(g, 0.0, hi, 1e-13 * hi).map_or(0.0, |r| r.x)
            }
        }
    }

    /// The permanent displacement of a cycle (after its top, or before it), m.
    pub fn permanent(c: &Cycle) -> Real {
        c.top.map_or(c.prior, |t| t.permanent)
    }

    /// The top of a cycle at the reversal from (s, f).
    pub fn reverse(&self, c: &mut Cycle, s: Real, f: Real) {
        let permanent = s - self.elastic_displacement(f, c.prior);
        c.top = Some(Top {
            s,
            f,
            permanent,
            linear: None,
        });
    }

    /// The first cycle of a fresh contact reversed at (s, f) on a permanent displacement
    /// `base`, unloading straight to base + s_pl,1; `None` when no s_pl,1 is given or it
    /// is not below the displacement reached.
    pub fn first_cycle_top(&self, base: Real, s: Real, f: Real) -> Option<Cycle> {
        let first = self.first_plastic?;
        let elastic = s - base - first;
        (elastic > 0.0 && f > 0.0).then(|| Cycle {
            z: 1,
            prior: base,
            amplitude: f,
            plastic: first,
            yield_force: self.yield_force.min(f),
            top: Some(Top {
                s,
                f,
                permanent: base + first,
                linear: Some(f / elastic),
            }),
        })
    }
}

impl Hardening {
    /// The hardening of a granule of diameter `d` (m) with exponent α and, when given, the
    /// first cycle's plastic displacement (m): Eq. 54 for the laws with the paper's E*
    /// (elastic-plastic, elastic-perfectly plastic, Thornton, Hertz), the straight
    /// unloading line for the plastic law and the unloading branch for the power-law
    /// plastic law (both yield at F = 0). `None` for other laws.
    pub fn of(law: &AnyLaw, d: Real, alpha: Real, first_plastic: Option<Real>) -> Option<Hardening> {
        let hertz = |e_star: Real| ElasticBranch::Power {
            coefficient: e_star * d.sqrt() / 6.0,
            exponent: 1.5,
        };
        let (elastic, yield_force) = match law {
            AnyLaw::ElasticPlastic(l) => (hertz(l.yield_point.e_star), l.yield_point.yield_force()),
            AnyLaw::ElasticPerfectlyPlastic(l) => (hertz(l.yield_point.e_star), l.yield_point.yield_force()),
            AnyLaw::Thornton(l) => (
                hertz(2.0 * l.e_usual),
                l.as_elastic_perfectly_plastic().yield_point.yield_force(),
            ),
            AnyLaw::Hertz(l) => (hertz(l.e_star), Real::INFINITY),
            AnyLaw::Plastic(l) => match l.unloading {
                crate::contact::unloading::Unloading::Linear { stiffness } => (
                    ElasticBranch::Linear {
                        stiffness: 0.5 * stiffness,
                    },
                    0.0,
                ),
                _ => return None,
            },
            AnyLaw::PowerLawPlastic(l) => (
                ElasticBranch::Power {
                    coefficient: l.unloading_coefficient() / 2f64.powf(l.exponent),
                    exponent: l.exponent,
                },
                0.0,
            ),
            _ => return None,
        };
        (alpha > 0.0).then_some(Hardening {
            elastic,
            alpha,
            yield_force,
            first_plastic,
        })
    }
}
