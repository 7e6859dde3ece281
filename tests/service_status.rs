//! Statuses that say who is at fault: load shed at once with an honest `Retry-After`,
//! deterministic failures answered 422 at the field that causes them (not 503), over-long
//! URLs and headers as problem+json, and work estimates that follow the real path (the
//! compression pretest refused, the series' defaults run).

mod common;

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use common::http::{error_fields, post_json, send};
use granulab::api::compute::ComputePool;
use http_body_util::BodyExt;
use serde_json::Value;
use std::time::{Duration, Instant};
use tower::ServiceExt;

/// A work-precision sweep of 5 million implicit_midpoint steps (the most one sweep may
/// take): a heavy job, about 0.6 s here.
const HEAVY: &str = r#"{"scene":"hertz","methods":["implicit_midpoint"],"steps_per_contact":[100000,100000,100000,100000,100000],"repeats":10}"#;
const HEAVY_PATH: &str = "/api/v1/work-precision";

async fn post(app: &axum::Router, path: &str, json: &str) -> (StatusCode, Option<u64>, Value) {
    let req = Request::post(path)
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(json.to_string()))
        .unwrap();
    let resp = app.clone().oneshot(req).await.unwrap();
    let status = resp.status();
    let retry = resp
        .headers()
        .get(header::RETRY_AFTER)
        .map(|v| v.to_str().unwrap().parse().unwrap());
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    (status, retry, serde_json::from_slice(&bytes).unwrap_or(Value::Null))
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_heavy_request_under_a_full_queue_is_refused_at_once_with_a_plausible_retry_after() {
    // one slot; the first job alone measures the job's run time d (and the pool's pace)
    let mut pool = ComputePool::new(1, Duration::from_secs(30));
    let probe = granulab::api::app_with(pool.clone());
    let t = Instant::now();
    assert_eq!(post(&probe, HEAVY_PATH, HEAVY).await.0, StatusCode::OK);
    let d = t.elapsed().as_secs_f64();
    // queue while the expected wait is under 4.5 d: one job runs, four wait, a sixth is shed
    pool.max_queue_time = Duration::from_secs_f64(4.5 * d);
    pool.max_wait = Duration::from_secs_f64(12.0 * d + 2.0);
    let app = granulab::api::app_with(pool);
    let mut ahead = Vec::new();
    for _ in 0..5 {
        let app = app.clone();
        ahead.push(tokio::spawn(async move { post(&app, HEAVY_PATH, HEAVY).await }));
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let t = Instant::now();
    let (status, retry, problem) = post(&app, HEAVY_PATH, HEAVY).await;
    let refused_in = t.elapsed();
    assert_eq!(status, StatusCode::SERVICE_UNAVAILABLE, "{problem}");
    assert!(refused_in < Duration::from_secs(1), "refused after {refused_in:?}");
    assert_eq!(problem["title"], "Busy", "{problem}");
    // the truth: when the queue ahead of the refused request has drained
    for job in ahead {
        let (status, _, v) = job.await.unwrap();
        assert_eq!(status, StatusCode::OK, "{v}");
    }
    let drained = t.elapsed().as_secs_f64();
    let retry = retry.expect("Retry-After") as f64;
    assert!(
        retry >= 1.0 && retry >= 0.5 * drained && retry <= 2.0 * drained + 1.0,
        "Retry-After {retry} s; the queue ahead drained in {drained:.2} s (one job {d:.2} s)"
    );
}

#[tokio::test]
async fn dem_export_fit_failures_are_422_at_the_field_not_503() {
    let cases = [
        (
            r#"{"material":"gamma_alumina","code":"lammps","model":"hooke","measured_restitution":0.015,"velocities_m_per_s":[4]}"#,
            "/measured_restitution",
            "0.0150",
        ),
        (
            r#"{"material":"gamma_alumina","law":{"type":"kelvin_voigt","stiffness_n_per_m":1e12,"damping_n_s_per_m":1e4},"code":"lammps","model":"hertz_viscoelastic","velocities_m_per_s":[4]}"#,
            "/law",
            "hertz_viscoelastic",
        ),
    ];
    for (json, field, names) in cases {
        for _ in 0..2 {
            let (status, ct, body) = post_json("/api/v1/dem-export", json, "application/json").await;
            let v: Value = serde_json::from_slice(&body).unwrap();
            assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
            assert_eq!(ct, "application/problem+json");
            assert_eq!(error_fields(&v), vec![field], "{v}");
            assert!(v["detail"].as_str().unwrap().contains(names), "{v}");
        }
    }
    // the boundary: just above, the export runs
    let (status, _, _) = post_json(
        "/api/v1/dem-export",
        r#"{"material":"gamma_alumina","code":"lammps","model":"hooke","measured_restitution":0.02,"velocities_m_per_s":[4]}"#,
        "application/json",
    )
    .await;
    assert_eq!(status, StatusCode::OK);
}

async fn problem_of(req: Request<Body>, want: StatusCode) -> Value {
    let (status, ct, body) = send(req).await;
    assert_eq!(status, want);
    assert_eq!(ct, "application/problem+json");
    let v: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(v["status"], want.as_u16());
    v
}

#[tokio::test]
async fn over_long_urls_and_headers_are_problem_json() {
    let long = format!("/healthz?{}", "a".repeat(9000));
    let v = problem_of(
        Request::get(long).body(Body::empty()).unwrap(),
        StatusCode::URI_TOO_LONG,
    )
    .await;
    assert!(v["detail"].as_str().unwrap().contains("9009 bytes"), "{v}");
    assert!(v["detail"].as_str().unwrap().len() < 300, "no echo of the URL");
    let big = Request::get("/healthz")
        .header("x-big", "b".repeat(40_000))
        .body(Body::empty())
        .unwrap();
    let v = problem_of(big, StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE).await;
    assert!(v["detail"].as_str().unwrap().contains("32768 bytes"), "{v}");
    let mut many = Request::get("/healthz");
    for i in 0..101 {
        many = many.header(format!("x-h{i}"), "1");
    }
    let v = problem_of(
        many.body(Body::empty()).unwrap(),
        StatusCode::REQUEST_HEADER_FIELDS_TOO_LARGE,
    )
    .await;
    assert!(v["detail"].as_str().unwrap().contains("at most 100 lines"), "{v}");
    // at the limits, served
    let ok = format!("/healthz?{}", "a".repeat(8000));
    assert_eq!(
        send(Request::get(ok).body(Body::empty()).unwrap()).await.0,
        StatusCode::OK
    );
}

#[tokio::test]
async fn a_pretest_too_slow_to_finish_is_refused_before_computing() {
    let t = Instant::now();
    let (status, _, body) = post_json(
        "/api/v1/compression",
        r#"{"material":"gamma_alumina","program":{"pretest":{"speed_m_per_s":1e-9,"trigger_force_n":1},"steps":[{"type":"load","until":{"break":true}}]}}"#,
        "application/json",
    )
    .await;
    let v: Value = serde_json::from_slice(&body).unwrap();
    // the slowest speed the rig takes, 1 nm/s, approaches 1 N (about 2.8 µm of Hertz
    // overlap for γ-Al₂O₃ between steel plates) in about 2800 s: 2.8e6 machine steps
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), vec!["/program/pretest/speed_m_per_s"]);
    // below 1 nm/s the speed itself is refused
    let (status, _, body) = post_json(
        "/api/v1/compression",
        r#"{"material":"gamma_alumina","program":{"pretest":{"speed_m_per_s":5e-324,"trigger_force_n":5e-324},"steps":[{"type":"load","until":{"force_n":1}}]}}"#,
        "application/json",
    )
    .await;
    let v: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), vec!["/program/pretest/speed_m_per_s"]);
    assert!(t.elapsed() < Duration::from_secs(1), "{:?}", t.elapsed());
    // a reasonable pretest runs
    let (status, _, _) = post_json(
        "/api/v1/compression",
        r#"{"material":"gamma_alumina","program":{"pretest":{"speed_m_per_s":1e-4,"trigger_force_n":0.1},"steps":[{"type":"load","until":{"break":true}}]}}"#,
        "application/json",
    )
    .await;
    assert_eq!(status, StatusCode::OK);
}

