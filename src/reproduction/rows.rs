//! The rows of the report: each a number of the paper, the request that computes it, the
//! tolerance and the status expected, stated here before anything is computed.

use serde_json::{Value, json};

/// What a row is expected to show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect {
    /// Within the tolerance (else the row reads `not_reproduced`).
    Reproduced,
    /// The paper is inconsistent with itself (the note says how).
    PaperInconsistent,
    /// The paper's data cannot give it (the note says why).
    NotReproducible,
    /// It needs an input the paper does not give, or was calibrated to the paper's value.
    Assumption,
}

/// A row before computing.
pub struct RowSpec {
    /// Stable id.
    pub id: String,
    /// Section of the report.
    pub section: &'static str,
    /// Where in the paper.
    pub source: &'static str,
    /// What.
    pub quantity: String,
    /// Unit.
    pub unit: &'static str,
    /// As printed.
    pub paper: f64,
    /// Relative tolerance.
    pub tolerance: f64,
    /// Expected status.
    pub expect: Expect,
    /// Why.
    pub note: &'static str,
    /// `GET` or `POST`.
    pub method: &'static str,
    /// Route.
    pub route: String,
    /// Body (POST).
    pub body: Value,
    /// JSON pointer of the value in the answer.
    pub pointer: String,
    /// From the value read (and the whole answer) to the paper's quantity and unit.
    pub transform: fn(f64, &Value) -> f64,
}

fn same(v: f64, _: &Value) -> f64 {
    v
}
fn milli(v: f64, _: &Value) -> f64 {
    v * 1e3
}
fn micro(v: f64, _: &Value) -> f64 {
    v * 1e6
}

#[allow(clippy::too_many_arguments)]
fn row(
    id: &str,
    section: &'static str,
    source: &'static str,
    quantity: &str,
    unit: &'static str,
    paper: f64,
    tolerance: f64,
    expect: Expect,
    note: &'static str,
    (method, route, body, pointer): (&'static str, &str, Value, &str),
    transform: fn(f64, &Value) -> f64,
) -> RowSpec {
    RowSpec {
        // row ids are kebab-case slugs (like the routes), built from snake_case preset ids
        id: id.replace('_', "-"),
        section,
        source,
        quantity: quantity.into(),
        unit,
        paper,
        tolerance,
        expect,
        note,
        method,
        route: route.into(),
        body,
        pointer: pointer.into(),
        transform,
    }
}

const PRESETS: [(&str, &str); 4] = [
    ("gamma_alumina", "γ-Al₂O₃"),
    ("zeolite_4a", "zeolite 4A"),
    ("zeolite_13x", "zeolite 13X"),
    ("sodium_benzoate_coarse", "sodium benzoate"),
];

/// Table 2: the material data as used.
fn table2() -> Vec<RowSpec> {
    let data = [(1.8, 1040.0), (2.3, 1140.0), (1.4, 1150.0), (1.39, 1440.0)];
    let mut out = Vec::new();
    for ((id, name), (d, rho)) in PRESETS.iter().zip(data) {
        let get = |p: &str| ("GET", format!("/api/v1/materials/{id}"), Value::Null, p.to_string());
        let (m, r, b, p) = get("/diameter/value");
        out.push(row(
            &format!("table2-{id}-d50"),
            "Table 2",
            "Table 2",
            &format!("d50 of {name}"),
            "mm",
            d,
            0.0,
            Expect::Reproduced,
            "the preset's data as used",
            (m, &r, b, &p),
            milli,
        ));
        let (m, r, b, p) = get("/density/value");
        out.push(row(
            &format!("table2-{id}-density"),
            "Table 2",
            "Table 2",
            &format!("granule density of {name}"),
            "kg/m³",
            rho,
            0.0,
            Expect::Reproduced,
            "",
            (m, &r, b, &p),
            same,
        ));
    }
    out
}

/// Table 3: the elastic stiffness at the yield point from a compression test to F_F.
fn table3() -> Vec<RowSpec> {
    fn k_el(v: f64, a: &Value) -> f64 {
        // k_el,g = 3 F_F/s_F (Hertz through the yield point in total displacement, N/mm)
        3.0 * a
            .pointer("/cycles/0/max_force_n")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN)
            / v
            / 1e3
    }
    [("gamma_alumina", "γ-Al₂O₃", 8.5, 2120.0), ("zeolite_4a", "zeolite 4A", 16.4, 983.0), ("zeolite_13x", "zeolite 13X", 1.0, 294.0)]
        .iter()
        .map(|(id, name, ff, k)| {
            let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": ff}}]}});
            row(
                &format!("table3-{id}-k-el"),
                "Table 3",
                "Table 3",
                &format!("k_n,el,g of {name} at F_F = {ff} N"),
                "N/mm",
                *k,
                0.04,
                Expect::Reproduced,
                "3F_F/s_F of the rig's curve at the yield point (docs/PHYSICS.md §0.5: the tabulated k is close to, not exactly, Hertz through the measured yield point; γ-Al₂O₃ −3.8 %)",
                ("POST", "/api/v1/compression", body, "/cycles/0/max_displacement_m"),
                k_el,
            )
        })
        .collect()
}

/// Table 3 at 0.98 F_B: κ_A (Eq. 23) at the rig's displacement and the granule's
/// elastic-plastic stiffness (twice the rig's slope).
fn table3_at_breakage() -> Vec<RowSpec> {
    fn kappa(s: f64, a: &Value) -> f64 {
        // Eq. 23 with the total displacements: κ_A = 1 − (1/3)(s_F/s)^{1/3}
        let sf = a
            .pointer("/model/law/yield_overlap_m")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN)
            * 2.0;
        1.0 - (sf / s).cbrt() / 3.0
    }
    fn k_elpl(_: f64, a: &Value) -> f64 {
        // the last two samples of the loading curve: k_g = 2 dF/ds (N/mm)
        let f = a["curve"]["force_n"].as_array().cloned().unwrap_or_default();
        let s = a["curve"]["displacement_m"].as_array().cloned().unwrap_or_default();
        let n = f.len().min(s.len());
        if n < 2 {
            return f64::NAN;
        }
        let g = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
        2.0 * (g(&f[n - 1]) - g(&f[n - 2])) / (g(&s[n - 1]) - g(&s[n - 2])) / 1e3
    }
    let mut out = Vec::new();
    for (id, name, fb, kappa_paper, k_paper) in [
        ("gamma_alumina", "γ-Al₂O₃", 39.0, 0.79, 1819.0),
        ("zeolite_4a", "zeolite 4A", 26.1, 0.70, 893.0),
        ("zeolite_13x", "zeolite 13X", 8.8, 0.81, 256.0),
    ] {
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": 0.98 * fb}}]}});
        out.push(row(&format!("table3-{id}-kappa"), "Table 3", "Table 3, Eq. 23", &format!("κ_A of {name} at 0.98 F_B"), "1", kappa_paper, 0.03, Expect::Reproduced,
            "route B (p_F = 6F_F/(π d50 s_F)), Eq. 23 at the rig's displacement; docs/PHYSICS.md §2.1: 0.787 / 0.707 / 0.825",
            ("POST", "/api/v1/compression", body.clone(), "/cycles/0/max_displacement_m"), kappa));
        out.push(row(&format!("table3-{id}-k-el-pl"), "Table 3", "Table 3, Eq. 30", &format!("k_n,el-pl,g of {name} at 0.98 F_B"), "N/mm", k_paper, 0.12, Expect::Reproduced,
            "twice the rig's slope at 0.98 F_B (Eq. 30 in total displacement), route B; docs/PHYSICS.md §2.1: 1750 / 792 / 265 against 1819 / 893 / 256 (4A 11 % low)",
            ("POST", "/api/v1/compression", body, "/cycles/0/max_force_n"), k_elpl));
    }
    for (id, name, fb, fb_std) in [
        ("gamma_alumina", "γ-Al₂O₃", 39.0, 3.6),
        ("zeolite_4a", "zeolite 4A", 26.1, 4.4),
        ("zeolite_13x", "zeolite 13X", 8.8, 1.1),
        ("sodium_benzoate_coarse", "sodium benzoate (coarse)", 16.3, 2.9),
    ] {
        let body =
            json!({"material": id, "repeats": 50, "program": {"steps": [{"type": "load", "until": {"break": true}}]}});
        out.push(row(&format!("table3-{id}-breakage-force"), "Table 3", "Table 3", &format!("mean breakage force F_B of 50 {name} granules broken on the rig"), "N", fb, (300.0 * fb_std / fb / 50f64.sqrt()).round() / 100.0, Expect::Assumption,
            "a calibration round trip: the paper gives no breakage criterion to compute F_B from, so the rig draws each granule's F_B from Table 3's mean and standard deviation; the row checks that the rig's break detection (a drop of the force from its peak) returns that mean within 3 standard errors (rounded to a percent)",
            ("POST", "/api/v1/compression/series", body, "/statistics/breakage_force_n/mean"), same));
    }
    out
}

