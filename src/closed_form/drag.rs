//! Air drag on a falling granule (Eqs. 48–50, corrected with the factor ½).

use crate::math::{PI, Real};

/// Eq. (50): Reynolds number Re = v d ρ_f/η_f.
pub fn reynolds_number(speed: Real, diameter: Real, fluid_density: Real, fluid_viscosity: Real) -> Real {
    speed * diameter * fluid_density / fluid_viscosity
}

/// Eq. (49): Kaskas drag coefficient c_D = 24/Re + 4/√Re + 0.4.
pub fn kaskas_drag_coefficient(reynolds: Real) -> Real {
    24.0 / reynolds + 4.0 / reynolds.sqrt() + 0.4
}

/// Eq. (48) corrected: drag force magnitude F_D = c_D (πd²/4)(ρ_f v²/2), N.
pub fn drag_force(speed: Real, diameter: Real, fluid_density: Real, fluid_viscosity: Real) -> Real {
    if speed <= 0.0 {
        return 0.0;
    }
    let cd = kaskas_drag_coefficient(reynolds_number(speed, diameter, fluid_density, fluid_viscosity));
    cd * PI * diameter * diameter / 4.0 * 0.5 * fluid_density * speed * speed
}
