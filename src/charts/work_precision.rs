//! The work-precision diagram: error against wall time and against RHS evaluations,
//! log-log, one line per method.

use super::line_chart::{Series, colour, draw};
use crate::impact::work_precision::WorkPrecision;
use plotters::prelude::*;

fn series(wp: &WorkPrecision, cost: impl Fn(&crate::impact::work_precision::WorkPrecisionPoint) -> f64) -> Vec<Series> {
    let mut out: Vec<Series> = Vec::new();
    for p in &wp.points {
        let label = p.method.to_string();
        let pt = (cost(p), p.error.max(1e-16));
        let bad = p.outcome != crate::impact::Outcome::Ok;
        match out.iter_mut().find(|s| s.label == label) {
            Some(s) => {
                s.points.push(pt);
                s.hollow.push(bad);
            }
            None => out.push(Series {
                label,
                points: vec![pt],
                hollow: vec![bad],
            }),
        }
    }
    out
}

/// The error axis, defined.
const ERROR_AXIS: &str = "error = max(|Δe|, |Δt_c|/t_c) against the reference";

/// Two-panel SVG of a sweep.
pub fn work_precision_svg(wp: &WorkPrecision) -> String {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (1200, 600)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let (top, rest) = root.split_vertically(40);
        let _ = top.draw(&Text::new(
            wp.description.to_string(),
            (12, 12),
            ("sans-serif", 15).into_font().color(&BLACK),
        ));
        let (plots, legend) = rest.split_vertically(480);
        let (left, right) = plots.split_horizontally(600);
        let title = format!("{}: error against wall time", wp.scene);
        let by_time = series(wp, |p| p.wall_time_s);
        draw(
            &left,
            &title,
            "wall time per impact, s",
            ERROR_AXIS,
            &by_time,
            true,
            true,
            false,
        );
        let title = format!("{}: error against evaluations", wp.scene);
        draw(
            &right,
            &title,
            "right-hand-side (or force) evaluations",
            ERROR_AXIS,
            &series(wp, |p| p.rhs_evaluations as f64),
            true,
            true,
            false,
        );
        // The legend below the plots, where it hides no curve.
        let style = ("sans-serif", 14).into_font().color(&BLACK);
        for (i, s) in by_time.iter().enumerate() {
            let (x, y) = (20 + 145 * (i as i32 % 8), 14 + 26 * (i as i32 / 8));
            let c = colour(i);
            let _ = legend.draw(&PathElement::new(vec![(x, y + 7), (x + 24, y + 7)], c.stroke_width(3)));
            let _ = legend.draw(&Circle::new((x + 12, y + 7), 3, c.filled()));
            let _ = legend.draw(&Text::new(s.label.clone(), (x + 30, y), style.clone()));
        }
        let _ = legend.draw(&Text::new(
            "filled points: ok; hollow points: inaccurate or unstable (the solver's own checks failed)".to_string(),
            (20, 54),
            ("sans-serif", 13).into_font().color(&BLACK),
        ));
        let _ = root.present();
    }
    out
}
