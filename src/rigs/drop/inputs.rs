//! What the free-fall rig can simulate: the smallest release height and impact speed, a
//! fluid the granule can fall through, and the camera's default exposure at a frame rate.
//! Each refusal says, in words, why the rig's model does not hold there.

use super::flight::{Body, Fluid};
use crate::math::{Real, readable};

/// The smallest release height, m (1 mm): below it the air cushion between the granule
/// and the plate and the granule's own size govern the approach, and the camera sees no
/// fall to fit.
pub const MIN_HEIGHT_M: Real = 1e-3;

/// The smallest impact speed, m/s (1 cm/s): slower approaches are governed by the air
/// cushion (squeeze film) and adhesion, which the rig does not model.
pub const MIN_IMPACT_SPEED_M_PER_S: Real = 1e-2;

/// The fluid's viscosity range, Pa·s: from below any gas at lab conditions (hydrogen,
/// 8.8e-6 Pa·s) to glycerol (about 1.4 Pa·s), with room on both sides.
pub const FLUID_VISCOSITY_PA_S: [Real; 2] = [1e-6, 10.0];

/// The smallest fluid density, kg/m³ (a rough vacuum of about 1 mbar; below it use
/// `vacuum`).
pub const MIN_FLUID_DENSITY_KG_M3: Real = 1e-3;

/// The camera's default exposure, s: 10 µs, or one frame period when the frame rate is
/// above 100 000 fps (an exposure cannot be longer than the time between frames).
pub fn default_exposure_s(fps: Real) -> Real {
    1e-5_f64.min(1.0 / fps)
}

/// Which property of the fluid is implausible.
#[derive(Clone, Debug, PartialEq)]
pub enum FluidProblem {
    /// The density, with the reason.
    Density(String),
    /// The viscosity, with the reason.
    Viscosity(String),
}

/// Whether the granule can fall through `fluid`: it must be lighter than the granule
/// (else it floats and never reaches the plate), and its viscosity within
/// [`FLUID_VISCOSITY_PA_S`].
pub fn check_fluid(body: &Body, fluid: &Fluid) -> Result<(), FluidProblem> {
    let [lo, hi] = FLUID_VISCOSITY_PA_S;
    if !(fluid.viscosity >= lo && fluid.viscosity <= hi) {
        return Err(FluidProblem::Viscosity(format!(
            "{} Pa·s is out of range: allowed [{}, {}] Pa·s (from below any gas to beyond glycerol)",
            readable(fluid.viscosity),
            readable(lo),
            readable(hi)
        )));
    }
    if fluid.density < MIN_FLUID_DENSITY_KG_M3 {
        return Err(FluidProblem::Density(format!(
            "{} kg/m³ is below {} kg/m³ (a rough vacuum of about 1 mbar): use \"vacuum\"",
            readable(fluid.density),
            readable(MIN_FLUID_DENSITY_KG_M3)
        )));
    }
    if fluid.density >= body.density {
        return Err(FluidProblem::Density(format!(
            "a fluid of {} kg/m³ is at least as dense as the granule ({} kg/m³): the granule floats and never falls onto the plate; the fluid must be lighter than the granule",
            readable(fluid.density),
            readable(body.density)
        )));
    }
    Ok(())
}

/// The largest incidence on a series member's tilted contact normal, radians (89°):
/// beyond it the granule grazes the plate, no drop; such a tilt is drawn again.
pub const MAX_SERIES_INCIDENCE_RAD: Real = 89.0 * std::f64::consts::PI / 180.0;

/// Most flight steps the rig will start (the stepper's budget is 100 000 attempts).
pub const MAX_FLIGHT_STEPS: Real = 30_000.0;

/// A lower estimate of the steps of the flight through a fluid: an explicit integrator
/// needs steps no longer than a few Stokes relaxation times τ = (ρ1 + ½ρ_f)d²/(18η)
/// (Kaskas' drag is at least Stokes' drag, so τ is an upper bound of the drag's time
/// scale), over the fall time, at least h/v_t with v_t the smaller of Stokes' terminal
/// speed (ρ1 − ρ_f)g d²/(18η) and Newton's √(4(ρ1 − ρ_f)g d/(3·0.4ρ_f)) (Kaskas'
/// c_D = 24/Re + 4/√Re + 0.4 exceeds both terms), and at least the time of a fall in vacuum, capped at the
/// rig's flight time limit `t_max` (s). Returns (steps, fall time in s).
pub fn flight_steps(body: &Body, fluid: &Fluid, gravity: Real, height: Real, t_max: Real) -> (Real, Real) {
    let d2 = body.diameter * body.diameter;
    let tau = (body.density + 0.5 * fluid.density) * d2 / (18.0 * fluid.viscosity);
    // the terminal speed is below Stokes' and below Newton's with Kaskas' c_D ≥ 0.4
    let dw = (body.density - fluid.density) * gravity;
    let v_t = (dw * d2 / (18.0 * fluid.viscosity)).min((4.0 * dw * body.diameter / (3.0 * 0.4 * fluid.density)).sqrt());
    let fall = (height / v_t).max((2.0 * height / gravity).sqrt());
    // DOP853's stability interval is about 6 step lengths per τ
    (fall.min(t_max) / (6.0 * tau), fall)
}

