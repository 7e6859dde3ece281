//! The `law` object of the API: a `type` and that law's SI parameters, turned into a
//! core law for a given contact (effective modulus and radius).

use super::error::FieldError;
use crate::contact::elastic_perfectly_plastic::{ElasticPerfectlyPlastic, PlasticGeometry};
use crate::contact::elastic_plastic::ElasticPlastic;
use crate::contact::error::LawError;
use crate::contact::hertz::Hertz;
use crate::contact::hertz_damped::HertzDamped;
use crate::contact::kelvin_voigt::KelvinVoigt;
use crate::contact::maxwell::Maxwell;
use crate::contact::plastic::Plastic;
use crate::contact::thornton::Thornton;
use crate::contact::unloading::Unloading;
use crate::contact::walton_braun::{WaltonBraun, WaltonBraunUnloading};
use crate::contact::yield_point::YieldPoint;
use crate::contact::{AnyLaw, ContactEnd};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// Unloading branch name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum UnloadingName {
    /// Hertzian unloading of the flattened contact (R_p).
    #[default]
    Hertzian,
    /// Linear with `unloading_stiffness_n_per_m`.
    Linear,
    /// No elastic recovery.
    Rigid,
}

/// Plastic contact geometry of the elastic-perfectly plastic law.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlasticGeometryName {
    /// a² ≈ 2R s (Eqs. 33–36, 41): plastic stiffness 2πR p_F per contact.
    #[default]
    Truncation,
    /// a² = R s (Thornton 1997; Eq. 64): plastic stiffness πR p_F per contact.
    Hertz,
}

impl From<PlasticGeometryName> for PlasticGeometry {
    fn from(g: PlasticGeometryName) -> Self {
        match g {
            PlasticGeometryName::Truncation => PlasticGeometry::Truncation,
            PlasticGeometryName::Hertz => PlasticGeometry::Hertz,
        }
    }
}

/// Contact end name.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactEndName {
    /// At zero overlap, tension allowed.
    ZeroOverlap,
    /// At zero force, no tension.
    #[default]
    ZeroForce,
}

impl From<ContactEndName> for ContactEnd {
    fn from(c: ContactEndName) -> Self {
        match c {
            ContactEndName::ZeroOverlap => ContactEnd::ZeroOverlap,
            ContactEndName::ZeroForce => ContactEnd::ZeroForce,
        }
    }
}

