//! The API's own views of the compression rig's results: a model-report line and the
//! cyclic-hardening report, each `From` the core's type.

use crate::impact::effects::Effect;
use crate::rigs::compression::hardening_spec::HardeningReport;
use serde::Serialize;
use serde_json::{Value, json};

/// One line of a model report on the wire.
#[derive(Clone, Debug, Serialize)]
pub struct ReportLine {
    /// The effect's code.
    pub effect: &'static str,
    /// Its estimated relative size on the results.
    pub estimate: f64,
    /// Whether the simulation included it.
    pub included: bool,
    /// Why, with the numbers.
    pub reason: String,
}

impl From<&Effect> for ReportLine {
    fn from(e: &Effect) -> Self {
        ReportLine {
            effect: e.effect,
            estimate: e.estimate,
            included: e.included,
            reason: e.reason.clone(),
        }
    }
}

/// The hardening report as the API's JSON.
pub fn hardening_json(h: &HardeningReport) -> Value {
    match h {
        HardeningReport::Off { warning, reason } => {
            let mut off = json!({"enabled": false});
            if let Some(w) = warning {
                off["warning"] = json!(w);
            }
            if let Some(r) = reason {
                off["reason"] = json!(r);
            }
            off
        }
        HardeningReport::On {
            alpha,
            alpha_source,
            first,
            first_source,
            yield_force,
        } => json!({
            "enabled": true,
            "alpha": {"value": alpha, "source": alpha_source},
            "first_cycle_plastic_displacement_m": {"value": first, "source": first_source},
            "yield_force_n": yield_force,
        }),
    }
}
