//! Models sized to the scene: before simulating, the relative size of every effect the
//! free-fall rig knows on the results it reports, estimated from closed forms; an effect
//! the rig has is included only where it exceeds the tolerance (or always with the full
//! model), one it has not is reported, and warned about where it matters.

use super::flight::{Body, FlightModel, Fluid};
use super::plate::Plate;
use crate::closed_form::drag::drag_force;
use crate::closed_form::restitution::thornton;
use crate::closed_form::waves::radiated_energy_fraction;
use crate::contact::{AnyLaw, History, Kinematics, NormalLaw};
use crate::impact::ImpactScene;
use crate::math::{Real, readable};
use crate::numerics::gauss_legendre::rule;

pub use crate::rigs::model_report::Effect;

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
    pub warnings: Vec<String>,
}

fn reason_included(name: &str, estimate: Real, tol: Real, full: bool) -> (bool, String) {
    if full {
        (
            true,
            format!("the full model includes {name} ({} of the results)", readable(estimate)),
        )
    } else if estimate > tol {
        (
            true,
            format!("{} exceeds the tolerance {}", readable(estimate), readable(tol)),
        )
    } else {
        (
            false,
            format!("{} is below the tolerance {}", readable(estimate), readable(tol)),
        )
    }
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

/// Estimated peak force (N) and contact time (s) of an impact of `law` at `speed`, and
/// the relative change of the peak force that the plate's compliance makes against the
/// same law on a rigid plate (`rigid_law`; F_max ∝ k^{2/5} for Hertz).
pub fn impact_estimates(
    law: AnyLaw,
    rigid_law: Option<AnyLaw>,
    mass: Real,
    radius: Real,
    speed: Real,
) -> (Real, Real, Real) {
    let Ok(scene) = ImpactScene::normal(law, mass, radius, speed.max(1e-6)) else {
        return (1.0, 1e-5, 0.0);
    };
    let s = scene.max_overlap_estimate();
    let f = law.force(&Kinematics::at(s), &History::default());
    let change = rigid_law.map_or(0.0, |r| {
        let fr = r.force(&Kinematics::at(s), &History::default());
        if fr > 0.0 {
            ((f / fr).powf(0.4) - 1.0).abs()
        } else {
            0.0
        }
    });
    (f.max(1e-12), scene.contact_time_estimate(), change)
}

/// The yield velocity (Eq. 63) of an impact: the elastic-plastic law's own, or for an
/// elastic Hertz law the material's (its E* with the preset's p_F); `None` otherwise, m/s.
pub fn yield_velocity_of(law: &AnyLaw, preset_yield_pressure: Option<Real>, density: Real) -> Option<Real> {
    use crate::closed_form::elastic_plastic_impact::yield_velocity;
    match (law, preset_yield_pressure) {
        (AnyLaw::Hertz(h), Some(p)) => Some(yield_velocity(p, h.e_star, density)),
        (AnyLaw::ElasticPlastic(l), _) => Some(yield_velocity(
            l.yield_point.yield_pressure,
            l.yield_point.e_star,
            density,
        )),
        _ => None,
    }
}

/// Whether a law yields (`Some(true)`), dissipates otherwise (`Some(false)`), or is
/// elastic (`None`, to be checked against the yield velocity).
pub fn law_yields(law: &AnyLaw) -> Option<bool> {
    match law {
        AnyLaw::Hertz(_) => None,
        AnyLaw::KelvinVoigt(_) | AnyLaw::Maxwell(_) | AnyLaw::HertzDamped(_) => Some(false),
        _ => Some(true),
    }
}

/// Estimate every effect and decide.
pub fn decide(s: &Scene, tolerance: Real, full: bool) -> Decision {
    let mut report = Vec::new();
    let mut warnings = Vec::new();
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
    // the flight's effects: included where they exceed the tolerance, and only in a fluid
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
    let drag_in = flight(
        "drag",
        drag,
        format!("Kaskas' c_D with ½ρ_f v² (Eq. 48 corrected), {drag_basis}"),
    );
    let buoy_in = flight(
        "buoyancy",
        0.5 * rho_ratio,
        "ρ_f/(2ρ1) on the velocities of the flight".into(),
    );
    let added_in = flight(
        "added_mass",
        0.25 * rho_ratio,
        "½ρ_f V accelerated with the granule, ρ_f/(4ρ1) on the velocities".into(),
    );
    let grav = s.body.mass() * s.gravity / s.max_force.max(1e-300);
    let (grav_in, why) = reason_included("gravity during contact", grav, tolerance, full);
    report.push(Effect {
        effect: "gravity_during_contact",
        estimate: grav,
        included: grav_in,
        reason: format!("{why}: m g/F_max with F_max ≈ {} N", readable(s.max_force)),
    });
    let (comp_in, why) = reason_included("the plate's compliance", s.compliance_change, tolerance, full);
    let elastic_plate = matches!(s.plate.material, super::plate::PlateMaterial::Elastic { .. });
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
    waves(s, tolerance, &mut report, &mut warnings);
    yield_effect(s, tolerance, &mut report, &mut warnings);
    // air cushioning: Gondret et al. (2002), e/e_dry = exp(−35/St), an upper bound in a gas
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
        warnings.push(format!(
            "air cushioning may lower e by up to {} at Stokes number {} (not modelled)",
            readable(cushion),
            readable(st)
        ));
    }
    let rotation = if s.oblique {
        s.plate.inclination.sin().max(1e-3)
    } else {
        0.0
    };
    report.push(Effect {
        effect: "rotation",
        estimate: rotation,
        included: s.oblique,
        reason: if s.oblique {
            "an oblique impact with friction: the tangential spring, slip and spin are integrated".into()
        } else {
            "a normal impact without friction: no tangential force, no spin".into()
        },
    });
    Decision {
        flight: FlightModel {
            gravity: s.gravity,
            fluid: s.fluid,
            drag: drag_in,
            buoyancy: buoy_in,
            added_mass: added_in,
        },
        gravity_during_contact: grav_in,
        target_compliance: comp_in,
        report,
        warnings,
    }
}

