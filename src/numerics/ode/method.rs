//! The methods and one step of any of them.

use super::step::{Stages, Step};
use super::{Dense, OdeSystem, Stats, Vector, dop853, dopri5, explicit, implicit_midpoint};
use crate::math::Real;

/// An integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// Explicit Euler (order 1): always gains energy on an oscillator; kept to show failure.
    Euler,
    /// Symplectic (semi-implicit) Euler: velocities first, then positions (order 1).
    SymplecticEuler,
    /// Velocity Verlet as in LAMMPS/LIGGGHTS (order 2, one force evaluation per step).
    Verlet,
    /// Classical fourth-order Runge–Kutta, fixed step.
    Rk4,
    /// Dormand–Prince 5(4), adaptive, 4th-order dense output.
    Dopri5,
    /// Dormand–Prince 8(5,3) (Hairer's DOP853), adaptive, 7th-order dense output.
    Dop853,
    /// Implicit midpoint rule (order 2, A-stable, symplectic), Newton iterations.
    ImplicitMidpoint,
}

impl Method {
    /// Every method, in chart order.
    pub const ALL: [Method; 7] = [
        Method::Euler,
        Method::SymplecticEuler,
        Method::Verlet,
        Method::Rk4,
        Method::Dopri5,
        Method::Dop853,
        Method::ImplicitMidpoint,
    ];

    /// API name.
    pub fn name(self) -> &'static str {
        match self {
            Method::Euler => "euler",
            Method::SymplecticEuler => "symplectic_euler",
            Method::Verlet => "verlet",
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Dop853 => "dop853",
            Method::ImplicitMidpoint => "implicit_midpoint",
        }
    }

    /// Method from its API name.
    pub fn from_name(name: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Whether the method controls its step from an error estimate.
    pub fn is_adaptive(self) -> bool {
        matches!(self, Method::Dopri5 | Method::Dop853)
    }

    /// Classical order of accuracy.
    pub fn order(self) -> u32 {
        match self {
            Method::Euler | Method::SymplecticEuler => 1,
            Method::Verlet | Method::ImplicitMidpoint => 2,
            Method::Rk4 => 4,
            Method::Dopri5 => 5,
            Method::Dop853 => 8,
        }
    }
}

impl<const D: usize> Step<D> {
    /// Dense output of the step (DOP853 needs three more stages, counted in `stats`).
    pub fn dense<S: OdeSystem<D>>(&self, sys: &S, stats: &mut Stats) -> Dense<D> {
        match &self.stages {
            Stages::Hermite => Dense::Hermite {
                y0: self.y0,
                hd0: self.f0 * self.h,
                y1: self.y1,
                hd1: self.f1 * self.h,
            },
            Stages::Dopri5(k) => dopri5::dense(self, k),
            Stages::Dop853(k) => dop853::dense(sys, self, k, stats),
        }
    }
}

/// One step of `method` from `(t, y)` with `f0 = f(t, y)` and step `h`. For adaptive
/// methods `rtol` and `atol` scale the error estimate.
#[allow(clippy::too_many_arguments)]
pub fn step<const D: usize, S: OdeSystem<D>>(
    method: Method,
    sys: &S,
    t: Real,
    y: &Vector<D>,
    f0: &Vector<D>,
    h: Real,
    rtol: Real,
    atol: &Vector<D>,
    stats: &mut Stats,
) -> Step<D> {
    match method {
        Method::Euler => explicit::euler(sys, t, y, f0, h, stats),
        Method::SymplecticEuler => explicit::symplectic_euler(sys, t, y, f0, h, stats),
        Method::Verlet => explicit::verlet(sys, t, y, f0, h, stats),
        Method::Rk4 => explicit::rk4(sys, t, y, f0, h, stats),
        Method::Dopri5 => dopri5::step(sys, t, y, f0, h, rtol, atol, stats),
        Method::Dop853 => dop853::step(sys, t, y, f0, h, rtol, atol, stats),
        Method::ImplicitMidpoint => implicit_midpoint::step(sys, t, y, f0, h, stats),
    }
}
