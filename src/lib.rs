//! granulab: a virtual testing machine for single granules.
//!
//! Physics after Antonyuk et al., Granular Matter 12 (2010) 15–47, with the corrections
//! of docs/PHYSICS.md.
//!
//! Dependency rule (each layer uses only those below it; nothing below [`api`] knows
//! HTTP or JSON):
//! * the core — [`math`], [`numerics`], [`contact`] (laws, the law table, contact
//!   assembly), [`closed_form`], [`materials`] (the presets, built from the core's laws);
//! * [`impact`] — the impact engine, driving the core;
//! * [`rigs`] — the compression tester and the free-fall rig, using impact, contact,
//!   numerics, materials and closed_form;
//! * [`dem`] — calibrations exported to LAMMPS, LIGGGHTS and Yade, driving the core;
//! * [`charts`] — SVG charts of results;
//! * [`api`] — the HTTP service: parse, call, serialize, map errors to JSON pointers;
//! * [`serve`] — the server around the router: connection limits, timeouts, shutdown;
//! * [`split_fields`] — serde plumbing of the API: one map read as two typed structs;
//! * [`reproduction`] — the paper reproduced number by number, each row a request to the
//!   API.

#![warn(missing_docs)]

pub mod api;
pub mod charts;
pub mod closed_form;
pub mod contact;
pub mod dem;
pub mod impact;
pub mod materials;
pub mod math;
pub mod numerics;
pub mod reproduction;
pub mod rigs;
pub mod serve;
pub mod spelling;
pub mod split_fields;
