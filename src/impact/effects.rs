//! The effects of one impact, estimated before simulating from closed forms: the peak
//! force and contact time, gravity during the contact, the target's compliance (Eq. 4),
//! elastic waves into an elastic plate and its thickness (Eqs. 51–52), yield against the
//! yield velocity (Eq. 63) and rotation. Each is a line of a model report (its relative
//! size on the results, whether it is included, why); what is not modelled but matters
//! is a [`Warning`] with a machine code. The free-fall rig adds its flight's effects
//! (`rigs::drop::effects`).

use crate::closed_form::restitution::thornton;
use crate::closed_form::waves::{
    longitudinal_speed, minimum_lateral_size, minimum_thickness, radiated_energy_fraction, transversal_speed,
};
use crate::contact::geometry::ElasticBody;
use crate::contact::{AnyLaw, History, Kinematics, NormalLaw};
use crate::impact::ImpactScene;
use crate::math::{Real, readable};

/// One line of a model report. (Serialize: the drop and DEM routes still write it as it
/// is; the impact and compression routes write their own view of it.)
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Effect {
    /// Name (a machine code).
    pub effect: &'static str,
    /// Estimated relative size on the reported results.
    pub estimate: Real,
    /// Whether the simulation included it.
    pub included: bool,
    /// Why, with the numbers.
    pub reason: String,
}

/// A warning: a machine code to filter on and the words for a reader.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// Machine code (`plate_thickness`, `elastic_waves`, `yield_velocity`, …).
    pub code: &'static str,
    /// The warning in words.
    pub message: String,
}

impl Warning {
    /// The words of each warning, in order (the wire's `warnings`).
    pub fn messages(warnings: &[Warning]) -> Vec<String> {
        warnings.iter().map(|w| w.message.clone()).collect()
    }

    /// A warning with its code.
    pub fn new(code: &'static str, message: impl Into<String>) -> Self {
        Warning {
            code,
            message: message.into(),
        }
    }
}

/// An elastic plate of finite size as a target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wall {
    /// E2, ν2.
    pub body: ElasticBody,
    /// ρ2, kg/m³.
    pub density: Real,
    /// Thickness, m.
    pub thickness: Real,
    /// Lateral size, m.
    pub width: Real,
}

/// The wave criteria of Eqs. 51–52 for a contact time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveCheck {
    /// v_l (Eq. 52), m/s.
    pub longitudinal_speed_m_per_s: Real,
    /// v_t (Eq. 52), m/s.
    pub transversal_speed_m_per_s: Real,
    /// δ_min = v_l t_c/2 (Eq. 51), m.
    pub minimum_thickness_m: Real,
    /// b_min = 2 v_t t_c, m.
    pub minimum_width_m: Real,
    /// Whether the plate is thicker than δ_min.
    pub thick_enough: bool,
    /// Whether the plate is at least b_min wide.
    pub wide_enough: bool,
}

impl Wall {
    /// The rig's hardened steel plate (the material library's target).
    pub fn rig_plate() -> Wall {
        let t = &crate::materials::library().target;
        Wall {
            body: t.elastic_body(),
            density: t.density.value,
            thickness: t.thickness.value,
            width: t.width.value,
        }
    }