/// The longest fall the rig integrates from a release height `height` (m) at `gravity`
/// (m/s²): twenty times the fall time in vacuum of the height plus a diameter, plus 1 s.
pub fn approach_time_limit_s(height: Real, diameter: Real, gravity: Real) -> Real {
    20.0 * (2.0 * (height + diameter) / gravity).sqrt() + 1.0
}

/// Whether the fall from `height` (m) through `fluid` reaches the plate within the rig's
/// time limit and step budget (see [`flight_steps`]); the refusal names the viscosity.
pub fn check_flight(body: &Body, fluid: &Fluid, gravity: Real, height: Real) -> Result<(), FluidProblem> {
    let t_max = approach_time_limit_s(height, body.diameter, gravity);
    let (steps, fall) = flight_steps(body, fluid, gravity, height, t_max);
    if fall > t_max {
        // the field whose bound governs: Stokes' (the viscosity) or Newton's (the density)
        let stokes = (body.density - fluid.density) * gravity * body.diameter.powi(2) / (18.0 * fluid.viscosity);
        let which: fn(String) -> FluidProblem = if height / fall < stokes {
            FluidProblem::Density
        } else {
            FluidProblem::Viscosity
        };
        return Err(which(format!(
            "in a fluid of {} kg/m³ and {} Pa·s the granule settles at about {} m/s at most (its terminal speed) and would take {} s or more to fall {} m, longer than the rig's flight limit of {} s: choose a lighter or less viscous fluid or a lower height",
            readable(fluid.density),
            readable(fluid.viscosity),
            readable(height / fall),
            readable(fall),
            readable(height),
            readable(t_max)
        )));
    }
    if steps > MAX_FLIGHT_STEPS {
        return Err(FluidProblem::Viscosity(format!(
            "a fall through a fluid of {} Pa·s needs about {} integration steps (the drag relaxes the speed in {} s), more than the {} the rig takes for one flight: choose a less viscous fluid or a larger granule",
            readable(fluid.viscosity),
            readable(steps.round()),
            readable(fall / (6.0 * steps).max(1.0)),
            MAX_FLIGHT_STEPS
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const GRANULE: Body = Body {
        diameter: 1e-3,
        density: 1000.0,
    };

    #[test]
    fn a_fluid_denser_than_the_granule_is_refused_at_its_density() {
        let water_like = Fluid {
            density: 1000.0,
            viscosity: 1e-3,
        };
        assert!(matches!(
            check_fluid(&GRANULE, &water_like),
            Err(FluidProblem::Density(_))
        ));
        let air = Fluid {
            density: 1.18,
            viscosity: 1.8e-5,
        };
        assert_eq!(check_fluid(&GRANULE, &air), Ok(()));
    }

    #[test]
    fn a_viscosity_outside_its_range_is_refused() {
        for eta in [5e-324, 1e-7, 11.0, Real::NAN] {
            let f = Fluid {
                density: 1.0,
                viscosity: eta,
            };
            assert!(
                matches!(check_fluid(&GRANULE, &f), Err(FluidProblem::Viscosity(_))),
                "{eta}"
            );
        }
    }

    #[test]
    fn a_viscous_fluid_needs_many_steps_and_air_few() {
        let honey = Fluid {
            density: 1400.0,
            viscosity: 10.0,
        };
        let heavy = Body {
            diameter: 1e-3,
            density: 2000.0,
        };
        let (steps, fall) = flight_steps(&heavy, &honey, 9.81, 0.1, 1e9);
        // Stokes: v_t = 600·9.81·1e-6/180 = 3.27e-5 m/s, 0.1 m in 3058 s;
        // τ = (2000 + 700)·1e-6/180 = 1.5e-5 s, so 3058/(6τ) = 3.4e7 steps
        assert!((fall - 0.1 / (600.0 * 9.81 * 1e-6 / 180.0)).abs() < 1e-6 * fall);
        let tau = 2700.0 * 1e-6 / 180.0;
        assert!((steps - fall / (6.0 * tau)).abs() < 1e-9 * steps, "{steps}");
        let air = Fluid {
            density: 1.18,
            viscosity: 1.8e-5,
        };
        let (steps, _) = flight_steps(&heavy, &air, 9.81, 0.1, 10.0);
        assert!(steps < 100.0, "{steps}");
    }

    #[test]
    fn the_default_exposure_fits_in_a_frame() {
        assert_eq!(default_exposure_s(4000.0), 1e-5);
        assert_eq!(default_exposure_s(2e5), 5e-6);
        assert!(default_exposure_s(1e6) <= 1e-6);
    }
}