/// A simulated compression curve of a preset to 0.98 F_B (the rig at 1 kHz, d50, steel
/// plates), thinned to about 120 points: what a user would send to the analysis route.
fn simulated_curve(id: &str, f_b: f64) -> Value {
    use crate::rigs::compression::{Breakage, Control, Machine, Program, Specimen, Step, Until, run};
    let Some(m) = crate::materials::library().get(id) else {
        return Value::Null;
    };
    let spec = Specimen {
        law: m.compression_law,
        diameter: m.diameter.value,
        mass: m.mass(),
        hardening: None,
    };
    let program = Program {
        pretest: None,
        steps: vec![Step::Load {
            control: Control::Position,
            speed: 2e-5,
            force_rate: 0.0,
            until: Until::Force(0.98 * f_b),
        }],
    };
    let Ok(steps) = program.expand() else {
        return Value::Null;
    };
    let r = run(&spec, None, &steps, &Machine::default(), &Breakage::default(), None);
    let k = (r.curve.force_n.len() / 120).max(1);
    let thin = |v: &[f64]| {
        v.iter()
            .step_by(k)
            .map(|x| crate::reproduction::sig6(*x))
            .collect::<Vec<_>>()
    };
    json!({"displacement_m": thin(&r.curve.displacement_m), "force_n": thin(&r.curve.force_n)})
}

/// Eq. 63's yield velocity from an analysis answer by route A (Eq. 26's p_F), B (6F_F/(πds_F))
/// or C (the Hertz impact force of Eq. 16 reaching F_F), for a granule of diameter `d` (m)
/// and density `rho` (kg/m³) on the rig's steel plate.
fn yield_velocity_by_route(a: &Value, route: char, d: f64, rho: f64) -> f64 {
    let g = |p: &str| a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN);
    let e_star = g("/effective_modulus_paper_pa/value");
    let v_of = |p: f64| crate::closed_form::elastic_plastic_impact::yield_velocity(p, e_star, rho);
    match route {
        'A' => v_of(g("/yield_pressure_eq26_pa")),
        'B' => v_of(g("/yield_pressure_route_b_pa")),
        _ => {
            let (r, m) = (0.5 * d, std::f64::consts::PI / 6.0 * d.powi(3) * rho);
            let k = e_star * r.sqrt();
            (8.0 * k / (15.0 * m) * (1.5 * g("/yield_force_n") / k).powf(5.0 / 3.0)).sqrt()
        }
    }
}
fn vf_gamma_a(_: f64, a: &Value) -> f64 {
    yield_velocity_by_route(a, 'A', 1.8e-3, 1040.0)
}
fn vf_gamma_b(_: f64, a: &Value) -> f64 {
    yield_velocity_by_route(a, 'B', 1.8e-3, 1040.0)
}
fn vf_gamma_c(_: f64, a: &Value) -> f64 {
    yield_velocity_by_route(a, 'C', 1.8e-3, 1040.0)
}
fn vf_13x_a(_: f64, a: &Value) -> f64 {
    yield_velocity_by_route(a, 'A', 1.4e-3, 1150.0)
}
fn vf_13x_b(_: f64, a: &Value) -> f64 {
    yield_velocity_by_route(a, 'B', 1.4e-3, 1150.0)
}
fn vf_13x_c(_: f64, a: &Value) -> f64 {
    yield_velocity_by_route(a, 'C', 1.4e-3, 1150.0)
}

/// p_F by each route, as the yield velocity it gives (Eq. 63), from the analysis of the
/// rig's own curves: the paper quotes 3.6 m/s (γ-Al₂O₃) and 1.7 m/s (zeolite 13X) without
/// saying which route.
fn yield_pressure_routes() -> Vec<RowSpec> {
    type Transform = fn(f64, &Value) -> f64;
    let mut out = Vec::new();
    for (id, name, fb, paper, routes) in [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            39.0,
            3.6,
            [('A', vf_gamma_a as Transform), ('B', vf_gamma_b), ('C', vf_gamma_c)],
        ),
        (
            "zeolite_13x",
            "zeolite 13X",
            8.8,
            1.7,
            [('A', vf_13x_a as Transform), ('B', vf_13x_b), ('C', vf_13x_c)],
        ),
    ] {
        let d = crate::materials::library().get(id).map_or(1e-3, |m| m.diameter.value);
        let body = json!({"diameter_m": d, "poisson_ratio": 0.25, "curve": simulated_curve(id, fb)});
        for (route, f) in routes {
            let how = match route {
                'A' => "p_F = (E*/π)√(s_F/d) (Eq. 26)",
                'B' => "p_F = 6F_F/(π d s_F)",
                _ => "the Hertz impact force (Eq. 16) reaching F_F (Eq. 28)",
            };
            out.push(row(
                &format!("eq63-{id}-route-{}", route.to_ascii_lowercase()),
                "Table 3",
                "Table 3, Eqs. 26, 28, 63",
                &format!("yield velocity of {name} on the steel plate by route {route}: {how}, from the analysis of the rig's curve"),
                "m/s",
                paper,
                0.1,
                Expect::Reproduced,
                "E*, s_F and F_F as the analysis route finds them on the rig's own curve (ν1 = 0.25); the paper quotes one velocity without its route, and docs/PHYSICS.md §2.8 finds the routes 2.8–3.9 m/s (γ-Al₂O₃) and 1.5–1.9 m/s (13X) apart",
                ("POST", "/api/v1/compression/analysis", body.clone(), "/yield_force_n"),
                f,
            ));
        }
    }
    out
}

