//! The model report of a compression test: each effect the rig knows, its estimated
//! relative size and whether the test includes it — inertia (against the work of a load
//! to 1 N, found by a root solve), the plates' compliance (Eq. 4, for this granule's
//! modulus), the frame, breakage, the sensor, cyclic hardening and creep.

use super::Machine;
use super::Specimen;
use super::creep::{CREEP_FRACTION, CREEP_TIME};
use super::program::{Control, DEFAULT_SPEED_M_PER_S, Program, Step};
use crate::contact::assembly::{Contact, Partner};
use crate::contact::{AnyLaw, Compressed, History, Kinematics, NormalLaw};
use crate::impact::effects::Effect;
use crate::materials::granule::ResolvedGranule;
use crate::math::{Real, readable};
use crate::numerics::roots::brent;

/// The force whose loading work scales the inertia estimate, N.
const REFERENCE_FORCE_N: Real = 1.0;

/// Which effects the test models, with their estimated size.
pub fn report(
    spec: &Specimen,
    program: &Program,
    m: &Machine,
    g: &ResolvedGranule,
    contact: &Contact,
    breakage: Option<Real>,
) -> Vec<Effect> {
    vec![
        inertia(spec, program),
        plate_compliance(g, contact),
        frame(m),
        breakage_line(breakage),
        sensor(m),
        hardening(spec),
        creep(has_hold(&program.steps)),
    ]
}

/// The granule's kinetic energy at the punch speed over the work of loading it to 1 N.
fn inertia(spec: &Specimen, program: &Program) -> Effect {
    let v = program_speed(&program.steps).unwrap_or(DEFAULT_SPEED_M_PER_S);
    let ke = 0.5 * spec.mass * v * v;
    let law = Compressed(spec.law);
    let force = |s: Real| law.force(&Kinematics::at(s), &History::default()) - REFERENCE_FORCE_N;
    let s1 = brent(force, 0.0, 0.5 * spec.diameter, 1e-15).map_or(1e-6, |r| r.x);
    let work = law.closed_loading_work(s1).unwrap_or(0.5 * s1);
    let ratio = ke / work.max(1e-300);
    Effect {
        effect: "inertia",
        estimate: ratio,
        included: false,
        reason: format!(
            "quasi-static: the granule's kinetic energy at the punch speed is {} of the work of loading it to 1 N, so each sample solves force equilibrium instead of an ODE",
            readable(ratio)
        ),
    }
}

/// The law's E* (the paper's 2/(c1 + c2)), where its stiffness comes from one.
fn e_star_of(law: &AnyLaw) -> Option<Real> {
    match law {
        AnyLaw::Hertz(h) => Some(h.e_star),
        AnyLaw::ElasticPlastic(l) => Some(l.yield_point.e_star),
        AnyLaw::ElasticPerfectlyPlastic(l) => Some(l.yield_point.e_star),
        AnyLaw::Thornton(t) => Some(2.0 * t.e_usual),
        AnyLaw::HertzDamped(h) => Some(h.e_star),
        _ => None,
    }
}

/// The plates' compliance: the relative lowering of E* by steel plates against rigid ones,
/// 1 − E*_steel/E*_rigid = c_plate/(c_granule + c_plate) (Eq. 4), for this granule.
fn plate_compliance(g: &ResolvedGranule, contact: &Contact) -> Effect {
    let c_plate = crate::materials::library().target.elastic_body().compliance();
    let steel = g.partner != Partner::Rigid;
    let fitted_on_steel = g.law.is_none() && g.preset.is_some();
    let effect = |estimate: Real, included: bool, reason: String| Effect {
        effect: "plate_compliance",
        estimate,
        included,
        reason,
    };
    let Some(e_star) = e_star_of(&contact.law).filter(|_| contact.partner_compliance_entered) else {
        return effect(
            0.0,
            false,
            format!(
                "the {} law's stiffnesses are given directly and do not use E*: the plates' compliance does not enter",
                contact.law.name()
            ),
        );
    };
    // the granule's own compliance: E* holds the plates' where they entered
    let c_granule = if steel || fitted_on_steel {
        2.0 / e_star - c_plate
    } else {
        2.0 / e_star
    };
    let lowering = c_plate / (c_granule + c_plate);
    let r = readable(lowering);
    match (steel, fitted_on_steel) {
        (_, true) => effect(
            lowering,
            true,
            format!(
                "the preset's law was fitted to tests against the rig's steel plates: their compliance is inside its E* (Eq. 4 lowers E* by {r} against rigid plates){}",
                if steel { "" } else { ", also with rigid plates asked" }
            ),
        ),
        (true, false) => effect(
            lowering,
            true,
            format!("steel plates: their compliance enters E* by Eq. 4 and lowers it by {r} against rigid plates"),
        ),
        (false, false) => effect(
            0.0,
            false,
            format!("rigid plates: no compliance; the rig's steel plates would lower E* by {r} (Eq. 4)"),
        ),
    }
}

