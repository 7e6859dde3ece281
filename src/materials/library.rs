//! Parsing of the built-in data and the presets' default laws.

use super::calibration::{Calibration, compression_unloading_for_restitution};
use super::material::{Material, Table5};
use super::parameter::Parameter;
use crate::contact::AnyLaw;
use crate::contact::elastic_plastic::ElasticPlastic;
use crate::contact::geometry::ElasticBody;
use crate::contact::plastic::Plastic;
use crate::contact::unloading::Unloading;
use crate::contact::walton_braun::WaltonBraun;
use crate::contact::yield_point::YieldPoint;
use crate::math::{PI, Real};
use serde::Serialize;
use serde_json::Value;
use std::sync::OnceLock;

const DATA: &str = include_str!("../../data/materials.json");

/// The steel target.
#[derive(Clone, Debug, Serialize)]
pub struct Target {
    /// Young's modulus E2, Pa.
    pub youngs_modulus: Parameter,
    /// Poisson ratio ν2.
    pub poisson_ratio: Parameter,
    /// Density ρ2, kg/m³.
    pub density: Parameter,
    /// Plate thickness, m.
    pub thickness: Parameter,
    /// Plate width and length, m.
    pub width: Parameter,
}

impl Target {
    /// The elastic body of the plate.
    pub fn elastic_body(&self) -> ElasticBody {
        ElasticBody {
            youngs_modulus: self.youngs_modulus.value,
            poisson_ratio: self.poisson_ratio.value,
        }
    }
}

/// Ambient air.
#[derive(Clone, Debug, Serialize)]
pub struct Air {
    /// Dynamic viscosity η_f, Pa·s.
    pub viscosity: Parameter,
    /// Density ρ_f, kg/m³.
    pub density: Parameter,
}

/// The whole library.
#[derive(Clone, Debug, Serialize)]
pub struct Library {
    /// The granules.
    pub materials: Vec<Material>,
    /// The steel target of the drop rig.
    pub target: Target,
    /// Air of the drop rig.
    pub air: Air,
}

impl Library {
    /// The preset with this id.
    pub fn get(&self, id: &str) -> Option<&Material> {
        self.materials.iter().find(|m| m.id == id)
    }
}

/// The built-in library (parsed once).
pub fn library() -> &'static Library {
    static LIB: OnceLock<Library> = OnceLock::new();
    LIB.get_or_init(|| parse(DATA).expect("built-in materials.json is valid"))
}

fn num(v: &Value, path: &[&str]) -> Option<Real> {
    let mut x = v;
    for p in path {
        x = x.get(p)?;
    }
    x.as_f64()
}

fn text(v: &Value, key: &str) -> String {
    v.get(key).and_then(Value::as_str).unwrap_or_default().to_string()
}

/// A `{mean, std, source}` object converted to SI: a positive `scale` multiplies
/// (GPa → Pa: 1e9), a negative one divides by its magnitude (µm → m: −1e6), so that
/// decimal table values stay exact where they can.
fn stat(v: &Value, path: &[&str], scale: Real, unit: &'static str) -> Option<Parameter> {
    let mut x = v;
    for p in path {
        x = x.get(p)?;
    }
    let si = |a: Real| if scale < 0.0 { a / -scale } else { a * scale };
    let mean = si(x.get("mean")?.as_f64()?);
    let std = x.get("std").and_then(Value::as_f64).map(si);
    let source = x.get("source").and_then(Value::as_str).unwrap_or("Table 3").to_string();
    Some(Parameter::new(mean, std, unit, source))
}

