//! The cyclic figures (Figs. 21–24, 26–30): zeolite 13X at 7 N (d = 1.68 mm) and sodium
//! benzoate at 16 N (d = 1.76 mm) at a constant amplitude, and Table 6's stepped program.

use super::{Figure, chart, curve, cycles_body, paper, per_cycle};
use crate::charts::Series;
use crate::reproduction::{call, sig6};
use serde_json::Value;

/// The finite points only (a first cycle has no reload stiffness).
fn finite(points: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    points.into_iter().filter(|p| p.1.is_finite()).collect()
}

/// Per cycle: the elastic recovery s_max,z − s_perm,z over d, in %.
fn elastic_strain(a: &Value, d: f64) -> Vec<(f64, f64)> {
    let max = per_cycle(a, "max_displacement_m", 1.0);
    let perm = per_cycle(a, "accumulated_plastic_displacement_m", 1.0);
    max.iter()
        .zip(&perm)
        .map(|(m, p)| (m.0, sig6(100.0 * (m.1 - p.1) / d)))
        .collect()
}

/// Eq. 57 (per cycle, `total` false) or Eq. 58 (accumulated), z = 1…n, times `scale`.
fn eq57(s1: f64, alpha: f64, n: usize, total: bool, scale: f64) -> Vec<(f64, f64)> {
    let mut sum = 0.0;
    (1..=n)
        .map(|z| {
            let s = s1 / (z as f64).powf(alpha);
            sum += s;
            (z as f64, sig6(scale * if total { sum } else { s }))
        })
        .collect()
}

/// A vertical mark at x from the smallest to the largest y of `points`.
fn mark(label: &str, x: f64, points: &[(f64, f64)]) -> Series {
    let lo = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = points.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    paper(label, vec![(x, lo), (x, hi)])
}

/// Figs. 21, 22, 24, 26 and 28 from the two constant-amplitude tests with hardening.
async fn constant_amplitude(app: &axum::Router) -> Vec<Figure> {
    let z13 = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.68e-3, &[(7.0, 20)], true),
    )
    .await;
    let sb = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("sodium_benzoate_coarse", 1.76e-3, &[(16.0, 30)], true),
    )
    .await;
    let s1_sb = per_cycle(&sb, "plastic_displacement_m", 1e6)
        .first()
        .map_or(f64::NAN, |p| p.1);
    let stiff = finite(per_cycle(&z13, "reload_stiffness_n_per_m", 1e-3));
    let (e13, esb) = (
        per_cycle(&z13, "equivalent_restitution", 1.0),
        per_cycle(&sb, "equivalent_restitution", 1.0),
    );
    let both_e: Vec<(f64, f64)> = e13.iter().chain(&esb).copied().collect();
    vec![
        Figure {
            file: "fig21-cycles-13x.svg",
            svg: chart(
                "Fig. 21: zeolite 13X, 20 cycles at F_cyc = 7 N, d = 1.68 mm",
                "displacement s in µm",
                "force F in N",
                &[
                    Series::new(
                        "granulab, cyclic hardening (α = 2, s_pl,1 = 22 µm)",
                        curve(&z13, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0),
                    ),
                    paper("F_cyc = 7 N; Table 3's yield point (10 µm, 1.0 N)", vec![(10.0, 1.0)]),
                ],
            ),
        },
        Figure {
            file: "fig22-reload-stiffness-13x.svg",
            svg: chart(
                "Fig. 22: zeolite 13X at 7 N, elastic stiffness at the start of each reload (Eq. 60)",
                "cycle z",
                "k_n,el,w-g-w,z in N/mm",
                &[
                    Series::new("granulab, Eq. 60 with the rig's accumulated s_pl", stiff.clone()),
                    mark(
                        "\"a further increase of the slope only during the first 15 cycles\"",
                        15.0,
                        &stiff,
                    ),
                ],
            ),
        },
        Figure {
            file: "fig24-strains-per-cycle.svg",
            svg: chart(
                "Fig. 24: elastic and plastic strain of each cycle",
                "cycle z",
                "strain in % of d",
                &[
                    Series::new(
                        "granulab, plastic strain, zeolite 13X (7 N)",
                        per_cycle(&z13, "plastic_displacement_m", 100.0 / 1.68e-3),
                    ),
                    Series::new("granulab, elastic strain, zeolite 13X", elastic_strain(&z13, 1.68e-3)),
                    Series::new(
                        "granulab, plastic strain, sodium benzoate (16 N)",
                        per_cycle(&sb, "plastic_displacement_m", 100.0 / 1.76e-3),
                    ),
                    Series::new(
                        "granulab, elastic strain, sodium benzoate",
                        elastic_strain(&sb, 1.76e-3),
                    ),
                    paper(
                        "Eq. 57 with Fig. 27's α = 2.0, s_pl,1 = 22 µm (13X)",
                        eq57(22e-6, 2.0, 20, false, 100.0 / 1.68e-3),
                    ),
                ],
            ),
        },
        Figure {
            file: "fig26-total-plastic.svg",
            svg: chart(
                "Fig. 26: total plastic displacement after z cycles (Eq. 58)",
                "cycle z",
                "s_pl,tot,z in µm",
                &[
                    Series::new(
                        "granulab, zeolite 13X, 7 N, d = 1.68 mm",
                        per_cycle(&z13, "accumulated_plastic_displacement_m", 1e6),
                    ),
                    Series::new(
                        "granulab, sodium benzoate, 16 N, d = 1.76 mm",
                        per_cycle(&sb, "accumulated_plastic_displacement_m", 1e6),
                    ),
                    paper(
                        "Eq. 58 with α = 2.0, s_pl,1 = 22 µm (13X)",
                        eq57(22.0, 2.0, 20, true, 1.0),
                    ),
                    paper(
                        "Eq. 58 with §4.3's α = 1.66 (sodium benzoate, from granulab's s_pl,1)",
                        eq57(s1_sb, 1.66, 30, true, 1.0),
                    ),
                ],
            ),
        },
        Figure {
            file: "fig28-saturation.svg",
            svg: chart(
                "Fig. 28: equivalent restitution of each cycle at a constant amplitude",
                "cycle z",
                "e_eq",
                &[
                    Series::new("granulab, zeolite 13X (α = 2)", e13),
                    Series::new("granulab, sodium benzoate (α = 1.66)", esb),
                    mark("\"saturation after ~15 cycles\" (13X)", 15.0, &both_e),
                    mark(
                        "\"after 25 cycles ... without permanent deformation\" (sodium benzoate)",
                        25.0,
                        &both_e,
                    ),
                ],
            ),
        },
    ]
}

