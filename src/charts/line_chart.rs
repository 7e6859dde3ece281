//! A plain line chart with linear or logarithmic axes.

use plotters::prelude::*;

/// One named line.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Points drawn hollow (a failed check: inaccurate or unstable), by index.
    pub hollow: Vec<bool>,
}

impl Series {
    /// A line whose points are all good.
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            hollow: Vec::new(),
        }
    }
}

/// The colour of the i-th series.
pub(super) fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn bounds(series: &[Series], log: bool, pick: impl Fn(&(f64, f64)) -> f64) -> (f64, f64) {
    let vals = series
        .iter()
        .flat_map(|s| s.points.iter().map(&pick))
        .filter(|v| v.is_finite() && (!log || *v > 0.0));
    let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if !lo.is_finite() {
        return if log { (1e-16, 1.0) } else { (0.0, 1.0) };
    }
    if log {
        let (l, h) = (lo.log10().floor(), hi.log10().ceil());
        (10f64.powf(l), 10f64.powf(if h > l { h } else { l + 1.0 }))
    } else {
        let pad = if hi > lo {
            0.05 * (hi - lo)
        } else {
            0.5 * lo.abs().max(1.0)
        };
        (lo - pad, hi + pad)
    }
}

/// Draw `series` into an SVG string of `width` × `height` pixels.
#[allow(clippy::too_many_arguments)]
pub fn line_chart_svg(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_x: bool,
    log_y: bool,
    width: u32,
    height: u32,
) -> String {
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        draw(&root, title, x_label, y_label, series, log_x, log_y, true);
        let _ = root.present();
    }
    out
}

/// Draw into an existing area (used for multi-panel charts), with the legend inside the
/// plot when `legend_inside`.
#[allow(clippy::too_many_arguments)]
pub(super) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_x: bool,
    log_y: bool,
    legend_inside: bool,
) {
    let _ = area.fill(&WHITE);
    let (x0, x1) = bounds(series, log_x, |p| p.0);
    let (y0, y1) = bounds(series, log_y, |p| p.1);
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70);
    macro_rules! finish {
        ($chart:expr) => {{
            let mut chart = $chart;
            let _ = chart
                .configure_mesh()
                .x_desc(x_label)
                .y_desc(y_label)
                .x_labels(6)
                .y_labels(8)
                .x_label_formatter(&|v| format_tick(*v))
                .y_label_formatter(&|v| format_tick(*v))
                .draw();
            for (i, s) in series.iter().enumerate() {
                let color = PALETTE[i % PALETTE.len()];
                let keep = |p: &(f64, f64)| {
                    p.0.is_finite() && p.1.is_finite() && (!log_x || p.0 > 0.0) && (!log_y || p.1 > 0.0)
                };
                let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(keep).collect();
                let hollow: Vec<bool> = s
                    .points
                    .iter()
                    .enumerate()
                    .filter(|(_, p)| keep(p))
                    .map(|(i, _)| s.hollow.get(i).copied().unwrap_or(false))
                    .collect();
                if let Ok(ann) =
                    chart.draw_series(plotters::series::LineSeries::new(pts.clone(), color.stroke_width(2)))
                {
                    ann.label(s.label.clone())
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
                }
                let _ = chart.draw_series(pts.iter().zip(&hollow).map(|(p, h)| {
                    if *h {
                        Circle::new(*p, 4, color.stroke_width(2))
                    } else {
                        Circle::new(*p, 3, color.filled())
                    }
                }));
            }
            if series.len() > 1 && legend_inside {
                let _ = chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .position(SeriesLabelPosition::UpperRight)
                    .draw();
            }
        }};
    }
    match (log_x, log_y) {
        (true, true) => {
            if let Ok(c) = builder.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale()) {
                finish!(c)
            }
        }
        (true, false) => {
            if let Ok(c) = builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1) {
                finish!(c)
            }
        }
        (false, true) => {
            if let Ok(c) = builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale()) {
                finish!(c)
            }
        }
        (false, false) => {
            if let Ok(c) = builder.build_cartesian_2d(x0..x1, y0..y1) {
                finish!(c)
            }
        }
    }
}

/// Short tick labels: 1e-8, 0.001, 250, 3.5e6.
fn format_tick(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if !(1e-3..1e4).contains(&a) {
        format!("{v:.1e}").replace(".0e", "e")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}
