//! Cyclic hardening of a compressed granule (Eqs. 54–60). In cycle z the granule
//! deforms elastically on a contact flattened by the plastic displacement accumulated
//! in cycles 1 … z−1, and adds a plastic displacement s_pl,z = s_pl,1/z^α (Eq. 57).
//! All displacements are totals of both contacts (compression geometry).

use super::error::{LawError, non_negative, positive};
use crate::math::{Real, pow3_2};
use crate::numerics::roots::solve_increasing;

/// The hardening model of one granule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CyclicHardening {
    /// The paper's E*, Pa.
    pub e_star: Real,
    /// Granule diameter d1, m.
    pub diameter: Real,
    /// Plastic displacement of the first cycle s_pl,1, m.
    pub first_plastic_displacement: Real,
    /// Saturation exponent α (2.0 zeolites, 1.66 sodium benzoate).
    pub alpha: Real,
}

/// State of one cycle at its load amplitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleState {
    /// Cycle number z ≥ 1.
    pub cycle: u32,
    /// Elastic displacement at the amplitude s_el,z, m.
    pub elastic_displacement: Real,
    /// Plastic displacement of this cycle s_pl,z (Eq. 57), m.
    pub plastic_displacement: Real,
    /// Plastic displacement accumulated before this cycle (Σ_{i<z}), m.
    pub prior_plastic_displacement: Real,
    /// Eq. (59): total displacement s_z = s_el,z + Σ_{i≤z} s_pl,i, m.
    pub total_displacement: Real,
    /// Eq. (55)/(60): elastic stiffness at the amplitude, N/m.
    pub stiffness: Real,
}

impl CyclicHardening {
    /// A model from E* (Pa), d (m), s_pl,1 (m) and α.
    pub fn new(e_star: Real, diameter: Real, first_plastic_displacement: Real, alpha: Real) -> Result<Self, LawError> {
        Ok(CyclicHardening {
            e_star: positive("youngs_modulus_pa", e_star)?,
            diameter: positive("diameter_m", diameter)?,
            first_plastic_displacement: non_negative("first_plastic_displacement_m", first_plastic_displacement)?,
            alpha: positive("saturation_alpha", alpha)?,
        })
    }

    /// Eq. (57): plastic displacement of cycle z, s_pl,1/z^α, m.
    pub fn plastic_displacement(&self, z: u32) -> Real {
        self.first_plastic_displacement / (z.max(1) as Real).powf(self.alpha)
    }

    /// Eq. (58): plastic displacement accumulated over cycles 1 … z, m (0 for z = 0).
    pub fn cumulative_plastic_displacement(&self, z: u32) -> Real {
        (1..=z).map(|i| self.plastic_displacement(i)).sum()
    }

    /// Eq. (54): elastic force in cycle z at elastic displacement s_el,
    /// F = (1/6)E*√d [(s_el + S)^{3/2} − S^{3/2}], S = Σ_{i<z} s_pl,i, N.
    pub fn elastic_force(&self, z: u32, s_el: Real) -> Real {
        let prior = self.cumulative_plastic_displacement(z.saturating_sub(1));
        self.e_star * self.diameter.sqrt() / 6.0 * (pow3_2(s_el + prior) - pow3_2(prior))
    }

    /// Eqs. (55), (60): elastic stiffness in cycle z, (1/4)E*√(d(s_el + S)), N/m.
    pub fn elastic_stiffness(&self, z: u32, s_el: Real) -> Real {
        let prior = self.cumulative_plastic_displacement(z.saturating_sub(1));
        0.25 * self.e_star * (self.diameter * (s_el + prior).max(0.0)).sqrt()
    }

    /// Elastic displacement at which the force of cycle z reaches `force` (N), m.
    pub fn elastic_displacement_at(&self, z: u32, force: Real) -> Real {
        if force <= 0.0 {
            return 0.0;
        }
        let guess = (6.0 * force / (self.e_star * self.diameter.sqrt())).powf(2.0 / 3.0);
        solve_increasing(|s| self.elastic_force(z, s) - force, 0.0, guess, 1e-18).map_or(guess, |r| r.x)
    }

    /// Cycle z loaded to the amplitude `force` (N).
    pub fn cycle(&self, z: u32, force: Real) -> CycleState {
        let z = z.max(1);
        let s_el = self.elastic_displacement_at(z, force);
        let prior = self.cumulative_plastic_displacement(z - 1);
        let pl = self.plastic_displacement(z);
        CycleState {
            cycle: z,
            elastic_displacement: s_el,
            plastic_displacement: pl,
            prior_plastic_displacement: prior,
            total_displacement: s_el + prior + pl,
            stiffness: self.elastic_stiffness(z, s_el),
        }
    }

    /// Cycles `1..=n` at a constant amplitude `force` (N), for a compression program.
    pub fn cycles(&self, n: u32, force: Real) -> Vec<CycleState> {
        (1..=n).map(|z| self.cycle(z, force)).collect()
    }

    /// First cycle z whose plastic displacement is below `fraction` of s_pl,1
    /// (saturation criterion): the smallest z with z^α > 1/fraction.
    pub fn cycles_to_saturation(&self, fraction: Real) -> u32 {
        fraction.powf(-1.0 / self.alpha).floor() as u32 + 1
    }
}
