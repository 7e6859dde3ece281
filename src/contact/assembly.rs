//! Contact assembly: a granule (diameter, density, the law asked for, the preset's
//! values) and its partner (rigid wall, elastic wall, another granule, or the
//! compression rig's plates) become one point contact: R* (Eq. 5), m* (Eq. 14), E*
//! (Eq. 4) and the law built with them, with every parameter from one consistent route.

use super::elastic_perfectly_plastic::{ElasticPerfectlyPlastic, PlasticGeometry};
use super::elastic_plastic::ElasticPlastic;
use super::error::LawError;
use super::geometry::{ElasticBody, effective_mass, effective_radius, sphere_mass};
use super::hertz::Hertz;
use super::hertz_damped::HertzDamped;
use super::kelvin_voigt::KelvinVoigt;
use super::law_table::LawParams;
use super::maxwell::Maxwell;
use super::plastic::Plastic;
use super::power_law_plastic::{PowerLawPlastic, PowerUnloading};
use super::thornton::Thornton;
use super::unloading::Unloading;
use super::walton_braun::WaltonBraun;
use super::yield_point::YieldPoint;
use super::{AnyLaw, ContactEnd};
use crate::math::Real;

/// What a material preset supplies to a contact (SI).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PresetValues {
    /// E1 measured (Table 3), Pa.
    pub youngs_modulus: Option<Real>,
    /// ν1 (assumed 0.25 for the paper's granules).
    pub poisson_ratio: Option<Real>,
    /// p_F of the compression preset, Pa.
    pub yield_pressure: Option<Real>,
    /// Route B as a set: (p_F, E1/(1−ν1²)), Pa.
    pub route_b: Option<(Real, Real)>,
    /// Measured yield force F_F (N) and d50 (m), for route C.
    pub yield_force: Option<(Real, Real)>,
    /// Walton–Braun (k_L, k_U), N/m.
    pub walton_braun: Option<(Real, Real)>,
    /// The preset's default law for this partner (its drop-rig law for impacts).
    pub default_law: Option<AnyLaw>,
}

/// The partner of the granule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Partner {
    /// A rigid wall (E2 → ∞).
    Rigid,
    /// An elastic wall (the rig's steel plate, or any other).
    Wall(ElasticBody),
    /// A second granule.
    Granule {
        /// Its elastic constants.
        body: ElasticBody,
        /// Its diameter, m.
        diameter: Real,
        /// Its density, kg/m³.
        density: Real,
    },
}

impl Partner {
    /// (1 − ν2²)/E2, 1/Pa.
    pub fn compliance(&self) -> Real {
        match self {
            Partner::Rigid => 0.0,
            Partner::Wall(b) | Partner::Granule { body: b, .. } => b.compliance(),
        }
    }
}

/// The granule of a contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Granule {
    /// Diameter d1, m.
    pub diameter: Real,
    /// Density ρ1, kg/m³.
    pub density: Real,
}

/// A problem with a parameter of the law, named by its table name.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterProblem {
    /// Parameter name (`radius_m` for the granule's size).
    pub parameter: &'static str,
    /// What is wrong, in words.
    pub message: String,
}

impl From<LawError> for ParameterProblem {
    fn from(e: LawError) -> Self {
        ParameterProblem {
            parameter: e.parameter,
            message: format!("{} is out of range: {}", crate::math::readable(e.value), e.allowed),
        }
    }
}

/// One assembled contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// The law with the effective constants.
    pub law: AnyLaw,
    /// R*, m.
    pub effective_radius: Real,
    /// m*, kg.
    pub effective_mass: Real,
    /// R1, m (the lever arm of tangential forces).
    pub granule_radius: Real,
    /// ν1 as it entered (law, preset), if the law has one.
    pub poisson_ratio: Option<Real>,
    /// Where the parameters came from, in words.
    pub parameter_route: &'static str,
    /// Whether the partner's compliance entered the law (laws without E* ignore it).
    pub partner_compliance_entered: bool,
}

fn missing(parameter: &'static str) -> ParameterProblem {
    ParameterProblem {
        parameter,
        message: "is required for this law (the preset has no value for it)".into(),
    }
}

