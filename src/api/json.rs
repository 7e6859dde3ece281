//! The JSON body extractor: the body must be sent as `application/json` (or `+json`),
//! without a `Content-Encoding`, within the route's limit (checked while it streams); it
//! must be one JSON object (nothing after it, no key twice, no explicit `null`) and is
//! deserialized straight into the route's request type. Malformed JSON, wrong types and unknown fields get the same
//! problem format as invalid values, with the field as a JSON pointer and a message in
//! words (never a Rust type name).

use super::body::{essence, identity_encoding, is_json, read_limited, unsupported};
use super::error::{ApiError, FieldError, pointer};
use super::json_check::{Shape, check, segment};
use crate::split_fields::{Filtered, Keys, field_names};
use axum::extract::{FromRequest, FromRequestParts, Request};
use axum::http::request::Parts;
use serde::de::{DeserializeOwned, IgnoredAny};
use serde_json::Value;
use std::collections::BTreeMap;

/// Largest request body, bytes.
pub const BODY_LIMIT: usize = 64 * 1024;

/// Largest request body of the routes that take measured curves, bytes (8 MiB).
pub const CURVE_BODY_LIMIT: usize = 8 * 1024 * 1024;

/// `Json<T>` with the app's own rejection, bodies up to `LIMIT` bytes.
pub struct ApiJson<T, const LIMIT: usize = BODY_LIMIT>(pub T);

/// The value serde found instead of the expected one, in words, from its message
/// (`invalid type: string "fast", expected f64`).
fn unexpected_in(message: &str) -> Option<String> {
    let rest = message
        .strip_prefix("invalid type: ")
        .or_else(|| message.strip_prefix("invalid value: "))?;
    let (found, _) = rest.rsplit_once(", expected ")?;
    let bare = |s: &str| s.trim_matches('`').to_string();
    Some(if let Some(s) = found.strip_prefix("string ") {
        format!("the string {s}")
    } else if let Some(n) = found
        .strip_prefix("integer ")
        .or_else(|| found.strip_prefix("floating point "))
    {
        format!("the number {}", bare(n))
    } else if let Some(b) = found.strip_prefix("boolean ") {
        format!("the boolean {}", bare(b))
    } else {
        match found {
            "sequence" => "a list".into(),
            "map" => "an object".into(),
            "null" | "unit value" | "unit" => "null".into(),
            _ => "something else".into(),
        }
    })
}

