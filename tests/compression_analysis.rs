//! POST /api/v1/compression/analysis on curves written here from closed forms
//! (tests/curves), imperfect the way measured curves are: the values recovered against
//! the values the curves were written from, and the stated standard errors against the
//! real errors over many noise seeds.

mod common;
mod curves;

use axum::http::StatusCode;
use common::http::post_json;
use curves::{Granule, Measurement, measure, program};
use serde_json::{Value, json};

async fn analyse(body: Value) -> (StatusCode, Value) {
    let (s, _, b) = post_json("/api/v1/compression/analysis", &body.to_string(), "application/json").await;
    (s, serde_json::from_slice(&b).unwrap())
}

fn body(g: &Granule, s: &[f64], f: &[f64]) -> Value {
    json!({"diameter_m": g.d, "poisson_ratio": g.nu, "plates": "rigid",
        "curve": {"displacement_m": s, "force_n": f}})
}

fn num(v: &Value, p: &str) -> f64 {
    v.pointer(p)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{p} missing in {v}"))
}

/// One cycle to `amp` of `g` measured as `m`: the analysis's answer.
async fn one_cycle(g: &Granule, amp: f64, m: &Measurement) -> Value {
    let t = program(g, &[amp], None, m);
    let (s, f) = measure(&t, m);
    let (st, a) = analyse(body(g, &s, &f)).await;
    assert_eq!(st, StatusCode::OK, "{a}");
    a
}

#[tokio::test]
async fn stated_errors_cover_the_real_errors_over_50_seeds() {
    let g = Granule::gamma_alumina();
    let amp = 4.0 * g.f_f();
    let truth_k_u = program(&g, &[amp], None, &Measurement::default()).cycles[0].3;
    let names = ["E1", "F_F", "s_F", "k_el", "k_U"];
    let mut z2 = [0.0; 5];
    let n = 50;
    for seed in 0..n {
        let m = Measurement {
            seed,
            force_noise: 0.02,
            displacement_noise: 5e-9,
            zero_shift: 30e-6,
            force_offset: 0.05,
            ..Measurement::default()
        };
        let a = one_cycle(&g, amp, &m).await;
        let pairs = [
            (
                num(&a, "/youngs_modulus_pa/value"),
                num(&a, "/youngs_modulus_pa/uncertainty"),
                g.e1,
            ),
            (
                num(&a, "/yield_force_n"),
                num(&a, "/standard_errors/yield_force_n"),
                g.f_f(),
            ),
            (
                num(&a, "/yield_displacement_m"),
                num(&a, "/standard_errors/yield_displacement_m"),
                g.s_f(),
            ),
            (
                num(&a, "/stiffness_elastic_n_per_m"),
                num(&a, "/standard_errors/stiffness_elastic_n_per_m"),
                g.k_el(),
            ),
            (
                num(&a, "/cycles/0/unloading_stiffness_n_per_m/value"),
                num(&a, "/cycles/0/unloading_stiffness_n_per_m/uncertainty"),
                truth_k_u,
            ),
        ];
        for (k, (v, se, t)) in pairs.iter().enumerate() {
            z2[k] += ((v - t) / se).powi(2);
        }
    }
    for (k, name) in names.iter().enumerate() {
        let rms = (z2[k] / n as f64).sqrt();
        eprintln!("{name}: RMS {rms:.3}");
        assert!((0.8..=1.25).contains(&rms), "{name}: RMS of (fit − truth)/σ = {rms:.3}");
    }
}
