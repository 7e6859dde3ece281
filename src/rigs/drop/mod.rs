//! The free-fall rig (the paper's Fig. 13): a granule released at a height falls through
//! air onto a hardened steel plate (normal or inclined), rebounds, and is filmed by a
//! high-speed camera whose frames are tracked to measure restitution, as in the lab.
//!
//! [`flight`] is the fall and the rebound through air, [`plate`] the target, [`run`] one
//! drop with the engine's impact, [`camera`] the frames, [`tracking`] the granule in a
//! frame, [`measure`] restitution from a film, [`film`] a user's own film, [`inputs`] what the rig can simulate, [`effects`] the model report that sizes
//! the model to the scene, [`series`] populations of drops, [`sweep`] sweeps over speed
//! or angle, [`calibration`] and [`presets`] the fitted friction and tilt of the presets.

pub mod calibration;
pub mod camera;
pub mod effects;
pub mod film;
pub mod flight;
pub mod inputs;
pub mod measure;
pub mod plate;
pub mod presets;
pub mod run;
pub mod series;
pub mod sweep;
pub mod track_fit;
pub mod tracking;

pub use run::{Drop, DropError, DropResult, Filming, Release, run};
