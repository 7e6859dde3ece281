//! One granule preset of the library: its measured values (each with its spread and
//! source), its laws for each instrument and what follows from them.

use super::calibration::Calibration;
use super::parameter::Parameter;
use crate::contact::assembly::PresetValues;
use crate::contact::elastic_plastic::ElasticPlastic;
use crate::contact::geometry::ElasticBody;
use crate::contact::plastic::Plastic;
use crate::contact::power_law_plastic::PowerLawPlastic;
use crate::contact::yield_point::YieldPoint;
use crate::contact::{AnyLaw, Compressed};
use crate::math::{PI, Real};
use serde::Serialize;

/// Table 5's energies at the load F_U, J (experimental and theoretical).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table5 {
    /// Maximum load F_U, N.
    pub force_n: Real,
    /// (experimental, theoretical) pairs, J, keyed by the paper's names.
    pub energies_j: Vec<(&'static str, Real, Real)>,
}

/// One granule preset.
#[derive(Clone, Debug, Serialize)]
pub struct Material {
    /// API id, e.g. `gamma_alumina`.
    pub id: String,
    /// Display name.
    pub name: String,
    /// Composition (Table 2).
    pub composition: String,
    /// Mechanical behaviour in compression, in the paper's words.
    pub behaviour: String,
    /// d50, m (with the stated range in `diameter_range_m`).
    pub diameter: Parameter,
    /// Smallest and largest diameter of the fraction, m.
    pub diameter_range_m: [Real; 2],
    /// Granule density ρ1, kg/m³.
    pub density: Parameter,
    /// Poisson ratio ν1 (assumed: the paper gives none).
    pub poisson_ratio: Parameter,
    /// Young's modulus E1, Pa (Table 3), if measured.
    pub youngs_modulus: Option<Parameter>,
    /// Breakage force F_B, N.
    pub breakage_force: Parameter,
    /// Yield force F_F, N.
    pub yield_force: Option<Parameter>,
    /// Yield displacement s_F, total of both contacts, m.
    pub yield_displacement: Option<Parameter>,
    /// k_n,el,g at F_F, N/m (granule stiffness = point-contact stiffness).
    pub stiffness_elastic: Option<Parameter>,
    /// k_n,el-pl,g at 0.98 F_B, N/m.
    pub stiffness_elastic_plastic: Option<Parameter>,
    /// k_n,pl,g, N/m.
    pub stiffness_plastic: Option<Parameter>,
    /// κ_A at 0.98 F_B (Table 3).
    pub area_coefficient_at_breakage: Option<Real>,
    /// Micro-yield pressure p_F used by the compression preset, Pa.
    pub yield_pressure: Parameter,
    /// Measured normal restitution of the drop tests, e_n (Table 7).
    pub restitution_normal: Option<Parameter>,
    /// Walton–Braun unloading stiffness quoted by the paper, N/m.
    pub walton_braun_unloading_stiffness: Option<Parameter>,
    /// Equivalent restitution of compression e_n,eq (Table 7).
    pub equivalent_restitution: Option<Parameter>,
    /// Table 5 energies.
    pub table5: Option<Table5>,
    /// Cyclic hardening: saturation exponent α.
    pub cyclic_alpha: Option<Parameter>,
    /// Cyclic hardening: first-cycle plastic displacement s_pl,1, m.
    pub cyclic_first_plastic_displacement: Option<Parameter>,
    /// The cyclic test α and s_pl,1 were measured in: (diameter m, load amplitude N).
    #[serde(skip)]
    pub cyclic_test: Option<(Real, Real)>,
    /// Fraction of the drops whose rebound was valid (§3.2: 80 / 30 / 30 / 20 %).
    pub valid_drop_fraction: Option<Real>,
    /// Impact angle of the minimum of e_t in Fig. 36, degrees.
    pub tangential_restitution_minimum_deg: Option<Real>,
    /// Default law of the drop rig (point contact on the target).
    #[serde(skip)]
    pub drop_law: AnyLaw,
    /// Default law of the compression rig (point law of each contact, use with [`Compressed`]).
    #[serde(skip)]
    pub compression_law: AnyLaw,
    /// Every calibrated value of the presets and how it was obtained.
    pub calibrations: Vec<Calibration>,
}

