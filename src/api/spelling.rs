//! The wire spelling's refusal of old names, shared with the core's validators (see
//! `crate::spelling`).

pub use crate::spelling::respelled;
