//! The paper's figures beside granulab's: for each figure whose quantities granulab
//! computes, an SVG of granulab's curve (from requests to its own API, like the rows) with
//! the numbers the paper's text or tables state for that figure drawn as separate, labelled
//! series ("paper, …"). Nothing is digitised from the paper's plots.

use crate::charts::{Series, line_chart_svg};
use serde_json::{Value, json};

mod cyclic;

/// One figure: its file name in docs/figures/ and its SVG.
pub struct Figure {
    /// File name, e.g. `fig14-fall-velocity.svg`.
    pub file: &'static str,
    /// The SVG.
    pub svg: String,
}

fn f(v: &Value, p: &str) -> f64 {
    v.pointer(p).and_then(Value::as_f64).unwrap_or(f64::NAN)
}

fn arr(v: &Value, p: &str) -> Vec<f64> {
    v.pointer(p)
        .and_then(Value::as_array)
        .map(|a| a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect())
        .unwrap_or_default()
}

/// A curve of the answer: (x·sx, y·sy) for two arrays of equal length, thinned to ≤ 400 points.
fn curve(a: &Value, x: &str, y: &str, sx: f64, sy: f64) -> Vec<(f64, f64)> {
    let (xs, ys) = (arr(a, x), arr(a, y));
    let k = (xs.len() / 400).max(1);
    xs.iter()
        .zip(&ys)
        .step_by(k)
        .map(|(x, y)| (super::sig6(x * sx), super::sig6(y * sy)))
        .collect()
}

fn chart(title: &str, x: &str, y: &str, series: &[Series]) -> String {
    line_chart_svg(title, x, y, series, false, false, 720, 440)
}

fn paper(label: &str, points: Vec<(f64, f64)>) -> Series {
    Series::new(format!("paper, as printed: {label}"), points)
}

/// The paper's stated points, one series each (so no line joins them), each labelled.
fn paper_points(points: &[(&str, f64, f64)]) -> Vec<Series> {
    points.iter().map(|(l, x, y)| paper(l, vec![(*x, *y)])).collect()
}

