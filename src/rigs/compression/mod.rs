//! The compression tester (the paper's Fig. 12): a punch presses one granule against a
//! plate while the machine records time, displacement and force, running a program of
//! load, hold, unload, cycle and rotate steps, each ending on a criterion.
//!
//! Built so far: programs with end criteria and limits, quasi-static equilibrium of the
//! two contacts in series with the machine frame, every law of the core through
//! [`crate::contact::Compressed`], the seeded force sensor, breakage and its detection
//! as a drop from the peak, events, one row per cycle (works, e_eq of Eq. 61, plastic
//! displacement), cyclic hardening tied to the history (Eqs. 54–60, [`hardening`]), the
//! summary and series of granules. The analysis of a measured curve
//! is [`analysis`]; creep at holds is [`creep`].

pub mod analysis;
pub mod creep;
pub mod dry_run;
pub mod fit;
pub mod hardening;
pub mod hardening_spec;
pub mod machine;
mod model_report;
pub mod plan;
pub mod program;
pub mod result;
pub mod run;
pub mod series;
pub mod series_plan;
pub mod series_table;
pub mod spec;
pub mod specimen_results;

pub use machine::{Breakage, Machine};
pub use program::{Control, Pretest, Program, Step, Until};
pub use result::{CompressionResult, EndReason};
pub use run::{Specimen, estimate_samples, run};