/// Table 3 by the analysis route applied to the rig's own curves of the presets.
fn table3_analysis() -> Vec<RowSpec> {
    fn giga(v: f64, _: &Value) -> f64 {
        v / 1e9
    }
    fn per_mm(v: f64, _: &Value) -> f64 {
        v / 1e3
    }
    let mut out = Vec::new();
    for (id, name, fb, e1, ff, kel, kelpl, kappa, e1_expect, e1_note) in [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            39.0,
            14.5,
            8.5,
            2120.0,
            1819.0,
            0.79,
            Expect::PaperInconsistent,
            "Table 3's E1, F_F and s_F are mutually inconsistent for γ-Al₂O₃: no ν1 ≥ 0 passes Hertz through the yield point with E1 = 14.5 GPa at d ≥ 1.583 mm (docs/PHYSICS.md §2.1)",
        ),
        (
            "zeolite_4a",
            "zeolite 4A",
            26.1,
            2.7,
            16.4,
            983.0,
            893.0,
            0.70,
            Expect::Assumption,
            "E1 from the Hertz part needs ν1, which the paper does not give (0.25 assumed; 4A fits ν1 = 0.26 at d50, docs/PHYSICS.md §2.1)",
        ),
        (
            "zeolite_13x",
            "zeolite 13X",
            8.8,
            2.3,
            1.0,
            294.0,
            256.0,
            0.81,
            Expect::Assumption,
            "E1 from the Hertz part needs ν1 (0.25 assumed; 13X fits ν1 = 0.30 at 1.4 mm, docs/PHYSICS.md §2.1)",
        ),
    ] {
        let d = crate::materials::library().get(id).map_or(1e-3, |m| m.diameter.value);
        let body = json!({"diameter_m": d, "poisson_ratio": 0.25, "curve": simulated_curve(id, fb)});
        let req = |p: &str| {
            (
                "POST",
                "/api/v1/compression/analysis".to_string(),
                body.clone(),
                p.to_string(),
            )
        };
        let (m, r, b, p) = req("/youngs_modulus_pa/value");
        out.push(row(
            &format!("table3-{id}-analysis-e1"),
            "Table 3",
            "Table 3, Eq. 10",
            &format!("E1 of {name} from the Hertz part of the rig's curve (analysis route)"),
            "GPa",
            e1,
            0.05,
            e1_expect,
            e1_note,
            (m, &r, b, &p),
            giga,
        ));
        let (m, r, b, p) = req("/yield_force_n");
        out.push(row(
            &format!("table3-{id}-analysis-f-f"),
            "Table 3",
            "Table 3",
            &format!("yield force F_F of {name} found where the rig's curve leaves Hertz (analysis route)"),
            "N",
            ff,
            0.1,
            Expect::Reproduced,
            "the analysis route's criterion on a curve of about 120 points (the criteria are in its answer); for zeolite 13X s_F = 10 µm spans about 12 samples and the criterion finds the departure from Hertz late",
            (m, &r, b, &p),
            same,
        ));
        let (m, r, b, p) = req("/stiffness_elastic_n_per_m");
        out.push(row(
            &format!("table3-{id}-analysis-k-el"),
            "Table 3",
            "Table 3",
            &format!("k_n,el,g of {name} (analysis route)"),
            "N/mm",
            kel,
            0.05,
            Expect::Reproduced,
            "Table 3's definition applied to the rig's curve",
            (m, &r, b, &p),
            per_mm,
        ));
        let (m, r, b, p) = req("/stiffness_elastic_plastic_n_per_m");
        out.push(row(
            &format!("table3-{id}-analysis-k-el-pl"),
            "Table 3",
            "Table 3",
            &format!("k_n,el-pl,g of {name} at 0.98 F_B (analysis route)"),
            "N/mm",
            kelpl,
            0.12,
            Expect::Reproduced,
            "route B; docs/PHYSICS.md §2.1 finds 1750 / 792 / 265 (4A 11 % low)",
            (m, &r, b, &p),
            per_mm,
        ));
        let (m, r, b, p) = req("/area_coefficient");
        out.push(row(
            &format!("table3-{id}-analysis-kappa"),
            "Table 3",
            "Table 3, Eq. 22",
            &format!("κ_A of {name} at 0.98 F_B (analysis route)"),
            "1",
            kappa,
            0.03,
            Expect::Reproduced,
            "from the curve's end (docs/PHYSICS.md §2.1: 0.787 / 0.707 / 0.825)",
            (m, &r, b, &p),
            same,
        ));
    }
    out
}

/// Eq. 53: the breakage strength of sodium benzoate at s_B (Table 4).
fn breakage_strength() -> Vec<RowSpec> {
    fn sigma_fine(f: f64, _: &Value) -> f64 {
        f / (std::f64::consts::PI * 0.435e-3f64.powi(2)) / 1e6
    }
    fn sigma_coarse(f: f64, _: &Value) -> f64 {
        f / (std::f64::consts::PI * 0.695e-3f64.powi(2)) / 1e6
    }
    let body = |id: &str, d: f64, sb: f64| {
        json!({"material": id, "diameter_m": d, "plates": "rigid", "breakage": {"enabled": false},
            "program": {"steps": [{"type": "load", "until": {"displacement_m": sb}}]}})
    };
    vec![
        row(
            "eq53-sodium-benzoate-fine",
            "Table 4",
            "Table 4, Eq. 53",
            "breakage strength σ_max of the fine fraction at s_B = 43 µm",
            "MPa",
            10.5,
            0.02,
            Expect::Reproduced,
            "σ = F(s_B)/(πR1²) = (s_B/R1)p_F with p_F from k_pl,g (105.4 MPa); Table 4's own p_F of 114 MPa would give 11.27 MPa (docs/PHYSICS.md §2.2)",
            (
                "POST",
                "/api/v1/compression",
                body("sodium_benzoate_fine", 0.87e-3, 43e-6),
                "/summary/max_force_n",
            ),
            sigma_fine,
        ),
        row(
            "eq53-sodium-benzoate-coarse",
            "Table 4",
            "Table 4, Eq. 53",
            "breakage strength σ_max of the coarse fraction at s_B = 66 µm",
            "MPa",
            10.7,
            0.02,
            Expect::Reproduced,
            "σ = F(s_B)/(πR1²) with p_F from k_pl,g (112.4 MPa)",
            (
                "POST",
                "/api/v1/compression",
                body("sodium_benzoate_coarse", 1.39e-3, 66e-6),
                "/summary/max_force_n",
            ),
            sigma_coarse,
        ),
    ]
}

/// Table 4: contact diameters of sodium benzoate at 40 µm.
fn table4() -> Vec<RowSpec> {
    [("sodium_benzoate_fine", "fine", 0.87e-3, 264.0), ("sodium_benzoate_coarse", "coarse", 1.39e-3, 333.0)]
        .iter()
        .map(|(id, name, d, dk)| {
            let body = json!({"material": id, "diameter_m": d, "plates": "rigid", "breakage": {"enabled": false},
                "program": {"steps": [{"type": "load", "until": {"displacement_m": 40e-6}}]}});
            row(
                &format!("table4-{id}-contact-diameter"),
                "Table 4",
                "Table 4, Eq. 34",
                &format!("contact diameter d_k,pl at s = 40 µm, {name} fraction"),
                "µm",
                *dk,
                0.015,
                Expect::Reproduced,
                "the rig reports the exact truncation geometry (Eq. 33, r² = 2R s_c − s_c² per contact); Table 4 uses Eq. 34's r² ≈ R1 s, 1.2 % larger at 40 µm for the fine fraction",
                ("POST", "/api/v1/compression", body, "/summary/max_contact_diameter_m"),
                micro,
            )
        })
        .collect()
}

