//! Table 3 and Eq. 63 by the analysis route applied to the rig's own curves.

use super::*;
use serde_json::{Value, json};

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
pub(super) fn yield_pressure_routes() -> Vec<RowSpec> {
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
                printed(paper, 1),
                PREDICTION,
                "Eq. 63, v_F = (πp_F/E*)²√(2p_F/(5ρ1)), with E*, s_F and F_F as the analysis route finds them on the rig's own curve of the granule (ν1 = 0.25 assumed, the steel plate's compliance included); the paper quotes one velocity to two digits without saying how it got p_F, and the three routes to p_F that its equations allow give velocities up to 20 % apart, so at most one route can match",
                ("POST", "/api/v1/compression/analysis", body.clone(), "/yield_force_n"),
                f,
            ));
        }
    }
    out
}

/// Table 3 by the analysis route applied to the rig's own curves of the presets.
pub(super) fn table3_analysis() -> Vec<RowSpec> {
    fn giga(v: f64, _: &Value) -> f64 {
        v / 1e9
    }
    fn per_mm(v: f64, _: &Value) -> f64 {
        v / 1e3
    }
    let mut out = Vec::new();
    for (id, name, fb, e1, ff, kel, kelpl, kappa, pms, e1_note) in [
        (
            "gamma_alumina",
            "γ-Al₂O₃",
            39.0,
            14.5,
            8.5,
            2120.0,
            1819.0,
            0.79,
            [0.31, 2.0, 330.0, 174.0],
            "E1 from the Hertz part of a curve needs the granule's Poisson ratio ν1, which the paper does not publish; with ν1 = 0.25 (sent here) the analysis finds 13.6 GPa, with ν1 ≈ 0 Table 3's E1, F_F and s_F agree with Hertz on the rig's steel plates at d50 to 0.15 %",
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
            [0.21, 0.9, 76.0, 49.0],
            "E1 from the Hertz part of a curve needs the granule's Poisson ratio ν1, which the paper does not publish; with ν1 = 0.25 (sent here) the analysis finds 2.76 GPa, and ν1 = 0.26 makes Table 3's E1, F_F and s_F agree at d50",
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
            [0.16, 0.08, 34.0, 26.0],
            "E1 from the Hertz part of a curve needs the granule's Poisson ratio ν1, which the paper does not publish; with ν1 = 0.25 (sent here) the analysis finds 2.40 GPa, and ν1 = 0.30 makes Table 3's E1, F_F and s_F agree at 1.4 mm",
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
            pm(e1, pms[0]),
            UNPUBLISHED,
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
            pm(ff, pms[1]),
            CALIBRATION,
            "a round trip through the analysis route: the rig's curve is made with Table 3's F_F, and the route fits Hertz and the yield point together (Eq. 10 up to s_F, Eq. 32 beyond) to the curve of about 120 points; it can miss where s_F spans few samples, and the yield point carries its standard error in the answer",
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
            pm(kel, pms[2]),
            PREDICTION,
            "Table 3's definition (k = 3F_F/s_F at the yield point the analysis finds) applied to the rig's curve of the granule, judged against Table 3's ±",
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
            pm(kelpl, pms[3]),
            PREDICTION,
            "twice the slope at the end of the rig's curve (0.98 F_B) as the analysis finds it, judged against Table 3's ±; the rig's granule follows Eq. 30 with route B's p_F, which for zeolite 4A is 11 % below the measured slope",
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
            printed(kappa, 2),
            PREDICTION,
            "κ_A (Eq. 22) at the end of the rig's curve (0.98 F_B) as the analysis finds it; the paper prints κ_A to two decimals without a ±",
            (m, &r, b, &p),
            same,
        ));
    }
    out
}