#[tokio::test]
async fn the_compression_series_defaults_run_to_breakage() {
    // 100 granules (the default) loaded to breakage at the default speed
    let (status, _, body) = post_json(
        "/api/v1/compression/series",
        r#"{"material":"gamma_alumina","program":{"steps":[{"type":"load","until":{"break":true}}]}}"#,
        "application/json",
    )
    .await;
    let v: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(status, StatusCode::OK, "{v}");
    assert_eq!(v["repeats"], 100);
    let fb = &v["statistics"]["breakage_force_n"];
    assert_eq!(fb["n"], 100, "every granule broke: {fb}");
    // Table 3: F_B = 39.0 ± 3.6 N; the mean of 100 within four standard errors
    let mean = fb["mean"].as_f64().unwrap();
    assert!((mean - 39.0).abs() < 4.0 * 3.6 / 10.0, "{mean}");
}

#[test]
fn the_sample_estimate_to_breakage_bounds_the_run_and_follows_it() {
    use granulab::rigs::compression::run::estimate_samples_breaking;
    use granulab::rigs::compression::{Breakage, Control, Machine, Program, Step, Until, run, series};
    let program = Program {
        pretest: None,
        steps: vec![Step::Load {
            control: Control::Position,
            speed: 2e-5,
            force_rate: 0.0,
            until: Until::Break,
        }],
    };
    let steps = program.expand().unwrap();
    let machine = Machine::default();
    for m in &granulab::materials::library().materials {
        for i in 0..5 {
            let (spec, fb) = series::draw(m, 1, i, true);
            let b = Breakage {
                force: fb,
                ..Breakage::default()
            };
            let estimate = estimate_samples_breaking(&spec, &steps, &machine, &b);
            let ran = run(&spec, None, &steps, &machine, &b, None).samples as f64;
            assert!(
                estimate >= ran && estimate <= 1.1 * ran + 10.0,
                "{}: estimate {estimate}, ran {ran}",
                m.id
            );
        }
    }
}

#[tokio::test]
async fn an_absurdly_slow_dem_velocity_is_refused_at_its_index_with_the_range() {
    // schemathesis sent 8.6e-103 m/s; the export's range is 1 mm/s to 100 m/s
    let t = Instant::now();
    let (status, _, body) = post_json(
        "/api/v1/dem-export",
        r#"{"material":"gamma_alumina","code":"lammps","model":"hooke","velocities_m_per_s":[4, 8.6e-103]}"#,
        "application/json",
    )
    .await;
    let v: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), vec!["/velocities_m_per_s/1"], "{v}");
    assert!(v["detail"].as_str().unwrap().contains("[0.001, 100]"), "{v}");
    assert!(t.elapsed() < Duration::from_secs(1), "{:?}", t.elapsed());
    // the slowest allowed runs
    let (status, _, body) = post_json(
        "/api/v1/dem-export",
        r#"{"material":"gamma_alumina","code":"lammps","model":"hooke","velocities_m_per_s":[0.001, 4]}"#,
        "application/json",
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{}", String::from_utf8_lossy(&body));
}
