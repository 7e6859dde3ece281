//! The paper's figures beside granulab's: for each figure whose quantities granulab
//! computes, an SVG of granulab's curve (from requests to its own API, like the rows) with
//! the numbers the paper's text or tables state for that figure drawn as separate, labelled
//! series ("paper, …"). Nothing is digitised from the paper's plots.

use crate::charts::{Series, line_chart_svg};
use serde_json::{Value, json};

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

/// Figs. 21 and 22: 20 cycles of zeolite 13X at 7 N (d = 1.68 mm) with cyclic hardening.
async fn fig21(app: &axum::Router) -> Figure {
    let a = super::call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.68e-3, &[(7.0, 20)], true),
    )
    .await;
    let svg = chart(
        "Figs. 21, 22: zeolite 13X, 20 cycles at F_cyc = 7 N, d = 1.68 mm",
        "displacement s in µm",
        "force F in N",
        &[
            Series::new(
                "granulab, cyclic hardening (α = 2, s_pl,1 = 22 µm)",
                curve(&a, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0),
            ),
            paper("F_cyc = 7 N; Table 3's yield point (10 µm, 1.0 N)", vec![(10.0, 1.0)]),
        ],
    );
    Figure {
        file: "fig21-cycles-13x.svg",
        svg,
    }
}

/// Figs. 23, 24, 26: the plastic displacement of each cycle, 13X (α = 2) and sodium
/// benzoate (α = 1.66), with Eq. 57 at the paper's parameters.
async fn fig23(app: &axum::Router) -> (Figure, Figure) {
    let z13 = super::call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.68e-3, &[(7.0, 20)], true),
    )
    .await;
    let sb = super::call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("sodium_benzoate_coarse", 1.76e-3, &[(16.0, 30)], true),
    )
    .await;
    let s13 = per_cycle(&z13, "plastic_displacement_m", 1e6);
    let ssb = per_cycle(&sb, "plastic_displacement_m", 1e6);
    let eq57 = |s1: f64, alpha: f64, n: usize| -> Vec<(f64, f64)> {
        (1..=n)
            .map(|z| (z as f64, super::sig6(s1 / (z as f64).powf(alpha))))
            .collect()
    };
    let s1_sb = ssb.first().map_or(f64::NAN, |p| p.1);
    let a = Figure {
        file: "fig23-plastic-per-cycle.svg",
        svg: chart(
            "Figs. 23, 24, 26: plastic displacement of cycle z",
            "cycle z",
            "s_pl,z in µm",
            &[
                Series::new("granulab, zeolite 13X, 7 N, d = 1.68 mm", s13.clone()),
                Series::new("granulab, sodium benzoate, 16 N, d = 1.76 mm", ssb.clone()),
                paper(
                    "Eq. 57 with Fig. 27's α = 2.0, s_pl,1 = 22 µm (13X)",
                    eq57(22.0, 2.0, 20),
                ),
                paper(
                    "Eq. 57 with §4.4's α = 1.66 (sodium benzoate, from granulab's s_pl,1)",
                    eq57(s1_sb, 1.66, 30),
                ),
            ],
        ),
    };
    let rel = |s: &[(f64, f64)]| -> Vec<(f64, f64)> {
        let s1 = s.first().map_or(f64::NAN, |p| p.1);
        s.iter().map(|(z, v)| (*z, super::sig6(100.0 * v / s1))).collect()
    };
    let b = Figure {
        file: "fig28-saturation.svg",
        svg: chart(
            "Figs. 26–28: plastic increment over the first cycle's, towards saturation",
            "cycle z",
            "s_pl,z / s_pl,1 in %",
            &[
                Series::new("granulab, zeolite 13X (α = 2)", rel(&s13)),
                Series::new("granulab, sodium benzoate (α = 1.66)", rel(&ssb)),
                paper("\"saturation after ~15 cycles\" (13X)", vec![(15.0, 0.0)]),
                paper("\"about 25 cycles\" (sodium benzoate)", vec![(25.0, 0.0)]),
            ],
        ),
    };
    (a, b)
}

/// Fig. 27: the first two cycles of zeolite 13X at 7 N, with and without the cyclic
/// hardening that takes Fig. 27's s_pl,1.
async fn fig27(app: &axum::Router) -> Figure {
    let hard = super::call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.68e-3, &[(7.0, 2)], true),
    )
    .await;
    let plain = super::call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.68e-3, &[(7.0, 1)], false),
    )
    .await;
    let svg = chart(
        "Fig. 27: zeolite 13X, first cycles at 7 N, d = 1.68 mm",
        "displacement s in µm",
        "force F in N",
        &[
            Series::new(
                "granulab, the paper's law from Table 3's means (one cycle)",
                curve(&plain, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0),
            ),
            Series::new(
                "granulab, with Fig. 27's s_pl,1 and α (two cycles)",
                curve(&hard, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0),
            ),
            paper("s_pl,1 = 22 µm at F = 0", vec![(22.0, 0.0)]),
        ],
    );
    Figure {
        file: "fig27-first-cycles-13x.svg",
        svg,
    }
}

