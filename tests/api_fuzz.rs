//! Property test of the service: random requests — any law, extreme but well-formed
//! values, any method — never give a 5xx, never panic, and never put a non-finite number
//! (or a null) into a 200 response.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use granulab::api::compute::ComputePool;
use granulab::api::{app, app_with};
use http_body_util::BodyExt;
use proptest::prelude::*;
use serde_json::{Value, json};
use std::time::{Duration, Instant};
use tower::ServiceExt;

fn law_strategy() -> impl Strategy<Value = Value> {
    // Mostly plausible magnitudes, sometimes absurd ones.
    let pos = || prop_oneof![1 => Just(1e-30), 1 => Just(1e30), 12 => 1e5f64..1e11];
    prop_oneof![
        (pos(), prop_oneof![9 => 0.0f64..0.5, 1 => 0.5f64..0.6]).prop_map(|(e, nu)| json!({"type": "hertz", "youngs_modulus_pa": e, "poisson_ratio": nu})),
        (pos(), pos()).prop_map(|(e, p)| json!({"type": "elastic_plastic", "youngs_modulus_pa": e, "poisson_ratio": 0.25, "yield_pressure_pa": p})),
        (pos(), pos(), pos()).prop_map(|(e, p, k)| json!({"type": "elastic_plastic", "youngs_modulus_pa": e, "poisson_ratio": 0.3, "yield_pressure_pa": p, "unloading": "linear", "unloading_stiffness_n_per_m": k})),
        (pos(), prop_oneof![Just("linear"), Just("rigid")], pos()).prop_map(|(p, u, k)| json!({"type": "plastic", "yield_pressure_pa": p, "unloading": u, "unloading_stiffness_n_per_m": k})),
        (pos(), pos()).prop_map(|(e, p)| json!({"type": "elastic_perfectly_plastic", "youngs_modulus_pa": e, "poisson_ratio": 0.2, "yield_pressure_pa": p})),
        (pos(), pos()).prop_map(|(a, b)| json!({"type": "walton_braun", "loading_stiffness_n_per_m": a, "unloading_stiffness_n_per_m": b})),
        (pos(), 0.0f64..1e6).prop_map(|(a, s)| json!({"type": "walton_braun", "loading_stiffness_n_per_m": a, "unloading_slope_per_m": s})),
        (pos(), pos()).prop_map(|(e, p)| json!({"type": "thornton", "youngs_modulus_pa": e, "poisson_ratio": 0.25, "yield_pressure_pa": p})),
        (pos(), 0.0f64..1e3, any::<bool>()).prop_map(|(k, c, z)| json!({"type": "kelvin_voigt", "stiffness_n_per_m": k, "damping_n_s_per_m": c, "contact_end": if z {"zero_overlap"} else {"zero_force"}})),
        (pos(), pos()).prop_map(|(k, c)| json!({"type": "maxwell", "stiffness_n_per_m": k, "damping_n_s_per_m": c})),
        (pos(), 0.0f64..1e-3).prop_map(|(e, a)| json!({"type": "hertz_damped", "youngs_modulus_pa": e, "poisson_ratio": 0.25, "dissipation_time_s": a})),
    ]
}

fn request_strategy() -> impl Strategy<Value = Value> {
    (
        law_strategy(),
        prop_oneof![1 => Just(1e-7), 1 => Just(0.2), 12 => 1e-4f64..0.01],
        prop_oneof![1 => Just(0.5), 1 => Just(1e5), 12 => 100.0f64..20000.0],
        prop_oneof![1 => Just(1e-20), 1 => Just(5e-324), 1 => Just(1e-9), 1 => Just(500.0), 12 => 0.01f64..50.0],
        prop_oneof![4 => Just(0.0), 1 => Just(89.9), 4 => 0.0f64..89.0],
        prop_oneof![Just("auto"), Just("energy_quadrature"), Just("dop853"), Just("dopri5"), Just("rk4"), Just("verlet"), Just("euler"), Just("implicit_midpoint"), Just("symplectic_euler")],
        prop_oneof![8 => Just(None), 1 => Just(Some(1e-3)), 1 => Just(Some(1e-12)), 1 => (1e-8f64..1e-6).prop_map(Some)],
        prop_oneof![Just("rigid"), Just("steel")],
        0usize..300,
    )
        .prop_map(|(law, d, rho, v, angle, method, dt, target, points)| {
            let mut solver = json!({"method": method, "on_unstable": "run"});
            if let Some(dt) = dt {
                solver["dt_s"] = json!(dt);
            }
            json!({
                "diameter_m": d, "density_kg_m3": rho, "velocity_m_per_s": v, "angle_deg": angle,
                "law": law, "target": target, "solver": solver, "curve_points": points,
                "tangential": {"friction_coefficient": 0.4},
            })
        })
}

fn finite_everywhere(v: &Value) -> bool {
    match v {
        Value::Null => false,
        Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        Value::Array(a) => a.iter().all(finite_everywhere),
        Value::Object(o) => o.values().all(finite_everywhere),
        _ => true,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn random_requests_never_fail_the_server(body in request_strategy()) {
        let rt = tokio::runtime::Builder::new_current_thread().enable_all().build().unwrap();
        // A 2 s budget per computation: every request must answer within it (plus the
        // pool's grace), whatever it asks for.
        let started = Instant::now();
        let (status, bytes) = rt.block_on(async {
            let app = app_with(ComputePool::new(2, Duration::from_secs(2)));
            let call = app.oneshot(Request::post("/api/v1/impact").header(header::CONTENT_TYPE, "application/json").body(Body::from(body.to_string())).unwrap());
            let resp = tokio::time::timeout(Duration::from_secs(5), call).await.expect("answers within 5 s").unwrap();
            let status = resp.status();
            (status, resp.into_body().collect().await.unwrap().to_bytes())
        });
        prop_assert!(started.elapsed() < Duration::from_secs(5), "{body} took {:?}", started.elapsed());
        prop_assert!(status == StatusCode::OK || status.is_client_error() || status == StatusCode::SERVICE_UNAVAILABLE, "{status} for {body}");
        let v: Value = serde_json::from_slice(&bytes).unwrap();
        if status == StatusCode::OK {
            // `material` is the only field allowed to be null (no preset was named).
            let mut v = v;
            v["model"].as_object_mut().unwrap().remove("material");
            prop_assert!(finite_everywhere(&v), "non-finite or null in {v}");
        } else {
            prop_assert!(v["errors"].is_array() && v["detail"].is_string());
        }
    }
}

#[test]
fn the_random_requests_are_mostly_computed_not_refused() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let mut ok = 0;
    for _ in 0..60 {
        let body = request_strategy().new_tree(&mut runner).unwrap().current();
        let status = rt.block_on(async {
            app()
                .oneshot(
                    Request::post("/api/v1/impact")
                        .header(header::CONTENT_TYPE, "application/json")
                        .body(Body::from(body.to_string()))
                        .unwrap(),
                )
                .await
                .unwrap()
                .status()
        });
        ok += usize::from(status == StatusCode::OK);
    }
    // The fuzz test above only means something if a good share of its cases compute.
    assert!(ok >= 15, "only {ok} of 60 random requests were computed");
    println!("{ok} of 60 computed");
}
