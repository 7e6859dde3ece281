//! The web page and the OpenAPI document, built into the binary.

use super::error::ApiError;
use axum::extract::Path;
use axum::http::{HeaderValue, header};
use axum::response::{IntoResponse, Response};

/// The OpenAPI 3.1 document.
pub const OPENAPI_YAML: &str = include_str!("../../openapi.yaml");

const FILES: [(&str, &str, &str); 3] = [
    (
        "index.html",
        "text/html; charset=utf-8",
        include_str!("../../static/index.html"),
    ),
    (
        "app.js",
        "text/javascript; charset=utf-8",
        include_str!("../../static/app.js"),
    ),
    (
        "style.css",
        "text/css; charset=utf-8",
        include_str!("../../static/style.css"),
    ),
];

fn serve(name: &str) -> Option<Response> {
    FILES.iter().find(|f| f.0 == name).map(|(_, mime, body)| {
        let mut r = (*body).into_response();
        r.headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static(mime));
        r
    })
}

/// `GET /`.
pub async fn index() -> Response {
    serve("index.html").expect("index.html is built in")
}

/// `GET /static/{file}`.
pub async fn file(Path(name): Path<String>) -> Result<Response, ApiError> {
    serve(&name).ok_or_else(|| ApiError::not_found(format!("no static file {name:?}")))
}

/// `GET /openapi.yaml`.
pub async fn openapi() -> Response {
    let mut r = OPENAPI_YAML.into_response();
    r.headers_mut()
        .insert(header::CONTENT_TYPE, HeaderValue::from_static("application/yaml"));
    r
}

/// `GET /healthz`.
pub async fn healthz() -> axum::Json<serde_json::Value> {
    axum::Json(serde_json::json!({"status": "ok", "version": env!("CARGO_PKG_VERSION")}))
}
