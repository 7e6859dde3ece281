//! The `law` object of a request, read against the core's law table: every problem is
//! reported at once, each with the exact JSON pointer, the value and the allowed range.

use super::error::FieldError;
use super::spelling::respelled;
use crate::contact::law_table::{self, LawParams, ParamKind, ParamValue};
use crate::math::readable;
use serde_json::Value;

/// Read a `law` object at `pointer` (e.g. `/law`).
pub fn parse_law(v: &Value, pointer: &str) -> Result<LawParams, Vec<FieldError>> {
    let err = |field: String, message: String| FieldError { field, message };
    let Value::Object(map) = v else {
        return Err(vec![err(
            pointer.into(),
            format!(
                "must be an object with a \"type\" (one of {}) and that law's parameters",
                law_table::names().join(", ")
            ),
        )]);
    };
    let law = match map.get("type") {
        None => {
            return Err(vec![err(
                format!("{pointer}/type"),
                format!("is required: one of {}", law_table::names().join(", ")),
            )]);
        }
        Some(Value::String(t)) => match law_table::law(t) {
            Some(l) => l,
            None => {
                return Err(vec![err(
                    format!("{pointer}/type"),
                    respelled(t, law_table::names())
                        .unwrap_or_else(|| format!("{t:?} is not a law; known: {}", law_table::names().join(", "))),
                )]);
            }
        },
        Some(other) => {
            return Err(vec![err(
                format!("{pointer}/type"),
                format!("must be a law name (a string), got {}", describe(other)),
            )]);
        }
    };
    let mut params = LawParams::named(law);
    let mut errors = Vec::new();
    for (key, value) in map {
        if key == "type" {
            continue;
        }
        let field = format!("{pointer}/{key}");
        let Some(spec) = law.param(key) else {
            let known: Vec<_> = law.params.iter().map(|p| p.name).collect();
            errors.push(err(
                field,
                format!(
                    "is not a parameter of the {} law; its parameters: {}",
                    law.name,
                    if known.is_empty() {
                        "none".to_string()
                    } else {
                        known.join(", ")
                    }
                ),
            ));
            continue;
        };
        match (spec.kind, value) {
            (_, Value::Null) => errors.push(err(
                field,
                format!(
                    "null is not a value; leave the field out to use its default ({})",
                    spec.default
                ),
            )),
            (
                ParamKind::Number {
                    min,
                    max,
                    min_open,
                    max_open,
                },
                Value::Number(n),
            ) => {
                let x = n.as_f64().unwrap_or(f64::NAN);
                let ok = x.is_finite()
                    && (if max_open { x < max } else { x <= max })
                    && if min_open { x > min } else { x >= min };
                if ok {
                    params = params.with(spec.name, ParamValue::Number(x));
                } else {
                    let unit = if spec.unit == "1" {
                        String::new()
                    } else {
                        format!(" {}", spec.unit)
                    };
                    errors.push(err(
                        field,
                        format!(
                            "{}{unit} is out of range: allowed {}{}, {}{}{unit}",
                            readable(x),
                            if min_open { "(" } else { "[" },
                            readable(min),
                            readable(max),
                            if max_open { ")" } else { "]" },
                        ),
                    ));
                }
            }
            (ParamKind::Number { .. }, other) => errors.push(err(
                field,
                format!("must be a number in {}, got {}", spec.unit, describe(other)),
            )),
            (ParamKind::Choice(allowed), Value::String(s)) => match allowed.iter().find(|a| **a == s) {
                Some(a) => params = params.with(spec.name, ParamValue::Choice(a)),
                None => errors.push(err(
                    field,
                    respelled(s, allowed.iter().copied())
                        .unwrap_or_else(|| format!("{s:?} is not allowed; one of {}", allowed.join(", "))),
                )),
            },
            (ParamKind::Choice(allowed), other) => errors.push(err(
                field,
                format!(
                    "must be one of {} (a string), got {}",
                    allowed.join(", "),
                    describe(other)
                ),
            )),
        }
    }
    if errors.is_empty() { Ok(params) } else { Err(errors) }
}

/// A JSON value in words, for messages.
pub fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("the boolean {b}"),
        Value::Number(n) => format!("the number {n}"),
        Value::String(s) => format!("the string {}", super::error::excerpt(s)),
        Value::Array(_) => "a list".into(),
        Value::Object(_) => "an object".into(),
    }
}