/// Elastic waves into the plate (Hunter's estimate) and the plate's thickness (Eq. 51).
fn waves(s: &Scene, tolerance: Real, report: &mut Vec<Effect>, warnings: &mut Vec<String>) {
    let e_kin = 0.5 * s.body.mass() * s.impact_speed.powi(2);
    let super::plate::PlateMaterial::Elastic { density, .. } = s.plate.material else {
        for name in ["elastic_waves", "plate_thickness"] {
            report.push(Effect {
                effect: name,
                estimate: 0.0,
                included: false,
                reason: "a rigid plate carries no waves".into(),
            });
        }
        return;
    };
    let check = s.plate.wave_check(s.contact_time).expect("an elastic plate");
    let lambda = radiated_energy_fraction(
        s.max_force,
        s.contact_time,
        e_kin,
        density,
        check.transversal_speed_m_per_s,
    );
    // a loss λ of the energy lowers e by about λ/2
    let on_e = 0.5 * lambda;
    report.push(Effect {
        effect: "elastic_waves",
        estimate: on_e,
        included: false,
        reason: format!(
            "not modelled: about {} of the impact energy is radiated into the plate (Hunter 1957 scaled by ∫Ḟ²dt), lowering e by about {}",
            readable(lambda),
            readable(on_e)
        ),
    });
    if on_e > tolerance {
        warnings.push(format!(
            "elastic waves in the plate may lower e by about {} (not modelled)",
            readable(on_e)
        ));
    }
    let thin = if check.thick_enough { 0.0 } else { on_e };
    report.push(Effect {
        effect: "plate_thickness",
        estimate: thin,
        included: false,
        reason: format!(
            "Eq. 51: the longitudinal wave's round trip needs δ > v_l t_c/2 = {} m (v_l = {} m/s by Eq. 52, t_c ≈ {} s); the plate is {} m: {}",
            readable(check.minimum_thickness_m),
            readable(check.longitudinal_speed_m_per_s),
            readable(s.contact_time),
            readable(s.plate.thickness),
            if check.thick_enough {
                "thick enough, reflections return after the contact"
            } else {
                "too thin, reflections return during the contact (not modelled)"
            }
        ),
    });
    if !check.thick_enough {
        warnings.push(format!(
            "the plate ({} m) is thinner than Eq. 51's {} m for this contact time: reflected waves return during the contact (docs/PHYSICS.md §2.6)",
            readable(s.plate.thickness),
            readable(check.minimum_thickness_m)
        ));
    }
}

/// Yield against the yield velocity (Eq. 63).
fn yield_effect(s: &Scene, tolerance: Real, report: &mut Vec<Effect>, warnings: &mut Vec<String>) {
    let (estimate, included, reason) = match (s.law_yields, s.yield_velocity) {
        (Some(true), vf) => (
            vf.map_or(0.0, |vf| 1.0 - thornton(s.impact_speed, vf)),
            true,
            "the law yields (its plastic branch is the model)".to_string(),
        ),
        (Some(false), _) => (
            0.0,
            false,
            "the law has no yield: its dissipation is its own".to_string(),
        ),
        (None, Some(vf)) => {
            let est = 1.0 - thornton(s.impact_speed, vf);
            if est > tolerance {
                warnings.push(format!(
                    "the impact at {} m/s exceeds the yield velocity {} m/s (Eq. 63): an elastic law misses about {} of e",
                    readable(s.impact_speed),
                    readable(vf),
                    readable(est)
                ));
            }
            (
                est,
                false,
                format!(
                    "not in an elastic law: v = {} m/s against v_F = {} m/s (Eq. 63), 1 − e by Thornton's model",
                    readable(s.impact_speed),
                    readable(vf)
                ),
            )
        }
        (None, None) => (0.0, false, "an elastic law, no yield point known".to_string()),
    };
    report.push(Effect {
        effect: "yield",
        estimate,
        included,
        reason,
    });
}