/// serde's message rewritten for people; `got` is the value found, in words.
pub fn plain(message: &str, got: Option<String>) -> String {
    let got = got
        .or_else(|| unexpected_in(message))
        .unwrap_or_else(|| "something else".into());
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
        } else if (expected.starts_with("an ") || expected.starts_with("\"")) && !expected.contains("::") {
            // a field of several shapes states them in words (drop_fields)
            expected.to_string()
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

/// The bytes of a JSON body (media type, encoding and the route's limit checked).
async fn json_bytes(req: Request, limit: usize) -> Result<axum::body::Bytes, ApiError> {
    let (parts, body) = req.into_parts();
    identity_encoding(&parts.headers)?;
    if !is_json(&essence(&parts.headers)) {
        return Err(unsupported(&parts.headers, "application/json"));
    }
    read_limited(&parts.headers, body, limit).await
}

impl<S: Send + Sync, T: DeserializeOwned, const LIMIT: usize> FromRequest<S> for ApiJson<T, LIMIT> {
    type Rejection = ApiError;

    async fn from_request(req: Request, _state: &S) -> Result<Self, ApiError> {
        parse(&json_bytes(req, LIMIT).await?).map(ApiJson)
    }
}

/// A body that extends another route's request: the fields of `A` go to `A`, the rest to
/// `B` (which refuses the ones it does not know), each read straight from the bytes
/// (`split_fields`, no tree); with the body's top-level keys.
pub struct ApiSplit<A, B>(pub A, pub B, pub Vec<String>);

impl<S: Send + Sync, A: DeserializeOwned, B: DeserializeOwned> FromRequest<S> for ApiSplit<A, B> {
    type Rejection = ApiError;

    async fn from_request(req: Request, _state: &S) -> Result<Self, ApiError> {
        let bytes = json_bytes(req, BODY_LIMIT).await?;
        check(&bytes).map_err(shape_problem)?;
        let own = field_names::<A>();
        let keys: BTreeMap<String, IgnoredAny> = read(&bytes, Keys::Except(&[]))?;
        Ok(ApiSplit(
            read(&bytes, Keys::Only(own))?,
            read(&bytes, Keys::Except(own))?,
            keys.into_keys().collect(),
        ))
    }
}

/// A JSON body read strictly (see `json_check`) and deserialized straight into `T`.
pub fn parse<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, ApiError> {
    check(bytes).map_err(shape_problem)?;
    read(bytes, Keys::Except(&[]))
}

/// `T` from the keys `keys` keeps of a checked body. A count sent as `5.0` is the whole
/// number 5 in JSON (and JSON Schema's `integer`): such a body is read again with its
/// whole numbers written as integers (a copy of the bytes, no tree).
fn read<T: DeserializeOwned>(bytes: &[u8], keys: Keys) -> Result<T, ApiError> {
    let pass = |bytes: &[u8]| {
        let mut de = serde_json::Deserializer::from_slice(bytes);
        let mut track = serde_path_to_error::Track::new();
        let inner = serde_path_to_error::Deserializer::new(&mut de, &mut track);
        T::deserialize(Filtered { inner, keys }).map_err(|e| (track.path().to_string(), e.to_string()))
    };
    let failed = match pass(bytes) {
        Err((_, inner)) if inner.starts_with("invalid type: floating point") => pass(&whole_numbers_in(bytes)),
        other => other,
    };
    failed.map_err(|(path, inner)| {
        let inner = inner.split(" at line ").next().unwrap_or("");
        field_problem(&path, inner)
    })
}

/// The bytes of a JSON text with every number written with a fraction or an exponent
/// that is whole (`5.0`, `1e3`) written as that integer (from −2^63 to below 2^64: the
/// counts and seeds of the requests; every double beyond 2^53 is whole).
fn whole_numbers_in(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(bytes.len());
    let (mut i, mut in_string) = (0, false);
    while i < bytes.len() {
        let b = bytes[i];
        let number = !in_string && (b == b'-' || b.is_ascii_digit());
        let end = if number {
            let len = bytes[i..]
                .iter()
                .position(|c| !matches!(c, b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E'));
            len.map_or(bytes.len(), |n| i + n)
        } else {
            i + if in_string && b == b'\\' { 2 } else { 1 }
        };
        let token = &bytes[i..end.min(bytes.len())];
        let whole = std::str::from_utf8(token)
            .ok()
            .and_then(|t| t.parse::<f64>().ok())
            .filter(|x| {
                token.iter().any(|c| matches!(c, b'.' | b'e' | b'E'))
                    && x.fract() == 0.0
                    && (-(2f64.powi(63))..2f64.powi(64)).contains(x)
            });
        match whole {
            Some(x) if number && x < 0.0 => out.extend_from_slice((x as i64).to_string().as_bytes()),
            Some(x) if number => out.extend_from_slice((x as u64).to_string().as_bytes()),
            _ => out.extend_from_slice(token),
        }
        if b == b'"' {
            in_string = !in_string;
        }
        i = end;
    }
    out
}

/// 400 for a body that is not JSON.
fn malformed(message: String) -> ApiError {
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
}

/// The problem answer of a body's JSON shape.
fn shape_problem(shape: Shape) -> ApiError {
    match shape {
        Shape::Truncated => malformed("the body ends before the JSON is complete".into()),
        Shape::Trailing(l, c) => malformed(format!(
            "there is more after the JSON object (line {l}, column {c}); send one object"
        )),
        Shape::Malformed(m, l, c) => malformed(format!(
            "the body is not valid JSON: {} (line {l}, column {c})",
            m.replace('`', "\"")
        )),
        Shape::NotObject(kind) => ApiError::field("", format!("the body must be a JSON object, got {kind}")),
        Shape::Duplicate(p) => ApiError::field(
            p,
            "is given twice in the same object; give each field once (JSON keys must be unique)",
        ),
        Shape::Nulls(ps) => ApiError::invalid(
            ps.into_iter()
                .map(|field| FieldError {
                    field,
                    message: "null is not a value; leave the field out to use its default".into(),
                })
                .collect(),
        ),
        Shape::NotFinite(p, l, c) => ApiError::field(
            p,
            format!("is not a finite number (line {l}, column {c}); allowed: finite numbers"),
        ),
    }
}

/// A deserialization error at serde path `path` as a field problem.
fn field_problem(path: &str, inner: &str) -> ApiError {
    // serde reports an unknown or missing field at its parent: point at the field.
    let named = inner
        .strip_prefix("unknown field `")
        .or_else(|| inner.strip_prefix("missing field `"))
        .and_then(|r| r.split_once('`'))
        .map(|(name, _)| name.to_string());
    let field = match &named {
        Some(name) if path.ends_with(name.as_str()) => pointer(path),
        Some(name) => format!("{}/{}", pointer(path), segment(name)),
        None => pointer(path),
    };
    let message = if inner.starts_with("missing field") {
        "is required".to_string()
    } else {
        plain(inner, None)
    };
    ApiError::field(field, message)
}

/// Deserialize a JSON object built in memory (a multipart body's settings) into `T`,
/// read as a body is (`read`), the first problem as a field error.
pub fn typed<T: DeserializeOwned>(value: &Value) -> Result<T, ApiError> {
    read(&serde_json::to_vec(value).unwrap_or_default(), Keys::Except(&[]))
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
