//! The granule of a request in the core's words — a preset or an explicit granule, its
//! law and its partner — and the one resolver every instrument uses: the preset looked
//! up, "is required without a material preset", the ranges, the partner checked, and the
//! contact assembled (R*, m*, E*, the law) by [`crate::contact::assembly`].

use super::{Material, library};
use crate::contact::AnyLaw;
use crate::contact::assembly::{Contact, Granule, ParameterProblem, Partner, PresetValues, assemble};
use crate::contact::field_problem::{FieldProblem, Problems};
use crate::contact::geometry::ElasticBody;
use crate::contact::law_table::LawParams;
use crate::math::Real;

/// Largest Young's modulus of an elastic partner, Pa.
pub const MAX_PARTNER_MODULUS_PA: Real = 1.0e13;
/// Densities a granule or partner may have, kg/m³.
pub const DENSITY_RANGE_KG_M3: (Real, Real) = (1.0, 30_000.0);
/// Smallest granule diameter, m.
pub const MIN_DIAMETER_M: Real = 1.0e-6;

/// The law of a granule.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum LawSpec {
    /// The preset's law for this instrument (required: a preset).
    #[default]
    PresetDefault,
    /// A law read against the law table.
    Given(LawParams),
    /// A law that was given but could not be read (its reader reported why).
    Unreadable,
}

/// The partner of the granule, as asked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum PartnerSpec {
    /// The rig's steel plate; `defaulted` when the request named none.
    Steel {
        /// Whether it was chosen by default.
        defaulted: bool,
    },
    /// A rigid wall.
    #[default]
    Rigid,
    /// An elastic body: a wall, or a second granule with diameter and density.
    Elastic {
        /// E2, Pa (required).
        youngs_modulus: Option<Real>,
        /// ν2 (required).
        poisson_ratio: Option<Real>,
        /// d2, m (a granule partner).
        diameter: Option<Real>,
        /// ρ2, kg/m³ (a granule partner).
        density: Option<Real>,
    },
}

/// Which of the preset's laws is its default, and the instrument's bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GranuleRules {
    /// Largest diameter, m.
    pub max_diameter: Real,
    /// The density when neither the request nor a preset gives one (`None`: required).
    pub density_default: Option<Real>,
    /// The preset's compression law (rebuilt at the diameter) instead of its drop-rig law.
    pub compression_law: bool,
}

/// The granule preamble of a request.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GranuleSpec {
    /// Preset id.
    pub material: Option<String>,
    /// d1, m (default: the preset's d50).
    pub diameter: Option<Real>,
    /// ρ1, kg/m³ (default: the preset's).
    pub density: Option<Real>,
    /// The law.
    pub law: LawSpec,
    /// The partner.
    pub partner: PartnerSpec,
}

/// A granule whose every field is checked.
#[derive(Clone, Debug)]
pub struct ResolvedGranule {
    /// The preset, if any.
    pub preset: Option<&'static Material>,
    /// Diameter and density.
    pub granule: Granule,
    /// The partner.
    pub partner: Partner,
    /// The partner in words.
    pub partner_name: String,
    /// The law asked for (`None`: the preset's).
    pub law: Option<LawParams>,
    /// What the preset supplies, at this diameter.
    pub preset_values: PresetValues,
}

/// The preset of this id, or a problem at `material` listing the known ones.
pub fn preset(id: &str) -> Result<&'static Material, FieldProblem> {
    library().get(id).ok_or_else(|| {
        let known: Vec<_> = library().materials.iter().map(|m| m.id.as_str()).collect();
        FieldProblem::at(
            "material",
            crate::spelling::respelled(id, known.iter().copied())
                .unwrap_or_else(|| format!("unknown preset {id:?}; known: {}", known.join(", "))),
        )
    })
}

/// The field path of a law parameter of the core (`radius_m` is the granule's size).
pub fn law_path(parameter: &str) -> String {
    match parameter {
        "radius_m" => "diameter_m".to_string(),
        "type" => "law".to_string(),
        p => format!("law/{p}"),
    }
}

/// The problems of an assembly, each at its field.
pub fn law_problems(ps: Vec<ParameterProblem>) -> Vec<FieldProblem> {
    ps.into_iter()
        .map(|p| FieldProblem::at(&law_path(p.parameter), p.message))
        .collect()
}