/// Build the contact of `granule` and `partner` with the law asked for (`None`: the
/// preset's default law).
pub fn assemble(
    granule: Granule,
    partner: Partner,
    law: Option<&LawParams>,
    preset: &PresetValues,
    plate: ElasticBody,
) -> Result<Contact, Vec<ParameterProblem>> {
    let r1 = 0.5 * granule.diameter;
    let m1 = sphere_mass(granule.diameter, granule.density);
    let (radius, mass) = match partner {
        Partner::Granule { diameter, density, .. } => (
            effective_radius(r1, 0.5 * diameter),
            effective_mass(m1, sphere_mass(diameter, density)),
        ),
        _ => (r1, m1),
    };
    let Some(params) = law else {
        let law = preset.default_law.ok_or_else(|| vec![missing("type")])?;
        return Ok(Contact {
            law,
            effective_radius: radius,
            effective_mass: mass,
            granule_radius: r1,
            poisson_ratio: preset.poisson_ratio,
            parameter_route: "the preset's default law",
            partner_compliance_entered: uses_modulus(&law),
        });
    };
    let builder = Builder {
        params,
        preset,
        partner,
        plate,
        radius,
    };
    let (law, route) = builder.build()?;
    Ok(Contact {
        law,
        effective_radius: radius,
        effective_mass: mass,
        granule_radius: r1,
        poisson_ratio: params.number("poisson_ratio").or(preset.poisson_ratio),
        parameter_route: route,
        partner_compliance_entered: uses_modulus(&law),
    })
}

/// Whether the law's stiffness comes from E* (so that the partner's compliance enters).
pub fn uses_modulus(law: &AnyLaw) -> bool {
    !matches!(
        law,
        AnyLaw::WaltonBraun(_)
            | AnyLaw::KelvinVoigt(_)
            | AnyLaw::Maxwell(_)
            | AnyLaw::Plastic(_)
            | AnyLaw::PowerLawPlastic(_)
    )
}

struct Builder<'a> {
    params: &'a LawParams,
    preset: &'a PresetValues,
    partner: Partner,
    plate: ElasticBody,
    radius: Real,
}

