//! The cyclic hardening of a compression test as asked (Eqs. 54–60): α and s_pl,1 from
//! the request or the preset, each with where it came from, and the report of them.

use super::hardening::Hardening;
use crate::contact::AnyLaw;
use crate::contact::field_problem::FieldProblem;
use crate::materials::Material;
use crate::math::{Real, readable};

/// Saturation exponents α allowed (Eq. 57).
pub const ALPHA_RANGE: (Real, Real) = (0.1, 10.0);
/// How close (relative) a test must be to the paper's for the preset's s_pl,1.
const PAPER_TEST_MATCH: Real = 0.05;

/// Cyclic hardening as asked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HardeningSpec {
    /// Whether the granule hardens (default: when the preset gives α).
    pub enabled: Option<bool>,
    /// Saturation exponent α of Eq. 57 (default: the preset's).
    pub alpha: Option<Real>,
    /// Plastic displacement of the first cycle s_pl,1 (both contacts), m (default: the
    /// preset's where the test matches the paper's, else the law's own first cycle).
    pub first_cycle_plastic_displacement: Option<Real>,
}

/// What the hardening of a test is, and where its parameters came from.
#[derive(Clone, Debug, PartialEq)]
pub enum HardeningReport {
    /// No hardening.
    Off {
        /// A note when parameters were given that do not apply.
        warning: Option<&'static str>,
        /// Why not, when the law cannot harden.
        reason: Option<String>,
    },
    /// Hardening with α and s_pl,1.
    On {
        /// α.
        alpha: Real,
        /// Where α came from.
        alpha_source: String,
        /// s_pl,1 (`None`: the law's own first cycle), m.
        first: Option<Real>,
        /// Where s_pl,1 came from.
        first_source: String,
        /// The reload's yield force, N, where finite.
        yield_force: Option<Real>,
    },
}

const ALPHA: &str = "cyclic_hardening/alpha";
const FIRST: &str = "cyclic_hardening/first_cycle_plastic_displacement_m";

/// The preset's s_pl,1 where the test is the paper's: diameter and first force criterion
/// within 5 % of those of the measured cyclic test; else why not.
fn preset_first(m: &Material, d: Real, first_force: Option<Real>) -> Result<(Real, String), String> {
    let p = m
        .cyclic_first_plastic_displacement
        .as_ref()
        .ok_or_else(|| format!("the law's first cycle: the preset {} gives no s_pl,1", m.id))?;
    let (d_paper, f_paper) = m.cyclic_test.unwrap_or((d, first_force.unwrap_or(0.0)));
    let near = |a: Real, b: Real| (a / b - 1.0).abs() <= PAPER_TEST_MATCH;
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

fn alpha_in_range(a: Real) -> Result<Real, FieldProblem> {
    let (lo, hi) = ALPHA_RANGE;
    if (lo..=hi).contains(&a) {
        Ok(a)
    } else {
        Err(FieldProblem::at(
            ALPHA,
            format!(
                "{} is out of range: allowed [{}, {}]",
                readable(a),
                readable(lo),
                readable(hi)
            ),
        ))
    }
}

fn first_in_range(s: Real, d: Real) -> Result<Real, FieldProblem> {
    if s > 0.0 && s < 0.5 * d {
        Ok(s)
    } else {
        Err(FieldProblem::at(
            FIRST,
            format!(
                "{} m is out of range: allowed (0, {}) m, below half the granule diameter",
                readable(s),
                readable(0.5 * d)
            ),
        ))
    }
}

impl HardeningSpec {
    /// The hardening of a test of `law` on a granule of diameter `d` whose first force
    /// criterion is `first_force`, and its report.
    pub fn resolve(
        &self,
        preset: Option<&Material>,
        law: &AnyLaw,
        d: Real,
        first_force: Option<Real>,
    ) -> Result<(Option<Hardening>, HardeningReport), FieldProblem> {
        let preset_alpha =
            preset.and_then(|m| (m.cyclic_alpha.as_ref()).map(|a| (a.value, format!("preset {}: {}", m.id, a.source))));
        let alpha = self.alpha.map(|a| (a, "request".to_string())).or(preset_alpha);
        let enabled = self.enabled.unwrap_or(alpha.is_some());
        // what the user sent is checked even when hardening is off
        self.alpha.map(alpha_in_range).transpose()?;
        let given_first = self
            .first_cycle_plastic_displacement
            .map(|s| first_in_range(s, d))
            .transpose()?;
        if !enabled {
            let given = self.alpha.is_some() || given_first.is_some();
            let warning = given.then_some(
                "alpha and first_cycle_plastic_displacement_m apply only with hardening enabled; this test ran without it",
            );
            return Ok((None, HardeningReport::Off { warning, reason: None }));
        }
        let Some((a, alpha_source)) = alpha else {
            return Err(FieldProblem::at(
                ALPHA,
                "is required: this material has no saturation exponent α (Eq. 57, Fig. 26)",
            ));
        };
        let a = alpha_in_range(a)?;
        let (first, first_source) = match (given_first, preset) {
            (Some(s), _) => (Some(s), "request".to_string()),
            (None, Some(m)) => match preset_first(m, d, first_force) {
                Ok((v, source)) => (Some(v), source),
                Err(why) => (None, why),
            },
            (None, None) => (None, "the law's first cycle (not given)".to_string()),
        };
        let Some(h) = Hardening::of(law, d, a, first) else {
            return self.law_cannot_harden(law);
        };
        let report = HardeningReport::On {
            alpha: a,
            alpha_source,
            first,
            first_source,
            yield_force: h.yield_force.is_finite().then_some(h.yield_force),
        };
        Ok((Some(h), report))
    }

    fn law_cannot_harden(&self, law: &AnyLaw) -> Result<(Option<Hardening>, HardeningReport), FieldProblem> {
        if self.enabled.is_none() {
            let reason = format!("the {} law has no elastic reload to harden (Eq. 54)", law.name());
            return Ok((
                None,
                HardeningReport::Off {
                    warning: None,
                    reason: Some(reason),
                },
            ));
        }
        Err(FieldProblem::at(
            "cyclic_hardening/enabled",
            "Eq. 54 needs a law with an elastic modulus E* (elastic-plastic, elastic-perfectly-plastic, thornton, hertz) the plastic law with a linear unloading, or power-law-plastic",
        ))
    }
}