/// Table 5: the loading work to F_U.
fn table5() -> Vec<RowSpec> {
    let cases = [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            20.0,
            358.0,
            Expect::PaperInconsistent,
            "Table 5's W_el-pl of 310 µJ cannot be reproduced from Table 3 by any route (150–200 µJ, docs/PHYSICS.md §2.3): its W_L follows it",
        ),
        (
            "zeolite_4a",
            "zeolite 4A",
            20.0,
            518.1,
            Expect::Reproduced,
            "route B at d50 with the preset's unloading; the paper's 4A energies agree to about 2 % (docs/PHYSICS.md §3)",
        ),
        (
            "zeolite_13x",
            "zeolite 13X",
            7.3,
            117.5,
            Expect::PaperInconsistent,
            "Table 5's W_el-pl of 112.7 µJ cannot be reproduced from Table 3 (190–240 µJ, docs/PHYSICS.md §2.3)",
        ),
        (
            "sodium_benzoate_coarse",
            "sodium benzoate",
            11.5,
            200.0,
            Expect::PaperInconsistent,
            "200 µJ needs k_wgw = 330.6 N/mm; Table 3's k_pl,g/2 = 245.5 N/mm gives 269 µJ (docs/PHYSICS.md §2.3)",
        ),
    ];
    cases
        .iter()
        .map(|(id, name, fu, w, expect, note)| {
            let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [
                {"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}});
            row(
                &format!("table5-{id}-w-l"),
                "Table 5",
                "Table 5",
                &format!("loading work W_L of {name} to F_U = {fu} N"),
                "µJ",
                *w,
                0.05,
                *expect,
                note,
                ("POST", "/api/v1/compression", body, "/cycles/0/loading_work_j"),
                micro,
            )
        })
        .chain(
            [
                ("gamma_alumina", "γ-Al₂O₃", 20.0, 8.5, 12.5e-6, 310.0, Expect::PaperInconsistent, "cannot be reproduced from Table 3 by any route: 150–200 µJ (docs/PHYSICS.md §2.3)"),
                ("zeolite_4a", "zeolite 4A", 20.0, 16.4, 50e-6, 172.9, Expect::Reproduced, "the paper's 4A energies agree to about 2 % (docs/PHYSICS.md §3); route B at d50"),
                ("zeolite_13x", "zeolite 13X", 7.3, 1.0, 10e-6, 112.7, Expect::PaperInconsistent, "cannot be reproduced from Table 3: 190–240 µJ (docs/PHYSICS.md §2.3)"),
            ]
            .iter()
            .map(|(id, name, fu, ff, sf, w, expect, note)| {
                let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [
                    {"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}});
                // W_el-pl = W_L − W_el,el with W_el,el = (2/5)F_F s_F (Eq. 38)
                let _ = (ff, sf);
                row(&format!("table5-{id}-w-el-pl"), "Table 5", "Table 5, Eq. 39", &format!("elastic-plastic work W_el-pl of {name} from F_F to F_U = {fu} N"), "µJ", *w, 0.05, *expect, note,
                    ("POST", "/api/v1/compression", body, "/cycles/0/loading_work_j"), match *id { "gamma_alumina" => w_el_pl_gamma, "zeolite_4a" => w_el_pl_4a, _ => w_el_pl_13x })
            }),
        )
        .chain(std::iter::once(row(
            "table5-gamma-alumina-w-el-el",
            "Table 5",
            "Table 5, Eq. 38",
            "elastic work W_el,el of γ-Al₂O₃ to the yield point",
            "µJ",
            48.0,
            0.05,
            Expect::Assumption,
            "(2/5)F_F s_F = 42.5 µJ by construction from Table 3; the paper's 48 µJ needs ν1 = 0.237 at d50 (docs/PHYSICS.md §3): the paper gives no ν1",
            ("POST", "/api/v1/compression", json!({"material": "gamma_alumina", "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": 8.5}}]}}), "/cycles/0/loading_work_j"),
            micro,
        )))
        .collect()
}

fn w_el_pl_gamma(w: f64, _: &Value) -> f64 {
    (w - 0.4 * 8.5 * 12.5e-6) * 1e6
}
fn w_el_pl_4a(w: f64, _: &Value) -> f64 {
    (w - 0.4 * 16.4 * 50e-6) * 1e6
}
fn w_el_pl_13x(w: f64, _: &Value) -> f64 {
    (w - 0.4 * 1.0 * 10e-6) * 1e6
}

