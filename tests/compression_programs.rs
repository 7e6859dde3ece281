//! Programs off the happy path (issue 20, defects 1–6), through the real router: each
//! step's target checked against the state it starts from before running (422 at the
//! step's pointer, in words), the law's validity, a break during the pretest, the work
//! estimate of the defaults, and force-controlled holds. Expected values from Hertz's
//! closed form written here.

use axum::http::StatusCode;
use serde_json::{Value, json};

mod common;
use common::http::{error_fields, post_json};

async fn compress(body: Value) -> (StatusCode, Value) {
    let (s, _, b) = post_json("/api/v1/compression", &body.to_string(), "application/json").await;
    (s, serde_json::from_slice(&b).unwrap())
}

async fn series(body: Value) -> (StatusCode, Value) {
    let (s, _, b) = post_json("/api/v1/compression/series", &body.to_string(), "application/json").await;
    (s, serde_json::from_slice(&b).unwrap())
}

fn load(f: f64) -> Value {
    json!({"type": "load", "until": {"force_n": f}})
}

fn unload(f: f64) -> Value {
    json!({"type": "unload", "until": {"force_n": f}})
}

/// The message of the error at `pointer` (panics when there is none).
fn message_at<'a>(v: &'a Value, pointer: &str) -> &'a str {
    let errors = v["errors"].as_array().unwrap_or_else(|| panic!("no errors in {v}"));
    errors
        .iter()
        .find(|e| e["field"] == pointer)
        .and_then(|e| e["message"].as_str())
        .unwrap_or_else(|| panic!("{pointer} not in {:?}: {v}", error_fields(v)))
}

/// A refused program: 422 and the message at `pointer`.
async fn refused(body: Value, pointer: &str) -> String {
    let (s, v) = compress(body.clone()).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{body}: {v}");
    message_at(&v, pointer).to_string()
}

/// γ-Al₂O₃ with breakage off and a program.
fn alumina(steps: Value) -> Value {
    json!({"material": "gamma_alumina", "breakage": {"enabled": false}, "program": {"steps": steps}})
}

