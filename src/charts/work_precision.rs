//! The work-precision diagram: error against wall time and against RHS evaluations,
//! log-log, one line per method.

use super::line_chart::{Series, draw};
use crate::impact::work_precision::WorkPrecision;
use plotters::prelude::*;

fn series(wp: &WorkPrecision, cost: impl Fn(&crate::impact::work_precision::WorkPrecisionPoint) -> f64) -> Vec<Series> {
    let mut out: Vec<Series> = Vec::new();
    for p in &wp.points {
        let label = p.method.to_string();
        let pt = (cost(p), p.error.max(1e-16));
        match out.iter_mut().find(|s| s.label == label) {
            Some(s) => s.points.push(pt),
            None => out.push(Series {
                label,
                points: vec![pt],
            }),
        }
    }
    out
}

/// Two-panel SVG of a sweep.
pub fn work_precision_svg(wp: &WorkPrecision) -> String {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (1200, 480)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let (left, right) = root.split_horizontally(600);
        let title = format!("{}: error vs wall time", wp.scene);
        draw(
            &left,
            &title,
            "wall time per impact, s",
            "error",
            &series(wp, |p| p.wall_time_s),
            true,
            true,
        );
        let title = format!("{}: error vs RHS evaluations", wp.scene);
        draw(
            &right,
            &title,
            "RHS evaluations",
            "error",
            &series(wp, |p| p.rhs_evaluations as f64),
            true,
            true,
        );
        let _ = root.present();
    }
    out
}
