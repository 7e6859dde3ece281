//! The whole answer of `POST /api/v1/impact` against the impact alone.
//!
//!     cargo bench --bench impact_answer
//!
//! * `whole_answer`: `auto` on the Hertz benchmark impact (γ-Al₂O₃, d = 1.8 mm,
//!   ρ = 1040 kg/m³, E = 14.5 GPa, ν = 0.25, rigid wall, 2 m/s) and on every rate-independent
//!   law, without a curve and with the default 200 curve points.
//! * `request_breakdown`: the default request `{"material": "gamma_alumina", "law":
//!   {"type": "hertz"}}` (200 points, steel plate) split into parse (JSON to a checked
//!   scene), compute (the impact with its curve), serialize (the response's JSON) and the
//!   whole request through the router in process; the socket is measured by
//!   benches/compare.sh. After the groups: the median `solver.wall_time_s` of 2000 default
//!   requests through the router.

use axum::body::Body;
use axum::http::{Request, header};
use criterion::{Criterion, criterion_group, criterion_main};
use granulab::api::impact_request::{ImpactRequest, prepare};
use granulab::contact::AnyLaw;
use granulab::contact::elastic_perfectly_plastic::ElasticPerfectlyPlastic;
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::contact::plastic::Plastic;
use granulab::contact::thornton::Thornton;
use granulab::contact::unloading::Unloading;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::yield_point::YieldPoint;
use granulab::impact::{ImpactScene, SolverOptions, simulate};
use http_body_util::BodyExt;
use std::hint::black_box;
use tower::ServiceExt;

const R: f64 = 0.9e-3;
const E_STAR: f64 = 2.0 * 14.5e9 / (1.0 - 0.0625);
const DEFAULT_REQUEST: &str = r#"{"material": "gamma_alumina", "law": {"type": "hertz"}}"#;

fn laws() -> Vec<(&'static str, AnyLaw)> {
    let y = YieldPoint::new(E_STAR, R, 700e6).unwrap();
    vec![
        ("hertz", AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap())),
        (
            "elastic_plastic",
            AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap()),
        ),
        (
            "plastic",
            AnyLaw::Plastic(Plastic::new(R, 110e6, Unloading::Linear { stiffness: 4e6 }).unwrap()),
        ),
        (
            "elastic_perfectly_plastic",
            AnyLaw::ElasticPerfectlyPlastic(ElasticPerfectlyPlastic::new(y, Unloading::Hertzian).unwrap()),
        ),
        (
            "walton_braun",
            AnyLaw::WaltonBraun(WaltonBraun::new(1.819e6, 3.368e6).unwrap()),
        ),
        (
            "thornton",
            AnyLaw::Thornton(Thornton::new(E_STAR / 2.0, R, 700e6).unwrap()),
        ),
    ]
}

fn whole_answer(c: &mut Criterion) {
    let m = sphere_mass(1.8e-3, 1040.0);
    let mut group = c.benchmark_group("whole_answer");
    for (name, law) in laws() {
        let v = if name == "hertz" { 2.0 } else { 5.0 };
        let scene = ImpactScene::normal(law, m, R, v).unwrap();
        for points in [0, 200] {
            let opts = SolverOptions {
                curve_points: points,
                ..Default::default()
            };
            let r = simulate(&scene, &opts).unwrap();
            eprintln!(
                "{name} at {v} m/s, {points} curve points: {}, {} force/work evaluations",
                r.solver.method, r.solver.rhs_evaluations
            );
            group.bench_function(format!("{name}_auto_curve{points}"), |b| {
                b.iter(|| simulate(black_box(&scene), black_box(&opts)).unwrap().contact_time_s)
            });
        }
    }
    group.finish();
}

fn request(body: &str) -> Request<Body> {
    Request::post("/api/v1/impact")
        .header(header::CONTENT_TYPE, "application/json")
        .body(Body::from(body.to_string()))
        .unwrap()
}

fn breakdown(c: &mut Criterion) {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let router = granulab::api::app();
    let job = prepare(&serde_json::from_str::<ImpactRequest>(DEFAULT_REQUEST).unwrap()).unwrap();
    let result = simulate(&job.scene, &job.options).unwrap();
    let mut group = c.benchmark_group("request_breakdown");
    group.bench_function("parse", |b| {
        b.iter(|| {
            let req: ImpactRequest = serde_json::from_slice(black_box(DEFAULT_REQUEST.as_bytes())).unwrap();
            prepare(&req).unwrap().scene.velocity
        })
    });
    group.bench_function("compute", |b| {
        b.iter(|| {
            simulate(black_box(&job.scene), black_box(&job.options))
                .unwrap()
                .contact_time_s
        })
    });
    group.bench_function("serialize", |b| {
        b.iter(|| {
            serde_json::to_vec(&(black_box(&result), &job.model, &job.report))
                .unwrap()
                .len()
        })
    });
    group.bench_function("router", |b| {
        b.iter(|| {
            rt.block_on(async {
                let resp = router.clone().oneshot(request(DEFAULT_REQUEST)).await.unwrap();
                resp.into_body().collect().await.unwrap().to_bytes().len()
            })
        })
    });
    group.finish();
    let mut walls: Vec<f64> = (0..2000)
        .map(|_| {
            rt.block_on(async {
                let resp = router.clone().oneshot(request(DEFAULT_REQUEST)).await.unwrap();
                let bytes = resp.into_body().collect().await.unwrap().to_bytes();
                let v: serde_json::Value = serde_json::from_slice(&bytes).unwrap();
                v["solver"]["wall_time_s"].as_f64().unwrap()
            })
        })
        .collect();
    walls.sort_by(f64::total_cmp);
    eprintln!(
        "router, default request: solver.wall_time_s median {:.3} µs (p10 {:.3}, p90 {:.3}) over 2000 requests",
        walls[1000] * 1e6,
        walls[200] * 1e6,
        walls[1800] * 1e6
    );
}

criterion_group!(benches, whole_answer, breakdown);
criterion_main!(benches);
