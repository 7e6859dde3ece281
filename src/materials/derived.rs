//! Presets derived from a granule of the paper with a law fitted beyond the paper's laws
//! (`derived_from` in the data): the base granule's measured values, its own diameter and
//! the fitted law as the default of every rig.

use super::calibration::Calibration;
use super::material::Material;
use super::parameter::Parameter;
use crate::contact::AnyLaw;
use crate::contact::power_law_plastic::{PowerLawPlastic, PowerUnloading};
use crate::math::Real;
use serde_json::Value;

/// `{mean, std}` of `law.key` times `scale` (SI).
fn fitted(law: &Value, key: &str, scale: Real) -> Result<(Real, Option<Real>), String> {
    let mean = law[key]["mean"].as_f64().ok_or(format!("law.{key}"))? * scale;
    Ok((mean, law[key]["std"].as_f64().map(|s| s * scale)))
}

/// The preset `m` (a `derived_from` entry) built on `base`: the power-law plastic law with
/// Hertzian unloading of the entry's `law` at the entry's diameter, for the compression rig
/// and for impacts alike. The base's drop-rig calibration (Walton–Braun to Table 7's e_n)
/// and its Table 5/7 values are not carried over: they were measured on other granules
/// with other laws.
pub fn fitted_preset(base: &Material, m: &Value) -> Result<Material, String> {
    let law = &m["law"];
    if law["type"] != "power_law_plastic" || law["unloading"] != "hertzian" {
        return Err("derived presets carry a power_law_plastic law with hertzian unloading".into());
    }
    let d = m["diameter_d50_mm"].as_f64().ok_or("d50")? / 1e3;
    let source = m["source"].as_str().unwrap_or_default().to_string();
    let (p_f, p_std) = fitted(law, "flow_pressure_MPa", 1e6)?;
    let (n, n_std) = fitted(law, "flow_exponent", 1.0)?;
    let (e_star, e_std) = fitted(law, "effective_modulus_paper_GPa", 1e9)?;
    let (beta, b_std) = fitted(law, "modulus_exponent", 1.0)?;
    let unloading = PowerUnloading::Hertzian {
        e_star,
        modulus_exponent: beta,
    };
    let l = AnyLaw::PowerLawPlastic(PowerLawPlastic::new(0.5 * d, p_f, n, unloading).map_err(|e| e.to_string())?);
    let cal = |parameter, value, unit, std: Option<Real>| Calibration {
        parameter,
        value,
        unit,
        method: format!("{source} (± {:.3e} {unit})", std.unwrap_or(Real::NAN)),
    };
    let mut out = base.clone();
    out.id = m["id"].as_str().ok_or("id")?.to_string();
    out.name = m["name"].as_str().unwrap_or_default().to_string();
    out.behaviour = "power-law plastic (fitted to Table 6; not the paper's law)".into();
    out.diameter = Parameter::new(d, None, "m", "Table 6 (d = 1.62 mm, §4.4)");
    out.diameter_range_m = [d, d];
    out.yield_pressure = Parameter::new(p_f, p_std, "Pa", source.clone());
    out.restitution_normal = None;
    out.walton_braun_unloading_stiffness = None;
    out.equivalent_restitution = None;
    out.table5 = None;
    out.valid_drop_fraction = None;
    out.tangential_restitution_minimum_deg = None;
    out.drop_law = l;
    out.compression_law = l;
    out.calibrations = vec![
        cal("law.flow_pressure_pa", p_f, "Pa", p_std),
        cal("law.flow_exponent", n, "1", n_std),
        cal("law.effective_modulus_paper_pa", e_star, "Pa", e_std),
        cal("law.modulus_exponent", beta, "1", b_std),
    ];
    Ok(out)
}
