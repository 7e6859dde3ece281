//! One error format for every route: `application/problem+json` (RFC 9457) with the
//! offending fields as JSON pointers.

use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{IntoResponse, Response};
use serde::Serialize;

/// One invalid field.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldError {
    /// JSON pointer to the field, e.g. `/law/poisson_ratio` (empty for the whole body).
    pub field: String,
    /// What is wrong: the value and the allowed range.
    pub message: String,
}

impl From<crate::contact::field_problem::FieldProblem> for FieldError {
    /// The core's path of field names as a JSON pointer.
    fn from(p: crate::contact::field_problem::FieldProblem) -> Self {
        FieldError {
            field: p.path.iter().map(|f| format!("/{f}")).collect(),
            message: p.message,
        }
    }
}

/// A problem report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ApiError {
    /// HTTP status code.
    pub status: u16,
    /// Short summary.
    pub title: String,
    /// Human-readable explanation.
    pub detail: String,
    /// Field errors.
    pub errors: Vec<FieldError>,
    /// Seconds for a `Retry-After` header (busy answers).
    #[serde(skip)]
    pub retry_after: Option<u64>,
}

impl ApiError {
    /// A problem with a status, title and detail.
    pub fn new(status: StatusCode, title: &str, detail: impl Into<String>) -> Self {
        ApiError {
            status: status.as_u16(),
            title: title.into(),
            detail: detail.into(),
            errors: Vec::new(),
            retry_after: None,
        }
    }

    /// 422: invalid values, one or more fields.
    pub fn invalid(errors: Vec<FieldError>) -> Self {
        let detail = errors
            .iter()
            .map(|e| format!("{}: {}", e.field, e.message))
            .collect::<Vec<_>>()
            .join("; ");
        ApiError {
            status: 422,
            title: "Invalid request".into(),
            detail,
            errors,
            retry_after: None,
        }
    }

    /// 422 for one field.
    pub fn field(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::invalid(vec![FieldError {
            field: field.into(),
            message: message.into(),
        }])
    }

    /// 422 for the problems of a spec.
    pub fn problems(ps: Vec<crate::contact::field_problem::FieldProblem>) -> Self {
        Self::invalid(ps.into_iter().map(FieldError::from).collect())
    }

    /// 404 for an unknown resource.
    pub fn not_found(detail: impl Into<String>) -> Self {
        Self::new(StatusCode::NOT_FOUND, "Not found", detail)
    }
}

/// Most characters of the user's input an answer repeats, per quoted value or name.
pub const EXCERPT_CHARS: usize = 80;

/// Longest message of an answer, characters (a guard: messages are far shorter).
const MESSAGE_CHARS: usize = 2000;

/// A user's text as a short, escaped excerpt: the text quoted if it is short, else its
/// first 80 characters and its length.
pub fn excerpt(s: &str) -> String {
    let n = s.chars().count();
    if n <= EXCERPT_CHARS {
        return format!("{s:?}");
    }
    let head: String = s.chars().take(EXCERPT_CHARS).collect();
    format!("{head:?}… ({n} characters)")
}

/// Every quoted value of a message (`"…"`, escaped) and every word longer than 80
/// characters cut to an excerpt, and the message itself to 2000 characters: no answer echoes a large input.
pub fn shorten(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4 * MESSAGE_CHARS));
    let mut chars = message.chars();
    while let Some(c) = chars.next() {
        out.push(c);
        if c != '"' {
            continue;
        }
        let (mut inner, mut escaped, mut closed) = (Vec::new(), false, false);
        for d in chars.by_ref() {
            if d == '"' && !escaped {
                closed = true;
                break;
            }
            escaped = d == '\\' && !escaped;
            inner.push(d);
        }
        if inner.len() > EXCERPT_CHARS {
            let mut head: Vec<char> = inner[..EXCERPT_CHARS].to_vec();
            // never end inside an escape
            while head.iter().rev().take_while(|c| **c == '\\').count() % 2 == 1 {
                head.pop();
            }
            out.extend(head);
            out.push_str(&format!("…\" ({} characters)", inner.len()));
        } else {
            out.extend(inner);
            if closed {
                out.push('"');
            }
        }
    }
    // a long unquoted word (a field name in a pointer) likewise
    if out.split(' ').any(|w| w.chars().count() > EXCERPT_CHARS + 30) {
        out = out.split(' ').map(cut_word).collect::<Vec<_>>().join(" ");
    }
    if out.chars().count() > MESSAGE_CHARS {
        out = out.chars().take(MESSAGE_CHARS).collect::<String>() + "… (message shortened)";
    }
    out
}

/// A word over 80 characters cut (quoted excerpts, at most 80 characters and their
/// length, pass).
fn cut_word(w: &str) -> String {
    let n = w.chars().count();
    if n <= EXCERPT_CHARS + 30 {
        return w.to_string();
    }
    format!("{}…({n} characters)", w.chars().take(EXCERPT_CHARS).collect::<String>())
}

/// A JSON pointer with each segment longer than 80 characters cut (a pointer names a
/// field; it never repeats a megabyte of field name).
fn shorten_pointer(p: &str) -> String {
    if p.len() <= EXCERPT_CHARS {
        return p.to_string();
    }
    p.split('/')
        .map(|seg| {
            let n = seg.chars().count();
            if n > EXCERPT_CHARS {
                format!(
                    "{}…({n} characters)",
                    seg.chars().take(EXCERPT_CHARS).collect::<String>()
                )
            } else {
                seg.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("/")
}

impl IntoResponse for ApiError {
    fn into_response(mut self) -> Response {
        self.detail = shorten(&self.detail);
        for e in &mut self.errors {
            e.field = shorten_pointer(&e.field);
            e.message = shorten(&e.message);
        }
        let status = StatusCode::from_u16(self.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
        let body = serde_json::to_vec(&self).unwrap_or_else(|_| b"{\"status\":500}".to_vec());
        let mut r = (status, body).into_response();
        r.headers_mut().insert(
            header::CONTENT_TYPE,
            HeaderValue::from_static("application/problem+json"),
        );
        if let Some(s) = self.retry_after {
            r.headers_mut().insert(header::RETRY_AFTER, HeaderValue::from(s));
        }
        r
    }
}

/// Convert a serde path (`law.poisson_ratio`, `solver.methods[2]`) into a JSON pointer.
pub fn pointer(path: &str) -> String {
    if path.is_empty() || path == "." {
        return String::new();
    }
    let mut out = String::new();
    for part in path.split('.') {
        let (name, rest) = part.split_once('[').map_or((part, ""), |(a, b)| (a, b));
        if !name.is_empty() {
            out.push('/');
            out.push_str(name);
        }
        for idx in rest.split('[') {
            let idx = idx.trim_end_matches(']');
            if !idx.is_empty() {
                out.push('/');
                out.push_str(idx);
            }
        }
    }
    out
}