type Built = Result<(AnyLaw, &'static str), Vec<ParameterProblem>>;

impl Builder<'_> {
    fn need(&self, name: &'static str, preset: Option<Real>) -> Result<Real, Vec<ParameterProblem>> {
        self.params.number(name).or(preset).ok_or_else(|| vec![missing(name)])
    }

    /// E* of the granule against the partner (Eq. 4), from E1 and ν1 (given or preset).
    fn e_star(&self) -> Result<Real, Vec<ParameterProblem>> {
        let e1 = self.need("youngs_modulus_pa", self.preset.youngs_modulus);
        let nu1 = self.need("poisson_ratio", self.preset.poisson_ratio);
        let (e1, nu1) = match (e1, nu1) {
            (Ok(e), Ok(n)) => (e, n),
            (a, b) => return Err([a.err(), b.err()].into_iter().flatten().flatten().collect()),
        };
        let body = ElasticBody::new(e1, nu1).map_err(|e| vec![e.into()])?;
        Ok(2.0 / (body.compliance() + self.partner.compliance()))
    }

    /// The yield point from one consistent route: nothing given → route B; E1 or ν1
    /// given → p_F by route C (Eq. 28 from the measured F_F against the rig's plate);
    /// p_F given → with E1 given or Table 3's.
    fn yield_point(&self) -> Result<(YieldPoint, &'static str), Vec<ParameterProblem>> {
        let (e, nu, p) = (
            self.params.number("youngs_modulus_pa"),
            self.params.number("poisson_ratio"),
            self.params.number("yield_pressure_pa"),
        );
        if let (None, None, None, Some((p_b, reduced))) = (e, nu, p, self.preset.route_b) {
            let e_star = 2.0 / (1.0 / reduced + self.partner.compliance());
            let y = YieldPoint::new(e_star, self.radius, p_b).map_err(|e| vec![e.into()])?;
            return Ok((
                y,
                "route B (docs/PHYSICS.md §2.1): p_F = 6F_F/(π d s_F) at the granule's diameter and the E1/(1−ν1²) that passes Hertz through the measured yield point (against the rig's plate), combined with this target by Eq. 4",
            ));
        }
        let (p, route) = match (p, self.preset.yield_force) {
            (Some(p), _) => (p, "p_F as given, E1 and ν1 as given or from the preset (Table 3)"),
            (None, Some((f_f, d50))) => {
                let e1 = self.need("youngs_modulus_pa", self.preset.youngs_modulus)?;
                let nu1 = self.need("poisson_ratio", self.preset.poisson_ratio)?;
                let body = ElasticBody::new(e1, nu1).map_err(|e| vec![e.into()])?;
                let e_plate = 2.0 / (body.compliance() + self.plate.compliance());
                (
                    YieldPoint::yield_pressure_route_c(e_plate, f_f, 0.5 * d50),
                    "route C (Eq. 28): p_F from the measured F_F with the E1 and ν1 of the request, against the rig's plate",
                )
            }
            (None, None) => (
                self.need("yield_pressure_pa", self.preset.yield_pressure)?,
                "p_F from the preset, E1 and ν1 as given",
            ),
        };
        let y = YieldPoint::new(self.e_star()?, self.radius, p).map_err(|e| vec![e.into()])?;
        Ok((y, route))
    }

    /// One rule for every plastic law: k_U alone means linear unloading; k_U with
    /// another unloading is refused (it would be ignored).
    fn unloading(&self, default: &'static str) -> Result<Unloading, Vec<ParameterProblem>> {
        let k = self.params.number("unloading_stiffness_n_per_m");
        let u = self
            .params
            .choice("unloading")
            .unwrap_or(if k.is_some() { "linear" } else { default });
        match (u, k) {
            ("linear", Some(k)) => Ok(Unloading::Linear { stiffness: k }),
            ("linear", None) => Err(vec![ParameterProblem {
                parameter: "unloading_stiffness_n_per_m",
                message: "is required for linear unloading".into(),
            }]),
            (other, Some(_)) => Err(vec![ParameterProblem {
                parameter: "unloading_stiffness_n_per_m",
                message: format!(
                    "applies to linear unloading only; this law unloads {other} (set \"unloading\": \"linear\" or leave the stiffness out)"
                ),
            }]),
            ("rigid", None) => Ok(Unloading::Rigid),
            _ => Ok(Unloading::Hertzian),
        }
    }

    fn contact_end(&self) -> ContactEnd {
        match self.params.choice("contact_end") {
            Some("zero_overlap") => ContactEnd::ZeroOverlap,
            _ => ContactEnd::ZeroForce,
        }
    }

    fn build(&self) -> Built {
        let wrap = |r: Result<AnyLaw, LawError>, route: &'static str| r.map(|l| (l, route)).map_err(|e| vec![e.into()]);
        let r = self.radius;
        match self.params.law.name {
            "hertz" => wrap(
                Hertz::new(self.e_star()?, r).map(AnyLaw::Hertz),
                "E1, ν1 as given or from the preset (Table 3)",
            ),
            "elastic_plastic" => {
                let (y, route) = self.yield_point()?;
                let u = self.unloading("hertzian")?;
                wrap(ElasticPlastic::new(y, u).map(AnyLaw::ElasticPlastic), route)
            }
            "elastic_perfectly_plastic" => {
                let (y, route) = self.yield_point()?;
                let u = self.unloading("hertzian")?;
                let g = match self.params.choice("plastic_geometry") {
                    Some("hertz") => PlasticGeometry::Hertz,
                    _ => PlasticGeometry::Truncation,
                };
                wrap(
                    ElasticPerfectlyPlastic::with_geometry(y, g, u).map(AnyLaw::ElasticPerfectlyPlastic),
                    route,
                )
            }
            "thornton" => {
                let (y, route) = self.yield_point()?;
                wrap(
                    Thornton::new(0.5 * y.e_star, r, y.yield_pressure).map(AnyLaw::Thornton),
                    route,
                )
            }
            "plastic" => {
                let p = self.need("yield_pressure_pa", self.preset.yield_pressure)?;
                let u = self.unloading("rigid")?;
                wrap(
                    Plastic::new(r, p, u).map(AnyLaw::Plastic),
                    "p_F as given or from the preset (k_n,pl,g/(2πR1))",
                )
            }
            "walton_braun" => self.walton_braun(),
            "power_law_plastic" => self.power_law_plastic(),
            "kelvin_voigt" => {
                let (k, c) = self.pair("stiffness_n_per_m", "damping_n_s_per_m")?;
                wrap(
                    KelvinVoigt::new(k, c, self.contact_end()).map(AnyLaw::KelvinVoigt),
                    "as given",
                )
            }
            "maxwell" => {
                let (k, c) = self.pair("stiffness_n_per_m", "damping_n_s_per_m")?;
                wrap(Maxwell::new(k, c).map(AnyLaw::Maxwell), "as given")
            }
            "hertz_damped" => {
                let e = self.e_star();
                let a = self.need("dissipation_time_s", None);
                let (e, a) = match (e, a) {
                    (Ok(e), Ok(a)) => (e, a),
                    (e, a) => return Err([e.err(), a.err()].into_iter().flatten().flatten().collect()),
                };
                wrap(
                    HertzDamped::new(e, r, a, self.contact_end()).map(AnyLaw::HertzDamped),
                    "E1, ν1 as given or from the preset; A as given",
                )
            }
            other => unreachable!("law {other} is in the table but not built"),
        }
    }

    /// The power-law plastic law: each parameter as given or the preset's default law's;
    /// `hertzian` unloading takes E* from E1, ν1 (given or the preset's) and the partner.
    fn power_law_plastic(&self) -> Built {
        let preset = match self.preset.default_law {
            Some(AnyLaw::PowerLawPlastic(l)) => Some(l),
            _ => None,
        };
        let p = self.need("flow_pressure_pa", preset.map(|l| l.flow_pressure));
        let n = self.need("flow_exponent", preset.map(|l| l.exponent));
        let (p, n) = match (p, n) {
            (Ok(p), Ok(n)) => (p, n),
            (p, n) => return Err([p.err(), n.err()].into_iter().flatten().flatten().collect()),
        };
        let lambda = self.params.number("plasticity_ratio");
        let hertzian_default = preset.is_some_and(|l| l.plasticity_ratio().is_none()) && lambda.is_none();
        let kind = self
            .params
            .choice("unloading")
            .unwrap_or(if hertzian_default { "hertzian" } else { "power" });
        let unloading = match kind {
            "hertzian" => {
                if lambda.is_some() {
                    return Err(vec![ParameterProblem {
                        parameter: "plasticity_ratio",
                        message: "applies to the power unloading only; this law unloads hertzian (set \"unloading\": \"power\" or leave the ratio out)".into(),
                    }]);
                }
                let given =
                    self.params.number("youngs_modulus_pa").is_some() || self.params.number("poisson_ratio").is_some();
                let fitted = preset.and_then(|l| match l.unloading {
                    PowerUnloading::Hertzian {
                        e_star,
                        modulus_exponent,
                    } => Some((e_star, modulus_exponent)),
                    PowerUnloading::Power { .. } => None,
                });
                let e_star = match fitted {
                    Some((e, _)) if !given => e,
                    _ => self.e_star()?,
                };
                let modulus_exponent = self
                    .params
                    .number("modulus_exponent")
                    .or(fitted.map(|f| f.1))
                    .unwrap_or(0.0);
                PowerUnloading::Hertzian {
                    e_star,
                    modulus_exponent,
                }
            }
            _ => PowerUnloading::Power {
                plasticity_ratio: self
                    .need("plasticity_ratio", lambda.or(preset.and_then(|l| l.plasticity_ratio())))?,
            },
        };
        PowerLawPlastic::new(self.radius, p, n, unloading)
            .map(|l| {
                (
                    AnyLaw::PowerLawPlastic(l),
                    "p_F, n and the unloading as given or from the preset's fit (not the paper's law)",
                )
            })
            .map_err(|e| vec![e.into()])
    }

    /// Two required parameters, both reported when missing.
    fn pair(&self, a: &'static str, b: &'static str) -> Result<(Real, Real), Vec<ParameterProblem>> {
        match (self.need(a, None), self.need(b, None)) {
            (Ok(x), Ok(y)) => Ok((x, y)),
            (x, y) => Err([x.err(), y.err()].into_iter().flatten().flatten().collect()),
        }
    }

    fn walton_braun(&self) -> Built {
        let wb = self.preset.walton_braun;
        let kl = self.need("loading_stiffness_n_per_m", wb.map(|k| k.0))?;
        let (ku, slope) = (
            self.params.number("unloading_stiffness_n_per_m"),
            self.params.number("unloading_slope_per_m"),
        );
        let law = match (ku, slope) {
            (Some(_), Some(_)) => {
                return Err(vec![ParameterProblem {
                    parameter: "unloading_slope_per_m",
                    message: "give either unloading_stiffness_n_per_m (constant k_U) or unloading_slope_per_m (k_U = k_L + S F_max), not both".into(),
                }]);
            }
            (None, Some(s)) => WaltonBraun::force_dependent(kl, s),
            (Some(k), None) => WaltonBraun::new(kl, k),
            (None, None) => WaltonBraun::new(kl, self.need("unloading_stiffness_n_per_m", wb.map(|k| k.1))?),
        };
        law.map(|l| {
            (
                AnyLaw::WaltonBraun(l),
                "k_L, k_U as given or from the preset (Table 3, §4.5.1)",
            )
        })
        .map_err(|e| vec![e.into()])
    }
}
