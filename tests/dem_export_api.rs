//! `POST /api/v1/dem-export` through the real router: the calibration is the impact
//! route's result, the exported models' predictions against closed forms written here,
//! the conventions' sizes against exact ratios, the spec's schema, determinism, and the
//! bad requests named by field.

use serde_json::{Value, json};

mod common;
use common::http::{assert_schema, error_fields, post_json};

async fn post(path: &str, body: &Value) -> (u16, Value) {
    let (s, _, b) = post_json(path, &body.to_string(), "application/json").await;
    (s.as_u16(), serde_json::from_slice(&b).unwrap_or(Value::Null))
}

async fn export(body: Value) -> Value {
    let (s, v) = post("/api/v1/dem-export", &body).await;
    assert_eq!(s, 200, "{v}");
    assert_schema("DemExportResponse", &v);
    v
}

fn param(x: &Value, name: &str) -> f64 {
    x["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == name)
        .unwrap_or_else(|| panic!("no parameter {name}: {}", x["parameters"]))["value"]
        .as_f64()
        .unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[tokio::test]
async fn the_calibration_is_the_impact_routes_result_at_the_check_velocity() {
    for (code, model) in [
        ("lammps", "hertz_tsuji"),
        ("liggghts", "hertz"),
        ("yade", "hertz_mindlin"),
    ] {
        // fitted exactly at the check velocity: the code's model gives the impact route's
        // restitution and contact time there
        let x = export(json!({"material": "zeolite_4a", "code": code, "model": model, "velocities_m_per_s": [3.0, 1.0], "fit": "check_velocity", "check_velocity_m_per_s": 3.0}))
            .await;
        assert_eq!(x["fit"]["mode"], "check_velocity");
        assert_eq!(x["check"]["velocity_m_per_s"], 3.0);
        let (_, imp) = post(
            "/api/v1/impact",
            &json!({"material": "zeolite_4a", "velocity_m_per_s": 3.0}),
        )
        .await;
        let p = &x["predicted"][0];
        assert!(
            rel(p["restitution"].as_f64().unwrap(), imp["restitution"].as_f64().unwrap()) < 1e-9,
            "{code} {model}"
        );
        assert!(
            rel(
                p["contact_time_s"].as_f64().unwrap(),
                imp["contact_time_s"].as_f64().unwrap()
            ) < 1e-9
        );
        let g = &x["mismatch"][1]["granulab"];
        let (_, imp1) = post(
            "/api/v1/impact",
            &json!({"material": "zeolite_4a", "velocity_m_per_s": 1.0}),
        )
        .await;
        assert!(
            rel(
                g["restitution"].as_f64().unwrap(),
                imp1["restitution"].as_f64().unwrap()
            ) < 1e-12
        );
        assert!(x["input"].as_str().unwrap().contains("granulab_check e="));
        // the calibration says what its impact modelled, as the impact route does
        assert_eq!(x["calibration"]["model_report"], imp["model_report"]);
    }
}

/// Linear spring-dashpot with tension: e = exp(−γπ/ω_d), t_c = π/ω_d, the same at every
/// velocity; LAMMPS hooke's dashpot is η_n0·m.
#[tokio::test]
async fn lammps_hooke_predictions_follow_the_linear_dashpot_closed_form() {
    let x = export(
        json!({"material": "gamma_alumina", "code": "lammps", "model": "hooke", "velocities_m_per_s": [2.0, 0.5, 4.0]}),
    )
    .await;
    let m = x["calibration"]["mass_kg"].as_f64().unwrap();
    let (k, eta) = (param(&x, "k_n"), param(&x, "η_n0"));
    let gamma = eta / 2.0;
    let wd = (k / m - gamma * gamma).sqrt();
    for p in x["predicted"].as_array().unwrap() {
        assert!(
            rel(
                p["restitution"].as_f64().unwrap(),
                (-gamma * std::f64::consts::PI / wd).exp()
            ) < 1e-8,
            "{p}"
        );
        assert!(
            rel(p["contact_time_s"].as_f64().unwrap(), std::f64::consts::PI / wd) < 1e-8,
            "{p}"
        );
    }
}

/// LIGGGHTS hooke: k_n = (16/15)√R·Y*·(15 m V²/(16√R Y*))^(1/5), γ_n from e; with tension
/// the restitution is the input's.
#[tokio::test]
async fn liggghts_hooke_stiffness_from_the_characteristic_velocity() {
    let x = export(
        json!({"material": "zeolite_13x", "code": "liggghts", "model": "hooke", "velocities_m_per_s": [1.5, 3.0]}),
    )
    .await;
    let m = x["calibration"]["mass_kg"].as_f64().unwrap();
    let r = x["calibration"]["diameter_m"].as_f64().unwrap() / 2.0;
    let (y1, y2) = (
        param(&x, "youngsModulus (type 1, granule)"),
        param(&x, "youngsModulus (type 2, wall)"),
    );
    let (n1, n2) = (
        param(&x, "poissonsRatio (type 1, granule)"),
        param(&x, "poissonsRatio (type 2, wall)"),
    );
    let e = param(&x, "coefficientRestitution (1–2)");
    let v = param(&x, "characteristicVelocity");
    assert_eq!(v, 1.5);
    let y = 1.0 / ((1.0 - n1 * n1) / y1 + (1.0 - n2 * n2) / y2);
    let kn = 16.0 / 15.0 * r.sqrt() * y * (15.0 * m * v * v / (16.0 * r.sqrt() * y)).powf(0.2);
    let pi = std::f64::consts::PI;
    let gn = (4.0 * m * kn / (1.0 + (pi / e.ln()).powi(2))).sqrt();
    let wd = (kn / m - (gn / (2.0 * m)).powi(2)).sqrt();
    for p in x["predicted"].as_array().unwrap() {
        assert!(rel(p["restitution"].as_f64().unwrap(), e) < 1e-8, "{p}");
        assert!(rel(p["contact_time_s"].as_f64().unwrap(), pi / wd) < 1e-8, "{p}");
    }
}

/// Yade's ViscElMat against a wall: k and c halved, the force clipped at zero; the
/// clipped linear dashpot in closed form: x = A e^(−γt) sin ωt until k x + c ẋ = 0, where
/// the force ends.
#[tokio::test]
async fn yade_viscoelastic_wall_contact_in_closed_form() {
    let x = export(json!({"material": "sodium_benzoate_fine", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1.0]})).await;
    let m = x["calibration"]["mass_kg"].as_f64().unwrap();
    let (tc_in, en) = (param(&x, "ViscElMat.tc"), param(&x, "ViscElMat.en"));
    let pi = std::f64::consts::PI;
    let k = 0.5 * m * (pi * pi + en.ln().powi(2)) / (tc_in * tc_in);
    let c = 0.5 * m * (-2.0 * en.ln()) / tc_in;
    let gamma = c / (2.0 * m);
    let w = (k / m - gamma * gamma).sqrt();
    // k sin ωt + c(ω cos ωt − γ sin ωt) = 0, ωt in (π/2, π)
    let t0 = (pi + (-c * w / (k - c * gamma)).atan()) / w;
    let a = 1.0 / w; // unit impact speed
    let xs = a * (-gamma * t0).exp() * (w * t0).sin();
    let vs = a * (-gamma * t0).exp() * (w * (w * t0).cos() - gamma * (w * t0).sin());
    let p = &x["predicted"][0];
    assert!(rel(p["restitution"].as_f64().unwrap(), -vs) < 1e-8, "{p} {}", -vs);
    // the contact time is the force's duration (the clip ends it at t0)
    assert!(rel(p["contact_time_s"].as_f64().unwrap(), t0) < 1e-8, "{p} {xs}");
    // the calibrated restitution and contact time are realised, not the material's en, tc
    let conv: Vec<&str> = x["conventions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap())
        .collect();
    assert!(conv.contains(&"wall_halves_stiffness_and_damping"), "{conv:?}");
    assert!(
        x["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().contains("m/2"))
    );
}

/// Yade Hertz–Mindlin's wall radius: R* = R/2 lengthens the contact by 2^(1/5) exactly
/// (the dashpot scales with √k_n, so the law is scale-free).
#[tokio::test]
async fn yade_wall_radius_lengthens_the_contact_by_two_to_the_fifth() {
    let x = export(
        json!({"material": "gamma_alumina", "code": "yade", "model": "hertz_mindlin", "velocities_m_per_s": [2.0]}),
    )
    .await;
    let c = x["conventions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "wall_radius")
        .unwrap()
        .clone();
    assert!(
        (c["relative_size"].as_f64().unwrap() - (2f64.powf(0.2) - 1.0)).abs() < 1e-6,
        "{c}"
    );
}

/// LAMMPS hertz/material's (1−ν): the spring is (1+ν) times stiffer; for the undamped
/// Hertz part the contact time scales as k^(−2/5).
#[tokio::test]
async fn lammps_hertz_material_poisson_quirk_sized() {
    let x = export(json!({"material": "zeolite_4a", "code": "lammps", "model": "hertz_tsuji", "velocities_m_per_s": [2.0], "poisson_ratio": 0.3})).await;
    let c = x["conventions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "hertz_material_poisson")
        .unwrap()
        .clone();
    let expected = 1.3f64.powf(-0.4) - 1.0;
    assert!(
        (c["relative_size"].as_f64().unwrap() - expected).abs() < 0.01,
        "{c} against {expected}"
    );
    assert_eq!(param(&x, "ν"), 0.3);
    assert_eq!(x["calibration"]["poisson_ratio_source"], "the request");
    let t = x["conventions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "tsuji_restitution")
        .unwrap()
        .clone();
    assert!(
        t["relative_size"].as_f64().unwrap() > 0.01,
        "Tsuji's polynomial gives more than the e written: {t}"
    );
}

/// LIGGGHTS thornton_ning in closed form (written here): Hertz K = (4/3)Y*√R to
/// δ_y = a_y²/R, slope 2Y*a_y beyond; unloading F_max − K(δ_max^1.5 − δ^1.5) to zero;
/// e² = W_unloading/W_loading; and its unloading against Thornton's (1997) e(v/v_y).
#[tokio::test]
async fn liggghts_thornton_ning_in_closed_form() {
    let x = export(json!({"material": "zeolite_13x", "law": {"type": "elastic_plastic"}, "code": "liggghts", "model": "thornton_ning", "velocities_m_per_s": [4.0, 2.0, 5.0], "check_velocity_m_per_s": 4.0})).await;
    let m = x["calibration"]["mass_kg"].as_f64().unwrap();
    let rho = x["calibration"]["density_kg_m3"].as_f64().unwrap();
    let r = x["calibration"]["diameter_m"].as_f64().unwrap() / 2.0;
    let (y1, y2) = (
        param(&x, "youngsModulus (type 1, granule)"),
        param(&x, "youngsModulus (type 2, wall)"),
    );
    let (n1, n2) = (
        param(&x, "poissonsRatio (type 1, granule)"),
        param(&x, "poissonsRatio (type 2, wall)"),
    );
    let y = 1.0 / ((1.0 - n1 * n1) / y1 + (1.0 - n2 * n2) / y2);
    let ay = param(&x, "coefficientYieldRatio (type 1)") * r;
    let k = 4.0 / 3.0 * y * r.sqrt();
    let (dy, kp) = (ay * ay / r, 2.0 * y * ay);
    let fy = k * dy.powf(1.5);
    for p in x["predicted"].as_array().unwrap() {
        let v = p["velocity_m_per_s"].as_f64().unwrap();
        let w = 0.5 * m * v * v;
        let wy = 0.4 * k * dy.powf(2.5);
        assert!(w > wy, "the check velocities yield");
        let dm = dy + (-fy + (fy * fy + 2.0 * kp * (w - wy)).sqrt()) / kp;
        let fm = fy + kp * (dm - dy);
        let d0 = (dm.powf(1.5) - fm / k).powf(2.0 / 3.0);
        let w_un = (fm - k * dm.powf(1.5)) * (dm - d0) + 0.4 * k * (dm.powf(2.5) - d0.powf(2.5));
        assert!(rel(p["restitution"].as_f64().unwrap(), (w_un / w).sqrt()) < 1e-8, "{p}");
        assert!(rel(p["max_force_n"].as_f64().unwrap(), fm) < 1e-9, "{p}");
    }
    // Thornton (1997) with the same yield: σ_y = 2Y*a_y/(πR), v_y = (πσ_y/(2Y*))²√(2σ_y/(5ρ))
    let pi = std::f64::consts::PI;
    let sy = 2.0 * y * ay / (pi * r);
    let vy = (pi * sy / (2.0 * y)).powi(2) * (2.0 * sy / (5.0 * rho)).sqrt();
    let q = vy / 4.0;
    let e_thornton = (6.0 * 3f64.sqrt() / 5.0).sqrt()
        * (1.0 - q * q / 6.0).sqrt()
        * (q / (q + 2.0 * (1.2 - q * q / 5.0).sqrt())).powf(0.25);
    let c = x["conventions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "unloading_radius")
        .unwrap()
        .clone();
    let e0 = x["predicted"][0]["restitution"].as_f64().unwrap();
    assert!(
        (c["relative_size"].as_f64().unwrap() - (e0 / e_thornton - 1.0)).abs() < 1e-8,
        "{c}"
    );
    assert!(
        c["relative_size"].as_f64().unwrap() < -0.01,
        "the code unloads below Thornton: {c}"
    );
}

#[tokio::test]
async fn measured_restitution_replaces_the_laws_and_the_step_is_stable() {
    let x = export(json!({"material": "zeolite_13x", "code": "liggghts", "model": "hertz", "velocities_m_per_s": [2.0, 4.0], "measured_restitution": 0.644, "svg": true})).await;
    for m in x["mismatch"].as_array().unwrap() {
        assert!(rel(m["granulab"]["restitution"].as_f64().unwrap(), 0.644) < 1e-15);
    }
    assert!(rel(x["predicted"][0]["restitution"].as_f64().unwrap(), 0.644) < 1e-9);
    // LIGGGHTS' hertz damping gives a velocity-independent restitution
    assert!(rel(x["predicted"][1]["restitution"].as_f64().unwrap(), 0.644) < 1e-6);
    let t = &x["timestep"];
    assert!(t["stability_margin"].as_f64().unwrap() > 5.0, "{t}");
    assert!(t["restitution_error_at_timestep"].as_f64().unwrap().abs() < 0.01, "{t}");
    assert!(x["chart_svg"].as_str().unwrap().starts_with("<svg"));
}

#[tokio::test]
async fn the_same_request_gives_the_same_bytes() {
    let body =
        json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1.0, 2.0]})
            .to_string();
    let (_, _, a) = post_json("/api/v1/dem-export", &body, "application/json").await;
    let (_, _, b) = post_json("/api/v1/dem-export", &body, "application/json").await;
    assert_eq!(a, b);
}

#[tokio::test]
async fn bad_requests_name_their_fields() {
    let cases = [
        (
            json!({"material": "gamma_alumina", "code": "pfc", "model": "hooke", "velocities_m_per_s": [1]}),
            "/code",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "hooke", "velocities_m_per_s": [1]}),
            "/model",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": []}),
            "/velocities_m_per_s",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1, -2]}),
            "/velocities_m_per_s/1",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1], "angle_deg": 30}),
            "/angle_deg",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1], "velocity_m_per_s": 2}),
            "/velocity_m_per_s",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1], "measured_restitution": 1.5}),
            "/measured_restitution",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1], "poisson_ratio": 0.7}),
            "/poisson_ratio",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1], "target": {"youngs_modulus_pa": 1e9, "poisson_ratio": 0.3, "diameter_m": 1e-3, "density_kg_m3": 1000}}),
            "/target",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1], "colour": "red"}),
            "/colour",
        ),
        (
            json!({"code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1]}),
            "/law",
        ),
        // Tsuji's polynomial stops at α = 1.27: LAMMPS' tsuji damping cannot go this low;
        // the cause is the restitution asked for
        (
            json!({"material": "gamma_alumina", "code": "lammps", "model": "hertz_tsuji", "velocities_m_per_s": [1], "measured_restitution": 0.05}),
            "/measured_restitution",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1, 2], "check_velocity_m_per_s": 3}),
            "/check_velocity_m_per_s",
        ),
        (
            json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1, 2], "fit": "first"}),
            "/fit",
        ),
    ];
    for (body, field) in cases {
        let (s, v) = post("/api/v1/dem-export", &body).await;
        assert_eq!(s, 422, "{body}: {v}");
        assert!(error_fields(&v).contains(&field), "{body}: {v}");
        let text = v.to_string();
        assert!(!text.contains("f64") && !text.contains("Option<"), "{text}");
    }
}

