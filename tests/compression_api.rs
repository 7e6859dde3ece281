//! `POST /api/v1/compression` through the real router: numbers against closed forms,
//! every format, the spec's schema, and every bad program refused with its pointer.

use axum::body::Body;
use axum::http::{Request, StatusCode, header};
use granulab::api::app;
use http_body_util::BodyExt;
use serde_json::{Value, json};
use tower::ServiceExt;

mod common;
use common::http::{assert_schema, error_fields, post_json};

async fn post(body: &Value, accept: &str) -> (StatusCode, String, Vec<u8>) {
    post_json("/api/v1/compression", &body.to_string(), accept).await
}

async fn json_of(body: Value) -> (StatusCode, Value) {
    let (s, _, b) = post(&body, "application/json").await;
    (s, serde_json::from_slice(&b).unwrap())
}

fn load_unload(f: f64) -> Value {
    json!([{"type": "load", "speed_m_per_s": 2e-5, "until": {"force_n": f}}, {"type": "unload", "speed_m_per_s": 2e-5, "until": {"force_n": 0}}])
}

#[tokio::test]
async fn hertz_compression_through_the_api() {
    let body = json!({"diameter_m": 1.8e-3, "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "plates": "rigid", "program": {"steps": load_unload(5.0)}});
    let (s, v) = json_of(body.clone()).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("CompressionResponse", &v);
    assert_eq!(v["end_reason"], "program_complete");
    let e_star = 2.0 * 14.5e9 / 0.9375;
    let f = v["curve"]["force_n"].as_array().unwrap();
    let x = v["curve"]["displacement_m"].as_array().unwrap();
    for i in 1..f.len() / 2 {
        let (fi, xi) = (f[i].as_f64().unwrap(), x[i].as_f64().unwrap());
        let s = (6.0 * fi / (e_star * 1.8e-3f64.sqrt())).powf(2.0 / 3.0);
        assert!((xi - s).abs() < 1e-12, "sample {i}");
    }
    assert!((v["cycles"][0]["equivalent_restitution"].as_f64().unwrap() - 1.0).abs() < 1e-5);
    let inertia = v["model_report"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["effect"] == "inertia")
        .unwrap();
    assert_eq!(inertia["included"], false);
    assert!(inertia["estimate"].as_f64().unwrap() < 1e-9);
    // CSV with a units row, SVG naming the scene
    let (s, ct, b) = post(&body, "text/csv").await;
    assert_eq!(s, StatusCode::OK);
    assert!(ct.starts_with("text/csv"));
    let text = String::from_utf8(b).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_s,displacement_m,force_n"));
    assert_eq!(lines.next(), Some("s,m,N"));
    assert_eq!(lines.count(), f.len());
    let (s, ct, b) = post(&body, "image/svg+xml").await;
    assert_eq!((s, ct.as_str()), (StatusCode::OK, "image/svg+xml"));
    assert!(
        String::from_utf8(b)
            .unwrap()
            .contains("Force against displacement: hertz at 1000 Hz")
    );
}

#[tokio::test]
async fn table4_contact_diameters_through_the_rig() {
    // Table 4: d_k,pl at s = 40 µm and r_k,pl at breakage (s_B = 43 / 66 µm) by Eq. 34,
    // r² ≈ R1 s in total displacement, d50 of each fraction (0.87 / 1.39 mm). The rig
    // reports the exact truncation geometry of Eq. 33 at each contact's s/2,
    // r² = 2R1(s/2) − (s/2)², which Eq. 34 approximates by dropping the square (1.2 % in
    // the diameter of the fine fraction at 40 µm).
    for (id, d1, d_40, r_b, s_b) in [
        ("sodium_benzoate_fine", 0.87e-3f64, 264e-6, 136e-6, 43e-6f64),
        ("sodium_benzoate_coarse", 1.39e-3, 333e-6, 215e-6, 66e-6),
    ] {
        for (s_to, expect, tol) in [(40e-6, d_40, 1e-6), (s_b, 2.0 * r_b, 3e-6)] {
            let body = json!({"material": id, "diameter_m": d1, "plates": "rigid", "breakage": {"enabled": false},
                "program": {"steps": [{"type": "load", "until": {"displacement_m": s_to}}]}});
            let (s, v) = json_of(body).await;
            assert_eq!(s, StatusCode::OK, "{v}");
            let d_k = v["summary"]["max_contact_diameter_m"].as_f64().unwrap();
            let s_c = 0.5 * s_to;
            assert!(
                (d_k - 2.0 * (d1 * s_c - s_c * s_c).sqrt()).abs() < 1e-12,
                "{id}: Eq. 33 {d_k}"
            );
            // Eq. 34 at the rig's displacement against Table 4
            let eq34 = 2.0 * (0.5 * d1 * s_to).sqrt();
            assert!(
                (eq34 - expect).abs() < tol,
                "{id} at {s_to}: {eq34} against Table 4's {expect}"
            );
            assert!(
                (eq34 / d_k - 1.0 / (1.0 - s_c / d1).sqrt()).abs() < 1e-12,
                "{id}: {d_k} {eq34}"
            );
            assert_eq!(
                v["cycles"][0]["max_contact_diameter_m"],
                v["summary"]["max_contact_diameter_m"]
            );
        }
        // at breakage: the contact diameter at the breakage displacement read (Eq. 34)
        let body = json!({"material": id, "diameter_m": d1, "breakage": {"seed": 3},
            "program": {"steps": [{"type": "load", "until": {"break": true}}]}});
        let (s, v) = json_of(body).await;
        assert_eq!(s, StatusCode::OK, "{v}");
        let sb = v["summary"]["breakage_displacement_m"].as_f64().unwrap();
        let d_b = v["summary"]["breakage_contact_diameter_m"].as_f64().unwrap();
        assert!(
            (d_b - 2.0 * (0.5 * d1 * sb - 0.25 * sb * sb).sqrt()).abs() < 1e-12,
            "{id}: {d_b}"
        );
    }
    // spring laws have no contact geometry
    let body = json!({"diameter_m": 1.8e-3, "law": {"type": "kelvin_voigt", "stiffness_n_per_m": 1e6, "damping_n_s_per_m": 0.1},
        "program": {"steps": load_unload(1.0)}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!(v["summary"]["max_contact_diameter_m"].is_null());
}

/// Route B at d (Table 3's F_F, s_F), written out: E* = π p_F √(d/s_F), p_F = 6F_F/(π d s_F).
fn route_b_e_star(d: f64) -> (f64, f64) {
    let m = granulab::materials::library().get("zeolite_13x").unwrap();
    let (ff, sf) = (
        m.yield_force.as_ref().unwrap().value,
        m.yield_displacement.as_ref().unwrap().value,
    );
    let p_f = 6.0 * ff / (std::f64::consts::PI * d * sf);
    (std::f64::consts::PI * p_f * (d / sf).sqrt(), ff)
}

#[tokio::test]
async fn fig27_granule_sheds_s_pl1_over_z_squared() {
    // Fig. 21/27: zeolite 13X, d = 1.68 mm, 20 cycles at 7 N, s_pl,1 = 22 µm, α = 2: the
    // preset's values, used because the test is the paper's (d and amplitude within 5 %)
    let program = json!({"steps": [{"type": "cycle", "count": 20, "steps": load_unload(7.0)}]});
    let body =
        json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false}, "program": program});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let h = &v["model"]["cyclic_hardening"];
    assert_eq!(h["first_cycle_plastic_displacement_m"]["value"], 22e-6, "{h}");
    assert!(
        h["first_cycle_plastic_displacement_m"]["source"]
            .as_str()
            .unwrap()
            .contains("Fig. 27"),
        "{h}"
    );
    assert!(h["alpha"]["source"].as_str().unwrap().contains("zeolite_13x"), "{h}");
    let cycles = v["cycles"].as_array().unwrap();
    let pl = |i: usize| cycles[i]["plastic_displacement_m"].as_f64().unwrap();
    assert!((pl(0) - 22e-6).abs() < 1e-12, "cycle 1: {}", pl(0));
    for z in 2..=20 {
        // Eq. 57: s_pl,z = 22 µm/z²
        assert!(
            (pl(z - 1) / (22e-6 / (z * z) as f64) - 1.0).abs() < 1e-6,
            "cycle {z}: {}",
            pl(z - 1)
        );
    }
    // the accumulated plastic displacement approaches s_pl,1 ζ(2) (Fig. 26): after 20
    // cycles Σ 1/z² = 1.596163
    let total = cycles[19]["accumulated_plastic_displacement_m"].as_f64().unwrap();
    let sum: f64 = (1..=20).map(|z| 1.0 / (z * z) as f64).sum();
    assert!((total / (22e-6 * sum) - 1.0).abs() < 1e-6 && (sum - 1.596163).abs() < 1e-6);
    // Eq. 60: the reload tangent of cycle z at O_z is ¼E*√(d Σ_{i<z} s_pl,1/i²); cycle 2's,
    // the one Fig. 27 plots from O_2, is ¼E*√(d·22 µm)
    let d = 1.68e-3;
    let (e_star, _) = route_b_e_star(d);
    assert!(cycles[0]["reload_stiffness_n_per_m"].is_null());
    for z in 2..=20usize {
        let prior: f64 = (1..z).map(|i| 22e-6 / (i * i) as f64).sum();
        let k60 = 0.25 * e_star * (d * prior).sqrt();
        let k = cycles[z - 1]["reload_stiffness_n_per_m"].as_f64().unwrap();
        assert!((k / k60 - 1.0).abs() < 1e-6, "cycle {z}: {k} against Eq. 60's {k60}");
    }
    // cycle 2 from O_2: 222.5 N/mm with Table 3's E* by route B at 1.68 mm; Fig. 27 reads
    // about 310 N/mm, which needs an E* 1.39 times Table 3's (the figure's granule is stiffer)
    let k2 = cycles[1]["reload_stiffness_n_per_m"].as_f64().unwrap();
    assert!((k2 / 222.5e3 - 1.0).abs() < 0.001, "{k2}");
    // e_eq rises from cycle to cycle and saturates (Fig. 28)
    let e: Vec<f64> = cycles
        .iter()
        .map(|c| c["equivalent_restitution"].as_f64().unwrap())
        .collect();
    assert!(e.windows(2).all(|w| w[1] > w[0]) && e[19] > 0.99, "{e:?}");
    // an s_pl,1 in the request is used as given, and refused beyond half the diameter
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.5e-3, "breakage": {"enabled": false},
        "cyclic_hardening": {"first_cycle_plastic_displacement_m": 10e-6}, "program": program});
    let (_, v) = json_of(body).await;
    assert!((v["cycles"][0]["plastic_displacement_m"].as_f64().unwrap() - 10e-6).abs() < 1e-12);
    assert!((v["cycles"][2]["plastic_displacement_m"].as_f64().unwrap() - 10e-6 / 9.0).abs() < 1e-12);
    assert_eq!(
        v["model"]["cyclic_hardening"]["first_cycle_plastic_displacement_m"]["source"],
        "request"
    );
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.5e-3, "breakage": {"enabled": false},
        "cyclic_hardening": {"first_cycle_plastic_displacement_m": 1e-3}, "program": program});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert!(
        v.to_string()
            .contains("/cyclic_hardening/first_cycle_plastic_displacement_m"),
        "{v}"
    );
    // at another diameter the preset's 22 µm does not apply: the law's first cycle, said so
    let body =
        json!({"material": "zeolite_13x", "diameter_m": 1.5e-3, "breakage": {"enabled": false}, "program": program});
    let (_, v) = json_of(body).await;
    let h = &v["model"]["cyclic_hardening"]["first_cycle_plastic_displacement_m"];
    assert!(
        h["value"].is_null() && h["source"].as_str().unwrap().contains("1.68 mm"),
        "{h}"
    );
}

