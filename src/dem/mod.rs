//! From granulab to DEM: a calibration exported as the inputs of a LAMMPS, LIGGGHTS or
//! Yade contact model, with a runnable check script, the step to use, what the code will
//! compute (granulab simulates the code's own force law with its conventions), and the
//! mismatch between the code's model and granulab's calibrated law.
//!
//! Drives the core; knows nothing of HTTP or JSON.

pub mod chart;
pub mod codes;
pub mod collision;
pub mod collision_common;
pub mod conventions;
pub mod dashpot;
pub mod export;
pub mod fit;
pub mod hysteresis;
pub mod law;
pub mod plan;
pub mod range_fit;
pub mod rate_independent;
pub mod thornton_ning;

pub use codes::{Code, Contact, GranuleData, Inputs, Model, Setup};
pub use export::{Export, ExportError, FitMode, Reference, export};
pub use plan::{Plan, PlanError};
