//! POST /api/v1/compression/analysis on curves written here from closed forms
//! (tests/curves), imperfect the way measured curves are: the values recovered against
//! the values the curves were written from, and the stated standard errors against the
//! real errors over many noise seeds.

mod common;
mod curves;

use axum::body::Body;
use axum::http::StatusCode;
use axum::http::{Request, header};
use common::http::{error_fields, post_json, send};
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
        assert!((0.8..=1.25).contains(&rms), "{name}: RMS of (fit − truth)/σ = {rms:.3}");
    }
}

/// |value − truth| within `k` of its own stated standard error.
fn within(a: &Value, p: &str, truth: f64, k: f64) {
    let (v, se) = (num(a, &format!("{p}/value")), num(a, &format!("{p}/uncertainty")));
    assert!((v - truth).abs() <= k * se, "{p}: {v} ± {se} against {truth}");
}

#[tokio::test]
async fn defect_11_approach_zero_shift_and_preload_leave_e1_and_the_contact_point_right() {
    let g = Granule::gamma_alumina();
    let amp = 4.0 * g.f_f();
    let x_pre = g.displacement_at(0.3);
    let cases = [
        (
            "approach, zero shift +30 µm",
            Measurement {
                zero_shift: 30e-6,
                ..Measurement::default()
            },
        ),
        (
            "approach, zero shift −30 µm",
            Measurement {
                zero_shift: -30e-6,
                ..Measurement::default()
            },
        ),
        (
            "approach, force offset 0.2 N",
            Measurement {
                force_offset: 0.2,
                ..Measurement::default()
            },
        ),
        (
            "preload start at 0.3 N, zeroed there",
            Measurement {
                approach: 0.0,
                preload: 0.3,
                zero_shift: -x_pre,
                ..Measurement::default()
            },
        ),
    ];
    for (name, m) in cases {
        let a = one_cycle(&g, amp, &m).await;
        within(&a, "/youngs_modulus_pa", g.e1, 4.0);
        assert!(num(&a, "/youngs_modulus_pa/uncertainty") < 0.05 * g.e1, "{name}: {a}");
        // the contact point is where x = 0: s = the zero shift
        within(&a, "/contact_displacement_m", m.zero_shift, 4.0);
        within(&a, "/force_offset_n", m.force_offset, 4.0);
        let sf = num(&a, "/yield_displacement_m");
        assert!(
            (sf - g.s_f()).abs() < 4.0 * num(&a, "/standard_errors/yield_displacement_m"),
            "{name}: s_F {sf}"
        );
    }
}

#[tokio::test]
async fn defect_12_a_13x_granule_loaded_to_40_n_yields_near_1_n() {
    let g = Granule::zeolite_13x();
    assert!(
        (g.f_f() - 1.0).abs() < 0.1,
        "the test's granule yields at {} N",
        g.f_f()
    );
    let m = Measurement {
        force_noise: 0.02,
        samples_per_run: 4000,
        ..Measurement::default()
    };
    let a = one_cycle(&g, 40.0, &m).await;
    within(&a, "/youngs_modulus_pa", g.e1, 4.0);
    let ff = num(&a, "/yield_force_n");
    assert!(
        (ff - g.f_f()).abs() < 4.0 * num(&a, "/standard_errors/yield_force_n"),
        "F_F {ff} vs {}",
        g.f_f()
    );
}

#[tokio::test]
async fn defect_13_stiffnesses_cycles_breakage_and_noise() {
    let g = Granule::gamma_alumina();
    let m = Measurement::default();
    // three cycles of rising amplitude with 5 nm displacement noise: three cycles, no break
    let amps = [2.0 * g.f_f(), 3.0 * g.f_f(), 4.0 * g.f_f()];
    let t = program(&g, &amps, None, &m);
    let (s, f) = measure(&t, &m);
    let (st, a) = analyse(body(&g, &s, &f)).await;
    assert_eq!(st, StatusCode::OK, "{a}");
    let cycles = a["cycles"].as_array().unwrap();
    assert_eq!(cycles.len(), 3, "{}", a["cycles"]);
    assert!(
        a["breakage_force_n"].is_null(),
        "a break found on an unload: {}",
        a["breakage_force_n"]
    );
    for (k, (c, truth)) in cycles.iter().zip(&t.cycles).enumerate() {
        within(c, "/unloading_stiffness_n_per_m", truth.3, 4.0);
        within(c, "/residual_displacement_m", truth.2, 4.0);
        assert!(k == 0 || c["plastic_displacement_m"].as_f64().unwrap() > 0.0);
    }
    // k_el-pl at 0.98 F_top of the first loading, from its loading samples: Eq. 30 in
    // compression, dF/ds = πR p_F/2 · (1 − (2/9)(s_F/s)^{1/3}), times 2 (granule stiffness)
    let x98 = g.displacement_at(0.98 * amps[0]);
    let k = 2.0 * std::f64::consts::PI * 0.5 * g.d * g.p_f / 2.0 * (1.0 - 2.0 / 9.0 * (g.s_f() / x98).cbrt());
    let got = num(&a, "/stiffness_elastic_plastic_n_per_m");
    let se = num(&a, "/standard_errors/stiffness_elastic_plastic_n_per_m");
    assert!((got - k).abs() < 4.0 * se + 0.01 * k, "k_el-pl {got} ± {se} vs {k}");
    // a break during loading after two cycles: found at its force, the cycles before kept
    let fb = 6.0 * g.f_f();
    let t = program(&g, &amps[..2], Some(fb), &m);
    let (s, f) = measure(&t, &m);
    let (st, a) = analyse(body(&g, &s, &f)).await;
    assert_eq!(st, StatusCode::OK, "{a}");
    assert_eq!(a["cycles"].as_array().unwrap().len(), 2, "{}", a["cycles"]);
    let got = num(&a, "/breakage_force_n");
    assert!((got - fb).abs() < 5.0 * m.force_noise, "break at {got} vs {fb}");
    // noise alone: no contact
    let noise = Measurement {
        force_noise: 0.01,
        ..Measurement::default()
    };
    let flat = curves::Truth {
        x: (0..2000).map(|i| 1e-8 * i as f64).collect(),
        f: vec![0.0; 2000],
        cycles: vec![],
    };
    let (s, f) = measure(&flat, &noise);
    let (st, a) = analyse(body(&g, &s, &f)).await;
    assert_eq!(st, StatusCode::UNPROCESSABLE_ENTITY, "{a}");
    assert_eq!(error_fields(&a), ["/curve"]);
    assert!(
        a["errors"][0]["message"]
            .as_str()
            .unwrap()
            .starts_with("no contact found"),
        "{a}"
    );
}

