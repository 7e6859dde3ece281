//! Helpers of the HTTP tests: one request through the real router, and a value checked
//! against a schema of openapi.yaml.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use granulab::api::app;
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

/// openapi.yaml parsed.
pub fn spec() -> Value {
    serde_yaml_ng::from_str(include_str!("../../openapi.yaml")).expect("openapi.yaml parses")
}

/// Validate `value` against `#/components/schemas/{name}` of the spec.
pub fn assert_schema(name: &str, value: &Value) {
    let schema = json!({"$ref": format!("#/components/schemas/{name}"), "components": spec()["components"]});
    let validator = jsonschema::validator_for(&schema).expect("schema compiles");
    let errors: Vec<String> = validator
        .iter_errors(value)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect();
    assert!(errors.is_empty(), "{name}: {errors:#?}");
}

/// One request through the router: status, content type, body.
pub async fn send(req: Request<Body>) -> (StatusCode, String, Vec<u8>) {
    let resp = app().oneshot(req).await.unwrap();
    let status = resp.status();
    let ct = resp
        .headers()
        .get(header::CONTENT_TYPE)
        .map(|v| v.to_str().unwrap().to_string())
        .unwrap_or_default();
    let body = resp.into_body().collect().await.unwrap().to_bytes().to_vec();
    (status, ct, body)
}

/// POST a JSON body with an `Accept` header.
pub async fn post_json(path: &str, body: &str, accept: &str) -> (StatusCode, String, Vec<u8>) {
    send(
        Request::post(path)
            .header(header::CONTENT_TYPE, "application/json")
            .header(header::ACCEPT, accept)
            .body(Body::from(body.to_string()))
            .unwrap(),
    )
    .await
}

/// The JSON pointers of a problem's field errors.
pub fn error_fields(problem: &Value) -> Vec<&str> {
    problem["errors"]
        .as_array()
        .map(|a| a.iter().filter_map(|e| e["field"].as_str()).collect())
        .unwrap_or_default()
}
