//! The impact engine: one granule hitting a wall (rigid or elastic) or another granule,
//! integrated through one contact with any normal law of the core, with event location
//! at contact start, maximum overlap, stick/slip transitions and separation.
//!
//! Results carry their accuracy: the solver's statistics, an `outcome` (ok, inaccurate,
//! unstable) with warnings, and an `end_reason` (after argmin's termination reasons).

mod analytic_ends;
pub mod effects;
pub mod energy_quadrature;
mod engine;
mod error;
pub mod flight;
mod guard;
mod integration;
mod model_report;
mod options;
pub mod plan;
mod power_branch;
mod result;
mod scene;
pub mod spec;
mod system;
pub mod validity;
pub mod work_precision;

pub use engine::simulate;
pub use error::ImpactError;
pub use guard::{StabilityEstimate, stability_estimate};
pub use options::{MethodChoice, OnUnstable, SolverOptions};
pub use result::{ContactHistory, Curves, EndReason, ImpactResult, Outcome, SolverReport, TangentialResult};
pub use scene::ImpactScene;
