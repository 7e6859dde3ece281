//! One line of a rig's model report: an effect, its estimated relative size on the
//! reported results, whether the simulation included it, and why (the type is the impact
//! engine's, [`crate::impact::effects::Effect`], which the rigs extend).

pub use crate::impact::effects::Effect;
