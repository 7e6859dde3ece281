//! The virtual instruments that drive the core: the compression tester and the
//! free-fall rig.
//!
//! Dependency rule: the rigs use [`crate::impact`], [`crate::contact`],
//! [`crate::numerics`], [`crate::materials`] and [`crate::closed_form`]; the API uses
//! the rigs; nothing here knows JSON or HTTP.

pub mod compression;
pub mod drop;
pub mod model_report;
