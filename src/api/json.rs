//! The JSON body extractor: malformed JSON, wrong types and unknown fields get the same
//! problem format as invalid values, with the field as a JSON pointer.

use super::error::{ApiError, FieldError, pointer};
use axum::extract::{FromRequest, Request};
use axum::http::StatusCode;
use serde::de::DeserializeOwned;

/// Largest request body, bytes.
pub const BODY_LIMIT: usize = 64 * 1024;

/// `Json<T>` with the app's own rejection.
pub struct ApiJson<T>(pub T);

impl<S: Send + Sync, T: DeserializeOwned> FromRequest<S> for ApiJson<T> {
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
                format!("send the body as application/json (got {:?})", ct),
            ));
        }
        let bytes = axum::body::to_bytes(req.into_body(), BODY_LIMIT).await.map_err(|_| {
            ApiError::new(
                StatusCode::PAYLOAD_TOO_LARGE,
                "Body too large",
                format!("the request body exceeds {BODY_LIMIT} bytes"),
            )
        })?;
        let de = &mut serde_json::Deserializer::from_slice(&bytes);
        match serde_path_to_error::deserialize::<_, T>(de) {
            Ok(v) => Ok(ApiJson(v)),
            Err(e) => {
                let path = e.path().to_string();
                let inner = e.into_inner();
                if inner.to_string().starts_with("number out of range") {
                    Err(ApiError::field(
                        pointer(&path),
                        format!("is not a finite number ({inner}); allowed: finite numbers"),
                    ))
                } else if inner.is_syntax() || inner.is_eof() {
                    Err(ApiError {
                        status: 400,
                        title: "Malformed JSON".into(),
                        detail: format!("the body is not valid JSON: {inner}"),
                        errors: vec![FieldError {
                            field: String::new(),
                            message: inner.to_string(),
                        }],
                        retry_after: None,
                    })
                } else {
                    let message = inner.to_string();
                    // serde reports an unknown field at its parent: point at the field.
                    let field = match message.strip_prefix("unknown field `").and_then(|r| r.split_once('`')) {
                        Some((name, _)) if path.ends_with(name) => pointer(&path),
                        Some((name, _)) => format!("{}/{name}", pointer(&path)),
                        None => pointer(&path),
                    };
                    Err(ApiError::field(field, message))
                }
            }
        }
    }
}
