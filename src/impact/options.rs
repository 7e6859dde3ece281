//! How to integrate.

use crate::numerics::ode::Method;

/// What to do when a fixed step exceeds the method's stability bound.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OnUnstable {
    /// Refuse with an error that names the bound and a suggested step.
    #[default]
    Refuse,
    /// Run anyway and report `unstable`.
    Run,
}

/// Solver settings of one impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverOptions {
    /// Integration method.
    pub method: Method,
    /// Relative tolerance of the adaptive methods (on scaled variables).
    pub rtol: f64,
    /// Fixed step, s (fixed-step methods; default: estimated contact time / 100).
    pub dt: Option<f64>,
    /// Locate events and restart the step there (fixed-step methods; adaptive ones
    /// always do). Without events, branch switches and separation happen at step ends,
    /// and the tangential spring is clipped to the Coulomb limit after each step, as in
    /// DEM codes.
    pub events: bool,
    /// Behaviour beyond the stability bound.
    pub on_unstable: OnUnstable,
    /// Largest number of steps.
    pub max_steps: u64,
    /// Points of the sampled curves (0: none).
    pub curve_points: usize,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            method: Method::Dop853,
            rtol: 1e-8,
            dt: None,
            events: true,
            on_unstable: OnUnstable::Refuse,
            max_steps: 2_000_000,
            curve_points: 0,
        }
    }
}

impl SolverOptions {
    /// Options for a method with its defaults.
    pub fn with_method(method: crate::numerics::ode::Method) -> Self {
        SolverOptions {
            method,
            ..Default::default()
        }
    }
}