#[tokio::test]
async fn sodium_benzoate_hardens_to_saturation_after_about_25_cycles() {
    // Figs. 23, 24b, 26: sodium benzoate, d = 1.76 mm, 16 N, α = 1.66 (the preset's);
    // the plastic law reloads on its straight unloading line (yield at F = 0) and flows
    let program = json!({"steps": [{"type": "cycle", "count": 30, "steps": load_unload(16.0)}]});
    let body = json!({"material": "sodium_benzoate_coarse", "diameter_m": 1.76e-3, "breakage": {"enabled": false}, "program": program});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let line = v["model_report"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["effect"] == "cyclic_hardening")
        .unwrap();
    assert_eq!(line["included"], true, "{line}");
    let cycles = v["cycles"].as_array().unwrap();
    let pl = |i: usize| cycles[i]["plastic_displacement_m"].as_f64().unwrap();
    assert!(pl(0) > 10e-6, "{}", pl(0));
    for z in 2..=30usize {
        let expect = pl(0) / (z as f64).powf(1.66);
        assert!(
            (pl(z - 1) / expect - 1.0).abs() < 1e-6,
            "cycle {z}: {} against {expect}",
            pl(z - 1)
        );
    }
    // Eq. 57: after 25 cycles s_pl,25/s_pl,1 = 25^−1.66 = 0.004780 — saturated (Fig. 26)
    assert!((pl(24) / pl(0) - 0.004780).abs() < 2e-6, "{}", pl(24) / pl(0));
    let e: Vec<f64> = cycles
        .iter()
        .map(|c| c["equivalent_restitution"].as_f64().unwrap())
        .collect();
    assert!(e[0] < 0.2 && e.windows(2).all(|w| w[1] > w[0]), "{e:?}");
    // cycle 25 adds 0.31 µm to an elastic 0.79 µm (s_el = e_eq,1² s_max of the straight
    // unloading): e_eq² = 0.79/(0.79 + 0.31), e_eq ≈ 0.85, from 0.11 in cycle 1
    assert!((e[24] - 0.848).abs() < 0.01 && e[1] < 0.25, "{e:?}");
}

