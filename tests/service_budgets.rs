//! The service never hangs: requests that once froze it answer within 2 s, two of them
//! at once leave /healthz responsive, and a job past its budget ends with a clear 503
//! (issue: "The service never hangs and speaks plainly").

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use granulab::api::app;
use http_body_util::BodyExt;
use serde_json::{Value, json};
use std::time::{Duration, Instant};
use tower::ServiceExt;

fn post(body: &Value) -> Request<Body> {
    Request::post("/api/v1/impact")
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(body.to_string()))
        .unwrap()
}

async fn answer(router: axum::Router, body: Value) -> (StatusCode, Value, Duration) {
    let t = Instant::now();
    let resp = tokio::time::timeout(Duration::from_secs(2), router.oneshot(post(&body)))
        .await
        .unwrap_or_else(|_| panic!("no answer within 2 s for {body}"))
        .unwrap();
    let status = resp.status();
    let bytes = resp.into_body().collect().await.unwrap().to_bytes();
    (status, serde_json::from_slice(&bytes).unwrap(), t.elapsed())
}

fn the_requests_that_froze_it() -> Vec<Value> {
    vec![
        json!({"material": "gamma_alumina", "velocity_m_per_s": 1e-20}),
        json!({"material": "gamma_alumina", "velocity_m_per_s": 5e-324}),
        json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 1e-300}}),
        json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 1e-100}}),
        json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 1e3}, "velocity_m_per_s": 1e-300}),
        json!({"material": "gamma_alumina", "velocity_m_per_s": 1e-20, "solver": {"method": "dop853"}}),
        json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 1e-100}, "solver": {"method": "dopri5"}}),
        json!({"diameter_m": 2e-3, "density_kg_m3": 1000, "law": {"type": "kelvin_voigt", "stiffness_n_per_m": 1e-300, "damping_n_s_per_m": 0.5}}),
        json!({"material": "gamma_alumina", "law": {"type": "plastic", "yield_pressure_pa": 1e-300}}),
    ]
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn each_request_that_once_froze_the_server_answers_within_2_s() {
    for body in the_requests_that_froze_it() {
        let (status, v, took) = answer(app(), body.clone()).await;
        assert!(
            status == StatusCode::OK || status == StatusCode::UNPROCESSABLE_ENTITY,
            "{status} for {body}: {v}"
        );
        assert!(took < Duration::from_secs(2), "{body} took {took:?}");
        if status == StatusCode::UNPROCESSABLE_ENTITY {
            // the problem names a field and explains in words, not in Rust
            let field = v["errors"][0]["field"].as_str().unwrap();
            assert!(
                field.starts_with("/law/") || field == "/velocity_m_per_s",
                "{field} for {body}"
            );
            assert!(!v["detail"].as_str().unwrap().contains("LawSpec"));
        }
    }
    // 1e-20 m/s is a valid (if tiny) impact: the preset's Walton–Braun law gives its
    // velocity-independent e and t_c = (π/2)(√(m/k_L) + √(m/k_U)) at once.
    let (s, v, _) = answer(
        app(),
        json!({"material": "gamma_alumina", "velocity_m_per_s": 1e-20, "target": "rigid"}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let m = std::f64::consts::PI / 6.0 * 1.8e-3f64.powi(3) * 1040.0;
    let tc = 0.5 * std::f64::consts::PI * ((m / 1.819e6).sqrt() + (m / 3.368e6).sqrt());
    assert!((v["contact_time_s"].as_f64().unwrap() / tc - 1.0).abs() < 1e-12, "{v}");
    assert!((v["restitution"].as_f64().unwrap() - (1.819f64 / 3.368).sqrt()).abs() < 1e-12);
    // an overlap larger than the radius is outside every small-strain law
    let (s, v, _) = answer(
        app(),
        json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 1e4}, "velocity_m_per_s": 2}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/law/youngs_modulus_pa");
    assert!(
        v["detail"].as_str().unwrap().contains("times the granule radius"),
        "{v}"
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn two_of_them_at_once_leave_healthz_responsive() {
    let router = app();
    let heavy = json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "implicit_midpoint", "dt_s": 3.6e-12}, "curve_points": 0});
    let a = tokio::spawn(answer(router.clone(), the_requests_that_froze_it()[0].clone()));
    let b = tokio::spawn(answer(router.clone(), the_requests_that_froze_it()[3].clone()));
    let c = tokio::spawn(router.clone().oneshot(post(&heavy)));
    let d = tokio::spawn(router.clone().oneshot(post(&heavy)));
    let mut worst = Duration::ZERO;
    for _ in 0..20 {
        let t = Instant::now();
        let r = router
            .clone()
            .oneshot(Request::get("/healthz").body(Body::empty()).unwrap())
            .await
            .unwrap();
        assert_eq!(r.status(), StatusCode::OK);
        worst = worst.max(t.elapsed());
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    // a functional bound (a frozen server would take seconds), not a benchmark
    assert!(
        worst < Duration::from_millis(500),
        "healthz took {worst:?} while jobs ran"
    );
    for h in [a, b] {
        let (s, _, took) = h.await.unwrap();
        assert!(s.is_success() || s.is_client_error());
        assert!(took < Duration::from_secs(2));
    }
    for h in [c, d] {
        let r = h.await.unwrap().unwrap();
        assert!(r.status() == StatusCode::OK || r.status() == StatusCode::SERVICE_UNAVAILABLE);
    }
}

#[tokio::test]
async fn a_full_queue_is_busy_with_retry_after_and_not_the_requests_fault() {
    use granulab::api::app_with;
    use granulab::api::compute::ComputePool;
    let mut pool = ComputePool::new(1, Duration::from_secs(5));
    pool.max_waiting = 1;
    let router = app_with(pool);
    let heavy = json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "implicit_midpoint", "dt_s": 3.6e-12}, "curve_points": 0});
    let first = tokio::spawn(router.clone().oneshot(post(&heavy)));
    tokio::time::sleep(Duration::from_millis(30)).await;
    let second = tokio::spawn(router.clone().oneshot(post(&heavy)));
    tokio::time::sleep(Duration::from_millis(30)).await;
    // the third finds one running and one waiting: busy at once
    let third = router.clone().oneshot(post(&heavy)).await.unwrap();
    assert_eq!(third.status(), StatusCode::SERVICE_UNAVAILABLE);
    assert_eq!(third.headers()[header::RETRY_AFTER], "1");
    let v: Value = serde_json::from_slice(&third.into_body().collect().await.unwrap().to_bytes()).unwrap();
    assert_eq!(v["title"], "Busy");
    assert!(v["detail"].as_str().unwrap().contains("busy"));
    for h in [first, second] {
        assert_eq!(h.await.unwrap().unwrap().status(), StatusCode::OK);
    }
    // a job too large for one request is refused before computing, with the estimate
    let (s, v, took) = answer(
        app(),
        json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "solver": {"method": "rk4", "dt_s": 1e-15}}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/solver/dt_s");
    assert!(v["detail"].as_str().unwrap().contains("steps"), "{v}");
    assert!(took < Duration::from_millis(200));
}
