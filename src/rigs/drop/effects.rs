//! Models sized to the scene: before simulating, the relative size of every effect the
//! free-fall rig knows on the results it reports, estimated from closed forms; an effect
//! the rig has is included only where it exceeds the tolerance (or always with the full
//! model), one it has not is reported, and warned about where it matters.

use super::flight::{Body, FlightModel, Fluid};
use super::plate::{Plate, PlateMaterial};
use crate::closed_form::drag::drag_force;
use crate::impact::effects::{WaveInput, reason_included, rotation, waves, yield_effect};
use crate::math::{Real, readable};
use crate::numerics::gauss_legendre::rule;

pub use crate::impact::effects::{Effect, Warning, impact_estimates, law_yields, yield_velocity_of};

/// What the estimates need to know of a scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scene {
    /// The granule.
    pub body: Body,
    /// The air (`None`: vacuum).
    pub fluid: Option<Fluid>,
    /// g, m/s².
    pub gravity: Real,
    /// Drop height, if the fall is simulated, m.
    pub height: Option<Real>,
    /// Impact speed (in vacuum from the height, else as given), m/s.
    pub impact_speed: Real,
    /// The plate.
    pub plate: Plate,
    /// Estimated peak force of the impact, N.
    pub max_force: Real,
    /// Estimated contact time, s.
    pub contact_time: Real,
    /// Relative change of the peak force that the plate's compliance makes (0 for a
    /// rigid plate or a law whose stiffness is given directly).
    pub compliance_change: Real,
    /// The law's own yield (`None`: an elastic law, with the yield velocity v_F of the
    /// material if known; `Some(true)`: the law yields).
    pub law_yields: Option<bool>,
    /// Yield velocity of the material (Eq. 63), if known, m/s.
    pub yield_velocity: Option<Real>,
    /// Whether a tangential law is given and the impact is oblique.
    pub oblique: bool,
}

/// The report and what to include.
#[derive(Clone, Debug, PartialEq)]
pub struct Decision {
    /// The flight model.
    pub flight: FlightModel,
    /// Gravity during the contact.
    pub gravity_during_contact: bool,
    /// The plate's compliance in E* (Eq. 4).
    pub target_compliance: bool,
    /// The report.
    pub report: Vec<Effect>,
    /// Effects that the rig does not model but that exceed the tolerance.
    pub warnings: Vec<Warning>,
}

/// Relative loss of impact speed by drag over a fall of `h` from rest, to first order:
/// δv/v = ∫0^h F_D(√(2gz)) dz/(2 m g h) (16-point Gauss–Legendre).
pub fn drag_on_fall(body: &Body, fluid: &Fluid, g: Real, h: Real) -> Real {
    if h <= 0.0 {
        return 0.0;
    }
    let f = |z: Real| drag_force((2.0 * g * z).sqrt(), body.diameter, fluid.density, fluid.viscosity);
    rule(16).integrate(f, 0.0, h) / (2.0 * body.mass() * g * h)
}

/// Estimate every effect and decide.
pub fn decide(s: &Scene, tolerance: Real, full: bool) -> Decision {
    let mut report = Vec::new();
    let mut warnings = Vec::new();
    let (drag, buoyancy, added_mass) = flight_effects(s, tolerance, full, &mut report);
    let (gravity_during_contact, target_compliance) = contact_effects(s, tolerance, full, &mut report);
    let e_kin = 0.5 * s.body.mass() * s.impact_speed.powi(2);
    let w = WaveInput {
        max_force: s.max_force,
        contact_time: s.contact_time,
        kinetic_energy: e_kin,
    };
    waves(
        s.plate.wall(),
        w,
        tolerance,
        "a rigid plate carries no waves",
        &mut report,
        &mut warnings,
    );
    report.push(yield_effect(
        s.law_yields,
        s.yield_velocity,
        s.impact_speed,
        tolerance,
        &mut warnings,
    ));
    air_cushioning(s, tolerance, &mut report, &mut warnings);
    report.push(rotation(s.oblique, s.plate.inclination.sin()));
    Decision {
        flight: FlightModel {
            gravity: s.gravity,
            fluid: s.fluid,
            drag,
            buoyancy,
            added_mass,
        },
        gravity_during_contact,
        target_compliance,
        report,
        warnings,
    }
}

