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
    let body = br#"{"material": "gamma_alumina", "velocity_m_per_s": 1, "velocity_m_per_s": 5}"#;
    let (s, ct, v, _) = post(IMPACT, "application/json", None, body.to_vec()).await;
    assert_eq!(
        (s, ct.as_str()),
        (StatusCode::UNPROCESSABLE_ENTITY, "application/problem+json")
    );
    assert_eq!(error_fields(&v), ["/velocity_m_per_s"], "{v}");
    assert!(v["errors"][0]["message"].as_str().unwrap().contains("twice"), "{v}");
    // nested, and the same key in two different objects is fine
    let body = br#"{"material": "gamma_alumina", "law": {"type": "hertz", "type": "hertz"}}"#;
    let (s, _, v, _) = post(IMPACT, "application/json", None, body.to_vec()).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(error_fields(&v), ["/law/type"], "{v}");
    let body = br#"{"material": "gamma_alumina", "target": {"poisson_ratio": 0.3, "youngs_modulus_pa": 2e11}, "law": {"type": "hertz", "poisson_ratio": 0.25, "youngs_modulus_pa": 1e10}}"#;
    let (s, _, v, _) = post(IMPACT, "application/json", None, body.to_vec()).await;
    assert_eq!(s, StatusCode::OK, "{v}");
}

#[tokio::test]
async fn only_json_media_types_are_json() {
    let body = br#"{"material": "gamma_alumina"}"#.to_vec();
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
        br#"{"material": "zeolite_4a"}"#.to_vec(),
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

#[path = "common/upload.rs"]
mod upload;

const FILM: &str = "/api/v1/drop/analysis";
const SETTINGS: [(&str, &str); 2] = [("fps", "4000"), ("pixel_size_m", "6e-5")];

#[tokio::test]
async fn a_damaged_png_is_named_in_words() {
    let mut png = upload::png(16, 16, |x, y| upload::noise(x, y, 1));
    png[30] ^= 0xff; // a byte of IHDR's checksum
    let (ct, body) = upload::multipart(&SETTINGS, &[("frame", "0.png", png)]);
    let (s, _, v, _) = post(FILM, &ct, None, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), ["/frame/0"]);
    assert_eq!(
        v["errors"][0]["message"], "frame 0: the PNG is damaged: bad checksum in chunk IHDR",
        "{v}"
    );
    let (ct, body) = upload::multipart(&SETTINGS, &[("frame", "0.png", b"GIF89a....".to_vec())]);
    let (_, _, v, _) = post(FILM, &ct, None, body).await;
    assert!(
        v["errors"][0]["message"]
            .as_str()
            .unwrap()
            .contains("is not a PNG image"),
        "{v}"
    );
    assert!(
        !v.to_string().contains("ChunkType") && !v.to_string().contains("Format"),
        "{v}"
    );
}

#[tokio::test]
async fn the_spent_pixel_budget_is_said_as_it_is() {
    // 65 black frames of 4 Mpx: the 65th would pass the 256 Mpx a request may decode
    let black = upload::png(2048, 2048, |_, _| 0);
    let files: Vec<_> = (0..65).map(|k| ("frame", format!("{k}.png"), black.clone())).collect();
    let files: Vec<_> = files.iter().map(|(n, f, b)| (*n, f.as_str(), b.clone())).collect();
    let (ct, body) = upload::multipart(&SETTINGS, &files);
    let (s, _, v, _) = post(FILM, &ct, None, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), ["/frame/64"], "{v}");
    let m = v["errors"][0]["message"].as_str().unwrap();
    assert!(
        m.contains("frame 64 (2048 × 2048 px)") && m.contains("268435456 decoded pixels"),
        "{m}"
    );
    assert!(!m.contains(" 0 pixels"), "{m}");
}