impl PartnerSpec {
    /// The partner and its name; problems under `target/…`.
    pub fn resolve(&self, max_diameter: Real, p: &mut Problems) -> (Partner, String) {
        let steel = library().target.elastic_body();
        let steel_name = "steel plate (E = 210 GPa, ν = 0.25), the rig's plate";
        let (youngs_modulus, poisson_ratio, diameter, density) = match *self {
            PartnerSpec::Steel { defaulted: true } => return (Partner::Wall(steel), format!("{steel_name} (default)")),
            PartnerSpec::Steel { defaulted: false } => return (Partner::Wall(steel), steel_name.into()),
            PartnerSpec::Rigid => return (Partner::Rigid, "rigid wall".into()),
            PartnerSpec::Elastic {
                youngs_modulus,
                poisson_ratio,
                diameter,
                density,
            } => (youngs_modulus, poisson_ratio, diameter, density),
        };
        let mut required = |field: &str, x: Option<Real>, lo: Real, hi: Real, open: bool| match x {
            Some(x) => Some(p.range(&format!("target/{field}"), x, lo, hi, open)),
            None => {
                p.push(&format!("target/{field}"), "is required for an elastic target");
                None
            }
        };
        let e = required("youngs_modulus_pa", youngs_modulus, 0.0, MAX_PARTNER_MODULUS_PA, true);
        let nu = required("poisson_ratio", poisson_ratio, 0.0, 0.4999, false);
        let d = diameter.map(|d| p.range("target/diameter_m", d, MIN_DIAMETER_M, max_diameter, true));
        let (lo, hi) = DENSITY_RANGE_KG_M3;
        let rho = density.map(|r| p.range("target/density_kg_m3", r, lo, hi, true));
        let body = ElasticBody {
            youngs_modulus: e.unwrap_or(1.0),
            poisson_ratio: nu.unwrap_or(0.0),
        };
        match (d, rho) {
            (Some(diameter), Some(density)) => (
                Partner::Granule {
                    body,
                    diameter,
                    density,
                },
                "granule".into(),
            ),
            (Some(_), None) => {
                p.push(
                    "target/density_kg_m3",
                    "is required for a granule partner (with diameter_m)",
                );
                (Partner::Wall(body), String::new())
            }
            (None, Some(_)) => {
                p.push(
                    "target/diameter_m",
                    "is required with density_kg_m3: a wall has no density that enters an impact; give diameter_m for a granule partner, or leave density_kg_m3 out",
                );
                (Partner::Wall(body), String::new())
            }
            (None, None) => (Partner::Wall(body), "elastic wall".into()),
        }
    }
}

impl GranuleSpec {
    /// Check every field (problems into `p`); `Err` only for an unknown preset, which
    /// is answered alone.
    pub fn resolve(&self, rules: &GranuleRules, p: &mut Problems) -> Result<ResolvedGranule, FieldProblem> {
        let preset = self.material.as_deref().map(preset).transpose()?;
        let d = self.diameter.or(preset.map(|m| m.diameter.value));
        let rho = self.density.or(preset.map(|m| m.density.value));
        let d = match d {
            Some(d) => p.range("diameter_m", d, MIN_DIAMETER_M, rules.max_diameter, true),
            None => {
                p.push("diameter_m", "is required without a material preset");
                1e-3
            }
        };
        let (lo, hi) = DENSITY_RANGE_KG_M3;
        let rho = match rho.or(rules.density_default) {
            Some(r) => p.range("density_kg_m3", r, lo, hi, true),
            None => {
                p.push("density_kg_m3", "is required without a material preset");
                1000.0
            }
        };
        let (partner, partner_name) = self.partner.resolve(rules.max_diameter, p);
        let law = match &self.law {
            LawSpec::Given(l) => Some(l.clone()),
            LawSpec::PresetDefault if preset.is_none() => {
                p.push("law", "is required without a material preset");
                None
            }
            _ => None,
        };
        let plate = library().target.elastic_body();
        let mut preset_values = preset.map(|m| m.preset_values(plate, d)).unwrap_or_default();
        if let Some(m) = preset.filter(|_| rules.compression_law) {
            // the preset's compression law rebuilt at this diameter (route B)
            preset_values.default_law = Some(m.compression_law_at_mean(d));
        }
        Ok(ResolvedGranule {
            preset,
            granule: Granule {
                diameter: d,
                density: rho,
            },
            partner,
            partner_name,
            law,
            preset_values,
        })
    }
}