fn csv_text(s: &[f64], f: &[f64], sep: &str, comma: bool, sk: f64, fk: f64) -> String {
    let mut out = String::new();
    for (a, b) in s.iter().zip(f) {
        let row = format!("{:.10e}{sep}{:.10e}\n", a / sk, b / fk);
        out.push_str(&if comma { row.replace('.', ",") } else { row });
    }
    out
}

#[tokio::test]
async fn defect_14_units_csv_dialects_and_the_frame_compliance() {
    let g = Granule::gamma_alumina();
    let m = Measurement::default();
    let t = program(&g, &[4.0 * g.f_f()], None, &m);
    let (s, f) = measure(&t, &m);
    let (_, si) = analyse(body(&g, &s, &f)).await;
    let e_si = num(&si, "/youngs_modulus_pa/value");
    let same = |a: &Value, what: &str| {
        let e = num(a, "/youngs_modulus_pa/value");
        assert!((e / e_si - 1.0).abs() < 1e-6, "{what}: E1 {e} vs {e_si}: {a}");
    };
    // a machine export: metadata, ';', decimal comma, a units row in mm and kN
    let csv = format!(
        "Test: granule 7\nOperator;A. B.\nTime;Deformation;Standard force\ns;mm;kN\n{}",
        csv_text(&s, &f, ";", true, 1e-3, 1e3)
            .lines()
            .map(|l| format!("0;{l}\n"))
            .collect::<String>()
    );
    let (st, a) = analyse(json!({"diameter_m": g.d, "poisson_ratio": g.nu, "plates": "rigid", "csv": csv})).await;
    assert_eq!(st, StatusCode::OK, "{a}");
    same(&a, "mm/kN CSV");
    assert_eq!(a["input"]["metadata"], json!(["Test: granule 7", "Operator;A. B."]));
    assert_eq!(a["input"]["decimal_comma"], json!(true));
    // the same as a raw text/csv body, units in the header, parameters in the query
    let raw = format!(
        "Deformation [µm],Force [mN]\n{}",
        csv_text(&s, &f, ",", false, 1e-6, 1e-3)
    );
    let uri = format!(
        "/api/v1/compression/analysis?diameter_m={}&poisson_ratio={}&plates=rigid",
        g.d, g.nu
    );
    let req = Request::post(uri)
        .header(header::CONTENT_TYPE, "text/csv")
        .body(Body::from(raw))
        .unwrap();
    let (st, _, b) = send(req).await;
    let a: Value = serde_json::from_slice(&b).unwrap();
    assert_eq!(st, StatusCode::OK, "{a}");
    same(&a, "raw µm/mN CSV");
    // arrays in the request's units
    let um: Vec<f64> = s.iter().map(|v| v * 1e6).collect();
    let (st, a) = analyse(json!({"diameter_m": g.d, "poisson_ratio": g.nu, "plates": "rigid",
        "units": {"displacement": "µm", "force": "N"}, "curve": {"displacement": um, "force": f}}))
    .await;
    assert_eq!(st, StatusCode::OK, "{a}");
    same(&a, "µm arrays");
    // a CSV stating mm while the request says µm is refused at the units
    let (st, a) = analyse(
        json!({"diameter_m": g.d, "poisson_ratio": g.nu, "units": {"displacement": "µm"},
        "csv": format!("displacement [mm],force [N]\n{}", csv_text(&s, &f, ",", false, 1e-3, 1.0))}),
    )
    .await;
    assert_eq!(st, StatusCode::UNPROCESSABLE_ENTITY, "{a}");
    // a frame of 2e6 N/m in series: corrected for when stated
    let framed = Measurement {
        frame: 5e-7,
        ..Measurement::default()
    };
    let (s, f) = measure(&t, &framed);
    let mut b = body(&g, &s, &f);
    let (_, uncorrected) = analyse(b.clone()).await;
    assert!(
        num(&uncorrected, "/youngs_modulus_pa/value") < 0.9 * g.e1,
        "the frame lowers E1: {uncorrected}"
    );
    b["frame_compliance_m_per_n"] = json!(5e-7);
    let (st, a) = analyse(b).await;
    assert_eq!(st, StatusCode::OK, "{a}");
    within(&a, "/youngs_modulus_pa", g.e1, 4.0);
}
