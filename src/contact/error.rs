//! Errors of the contact core: a parameter out of its allowed range.

use crate::math::Real;

/// A law or material parameter outside its allowed range.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{parameter} = {value} is out of range: {allowed}")]
pub struct LawError {
    /// Parameter name as in the API (e.g. `poisson_ratio`).
    pub parameter: &'static str,
    /// The offending value.
    pub value: Real,
    /// The allowed range, in words.
    pub allowed: String,
}

/// Check that `value` is finite and strictly positive.
pub(crate) fn positive(parameter: &'static str, value: Real) -> Result<Real, LawError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(LawError {
            parameter,
            value,
            allowed: "a finite number > 0".into(),
        })
    }
}

/// Check that `value` is finite and non-negative.
pub(crate) fn non_negative(parameter: &'static str, value: Real) -> Result<Real, LawError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(LawError {
            parameter,
            value,
            allowed: "a finite number >= 0".into(),
        })
    }
}

/// Check that `value` lies in `[lo, hi)`.
pub(crate) fn in_range(parameter: &'static str, value: Real, lo: Real, hi: Real) -> Result<Real, LawError> {
    if value.is_finite() && value >= lo && value < hi {
        Ok(value)
    } else {
        Err(LawError {
            parameter,
            value,
            allowed: format!("a number in [{lo}, {hi})"),
        })
    }
}