#[tokio::test]
async fn the_zip_budget_is_per_request_not_per_part() {
    // four ZIPs, each a 100 MiB entry of zeros (a few hundred KiB deflated): each is
    // refused at the 32 MiB an entry may unpack to, and together at no more than 256 MiB
    let zeros = vec![0u8; 100 << 20];
    let z = upload::zip_of(&[("a.png".to_string(), zeros)]);
    assert!(z.len() < 1 << 20);
    let files: Vec<_> = (0..4).map(|_| ("frames_zip", "f.zip", z.clone())).collect();
    let (ct, body) = upload::multipart(&SETTINGS, &files);
    let (s, _, v, _) = post(FILM, &ct, None, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert!(
        v["errors"][0]["message"].as_str().unwrap().contains("more than 32 MiB"),
        "{v}"
    );
    // nine ZIPs of one valid PNG frame each, padded by a 30 MiB ancillary chunk the
    // decoder skips: each part is within every limit, together they unpack to 270 MiB
    let z = upload::zip_of(&[("a.png".to_string(), padded_png(30 << 20))]);
    let files: Vec<_> = (0..9).map(|_| ("frames_zip", "f.zip", z.clone())).collect();
    let (ct, body) = upload::multipart(&SETTINGS, &files);
    let (s, _, v, _) = post(FILM, &ct, None, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    let m = v["errors"][0]["message"].as_str().unwrap();
    assert!(m.contains("256 MiB in all"), "{m}");
    // eight of them are a film (black frames: no granule)
    let files: Vec<_> = (0..8).map(|_| ("frames_zip", "f.zip", z.clone())).collect();
    let (ct, body) = upload::multipart(&SETTINGS, &files);
    let (s, _, v, _) = post(FILM, &ct, None, body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["frames_without_granule"], 8, "{v}");
}

/// CRC-32 of PNG chunks (ISO 3309), bit by bit.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for b in bytes {
        c ^= *b as u32;
        for _ in 0..8 {
            c = if c & 1 == 1 { 0xedb8_8320 ^ (c >> 1) } else { c >> 1 };
        }
    }
    !c
}

/// A black 16 × 16 PNG with a private ancillary chunk of `pad` zero bytes after IHDR.
fn padded_png(pad: usize) -> Vec<u8> {
    let png = upload::png(16, 16, |_, _| 0);
    let mut chunk = b"prIv".to_vec();
    chunk.resize(4 + pad, 0);
    let mut out = png[..33].to_vec(); // signature and IHDR
    out.extend((pad as u32).to_be_bytes());
    out.extend(&chunk);
    out.extend(crc32(&chunk).to_be_bytes());
    out.extend(&png[33..]);
    out
}

#[tokio::test]
async fn a_form_echoes_an_excerpt_and_takes_each_setting_once() {
    let name = "n".repeat(1 << 20);
    let (ct, body) = upload::multipart(&[("fps", "4000"), (name.as_str(), "1")], &[]);
    let (s, _, v, len) = post(FILM, &ct, None, body).await;
    assert!(s.is_client_error(), "{s}");
    brief(&v, len, &name);
    let value = "v".repeat(8 << 20);
    let (ct, body) = upload::multipart(&[("fps", value.as_str())], &[]);
    let (s, _, v, len) = post(FILM, &ct, None, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert!(len < 8 * 1024 && !v.to_string().contains(&value[..81]), "{len}");
    assert_eq!(error_fields(&v), ["/fps"]);
    let (ct, body) = upload::multipart(&[("fps", "4000"), ("fps", "2000")], &[]);
    let (s, _, v, _) = post(FILM, &ct, None, body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), ["/fps"]);
    assert!(v.to_string().contains("given twice"), "{v}");
}

/// Points of a Hertz loading F = (E*√d/6) s^{3/2} (Eq. 10) up to `s_max`.
fn hertz_curve(e_star: f64, d: f64, s_max: f64) -> Value {
    let c = e_star * d.sqrt() / 6.0;
    let s: Vec<f64> = (0..200).map(|i| s_max * i as f64 / 199.0).collect();
    let f: Vec<f64> = s.iter().map(|s| c * s.powf(1.5)).collect();
    serde_json::json!({"displacement_m": s, "force_n": f})
}

