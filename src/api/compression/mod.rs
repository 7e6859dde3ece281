//! The compression routes, split like the drop routes: the requests and their
//! conversion to the rig's specs (`request.rs`), one test (`test.rs`), a series
//! (`series.rs`), the API's views of the results (`view.rs`); the analysis of a
//! measured curve is `api/compression_analysis.rs`.

pub mod request;
pub mod series;
pub mod test;
pub mod view;

pub use request::{
    BreakageSpec, CompressionRequest, DetectionSpec, HardeningSpec, MachineSpec, SeriesBreakage, SeriesRequest,
};
pub use series::post_series;
pub use test::{CompressionQuery, post};