fn frame(m: &Machine) -> Effect {
    Effect {
        effect: "frame_compliance",
        estimate: m.frame_stiffness.map_or(0.0, |k| 1.0 / k),
        included: m.frame_stiffness.is_some(),
        reason: match m.frame_stiffness {
            Some(k) => format!(
                "a frame of {} N/m in series: the punch displacement includes F/k_frame",
                readable(k)
            ),
            None => "no frame stiffness given: a stiff frame (the recorded displacement is the granule's)".into(),
        },
    }
}

fn breakage_line(breakage: Option<Real>) -> Effect {
    Effect {
        effect: "breakage",
        estimate: breakage.unwrap_or(0.0),
        included: breakage.is_some(),
        reason: match breakage {
            Some(f) => format!(
                "the granule breaks at F_B = {} N; detection by a drop from the peak",
                readable(f)
            ),
            None => "breakage switched off".into(),
        },
    }
}

fn sensor(m: &Machine) -> Effect {
    Effect {
        effect: "sensor_noise",
        estimate: m.force_noise,
        included: m.force_noise > 0.0 || m.force_resolution > 0.0,
        reason: format!(
            "force readings with noise σ = {} N and resolution {} N (seed {})",
            readable(m.force_noise),
            readable(m.force_resolution),
            m.seed
        ),
    }
}

fn hardening(spec: &Specimen) -> Effect {
    Effect {
        effect: "cyclic_hardening",
        estimate: spec.hardening.map_or(0.0, |h| h.alpha),
        included: spec.hardening.is_some(),
        reason: match spec.hardening {
            Some(h) => format!(
                "Eqs. 54–60: each reload after a full unload adds s_pl,1/z^α (α = {}) and stiffens the elastic branch; the estimate is α",
                readable(h.alpha)
            ),
            None => "off: reloading below the previous maximum follows the law's unloading curve elastically".into(),
        },
    }
}

fn creep(holds: bool) -> Effect {
    Effect {
        effect: "creep",
        estimate: if holds { CREEP_FRACTION } else { 0.0 },
        included: holds,
        reason: if holds {
            format!(
                "at holds: a retardation element in series, {} % of the elastic displacement creeps under load (the force relaxes at a held position, the punch advances at a held force) and {} % of the permanent deformation recovers unloaded, with τ = {} s (95 % within 10 s, the paper's recovery after unloading)",
                readable(100.0 * CREEP_FRACTION),
                readable(100.0 * CREEP_FRACTION),
                readable(CREEP_TIME)
            )
        } else {
            "the program has no hold: creep does not enter".into()
        },
    }
}

fn program_speed(steps: &[Step]) -> Option<Real> {
    steps.iter().find_map(|s| match s {
        Step::Load {
            control: Control::Position,
            speed,
            ..
        } => Some(*speed),
        Step::Cycle { steps, .. } => program_speed(steps),
        _ => None,
    })
}

fn has_hold(steps: &[Step]) -> bool {
    steps.iter().any(|s| match s {
        Step::Hold { .. } => true,
        Step::Cycle { steps, .. } => has_hold(steps),
        _ => false,
    })
}