#[tokio::test]
async fn the_analysis_never_answers_a_negative_modulus() {
    let analysis = |curve: Value, plates: &str| {
        let body = serde_json::json!({"diameter_m": 1e-3, "poisson_ratio": 0.25, "plates": plates, "curve": curve});
        post(
            "/api/v1/compression/analysis",
            "application/json",
            None,
            body.to_string().into_bytes(),
        )
    };
    // E* = 6e11 Pa is stiffer than steel plates (2/((1 − 0.3²)/210 GPa) = 4.6e11 Pa) allow
    let (s, _, v, _) = analysis(hertz_curve(6e11, 1e-3, 2e-6), "steel").await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), ["/curve"]);
    assert!(v["errors"][0]["message"].as_str().unwrap().contains("negative"), "{v}");
    // against rigid plates the same curve gives E1 = (1 − ν²) E*/2 exactly
    let (s, _, v, _) = analysis(hertz_curve(6e11, 1e-3, 2e-6), "rigid").await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let e1 = v["youngs_modulus_pa"]["value"].as_f64().unwrap();
    assert!((e1 / (0.9375 * 3e11) - 1.0).abs() < 1e-9, "{e1}");
    // no force: no contact
    let flat = serde_json::json!({"displacement_m": vec![1e-6; 20], "force_n": vec![0.0; 20]});
    let (s, _, v, _) = analysis(flat, "steel").await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert!(
        v["errors"][0]["message"]
            .as_str()
            .unwrap()
            .starts_with("no contact found"),
        "{v}"
    );
}

/// The routes whose body extends another route's request (a drop series, sweep and
/// frames extend a drop; the DEM export an impact), each read straight into its two typed
/// requests: a key twice at its pointer, an unknown key named with the fields of the
/// part it fell to, and a seed or count written as a whole double up to 2^64 counted
/// (the old reading through a tree took whole numbers only up to 2^53).
#[tokio::test]
async fn extended_bodies_keep_pointers_duplicates_and_whole_numbers() {
    let json = |b: &str| b.as_bytes().to_vec();
    let cases = [
        (
            "/api/v1/drop/series",
            r#"{"material": "gamma_alumina", "valid_drops": 2, "valid_drops": 3}"#,
            "/valid_drops",
        ),
        (
            "/api/v1/drop/sweep",
            r#"{"material": "gamma_alumina", "sweep": {"angles_deg": [1, 2], "angles_deg": [3]}}"#,
            "/sweep/angles_deg",
        ),
        (
            "/api/v1/drop/frames",
            r#"{"material": "gamma_alumina", "camera": {"fps": 4000, "fps": 5000}}"#,
            "/camera/fps",
        ),
        (
            "/api/v1/dem-export",
            r#"{"material": "gamma_alumina", "code": "lammps", "code": "yade"}"#,
            "/code",
        ),
    ];
    for (path, body, field) in cases {
        let (s, _, v, _) = post(path, "application/json", None, json(body)).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{path}: {v}");
        assert_eq!(error_fields(&v), [field], "{path}: {v}");
        assert!(v["errors"][0]["message"].as_str().unwrap().contains("twice"), "{v}");
    }
    // an unknown key: refused by the drop's part, which names its own fields
    let (s, _, v, _) = post(
        "/api/v1/drop/series",
        "application/json",
        None,
        json(r#"{"material": "gamma_alumina", "valid_drop": 3}"#),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), ["/valid_drop"], "{v}");
    let message = v["errors"][0]["message"].as_str().unwrap();
    assert!(
        message.contains("is not a field here") && message.contains("height_m"),
        "{message}"
    );
    // a series' own field of the wrong type: at its pointer
    let (s, _, v, _) = post(
        "/api/v1/drop/series",
        "application/json",
        None,
        json(r#"{"material": "gamma_alumina", "variability": {"stiffness_std": "wide"}}"#),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), ["/variability/stiffness_std"], "{v}");
    // 1e19 is the whole number 10^19 (a u64 seed); 2.0 valid drops are 2
    let (s, _, v, _) = post(
        "/api/v1/drop/series",
        "application/json",
        None,
        json(r#"{"material": "gamma_alumina", "valid_drops": 2.0, "max_drops": 4, "seed": 1e19, "camera": false}"#),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    // 2^64 is one more than a seed can be
    let (s, _, v, _) = post(
        "/api/v1/drop/series",
        "application/json",
        None,
        json(r#"{"material": "gamma_alumina", "valid_drops": 2, "seed": 18446744073709551616.0}"#),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), ["/seed"], "{v}");
}
