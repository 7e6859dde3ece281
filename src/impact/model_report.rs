//! The model report of one impact as the impact route runs it: each effect of
//! [`super::effects`] estimated, and included as the request asks — gravity when a
//! gravity is given, the target's compliance as the target and the law make it; elastic
//! waves and the plate's thickness for the rig's steel plate; yield and rotation.

use super::ImpactScene;
use super::effects::{Effect, Wall, WaveInput, impact_estimates, law_yields, rotation, waves, yield_effect};
use crate::contact::assembly::{Contact, Partner};
use crate::materials::granule::ResolvedGranule;
use crate::math::{GRAVITY, Real, readable};

/// The tolerance above which an effect counts (the drop rig's default).
const TOLERANCE: Real = 1.0e-3;

/// The report of an impact whose gravity during the contact is `gravity` (0: neglected).
pub fn as_asked(scene: &ImpactScene, contact: &Contact, g: &ResolvedGranule, gravity: Real) -> Vec<Effect> {
    let v = scene.normal_velocity();
    let (max_force, contact_time, change) =
        impact_estimates(contact.law, g.rigid_law(), scene.mass, contact.granule_radius, v);
    let preset_yield = g.preset.map(|m| m.yield_pressure.value);
    let yield_velocity = super::effects::yield_velocity_of(&contact.law, preset_yield, g.granule.density);
    let mass = crate::contact::geometry::sphere_mass(g.granule.diameter, g.granule.density);
    let g_est = if gravity > 0.0 { gravity } else { GRAVITY };
    let mut report = vec![
        gravity_line(mass * g_est / max_force.max(1e-300), max_force, gravity > 0.0),
        compliance_line(change, contact, g.partner),
    ];
    let wall = g.on_rig_plate().then(Wall::rig_plate);
    let w = WaveInput {
        max_force,
        contact_time,
        kinetic_energy: 0.5 * mass * v * v,
    };
    let none = "estimated for the rig's steel plate only";
    waves(wall, w, TOLERANCE, none, &mut report, &mut Vec::new());
    let speed = v;
    report.push(yield_effect(
        law_yields(&contact.law),
        yield_velocity,
        speed,
        TOLERANCE,
        &mut Vec::new(),
    ));
    report.push(rotation(scene.is_oblique(), 0.0));
    report
}

fn gravity_line(estimate: Real, max_force: Real, included: bool) -> Effect {
    Effect {
        effect: "gravity_during_contact",
        estimate,
        included,
        reason: format!(
            "{}: m g/F_max = {} with F_max ≈ {} N",
            if included {
                "included, as gravity_m_per_s2 asks"
            } else {
                "neglected (gravity_m_per_s2 = 0, the default)"
            },
            readable(estimate),
            readable(max_force)
        ),
    }
}

fn compliance_line(change: Real, contact: &Contact, partner: Partner) -> Effect {
    let included = contact.partner_compliance_entered && !matches!(partner, Partner::Rigid);
    Effect {
        effect: "target_compliance",
        estimate: change,
        included,
        reason: match partner {
            Partner::Rigid => "a rigid target has none".into(),
            Partner::Granule { .. } => "a granule partner: its compliance is in E* (Eq. 4)".into(),
            Partner::Wall(_) if included => format!(
                "included in E* by Eq. 4: against a rigid wall F_max would be {} higher (relative)",
                readable(change)
            ),
            Partner::Wall(_) => format!(
                "did not enter: the {} law's stiffnesses are given directly and do not use E*",
                contact.law.name()
            ),
        },
    }
}