/// The law of a request. Elastic constants are the granule's own (E1, ν1); the engine
/// combines them with the target by Eq. (4). Missing ones come from the preset.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case", deny_unknown_fields)]
pub enum LawSpec {
    /// Hertz (Eq. 6).
    Hertz {
        /// E1, Pa.
        youngs_modulus_pa: Option<f64>,
        /// ν1.
        poisson_ratio: Option<f64>,
    },
    /// Antonyuk–Tomas elastic-plastic (Eqs. 22–32).
    ElasticPlastic {
        /// E1, Pa.
        youngs_modulus_pa: Option<f64>,
        /// ν1.
        poisson_ratio: Option<f64>,
        /// p_F, Pa.
        yield_pressure_pa: Option<f64>,
        /// Unloading branch (default: linear when k_U is given, else Hertzian).
        unloading: Option<UnloadingName>,
        /// k_U, N/m (linear unloading).
        unloading_stiffness_n_per_m: Option<f64>,
    },
    /// Perfectly plastic (Eqs. 33–36).
    Plastic {
        /// p_F, Pa.
        yield_pressure_pa: Option<f64>,
        /// Unloading branch (`linear` or `rigid`).
        unloading: Option<UnloadingName>,
        /// k_U, N/m (linear unloading).
        unloading_stiffness_n_per_m: Option<f64>,
    },
    /// Elastic-perfectly plastic, force-continuous (PHYSICS.md §5.9).
    ElasticPerfectlyPlastic {
        /// E1, Pa.
        youngs_modulus_pa: Option<f64>,
        /// ν1.
        poisson_ratio: Option<f64>,
        /// p_F, Pa.
        yield_pressure_pa: Option<f64>,
        /// Unloading branch (default: linear when k_U is given, else Hertzian).
        unloading: Option<UnloadingName>,
        /// k_U, N/m (linear unloading).
        unloading_stiffness_n_per_m: Option<f64>,
        /// Contact geometry of the plastic range (default truncation).
        plastic_geometry: Option<PlasticGeometryName>,
    },
    /// Walton–Braun (Eq. 46).
    WaltonBraun {
        /// k_L, N/m.
        loading_stiffness_n_per_m: Option<f64>,
        /// Constant k_U, N/m.
        unloading_stiffness_n_per_m: Option<f64>,
        /// S of k_U = k_L + S F_max, 1/m (instead of a constant k_U).
        unloading_slope_per_m: Option<f64>,
    },
    /// Thornton (1997).
    Thornton {
        /// E1, Pa.
        youngs_modulus_pa: Option<f64>,
        /// ν1.
        poisson_ratio: Option<f64>,
        /// p_y, Pa.
        yield_pressure_pa: Option<f64>,
    },
    /// Linear spring-dashpot.
    KelvinVoigt {
        /// k, N/m.
        stiffness_n_per_m: Option<f64>,
        /// η, N s/m.
        damping_n_s_per_m: Option<f64>,
        /// Contact end.
        #[serde(default)]
        contact_end: ContactEndName,
    },
    /// Spring and dashpot in series.
    Maxwell {
        /// k, N/m.
        stiffness_n_per_m: Option<f64>,
        /// η, N s/m.
        damping_n_s_per_m: Option<f64>,
    },
    /// Viscoelastic Hertz (Brilliantov).
    HertzDamped {
        /// E1, Pa.
        youngs_modulus_pa: Option<f64>,
        /// ν1.
        poisson_ratio: Option<f64>,
        /// A, s.
        dissipation_time_s: Option<f64>,
        /// Contact end.
        #[serde(default)]
        contact_end: ContactEndName,
    },
}

/// What a law needs from the scene.
pub struct ContactContext {
    /// The preset's Young's modulus E1, Pa, if measured.
    pub preset_youngs_modulus: Option<f64>,
    /// The preset's Poisson ratio (assumed 0.25 for the paper's granules).
    pub preset_poisson_ratio: Option<f64>,
    /// The preset's micro-yield pressure p_F, Pa.
    pub preset_yield_pressure: Option<f64>,
    /// The preset's Walton–Braun stiffnesses (k_L, k_U), N/m.
    pub preset_walton_braun: Option<(f64, f64)>,
    /// The preset's route-B set (p_F, E1/(1−ν1²)), Pa, for laws with a yield point.
    pub preset_route_b: Option<(f64, f64)>,
    /// The preset's measured yield force F_F (N) and d50 (m), for route C.
    pub preset_yield_force: Option<(f64, f64)>,
    /// Compliance term of the rig's plate, (1 − ν2²)/E2, 1/Pa (route C).
    pub plate_compliance: f64,
    /// Compliance term of the partner, (1 − ν2²)/E2, 1/Pa (0: rigid).
    pub partner_compliance: f64,
    /// Effective radius R*, m.
    pub radius: f64,
}

fn missing(field: &str) -> FieldError {
    FieldError {
        field: format!("/law/{field}"),
        message: "is required for this law (no preset value)".into(),
    }
}

fn law_error(e: LawError) -> FieldError {
    let field = match e.parameter {
        "radius_m" => "/diameter_m".to_string(),
        p => format!("/law/{p}"),
    };
    FieldError {
        field,
        message: format!("{} is out of range: {}", e.value, e.allowed),
    }
}

