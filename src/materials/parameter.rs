//! One measured or derived parameter with its uncertainty and source.

use crate::math::Real;
use serde::Serialize;

/// A parameter value in SI units with its standard deviation and where it comes from.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Parameter {
    /// Mean value, SI.
    pub value: Real,
    /// Standard deviation, SI, where the paper gives one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub std: Option<Real>,
    /// SI unit of `value` and `std`.
    pub unit: &'static str,
    /// Table, equation or assumption the value comes from.
    pub source: String,
}

impl Parameter {
    /// A parameter with a standard deviation.
    pub fn new(value: Real, std: Option<Real>, unit: &'static str, source: impl Into<String>) -> Self {
        Parameter {
            value,
            std,
            unit,
            source: source.into(),
        }
    }
}
