//! Request bodies read strictly and answered briefly (issue 18, defects 3 and 6):
//! duplicate keys, media types, content encodings, and errors that never echo more than
//! a short excerpt of the input — through the real router.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use serde_json::Value;

mod common;
use common::http::{error_fields, send};

const IMPACT: &str = "/api/v1/impact";

async fn post(path: &str, ct: &str, encoding: Option<&str>, body: Vec<u8>) -> (StatusCode, String, Value, usize) {
    let mut req = Request::post(path).header(header::CONTENT_TYPE, ct);
    if let Some(e) = encoding {
        req = req.header(header::CONTENT_ENCODING, e);
    }
    let (status, ct, bytes) = send(req.body(Body::from(body)).unwrap()).await;
    let v = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
    (status, ct, v, bytes.len())
}

#[tokio::test]
async fn a_key_given_twice_is_refused_at_its_pointer() {
    let body = br#"{"material": "gamma-alumina", "velocity_m_per_s": 1, "velocity_m_per_s": 5}"#;
    let (s, ct, v, _) = post(IMPACT, "application/json", None, body.to_vec()).await;
    assert_eq!(
        (s, ct.as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, "application/problem+json")
    );
    assert_eq!(error_fields(&v), ["/velocity_m_per_s"], "{v}");
    assert!(v["errors"][0]["message"].as_str().unwrap().contains("twice"), "{v}");
    // nested, and the same key in two different objects is fine
    let body = br#"{"material": "gamma-alumina", "law": {"type": "hertz", "type": "hertz"}}"#;
    let (s, _, v, _) = post(IMPACT, "application/json", None, body.to_vec()).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(error_fields(&v), ["/law/type"], "{v}");
    let body = br#"{"material": "gamma-alumina", "target": {"poisson_ratio": 0.3, "youngs_modulus_pa": 2e11}, "law": {"type": "hertz", "poisson_ratio": 0.25, "youngs_modulus_pa": 1e10}}"#;
    let (s, _, v, _) = post(IMPACT, "application/json", None, body.to_vec()).await;
    assert_eq!(s, StatusCode::OK, "{v}");
}

#[tokio::test]
async fn only_json_media_types_are_json() {
    let body = br#"{"material": "gamma-alumina"}"#.to_vec();
    for ct in [
        "application/jsonx",
        "application/json-seq",
        "text/json",
        "application/+json",
        "multipart/form-data",
    ] {
        let (s, pct, v, _) = post(IMPACT, ct, None, body.clone()).await;
        assert_eq!(
            (s, pct.as_str()),
            (StatusCode::UNSUPPORTED_MEDIA_TYPE, "application/problem+json"),
            "{ct}: {v}"
        );
        assert!(v["detail"].as_str().unwrap().contains(ct), "{v}");
    }
    for ct in [
        "application/json",
        "application/json; charset=utf-8",
        "Application/JSON",
        "application/vnd.granulab+json",
    ] {
        let (s, _, v, _) = post(IMPACT, ct, None, body.clone()).await;
        assert_eq!(s, StatusCode::OK, "{ct}: {v}");
        assert!(v["restitution"].is_f64(), "{v}");
    }
}

#[tokio::test]
async fn a_content_encoding_the_server_does_not_decode_is_415() {
    // a gzip stream of `{}` would be read as garbage before; now the encoding is named
    let gz = vec![
        0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3, 0xab, 0xae, 5, 0, 0x43, 0xbf, 0xa6, 0xa3, 2, 0, 0, 0,
    ];
    for (enc, body) in [
        ("gzip", gz),
        ("br", b"{}".to_vec()),
        ("identity, deflate", b"{}".to_vec()),
    ] {
        let (s, ct, v, _) = post(IMPACT, "application/json", Some(enc), body).await;
        assert_eq!(
            (s, ct.as_str()),
            (StatusCode::UNSUPPORTED_MEDIA_TYPE, "application/problem+json"),
            "{enc}"
        );
        assert!(v["detail"].as_str().unwrap().contains("does not decode"), "{v}");
    }
    let (s, _, v, _) = post(
        IMPACT,
        "application/json",
        Some("identity"),
        br#"{"material": "zeolite-4a"}"#.to_vec(),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
}

/// The answer to a body holding `huge` is small and holds at most 80 of its characters.
fn brief(v: &Value, len: usize, huge: &str) {
    assert!(len < 8 * 1024, "an answer of {len} bytes: {}", &v.to_string()[..300]);
    let text = v.to_string();
    assert!(!text.contains(&huge[..81]), "more than 80 characters echoed");
    assert!(
        text.contains(&huge[..40]),
        "an excerpt names it: {}",
        &text[..text.len().min(400)]
    );
}

#[tokio::test]
async fn errors_echo_an_excerpt_not_the_input() {
    // a 1 MiB field name and a 6 MiB field value, to the route with the 8 MiB limit
    let name = "n".repeat(1 << 20);
    let body = format!(r#"{{"diameter_m": 1e-3, "poisson_ratio": 0.25, "{name}": 1}}"#);
    let (s, _, v, len) = post(
        "/api/v1/compression/analysis",
        "application/json",
        None,
        body.into_bytes(),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    brief(&v, len, &name);
    let value = "v".repeat(6 << 20);
    let body = format!(r#"{{"diameter_m": 1e-3, "poisson_ratio": 0.25, "plates": "{value}", "csv": "a"}}"#);
    let (s, _, v, len) = post(
        "/api/v1/compression/analysis",
        "application/json",
        None,
        body.into_bytes(),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    brief(&v, len, &value);
    let body = format!(r#"{{"diameter_m": "{value}", "poisson_ratio": 0.25, "csv": "a"}}"#);
    let (s, _, v, len) = post(
        "/api/v1/compression/analysis",
        "application/json",
        None,
        body.into_bytes(),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    brief(&v, len, &value);
    // and a header: a long Content-Type
    let ct = format!("text/{}", "x".repeat(4000));
    let (s, _, v, len) = post(IMPACT, &ct, None, b"{}".to_vec()).await;
    assert_eq!(s, StatusCode::UNSUPPORTED_MEDIA_TYPE);
    brief(&v, len, &ct);
}

#[tokio::test]
async fn a_body_over_the_limit_is_refused_before_it_is_read() {
    let big = vec![b' '; 64 * 1024 + 1];
    let (s, ct, v, _) = post(IMPACT, "application/json", None, big).await;
    assert_eq!(
        (s, ct.as_str()),
        (StatusCode::PAYLOAD_TOO_LARGE, "application/problem+json")
    );
    assert!(v["detail"].as_str().unwrap().contains("65536 bytes (64 KiB)"), "{v}");
}
