//! Closed-form restitution of Table 1, where verified (docs/PHYSICS.md §4), and Eq. (43).

use crate::math::{PI, Real};

/// Eq. (43): restitution from kinetic energies, e = √(W_kin,R/W_kin).
pub fn from_energies(rebound_kinetic: Real, impact_kinetic: Real) -> Real {
    (rebound_kinetic / impact_kinetic).sqrt()
}

/// Kelvin–Voigt ending at zero overlap (Schäfer et al. 1996):
/// e = exp(−πη/√(4mk − η²)), 0 when overdamped (η² ≥ 4mk never returns to s = 0).
pub fn kelvin_voigt_zero_overlap(mass: Real, stiffness: Real, damping: Real) -> Real {
    let disc = 4.0 * mass * stiffness - damping * damping;
    if disc <= 0.0 {
        0.0
    } else {
        (-PI * damping / disc.sqrt()).exp()
    }
}

/// Kelvin–Voigt contact time to zero overlap, t_c = π/√(k/m − η²/(4m²)), s.
pub fn kelvin_voigt_contact_time_zero_overlap(mass: Real, stiffness: Real, damping: Real) -> Real {
    PI / (stiffness / mass - damping * damping / (4.0 * mass * mass)).sqrt()
}

/// Kelvin–Voigt ending where the force k s + η ṡ vanishes (no tension). With
/// γ = η/(2m), ω0² = k/m: underdamped θ = ω_d t_c = π − atan2(2γω_d, ω0² − 2γ²) and
/// e = −e^{−γt_c}(cos θ − (γ/ω_d) sin θ); the overdamped and critical cases likewise.
/// Returns (e, t_c in s).
pub fn kelvin_voigt_zero_force(mass: Real, stiffness: Real, damping: Real) -> (Real, Real) {
    let g = damping / (2.0 * mass);
    let w0sq = stiffness / mass;
    let disc = w0sq - g * g;
    if disc.abs() <= 1e-12 * w0sq {
        let t = 2.0 / g;
        return ((-2.0 as Real).exp(), t);
    }
    if disc > 0.0 {
        let wd = disc.sqrt();
        let theta = PI - (2.0 * g * wd).atan2(w0sq - 2.0 * g * g);
        let t = theta / wd;
        (-(-g * t).exp() * (theta.cos() - g / wd * theta.sin()), t)
    } else {
        let l = (-disc).sqrt();
        let t = (2.0 * g * l / (2.0 * g * g - w0sq)).atanh() / l;
        (-(-g * t).exp() * ((l * t).cosh() - g / l * (l * t).sinh()), t)
    }
}

/// Maxwell element (spring k and dashpot η in series, contact ending at F = 0):
/// e = exp(−π/√(4η²/(km) − 1)) for η > √(km)/2, else 0 (the force never returns to zero).
pub fn maxwell(mass: Real, stiffness: Real, damping: Real) -> Real {
    let q = 4.0 * damping * damping / (stiffness * mass) - 1.0;
    if q <= 0.0 { 0.0 } else { (-PI / q.sqrt()).exp() }
}

/// Eq. (46), Walton–Braun with constant unloading stiffness: e = √(k_L/k_U).
pub fn walton_braun(k_loading: Real, k_unloading: Real) -> Real {
    (k_loading / k_unloading).sqrt()
}

/// Walton–Braun with k_U = k_L + S F_max, F_max = v√(m* k_L):
/// e = (1 + S v √(m*/k_L))^{−1/2}.
pub fn walton_braun_force_dependent(k_loading: Real, slope: Real, mass: Real, velocity: Real) -> Real {
    (1.0 + slope * velocity * (mass / k_loading).sqrt()).powf(-0.5)
}

/// Thornton (1997) yield velocity v_y = (πp_y/(2E))²√(2p_y/(5ρ)), usual E, m/s.
pub fn thornton_yield_velocity(yield_pressure: Real, e_usual: Real, density: Real) -> Real {
    (PI * yield_pressure / (2.0 * e_usual)).powi(2) * (2.0 * yield_pressure / (5.0 * density)).sqrt()
}

/// Thornton (1997) e(v) for v ≥ v_y (1 below):
/// e = √(6√3/5)·√(1 − (v_y/v)²/6)·[(v_y/v)/((v_y/v) + 2√(6/5 − (v_y/v)²/5))]^{1/4}.
pub fn thornton(velocity: Real, yield_velocity: Real) -> Real {
    if velocity <= yield_velocity {
        return 1.0;
    }
    let r = yield_velocity / velocity;
    (6.0 * 3f64.sqrt() / 5.0).sqrt()
        * (1.0 - r * r / 6.0).sqrt()
        * (r / (r + 2.0 * (1.2 - r * r / 5.0).sqrt())).powf(0.25)
}

/// Thornton's high-velocity limit e → 1.18499 (v_y/v)^{1/4}.
pub fn thornton_asymptote(velocity: Real, yield_velocity: Real) -> Real {
    1.184_992_992_212_371_5 * (yield_velocity / velocity).powf(0.25)
}

/// Schwager & Pöschel's C1 = √π/(2^{1/5}5^{2/5})·Γ(3/5)/Γ(21/10).
pub const BRILLIANTOV_C1: Real = 1.153_448_858_095_288_8;
/// C2 = (3/5)C1².
pub const BRILLIANTOV_C2: Real = 0.798_266_560_944_795_4;

/// Brilliantov et al. / Schwager & Pöschel series to second order for
/// F = k(s^{3/2} + (3/2)A√s ṡ), k = (2/3)E*√R: e = 1 − C1 ε + C2 ε²,
/// ε = (3/2)A (k/m*)^{2/5} v^{1/5}. Valid for ε ≪ 1.
pub fn brilliantov(dissipation_time: Real, k: Real, mass: Real, velocity: Real) -> Real {
    let eps = brilliantov_epsilon(dissipation_time, k, mass, velocity);
    1.0 - BRILLIANTOV_C1 * eps + BRILLIANTOV_C2 * eps * eps
}

/// The small parameter ε = (3/2)A (k/m*)^{2/5} v^{1/5} of [`brilliantov`].
pub fn brilliantov_epsilon(dissipation_time: Real, k: Real, mass: Real, velocity: Real) -> Real {
    1.5 * dissipation_time * (k / mass).powf(0.4) * velocity.powf(0.2)
}

/// Johnson (1985) fully plastic impact (v ≫ v_y), usual E: mean pressure 3Y, Hertzian
/// rebound, e = √(18π/5)(Y/E)^{1/2}(9Y/(8ρv²))^{1/8} = 3.4129 (Y⁵/(E⁴ρ))^{1/8} v^{−1/4}.
pub fn johnson_fully_plastic(yield_stress: Real, e_usual: Real, density: Real, velocity: Real) -> Real {
    (18.0 * PI / 5.0).sqrt()
        * (yield_stress / e_usual).sqrt()
        * (9.0 * yield_stress / (8.0 * density * velocity * velocity)).powf(0.125)
}