/// Defect 3: the fit used the first velocity only. Over the range (the default), the
/// parameters do not depend on the order of the list, for every code.
#[tokio::test]
async fn reordering_the_velocities_does_not_change_the_parameters() {
    for (code, model) in [
        ("lammps", "hertz_tsuji"),
        ("lammps", "hooke"),
        ("liggghts", "hooke"),
        ("liggghts", "thornton_ning"),
        ("yade", "viscoelastic"),
    ] {
        let a = export(json!({"material": "gamma_alumina", "code": code, "model": model, "velocities_m_per_s": [1.0, 3.0, 5.0, 8.0]})).await;
        let b = export(json!({"material": "gamma_alumina", "code": code, "model": model, "velocities_m_per_s": [8.0, 1.0, 5.0, 3.0]})).await;
        assert_eq!(a["parameters"], b["parameters"], "{code} {model}");
        assert_eq!(a["input"], b["input"], "{code} {model}");
        assert_eq!(a["fit"]["mode"], "range");
        // the check velocity is the slowest of the range unless given
        assert_eq!(a["check"]["velocity_m_per_s"], 1.0);
    }
}

/// Defect 3: an elastic law exported to thornton_ning yielded just above the check
/// velocity (e = 0.60 at 8 m/s where the law gives 1). Fitted over the range it stays
/// elastic at every velocity of the range; fitted at the check velocity only it does not.
#[tokio::test]
async fn an_elastic_law_exported_to_thornton_ning_stays_elastic_over_the_range() {
    let body = |fit: &str| json!({"material": "gamma_alumina", "law": {"type": "hertz"}, "code": "liggghts", "model": "thornton_ning", "velocities_m_per_s": [1.0, 2.0, 4.0, 8.0], "fit": fit});
    let x = export(body("range")).await;
    for m in x["mismatch"].as_array().unwrap() {
        assert!(rel(m["granulab"]["restitution"].as_f64().unwrap(), 1.0) < 1e-6, "{m}");
        assert!(
            m["restitution_relative_difference"].as_f64().unwrap().abs() < 1e-6,
            "{m}"
        );
        assert!(
            m["contact_time_relative_difference"].as_f64().unwrap().abs() < 1e-3,
            "{m}"
        );
    }
    let old = export(body("check_velocity")).await;
    assert!(
        old["predicted"][3]["restitution"].as_f64().unwrap() < 0.9,
        "{}",
        old["predicted"]
    );
}

