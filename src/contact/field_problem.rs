//! A problem with one field of a spec: the path of field names that leads to it (the API
//! turns it into a JSON pointer) and what is wrong, with the value and the allowed range.

use crate::math::{Real, readable};

/// One invalid field of a spec.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldProblem {
    /// Field names from the top of the spec, e.g. `["law", "poisson_ratio"]` (empty: the
    /// whole spec).
    pub path: Vec<String>,
    /// What is wrong, in words.
    pub message: String,
}

impl FieldProblem {
    /// A problem at `path` (field names separated by `/`, e.g. `"target/diameter_m"`).
    pub fn at(path: &str, message: impl Into<String>) -> Self {
        FieldProblem {
            path: path.split('/').filter(|s| !s.is_empty()).map(String::from).collect(),
            message: message.into(),
        }
    }

    /// The problem one level down, under `field`.
    pub fn under(mut self, field: &str) -> Self {
        self.path.insert(0, field.to_string());
        self
    }
}

/// The problems of a spec, collected so that every one is reported at once.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Problems(pub Vec<FieldProblem>);

impl Problems {
    /// `value` must lie in [lo, hi] (`lo_open`: (lo, hi]); the value either way.
    pub fn range(&mut self, path: &str, value: Real, lo: Real, hi: Real, lo_open: bool) -> Real {
        let ok = value.is_finite() && value <= hi && if lo_open { value > lo } else { value >= lo };
        if !ok {
            let open = if lo_open { "(" } else { "[" };
            self.push(
                path,
                format!(
                    "{} is out of range: allowed {open}{}, {}]",
                    readable(value),
                    readable(lo),
                    readable(hi)
                ),
            );
        }
        value
    }

    /// A whole number `n` must lie in [lo, hi].
    pub fn count(&mut self, path: &str, n: usize, lo: usize, hi: usize) -> usize {
        if !(lo..=hi).contains(&n) {
            self.push(path, format!("{n} is out of range: allowed [{lo}, {hi}]"));
        }
        n
    }

    /// A problem of its own.
    pub fn push(&mut self, path: &str, message: impl Into<String>) {
        self.0.push(FieldProblem::at(path, message));
    }

    /// Ok when no problem was found.
    pub fn finish(self) -> Result<(), Vec<FieldProblem>> {
        if self.0.is_empty() { Ok(()) } else { Err(self.0) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_names_the_value_and_the_interval() {
        let mut p = Problems::default();
        p.range("target/diameter_m", 0.0, 1e-6, 10.0, true);
        p.range("angle_deg", 45.0, 0.0, 89.9, false);
        assert_eq!(p.0.len(), 1);
        assert_eq!(p.0[0].path, ["target", "diameter_m"]);
        assert_eq!(
            p.0[0].message,
            format!("0 is out of range: allowed ({}, 10]", readable(1e-6))
        );
        assert_eq!(FieldProblem::at("x", "m").under("law").path, ["law", "x"]);
    }
}