fn parse(data: &str) -> Result<Library, String> {
    let root: Value = serde_json::from_str(data).map_err(|e| e.to_string())?;
    let t = &root["target"];
    let target = Target {
        youngs_modulus: Parameter::new(
            num(t, &["youngs_modulus_GPa"]).ok_or("target E")? * 1e9,
            None,
            "Pa",
            "§3.2 (steel plate)",
        ),
        poisson_ratio: Parameter::new(
            num(t, &["poisson_ratio"]).ok_or("target nu")?,
            None,
            "1",
            "§3.2 (steel plate)",
        ),
        density: Parameter::new(
            num(t, &["density_kg_m3"]).ok_or("target rho")?,
            None,
            "kg/m^3",
            "§3.2 (steel plate)",
        ),
        thickness: Parameter::new(num(t, &["thickness_mm"]).ok_or("thickness")? / 1e3, None, "m", "§3.2"),
        width: Parameter::new(num(t, &["width_mm"]).ok_or("width")? / 1e3, None, "m", "§3.2"),
    };
    let a = &root["air"];
    let air = Air {
        viscosity: Parameter::new(
            num(a, &["dynamic_viscosity_Pa_s"]).ok_or("air eta")?,
            None,
            "Pa s",
            "§3.2, air at 25 °C",
        ),
        density: Parameter::new(
            num(a, &["density_kg_m3"]).ok_or("air rho")?,
            None,
            "kg/m^3",
            "§3.2, air at 25 °C",
        ),
    };
    let list = root["materials"].as_array().ok_or("materials")?;
    // The fine sodium benzoate fraction has no drop data: it borrows the coarse
    // fraction's measured e_n (stated in its calibration note).
    let borrowed_e = list
        .iter()
        .find(|m| m["id"] == "sodium_benzoate_coarse")
        .and_then(|m| stat(&m["impact"], &["restitution_normal"], 1.0, "1"));
    let mut materials = list
        .iter()
        .filter(|m| m.get("derived_from").is_none())
        .map(|m| material(m, borrowed_e.as_ref()))
        .collect::<Result<Vec<_>, _>>()?;
    for m in list.iter().filter(|m| m.get("derived_from").is_some()) {
        let base = materials
            .iter()
            .find(|b| m["derived_from"] == b.id.as_str())
            .ok_or("derived_from names no preset")?;
        let derived = super::derived::fitted_preset(base, m)?;
        materials.push(derived);
    }
    Ok(Library { materials, target, air })
}