/// Figs. 29, 30: e_eq of every cycle of Table 6's program, with Table 6's first cycles.
async fn fig29(app: &axum::Router) -> Figure {
    let prog = [(2.2, 5), (5.2, 5), (8.2, 5), (11.2, 5)];
    let own = super::call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.62e-3, &prog, false),
    )
    .await;
    let fit = super::call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x_table6", 1.62e-3, &prog, false),
    )
    .await;
    let mut series = vec![
        Series::new(
            "granulab, the paper's laws (zeolite-13x)",
            per_cycle(&own, "equivalent_restitution", 1.0),
        ),
        Series::new(
            "granulab, the granule fitted to Table 6",
            per_cycle(&fit, "equivalent_restitution", 1.0),
        ),
    ];
    series.extend(paper_points(&[
        ("Table 6, first cycle at 2.2 N: 0.57", 1.0, 0.57),
        ("Table 6, first cycle at 5.2 N: 0.60", 6.0, 0.60),
        ("Table 6, first cycle at 8.2 N: 0.60", 11.0, 0.60),
        ("Table 6, first cycle at 11.2 N: 0.61", 16.0, 0.61),
    ]));
    let svg = chart(
        "Figs. 29, 30: zeolite 13X, 5 cycles at each of 2.2, 5.2, 8.2, 11.2 N, d = 1.62 mm",
        "cycle",
        "e_eq",
        &series,
    );
    Figure {
        file: "fig29-table6-program.svg",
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

/// Figs. 36, 37: e_t, e_n, the rebound angle and the spin of γ-Al₂O₃ against the impact angle.
async fn fig36(app: &axum::Router) -> (Figure, Figure) {
    let angles: Vec<f64> = (0..=16).map(|i| 5.0 * i as f64).collect();
    let a = super::call(app, "POST", "/api/v1/drop/sweep", &json!({"material": "gamma_alumina", "camera": false, "impact_velocity_m_per_s": 2.3, "sweep": {"angles_deg": angles}})).await;
    let pts = a["points"].as_array().cloned().unwrap_or_default();
    let along = |k: &str, s: f64| -> Vec<(f64, f64)> {
        pts.iter()
            .filter_map(|p| Some((p["angle_deg"].as_f64()?, super::sig6(p[k].as_f64()? * s))))
            .collect()
    };
    let et = along("restitution_tangential", 1.0);
    let lo = et.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = et.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let f36 = Figure {
        file: "fig36-restitution-angle.svg",
        svg: chart(
            "Fig. 36: γ-Al₂O₃ at 2.3 m/s against the impact angle",
            "impact angle in °",
            "restitution",
            &[
                Series::new("granulab, e_n (Fig. 36a)", along("restitution_normal", 1.0)),
                Series::new("granulab, e_t (Fig. 36b)", et),
                paper(
                    "Table 7's e_n = 0.735 (independent of the angle)",
                    vec![(0.0, 0.735), (80.0, 0.735)],
                ),
                paper(
                    "the e_t minimum at about 30° (μ is fitted to it)",
                    vec![(30.0, lo), (30.0, hi)],
                ),
            ],
        ),
    };
    let spin = along("angular_velocity_rad_per_s", 1e-3);
    let top = spin.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let f37 = Figure {
        file: "fig37-rebound-spin-angle.svg",
        svg: chart(
            "Fig. 37: γ-Al₂O₃ at 2.3 m/s against the impact angle",
            "impact angle in °",
            "rebound angle in ° · angular velocity in 10³ rad/s",
            &[
                Series::new("granulab, rebound angle (Fig. 37a)", along("rebound_angle_deg", 1.0)),
                Series::new("granulab, angular velocity / 1000 (Fig. 37b)", spin),
                paper("the spin's maximum at about 50°", vec![(50.0, 0.0), (50.0, top)]),
            ],
        ),
    };
    (f36, f37)
}

/// Every figure, in order.
pub async fn figures(app: &axum::Router) -> Vec<Figure> {
    let mut out = vec![fig14(app).await, fig19(app).await, fig21(app).await];
    let (a, b) = fig23(app).await;
    out.extend([a, b, fig27(app).await, fig29(app).await, fig31(app).await]);
    let (a, b) = fig36(app).await;
    out.extend([a, b]);
    out
}