/// The weights stated: LAMMPS hooke's linear spring-dashpot gives a restitution and a
/// contact time that do not depend on the velocity, and any pair of them, so the least
/// squares of the relative errors have closed forms: e* = Σ(1/e_i)/Σ(1/e_i²), the same
/// for t_c. granulab's elastic-plastic law makes e_i and t_c,i vary over the range.
#[tokio::test]
async fn lammps_hooke_range_fit_is_the_least_squares_closed_form() {
    let x = export(json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "code": "lammps", "model": "hooke", "velocities_m_per_s": [0.5, 2.0, 4.0, 10.0]})).await;
    let ls = |key: &str| {
        let v: Vec<f64> = x["mismatch"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["granulab"][key].as_f64().unwrap())
            .collect();
        v.iter().map(|a| 1.0 / a).sum::<f64>() / v.iter().map(|a| 1.0 / (a * a)).sum::<f64>()
    };
    let (e_ls, tc_ls) = (ls("restitution"), ls("contact_time_s"));
    let spread = x["mismatch"][0]["granulab"]["restitution"].as_f64().unwrap()
        / x["mismatch"][3]["granulab"]["restitution"].as_f64().unwrap();
    assert!(spread > 1.05, "the law's restitution varies over the range: {spread}");
    for p in x["predicted"].as_array().unwrap() {
        assert!(
            rel(p["restitution"].as_f64().unwrap(), e_ls) < 1e-6,
            "{p} against {e_ls}"
        );
        assert!(
            rel(p["contact_time_s"].as_f64().unwrap(), tc_ls) < 1e-6,
            "{p} against {tc_ls}"
        );
    }
    assert!(x["fit"]["weights"].as_str().unwrap().contains("weighted equally"));
}

