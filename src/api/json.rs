//! The JSON body extractor: the body must be one JSON object (nothing after it, no
//! explicit `null`), and malformed JSON, wrong types and unknown fields get the same
//! problem format as invalid values, with the field as a JSON pointer and a message in
//! words (never a Rust type name).

use super::error::{ApiError, FieldError, pointer};
use super::law_parse::describe;
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::StatusCode;
use axum::http::request::Parts;
use serde::de::DeserializeOwned;
use serde_json::Value;

/// Largest request body, bytes.
pub const BODY_LIMIT: usize = 64 * 1024;

/// Largest request body of the routes that take measured curves, bytes (8 MiB).
pub const CURVE_BODY_LIMIT: usize = 8 * 1024 * 1024;

/// `Json<T>` with the app's own rejection, bodies up to `LIMIT` bytes.
pub struct ApiJson<T, const LIMIT: usize = BODY_LIMIT>(pub T);

/// JSON pointers of every explicit `null` in `v`.
fn nulls(v: &Value, at: &str, out: &mut Vec<String>) {
    match v {
        Value::Null => out.push(at.to_string()),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| nulls(x, &format!("{at}/{i}"), out)),
        Value::Object(o) => o.iter().for_each(|(k, x)| nulls(x, &format!("{at}/{k}"), out)),
        _ => {}
    }
}

/// The value at a JSON pointer, for messages.
fn at<'a>(v: &'a Value, ptr: &str) -> Option<&'a Value> {
    if ptr.is_empty() { Some(v) } else { v.pointer(ptr) }
}

/// serde's message about `value` rewritten for people.
pub fn plain(message: &str, value: Option<&Value>) -> String {
    let got = value.map(describe).unwrap_or_else(|| "something else".into());
    if let Some(rest) = message.strip_prefix("unknown field `") {
        let (_, expected) = rest.split_once("expected ").unwrap_or(("", ""));
        let expected = expected.replace("one of ", "").replace('`', "");
        return format!("is not a field here; the fields are: {expected}");
    }
    if let Some(rest) = message.strip_prefix("missing field `") {
        let name = rest.split('`').next().unwrap_or("");
        return format!("{name} is required");
    }
    if message.starts_with("invalid type") || message.starts_with("invalid value") {
        let expected = message.rsplit("expected ").next().unwrap_or("");
        let wanted = if expected.contains("f64") || expected.contains("f32") {
            "a number".to_string()
        } else if expected.contains("usize")
            || expected.contains("u64")
            || expected.contains("u32")
            || expected.contains("integer")
        {
            "a whole number ≥ 0".to_string()
        } else if expected.contains("bool") {
            "true or false".to_string()
        } else if expected.contains("string") {
            "a string".to_string()
        } else if expected.contains("sequence") {
            "a list".to_string()
        } else if expected.contains("struct") || expected.contains("map") {
            "an object".to_string()
        } else {
            "a value of another type".to_string()
        };
        return format!("must be {wanted}, got {got}");
    }
    if message.starts_with("number out of range") {
        return "is not a finite number; allowed: finite numbers".into();
    }
    message.replace('`', "\"")
}

impl<S: Send + Sync, T: DeserializeOwned, const LIMIT: usize> FromRequest<S> for ApiJson<T, LIMIT> {
    type Rejection = ApiError;

    async fn from_request(req: Request, _state: &S) -> Result<Self, ApiError> {
        let ct = req
            .headers()
            .get(axum::http::header::CONTENT_TYPE)
            .and_then(|v| v.to_str().ok())
            .unwrap_or("");
        if !ct.starts_with("application/json") {
            return Err(ApiError::new(
                StatusCode::UNSUPPORTED_MEDIA_TYPE,
                "Unsupported media type",
                format!("send the body as application/json (got {ct:?})"),
            ));
        }
        let bytes = axum::body::to_bytes(req.into_body(), LIMIT).await.map_err(|_| {
            ApiError::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                "Body too large",
                format!("the request body exceeds {LIMIT} bytes ({} KiB)", LIMIT / 1024),
            )
        })?;
        // A number beyond the range of doubles (1e999): name its field.
        if let Err(e) = serde_json::from_slice::<Value>(&bytes)
            && e.to_string().starts_with("number out of range")
        {
            let de = &mut serde_json::Deserializer::from_slice(&bytes);
            let path = match serde_path_to_error::deserialize::<_, T>(de) {
                Err(e) => pointer(&e.path().to_string()),
                Ok(_) => String::new(),
            };
            return Err(ApiError::field(
                path,
                format!(
                    "is not a finite number (line {}, column {}); allowed: finite numbers",
                    e.line(),
                    e.column()
                ),
            ));
        }
        // One JSON value and nothing after it.
        let value: Value = serde_json::from_slice(&bytes).map_err(|e| {
            let message = if e.is_eof() {
                "the body ends before the JSON is complete".to_string()
            } else if e.to_string().starts_with("trailing characters") {
                format!(
                    "there is more after the JSON object (line {}, column {}); send one object",
                    e.line(),
                    e.column()
                )
            } else if e.to_string().starts_with("number out of range") {
                format!("a number is not finite (line {}, column {})", e.line(), e.column())
            } else {
                format!(
                    "the body is not valid JSON: {} (line {}, column {})",
                    e.to_string().split(" at line").next().unwrap_or(""),
                    e.line(),
                    e.column()
                )
            };
            ApiError {
                status: 400,
                title: "Malformed JSON".into(),
                detail: message.clone(),
                errors: vec![FieldError {
                    field: String::new(),
                    message,
                }],
                retry_after: None,
            }
        })?;
        if !value.is_object() {
            return Err(ApiError::field(
                "",
                format!("the body must be a JSON object, got {}", describe(&value)),
            ));
        }
        let mut null_fields = Vec::new();
        nulls(&value, "", &mut null_fields);
        if !null_fields.is_empty() {
            return Err(ApiError::invalid(
                null_fields
                    .into_iter()
                    .map(|field| FieldError {
                        field,
                        message: "null is not a value; leave the field out to use its default".into(),
                    })
                    .collect(),
            ));
        }
        let mut value = value;
        whole_numbers(&mut value);
        typed(&value).map(ApiJson)
    }
}