#[tokio::test]
async fn twenty_cycles_and_a_test_to_breakage_with_presets() {
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "program": {"steps": [{"type": "cycle", "count": 20, "steps": load_unload(7.0)}]}, "breakage": {"enabled": false}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_schema("CompressionResponse", &v);
    let cycles = v["cycles"].as_array().unwrap();
    assert_eq!(cycles.len(), 20);
    for c in cycles {
        let (wl, we) = (
            c["loading_work_j"].as_f64().unwrap(),
            c["elastic_work_j"].as_f64().unwrap(),
        );
        assert!((c["equivalent_restitution"].as_f64().unwrap() - (we / wl).sqrt()).abs() < 1e-12);
        assert!((c["max_force_n"].as_f64().unwrap() - 7.0).abs() < 1e-9);
    }
    // γ-Al2O3 to breakage: F_B drawn from Table 3's 39 ± 7 N (seeded), detected as a drop
    let body = json!({"material": "gamma_alumina", "program": {"steps": [{"type": "load", "until": {"break": true}}]}, "breakage": {"seed": 7}});
    let (s, v) = json_of(body.clone()).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["end_reason"], "break_detected");
    let fb = v["summary"]["breakage_force_n"].as_f64().unwrap();
    assert!(fb > 10.0 && fb < 70.0, "{fb}");
    assert_eq!(v["model"]["breakage_force_n"].as_f64().unwrap(), fb);
    assert!(
        v["events"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["type"] == "break_detected")
    );
    // the same request gives the same bytes
    let (_, w) = json_of(body).await;
    let strip = |mut x: Value| {
        x["solver"]["wall_time_s"] = json!(0);
        x
    };
    assert_eq!(strip(v), strip(w));
    // a pretest to a trigger force: recording starts there, at t = 0
    let body = json!({"material": "gamma_alumina", "program": {"pretest": {"speed_m_per_s": 1e-5, "trigger_force_n": 0.5}, "steps": load_unload(3.0)}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["curve"]["time_s"][0], 0.0);
    assert!((v["curve"]["force_n"][0].as_f64().unwrap() - 0.5).abs() < 1e-9);
}