/// Defect 4: hooke_hysteresis with a measured restitution of 0.01 recommended a step
/// 2.7 times its own stability limit. The step is now at most the limit over the stated
/// margin, and the coarser steps are tabulated.
#[tokio::test]
async fn the_recommended_step_keeps_its_stability_margin() {
    let x = export(json!({"material": "gamma_alumina", "code": "liggghts", "model": "hooke_hysteresis", "velocities_m_per_s": [1.0, 2.0], "measured_restitution": 0.01})).await;
    let t = &x["timestep"];
    let margin = t["minimum_stability_margin"].as_f64().unwrap();
    assert!(margin >= 2.0, "{t}");
    assert!(t["stability_margin"].as_f64().unwrap() >= margin * (1.0 - 1e-12), "{t}");
    assert_eq!(t["limited_by_stability"], true, "{t}");
    assert!(
        x["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().contains("stability limit")),
        "{}",
        x["warnings"]
    );
    let rows = t["coarser"].as_array().unwrap();
    let multiples: Vec<f64> = rows.iter().map(|r| r["multiple"].as_f64().unwrap()).collect();
    assert_eq!(multiples, [1.0, 2.0, 5.0, 10.0]);
    for r in rows {
        let k = r["multiple"].as_f64().unwrap();
        assert!(rel(r["timestep_s"].as_f64().unwrap(), k * t["timestep_s"].as_f64().unwrap()) < 1e-12);
    }
}

/// Defect 4: the stated errors of a step are velocity Verlet's. For LAMMPS hooke (a
/// linear spring-dashpot with tension) the test steps the impact itself — velocity
/// Verlet with the force at the half-step velocity, the contact counted as the steps
/// with a force — at each tabulated step, and compares; the contact time's error is
/// warned when it exceeds 1e-3, with its measured order.
#[tokio::test]
async fn the_step_errors_are_velocity_verlets_on_the_codes_law() {
    let x = export(
        json!({"material": "gamma_alumina", "code": "lammps", "model": "hooke", "velocities_m_per_s": [1.0, 2.0]}),
    )
    .await;
    let m = x["calibration"]["mass_kg"].as_f64().unwrap();
    let (k, eta) = (param(&x, "k_n"), param(&x, "η_n0"));
    let c = eta * m;
    let pi = std::f64::consts::PI;
    let gamma = c / (2.0 * m);
    let wd = (k / m - gamma * gamma).sqrt();
    let (e_exact, tc_exact) = ((-gamma * pi / wd).exp(), pi / wd);
    let verlet = |h: f64| {
        let (mut x, mut v, mut a, mut n) = (0.0_f64, 1.0_f64, 0.0_f64, 0u64);
        loop {
            let vh = v + 0.5 * h * a;
            x += h * vh;
            let f = if x > 0.0 { k * x + c * vh } else { 0.0 };
            a = -f / m;
            v = vh + 0.5 * h * a;
            if x < 0.0 && v < 0.0 {
                return (-v, n as f64 * h);
            }
            if f != 0.0 {
                n += 1;
            }
        }
    };
    let t = &x["timestep"];
    for r in t["coarser"].as_array().unwrap() {
        let h = r["timestep_s"].as_f64().unwrap();
        let (e, tc) = verlet(h);
        let de = r["restitution_error"].as_f64().unwrap();
        let dtc = r["contact_time_error"].as_f64().unwrap();
        assert!((de - (e / e_exact - 1.0)).abs() < 1e-9, "{r}: {}", e / e_exact - 1.0);
        assert!(
            (dtc - (tc / tc_exact - 1.0)).abs() < 1e-9,
            "{r}: {}",
            tc / tc_exact - 1.0
        );
    }
    let tc_err = t["contact_time_error_at_timestep"].as_f64().unwrap();
    if tc_err.abs() > 1e-3 {
        assert!(
            x["warnings"]
                .as_array()
                .unwrap()
                .iter()
                .any(|w| w.as_str().unwrap().contains("contact time by")),
            "{}",
            x["warnings"]
        );
    }
    // the order: the slope of ln|error| against ln dt over the stable rows, from the
    // test's own stepping
    let pts: Vec<(f64, f64)> = t["coarser"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["stability_margin"].as_f64().unwrap() > 2.0)
        .map(|r| {
            let h = r["timestep_s"].as_f64().unwrap();
            (h.ln(), (verlet(h).0 / e_exact - 1.0).abs().ln())
        })
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let slope =
        pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>() / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    let order = t["restitution_error_order"].as_f64().unwrap();
    assert!((order - slope).abs() < 1e-6, "{order} against {slope}");
    assert!(t["contact_time_error_order"].is_number(), "{t}");
}

/// Defect 5: the exported moduli are not the granule's, and the response says why in
/// one line; a fit that cannot reach its target names the field and the value.
#[tokio::test]
async fn the_response_says_why_the_moduli_differ_and_failures_name_their_cause() {
    for (code, model) in [
        ("lammps", "hertz_tsuji"),
        ("yade", "hertz_mindlin"),
        ("liggghts", "hertz"),
    ] {
        let x = export(json!({"material": "gamma_alumina", "code": code, "model": model, "velocities_m_per_s": [1.0]}))
            .await;
        let note = x["stiffness_note"].as_str().unwrap();
        assert!(
            note.contains("not the granule's Young's modulus") && !note.contains('\n'),
            "{note}"
        );
    }
    let (s, v) = post(
        "/api/v1/dem-export",
        &json!({"material": "gamma_alumina", "code": "liggghts", "model": "hooke", "velocities_m_per_s": [1.0], "measured_restitution": 0.02}),
    )
    .await;
    assert_eq!(s, 422, "{v}");
    assert!(error_fields(&v).contains(&"/measured_restitution"), "{v}");
    assert!(v["detail"].as_str().unwrap().contains("0.02"), "{v}");
}

/// The granule–granule calibration is the impact of two identical granules: for a Hertz
/// granule of E1 = 2 GPa, ν1 = 0.25, the usual E* = E1/(2(1−ν1²)), R* = R/2, m* = m/2 and
/// t_c = 2.943·(15m*/(16E*√R*))^(2/5)·v^(−1/5), e = 1 (Hertz' closed form, written here).
/// LAMMPS' pair `hooke` then follows the linear dashpot on m* = m/2: ω_d² = k_n/m* − (η/2)².
#[tokio::test]
async fn particle_contact_is_two_identical_granules() {
    let (e1, nu) = (2e9, 0.25);
    let law = json!({"type": "hertz", "youngs_modulus_pa": e1, "poisson_ratio": nu});
    let x = export(json!({"material": "gamma_alumina", "law": law, "code": "lammps", "model": "hooke", "velocities_m_per_s": [1.0, 3.0], "contacts": ["particle"]})).await;
    assert_eq!(x["contacts"], json!(["particle"]));
    assert!(
        x.get("parameters").is_none() && x.get("input").is_none(),
        "no wall export asked"
    );
    let p = &x["particle"];
    let m = x["calibration"]["mass_kg"].as_f64().unwrap();
    let r = 0.5 * x["calibration"]["diameter_m"].as_f64().unwrap();
    let (m_star, r_star, e_star) = (0.5 * m, 0.5 * r, e1 / (2.0 * (1.0 - nu * nu)));
    for row in p["mismatch"].as_array().unwrap() {
        let v = row["velocity_m_per_s"].as_f64().unwrap();
        let g = &row["granulab"];
        let s_max = (15.0 * m_star * v * v / (16.0 * e_star * r_star.sqrt())).powf(0.4);
        let tc = 2.943_275 * s_max / v;
        assert!(
            rel(g["contact_time_s"].as_f64().unwrap(), tc) < 1e-4,
            "{row} against {tc}"
        );
        assert!((g["restitution"].as_f64().unwrap() - 1.0).abs() < 1e-6, "{row}");
    }
    let (k, eta) = (param(p, "k_n"), param(p, "η_n0"));
    let wd = (k / m_star - eta * eta / 4.0).sqrt();
    for q in p["predicted"].as_array().unwrap() {
        assert!(
            rel(q["contact_time_s"].as_f64().unwrap(), std::f64::consts::PI / wd) < 1e-8,
            "{q}"
        );
        assert!(
            rel(
                q["restitution"].as_f64().unwrap(),
                (-eta / 2.0 * std::f64::consts::PI / wd).exp()
            ) < 1e-8
        );
    }
    assert!(p["input"].as_str().unwrap().contains("pair_style granular"));
    assert_eq!(p["check"]["file_name"], "in.granulab_pair_check");
}

#[tokio::test]
async fn contacts_are_checked_at_their_index() {
    for (contacts, field) in [
        (json!(["wall", "wall"]), "/contacts/1"),
        (json!(["floor"]), "/contacts/0"),
        (json!([]), "/contacts"),
    ] {
        let body = json!({"material": "gamma_alumina", "code": "yade", "model": "viscoelastic", "velocities_m_per_s": [1], "contacts": contacts});
        let (s, v) = post("/api/v1/dem-export", &body).await;
        assert_eq!(s, 422, "{v}");
        assert_eq!(error_fields(&v), vec![field], "{v}");
    }
}

/// LIGGGHTS and Yade hold one modulus per granule type or material: the particle export
/// says that the wall and pair sets do not combine; LAMMPS takes them separately.
#[tokio::test]
async fn the_particle_export_says_how_it_sits_beside_the_wall_export() {
    for (code, model, says) in [
        ("liggghts", "hertz", "one youngsModulus per atom type"),
        ("yade", "viscoelastic", "same sphere material"),
        (
            "lammps",
            "hertz_tsuji",
            "LAMMPS takes the wall's (fix wall/gran) separately",
        ),
    ] {
        let x =
            export(json!({"material": "zeolite_13x", "code": code, "model": model, "velocities_m_per_s": [1.0, 2.0]}))
                .await;
        assert_eq!(x["contacts"], json!(["wall", "particle"]));
        let w = x["particle"]["warnings"].as_array().unwrap();
        assert!(w.iter().any(|s| s.as_str().unwrap().contains(says)), "{code}: {w:?}");
        // the wall export's own inputs differ from the pair's (the codes' conventions differ)
        assert_ne!(x["parameters"], x["particle"]["parameters"], "{code}");
    }
}
