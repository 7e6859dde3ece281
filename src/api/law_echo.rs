//! The law of a response: the core law with the effective constants it was built with.

use crate::contact::elastic_perfectly_plastic::PlasticGeometry;
use crate::contact::power_law_plastic::PowerUnloading;
use crate::contact::unloading::Unloading;
use crate::contact::walton_braun::WaltonBraunUnloading;
use crate::contact::{AnyLaw, ContactEnd};
use serde_json::{Value, json};

/// A core law as API JSON (the effective constants it was built with).
pub fn law_json(law: &AnyLaw) -> Value {
    match law {
        AnyLaw::Hertz(h) => {
            json!({"type": "hertz", "effective_modulus_paper_pa": h.e_star, "effective_radius_m": h.radius})
        }
        AnyLaw::ElasticPlastic(l) => json!({
            "type": "elastic_plastic",
            "effective_modulus_paper_pa": l.yield_point.e_star,
            "effective_radius_m": l.yield_point.radius,
            "yield_pressure_pa": l.yield_point.yield_pressure,
            "yield_overlap_m": l.yield_overlap(),
            "yield_force_n": l.yield_point.yield_force(),
            "unloading": unloading_json(&l.unloading),
        }),
        AnyLaw::Plastic(p) => json!({
            "type": "plastic",
            "effective_radius_m": p.radius,
            "yield_pressure_pa": p.yield_pressure,
            "loading_stiffness_n_per_m": p.loading_stiffness(),
            "unloading": unloading_json(&p.unloading),
        }),
        AnyLaw::ElasticPerfectlyPlastic(l) => json!({
            "type": "elastic_perfectly_plastic",
            "effective_modulus_paper_pa": l.yield_point.e_star,
            "effective_radius_m": l.yield_point.radius,
            "yield_pressure_pa": l.yield_point.yield_pressure,
            "plastic_stiffness_n_per_m": l.plastic_stiffness(),
            "plastic_geometry": match l.geometry {
                PlasticGeometry::Truncation => "truncation",
                PlasticGeometry::Hertz => "hertz",
            },
            "max_force_closed_form": match l.geometry {
                PlasticGeometry::Truncation => "F_F √((12/5)(v/v_F)² − 7/5) (Eq. 64, truncation counterpart)",
                PlasticGeometry::Hertz => "F_F √((6/5)(v/v_F)² − 1/5) (Eq. 64)",
            },
            "unloading": unloading_json(&l.unloading),
        }),
        AnyLaw::WaltonBraun(w) => match w.unloading {
            WaltonBraunUnloading::Constant(k) => {
                json!({"type": "walton_braun", "loading_stiffness_n_per_m": w.loading_stiffness, "unloading_stiffness_n_per_m": k})
            }
            WaltonBraunUnloading::ForceDependent(s) => {
                json!({"type": "walton_braun", "loading_stiffness_n_per_m": w.loading_stiffness, "unloading_slope_per_m": s})
            }
        },
        AnyLaw::Thornton(t) => {
            json!({"type": "thornton", "effective_modulus_usual_pa": t.e_usual, "yield_pressure_pa": t.yield_pressure})
        }
        AnyLaw::KelvinVoigt(k) => {
            json!({"type": "kelvin_voigt", "stiffness_n_per_m": k.stiffness, "damping_n_s_per_m": k.damping, "contact_end": end_name(k.end)})
        }
        AnyLaw::Maxwell(m) => {
            json!({"type": "maxwell", "stiffness_n_per_m": m.stiffness, "damping_n_s_per_m": m.damping})
        }
        AnyLaw::PowerLawPlastic(l) => json!({
            "type": "power_law_plastic",
            "effective_radius_m": l.radius,
            "flow_pressure_pa": l.flow_pressure,
            "flow_exponent": l.exponent,
            "unloading": match l.unloading {
                PowerUnloading::Power { plasticity_ratio } => json!({"type": "power", "plasticity_ratio": plasticity_ratio}),
                PowerUnloading::Hertzian { e_star, modulus_exponent } => json!({"type": "hertzian", "effective_modulus_paper_pa": e_star, "modulus_exponent": modulus_exponent}),
            },
            "loading_coefficient_n_per_m_pow_n": l.loading_coefficient(),
            "beyond_the_paper": true,
        }),
        AnyLaw::HertzDamped(h) => {
            json!({"type": "hertz_damped", "effective_modulus_paper_pa": h.e_star, "effective_radius_m": h.radius, "dissipation_time_s": h.dissipation_time, "contact_end": end_name(h.end)})
        }
    }
}

fn end_name(e: ContactEnd) -> &'static str {
    match e {
        ContactEnd::ZeroOverlap => "zero_overlap",
        ContactEnd::ZeroForce => "zero_force",
    }
}

fn unloading_json(u: &Unloading) -> Value {
    match u {
        Unloading::Linear { stiffness } => json!({"type": "linear", "unloading_stiffness_n_per_m": stiffness}),
        other => json!({"type": other.name()}),
    }
}
