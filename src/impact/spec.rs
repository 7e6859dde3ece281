//! What one impact asks for, in the core's words (SI; `None`: the default), before it is
//! checked: the granule and its partner, the approach, the history, the tangential law,
//! the solver and the records. [`super::plan::plan`] checks it and builds the scene.

use crate::materials::granule::GranuleSpec;
use crate::math::Real;

/// Largest number of curve points.
pub const MAX_CURVE_POINTS: usize = 10_000;
/// Largest granule diameter, m. The laws hold at any size (their validity is the strain
/// s_max/R, checked for each impact); this bound only keeps the numbers in range, and
/// takes a DEM code's test spheres (LAMMPS' 0.2 m spinning sphere) and boulders alike.
pub const MAX_DIAMETER_M: Real = 10.0;
/// Largest number of fixed steps one request may ask for.
pub const MAX_STEPS: Real = 2.0e6;
/// Largest impact speed, m/s.
pub const MAX_SPEED_M_PER_S: Real = 100.0;
/// Largest impact angle from the normal, degrees.
pub const MAX_ANGLE_DEG: Real = 89.9;
/// Largest spin, rad/s.
pub const MAX_SPIN_RAD_PER_S: Real = 1.0e6;
/// Largest starting gap, m.
pub const MAX_GAP_M: Real = 10.0;
/// Largest body-force acceleration, m/s².
pub const MAX_GRAVITY_M_PER_S2: Real = 1.0e4;
/// Largest friction coefficient.
pub const MAX_FRICTION: Real = 2.0;
/// Largest k_t/k_n.
pub const MAX_STIFFNESS_RATIO: Real = 10.0;
/// Largest recorded rebound time, s.
pub const MAX_REBOUND_TIME_S: Real = 10.0;
/// Points of a recorded trajectory: fewest, most.
pub const FLIGHT_POINTS: (usize, usize) = (2, 10_000);
/// Tolerances of the adaptive methods: smallest, largest.
pub const RTOL_RANGE: (Real, Real) = (1.0e-14, 0.1);
/// Largest fixed step, s.
pub const MAX_DT_S: Real = 1.0;

/// The defaults of an impact.
pub mod defaults {
    use crate::math::Real;
    /// Impact speed, m/s.
    pub const SPEED_M_PER_S: Real = 2.0;
    /// Points of the sampled curves.
    pub const CURVE_POINTS: usize = 200;
    /// Tolerance of the adaptive methods.
    pub const RTOL: Real = 1.0e-8;
    /// Points of each recorded trajectory.
    pub const FLIGHT_POINTS: usize = 50;
}

/// The tangential law of an oblique impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentialSpec {
    /// μ.
    pub friction: Real,
    /// k_t/k_n (default: Mindlin 2(1−ν)/(2−ν) with the granule's ν).
    pub stiffness_ratio: Option<Real>,
}

/// Solver settings as asked.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SolverSpec {
    /// Method name (default auto).
    pub method: Option<String>,
    /// Tolerance of the adaptive methods.
    pub rtol: Option<Real>,
    /// Fixed step, s (default t_c/100).
    pub dt: Option<Real>,
    /// Locate events (default true).
    pub events: Option<bool>,
    /// `refuse` (default) or `run`.
    pub on_unstable: Option<String>,
}

/// What free flight to record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightSpec {
    /// Time after separation, s.
    pub rebound_time: Real,
    /// Points of each trajectory.
    pub points: Option<usize>,
}

/// One impact as asked.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ImpactSpec {
    /// The granule, its law and the target (default: the rig's steel plate).
    pub granule: GranuleSpec,
    /// Impact speed, m/s.
    pub velocity: Option<Real>,
    /// Angle from the normal, degrees (default 0).
    pub angle_deg: Option<Real>,
    /// Spin about the axis normal to the plane of impact, rad/s (default 0).
    pub spin: Option<Real>,
    /// Largest overlap of an earlier load of the same contact, m.
    pub prior_max_overlap: Option<Real>,
    /// Tangential law (absent: frictionless).
    pub tangential: Option<TangentialSpec>,
    /// Solver settings.
    pub solver: SolverSpec,
    /// Points of the sampled curves.
    pub curve_points: Option<usize>,
    /// Distance to the target at t = 0, m (default 0).
    pub initial_gap: Option<Real>,
    /// Body-force acceleration towards the target, m/s² (default 0).
    pub gravity: Option<Real>,
    /// Free flight to record.
    pub flight: Option<FlightSpec>,
}
