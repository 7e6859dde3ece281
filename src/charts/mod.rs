//! SVG charts (plotters' SVG backend): work-precision diagrams and contact curves.
//! Presentation only; the physics core does not depend on it.

mod line_chart;
mod work_precision;

pub use line_chart::{Series, line_chart_svg};
pub use work_precision::work_precision_svg;