fn material(m: &Value, borrowed_restitution: Option<&Parameter>) -> Result<Material, String> {
    let id = text(m, "id");
    let c = &m["compression"];
    let imp = &m["impact"];
    let d50 = num(m, &["diameter_d50_mm"]).ok_or("d50")? / 1e3;
    let range = m["diameter_range_mm"].as_array().ok_or("range")?;
    let diameter_range_m = [
        range[0].as_f64().ok_or("range")? / 1e3,
        range[1].as_f64().ok_or("range")? / 1e3,
    ];
    let d50_std = num(c, &["table4", "d50_um", "std"]).map(|s| s / 1e6);
    let diameter = Parameter::new(d50, d50_std, "m", "Table 2 (d50)");
    let density = Parameter::new(
        num(m, &["granule_density_kg_m3"]).ok_or("rho")?,
        None,
        "kg/m^3",
        "Table 2",
    );
    let nu = Parameter::new(
        num(m, &["poisson_ratio", "value"]).ok_or("nu")?,
        None,
        "1",
        text(&m["poisson_ratio"], "source"),
    );
    let youngs_modulus = stat(c, &["youngs_modulus_GPa"], 1e9, "Pa");
    let breakage_force = stat(c, &["breakage_force_N"], 1.0, "N").ok_or("F_B")?;
    let yield_force = stat(c, &["yield_force_N"], 1.0, "N");
    let yield_displacement = stat(c, &["yield_displacement_um"], -1e6, "m");
    let k_el = stat(c, &["stiffness_el_granule_N_mm_at_FF"], 1e3, "N/m");
    let k_elpl = stat(c, &["stiffness_elpl_granule_N_mm_at_0.98FB"], 1e3, "N/m");
    let k_pl = stat(c, &["stiffness_pl_granule_N_mm"], 1e3, "N/m");
    let e_n = stat(imp, &["restitution_normal"], 1.0, "1");
    let e_eq = stat(c, &["equivalent_restitution"], 1.0, "1");
    let k_u_paper =
        num(imp, &["walton_braun_kU_N_mm"]).map(|k| Parameter::new(k * 1e3, None, "N/m", "§4.5.1 (Walton–Braun fit)"));
    let table5 = c.get("table5_FU_N").and_then(Value::as_f64).map(|f| {
        let mut energies = Vec::new();
        for key in ["W_el_el", "W_el_pl", "W_pl", "W_L"] {
            if let (Some(e), Some(t)) = (
                num(c, &["table5_energy_uJ", key, "exp"]),
                num(c, &["table5_energy_uJ", key, "theor"]),
            ) {
                energies.push((key, e / 1e6, t / 1e6));
            }
        }
        Table5 {
            force_n: f,
            energies_j: energies,
        }
    });
    let cyclic_alpha = num(c, &["cyclic", "saturation_alpha"]).map(|a| {
        let at = match (
            num(c, &["cyclic", "diameter_mm"]),
            num(c, &["cyclic", "load_amplitude_N"]),
        ) {
            (Some(d), Some(f)) => format!(" (measured at d = {d} mm, {f} N)"),
            _ => String::new(),
        };
        Parameter::new(a, None, "1", format!("Eq. 57, Fig. 26{at}"))
    });
    let cyclic_spl = num(c, &["cyclic", "first_cycle_plastic_displacement_um"])
        .map(|s| Parameter::new(s / 1e6, None, "m", "Fig. 27 (d = 1.68 mm, F_cyc = 7 N)"));
    let mut calibrations = Vec::new();

    // Compression preset.
    let plastic = text(c, "behaviour").starts_with("perfectly plastic");
    let (compression_law, yield_pressure) = if plastic {
        let k = k_pl.as_ref().ok_or("k_pl")?.value;
        let p_f = k / (2.0 * PI * 0.5 * d50);
        let e = e_eq.as_ref().map(|e| e.value).unwrap_or(0.11);
        let k_u = k / (e * e);
        let law = Plastic::new(0.5 * d50, p_f, Unloading::Linear { stiffness: k_u }).map_err(|e| e.to_string())?;
        calibrations.push(Calibration {
            parameter: "compression_law.yield_pressure_pa",
            value: p_f,
            unit: "Pa",
            method: format!(
                "p_F = k_n,pl,g/(2πR1) from Table 3 at d50, so that the law reproduces the measured stiffness (Table 4 quotes {} MPa)",
                num(c, &["table4", "yield_pressure_MPa", "mean"]).unwrap_or(Real::NAN)
            ),
        });
        calibrations.push(Calibration {
            parameter: "compression_law.unloading_stiffness_n_per_m",
            value: k_u,
            unit: "N/m",
            method: if e_eq.is_some() {
                format!("linear unloading k_U = k_L/e_eq² with e_eq = {e} (Table 7): e_eq is then independent of the load")
            } else {
                format!("linear unloading k_U = k_L/e_eq² with e_eq = {e} of the coarse fraction (Table 7), assumed for this fraction")
            },
        });
        (
            AnyLaw::Plastic(law),
            Parameter::new(p_f, None, "Pa", "k_n,pl,g/(2πR1), Table 3"),
        )
    } else {
        let ff = yield_force.as_ref().ok_or("F_F")?.value;
        let sf = yield_displacement.as_ref().ok_or("s_F")?.value;
        let y = YieldPoint::from_compression_yield(ff, sf, d50).map_err(|e| e.to_string())?;
        let hertzian = ElasticPlastic::new(y, Unloading::Hertzian).map_err(|e| e.to_string())?;
        let t5 = table5.as_ref().ok_or("table5")?;
        let e = e_eq.as_ref().ok_or("e_eq")?.value;
        let k_u = compression_unloading_for_restitution(&hertzian, t5.force_n, e).ok_or("calibration")?;
        let law = ElasticPlastic::new(y, Unloading::Linear { stiffness: k_u }).map_err(|e| e.to_string())?;
        calibrations.push(Calibration {
            parameter: "compression_law.yield_pressure_pa",
            value: y.yield_pressure,
            unit: "Pa",
            method: "route B (docs/PHYSICS.md §2.1): p_F = 6F_F/(π d50 s_F) from Table 3, continuous with the measured yield point".into(),
        });
        calibrations.push(Calibration {
            parameter: "compression_law.effective_modulus_paper_pa",
            value: y.e_star,
            unit: "Pa",
            method: format!(
                "paper E* = π p_F √(d50/s_F) implied by the measured yield point (Eq. 26); E1/(1−ν1²) = {:.4e} Pa against Table 3's E1 = {:.4e} Pa",
                y.e_star / 2.0,
                youngs_modulus.as_ref().map_or(Real::NAN, |p| p.value)
            ),
        });
        calibrations.push(Calibration {
            parameter: "compression_law.unloading_stiffness_n_per_m",
            value: k_u,
            unit: "N/m",
            method: format!(
                "linear unloading of each contact, k_U = F_U²/(e_eq² W_L) so that e_eq = {e} (Table 7) at F_U = {} N (Table 5)",
                t5.force_n
            ),
        });
        (
            AnyLaw::ElasticPlastic(law),
            Parameter::new(y.yield_pressure, None, "Pa", "route B, 6F_F/(π d50 s_F)"),
        )
    };

    // Drop-rig preset: Walton–Braun with k_L = k_n,el-pl,g (docs/PHYSICS.md §2.7).
    let k_l = if plastic { k_pl.as_ref() } else { k_elpl.as_ref() };
    let k_l = k_l.ok_or("drop-rig loading stiffness")?.value;
    let k_u = match (k_u_paper.as_ref(), e_n.as_ref()) {
        (Some(ku), Some(en)) => {
            let paper_e = (k_l / ku.value).sqrt();
            if (paper_e - en.value).abs() > 0.002 {
                let k = k_l / (en.value * en.value);
                calibrations.push(Calibration {
                    parameter: "drop_law.unloading_stiffness_n_per_m",
                    value: k,
                    unit: "N/m",
                    method: format!(
                        "the paper's k_U = {:.0} N/mm gives e = {paper_e:.4} with k_L = {:.0} N/mm, not the measured e_n = {} (docs/PHYSICS.md §2.7): k_U = k_L/e_n²",
                        ku.value / 1e3,
                        k_l / 1e3,
                        en.value
                    ),
                });
                k
            } else {
                ku.value
            }
        }
        _ => {
            let en = borrowed_restitution.ok_or("no restitution for the drop preset")?;
            let k = k_l / (en.value * en.value);
            calibrations.push(Calibration {
                parameter: "drop_law.unloading_stiffness_n_per_m",
                value: k,
                unit: "N/m",
                method: format!(
                    "no drop tests of this fraction in the paper: k_U = k_L/e_n² with k_L = k_n,pl,g of this fraction and e_n = {} of the coarse fraction (Table 7), assumed",
                    en.value
                ),
            });
            k
        }
    };
    let drop_law = AnyLaw::WaltonBraun(WaltonBraun::new(k_l, k_u).map_err(|e| e.to_string())?);
    Ok(Material {
        id,
        name: text(m, "name"),
        composition: text(m, "composition"),
        behaviour: text(c, "behaviour"),
        diameter,
        diameter_range_m,
        density,
        poisson_ratio: nu,
        youngs_modulus,
        breakage_force,
        yield_force,
        yield_displacement,
        stiffness_elastic: k_el,
        stiffness_elastic_plastic: k_elpl,
        stiffness_plastic: k_pl,
        area_coefficient_at_breakage: num(c, &["kappa_A_at_0.98sB"]),
        yield_pressure,
        restitution_normal: e_n,
        walton_braun_unloading_stiffness: k_u_paper,
        equivalent_restitution: e_eq,
        table5,
        cyclic_alpha,
        cyclic_first_plastic_displacement: cyclic_spl,
        cyclic_test: num(c, &["cyclic", "diameter_mm"])
            .zip(num(c, &["cyclic", "load_amplitude_N"]))
            .map(|(d, f)| (d / 1e3, f)),
        valid_drop_fraction: num(imp, &["valid_drop_fraction"]),
        tangential_restitution_minimum_deg: num(imp, &["tangential_restitution_minimum_deg"]),
        drop_law,
        compression_law,
        calibrations,
    })
}