#[tokio::test]
async fn a_target_the_step_cannot_reach_is_refused_at_its_pointer() {
    // defect 1: load to 5 N, then "unload" to 10 N
    let m = refused(
        alumina(json!([load(5.0), unload(10.0)])),
        "/program/steps/1/until/force_n",
    )
    .await;
    assert!(
        m.contains("5 N") && m.contains("10 N") && m.contains("load step"),
        "{m}"
    );
    // load to 10 N, then "load" to 5 N
    let m = refused(
        alumina(json!([load(10.0), load(5.0)])),
        "/program/steps/1/until/force_n",
    )
    .await;
    assert!(m.contains("already 10 N") && m.contains("unload step"), "{m}");
    // inside a cycle, the pointer is the request's step and the repetition is named
    let cyc =
        json!([load(10.0), unload(2.0), {"type": "cycle", "count": 3, "steps": [load(8.0), unload(3.0), unload(4.0)]}]);
    let m = refused(alumina(cyc), "/program/steps/2/steps/2/until/force_n").await;
    assert!(m.contains("repetition 1"), "{m}");
    // after a pretest the force starts at the trigger force
    let body = json!({"material": "gamma_alumina", "breakage": {"enabled": false},
        "program": {"pretest": {"speed_m_per_s": 1e-5, "trigger_force_n": 2.0}, "steps": [load(1.0)]}});
    let m = refused(body, "/program/steps/0/until/force_n").await;
    assert!(m.contains("already 2 N"), "{m}");
    // a displacement target behind the punch
    let steps = json!([{"type": "load", "until": {"displacement_m": 2e-5}}, {"type": "load", "until": {"displacement_m": 1e-5}}]);
    refused(alumina(steps), "/program/steps/1/until/displacement_m").await;
    // a program whose targets are consistent runs, and its time never runs backwards,
    // even where a position hold relaxed the force below the next unload's target
    let steps = json!([load(10.0), {"type": "hold", "duration_s": 5, "control": "position"}, unload(10.0), unload(0.0), load(10.0), load(12.0)]);
    let (s, v) = compress(alumina(steps)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let t: Vec<f64> = v["curve"]["time_s"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!(t.windows(2).all(|w| w[1] >= w[0]), "time runs backwards");
    let f_max = v["summary"]["max_force_n"].as_f64().unwrap();
    assert!((f_max - 12.0).abs() < 1e-9, "{f_max}");
}

#[tokio::test]
async fn unload_unloaded_rotate_loaded_and_break_with_breakage_off_are_refused() {
    // defect 6: an unload before any load, and after the force is back at 0 N
    let m = refused(alumina(json!([unload(0.0)])), "/program/steps/0/type").await;
    assert!(m.contains("nothing to unload"), "{m}");
    refused(
        alumina(json!([load(5.0), unload(0.0), unload(0.0)])),
        "/program/steps/2/type",
    )
    .await;
    // a rotate under load
    let m = refused(alumina(json!([load(5.0), {"type": "rotate"}])), "/program/steps/1/type").await;
    assert!(
        m.contains("under load") && m.contains("5 N") && m.contains("unload"),
        "{m}"
    );
    // unloaded first, the rotate runs and the next load presses a fresh contact
    let steps = json!([load(5.0), unload(0.0), {"type": "rotate"}, load(5.0), unload(0.0)]);
    let (s, v) = compress(alumina(steps)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!(v["events"].as_array().unwrap().iter().any(|e| e["type"] == "rotated"));
    // defect 3: until break with breakage off, for one test and for a series
    let until_break = json!([{"type": "load", "until": {"break": true}}]);
    let m = refused(alumina(until_break.clone()), "/program/steps/0/until").await;
    assert!(m.contains("breakage is off"), "{m}");
    let (s, v) = series(json!({"material": "gamma_alumina", "repeats": 3, "breakage": {"enabled": false}, "program": {"steps": until_break}})).await;
    assert_eq!(s, StatusCode::UNPROCESSABLE_ENTITY, "{v}");
    assert!(message_at(&v, "/program/steps/0/until").contains("breakage is off"));
    // defect 6: an unknown step type is named as such; a hold without a duration is
    // "required", never NaN
    let m = refused(alumina(json!([{"type": "jump"}])), "/program/steps/0/type").await;
    assert!(
        m.contains("\"jump\"") && m.contains("not a step type") && !m.contains("required"),
        "{m}"
    );
    let m = refused(
        alumina(json!([load(5.0), {"type": "hold"}])),
        "/program/steps/1/duration_s",
    )
    .await;
    assert!(m.contains("required") && !m.contains("NaN"), "{m}");
}

/// Hertz between rigid plates: each contact carries F = 4/3 E* √R (s/2)^{3/2} at a total
/// displacement s (Eq. 10 with the two contacts in series), E* = E/(1 − ν²).
fn hertz_force(s: f64) -> f64 {
    let (e, nu, r): (f64, f64, f64) = (14.5e9, 0.25, 0.9e-3);
    4.0 / 3.0 * e / (1.0 - nu * nu) * r.sqrt() * (0.5 * s).powf(1.5)
}

fn hertz(steps: Value) -> Value {
    json!({"diameter_m": 1.8e-3, "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25},
           "plates": "rigid", "program": {"steps": steps}})
}

fn fast_load(until: Value) -> Value {
    json!([{"type": "load", "speed_m_per_s": 1e-3, "until": until}])
}

#[tokio::test]
async fn a_target_past_the_laws_validity_is_refused_and_one_past_its_warning_limit_warned() {
    // each contact pressed by s/2 against R = d/2: s/R of the law table is s/d; refused
    // above 0.5 (s > 0.9 mm), warned above 0.05 (s > 90 µm)
    let d = 1.8e-3;
    let m = refused(
        hertz(fast_load(json!({"displacement_m": 0.51 * d}))),
        "/program/steps/0/until/displacement_m",
    )
    .await;
    assert!(m.contains("radius") && m.contains("0.5"), "{m}");
    let f_limit = hertz_force(0.5 * d);
    let m = refused(
        hertz(fast_load(json!({"force_n": 1.02 * f_limit}))),
        "/program/steps/0/until/force_n",
    )
    .await;
    assert!(m.contains("hertz") && m.contains("0.5"), "{m}");
    // at s/d = 0.1 the test runs, with a warning that names the ratio
    let (s, v) = compress(hertz(fast_load(json!({"force_n": hertz_force(0.1 * d)})))).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let w = v["warnings"].as_array().unwrap();
    assert!(w.iter().any(|w| w.as_str().unwrap().contains("s/R = 0.1")), "{w:?}");
    // at s/d = 0.04 there is none
    let (s, v) = compress(hertz(fast_load(json!({"force_n": hertz_force(0.04 * d)})))).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert!(v.get("warnings").is_none(), "{}", v["warnings"]);
}

#[tokio::test]
async fn a_break_during_the_pretest_ends_break_detected_with_a_consistent_summary() {
    // defect 2: F_B = 2 N below the pretest's 5 N trigger
    let fb = 2.0;
    let mut body = hertz(json!([{"type": "load", "until": {"break": true}}]));
    body["breakage"] = json!({"force_n": fb});
    body["program"]["pretest"] = json!({"speed_m_per_s": 1e-5, "trigger_force_n": 5.0});
    let (s, v) = compress(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["end_reason"], "break_detected", "{v}");
    assert!(v["end_detail"].as_str().unwrap().contains("pretest"), "{v}");
    let sm = &v["summary"];
    assert!((sm["max_force_n"].as_f64().unwrap() - fb).abs() < 1e-9, "{sm}");
    assert!((sm["breakage_force_n"].as_f64().unwrap() - fb).abs() < 1e-12, "{sm}");
    assert!((v["curve"]["force_n"][0].as_f64().unwrap() - fb).abs() < 1e-9);
    // s_B from Hertz's closed form, and W_B = ∫F ds = F_B s_B / 2.5 for F ∝ s^{3/2}
    let sb = {
        let (e, nu, r): (f64, f64, f64) = (14.5e9, 0.25, 0.9e-3);
        2.0 * (fb / (4.0 / 3.0 * e / (1.0 - nu * nu) * r.sqrt())).powf(2.0 / 3.0)
    };
    let got = sm["breakage_displacement_m"].as_f64().unwrap();
    assert!((got / sb - 1.0).abs() < 1e-6, "{got} vs {sb}");
    let w = sm["work_to_breakage_j"].as_f64().unwrap();
    assert!((w / (fb * sb / 2.5) - 1.0).abs() < 1e-3, "{w} vs {}", fb * sb / 2.5);
}

#[tokio::test]
async fn the_defaults_fit_the_work_estimate_and_a_pretest_too_slow_is_refused_at_its_field() {
    // defect 4: a test to breakage at 100 kHz (about 2.5e5 samples, not the position limit)
    let body = json!({"material": "gamma_alumina", "machine": {"sampling_hz": 1e5}, "program": {"steps": [{"type": "load", "until": {"break": true}}]}});
    let (s, v) = compress(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["end_reason"], "break_detected");
    // s_B at the default 2e-5 m/s and 1e5 Hz, then the default fall (2 ms to 2 % of F_B)
    // until the reading is 80 % below the peak, u = 1 − 0.18/0.98 of the fall time: the
    // samples are s_B/v·f_s + u·t_fall·f_s within a few
    let sb = v["summary"]["breakage_displacement_m"].as_f64().unwrap();
    let n = v["solver"]["samples"].as_f64().unwrap();
    let expected = sb / 2e-5 * 1e5 + (1.0 - 0.18 / 0.98) * 2e-3 * 1e5;
    assert!((n - expected).abs() < 10.0, "{n} vs {expected}");
    // the series' default: 100 granules to breakage at the default speed
    let (s, v) = series(
        json!({"material": "gamma_alumina", "program": {"steps": [{"type": "load", "until": {"break": true}}]}}),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["statistics"]["breakage_force_n"]["n"], 100);
    // a pretest at 1e-15 m/s is refused at its field with the allowed range
    let body = json!({"material": "gamma_alumina", "program": {"pretest": {"speed_m_per_s": 1e-15, "trigger_force_n": 0.5}, "steps": [load(3.0)]}});
    let m = refused(body, "/program/pretest/speed_m_per_s").await;
    assert!(m.contains("1e-9"), "{m}");
}

#[tokio::test]
async fn a_force_controlled_hold_holds_the_force_zero_included() {
    // defect 5: after unloading, a force-controlled hold stays at 0 N within the noise,
    // where a position hold lets the recovering granule press on the punch
    let sigma = 0.01;
    let hold = |control: &str| {
        json!({"material": "gamma_alumina", "breakage": {"enabled": false}, "machine": {"force_noise_n": sigma},
               "program": {"steps": [load(10.0), unload(0.0), {"type": "hold", "duration_s": 10, "control": control}]}})
    };
    let held = |v: &Value| -> Vec<f64> {
        let start = v["events"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["type"] == "hold_start")
            .unwrap()["time_s"]
            .as_f64()
            .unwrap();
        let t = v["curve"]["time_s"].as_array().unwrap();
        let f = v["curve"]["force_n"].as_array().unwrap();
        t.iter()
            .zip(f)
            .filter(|(t, _)| t.as_f64().unwrap() > start)
            .map(|(_, f)| f.as_f64().unwrap())
            .collect()
    };
    let (s, v) = compress(hold("force")).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let f = held(&v);
    assert!(f.len() > 9000, "{}", f.len());
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    assert!(mean.abs() < 4.0 * sigma / (f.len() as f64).sqrt(), "{mean}");
    assert!(f.iter().all(|x| x.abs() < 6.0 * sigma), "a reading beyond 6σ");
    let (s, v) = compress(hold("position")).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let last = *held(&v).last().unwrap();
    assert!(last > 100.0 * sigma, "{last}");
}

#[tokio::test]
async fn a_reversal_pause_holds_the_punch_while_the_force_relaxes_by_creep() {
    // a Hertz granule loaded to 5 N, 10 s pause at the reversal (Fig. 20's machine): the
    // punch stands still, the force relaxes to F·(1 − 0.05·(1 − e^(−t/τ)))^{3/2} with
    // τ = 10 s/ln 20 (docs/PHYSICS.md §5.15: 5 % of the elastic displacement, 95 % of it
    // within 10 s)
    let (f, pause) = (5.0, 10.0);
    let mut body = hertz(json!([load(f), unload(0.0)]));
    body["machine"] = json!({"reversal_pause_s": pause});
    let (s, v) = compress(body).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["model"]["reversal_pause_s"], pause);
    let tr = reversal_time(&v);
    let col = |k: &str| column(&v, k);
    let (t, x, force) = (col("time_s"), col("displacement_m"), col("force_n"));
    let at = t.iter().position(|t| (t - tr).abs() < 1e-9).unwrap();
    let end = t.iter().position(|t| (t - tr - pause).abs() < 1e-9).unwrap();
    assert!(end - at >= 9999, "{} samples in the pause", end - at);
    assert!(
        x[at..=end].iter().all(|xi| *xi == x[at]),
        "the punch moved during the pause"
    );
    let tau = 10.0 / 20f64.ln();
    let expected = f * (1.0 - 0.05 * (1.0 - (-pause / tau).exp())).powf(1.5);
    assert!(
        (force[end] / expected - 1.0).abs() < 1e-9,
        "{} vs {expected}",
        force[end]
    );
    // the unload follows, and the work estimate counted the pause
    assert!(*force.last().unwrap() < 1e-9);
    assert!(v["solver"]["samples"].as_f64().unwrap() > pause * 1000.0);
    // a pause beyond a minute is refused at its field
    let mut body = hertz(json!([load(f), unload(0.0)]));
    body["machine"] = json!({"reversal_pause_s": 100});
    let m = refused(body, "/machine/reversal_pause_s").await;
    assert!(m.contains("60"), "{m}");
}

#[tokio::test]
async fn a_force_controlled_unload_lowers_the_force_at_its_rate_on_the_hertz_curve() {
    // load to 5 N, then unload under force control at 2 N/s: F(t) = 5 − 2(t − t_r) and
    // the punch on Hertz's inverse, s = 2 (F / (4/3 E* √R))^{2/3} (rigid plates)
    let (f, rate) = (5.0, 2.0);
    let steps =
        json!([load(f), {"type": "unload", "control": "force", "force_rate_n_per_s": rate, "until": {"force_n": 0}}]);
    let (s, v) = compress(hertz(steps)).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let tr = reversal_time(&v);
    let col = |k: &str| column(&v, k);
    let (t, x, force) = (col("time_s"), col("displacement_m"), col("force_n"));
    let k = 4.0 / 3.0 * 14.5e9 / (1.0 - 0.0625) * 0.9e-3f64.sqrt();
    let mut n = 0;
    for i in 0..t.len() {
        if t[i] <= tr {
            continue;
        }
        n += 1;
        let expected = (f - rate * (t[i] - tr)).max(0.0);
        assert!(
            (force[i] - expected).abs() < 1e-9,
            "F at {}: {} vs {expected}",
            t[i],
            force[i]
        );
        let s = 2.0 * (expected / k).powf(2.0 / 3.0);
        assert!((x[i] - s).abs() < 1e-12 + 1e-8 * s, "s at {}: {} vs {s}", t[i], x[i]);
    }
    // 2.5 s at 1 kHz
    assert!((n as f64 - f / rate * 1000.0).abs() <= 1.0, "{n} samples");
    assert!(v["events"].as_array().unwrap().iter().any(|e| e["type"] == "unloaded"));
    // a rate out of range is refused at its field
    let steps =
        json!([load(f), {"type": "unload", "control": "force", "force_rate_n_per_s": 0, "until": {"force_n": 0}}]);
    refused(hertz(steps), "/program/steps/1/force_rate_n_per_s").await;
}

#[tokio::test]
async fn breakage_falls_to_a_residual_force_so_the_detection_settings_matter() {
    // F_B = 10 N; the force falls linearly over t_fall to r·F_B: F = F_B (r + (1 − r)(1 − u))
    // with u = (t − t_B)/t_fall, below the threshold (1 − drop/100)·F_B once
    // u > 1 − (1 − drop/100 − r)/(1 − r); the first sample after it (every 1 ms) fires
    let to_break = |breakage: Value, detection: Value| {
        let mut b = hertz(json!([{"type": "load", "speed_m_per_s": 1e-4, "until": {"break": true}}]));
        b["breakage"] = breakage;
        b["break_detection"] = detection;
        b
    };
    let events = |v: &Value, kind: &str| -> Option<f64> {
        v["events"]
            .as_array()
            .unwrap()
            .iter()
            .find(|e| e["type"] == kind)
            .map(|e| e["time_s"].as_f64().unwrap())
    };
    let (fb, t_fall, r) = (10.0, 0.01, 0.3);
    let fall = json!({"force_n": fb, "fall_time_s": t_fall, "residual_fraction": r});
    // 80 % drop: the residual 30 % never falls below 20 %: no detection, the punch runs on
    // to the position limit with the fragments carrying r·F_B
    let (s, v) = compress(to_break(fall.clone(), json!({"drop_percent_of_peak": 80}))).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["end_reason"], "position_limit", "{}", v["end_detail"]);
    assert!(events(&v, "break").is_some() && events(&v, "break_detected").is_none());
    let last = v["curve"]["force_n"]
        .as_array()
        .unwrap()
        .last()
        .unwrap()
        .as_f64()
        .unwrap();
    assert!((last - r * fb).abs() < 1e-9, "{last}");
    // 60 % drop: threshold 4 N, reached at u = 1 − (0.4 − r)/(1 − r) = 6/7 of t_fall
    // (8.57 ms): detected 9 ms after the breakage
    let (s, v) = compress(to_break(fall, json!({"drop_percent_of_peak": 60}))).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["end_reason"], "break_detected");
    let u: f64 = 1.0 - (0.4 - r) / (1.0 - r);
    let expected = (u * t_fall / 1e-3).floor() * 1e-3 + 1e-3;
    let waited = events(&v, "break_detected").unwrap() - events(&v, "break").unwrap();
    assert!((waited - expected).abs() < 1e-9, "{waited} vs {expected}");
    let read = v["curve"]["force_n"]
        .as_array()
        .unwrap()
        .last()
        .unwrap()
        .as_f64()
        .unwrap();
    let f_expected = fb * (r + (1.0 - r) * (1.0 - expected / t_fall));
    assert!((read - f_expected).abs() < 1e-9, "{read} vs {f_expected}");
    // the defaults (2 ms to 2 % of F_B, 80 % drop): u = 1 − (0.2 − 0.02)/0.98, detected
    // 2 ms after the breakage
    let (s, v) = compress(to_break(json!({"force_n": fb}), json!({}))).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["model"]["breakage_fall_time_s"], 0.002);
    assert_eq!(v["model"]["breakage_residual_fraction"], 0.02);
    let waited = events(&v, "break_detected").unwrap() - events(&v, "break").unwrap();
    assert!((waited - 2e-3).abs() < 1e-9, "{waited}");
}

