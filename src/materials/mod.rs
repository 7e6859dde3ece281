//! The material library: the paper's granules (Tables 2–7), the steel target and air,
//! built into the binary from `data/materials.json` (the paper's granules as data).
//! Every value is SI and keeps its standard deviation and its source.

mod calibration;
mod derived;
pub mod granule;
mod library;
mod material;
mod parameter;

pub use calibration::{Calibration, compression_unloading_for_restitution};
pub use library::{Air, Library, Target, library};
pub use material::{Material, Table5};
pub use parameter::Parameter;