/// Drag, buoyancy and added mass: included where they exceed the tolerance, and only in
/// a fluid.
fn flight_effects(s: &Scene, tolerance: Real, full: bool, report: &mut Vec<Effect>) -> (bool, bool, bool) {
    let rho_ratio = s.fluid.map_or(0.0, |f| f.density / s.body.density);
    // drag on the impact velocity (or on the rebound, when the speed is given)
    let (drag, drag_basis) = match (s.fluid, s.height) {
        (None, _) => (0.0, "in vacuum".to_string()),
        (Some(f), Some(h)) => (
            // the largest of the numbers reported: the rebound height loses twice the
            // impact speed's relative loss on the fall and at most twice it on the rise
            // (e from heights half of that, the impact velocity a quarter)
            4.0 * drag_on_fall(&s.body, &f, s.gravity, h),
            format!(
                "on the rebound height after a fall of {} m (4 × the impact speed's relative loss: the largest effect on the numbers reported)",
                readable(h)
            ),
        ),
        (Some(f), None) => {
            let h = s.impact_speed.powi(2) / (2.0 * s.gravity);
            (
                // the rebound height loses twice the rise's relative speed loss
                2.0 * drag_on_fall(&s.body, &f, s.gravity, h),
                format!(
                    "on the rebound height (2 × the rise's relative speed loss; the rise at most the impact speed, up to {} m)",
                    readable(h)
                ),
            )
        }
    };
    let mut flight = |effect: &'static str, estimate: Real, what: String| {
        let (inside, why) = reason_included(effect, estimate, tolerance, full);
        let included = inside && s.fluid.is_some();
        report.push(Effect {
            effect,
            estimate,
            included,
            reason: format!("{why}: {what}"),
        });
        included
    };
    (
        flight(
            "drag",
            drag,
            format!("Kaskas' c_D with ½ρ_f v² (Eq. 48 corrected), {drag_basis}"),
        ),
        flight(
            "buoyancy",
            0.5 * rho_ratio,
            "ρ_f/(2ρ1) on the velocities of the flight".into(),
        ),
        flight(
            "added_mass",
            0.25 * rho_ratio,
            "½ρ_f V accelerated with the granule, ρ_f/(4ρ1) on the velocities".into(),
        ),
    )
}

/// Gravity during the contact and the plate's compliance, by the tolerance.
fn contact_effects(s: &Scene, tolerance: Real, full: bool, report: &mut Vec<Effect>) -> (bool, bool) {
    let grav = s.body.mass() * s.gravity / s.max_force.max(1e-300);
    let (grav_in, why) = reason_included("gravity during contact", grav, tolerance, full);
    report.push(Effect {
        effect: "gravity_during_contact",
        estimate: grav,
        included: grav_in,
        reason: format!("{why}: m g/F_max with F_max ≈ {} N", readable(s.max_force)),
    });
    let (comp_in, why) = reason_included("the plate's compliance", s.compliance_change, tolerance, full);
    let elastic_plate = matches!(s.plate.material, PlateMaterial::Elastic { .. });
    report.push(Effect {
        effect: "target_compliance",
        estimate: s.compliance_change,
        included: comp_in && elastic_plate && s.compliance_change > 0.0,
        reason: if !elastic_plate {
            "a rigid plate has none".into()
        } else if s.compliance_change == 0.0 {
            "the law's stiffnesses are given directly (measured on the rig's steel), E* does not enter".into()
        } else {
            format!("{why}: Eq. 4's plate term, its change of F_max")
        },
    });
    (grav_in, comp_in)
}

/// Air cushioning: Gondret et al. (2002), e/e_dry = exp(−35/St), an upper bound in a gas
/// (not modelled).
fn air_cushioning(s: &Scene, tolerance: Real, report: &mut Vec<Effect>, warnings: &mut Vec<Warning>) {
    let st = s.fluid.map_or(Real::INFINITY, |f| {
        s.body.density * s.impact_speed * s.body.diameter / (9.0 * f.viscosity)
    });
    let cushion = -(-35.0 / st).exp_m1();
    report.push(Effect {
        effect: "air_cushioning",
        estimate: cushion,
        included: false,
        reason: format!(
            "not modelled: Stokes number {}, 1 − exp(−35/St) (Gondret et al. 2002, measured in liquids; an upper bound in air)",
            readable(st)
        ),
    });
    if cushion > tolerance {
        warnings.push(Warning::new(
            "air_cushioning",
            format!(
                "air cushioning may lower e by up to {} at Stokes number {} (not modelled)",
                readable(cushion),
                readable(st)
            ),
        ));
    }
}