#[tokio::test]
async fn a_test_says_which_granule_it_is_and_offers_the_mean_one() {
    // defect 10: the drawn breakage force with its z-score against Table 3's mean and std
    let m = granulab::materials::library().get("gamma_alumina").unwrap();
    let (mean, std) = (m.breakage_force.value, m.breakage_force.std.unwrap());
    let steps = json!([{"type": "load", "until": {"break": true}}]);
    let (s, v) = compress(json!({"material": "gamma_alumina", "program": {"steps": steps}})).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    let fb = v["model"]["breakage_force_n"].as_f64().unwrap();
    let z = v["model"]["breakage_force_z"].as_f64().unwrap();
    assert!((z - (fb - mean) / std).abs() < 1e-12, "{z}");
    // the mean granule: F_B is Table 3's mean, z = 0
    let (s, v) = compress(json!({"material": "gamma_alumina", "granule": "mean", "program": {"steps": steps}})).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["model"]["breakage_force_n"].as_f64().unwrap(), mean);
    assert_eq!(v["model"]["breakage_force_z"].as_f64().unwrap(), 0.0);
    assert!((v["summary"]["breakage_force_n"].as_f64().unwrap() - mean).abs() < 1e-12);
    // an unknown granule, or the mean one beside a given force, is refused at /granule
    let m = refused(
        json!({"material": "gamma_alumina", "granule": "median", "program": {"steps": steps}}),
        "/granule",
    )
    .await;
    assert!(m.contains("drawn") && m.contains("mean"), "{m}");
    refused(
        json!({"material": "gamma_alumina", "granule": "mean", "breakage": {"force_n": 30}, "program": {"steps": steps}}),
        "/granule",
    )
    .await;
    // with breakage off the name is still read, not ignored (schemathesis found "AAA" accepted)
    refused(
        json!({"material": "gamma_alumina", "granule": "AAA", "breakage": {"enabled": false}, "program": {"steps": steps}}),
        "/granule",
    )
    .await;
}

/// The time of the test's first reversal event, s.
fn reversal_time(v: &Value) -> f64 {
    v["events"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["type"] == "reversal")
        .unwrap()["time_s"]
        .as_f64()
        .unwrap()
}

/// One column of the response's curve.
fn column(v: &Value, k: &str) -> Vec<f64> {
    v["curve"][k]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}