/// Writes every number with a zero fraction (`5.0`, `1e3`) as the whole number it is, so
/// that a count sent as `5.0` counts 5: JSON (and JSON Schema's `integer`) make no
/// difference between them. Magnitudes beyond 2^53 stay as they are.
pub fn whole_numbers(v: &mut Value) {
    match v {
        Value::Number(n) if !n.is_i64() && !n.is_u64() => {
            if let Some(x) = n.as_f64()
                && x.fract() == 0.0
                && x.abs() <= 9_007_199_254_740_992.0
            {
                *v = if x < 0.0 {
                    Value::from(x as i64)
                } else {
                    Value::from(x as u64)
                };
            }
        }
        Value::Array(a) => a.iter_mut().for_each(whole_numbers),
        Value::Object(o) => o.values_mut().for_each(whole_numbers),
        _ => {}
    }
}

/// Deserialize a checked JSON object into `T`, the first problem as a field error.
pub fn typed<T: DeserializeOwned>(value: &Value) -> Result<T, ApiError> {
    match serde_path_to_error::deserialize::<_, T>(value) {
        Ok(v) => Ok(v),
        Err(e) => {
            let path = e.path().to_string();
            let inner = e.into_inner().to_string();
            // serde reports an unknown or missing field at its parent: point at the field.
            let named = inner
                .strip_prefix("unknown field `")
                .or_else(|| inner.strip_prefix("missing field `"))
                .and_then(|r| r.split_once('`'))
                .map(|(name, _)| name.to_string());
            let field = match &named {
                Some(name) if path.ends_with(name.as_str()) => pointer(&path),
                Some(name) => format!("{}/{name}", pointer(&path)),
                None => pointer(&path),
            };
            let shown = at(value, &field);
            let message = if inner.starts_with("missing field") {
                "is required".to_string()
            } else {
                plain(&inner, shown)
            };
            Err(ApiError::field(field, message))
        }
    }
}

/// A body that extends another route's request: the keys `own` go to `A`, the rest to
/// `B` (each with unknown fields refused; serde's flatten cannot refuse them).
pub fn split_body<A: DeserializeOwned, B: DeserializeOwned>(value: &Value, own: &[&str]) -> Result<(A, B), ApiError> {
    let mut rest = value.as_object().cloned().unwrap_or_default();
    let mut mine = serde_json::Map::new();
    for k in own {
        if let Some(v) = rest.remove(*k) {
            mine.insert((*k).to_string(), v);
        }
    }
    Ok((typed(&Value::Object(mine))?, typed(&Value::Object(rest))?))
}

/// Query parameters with the app's own rejection (problem+json, the parameter named).
pub struct ApiQuery<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequestParts<S> for ApiQuery<T> {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, _state: &S) -> Result<Self, ApiError> {
        let query = parts.uri.query().unwrap_or("");
        let pairs: Vec<(String, String)> = query
            .split('&')
            .filter(|p| !p.is_empty())
            .map(|p| {
                let (k, v) = p.split_once('=').unwrap_or((p, ""));
                (k.to_string(), v.to_string())
            })
            .collect();
        let mut map = serde_json::Map::new();
        for (k, v) in pairs {
            if map.contains_key(&k) {
                return Err(ApiError::field(
                    format!("/{k}"),
                    format!("the query parameter {k:?} is given more than once; give it once"),
                ));
            }
            map.insert(k, Value::String(v));
        }
        let value = Value::Object(map);
        serde_path_to_error::deserialize::<_, T>(&value)
            .map(ApiQuery)
            .map_err(|e| {
                let inner = e.into_inner().to_string();
                let field = inner
                    .strip_prefix("unknown field `")
                    .and_then(|r| r.split_once('`'))
                    .map(|(n, _)| format!("/{n}"))
                    .unwrap_or_default();
                ApiError::field(field, format!("query: {}", plain(&inner, None)))
            })
    }
}
