//! LIGGGHTS' `model hooke/hysteresis` (normal_model_hooke_hysteresis.h of 3.8.0) without
//! adhesion (coefficientAdhesionStiffness 0) and without its dashpot
//! (coefficientRestitution 1): Walton–Braun-type loading with k_n (hooke's stiffness
//! from Y*, m, R and characteristicVelocity) and unloading with
//! k_2 = k_n + (k_2max − k_n)·δ_max/δ_lim, where δ_lim = k_2max/(k_2max − k_n)·φ_F·2R;
//! beyond δ_lim the contact loads and unloads along k_2max. So e = √(k_n/k_2) falls with
//! the impact speed as Walton–Braun's with a force-dependent unloading stiffness.

use super::rate_independent::{RateIndependent, Stepped};
use crate::math::Real;

/// The law for a granule on a wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hysteresis {
    /// Loading stiffness k_n, N/m.
    pub loading_stiffness: Real,
    /// Largest unloading stiffness k_2max, N/m.
    pub max_unloading_stiffness: Real,
    /// The overlap δ_lim beyond which k_2max holds, m.
    pub limit_overlap: Real,
}

impl Hysteresis {
    /// From k_n, k_2max/k_n (coefficientMaxElasticStiffness), φ_F
    /// (coefficientPlasticityDepth) and the effective radius R (m).
    pub fn new(kn: Real, ratio: Real, plasticity_depth: Real, radius: Real) -> Hysteresis {
        let k2max = kn * ratio;
        Hysteresis {
            loading_stiffness: kn,
            max_unloading_stiffness: k2max,
            limit_overlap: k2max / (k2max - kn) * plasticity_depth * 2.0 * radius,
        }
    }

    /// Unloading stiffness k_2 after `d_max`, N/m.
    pub fn unloading_stiffness(&self, d_max: Real) -> Real {
        let (kn, k2m, dl) = (self.loading_stiffness, self.max_unloading_stiffness, self.limit_overlap);
        if d_max >= dl { k2m } else { kn + (k2m - kn) * d_max / dl }
    }

    fn branch(&self, d_max: Real, d: Real) -> Real {
        let (kn, dl) = (self.loading_stiffness, self.limit_overlap);
        if d_max >= dl {
            self.max_unloading_stiffness * (d - dl) + kn * dl
        } else {
            (self.unloading_stiffness(d_max) * (d - d_max) + kn * d_max).min(kn * d)
        }
    }
}

impl RateIndependent for Hysteresis {
    fn loading_force(&self, d: Real) -> Real {
        self.branch(d.max(0.0), d.max(0.0)).max(0.0)
    }
    fn unloading_force(&self, d_max: Real, d: Real) -> Real {
        self.branch(d_max, d).max(0.0)
    }
    fn detach_overlap(&self, d_max: Real) -> Real {
        let (kn, dl) = (self.loading_stiffness, self.limit_overlap);
        if d_max >= dl {
            dl * (1.0 - kn / self.max_unloading_stiffness)
        } else {
            d_max * (1.0 - kn / self.unloading_stiffness(d_max))
        }
    }
    fn max_overlap(&self, mass: Real, speed: Real) -> Real {
        let w = 0.5 * mass * speed * speed;
        let (kn, dl) = (self.loading_stiffness, self.limit_overlap);
        if w <= 0.5 * kn * dl * dl {
            return speed * (mass / kn).sqrt();
        }
        let (f, k2) = (kn * dl, self.max_unloading_stiffness);
        dl + (-f + (f * f + 2.0 * k2 * (w - 0.5 * kn * dl * dl)).sqrt()) / k2
    }
    /// The code evaluates the branch at the new overlap with its δ_max history.
    fn stepped_force(&self, s: &mut Stepped, d: Real) -> Real {
        s.max_overlap = s.max_overlap.max(d);
        s.overlap = d;
        s.force = self.branch(s.max_overlap, d).max(0.0);
        s.force
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dem::rate_independent::{collide, collide_verlet};
    use crate::math::PI;

    /// Below δ_lim: two half oscillations, t_c = (π/2)(√(m/k_n) + √(m/k_2)), e = √(k_n/k_2).
    #[test]
    fn walton_braun_closed_form_below_the_limit_overlap() {
        let law = Hysteresis::new(1e4, 10.0, 1e-2, 1e-3);
        let (m, v) = (1e-6, 0.5);
        let d_max = v * (m / law.loading_stiffness).sqrt();
        assert!(d_max < law.limit_overlap);
        let k2 = law.unloading_stiffness(d_max);
        let c = collide(&law, m, v, None).unwrap();
        assert!(
            (c.restitution / (law.loading_stiffness / k2).sqrt() - 1.0).abs() < 1e-9,
            "{c:?}"
        );
        let tc = 0.5 * PI * ((m / law.loading_stiffness).sqrt() + (m / k2).sqrt());
        assert!((c.contact_time_s / tc - 1.0).abs() < 1e-9, "{c:?}");
        let s = collide_verlet(&law, m, v, tc / 20_000.0, None).unwrap();
        assert!((s.restitution / c.restitution - 1.0).abs() < 1e-4, "{s:?}");
    }
}
