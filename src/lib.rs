//! granulab: a virtual testing machine for single granules.
//!
//! The physics core ([`contact`], [`numerics`], [`materials`], [`closed_form`]) knows
//! nothing of HTTP; the rigs ([`rigs`]) drive the core; the service (to come) is a thin
//! layer on top. Physics after Antonyuk et al., Granular Matter 12 (2010) 15–47, with
//! the corrections of PHYSICS.md.

#![warn(missing_docs)]

pub mod api;
pub mod charts;
pub mod closed_form;
pub mod contact;
pub mod impact;
pub mod materials;
pub mod math;
pub mod numerics;
pub mod rigs;
