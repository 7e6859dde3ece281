//! Table 6 of the paper as printed (zeolite 13X, d = 1.62 mm, ρ = 1150 kg/m³, cycles to
//! 2.2 / 5.2 / 8.2 / 11.2 N, five each): the first cycle of each amplitude.

/// Granule diameter, m.
pub const D: f64 = 1.62e-3;
/// Granule density, kg/m³ (Table 2, zeolite 13X).
pub const DENSITY: f64 = 1150.0;
/// Force amplitudes, N.
pub const AMPLITUDES: [f64; 4] = [2.2, 5.2, 8.2, 11.2];
/// e_eq of each amplitude's first cycle.
pub const E_EQ: [f64; 4] = [0.57, 0.60, 0.60, 0.61];
/// W_L/m1 of each amplitude's first cycle, J/kg.
pub const W_L_PER_MASS: [f64; 4] = [5.7, 19.3, 31.5, 48.3];
/// W_L of each amplitude's first cycle, µJ.
pub const W_L_UJ: [f64; 4] = [14.7, 49.5, 80.7, 123.7];
/// W_el of each amplitude's first cycle, µJ.
pub const W_EL_UJ: [f64; 4] = [4.8, 17.5, 29.0, 46.2];

/// The granule's mass, kg.
pub fn mass() -> f64 {
    std::f64::consts::PI / 6.0 * D.powi(3) * DENSITY
}