fn cycles_body(id: &str, d: f64, amplitudes: &[(f64, u32)], hardening: bool) -> Value {
    let steps: Vec<Value> = amplitudes
        .iter()
        .map(|(f, n)| json!({"type": "cycle", "count": n, "steps": [{"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]}))
        .collect();
    json!({"material": id, "diameter_m": d, "breakage": {"enabled": false}, "cyclic_hardening": {"enabled": hardening}, "program": {"steps": steps}})
}

/// Per cycle: (z, the answer's `key` of cycle z × scale).
fn per_cycle(a: &Value, key: &str, scale: f64) -> Vec<(f64, f64)> {
    a["cycles"]
        .as_array()
        .map(|c| {
            c.iter()
                .enumerate()
                .map(|(i, c)| ((i + 1) as f64, super::sig6(c[key].as_f64().unwrap_or(f64::NAN) * scale)))
                .collect()
        })
        .unwrap_or_default()
}

/// Fig. 14: impact velocity against drop height with drag (γ-Al₂O₃).
async fn fig14(app: &axum::Router) -> Figure {
    let mut pts: Vec<(f64, f64)> = Vec::new();
    for h in [0.012, 0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.25, 1.5] {
        let a = super::call(
            app,
            "POST",
            "/api/v1/drop",
            &json!({"material": "gamma_alumina", "height_m": h, "camera": false}),
        )
        .await;
        pts.push((h, super::sig6(f(&a, "/impact_velocity_m_per_s"))));
    }
    let vacuum: Vec<(f64, f64)> = pts
        .iter()
        .map(|(h, _)| (*h, super::sig6((2.0 * 9.81 * *h).sqrt())))
        .collect();
    let mut series = vec![
        Series::new("granulab, Eq. 48 with the drag of Eq. 49", pts),
        Series::new("√(2gh), no air", vacuum),
    ];
    series.extend(paper_points(&[
        ("§3.3, 12 mm: about 0.5 m/s", 0.012, 0.5),
        ("§3.3, 1.5 m: about 4.5 m/s", 1.5, 4.5),
    ]));
    let svg = chart(
        "Fig. 14: impact velocity of γ-Al₂O₃ after a fall in air",
        "drop height in m",
        "impact velocity in m/s",
        &series,
    );
    Figure {
        file: "fig14-fall-velocity.svg",
        svg,
    }
}

/// Fig. 19: loading–unloading curves to Table 5's F_U, with Table 3's yield points.
async fn fig19(app: &axum::Router) -> Figure {
    let mut series = Vec::new();
    for (id, name, fu) in [
        ("gamma_alumina", "γ-Al₂O₃", 20.0),
        ("zeolite_4a", "zeolite 4A", 20.0),
        ("zeolite_13x", "zeolite 13X", 7.3),
        ("sodium_benzoate_coarse", "sodium benzoate", 11.5),
    ] {
        let body = json!({"material": id, "breakage": {"enabled": false}, "program": {"steps": [{"type": "load", "until": {"force_n": fu}}, {"type": "unload", "until": {"force_n": 0}}]}});
        let a = super::call(app, "POST", "/api/v1/compression", &body).await;
        series.push(Series::new(
            format!("granulab, {name} at d50 to F_U = {fu} N"),
            curve(&a, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0),
        ));
    }
    series.extend(paper_points(&[
        ("Table 3's yield point of γ-Al₂O₃ (12.5 µm, 8.5 N)", 12.5, 8.5),
        ("Table 3's yield point of zeolite 4A (50 µm, 16.4 N)", 50.0, 16.4),
        ("Table 3's yield point of zeolite 13X (10 µm, 1.0 N)", 10.0, 1.0),
    ]));
    let svg = chart(
        "Fig. 19: loading–unloading curves to Table 5's F_U",
        "displacement s in µm",
        "force F in N",
        &series,
    );
    Figure {
        file: "fig19-loading-unloading.svg",
        svg,
    }
}

/// Fig. 31: e_n against the impact velocity, with Table 7's e_n.
async fn fig31(app: &axum::Router) -> Figure {
    let v: Vec<f64> = (1..=9).map(|i| 0.5 * i as f64).collect();
    let mut series = Vec::new();
    for (id, name) in [
        ("gamma_alumina", "γ-Al₂O₃"),
        ("zeolite_4a", "zeolite 4A"),
        ("zeolite_13x", "zeolite 13X"),
        ("sodium_benzoate_coarse", "sodium benzoate"),
    ] {
        let a = super::call(
            app,
            "POST",
            "/api/v1/drop/sweep",
            &json!({"material": id, "camera": false, "sweep": {"velocities_m_per_s": v}}),
        )
        .await;
        let pts: Vec<(f64, f64)> = a["points"]
            .as_array()
            .map(|p| {
                p.iter()
                    .map(|p| (f(p, "/velocity_m_per_s"), super::sig6(f(p, "/restitution_normal"))))
                    .collect()
            })
            .unwrap_or_default();
        series.push(Series::new(format!("granulab, {name}"), pts));
    }
    for (name, e) in [
        ("γ-Al₂O₃", 0.735),
        ("4A", 0.653),
        ("13X", 0.644),
        ("sodium benzoate", 0.532),
    ] {
        series.push(paper(
            &format!("Table 7's e_n of {name} over §3.3's 0.5–4.5 m/s"),
            vec![(0.5, e), (4.5, e)],
        ));
    }
    let svg = chart(
        "Fig. 31: normal restitution against impact velocity",
        "impact velocity in m/s",
        "e_n",
        &series,
    );
    Figure {
        file: "fig31-restitution-velocity.svg",
        svg,
    }
}

/// The granules of Figs. 36 and 37 with Fig. 36b's e_t minimum and Table 7's e_n.
const OBLIQUE: [(&str, &str, f64, f64); 3] = [
    ("gamma_alumina", "γ-Al₂O₃", 30.0, 0.735),
    ("zeolite_4a", "zeolite 4A", 30.0, 0.653),
    ("sodium_benzoate_coarse", "sodium benzoate", 20.0, 0.532),
];

/// Figs. 36, 37: e_n, e_t, the rebound angle and the spin of the three granules against the
/// impact angle at 2.3 m/s (a sweep of one mean granule, no tilt of its contact normal).
async fn fig36(app: &axum::Router) -> (Figure, Figure) {
    let angles: Vec<f64> = (0..=16).map(|i| 5.0 * i as f64).collect();
    let (mut s36, mut s37) = (Vec::new(), Vec::new());
    let mut spin_all = Vec::new();
    for (id, name, minimum, e_n) in OBLIQUE {
        let a = super::call(
            app,
            "POST",
            "/api/v1/drop/sweep",
            &json!({"material": id, "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": angles}}),
        )
        .await;
        let pts = a["points"].as_array().cloned().unwrap_or_default();
        let along = |k: &str, s: f64| -> Vec<(f64, f64)> {
            pts.iter()
                .filter_map(|p| Some((p["angle_deg"].as_f64()?, super::sig6(p[k].as_f64()? * s))))
                .collect()
        };
        let et = along("restitution_tangential", 1.0);
        s36.push(Series::new(
            format!("granulab, e_n of {name} (Fig. 36a)"),
            along("restitution_normal", 1.0),
        ));
        s36.push(Series::new(format!("granulab, e_t of {name} (Fig. 36b)"), et));
        s36.push(paper(
            &format!("Table 7's e_n = {e_n} of {name} (independent of the angle)"),
            vec![(0.0, e_n), (80.0, e_n)],
        ));
        s36.push(paper(
            &format!("the e_t minimum of {name} at about {minimum}° (μ is fitted to it)"),
            vec![(minimum, 0.0), (minimum, 1.0)],
        ));
        let spin = along("angular_velocity_rad_per_s", 1e-3);
        spin_all.extend(spin.iter().copied());
        s37.push(Series::new(
            format!("granulab, rebound angle of {name} (Fig. 37a)"),
            along("rebound_angle_deg", 1.0),
        ));
        s37.push(Series::new(
            format!("granulab, angular velocity / 1000 of {name} (Fig. 37b)"),
            spin,
        ));
    }
    let top = spin_all.iter().map(|p| p.1).fold(80.0, f64::max);
    s37.push(paper(
        "the ideal rebound angle = impact angle (μ → 0, Fig. 37a's dotted line)",
        vec![(0.0, 0.0), (80.0, 80.0)],
    ));
    s37.push(paper("the spin's maximum at about 50°", vec![(50.0, 0.0), (50.0, top)]));
    let f36 = Figure {
        file: "fig36-restitution-angle.svg",
        svg: chart(
            "Fig. 36: restitution at 2.3 m/s against the impact angle",
            "impact angle in °",
            "restitution",
            &s36,
        ),
    };
    let f37 = Figure {
        file: "fig37-rebound-spin-angle.svg",
        svg: chart(
            "Fig. 37: rebound angle and spin at 2.3 m/s against the impact angle",
            "impact angle in °",
            "rebound angle in ° · angular velocity in 10³ rad/s",
            &s37,
        ),
    };
    (f36, f37)
}

/// Every figure, in order.
pub async fn figures(app: &axum::Router) -> Vec<Figure> {
    let mut out = vec![fig14(app).await, fig19(app).await];
    out.extend(cyclic::figures(app).await);
    out.push(fig31(app).await);
    let (a, b) = fig36(app).await;
    out.extend([a, b]);
    out
}
