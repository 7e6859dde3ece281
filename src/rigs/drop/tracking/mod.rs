//! Finding the granule in frames.
//!
//! [`spot`] finds it in one of the rig's own rendered frames (bright on black, a known
//! size: the connected bright regions and a two-pass centroid). A user's film is tracked as
//! image analysis does it: [`levels`] reads its frames at their bit depth, [`background`]
//! models the scene without the granule (the per-pixel median of frames spread over the
//! film) and the sensor's noise, [`mask`] keeps the region of interest and leaves out the
//! plate and the user's rectangles, [`select`] finds the regions brighter than the
//! background by a threshold from its noise and refines the granule's centroid, and
//! [`link`] chooses the granule by its size and its continuity with the track.

pub mod background;
pub mod levels;
pub mod link;
pub mod mask;
pub mod select;
pub mod spot;

pub use spot::{MARKER_LEVEL, SATURATION, Spot, THRESHOLD, locate};
