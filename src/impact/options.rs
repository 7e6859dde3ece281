//! How to integrate.

use crate::math::Real;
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

/// How an impact is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MethodChoice {
    /// The cheapest method that meets `rtol` for the scene: `energy_quadrature` where it
    /// applies (normal impacts of rate-independent laws), DOP853 otherwise.
    Auto,
    /// The energy balance of each branch and Gauss quadrature of t = ∫ds/v
    /// ([`super::energy_quadrature`]).
    EnergyQuadrature,
    /// Time integration with one of the integrators.
    Integrate(Method),
}

impl From<Method> for MethodChoice {
    fn from(m: Method) -> Self {
        MethodChoice::Integrate(m)
    }
}

impl MethodChoice {
    /// API name.
    pub fn name(self) -> &'static str {
        match self {
            MethodChoice::Auto => "auto",
            MethodChoice::EnergyQuadrature => "energy_quadrature",
            MethodChoice::Integrate(m) => m.name(),
        }
    }

    /// From the API name.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "auto" => Some(MethodChoice::Auto),
            "energy_quadrature" => Some(MethodChoice::EnergyQuadrature),
            other => Method::from_name(other).map(MethodChoice::Integrate),
        }
    }

    /// Every API name, in chart order.
    pub fn names() -> Vec<&'static str> {
        let mut v = vec!["auto", "energy_quadrature"];
        v.extend(Method::ALL.iter().map(|m| m.name()));
        v
    }

    /// The integrator when one is named (None for auto and energy_quadrature).
    pub fn integrator(self) -> Option<Method> {
        match self {
            MethodChoice::Integrate(m) => Some(m),
            _ => None,
        }
    }

    /// Whether the method takes `rtol` (adaptive integrators, auto).
    pub fn takes_rtol(self) -> bool {
        match self {
            MethodChoice::Auto => true,
            MethodChoice::EnergyQuadrature => false,
            MethodChoice::Integrate(m) => m.is_adaptive(),
        }
    }

    /// Whether the method takes `dt_s` and `events` (fixed-step integrators).
    pub fn takes_fixed_step(self) -> bool {
        matches!(self, MethodChoice::Integrate(m) if !m.is_adaptive())
    }
}

/// Solver settings of one impact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolverOptions {
    /// Method (default `auto`).
    pub method: MethodChoice,
    /// Relative tolerance of the adaptive methods (on scaled variables).
    pub rtol: Real,
    /// Fixed step, s (fixed-step methods; default: estimated contact time / 100).
    pub dt: Option<Real>,
    /// Locate events and restart the step there (fixed-step methods; adaptive ones
    /// always do). Without events, branch switches and separation happen at step ends,
    /// and the tangential spring is clipped to the Coulomb limit after each step, as in
    /// DEM codes.
    pub events: bool,
    /// Behaviour beyond the stability bound.
    pub on_unstable: OnUnstable,
    /// Largest number of step attempts (accepted and rejected).
    pub max_steps: u64,
    /// Wall-clock deadline; past it the integration ends with `time_limit`.
    pub deadline: Option<std::time::Instant>,
    /// Points of the sampled curves (0: none).
    pub curve_points: usize,
    /// Gauss–Legendre points per piece of the energy_quadrature method (2–64).
    pub quadrature_points: usize,
    /// Record the free flight before and after the contact.
    pub flight: Option<super::flight::FlightRequest>,
}

/// Gauss–Legendre points per piece of energy_quadrature by default (error below 1e-12 on
/// every built-in rate-independent law, tests/energy_quadrature.rs).
pub const DEFAULT_QUADRATURE_POINTS: usize = 12;

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            method: MethodChoice::Auto,
            rtol: 1e-8,
            dt: None,
            events: true,
            on_unstable: OnUnstable::Refuse,
            max_steps: 2_000_000,
            deadline: None,
            curve_points: 0,
            quadrature_points: DEFAULT_QUADRATURE_POINTS,
            flight: None,
        }
    }
}
