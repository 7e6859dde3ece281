//! The compression routes, split like the drop routes: the requests and their
//! conversion to the rig's specs (`request.rs`), one test (`test.rs`), a series
//! (`series.rs`), the API's views of the results (`view.rs`) and the analysis of a
//! measured curve (`analysis.rs`).

pub mod analysis;
pub mod request;
pub mod series;
pub mod test;
pub mod view;

pub use analysis::{AnalysisRequest, CurveSpec, post_analysis};
pub use request::{
    BreakageSpec, CompressionRequest, DetectionSpec, HardeningSpec, MachineSpec, SeriesBreakage, SeriesRequest,
};
pub use series::post_series;
pub use test::{CompressionQuery, post};
