//! Closed forms of the paper and of the models it reviews (exact constants,
//! docs/PHYSICS.md §5.1). These are the independent references the tests and the
//! work-precision charts compare the numerical results with.

pub mod drag;
pub mod elastic_plastic_impact;
pub mod hertz_impact;
pub mod restitution;
pub mod waves;
pub mod works;
