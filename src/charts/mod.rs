//! SVG charts (plotters' SVG backend): work-precision diagrams and contact curves.
//! Presentation only; the physics core does not depend on it.

mod line_chart;
mod work_precision;

pub use line_chart::{Series, line_chart_svg};

/// Width and height of the routes' contact-curve charts, px.
pub const CURVE_CHART_PX: (u32, u32) = (640, 400);
/// Micro per unit (the charts' µm and µs axes).
pub const MICRO: f64 = 1.0e6;
pub use work_precision::work_precision_svg;