/// Fig. 23: sodium benzoate's cycles, as the rig computes them with the hardening it is
/// given (α = 1.66) and without it.
async fn fig23(app: &axum::Router) -> Figure {
    let hard = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("sodium_benzoate_coarse", 1.76e-3, &[(16.0, 30)], true),
    )
    .await;
    let plain = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("sodium_benzoate_coarse", 1.76e-3, &[(16.0, 5)], false),
    )
    .await;
    let c = curve(&hard, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0);
    let right = c.iter().map(|p| p.0).fold(0.0, f64::max);
    Figure {
        file: "fig23-cycles-sodium-benzoate.svg",
        svg: chart(
            "Fig. 23: sodium benzoate, cycles at F_cyc = 16 N, d = 1.76 mm",
            "displacement s in µm",
            "force F in N",
            &[
                Series::new("granulab, with the paper's hardening (α = 1.66), 30 cycles", c),
                Series::new(
                    "granulab, the plastic law alone (no hardening), 5 cycles",
                    curve(&plain, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0),
                ),
                paper("F_cyc = 16 N", vec![(0.0, 16.0), (right, 16.0)]),
            ],
        ),
    }
}

/// Fig. 27: the first two cycles of zeolite 13X at 7 N, with and without the cyclic
/// hardening that takes Fig. 27's s_pl,1.
async fn fig27(app: &axum::Router) -> Figure {
    let hard = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.68e-3, &[(7.0, 2)], true),
    )
    .await;
    let plain = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.68e-3, &[(7.0, 1)], false),
    )
    .await;
    Figure {
        file: "fig27-first-cycles-13x.svg",
        svg: chart(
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
        ),
    }
}

/// Figs. 29 and 30: Table 6's program (5 cycles at each of 2.2, 5.2, 8.2, 11.2 N,
/// d = 1.62 mm): the curves, and e_eq of every cycle with Table 6's first cycles.
async fn table6_program(app: &axum::Router) -> Vec<Figure> {
    let prog = [(2.2, 5), (5.2, 5), (8.2, 5), (11.2, 5)];
    let own = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x", 1.62e-3, &prog, false),
    )
    .await;
    let fit = call(
        app,
        "POST",
        "/api/v1/compression",
        &cycles_body("zeolite_13x_table6", 1.62e-3, &prog, false),
    )
    .await;
    let own_curve = curve(&own, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0);
    let right = own_curve.iter().map(|p| p.0).fold(0.0, f64::max);
    let mut curves = vec![
        Series::new("granulab, the paper's laws (zeolite-13x)", own_curve),
        Series::new(
            "granulab, the granule fitted to Table 6",
            curve(&fit, "/curve/displacement_m", "/curve/force_n", 1e6, 1.0),
        ),
    ];
    curves.extend(prog.iter().map(|(f, _)| {
        paper(
            &format!("Table 6's amplitude F_U = {f} N"),
            vec![(0.0, *f), (right, *f)],
        )
    }));
    let mut e = vec![
        Series::new(
            "granulab, the paper's laws (zeolite-13x)",
            per_cycle(&own, "equivalent_restitution", 1.0),
        ),
        Series::new(
            "granulab, the granule fitted to Table 6",
            per_cycle(&fit, "equivalent_restitution", 1.0),
        ),
    ];
    e.extend(super::paper_points(&[
        ("Table 6, first cycle at 2.2 N: 0.57", 1.0, 0.57),
        ("Table 6, first cycle at 5.2 N: 0.60", 6.0, 0.60),
        ("Table 6, first cycle at 8.2 N: 0.60", 11.0, 0.60),
        ("Table 6, first cycle at 11.2 N: 0.61", 16.0, 0.61),
    ]));
    vec![
        Figure {
            file: "fig29-table6-curves.svg",
            svg: chart(
                "Fig. 29: zeolite 13X, 5 cycles at each of 2.2, 5.2, 8.2, 11.2 N, d = 1.62 mm",
                "displacement s in µm",
                "force F in N",
                &curves,
            ),
        },
        Figure {
            file: "fig30-table6-restitution.svg",
            svg: chart(
                "Fig. 30: e_eq of each cycle of Table 6's program, d = 1.62 mm",
                "cycle",
                "e_eq",
                &e,
            ),
        },
    ]
}

/// Every cyclic figure, in the paper's order.
pub(super) async fn figures(app: &axum::Router) -> Vec<Figure> {
    let mut c = constant_amplitude(app).await.into_iter();
    let mut out: Vec<Figure> = c.by_ref().take(2).collect();
    out.push(fig23(app).await);
    out.extend(c.by_ref().take(2));
    out.push(fig27(app).await);
    out.extend(c);
    out.extend(table6_program(app).await);
    out
}