#[tokio::test]
async fn bad_programs_are_refused_with_their_pointers() {
    let cases = [
        (json!({"steps": []}), "/program/steps"),
        (
            json!({"steps": [{"type": "load", "speed_m_per_s": -1, "until": {"force_n": 1}}]}),
            "/program/steps/0/speed_m_per_s",
        ),
        (
            json!({"steps": [{"type": "load", "speed_m_per_s": 0, "until": {"force_n": 1}}]}),
            "/program/steps/0/speed_m_per_s",
        ),
        (
            json!({"steps": [{"type": "cycle", "count": 1_000_000_000, "steps": load_unload(1.0)}]}),
            "/program/steps/0/count",
        ),
        (
            json!({"steps": [{"type": "hold", "duration_s": 1e7}]}),
            "/program/steps/0/duration_s",
        ),
        (json!({"steps": [{"type": "load"}]}), "/program/steps/0/until"),
        (json!({"steps": [{"type": "jump"}]}), "/program/steps/0/type"),
        (
            json!({"steps": [{"type": "load", "until": {"force_n": 1}, "colour": 2}]}),
            "/program/steps/0/colour",
        ),
        (
            json!({"steps": [{"type": "cycle", "count": 2, "steps": [{"type": "cycle", "count": 2, "steps": [{"type": "cycle", "count": 2, "steps": [{"type": "cycle", "count": 2, "steps": load_unload(1.0)}]}]}]}]}),
            "/program/steps/0/steps/0/steps/0/steps/0/steps",
        ),
        (
            json!({"steps": [{"type": "load", "until": {"force_n": 1e3}}]}),
            "/program/steps/0/until/force_n",
        ),
    ];
    for (program, pointer) in cases {
        let body = json!({"material": "gamma_alumina", "breakage": {"enabled": false}, "program": program});
        let (s, v) = json_of(body).await;
        assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{program}: {v}");
        let fields = error_fields(&v);
        assert!(fields.contains(&pointer), "{pointer} in {fields:?} for {program}");
    }
    // too many samples: refused before computing, with the estimate
    let body = json!({"material": "gamma_alumina", "machine": {"sampling_hz": 100000}, "program": {"steps": [{"type": "cycle", "count": 100, "steps": load_unload(30.0)}]}, "breakage": {"enabled": false}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(v["errors"][0]["field"], "/program");
    assert!(v["detail"].as_str().unwrap().contains("samples"), "{v}");
    // a criterion past the law's validity (each contact pressed past half the radius) is
    // refused before running, never run to the rig's position limit
    let body = json!({"material": "sodium_benzoate_coarse", "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "speed_m_per_s": 1e-3, "until": {"displacement_m": 0.01}}]}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(v["errors"][0]["field"], "/program/steps/0/until/displacement_m");
    assert!(v["detail"].as_str().unwrap().contains("half of the granule's"), "{v}");
}

#[tokio::test]
async fn a_series_of_a_hundred_granules_like_table_3() {
    let resp = app()
        .oneshot(
            Request::post("/api/v1/compression/series")
                .header(header::CONTENT_TYPE, "application/json")
                .body(Body::from(
                    json!({"material": "gamma_alumina", "repeats": 100, "seed": 3, "include_granules": true,
                           "program": {"steps": [{"type": "load", "speed_m_per_s": 1e-4, "until": {"break": true}}]}})
                    .to_string(),
                ))
                .unwrap(),
        )
        .await
        .unwrap();
    assert_eq!(resp.status(), StatusCode::OK);
    let v: Value = serde_json::from_slice(&resp.into_body().collect().await.unwrap().to_bytes()).unwrap();
    assert_schema("CompressionSeriesResponse", &v);
    let m = granulab::materials::library().get("gamma_alumina").unwrap();
    let (mean, std) = (m.breakage_force.value, m.breakage_force.std.unwrap());
    let fb = &v["statistics"]["breakage_force_n"];
    assert_eq!(fb["n"], 100);
    // the drawn breakage forces reproduce Table 3's mean and std within their sampling error
    assert!((fb["mean"].as_f64().unwrap() - mean).abs() < 3.0 * std / 10.0, "{fb}");
    assert!((fb["std"].as_f64().unwrap() / std - 1.0).abs() < 0.3, "{fb}");
    let [lo, hi] = m.diameter_range_m;
    for g in v["granules"].as_array().unwrap() {
        let d = g["diameter_m"].as_f64().unwrap();
        assert!(d >= lo && d <= hi);
        assert_eq!(g["end_reason"], "break_detected");
    }
    // the max force read is the breakage force of each granule
    assert!((v["statistics"]["max_force_n"]["mean"].as_f64().unwrap() - fb["mean"].as_f64().unwrap()).abs() < 1e-9);
}

#[tokio::test]
async fn cyclic_hardening_follows_eqs_54_to_60() {
    // zeolite 13X, d = 1.68 mm, 20 cycles at 7 N (Figs. 27–28); the preset's α = 2
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false},
        "program": {"steps": [{"type": "cycle", "count": 20, "steps": load_unload(7.0)}]}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let hardening = v["model_report"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["effect"] == "cyclic_hardening")
        .unwrap();
    assert_eq!(hardening["included"], true);
    let cycles = v["cycles"].as_array().unwrap();
    let get = |c: &Value, k: &str| c[k].as_f64().unwrap();
    let s_pl1 = get(&cycles[0], "plastic_displacement_m");
    // route B at d = 1.68 mm from Table 3 (F_F, s_F), written out: E* = π p_F √(d/s_F)
    let m = granulab::materials::library().get("zeolite_13x").unwrap();
    let (ff, sf, d) = (
        m.yield_force.as_ref().unwrap().value,
        m.yield_displacement.as_ref().unwrap().value,
        1.68e-3,
    );
    let p_f = 6.0 * ff / (std::f64::consts::PI * d * sf);
    let e_star = std::f64::consts::PI * p_f * (d / sf).sqrt();
    let c = e_star * d.sqrt() / 6.0;
    let mut prior = s_pl1;
    let mut last_e = get(&cycles[0], "equivalent_restitution");
    for (i, cy) in cycles.iter().enumerate().skip(1) {
        let z = (i + 1) as f64;
        // Eq. 57: s_pl,z = s_pl,1/z^α
        let s_pl = s_pl1 / z.powi(2);
        assert!(
            (get(cy, "plastic_displacement_m") / s_pl - 1.0).abs() < 1e-9,
            "cycle {z}"
        );
        // Eq. 54: the elastic work of the cycle on a contact flattened by P, and the
        // loading work W_el + ½(F_amp + F_F) s_pl,z of the plastic increment taken up
        // linearly between the yield force and the amplitude
        let s_el = (7.0 / c + prior.powf(1.5)).powf(2.0 / 3.0) - prior;
        let w_el = c * (0.4 * ((s_el + prior).powf(2.5) - prior.powf(2.5)) - prior.powf(1.5) * s_el);
        let w_l = w_el + 0.5 * (7.0 + ff) * s_pl;
        assert!(
            (get(cy, "elastic_work_j") / w_el - 1.0).abs() < 1e-4,
            "cycle {z}: {} vs {w_el}",
            get(cy, "elastic_work_j")
        );
        assert!((get(cy, "loading_work_j") / w_l - 1.0).abs() < 1e-4, "cycle {z}");
        // e_eq rises to saturation (Fig. 28)
        let e = get(cy, "equivalent_restitution");
        assert!(e > last_e, "cycle {z}: e_eq {e} after {last_e}");
        last_e = e;
        prior += s_pl;
    }
    assert!(last_e > 0.99);
    // Eq. 60: the elastic stiffness at the amplitude rises from cycle to cycle: the
    // elastic displacement at 7 N shrinks
    let s_el = |p: f64| (7.0 / c + p.powf(1.5)).powf(2.0 / 3.0) - p;
    assert!(s_el(prior) < s_el(s_pl1));
    // with hardening off, reloading to the same amplitude is elastic (e_eq = 1)
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": false},
        "program": {"steps": [{"type": "cycle", "count": 3, "steps": load_unload(7.0)}]}});
    let (_, v) = json_of(body).await;
    assert!((v["cycles"][2]["equivalent_restitution"].as_f64().unwrap() - 1.0).abs() < 1e-4);
    // increasing amplitude: above the previous maximum plastic flow resumes (Figs. 29–30)
    let mut steps = Vec::new();
    for f in [2.2, 5.2] {
        steps.push(json!({"type": "cycle", "count": 3, "steps": load_unload(f)}));
    }
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.62e-3, "breakage": {"enabled": false}, "program": {"steps": steps}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let cycles = v["cycles"].as_array().unwrap();
    assert_eq!(cycles.len(), 6);
    let pl: Vec<f64> = cycles.iter().map(|c| get(c, "plastic_displacement_m")).collect();
    // the first cycle at 5.2 N flows plastically far more than the last at 2.2 N
    assert!(pl[3] > 5.0 * pl[2], "{pl:?}");
    assert!((pl[4] / (pl[3] / 4.0) - 1.0).abs() < 1e-9, "{pl:?}");
}

async fn analyse(body: Value) -> (StatusCode, Value) {
    let resp = app()
        .oneshot(
            Request::post("/api/v1/compression/analysis")
                .header(header::CONTENT_TYPE, "application/json")
                .body(Body::from(body.to_string()))
                .unwrap(),
        )
        .await
        .unwrap();
    let s = resp.status();
    (
        s,
        serde_json::from_slice(&resp.into_body().collect().await.unwrap().to_bytes()).unwrap(),
    )
}

#[tokio::test]
async fn analysis_round_trip_recovers_the_parameters() {
    // simulate an elastic-plastic granule with known E1, ν1, p_F on rigid plates, 5 cycles
    // to 12 N with hardening (α = 2), with and without sensor noise; analyse the curve
    let (e1, nu, p_f, d) = (14.5e9, 0.25, 7.215e8, 1.8e-3);
    for noise in [0.0, 0.002] {
        let body = json!({"diameter_m": d, "density_kg_m3": 1040, "plates": "rigid", "breakage": {"enabled": false},
            "law": {"type": "elastic_plastic", "youngs_modulus_pa": e1, "poisson_ratio": nu, "yield_pressure_pa": p_f, "unloading": "hertzian"},
            "cyclic_hardening": {"enabled": true, "alpha": 2.0}, "machine": {"force_noise_n": noise, "seed": 5},
            "program": {"steps": [{"type": "cycle", "count": 5, "steps": load_unload(12.0)}]}});
        let (s, sim) = json_of(body).await;
        assert_eq!(s, StatusCode::OK, "{sim}");
        let (s, a) =
            analyse(json!({"diameter_m": d, "poisson_ratio": nu, "plates": "rigid", "curve": sim["curve"]})).await;
        assert_eq!(s, StatusCode::OK, "{a}");
        let got = a["youngs_modulus_pa"]["value"].as_f64().unwrap();
        let tol = if noise == 0.0 { 1e-6 } else { 0.02 };
        assert!((got / e1 - 1.0).abs() < tol, "noise {noise}: E1 {got}");
        // the yield point: the fitted s_F (Hertz to s_F, Eq. 32 beyond) against Eq. 27 in
        // compression, s_F = 2π²R p_F²/E*² (total of both contacts)
        let e_star = 2.0 * e1 / (1.0 - nu * nu);
        let s_f_total = 2.0 * std::f64::consts::PI.powi(2) * 0.5 * d * p_f * p_f / (e_star * e_star);
        let s_y = a["yield_displacement_m"].as_f64().unwrap();
        let tol = if noise == 0.0 { 0.01 } else { 0.05 };
        assert!(
            (s_y / s_f_total - 1.0).abs() < tol,
            "noise {noise}: {s_y} vs {s_f_total}"
        );
        // the cycles: works and e_eq as the simulation counted them; α and s_pl,1 recovered
        let cycles = a["cycles"].as_array().unwrap();
        assert_eq!(cycles.len(), 5);
        for (c, r) in cycles.iter().zip(sim["cycles"].as_array().unwrap()) {
            let de =
                (c["equivalent_restitution"].as_f64().unwrap() - r["equivalent_restitution"].as_f64().unwrap()).abs();
            assert!(de < if noise == 0.0 { 1e-9 } else { 0.01 }, "noise {noise}: e_eq {de}");
        }
        if noise == 0.0 {
            assert!(
                (a["saturation_alpha"]["value"].as_f64().unwrap() - 2.0).abs() < 1e-6,
                "{}",
                a["saturation_alpha"]
            );
            let spl1 = sim["cycles"][0]["plastic_displacement_m"].as_f64().unwrap();
            assert!((a["first_plastic_displacement_m"]["value"].as_f64().unwrap() / spl1 - 1.0).abs() < 1e-6);
        }
    }
    // a CSV with a units row, and breakage
    let body = json!({"material": "gamma_alumina", "breakage": {"force_n": 30}, "program": {"steps": [{"type": "load", "until": {"break": true}}]}});
    let (_, _, csv) = post(&body, "text/csv").await;
    let (s, a) =
        analyse(json!({"diameter_m": 1.8e-3, "poisson_ratio": 0.25, "csv": String::from_utf8(csv).unwrap()})).await;
    assert_eq!(s, StatusCode::OK, "{a}");
    assert!(
        (a["breakage_force_n"].as_f64().unwrap() - 30.0).abs() < 1e-9,
        "{}",
        a["breakage_force_n"]
    );
    // a bad curve names its field
    let (s, a) = analyse(
        json!({"diameter_m": 1.8e-3, "poisson_ratio": 0.25, "curve": {"displacement_m": [0, 1e-6], "force_n": [0]}}),
    )
    .await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    assert_eq!(a["errors"][0]["field"], "/curve");
}

/// Calibration round trip: the presets' compression k_U were calibrated so that e_eq
/// equals Table 7 at Table 5's load; the rig (quasi-static run, trapezoid works) returns it.
#[tokio::test]
async fn table7_equivalent_restitution_on_the_rig_calibration_round_trip() {
    for (id, force, e_eq) in [
        ("gamma_alumina", 20.0, 0.57),
        ("zeolite_4a", 20.0, 0.50),
        ("zeolite_13x", 7.3, 0.52),
        ("sodium_benzoate_coarse", 11.5, 0.11),
    ] {
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": load_unload(force)}});
        let (s, v) = json_of(body).await;
        assert_eq!(s, StatusCode::OK, "{id}: {v}");
        let e = v["cycles"][0]["equivalent_restitution"].as_f64().unwrap();
        assert!((e - e_eq).abs() < 0.02, "{id}: e_eq = {e}");
    }
}

/// A frame far softer than any testing machine (schemathesis found 5e-324 N/m, whose
/// compliance overflows) is refused at its field; the softest allowed frame, 1 N/m, ends
/// every step at the rig's position limit (the punch travels F/k_frame before the granule
/// carries F) instead of running past it and filling the memory.
#[tokio::test]
async fn a_frame_softer_than_any_machine_is_refused_and_the_softest_allowed_ends_at_the_position_limit() {
    let program = json!({"steps": [{"type": "cycle", "count": 3, "steps": load_unload(5.0)}]});
    let body = json!({"material": "zeolite_13x", "program": program, "machine": {"frame_stiffness_n_per_m": 5e-324}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert_eq!(error_fields(&v), vec!["/machine/frame_stiffness_n_per_m"], "{v}");
    let body = json!({"material": "zeolite_13x", "program": program, "machine": {"frame_stiffness_n_per_m": 1.0}, "breakage": {"enabled": false}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["end_reason"], "position_limit", "{v}");
    // with 1 N/m in series the punch reaches half the diameter, 0.84 mm, at about 0.84 mN:
    // the granule never carries more than that
    let f_max = v["summary"]["max_force_n"].as_f64().unwrap();
    assert!(f_max < 1e-3 * 1.01, "{f_max}");
}

/// The plates' compliance in the model report is this granule's (Eq. 4): the lowering of
/// E* by the rig's steel plates, (1 − ν2²)/E2 over the sum with (1 − ν1²)/E1, from
/// Table 3's E1 — 6.46 % for γ-Al₂O₃, 1.3 % for zeolite 4A — and rigid plates have none.
#[tokio::test]
async fn plate_compliance_is_computed_per_material_and_plates() {
    let line = |v: &Value| {
        v["model_report"]
            .as_array()
            .unwrap()
            .iter()
            .find(|l| l["effect"] == "plate_compliance")
            .unwrap()
            .clone()
    };
    let steel = 0.9375 / 210e9;
    for (material, e1) in [("gamma_alumina", 14.5e9), ("zeolite_4a", 2.7e9)] {
        let body = json!({"material": material, "law": {"type": "hertz"}, "breakage": {"enabled": false}, "program": {"steps": load_unload(1.0)}});
        let (s, v) = json_of(body.clone()).await;
        assert_eq!(s, StatusCode::OK, "{v}");
        let l = line(&v);
        let expected = steel / (0.9375 / e1 + steel);
        assert!(
            (l["estimate"].as_f64().unwrap() / expected - 1.0).abs() < 1e-9,
            "{material}: {l}"
        );
        assert_eq!(l["included"], true);
        let mut rigid = body;
        rigid["plates"] = json!("rigid");
        let (s, v) = json_of(rigid).await;
        assert_eq!(s, StatusCode::OK, "{v}");
        let l = line(&v);
        assert_eq!(
            (l["estimate"].as_f64(), &l["included"]),
            (Some(0.0), &json!(false)),
            "{l}"
        );
        let reason = l["reason"].as_str().unwrap();
        assert!(
            reason.starts_with("rigid plates: no compliance") && !reason.contains("enters E*"),
            "{reason}"
        );
    }
    assert!((steel / (0.9375 / 14.5e9 + steel) - 0.0646).abs() < 5e-4);
}

#[tokio::test]
async fn per_specimen_results_follow_route_b_closed_forms() {
    // γ-Al₂O₃ broken at Table 3's mean 39 N. Below the yield point the rig's curve is
    // Hertz through (s_F, F_F): k_el,g = 2·(3/2)F_F/s_F. Beyond it Eq. 32 with p_F
    // continuous there: F = (3/2)(F_F/s_F)·s·κ_A(s), κ_A = 1 − (1/3)(s_F/s)^{1/3} (Eq. 23),
    // so k_el-pl,g = 2 dF/ds = (3F_F/s_F)(1 − (2/9)(s_F/s)^{1/3}) at F = 0.98 F_B
    let fb = 39.0;
    let body = json!({"material": "gamma_alumina", "breakage": {"force_n": fb}, "program": {"steps": [{"type": "load", "until": {"break": true}}]}});
    let (s, v) = json_of(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let r = &v["results"];
    let num = |k: &str| r[k].as_f64().unwrap_or_else(|| panic!("{k} in {r}"));
    let (ff, sf, sb) = (
        num("yield_force_n"),
        num("yield_displacement_m"),
        num("breakage_displacement_m"),
    );
    // the preset's yield point (Table 3: 8.5 N at 12.5 µm)
    assert!((ff - 8.5).abs() < 1e-9 && (sf - 12.5e-6).abs() < 1e-15, "{ff} {sf}");
    assert_eq!(num("breakage_force_n"), fb);
    let k_el = 3.0 * ff / sf;
    assert!((num("elastic_stiffness_n_per_m") / k_el - 1.0).abs() < 1e-5, "{r}");
    let kappa = 1.0 - (sf / (0.98 * sb)).cbrt() / 3.0;
    assert!((num("area_coefficient_at_breakage") - kappa).abs() < 1e-12, "{r}");
    // Table 3: κ_A = 0.79 (route B: 0.787)
    assert!((kappa - 0.79).abs() < 0.01, "{kappa}");
    let force = |s: f64| 1.5 * ff / sf * s * (1.0 - (sf / s).cbrt() / 3.0);
    let (mut lo, mut hi) = (sf, sb);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if force(mid) < 0.98 * fb { lo = mid } else { hi = mid }
    }
    let s98 = 0.5 * (lo + hi);
    let k_el_pl = k_el * (1.0 - 2.0 / 9.0 * (sf / s98).cbrt());
    assert!(
        (num("elastic_plastic_stiffness_n_per_m") / k_el_pl - 1.0).abs() < 1e-4,
        "{r} vs {k_el_pl}"
    );
    // Table 3: 1819 N/mm measured, 1750 by route B (docs: 3.8 % apart)
    assert!((k_el_pl / 1.75e6 - 1.0).abs() < 0.01, "{k_el_pl}");
    assert_eq!(r["cycles"].as_array().unwrap().len(), 1);
}

#[tokio::test]
async fn a_series_reports_every_per_specimen_value_and_its_csv_in_si_or_lab_units() {
    let req = |units: Option<&str>| {
        let mut b = json!({"material": "gamma_alumina", "repeats": 20, "seed": 5, "include_granules": true,
                           "program": {"steps": [{"type": "load", "speed_m_per_s": 1e-4, "until": {"break": true}}]}});
        if let Some(u) = units {
            b["units"] = json!(u);
        }
        b.to_string()
    };
    let (s, _, body) = post_json("/api/v1/compression/series", &req(None), "application/json").await;
    assert_eq!(s, StatusCode::OK);
    let v: Value = serde_json::from_slice(&body).unwrap();
    assert_schema("CompressionSeriesResponse", &v);
    for k in [
        "yield_force_n",
        "yield_displacement_m",
        "breakage_displacement_m",
        "elastic_stiffness_n_per_m",
        "elastic_plastic_stiffness_n_per_m",
        "area_coefficient_at_breakage",
        "breakage_contact_diameter_m",
        "work_to_breakage_j",
    ] {
        assert_eq!(v["statistics"][k]["n"], 20, "{k}: {}", v["statistics"]);
    }
    let granules = v["granules"].as_array().unwrap();
    for g in granules {
        let k = g["elastic_stiffness_n_per_m"].as_f64().unwrap();
        let (ff, sf) = (
            g["yield_force_n"].as_f64().unwrap(),
            g["yield_displacement_m"].as_f64().unwrap(),
        );
        assert!((k / (3.0 * ff / sf) - 1.0).abs() < 1e-5, "{g}");
    }
    // the CSV of the specimens: header, units row, one row a granule, the same numbers
    let (s, ct, body) = post_json("/api/v1/compression/series", &req(None), "text/csv").await;
    assert_eq!(s, StatusCode::OK);
    assert!(ct.starts_with("text/csv"), "{ct}");
    let text = String::from_utf8(body).unwrap();
    let rows: Vec<Vec<&str>> = text.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 22);
    let col = |rows: &Vec<Vec<&str>>, name: &str| {
        rows[0]
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    let d = col(&rows, "diameter_m");
    assert_eq!(rows[1][d], "m");
    for (i, g) in granules.iter().enumerate() {
        assert_eq!(
            rows[i + 2][d].parse::<f64>().unwrap(),
            g["diameter_m"].as_f64().unwrap()
        );
    }
    // lab units: mm, µm, N, mJ, N/mm
    let (s, _, body) = post_json("/api/v1/compression/series", &req(Some("lab")), "text/csv").await;
    assert_eq!(s, StatusCode::OK);
    let text = String::from_utf8(body).unwrap();
    let lab: Vec<Vec<&str>> = text.lines().map(|l| l.split(',').collect()).collect();
    let (d, w, sb, k) = (
        col(&lab, "diameter_mm"),
        col(&lab, "work_to_breakage_mj"),
        col(&lab, "breakage_displacement_um"),
        col(&lab, "elastic_stiffness_n_per_mm"),
    );
    assert_eq!(
        (lab[1][d], lab[1][w], lab[1][sb], lab[1][k]),
        ("mm", "mJ", "µm", "N/mm")
    );
    for (i, g) in granules.iter().enumerate() {
        let close = |cell: &str, si: &Value, factor: f64| {
            let x: f64 = cell.parse().unwrap();
            assert!(
                (x / (si.as_f64().unwrap() * factor) - 1.0).abs() < 1e-12,
                "{cell} vs {si}"
            );
        };
        close(lab[i + 2][d], &g["diameter_m"], 1e3);
        close(lab[i + 2][w], &g["work_to_breakage_j"], 1e3);
        close(lab[i + 2][sb], &g["breakage_displacement_m"], 1e6);
        close(lab[i + 2][k], &g["elastic_stiffness_n_per_m"], 1e-3);
    }
    // lab units in JSON, or an unknown unit system, are refused at /units
    let (s, _, body) = post_json("/api/v1/compression/series", &req(Some("lab")), "application/json").await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
    let v: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(error_fields(&v), ["/units"]);
    let (s, _, _) = post_json("/api/v1/compression/series", &req(Some("imperial")), "text/csv").await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY);
}