impl Material {
    /// Mass of the d50 granule, kg.
    pub fn mass(&self) -> Real {
        PI / 6.0 * self.diameter.value.powi(3) * self.density.value
    }
    /// Elastic body of the granule with the library's E1 and the assumed ν1 (None without E1).
    pub fn elastic_body(&self) -> Option<ElasticBody> {
        self.youngs_modulus.as_ref().map(|e| ElasticBody {
            youngs_modulus: e.value,
            poisson_ratio: self.poisson_ratio.value,
        })
    }
    /// Route B as one consistent parameter set (docs/PHYSICS.md §2.1) for a granule of diameter
    /// `d` (m): the yield pressure p_F = 6F_F/(π d s_F) and the granule's reduced modulus
    /// E1/(1−ν1²) that, against the rig's plate `plate`, gives the E* = π p_F √(d/s_F)
    /// passing through the measured yield point. (p_F Pa, E1/(1−ν1²) Pa); None for laws
    /// without a yield point.
    pub fn route_b_set(&self, plate: ElasticBody, d: Real) -> Option<(Real, Real)> {
        let AnyLaw::ElasticPlastic(l) = self.compression_law_at_mean(d) else {
            return None;
        };
        let reduced = 1.0 / (2.0 / l.yield_point.e_star - plate.compliance());
        (reduced > 0.0 && reduced.is_finite()).then_some((l.yield_point.yield_pressure, reduced))
    }

    /// What the preset supplies to a contact of a granule of diameter `d` (m)
    /// ([`crate::contact::assembly`]): route B and p_F rebuilt at that diameter from
    /// Table 3's means, so that a law given in part (say only its k_U) keeps the yield
    /// point of the preset's own law at that diameter; `plate` is the rig's plate against
    /// which the compression data were measured.
    pub fn preset_values(&self, plate: ElasticBody, d: Real) -> PresetValues {
        let yield_pressure = match self.compression_law_at_mean(d) {
            AnyLaw::ElasticPlastic(l) => l.yield_point.yield_pressure,
            AnyLaw::Plastic(p) => p.yield_pressure,
            _ => self.yield_pressure.value,
        };
        PresetValues {
            youngs_modulus: self.youngs_modulus.as_ref().map(|e| e.value),
            poisson_ratio: Some(self.poisson_ratio.value),
            yield_pressure: Some(yield_pressure),
            route_b: self.route_b_set(plate, d),
            yield_force: self.yield_force.as_ref().map(|f| (f.value, self.diameter.value)),
            walton_braun: match self.drop_law {
                AnyLaw::WaltonBraun(w) => Some((w.loading_stiffness, w.unloading_stiffness(0.0))),
                _ => None,
            },
            default_law: Some(self.drop_law),
        }
    }

    /// The compression law for a granule of diameter `d` (m) with yield point (F_F, s_F)
    /// or plastic stiffness k_pl,g: route B rebuilt at that diameter (the preset's own
    /// law is built at d50), keeping the preset's unloading.
    pub fn compression_law_at(
        &self,
        d: Real,
        yield_force: Real,
        yield_displacement: Real,
        plastic_stiffness: Real,
    ) -> AnyLaw {
        match self.compression_law {
            AnyLaw::ElasticPlastic(l) => YieldPoint::from_compression_yield(yield_force, yield_displacement, d)
                .and_then(|y| ElasticPlastic::new(y, l.unloading))
                .map_or(self.compression_law, AnyLaw::ElasticPlastic),
            AnyLaw::Plastic(p) => Plastic::new(0.5 * d, plastic_stiffness / (PI * d), p.unloading)
                .map_or(self.compression_law, AnyLaw::Plastic),
            AnyLaw::PowerLawPlastic(l) => PowerLawPlastic::new(0.5 * d, l.flow_pressure, l.exponent, l.unloading)
                .map_or(self.compression_law, AnyLaw::PowerLawPlastic),
            other => other,
        }
    }

    /// [`Material::compression_law_at`] with Table 3's mean values.
    pub fn compression_law_at_mean(&self, d: Real) -> AnyLaw {
        let ff = self.yield_force.as_ref().map_or(0.0, |p| p.value);
        let sf = self.yield_displacement.as_ref().map_or(0.0, |p| p.value);
        let kp = match self.compression_law {
            AnyLaw::Plastic(p) => self
                .stiffness_plastic
                .as_ref()
                .map_or(2.0 * PI * p.radius * p.yield_pressure, |k| k.value),
            _ => 0.0,
        };
        self.compression_law_at(d, ff, sf, kp)
    }

    /// The compression preset in the wall–granule–wall geometry.
    pub fn compression_contact(&self) -> Compressed<AnyLaw> {
        Compressed(self.compression_law)
    }
}
