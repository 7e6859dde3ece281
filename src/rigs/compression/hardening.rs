//! Cyclic hardening tied to the history (Eqs. 54–60), in total displacement.
//!
//! Cycle 1 at an amplitude is the contact law's own loading and unloading. Each later
//! cycle z reloads a contact flattened by the plastic displacement P accumulated so far:
//! * its elastic branch is Eq. 54, F = c[(s_el + P)^{3/2} − P^{3/2}] with c = E*√d/6
//!   (the paper's E*), whose stiffness (Eq. 55/60) rises with P;
//! * it adds the plastic displacement s_pl,z = s_pl,1/z^α of Eq. 57 (s_pl,1 the first
//!   cycle's, α the preset's saturation exponent), taken up in proportion to the force
//!   up to the cycle's amplitude (a choice: the paper gives only the total per cycle), so
//!   that the loading work is W_el + ½ F_amp s_pl,z and e_eq (Eq. 61) rises to 1 as the
//!   plastic increments vanish (Fig. 28);
//! * it unloads elastically along Eq. 54 to the new permanent displacement P + s_pl,z.
//!
//! A load beyond the largest force of the contact leaves the cycles: plastic flow resumes
//! on the law's loading curve (Figs. 29–30), and the next unloading starts a new first
//! cycle at the new amplitude.

use crate::math::Real;

/// The parameters of the hardening.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hardening {
    /// c = E*√d/6 of Eq. 54 (paper E*), N/m^{3/2}.
    pub coefficient: Real,
    /// Saturation exponent α (Eq. 57).
    pub alpha: Real,
}

/// One cycle z ≥ 2 under way.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cycle {
    /// Cycle number at this amplitude (≥ 2).
    pub z: u32,
    /// Permanent displacement at the start of the cycle, m.
    pub prior: Real,
    /// The amplitude: the previous cycle's largest force, N.
    pub amplitude: Real,
    /// Plastic displacement of this cycle, s_pl,1/z^α, m.
    pub plastic: Real,
    /// After the reversal: (displacement, force) at the top and the new permanent
    /// displacement.
    pub top: Option<(Real, Real, Real)>,
}

impl Hardening {
    /// The plastic displacement of cycle z, m.
    pub fn plastic_displacement(&self, first: Real, z: u32) -> Real {
        first / (z.max(1) as Real).powf(self.alpha)
    }

    /// Eq. 54 inverted: the elastic displacement at force f on a contact flattened by P.
    pub fn elastic_displacement(&self, f: Real, prior: Real) -> Real {
        let p32 = prior.max(0.0).powf(1.5);
        (f.max(0.0) / self.coefficient + p32).powf(2.0 / 3.0) - prior.max(0.0)
    }

    /// Eq. 54: the elastic force at elastic displacement s_el, N.
    pub fn elastic_force(&self, s_el: Real, prior: Real) -> Real {
        if s_el <= 0.0 {
            return 0.0;
        }
        let p = prior.max(0.0);
        self.coefficient * ((s_el + p).powf(1.5) - p.powf(1.5))
    }

    /// Displacement on the loading branch of a cycle at force f, m.
    pub fn loading_displacement(&self, c: &Cycle, f: Real) -> Real {
        c.prior + self.elastic_displacement(f, c.prior) + c.plastic * (f / c.amplitude).clamp(0.0, 1.0)
    }

    /// Force of a cycle at displacement s (loading branch before the top, the elastic
    /// branch of Eq. 54 after it), N.
    pub fn force(&self, c: &Cycle, s: Real) -> Real {
        match c.top {
            Some((s_top, _, permanent)) if s <= s_top => self.elastic_force(s - permanent, c.prior),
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
        c.top.map_or(c.prior, |t| t.2)
    }

    /// The top of a cycle at the reversal from (s, f).
    pub fn reverse(&self, c: &mut Cycle, s: Real, f: Real) {
        let permanent = s - self.elastic_displacement(f, c.prior);
        c.top = Some((s, f, permanent));
    }
}

impl Hardening {
    /// The hardening of a granule of diameter `d` (m) with a law that has the paper's E*
    /// (elastic-plastic, elastic-perfectly plastic, Thornton, Hertz) and exponent α.
    pub fn of(law: &crate::contact::AnyLaw, d: Real, alpha: Real) -> Option<Hardening> {
        use crate::contact::AnyLaw;
        let e_star = match law {
            AnyLaw::ElasticPlastic(l) => l.yield_point.e_star,
            AnyLaw::ElasticPerfectlyPlastic(l) => l.yield_point.e_star,
            AnyLaw::Thornton(l) => 2.0 * l.e_usual,
            AnyLaw::Hertz(l) => l.e_star,
            _ => return None,
        };
        (alpha > 0.0).then(|| Hardening {
            coefficient: e_star * d.sqrt() / 6.0,
            alpha,
        })
    }
}