impl LawSpec {
    /// API name of the law.
    pub fn name(&self) -> &'static str {
        match self {
            LawSpec::Hertz { .. } => "hertz",
            LawSpec::ElasticPlastic { .. } => "elastic-plastic",
            LawSpec::Plastic { .. } => "plastic",
            LawSpec::ElasticPerfectlyPlastic { .. } => "elastic-perfectly-plastic",
            LawSpec::WaltonBraun { .. } => "walton-braun",
            LawSpec::Thornton { .. } => "thornton",
            LawSpec::KelvinVoigt { .. } => "kelvin-voigt",
            LawSpec::Maxwell { .. } => "maxwell",
            LawSpec::HertzDamped { .. } => "hertz-damped",
        }
    }

    /// The granule's Poisson ratio ν1 given in the law, if the law has one.
    pub fn poisson_ratio(&self) -> Option<f64> {
        match *self {
            LawSpec::Hertz { poisson_ratio, .. }
            | LawSpec::ElasticPlastic { poisson_ratio, .. }
            | LawSpec::ElasticPerfectlyPlastic { poisson_ratio, .. }
            | LawSpec::Thornton { poisson_ratio, .. }
            | LawSpec::HertzDamped { poisson_ratio, .. } => poisson_ratio,
            _ => None,
        }
    }

    /// The core law for this contact, or the field errors.
    pub fn build(&self, ctx: &ContactContext) -> Result<AnyLaw, Vec<FieldError>> {
        let need = |v: Option<f64>, field: &'static str| v.ok_or_else(|| vec![missing(field)]);
        let e_star = |e: Option<f64>, nu: Option<f64>| -> Result<f64, Vec<FieldError>> {
            let e1 = e
                .or(ctx.preset_youngs_modulus)
                .ok_or_else(|| vec![missing("youngs_modulus_pa")])?;
            let nu1 = nu
                .or(ctx.preset_poisson_ratio)
                .ok_or_else(|| vec![missing("poisson_ratio")])?;
            let body = crate::contact::geometry::ElasticBody::new(e1, nu1).map_err(|e| vec![law_error(e)])?;
            if !e1.is_finite() {
                return Err(vec![FieldError {
                    field: "/law/youngs_modulus_pa".into(),
                    message: format!("{e1} is out of range: a finite number > 0"),
                }]);
            }
            Ok(2.0 / (body.compliance() + ctx.partner_compliance))
        };
        let r = ctx.radius;
        // One rule for every plastic law: k_U alone means linear unloading; k_U with
        // another unloading is refused (it would be ignored).
        let unloading = |u: Option<UnloadingName>,
                         k: Option<f64>,
                         default: UnloadingName|
         -> Result<Unloading, Vec<FieldError>> {
            let u = u.unwrap_or(if k.is_some() { UnloadingName::Linear } else { default });
            Ok(match (u, k) {
                (UnloadingName::Linear, _) => Unloading::Linear {
                    stiffness: need(k, "unloading_stiffness_n_per_m")?,
                },
                (other, Some(_)) => {
                    return Err(vec![FieldError {
                        field: "/law/unloading_stiffness_n_per_m".into(),
                        message: format!(
                            "applies to linear unloading only; this law unloads {} (set \"unloading\": \"linear\" or leave the stiffness out)",
                            match other {
                                UnloadingName::Hertzian => "hertzian",
                                UnloadingName::Rigid => "rigid",
                                UnloadingName::Linear => "linear",
                            }
                        ),
                    }]);
                }
                (UnloadingName::Hertzian, None) => Unloading::Hertzian,
                (UnloadingName::Rigid, None) => Unloading::Rigid,
            })
        };
        let wrap = |r: Result<AnyLaw, LawError>| r.map_err(|e| vec![law_error(e)]);
        // One consistent parameter set per law (issue: a preset must not mix routes):
        // nothing given → the preset's route B (p_F and the E1/(1−ν1²) implied by the
        // measured yield point); E1 or ν1 given → p_F by route C (Eq. 28 from the measured
        // F_F against the rig's plate); p_F given → as given with Table 3's E1.
        let yield_point = |e: Option<f64>, nu: Option<f64>, p: Option<f64>| -> Result<YieldPoint, Vec<FieldError>> {
            if let (None, None, None, Some((p_b, reduced))) = (e, nu, p, ctx.preset_route_b) {
                let e_star = 2.0 / (1.0 / reduced + ctx.partner_compliance);
                return YieldPoint::new(e_star, r, p_b).map_err(|e| vec![law_error(e)]);
            }
            let p = match (p, ctx.preset_yield_force) {
                (Some(p), _) => p,
                (None, Some((f_f, d50))) => {
                    let e1 = e
                        .or(ctx.preset_youngs_modulus)
                        .ok_or_else(|| vec![missing("youngs_modulus_pa")])?;
                    let nu1 = nu
                        .or(ctx.preset_poisson_ratio)
                        .ok_or_else(|| vec![missing("poisson_ratio")])?;
                    let e_plate = 2.0 / ((1.0 - nu1 * nu1) / e1 + ctx.plate_compliance);
                    YieldPoint::yield_pressure_route_c(e_plate, f_f, 0.5 * d50)
                }
                (None, None) => need(ctx.preset_yield_pressure, "yield_pressure_pa")?,
            };
            YieldPoint::new(e_star(e, nu)?, r, p).map_err(|e| vec![law_error(e)])
        };
        match *self {
            LawSpec::Hertz {
                youngs_modulus_pa,
                poisson_ratio,
            } => wrap(Hertz::new(e_star(youngs_modulus_pa, poisson_ratio)?, r).map(AnyLaw::Hertz)),
            LawSpec::ElasticPlastic {
                youngs_modulus_pa,
                poisson_ratio,
                yield_pressure_pa,
                unloading: u,
                unloading_stiffness_n_per_m,
            } => {
                let y = yield_point(youngs_modulus_pa, poisson_ratio, yield_pressure_pa)?;
                let u = unloading(u, unloading_stiffness_n_per_m, UnloadingName::Hertzian)?;
                wrap(ElasticPlastic::new(y, u).map(AnyLaw::ElasticPlastic))
            }
            LawSpec::Plastic {
                yield_pressure_pa,
                unloading: u,
                unloading_stiffness_n_per_m,
            } => {
                let u = unloading(u, unloading_stiffness_n_per_m, UnloadingName::Rigid)?;
                wrap(
                    Plastic::new(
                        r,
                        need(yield_pressure_pa.or(ctx.preset_yield_pressure), "yield_pressure_pa")?,
                        u,
                    )
                    .map(AnyLaw::Plastic),
                )
            }
            LawSpec::ElasticPerfectlyPlastic {
                youngs_modulus_pa,
                poisson_ratio,
                yield_pressure_pa,
                unloading: u,
                unloading_stiffness_n_per_m,
                plastic_geometry,
            } => {
                let y = yield_point(youngs_modulus_pa, poisson_ratio, yield_pressure_pa)?;
                let u = unloading(u, unloading_stiffness_n_per_m, UnloadingName::Hertzian)?;
                let g = plastic_geometry.unwrap_or_default().into();
                wrap(ElasticPerfectlyPlastic::with_geometry(y, g, u).map(AnyLaw::ElasticPerfectlyPlastic))
            }
            LawSpec::WaltonBraun {
                loading_stiffness_n_per_m,
                unloading_stiffness_n_per_m,
                unloading_slope_per_m,
            } => {
                let kl = need(
                    loading_stiffness_n_per_m.or(ctx.preset_walton_braun.map(|k| k.0)),
                    "loading_stiffness_n_per_m",
                )?;
                let ku = match (unloading_stiffness_n_per_m, unloading_slope_per_m) {
                    (None, None) => ctx.preset_walton_braun.map(|k| k.1),
                    (k, _) => k,
                };
                match (ku, unloading_slope_per_m) {
                    (Some(ku), None) => wrap(WaltonBraun::new(kl, ku).map(AnyLaw::WaltonBraun)),
                    (None, Some(s)) => wrap(WaltonBraun::force_dependent(kl, s).map(AnyLaw::WaltonBraun)),
                    _ => Err(vec![FieldError {
                        field: "/law/unloading_stiffness_n_per_m".into(),
                        message: "give exactly one of unloading_stiffness_n_per_m (constant k_U) and unloading_slope_per_m (k_U = k_L + S F_max)".into(),
                    }]),
                }
            }
            LawSpec::Thornton {
                youngs_modulus_pa,
                poisson_ratio,
                yield_pressure_pa,
            } => {
                let e = e_star(youngs_modulus_pa, poisson_ratio)?;
                wrap(
                    Thornton::new(
                        0.5 * e,
                        r,
                        need(yield_pressure_pa.or(ctx.preset_yield_pressure), "yield_pressure_pa")?,
                    )
                    .map(AnyLaw::Thornton),
                )
            }
            LawSpec::KelvinVoigt {
                stiffness_n_per_m,
                damping_n_s_per_m,
                contact_end,
            } => wrap(
                KelvinVoigt::new(
                    need(stiffness_n_per_m, "stiffness_n_per_m")?,
                    need(damping_n_s_per_m, "damping_n_s_per_m")?,
                    contact_end.into(),
                )
                .map(AnyLaw::KelvinVoigt),
            ),
            LawSpec::Maxwell {
                stiffness_n_per_m,
                damping_n_s_per_m,
            } => wrap(
                Maxwell::new(
                    need(stiffness_n_per_m, "stiffness_n_per_m")?,
                    need(damping_n_s_per_m, "damping_n_s_per_m")?,
                )
                .map(AnyLaw::Maxwell),
            ),
            LawSpec::HertzDamped {
                youngs_modulus_pa,
                poisson_ratio,
                dissipation_time_s,
                contact_end,
            } => wrap(
                HertzDamped::new(
                    e_star(youngs_modulus_pa, poisson_ratio)?,
                    r,
                    need(dissipation_time_s, "dissipation_time_s")?,
                    contact_end.into(),
                )
                .map(AnyLaw::HertzDamped),
            ),
        }
    }
}

