//! One line of a rig's model report: an effect, its estimated relative size on the
//! reported results, whether the simulation included it, and why.

use crate::math::Real;
use serde::Serialize;

/// One line of the model report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Effect {
    /// Name.
    pub effect: &'static str,
    /// Estimated relative size on the reported results.
    pub estimate: Real,
    /// Whether the simulation included it.
    pub included: bool,
    /// Why, with the numbers.
    pub reason: String,
}
