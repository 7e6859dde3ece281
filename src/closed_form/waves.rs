//! Elastic waves in the target (Eqs. 51–52, docs/PHYSICS.md §2.6).

use crate::math::Real;

/// Eq. (52): longitudinal wave speed v_l = √(E(1−ν)/(ρ(1+ν)(1−2ν))), m/s.
pub fn longitudinal_speed(youngs_modulus: Real, poisson: Real, density: Real) -> Real {
    (youngs_modulus * (1.0 - poisson) / (density * (1.0 + poisson) * (1.0 - 2.0 * poisson))).sqrt()
}

/// Eq. (52): transversal wave speed v_t = √(E/(2ρ(1+ν))), m/s.
pub fn transversal_speed(youngs_modulus: Real, poisson: Real, density: Real) -> Real {
    (youngs_modulus / (2.0 * density * (1.0 + poisson))).sqrt()
}

/// Eq. (51): minimum plate thickness δ > v_l t/2 (a round trip of the longitudinal wave
/// lasts longer than the contact), m.
pub fn minimum_thickness(longitudinal_speed: Real, contact_time: Real) -> Real {
    0.5 * longitudinal_speed * contact_time
}

/// Minimum lateral size for an impact at the plate centre, B ≥ v_t t (docs/PHYSICS.md §1,
/// Eq. 51 [AMBIG]; the paper prints the half as strict v_t t/2), m.
pub fn minimum_lateral_size(transversal_speed: Real, contact_time: Real) -> Real {
    transversal_speed * contact_time
}

/// Eq. (51) lateral size as printed, B ≥ v_t t/2, m.
pub fn minimum_lateral_size_as_printed(transversal_speed: Real, contact_time: Real) -> Real {
    0.5 * transversal_speed * contact_time
}

/// Hunter's (1957) fraction of the impact energy radiated as elastic waves into a
/// half-space by a steel sphere on steel, λ = 1.04 (v/c0)^{3/5} with c0 = √(E/ρ).
pub fn hunter_steel_on_steel(velocity: Real, bar_speed: Real) -> Real {
    1.04 * (velocity / bar_speed).powf(0.6)
}

/// The fraction of the impact energy `impact_energy` (J) radiated into an elastic
/// half-space of density ρ2 (kg/m³) and transversal wave speed v_t (m/s) by a contact
/// force pulse of peak `max_force` (N) lasting `contact_time` (s): the radiated energy
/// grows as ∫Ḟ² dt/(ρ2 v_t³) (Miller & Pursey's point source), ∫Ḟ² dt taken for a sine
/// pulse (π² F_max²/(2 t_c)), with the constant set so that a Hertz impact of steel on
/// steel (E = 210 GPa, ν = 0.25) gives Hunter's λ exactly. An estimate of the size of
/// the effect, not a wave model.
pub fn radiated_energy_fraction(
    max_force: Real,
    contact_time: Real,
    impact_energy: Real,
    plate_density: Real,
    plate_transversal_speed: Real,
) -> Real {
    *RADIATION_CONSTANT
        * pulse_radiation(
            max_force,
            contact_time,
            impact_energy,
            plate_density,
            plate_transversal_speed,
        )
}

/// ∫Ḟ² dt/(ρ2 v_t³ E_kin) of a sine pulse.
fn pulse_radiation(f: Real, t: Real, e: Real, rho: Real, vt: Real) -> Real {
    crate::math::PI.powi(2) * f * f / (2.0 * t) / (rho * vt.powi(3) * e)
}

/// The constant of [`radiated_energy_fraction`]: Hunter's λ over the sine-pulse
/// radiation of a steel sphere on steel (independent of the speed and the size, since
/// both scale as v^{3/5}).
pub static RADIATION_CONSTANT: std::sync::LazyLock<Real> = std::sync::LazyLock::new(|| {
    let (e, nu, rho) = (210e9, 0.25, 7850.0);
    let (r, v) = (1e-3, 1.0);
    let m = 4.0 / 3.0 * crate::math::PI * r * r * r * rho;
    // sphere on a half-space of the same steel: paper E* = 2/(2(1−ν²)/E) = E/(1−ν²)
    let impact = super::hertz_impact::HertzImpact {
        mass: m,
        velocity: v,
        e_star: e / (1.0 - nu * nu),
        radius: r,
    };
    let vt = transversal_speed(e, nu, rho);
    hunter_steel_on_steel(v, (e / rho).sqrt())
        / pulse_radiation(impact.max_force(), impact.contact_time(), 0.5 * m * v * v, rho, vt)
});