/// A core law as API JSON (the effective constants it was built with).
pub fn law_json(law: &AnyLaw) -> Value {
    match law {
        AnyLaw::Hertz(h) => {
            json!({"type": "hertz", "effective_modulus_paper_pa": h.e_star, "effective_radius_m": h.radius})
        }
        AnyLaw::ElasticPlastic(l) => json!({
            "type": "elastic-plastic",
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
            "type": "elastic-perfectly-plastic",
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
                json!({"type": "walton-braun", "loading_stiffness_n_per_m": w.loading_stiffness, "unloading_stiffness_n_per_m": k})
            }
            WaltonBraunUnloading::ForceDependent(s) => {
                json!({"type": "walton-braun", "loading_stiffness_n_per_m": w.loading_stiffness, "unloading_slope_per_m": s})
            }
        },
        AnyLaw::Thornton(t) => {
            json!({"type": "thornton", "effective_modulus_usual_pa": t.e_usual, "yield_pressure_pa": t.yield_pressure})
        }
        AnyLaw::KelvinVoigt(k) => {
            json!({"type": "kelvin-voigt", "stiffness_n_per_m": k.stiffness, "damping_n_s_per_m": k.damping, "contact_end": end_name(k.end)})
        }
        AnyLaw::Maxwell(m) => {
            json!({"type": "maxwell", "stiffness_n_per_m": m.stiffness, "damping_n_s_per_m": m.damping})
        }
        AnyLaw::HertzDamped(h) => {
            json!({"type": "hertz-damped", "effective_modulus_paper_pa": h.e_star, "effective_radius_m": h.radius, "dissipation_time_s": h.dissipation_time, "contact_end": end_name(h.end)})
        }
    }
}

fn end_name(e: ContactEnd) -> &'static str {
    match e {
        ContactEnd::ZeroOverlap => "zero-overlap",
        ContactEnd::ZeroForce => "zero-force",
    }
}

fn unloading_json(u: &Unloading) -> Value {
    match u {
        Unloading::Linear { stiffness } => json!({"type": "linear", "unloading_stiffness_n_per_m": stiffness}),
        other => json!({"type": other.name()}),
    }
}