    /// Eqs. 51–52 for `contact_time` (s).
    pub fn wave_check(&self, contact_time: Real) -> WaveCheck {
        let (e, nu) = (self.body.youngs_modulus, self.body.poisson_ratio);
        let vl = longitudinal_speed(e, nu, self.density);
        let vt = transversal_speed(e, nu, self.density);
        let dmin = minimum_thickness(vl, contact_time);
        let bmin = minimum_lateral_size(vt, contact_time);
        WaveCheck {
            longitudinal_speed_m_per_s: vl,
            transversal_speed_m_per_s: vt,
            minimum_thickness_m: dmin,
            minimum_width_m: bmin,
            thick_enough: self.thickness > dmin,
            wide_enough: self.width >= bmin,
        }
    }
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

/// Included by the tolerance (or by the full model), and why.
pub fn reason_included(name: &str, estimate: Real, tol: Real, full: bool) -> (bool, String) {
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

/// What the wave estimates need of an impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveInput {
    /// Estimated peak force, N.
    pub max_force: Real,
    /// Estimated contact time, s.
    pub contact_time: Real,
    /// ½ m v², J.
    pub kinetic_energy: Real,
}

/// Elastic waves into the plate (Hunter's estimate) and the plate's thickness (Eq. 51);
/// without an elastic plate both lines say `none_reason`.
pub fn waves(
    wall: Option<Wall>,
    w: WaveInput,
    tolerance: Real,
    none_reason: &str,
    report: &mut Vec<Effect>,
    warnings: &mut Vec<Warning>,
) {
    let Some(wall) = wall else {
        for name in ["elastic_waves", "plate_thickness"] {
            report.push(Effect {
                effect: name,
                estimate: 0.0,
                included: false,
                reason: none_reason.into(),
            });
        }
        return;
    };
    let check = wall.wave_check(w.contact_time);
    let lambda = radiated_energy_fraction(
        w.max_force,
        w.contact_time,
        w.kinetic_energy,
        wall.density,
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
        warnings.push(Warning::new(
            "elastic_waves",
            format!(
                "elastic waves in the plate may lower e by about {} (not modelled)",
                readable(on_e)
            ),
        ));
    }
    thickness(wall, &check, w.contact_time, on_e, report, warnings);
}

/// The plate's thickness against Eq. 51.
fn thickness(
    wall: Wall,
    check: &WaveCheck,
    contact_time: Real,
    on_e: Real,
    report: &mut Vec<Effect>,
    warnings: &mut Vec<Warning>,
) {
    let thin = if check.thick_enough { 0.0 } else { on_e };
    report.push(Effect {
        effect: "plate_thickness",
        estimate: thin,
        included: false,
        reason: format!(
            "Eq. 51: the longitudinal wave's round trip needs δ > v_l t_c/2 = {} m (v_l = {} m/s by Eq. 52, t_c ≈ {} s); the plate is {} m: {}",
            readable(check.minimum_thickness_m),
            readable(check.longitudinal_speed_m_per_s),
            readable(contact_time),
            readable(wall.thickness),
            if check.thick_enough {
                "thick enough, reflections return after the contact"
            } else {
                "too thin, reflections return during the contact (not modelled)"
            }
        ),
    });
    if !check.thick_enough {
        warnings.push(thin_plate_warning(wall.thickness, check.minimum_thickness_m, None));
    }
}

/// The warning of a plate thinner than Eq. 51's minimum (code `plate_thickness`), with
/// the contact time it was checked against when it is the one that ran.
pub fn thin_plate_warning(thickness: Real, minimum: Real, contact_time: Option<Real>) -> Warning {
    let time = contact_time.map_or(String::new(), |t| format!(" ({} s)", readable(t)));
    Warning::new(
        "plate_thickness",
        format!(
            "the plate ({} m) is thinner than Eq. 51's {} m for this contact time{time}: reflected waves return during the contact (docs/PHYSICS.md §2.6)",
            readable(thickness),
            readable(minimum)
        ),
    )
}

/// Yield against the yield velocity (Eq. 63) of an impact at `speed`.
pub fn yield_effect(
    law_yields: Option<bool>,
    yield_velocity: Option<Real>,
    speed: Real,
    tolerance: Real,
    warnings: &mut Vec<Warning>,
) -> Effect {
    let (estimate, included, reason) = match (law_yields, yield_velocity) {
        (Some(true), vf) => (
            vf.map_or(0.0, |vf| 1.0 - thornton(speed, vf)),
            true,
            "the law yields (its plastic branch is the model)".to_string(),
        ),
        (Some(false), _) => (
            0.0,
            false,
            "the law has no yield: its dissipation is its own".to_string(),
        ),
        (None, Some(vf)) => {
            let est = 1.0 - thornton(speed, vf);
            if est > tolerance {
                warnings.push(Warning::new(
                    "yield_velocity",
                    format!(
                        "the impact at {} m/s exceeds the yield velocity {} m/s (Eq. 63): an elastic law misses about {} of e",
                        readable(speed),
                        readable(vf),
                        readable(est)
                    ),
                ));
            }
            (
                est,
                false,
                format!(
                    "not in an elastic law: v = {} m/s against v_F = {} m/s (Eq. 63), 1 − e by Thornton's model",
                    readable(speed),
                    readable(vf)
                ),
            )
        }
        (None, None) => (0.0, false, "an elastic law, no yield point known".to_string()),
    };
    Effect {
        effect: "yield",
        estimate,
        included,
        reason,
    }
}

/// Rotation: modelled for an oblique impact with friction (`sin_angle` of the incline
/// the estimate is read from, at least 1e-3).
pub fn rotation(oblique: bool, sin_angle: Real) -> Effect {
    Effect {
        effect: "rotation",
        estimate: if oblique { sin_angle.max(1e-3) } else { 0.0 },
        included: oblique,
        reason: if oblique {
            "an oblique impact with friction: the tangential spring, slip and spin are integrated".into()
        } else {
            "a normal impact without friction: no tangential force, no spin".into()
        },
    }
}
