//! Range checks that name the field, the value and the allowed range.

use super::error::FieldError;
use crate::math::readable;

/// Collects field errors.
#[derive(Default)]
pub struct Checker {
    /// Errors so far.
    pub errors: Vec<FieldError>,
}

impl Checker {
    /// `value` must lie in [lo, hi] (`lo_open`: (lo, hi]).
    pub fn range(&mut self, field: &str, value: f64, lo: f64, hi: f64, lo_open: bool) -> f64 {
        let ok = value.is_finite() && value <= hi && if lo_open { value > lo } else { value >= lo };
        if !ok {
            let open = if lo_open { "(" } else { "[" };
            self.errors.push(FieldError {
                field: field.into(),
                message: format!(
                    "{} is out of range: allowed {open}{}, {}]",
                    readable(value),
                    readable(lo),
                    readable(hi)
                ),
            });
        }
        value
    }

    /// An error of its own.
    pub fn push(&mut self, field: &str, message: impl Into<String>) {
        self.errors.push(FieldError {
            field: field.into(),
            message: message.into(),
        });
    }

    /// Ok when no error was found.
    pub fn finish(self) -> Result<(), Vec<FieldError>> {
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(self.errors)
        }
    }
}