/// Table 4's p_F of sodium benzoate: the preset's, from k_pl,g.
fn table4_pressure() -> Vec<RowSpec> {
    fn mega(v: f64, _: &Value) -> f64 {
        v / 1e6
    }
    [
        ("sodium_benzoate_fine", "fine", 0.87e-3, 114.0, Expect::PaperInconsistent, "Table 4's 114 MPa disagrees with everything else of the fine fraction: F_B/(πR s_B) 105.5, k_pl,g/(2πR) 105.4 and σ_max R/s_B 106.2 MPa (docs/PHYSICS.md §2.2)"),
        ("sodium_benzoate_coarse", "coarse", 1.39e-3, 112.0, Expect::Reproduced, "k_pl,g/(2πR1) of Table 3 (docs/PHYSICS.md §0.6: 112.4 MPa)"),
    ]
    .iter()
    .map(|(id, name, d, p, expect, note)| {
        let body = json!({"material": id, "diameter_m": d, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": 1.0}}]}});
        row(&format!("table4-{id}-p-f"), "Table 4", "Table 4, Eq. 36", &format!("yield pressure p_F of the {name} fraction"), "MPa", *p, 0.01, *expect, note,
            ("POST", "/api/v1/compression", body, "/model/law/yield_pressure_pa"), mega)
    })
    .collect()
}

/// Table 6: zeolite 13X at stepped amplitudes.
fn table6() -> Vec<RowSpec> {
    fn per_mass(v: f64, _: &Value) -> f64 {
        v / (std::f64::consts::PI / 6.0 * 1.62e-3f64.powi(3) * 1150.0)
    }
    let steps: Vec<Value> = [2.2, 5.2, 8.2, 11.2]
        .iter()
        .map(|f| json!({"type": "cycle", "count": 5, "steps": [{"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]}))
        .collect();
    let body = json!({"material": "zeolite_13x", "diameter_m": 1.62e-3, "breakage": {"enabled": false}, "program": {"steps": steps}});
    [(0, 2.2, 5.7), (5, 5.2, 19.3), (10, 8.2, 31.5), (15, 11.2, 48.3)]
        .iter()
        .map(|(cycle, f, w)| {
            row(
                &format!("table6-w-l-{f}N"),
                "Table 6",
                "Table 6",
                &format!("W_L/m1 of the first cycle at {f} N (zeolite 13X, d = 1.62 mm, the paper's laws)"),
                "J/kg",
                *w,
                0.15,
                Expect::NotReproducible,
                "the paper's laws (preset zeolite_13x): no elastic-plastic granule reproduces Table 6 (tests/compression_table6_paper_laws.rs: the best fit still misses the ends); the table's dissipated work grows as 1 : 3.2 : 5.2 : 7.8, a constant-p_F plastic branch as 1 : 4.6 : 8.3 : 12.0",
                ("POST", "/api/v1/compression", body.clone(), &format!("/cycles/{cycle}/loading_work_j")),
                per_mass,
            )
        })
        .collect()
}

/// Table 6 through the granule fitted to it (preset `zeolite_13x_table6`, power-law
/// plastic; not the paper's law): the first cycle at each amplitude of §4.4's program.
fn table6_fitted() -> Vec<RowSpec> {
    fn per_mass(v: f64, _: &Value) -> f64 {
        v / (std::f64::consts::PI / 6.0 * 1.62e-3f64.powi(3) * 1150.0)
    }
    const NOTE: &str = "via the granule fitted to Table 6 (preset zeolite_13x_table6, power-law plastic with Hertzian unloading, not the paper's law; POST /api/v1/compression/fit on these four cycles): a calibration, not a prediction; the paper's laws miss Table 6 (rows table6-w-l-*)";
    let steps: Vec<Value> = [2.2, 5.2, 8.2, 11.2]
        .iter()
        .map(|f| json!({"type": "cycle", "count": 5, "steps": [{"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]}))
        .collect();
    let body = json!({"material": "zeolite_13x_table6", "breakage": {"enabled": false}, "program": {"steps": steps}});
    let mut out = Vec::new();
    for (cycle, f, w, w_el, e) in [
        (0, 2.2, 5.7, 4.8, 0.57),
        (5, 5.2, 19.3, 17.5, 0.60),
        (10, 8.2, 31.5, 29.0, 0.60),
        (15, 11.2, 48.3, 46.2, 0.61),
    ] {
        let at = |k: &str| {
            (
                "POST",
                "/api/v1/compression",
                body.clone(),
                format!("/cycles/{cycle}/{k}"),
            )
        };
        let q = |what: &str| {
            format!("{what} of the first cycle at {f} N (zeolite 13X, d = 1.62 mm, the granule fitted to Table 6)")
        };
        let (m, r, b, ptr) = at("equivalent_restitution");
        out.push(row(
            &format!("table6-fitted-e-eq-{f}N"),
            "Table 6",
            "Table 6, Eq. 61",
            &q("e_eq"),
            "1",
            e,
            0.03 / e,
            Expect::Reproduced,
            NOTE,
            (m, r, b, &ptr),
            same,
        ));
        let (m, r, b, ptr) = at("loading_work_j");
        out.push(row(
            &format!("table6-fitted-w-l-{f}N"),
            "Table 6",
            "Table 6",
            &q("W_L/m1"),
            "J/kg",
            w,
            0.15,
            Expect::Reproduced,
            NOTE,
            (m, r, b, &ptr),
            per_mass,
        ));
        let (m, r, b, ptr) = at("elastic_work_j");
        out.push(row(
            &format!("table6-fitted-w-el-{f}N"),
            "Table 6",
            "Table 6",
            &q("W_el"),
            "µJ",
            w_el,
            0.15,
            Expect::Reproduced,
            NOTE,
            (m, r, b, &ptr),
            micro,
        ));
    }
    out
}

/// Fig. 27's cyclic test of zeolite 13X (d = 1.68 mm, 7 N, α = 2) and sodium benzoate's
/// hardening (α = 1.66 at 16 N, d = 1.76 mm, Figs. 23, 24b, 26).
fn cyclic_rows() -> Vec<RowSpec> {
    fn cycles(f: f64, n: u32) -> Value {
        json!([{"type": "cycle", "count": n, "steps": [{"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]}])
    }
    /// α = ln(s_pl,1/s_pl,z)/ln z (Eq. 57) of cycle z = 25 from the answer.
    fn alpha_25(v: f64, a: &Value) -> f64 {
        let s1 = a
            .pointer("/cycles/0/plastic_displacement_m")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN);
        (s1 / v).ln() / 25f64.ln()
    }
    let z13 = json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": true}, "program": {"steps": cycles(7.0, 20)}});
    let sb = json!({"material": "sodium_benzoate_coarse", "diameter_m": 1.76e-3, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": true}, "program": {"steps": cycles(16.0, 30)}});
    vec![
        row(
            "fig27-s-pl-1",
            "Figures",
            "Fig. 27",
            "first-cycle plastic displacement s_pl,1 of zeolite 13X (d = 1.68 mm, 7 N)",
            "µm",
            22.0,
            0.01,
            Expect::Reproduced,
            "the preset's s_pl,1 = 22 µm (Fig. 27), used because the test is the paper's (diameter and amplitude)",
            (
                "POST",
                "/api/v1/compression",
                z13.clone(),
                "/cycles/0/plastic_displacement_m",
            ),
            micro,
        ),
        row(
            "fig27-s-pl-5",
            "Figures",
            "Fig. 27, Eq. 57",
            "plastic displacement of cycle 5, s_pl,1/z² = 22 µm/25 (zeolite 13X, α = 2)",
            "µm",
            0.88,
            0.01,
            Expect::Reproduced,
            "Eq. 57 with the preset's α = 2 and s_pl,1 = 22 µm given",
            ("POST", "/api/v1/compression", z13, "/cycles/4/plastic_displacement_m"),
            micro,
        ),
        row(
            "fig26-sodium-benzoate-alpha",
            "Figures",
            "Figs. 23, 24b, 26, Eq. 57",
            "hardening exponent α of sodium benzoate from cycles 1 and 25 (16 N, d = 1.76 mm; saturation after about 25 cycles)",
            "1",
            1.66,
            0.01,
            Expect::Reproduced,
            "α = ln(s_pl,1/s_pl,25)/ln 25 read from the rig's cycles; the preset carries the paper's α = 1.66",
            ("POST", "/api/v1/compression", sb, "/cycles/24/plastic_displacement_m"),
            alpha_25,
        ),
    ]
}

/// Table 7: restitution from the drop rig and from compression.
fn table7() -> Vec<RowSpec> {
    let e_n = [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            0.735,
            Expect::Reproduced,
            "Walton–Braun e = √(k_L/k_U) with the paper's k_U and k_L = k_el-pl,g (docs/PHYSICS.md §2.7)",
        ),
        (
            "zeolite_4a",
            "zeolite 4A",
            0.653,
            Expect::Reproduced,
            "Walton–Braun with the paper's k_U and k_L = k_el-pl,g",
        ),
        (
            "zeolite_13x",
            "zeolite 13X",
            0.644,
            Expect::Assumption,
            "the paper's k_U = 636 N/mm matches neither stiffness (0.634); the preset's k_U is fitted to this e_n (a calibration round trip)",
        ),
        (
            "sodium_benzoate_coarse",
            "sodium benzoate",
            0.532,
            Expect::Reproduced,
            "Walton–Braun with k_L = k_pl,g = 491 N/mm and the paper's k_U",
        ),
    ];
    let mut out: Vec<RowSpec> = e_n
        .iter()
        .map(|(id, name, e, expect, note)| {
            row(
                &format!("table7-{id}-e-n"),
                "Table 7",
                "Table 7, Eq. 46",
                &format!("e_n of {name} (drop rig, 2 m/s)"),
                "1",
                *e,
                0.002,
                *expect,
                note,
                (
                    "POST",
                    "/api/v1/drop",
                    json!({"material": id, "impact_velocity_m_per_s": 2.0, "camera": false}),
                    "/restitution/true",
                ),
                same,
            )
        })
        .collect();
    fn dissipated(e: f64, _: &Value) -> f64 {
        1.0 - e * e
    }
    for (id, name, frac) in [
        ("gamma_alumina", "γ-Al₂O₃", 0.46),
        ("zeolite_4a", "zeolite 4A", 0.57),
        ("zeolite_13x", "zeolite 13X", 0.59),
        ("sodium_benzoate_coarse", "sodium benzoate", 0.72),
    ] {
        out.push(row(
            &format!("table7-{id}-dissipated-impact"),
            "Table 7",
            "Table 7",
            &format!("dissipated fraction 1 − e_n² of {name} (impact)"),
            "1",
            frac,
            0.02,
            Expect::Reproduced,
            "1 − e² of the drop rig's e_n (docs/PHYSICS.md §2.5: 0.4598 / 0.5736 / 0.5853 / 0.7170)",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": id, "impact_velocity_m_per_s": 2.0, "camera": false}),
                "/restitution/true",
            ),
            dissipated,
        ));
    }
    for (id, name, fu, frac, expect, note) in [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            20.0,
            0.68,
            Expect::Assumption,
            "1 − e_eq² with e_eq calibrated to Table 7 (a calibration round trip)",
        ),
        (
            "zeolite_4a",
            "zeolite 4A",
            20.0,
            0.77,
            Expect::PaperInconsistent,
            "Table 7's own e_eq = 0.50 gives 1 − e_eq² = 0.750, not the printed 0.77 (docs/PHYSICS.md §2.5)",
        ),
        (
            "zeolite_13x",
            "zeolite 13X",
            7.3,
            0.72,
            Expect::PaperInconsistent,
            "Table 7's own e_eq = 0.52 gives 0.730, not the printed 0.72 (docs/PHYSICS.md §2.5)",
        ),
        (
            "sodium_benzoate_coarse",
            "sodium benzoate",
            11.5,
            0.99,
            Expect::Assumption,
            "1 − e_eq² with e_eq calibrated to Table 7 (a calibration round trip)",
        ),
    ] {
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [
            {"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}});
        out.push(row(
            &format!("table7-{id}-dissipated-compression"),
            "Table 7",
            "Table 7",
            &format!("dissipated fraction 1 − e_eq² of {name} (compression)"),
            "1",
            frac,
            0.02,
            expect,
            note,
            ("POST", "/api/v1/compression", body, "/cycles/0/equivalent_restitution"),
            dissipated,
        ));
    }
    for (id, name, fu, e) in [
        ("gamma_alumina", "γ-Al₂O₃", 20.0, 0.57),
        ("zeolite_4a", "zeolite 4A", 20.0, 0.50),
        ("zeolite_13x", "zeolite 13X", 7.3, 0.52),
        ("sodium_benzoate_coarse", "sodium benzoate", 11.5, 0.11),
    ] {
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [
            {"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}});
        out.push(row(&format!("table7-{id}-e-eq"), "Table 7", "Table 7, Eq. 61", &format!("e_eq of {name} to F_U = {fu} N (compression rig)"), "1", e, 0.02, Expect::Assumption,
            "the paper gives no unloading stiffness of compression: the preset's k_U is calibrated to this e_eq (a calibration round trip)",
            ("POST", "/api/v1/compression", body, "/cycles/0/equivalent_restitution"), same));
    }
    out
}

/// Eq. 63 from the law an impact answer echoes: v_F = (πp_F/E*)²√(2p_F/(5ρ1)).
fn yield_velocity(p_f: f64, a: &Value) -> f64 {
    let e_star = a
        .pointer("/model/law/effective_modulus_paper_pa")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    let rho = a
        .pointer("/model/density_kg_m3")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    crate::closed_form::elastic_plastic_impact::yield_velocity(p_f, e_star, rho)
}

/// Eq. 62's constant from a Hertz impact's contact time (γ-Al₂O₃ on a rigid wall, 1 m/s):
/// t_el,crit (Eq. 20) over [m1² E1^{1/2} (1−ν1²)²/(v1 R1⁶ ρ1^{5/2})]^{1/5}.
fn critical_constant(t: f64, _: &Value) -> f64 {
    let (d, rho, e1, nu, v) = (1.8e-3f64, 1040.0f64, 14.5e9f64, 0.25f64, 1.0f64);
    let (r, m) = (0.5 * d, std::f64::consts::PI / 6.0 * d.powi(3) * rho);
    let t_crit = t * (e1 / (4.0 * r * r * rho)).sqrt();
    t_crit / (m * m * e1.sqrt() * (1.0 - nu * nu).powi(2) / (v * r.powi(6) * rho.powf(2.5))).powf(0.2)
}

/// The Hertz impact of a response echoing its law (paper E*, R*), mass and velocity.
fn hertz_of(a: &Value) -> crate::closed_form::hertz_impact::HertzImpact {
    let f = |p: &str| a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN);
    crate::closed_form::hertz_impact::HertzImpact {
        mass: f("/model/effective_mass_kg"),
        velocity: f("/model/velocity_m_per_s"),
        e_star: f("/model/law/effective_modulus_paper_pa"),
        radius: f("/model/law/effective_radius_m"),
    }
}

/// Engine over Eq. 15.
fn over_eq15(s: f64, a: &Value) -> f64 {
    s / hertz_of(a).max_overlap()
}

/// Engine over Eq. 16.
fn over_eq16(f: f64, a: &Value) -> f64 {
    f / hertz_of(a).max_force()
}

/// The yield point of an elastic-perfectly plastic response's law.
fn yield_point_of(a: &Value) -> Option<crate::contact::yield_point::YieldPoint> {
    let f = |p: &str| a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN);
    crate::contact::yield_point::YieldPoint::new(
        f("/model/law/effective_modulus_paper_pa"),
        f("/model/law/effective_radius_m"),
        f("/model/law/yield_pressure_pa"),
    )
    .ok()
}

/// Engine over Eq. 64.
fn over_eq64(f: f64, a: &Value) -> f64 {
    let rho = a
        .pointer("/model/density_kg_m3")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    let v = a
        .pointer("/model/velocity_m_per_s")
        .and_then(Value::as_f64)
        .unwrap_or(f64::NAN);
    yield_point_of(a).map_or(f64::NAN, |y| {
        f / crate::closed_form::elastic_plastic_impact::max_force(&y, rho, v)
    })
}

/// Eq. 66 as printed, from the engine's e, over the engine's s_max.
fn eq66_printed_over_engine(s: f64, a: &Value) -> f64 {
    let g = |p: &str| a.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN);
    crate::closed_form::elastic_plastic_impact::max_overlap_from_restitution_printed(
        g("/model/law/effective_radius_m"),
        g("/model/velocity_m_per_s"),
        g("/model/density_kg_m3"),
        g("/restitution"),
        g("/model/law/yield_pressure_pa"),
    ) / s
}

/// Closed forms and the paper's inconsistencies among them.
fn closed_forms() -> Vec<RowSpec> {
    fn constant(t: f64, _: &Value) -> f64 {
        // t_el/(m²/(v R E*²))^{1/5}, γ-Al₂O₃ (d 1.8 mm, ρ 1040, E1 14.5 GPa, ν 0.25) on a rigid wall at 1 m/s
        let (d, rho, e1, nu, v) = (1.8e-3f64, 1040.0, 14.5e9, 0.25f64, 1.0);
        let m = std::f64::consts::PI / 6.0 * d.powi(3) * rho;
        let e_star = 2.0 * e1 / (1.0 - nu * nu);
        t / (m * m / (v * 0.5 * d * e_star * e_star)).powf(0.2)
    }
    let hertz = json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "target": "rigid", "velocity_m_per_s": 1.0});
    let waves = json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "impact_velocity_m_per_s": 0.5, "camera": false});
    let epp = |v: f64| json!({"material": "gamma_alumina", "law": {"type": "elastic_perfectly_plastic", "plastic_geometry": "hertz"}, "velocity_m_per_s": v, "curve_points": 0});
    vec![
        row(
            "eq15-hertz-max-overlap",
            "Closed forms",
            "Eq. 15",
            "maximum overlap of a Hertz impact (γ-Al₂O₃, rigid wall, 1 m/s): integrated over Eq. 15",
            "1",
            1.0,
            1e-6,
            Expect::Reproduced,
            "Eq. 15 states the overlap an integration must reach; the paper prints the equation, not a number (the ratio checks the engine against it)",
            ("POST", "/api/v1/impact", hertz.clone(), "/max_overlap_m"),
            over_eq15,
        ),
        row(
            "eq16-hertz-max-force",
            "Closed forms",
            "Eq. 16",
            "maximum force of a Hertz impact (γ-Al₂O₃, rigid wall, 1 m/s): integrated over Eq. 16",
            "1",
            1.0,
            1e-6,
            Expect::Reproduced,
            "as Eq. 15: the equation, not a number, is printed",
            ("POST", "/api/v1/impact", hertz.clone(), "/max_force_n"),
            over_eq16,
        ),
        row(
            "eq64-max-force",
            "Closed forms",
            "Eq. 64",
            "maximum force of an elastic-perfectly plastic impact (γ-Al₂O₃, Hertz geometry, steel, 10 m/s): integrated over Eq. 64",
            "1",
            1.0,
            1e-6,
            Expect::Reproduced,
            "F_max = F_F√((6/5)(v/v_F)² − 1/5), derived for the plastic slope πR·p_F of the Hertz geometry (docs/PHYSICS.md row 64); the paper prints the equation only",
            ("POST", "/api/v1/impact", epp(10.0), "/max_force_n"),
            over_eq64,
        ),
        row(
            "eq66-printed",
            "Closed forms",
            "Eq. 66",
            "s_max from the restitution by Eq. 66 as printed (8ρ1), over the integrated s_max (γ-Al₂O₃, Hertz geometry, 40 m/s, the engine's e = 0.645)",
            "1",
            1.0,
            0.05,
            Expect::PaperInconsistent,
            "the printed 8ρ1 belongs to the total-displacement (compression) form of Eq. 32; for the single contact of an impact the energy balance gives 4ρ1, √2 less (docs/PHYSICS.md row 66; granulab's closed form is the single-contact one). Both neglect the elastic recovery, valid as e → 0: at e = 0.645 the single-contact form gives 0.73 of the integrated s_max and the printed one 1.04 — near 1 by two errors cancelling",
            ("POST", "/api/v1/impact", epp(40.0), "/max_overlap_m"),
            eq66_printed_over_engine,
        ),
        row(
            "eq17-constant",
            "Closed forms",
            "Eq. 17",
            "contact-time constant of a Hertz impact",
            "1",
            3.78,
            1e-3,
            Expect::PaperInconsistent,
            "the paper rounds 2·(2/5)B(2/5, 1/2)(15/8)^{2/5} = 3.784699 to 3.78 (0.124 % low); granulab uses the exact constant",
            ("POST", "/api/v1/impact", hertz, "/contact_time_s"),
            constant,
        ),
        row(
            "eq62-constant",
            "Closed forms",
            "Eqs. 20, 62",
            "constant of the critical time ratio t_el,crit = t_el √(E1/(4R1²ρ1))",
            "1",
            1.43,
            1e-3,
            Expect::PaperInconsistent,
            "(3.784699/2)·4^{−1/5} = 1.43413, printed 1.43 (0.29 % low); the text's \"t_crit → 1 as v → ∞\" is also wrong (t_crit ∝ v^{−1/5} → 0, docs/PHYSICS.md row 62)",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "gamma_alumina", "law": {"type": "hertz", "youngs_modulus_pa": 14.5e9, "poisson_ratio": 0.25}, "target": "rigid", "velocity_m_per_s": 1.0}),
                "/contact_time_s",
            ),
            critical_constant,
        ),
        row(
            "eq46-13x-paper-k-u",
            "Closed forms",
            "Eq. 46, §4.5.1",
            "Walton–Braun e of zeolite 13X with the paper's k_U = 636 N/mm and k_L = k_el-pl,g = 256 N/mm",
            "1",
            0.644,
            0.002,
            Expect::PaperInconsistent,
            "the paper's k_U gives 0.634 with k_el-pl,g (0.680 with k_el,g): possibly a misprint of k_U (docs/PHYSICS.md §2.7)",
            (
                "POST",
                "/api/v1/impact",
                json!({"diameter_m": 1.4e-3, "density_kg_m3": 1150, "law": {"type": "walton_braun", "loading_stiffness_n_per_m": 256e3, "unloading_stiffness_n_per_m": 636e3}, "velocity_m_per_s": 2.0}),
                "/restitution",
            ),
            same,
        ),
        row(
            "eq52-longitudinal",
            "Closed forms",
            "Eq. 52",
            "longitudinal wave speed in the steel plate",
            "m/s",
            5367.0,
            1e-3,
            Expect::PaperInconsistent,
            "Eq. 52 with E = 210 GPa, ν = 0.25, ρ = 7850 gives 5665.85 m/s; the printed 5367 does not follow from it (docs/PHYSICS.md §2.6)",
            (
                "POST",
                "/api/v1/drop",
                waves.clone(),
                "/target/longitudinal_wave_speed_m_per_s",
            ),
            same,
        ),
        row(
            "eq52-transversal",
            "Closed forms",
            "Eq. 52",
            "transversal wave speed in the steel plate",
            "m/s",
            3626.0,
            1e-3,
            Expect::PaperInconsistent,
            "Eq. 52 gives 3271.18 m/s; the printed 3626 does not follow from it, and the pair contradicts the text's v_t < 0.64 v_l",
            (
                "POST",
                "/api/v1/drop",
                waves.clone(),
                "/target/transversal_wave_speed_m_per_s",
            ),
            same,
        ),
        row(
            "eq63-gamma-yield-velocity",
            "Closed forms",
            "Eq. 63, Fig. 34",
            "yield velocity of γ-Al₂O₃ on the steel plate",
            "m/s",
            3.6,
            0.1,
            Expect::Reproduced,
            "v_F = (πp_F/E*)²√(2p_F/(5ρ1)) with the impact law as used (route B on steel); the paper's quoted values follow no single route (docs/PHYSICS.md §2.8)",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "gamma_alumina", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 2.0}),
                "/model/law/yield_pressure_pa",
            ),
            yield_velocity,
        ),
        row(
            "eq63-13x-yield-velocity",
            "Closed forms",
            "Eq. 63, Fig. 34",
            "yield velocity of zeolite 13X on the steel plate",
            "m/s",
            1.7,
            0.1,
            Expect::Reproduced,
            "as for γ-Al₂O₃; docs/PHYSICS.md §2.8 finds 1.5–1.9 m/s by the routes",
            (
                "POST",
                "/api/v1/impact",
                json!({"material": "zeolite_13x", "law": {"type": "elastic_plastic"}, "velocity_m_per_s": 1.0}),
                "/model/law/yield_pressure_pa",
            ),
            yield_velocity,
        ),
        row(
            "eq51-thickness",
            "Closed forms",
            "Eq. 51",
            "minimum plate thickness for γ-Al₂O₃ at 0.5 m/s (Hertz contact time)",
            "mm",
            21.0,
            0.05,
            Expect::Reproduced,
            "δ > v_l t_c/2 with Eq. 52's v_l and the exact Eq. 17 on the steel wall (docs/PHYSICS.md §2.6: 20.7 mm)",
            ("POST", "/api/v1/drop", waves, "/target/minimum_thickness_m"),
            milli,
        ),
    ]
}

/// The impact angle of the largest angular velocity in a sweep over angles.
fn angle_of_max_spin(_: f64, a: &Value) -> f64 {
    a["points"]
        .as_array()
        .and_then(|pts| {
            pts.iter()
                .filter_map(|p| Some((p["angle_deg"].as_f64()?, p["angular_velocity_rad_per_s"].as_f64()?)))
                .max_by(|x, y| x.1.total_cmp(&y.1))
        })
        .map_or(f64::NAN, |p| p.0)
}

/// The first cycle whose plastic increment is below 0.5 % of the first cycle's.
fn cycles_to_saturation(first: f64, a: &Value) -> f64 {
    a["cycles"]
        .as_array()
        .and_then(|c| {
            c.iter()
                .position(|c| c["plastic_displacement_m"].as_f64().is_some_and(|p| p < 0.005 * first))
        })
        .map_or(f64::NAN, |i| (i + 1) as f64)
}

/// The figures whose numbers can be read.
fn figures() -> Vec<RowSpec> {
    fn ratio_to_first(v: f64, a: &Value) -> f64 {
        v / a
            .pointer("/points/0/restitution_normal")
            .and_then(Value::as_f64)
            .unwrap_or(f64::NAN)
    }
    fn angle_of_min_et(_: f64, a: &Value) -> f64 {
        let pts = a["points"].as_array().cloned().unwrap_or_default();
        pts.iter()
            .filter_map(|p| Some((p["angle_deg"].as_f64()?, p["restitution_tangential"].as_f64()?)))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .map_or(f64::NAN, |p| p.0)
    }
    let angles: Vec<f64> = (1..=14).map(|i| 5.0 * i as f64).collect();
    vec![
        row(
            "fig28-saturation",
            "Figures",
            "Figs. 26–28, Eq. 57",
            "cycles of zeolite 13X at 7 N until the plastic increment falls below 0.5 % of the first (\"saturation after about 15 cycles\")",
            "cycles",
            15.0,
            0.0,
            Expect::Reproduced,
            "s_pl,z = s_pl,1/z^α with the paper's α = 2, counted on the rig's 20 cycles (d = 1.68 mm)",
            (
                "POST",
                "/api/v1/compression",
                json!({"material": "zeolite_13x", "diameter_m": 1.68e-3, "breakage": {"enabled": false}, "program": {"steps": [{"type": "cycle", "count": 20, "steps": [{"type": "load", "until": {"force_n": 7.0}}, {"type": "unload", "until": {"force_n": 0.0}}]}]}}),
                "/cycles/0/plastic_displacement_m",
            ),
            cycles_to_saturation,
        ),
        row(
            "fig14-gamma-1.5m",
            "Figures",
            "Fig. 14, Eq. 48",
            "impact velocity of γ-Al₂O₃ after a fall of 1.5 m in air",
            "m/s",
            4.5,
            0.05,
            Expect::Reproduced,
            "the paper reads ≈ 4.5 m/s; with the ½ of the standard drag (Eq. 48 corrected) 4.38 m/s",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": "gamma_alumina", "height_m": 1.5, "camera": false}),
                "/impact_velocity_m_per_s",
            ),
            same,
        ),
        row(
            "eq48-printed",
            "Figures",
            "Eq. 48",
            "impact velocity after 1.5 m with the drag as printed (no ½): 3.63 m/s",
            "m/s",
            3.63,
            0.01,
            Expect::PaperInconsistent,
            "Eq. 48 as printed lacks the ½ of ½ρ_f v²; it would give 3.63 m/s and a terminal velocity of 4.03 m/s, against the paper's own ≈ 4.5 m/s; granulab implements the corrected form (this row shows its value)",
            (
                "POST",
                "/api/v1/drop",
                json!({"material": "gamma_alumina", "height_m": 1.5, "camera": false}),
                "/impact_velocity_m_per_s",
            ),
            same,
        ),
        row(
            "fig31-constant-e",
            "Figures",
            "Fig. 31",
            "e_n at 4.5 m/s over e_n at 0.5 m/s (zeolite 13X): constant",
            "1",
            1.0,
            0.01,
            Expect::Reproduced,
            "Walton–Braun's e does not depend on the impact velocity, as Fig. 31 shows for these granules",
            (
                "POST",
                "/api/v1/drop/sweep",
                json!({"material": "zeolite_13x", "camera": false, "sweep": {"velocities_m_per_s": [0.5, 4.5]}}),
                "/points/1/restitution_normal",
            ),
            ratio_to_first,
        ),
        row(
            "fig36-et-minimum",
            "Figures",
            "Fig. 36",
            "impact angle of the e_t minimum, γ-Al₂O₃ at 2.3 m/s",
            "°",
            30.0,
            0.2,
            Expect::Assumption,
            "the paper gives no friction coefficient: μ is fitted so that the minimum lies at Fig. 36's 30° (a calibration round trip, on a 5° grid here)",
            (
                "POST",
                "/api/v1/drop/sweep",
                json!({"material": "gamma_alumina", "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": angles}}),
                "/points/0/restitution_normal",
            ),
            angle_of_min_et,
        ),
        row(
            "fig37-spin-maximum",
            "Figures",
            "Fig. 37b",
            "impact angle of the largest angular velocity after the rebound, γ-Al₂O₃ at 2.3 m/s (\"a maximum at about 50°\")",
            "°",
            50.0,
            0.2,
            Expect::Reproduced,
            "the transition from rolling to sliding of the Cundall–Strack contact with μ fitted to Fig. 36, on a 5° grid: with the e_t minimum put at 30°, the spin peaks near 35°; one μ of this contact cannot place both where the paper's rough granules have them",
            (
                "POST",
                "/api/v1/drop/sweep",
                json!({"material": "gamma_alumina", "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": (1..=16).map(|i| 5.0 * i as f64).collect::<Vec<_>>()}}),
                "/points/0/angular_velocity_rad_per_s",
            ),
            angle_of_max_spin,
        ),
        row(
            "s32-valid-fraction",
            "Figures",
            "§3.2",
            "fraction of valid drops of γ-Al₂O₃ (rebound angle ≤ 8°)",
            "1",
            0.8,
            0.1,
            Expect::Assumption,
            "the spread of the contact normal's tilt is fitted to this fraction (a calibration round trip)",
            (
                "POST",
                "/api/v1/drop/series",
                json!({"material": "gamma_alumina", "height_m": 0.3, "camera": false}),
                "/valid_fraction",
            ),
            same,
        ),
    ]
}

/// Every row, in the report's order.
pub fn rows() -> Vec<RowSpec> {
    let mut out = table2();
    out.extend(table3());
    out.extend(table3_at_breakage());
    out.extend(table3_analysis());
    out.extend(yield_pressure_routes());
    out.extend(table4());
    out.extend(breakage_strength());
    out.extend(table4_pressure());
    out.extend(table5());
    out.extend(table6());
    out.extend(table6_fitted());
    out.extend(cyclic_rows());
    out.extend(table7());
    out.extend(closed_forms());
    out.extend(figures());
    out
}
