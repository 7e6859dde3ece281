//! The cyclic hardening of a compression request: α and s_pl,1 from the request or the
//! preset, each with where it came from.

use super::error::ApiError;
use crate::contact::AnyLaw;
use crate::materials::Material;
use crate::math::readable;
use crate::rigs::compression::hardening::Hardening;
use serde::Deserialize;
use serde_json::{Value, json};

/// Cyclic hardening of a request.
#[derive(Clone, Copy, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HardeningSpec {
    /// Whether the granule hardens (default: when the preset gives α).
    pub enabled: Option<bool>,
    /// Saturation exponent α of Eq. 57 (default: the preset's).
    pub alpha: Option<f64>,
    /// Plastic displacement of the first cycle s_pl,1 (both contacts), m (default: the
    /// preset's where the test matches the paper's, else the law's own first cycle).
    pub first_cycle_plastic_displacement_m: Option<f64>,
}

/// The preset's s_pl,1 where the test is the paper's: diameter and first force criterion
/// within 5 % of those of the measured cyclic test; else why not.
fn preset_first(m: &Material, d: f64, first_force: Option<f64>) -> Result<(f64, String), String> {
    let p = m
        .cyclic_first_plastic_displacement
        .as_ref()
        .ok_or_else(|| format!("the law's first cycle: the preset {} gives no s_pl,1", m.id))?;
    let (d_paper, f_paper) = m.cyclic_test.unwrap_or((d, first_force.unwrap_or(0.0)));
    let near = |a: f64, b: f64| (a / b - 1.0).abs() <= 0.05;
    match first_force {
        Some(f) if near(d, d_paper) && near(f, f_paper) => Ok((p.value, format!("preset {}: {}", m.id, p.source))),
        _ => Err(format!(
            "the law's first cycle: the preset's s_pl,1 = {} m ({}) holds only for a granule of d = {} mm loaded first to {} N (±5 %)",
            readable(p.value),
            p.source,
            readable(d_paper * 1e3),
            readable(f_paper)
        )),
    }
}

/// The hardening of a request, and the report of its parameters and their sources.
pub fn resolve(
    spec: Option<HardeningSpec>,
    preset: Option<&Material>,
    law: &AnyLaw,
    d: f64,
    first_force: Option<f64>,
) -> Result<(Option<Hardening>, Value), ApiError> {
    let hspec = spec.unwrap_or_default();
    let preset_alpha = preset.and_then(|m| {
        m.cyclic_alpha
            .as_ref()
            .map(|a| (a.value, format!("preset {}: {}", m.id, a.source)))
    });
    let alpha = match hspec.alpha {
        Some(a) => Some((a, "request".to_string())),
        None => preset_alpha,
    };
    let enabled = hspec.enabled.unwrap_or(alpha.is_some());
    // what the user sent is checked even when hardening is off
    if let Some(a) = hspec.alpha
        && !(0.1..=10.0).contains(&a)
    {
        return Err(ApiError::field(
            "/cyclic_hardening/alpha",
            format!("{} is out of range: allowed [0.1, 10]", readable(a)),
        ));
    }
    if let Some(s) = hspec.first_cycle_plastic_displacement_m
        && !(s > 0.0 && s < 0.5 * d)
    {
        return Err(ApiError::field(
            "/cyclic_hardening/first_cycle_plastic_displacement_m",
            format!(
                "{} m is out of range: allowed (0, {}) m, below half the granule diameter",
                readable(s),
                readable(0.5 * d)
            ),
        ));
    }
    if !enabled {
        let mut off = json!({"enabled": false});
        if hspec.alpha.is_some() || hspec.first_cycle_plastic_displacement_m.is_some() {
            off["warning"] = json!(
                "alpha and first_cycle_plastic_displacement_m apply only with hardening enabled; this test ran without it"
            );
        }
        return Ok((None, off));
    }
    let Some((a, alpha_source)) = alpha else {
        return Err(ApiError::field(
            "/cyclic_hardening/alpha",
            "is required: this material has no saturation exponent α (Eq. 57, Fig. 26)",
        ));
    };
    if !(0.1..=10.0).contains(&a) {
        return Err(ApiError::field(
            "/cyclic_hardening/alpha",
            format!("{} is out of range: allowed [0.1, 10]", readable(a)),
        ));
    }
    let first = match (hspec.first_cycle_plastic_displacement_m, preset) {
        (Some(s), _) if s > 0.0 && s < 0.5 * d => (Some(s), "request".to_string()),
        (Some(s), _) => {
            return Err(ApiError::field(
                "/cyclic_hardening/first_cycle_plastic_displacement_m",
                format!(
                    "{} m is out of range: allowed (0, {}) m, below half the granule diameter",
                    readable(s),
                    readable(0.5 * d)
                ),
            ));
        }
        (None, Some(m)) => match preset_first(m, d, first_force) {
            Ok((v, source)) => (Some(v), source),
            Err(why) => (None, why),
        },
        (None, None) => (None, "the law's first cycle (not given)".to_string()),
    };
    let Some(h) = Hardening::of(law, d, a, first.0) else {
        if hspec.enabled.is_none() {
            return Ok((
                None,
                json!({"enabled": false, "reason": format!("the {} law has no elastic reload to harden (Eq. 54)", law.name())}),
            ));
        }
        return Err(ApiError::field(
            "/cyclic_hardening/enabled",
            "Eq. 54 needs a law with an elastic modulus E* (elastic_plastic, elastic_perfectly_plastic, thornton, hertz) the plastic law with a linear unloading, or power_law_plastic",
        ));
    };
    let report = json!({
        "enabled": true,
        "alpha": {"value": a, "source": alpha_source},
        "first_cycle_plastic_displacement_m": {"value": first.0, "source": first.1},
        "yield_force_n": h.yield_force.is_finite().then_some(h.yield_force),
    });
    Ok((Some(h), report))
}