impl ResolvedGranule {
    /// The contact with its partner (Eqs. 4, 5, 14), problems at the law's fields.
    pub fn assemble(&self) -> Result<Contact, Vec<FieldProblem>> {
        self.assemble_with(self.partner)
    }

    /// The contact with another partner (the same law and preset values).
    pub fn assemble_with(&self, partner: Partner) -> Result<Contact, Vec<FieldProblem>> {
        let plate = library().target.elastic_body();
        assemble(self.granule, partner, self.law.as_ref(), &self.preset_values, plate).map_err(law_problems)
    }

    /// The same law against a rigid wall, where the partner is a wall (for the estimate
    /// of the wall's compliance).
    pub fn rigid_law(&self) -> Option<AnyLaw> {
        match self.partner {
            Partner::Wall(_) => self.assemble_with(Partner::Rigid).ok().map(|c| c.law),
            _ => None,
        }
    }

    /// Whether the partner is the rig's steel plate.
    pub fn on_rig_plate(&self) -> bool {
        matches!(self.partner, Partner::Wall(b) if b == library().target.elastic_body())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const IMPACT: GranuleRules = GranuleRules {
        max_diameter: 10.0,
        density_default: None,
        compression_law: false,
    };

    fn paths(p: &Problems) -> Vec<String> {
        p.0.iter().map(|x| x.path.join("/")).collect()
    }

    #[test]
    fn without_a_preset_each_missing_field_is_named_once() {
        let mut p = Problems::default();
        GranuleSpec::default().resolve(&IMPACT, &mut p).unwrap();
        assert_eq!(paths(&p), ["diameter_m", "density_kg_m3", "law"]);
        assert!(p.0.iter().all(|x| x.message == "is required without a material preset"));
        // the compression rig assumes a density (it enters only the inertia estimate)
        let rules = GranuleRules {
            density_default: Some(1000.0),
            ..IMPACT
        };
        let mut p = Problems::default();
        let g = GranuleSpec::default().resolve(&rules, &mut p).unwrap();
        assert_eq!(
            (paths(&p), g.granule.density),
            (vec!["diameter_m".into(), "law".into()], 1000.0)
        );
    }

    #[test]
    fn a_preset_fills_the_granule_and_an_unknown_one_is_refused_alone() {
        let spec = GranuleSpec {
            material: Some("gamma_alumina".into()),
            ..Default::default()
        };
        let mut p = Problems::default();
        let g = spec.resolve(&IMPACT, &mut p).unwrap();
        assert!(p.0.is_empty(), "{p:?}");
        let m = library().get("gamma_alumina").unwrap();
        assert_eq!(g.granule.diameter, m.diameter.value);
        assert!(g.assemble().is_ok());
        let unknown = GranuleSpec {
            material: Some("basalt".into()),
            ..Default::default()
        };
        let e = unknown.resolve(&IMPACT, &mut Problems::default()).unwrap_err();
        assert_eq!(e.path, ["material"]);
        assert!(
            e.message.starts_with("unknown preset \"basalt\"; known: gamma_alumina"),
            "{}",
            e.message
        );
    }

    #[test]
    fn an_elastic_partner_needs_its_modulus_and_a_diameter_with_its_density() {
        let partner = PartnerSpec::Elastic {
            youngs_modulus: None,
            poisson_ratio: Some(0.3),
            diameter: None,
            density: Some(2500.0),
        };
        let mut p = Problems::default();
        let (_, name) = partner.resolve(10.0, &mut p);
        assert_eq!(paths(&p), ["target/youngs_modulus_pa", "target/diameter_m"]);
        assert_eq!(name, "");
        let granule = PartnerSpec::Elastic {
            youngs_modulus: Some(1e9),
            poisson_ratio: Some(0.3),
            diameter: Some(2e-3),
            density: Some(2500.0),
        };
        let mut p = Problems::default();
        let (partner, name) = granule.resolve(10.0, &mut p);
        assert!(p.0.is_empty() && name == "granule" && matches!(partner, Partner::Granule { .. }));
    }
}
