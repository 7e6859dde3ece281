//! LIGGGHTS' `model thornton_ning` without surface energy (normal_model_thornton_ning.h
//! of 3.8.0): Hertz loading k_n = 2Y*a with a = √(Rδ) until a reaches a_y = yieldRatio·R,
//! then a plastic slope 2Y*a_y (Thornton's πR·σ_y with σ_y = 2Y*a_y/(πR)); unloading from
//! δ_max with the Hertz tangent 2Y*√(Rδ) of the *current* overlap and the radius
//! unchanged (with zero surface energy the code's modified radius R·F_max/F_max is R),
//! where Thornton (1997) unloads with the enlarged radius R_p. No normal damping; the force
//! is integrated step by step (f += k_n·Δδ), and the contact detaches where it reaches 0.

use super::rate_independent::{RateIndependent, Stepped};
use crate::math::{Real, pow3_2, pow5_2};

/// The law for a granule on a wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThorntonNing {
    /// Y*, the usual effective modulus of granule and wall, Pa.
    pub modulus: Real,
    /// Effective radius (the granule's, for a wall), m.
    pub radius: Real,
    /// Contact radius at yield a_y, m.
    pub yield_radius: Real,
}

impl ThorntonNing {
    /// K = (4/3)Y*√R, N/m^(3/2).
    pub fn hertz_constant(&self) -> Real {
        4.0 / 3.0 * self.modulus * self.radius.sqrt()
    }
    /// Overlap at yield δ_y = a_y²/R, m.
    pub fn yield_overlap(&self) -> Real {
        self.yield_radius * self.yield_radius / self.radius
    }
    /// Plastic slope 2Y*a_y, N/m.
    pub fn plastic_slope(&self) -> Real {
        2.0 * self.modulus * self.yield_radius
    }
    /// σ_y = 2Y*a_y/(πR), Pa (Thornton's limiting contact pressure).
    pub fn yield_stress(&self) -> Real {
        2.0 * self.modulus * self.yield_radius / (std::f64::consts::PI * self.radius)
    }
    /// Force on the virgin loading curve at overlap `d`, N.
    pub fn loading_force(&self, d: Real) -> Real {
        let dy = self.yield_overlap();
        if d <= dy {
            self.hertz_constant() * pow3_2(d)
        } else {
            self.hertz_constant() * pow3_2(dy) + self.plastic_slope() * (d - dy)
        }
    }
    /// Work of virgin loading to `d`, J.
    pub fn loading_work(&self, d: Real) -> Real {
        let (k, dy) = (self.hertz_constant(), self.yield_overlap());
        if d <= dy {
            0.4 * k * pow5_2(d)
        } else {
            0.4 * k * pow5_2(dy) + k * pow3_2(dy) * (d - dy) + 0.5 * self.plastic_slope() * (d - dy).powi(2)
        }
    }
    /// Largest overlap of an impact at `speed` (m/s) of mass `mass` (kg), m.
    pub fn max_overlap(&self, mass: Real, speed: Real) -> Real {
        let w = 0.5 * mass * speed * speed;
        let (k, dy) = (self.hertz_constant(), self.yield_overlap());
        let wy = 0.4 * k * pow5_2(dy);
        if w <= wy {
            return (w / (0.4 * k)).powf(0.4);
        }
        let (fy, kp) = (k * pow3_2(dy), self.plastic_slope());
        dy + (-fy + (fy * fy + 2.0 * kp * (w - wy)).sqrt()) / kp
    }
    /// Force on unloading from `d_max` at overlap `d` (clipped at zero), N.
    pub fn unloading_force(&self, d_max: Real, d: Real) -> Real {
        let k = self.hertz_constant();
        (self.loading_force(d_max) - k * (pow3_2(d_max) - pow3_2(d))).max(0.0)
    }
    /// Overlap where the unloading force reaches zero, m.
    pub fn detach_overlap(&self, d_max: Real) -> Real {
        let k = self.hertz_constant();
        (pow3_2(d_max) - self.loading_force(d_max) / k).max(0.0).powf(2.0 / 3.0)
    }
    /// Restitution at `speed` from the works: e² = W_unloading/W_loading.
    pub fn restitution(&self, mass: Real, speed: Real) -> Real {
        let dm = self.max_overlap(mass, speed);
        let d0 = self.detach_overlap(dm);
        let (k, f) = (self.hertz_constant(), self.loading_force(dm));
        let w_un = (f - k * pow3_2(dm)) * (dm - d0) + 0.4 * k * (pow5_2(dm) - pow5_2(d0));
        (w_un / (0.5 * mass * speed * speed)).sqrt()
    }
    /// Largest tangent stiffness of an impact reaching `d_max`, N/m (unloading starts at
    /// the Hertz tangent of d_max).
    pub fn max_tangent_stiffness(&self, d_max: Real) -> Real {
        (2.0 * self.modulus * (self.radius * d_max).sqrt()).max(self.plastic_slope())
    }
}

impl RateIndependent for ThorntonNing {
    fn loading_force(&self, d: Real) -> Real {
        ThorntonNing::loading_force(self, d)
    }
    fn unloading_force(&self, d_max: Real, d: Real) -> Real {
        ThorntonNing::unloading_force(self, d_max, d)
    }
    fn detach_overlap(&self, d_max: Real) -> Real {
        ThorntonNing::detach_overlap(self, d_max)
    }
    fn max_overlap(&self, mass: Real, speed: Real) -> Real {
        ThorntonNing::max_overlap(self, mass, speed)
    }
    /// The code's incremental update f += k_n·Δδ with the loading or unloading tangent at
    /// the new overlap.
    fn stepped_force(&self, s: &mut Stepped, d: Real) -> Real {
        let dn = d - s.overlap;
        let k = if d >= s.max_overlap {
            s.max_overlap = d;
            if d >= self.yield_overlap() {
                s.yielded = true;
            }
            if s.yielded {
                self.plastic_slope()
            } else {
                2.0 * self.modulus * (self.radius * d).sqrt()
            }
        } else {
            2.0 * self.modulus * (self.radius * d.max(0.0)).sqrt()
        };
        s.overlap = d;
        s.force = (s.force + k * dn).max(0.0);
        s.force
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loading_work_is_the_integral_of_the_loading_force() {
        let l = ThorntonNing {
            modulus: 1e10,
            radius: 1e-3,
            yield_radius: 2e-5,
        };
        let d = 5.0 * l.yield_overlap();
        let n = 200_000;
        let h = d / n as f64;
        let w: f64 = (0..n).map(|i| l.loading_force((i as f64 + 0.5) * h) * h).sum();
        assert!((w / l.loading_work(d) - 1.0).abs() < 1e-8);
        // elastic below yield: e = 1
        let m = 1e-6;
        let slow = (2.0 * l.loading_work(0.5 * l.yield_overlap()) / m).sqrt();
        assert!((l.restitution(m, slow) - 1.0).abs() < 1e-12);
        // the stepped impact agrees with the works, and the code's incremental scheme
        // converges to it
        let fast = 10.0 * slow;
        let c = super::super::rate_independent::collide(&l, m, fast, None).unwrap();
        assert!((c.restitution / l.restitution(m, fast) - 1.0).abs() < 1e-9, "{c:?}");
        let v = super::super::rate_independent::collide_verlet(&l, m, fast, c.contact_time_s / 20_000.0, None).unwrap();
        assert!((v.restitution / c.restitution - 1.0).abs() < 1e-4, "{v:?} {c:?}");
        assert!((v.contact_time_s / c.contact_time_s - 1.0).abs() < 1e-4, "{v:?} {c:?}");
    }
}
