//! Inputs of a code's model fitted to a calibration over the whole velocity range: least
//! squares of the relative errors of the restitution and of the contact time at every
//! velocity, all 2N residuals weighted equally,
//!
//! S(p_k, p_d) = Σ_i [(e_i^code/e_i − 1)² + (t_c,i^code/t_c,i − 1)²],
//!
//! minimised by Levenberg–Marquardt on ln p_k and the damping input in its own
//! coordinate (forward differences), started from the exact fit at the median velocity
//! (at the most dissipative one when the model is undamped at the median).
//! The velocities are sorted first, so the order of the user's list does not matter.

use super::codes::{DampingRange, Inputs, Model, Setup};
use super::collision::{CollisionError, collide_law};
use super::fit::{Aim, FitError, Fitted, fit};
use crate::math::Real;
use crate::numerics::ode::Limit;
use std::time::Instant;

/// Most Levenberg–Marquardt iterations.
pub const MAX_ITERATIONS: u32 = 40;

/// The damping input in the coordinate the fit steps: unbounded where the input is
/// one-sided, clamped where it has two ends.
#[derive(Clone, Copy)]
struct Coordinate(DampingRange);

impl Coordinate {
    /// `None`: the input sits at its undamped end and stays there (the damping cannot
    /// raise the restitution further).
    fn u_of(self, d: Real) -> Option<Real> {
        match self.0 {
            DampingRange::Coefficient => (d > 0.0).then(|| d.ln()),
            DampingRange::StiffnessRatio => (d > 1.0).then(|| (d - 1.0).ln()),
            DampingRange::YieldRatio => Some(d.ln()),
            DampingRange::Restitution { .. } => Some(d),
        }
    }
    fn input_of(self, u: Real) -> Real {
        match self.0 {
            DampingRange::Coefficient => u.exp(),
            DampingRange::StiffnessRatio => 1.0 + u.exp(),
            DampingRange::YieldRatio => u.exp(),
            DampingRange::Restitution { lowest } => u.clamp(lowest, 1.0),
        }
    }
    /// A forward-difference step of u (backward at the top of a restitution input).
    fn step(self, u: Real) -> Real {
        match self.0 {
            DampingRange::Restitution { .. } if u > 1.0 - 1e-5 => -1e-6,
            _ => 1e-6,
        }
    }
}

/// The least-squares problem: the model, the aims and the damping's coordinate.
struct Problem<'a> {
    model: Model,
    setup: &'a Setup,
    aims: Vec<Aim>,
    coord: Coordinate,
    /// The damping input when it stays at its undamped end.
    fixed_damping: Option<Real>,
    deadline: Option<Instant>,
}

/// A point of the fit: (ln p_k, u) and its residuals.
type Point = ([Real; 2], Vec<Real>);

impl Problem<'_> {
    fn inputs(&self, x: &[Real; 2]) -> Inputs {
        Inputs {
            stiffness: x[0].exp(),
            damping: self.fixed_damping.unwrap_or_else(|| self.coord.input_of(x[1])),
        }
    }

    /// Relative residuals of the model at every aim.
    fn residuals(&self, x: &[Real; 2]) -> Result<Vec<Real>, CollisionError> {
        let law = self.model.law(self.setup, self.inputs(x));
        let mut r = Vec::with_capacity(2 * self.aims.len());
        for a in &self.aims {
            let c = collide_law(&law, self.setup.contact_mass(), a.speed, self.deadline)?;
            r.push(c.restitution / a.restitution - 1.0);
            r.push(c.contact_time_s / a.contact_time_s - 1.0);
        }
        Ok(r)
    }

    /// Forward-difference Jacobian columns (ln p_k, u); the second is zero when the
    /// damping stays at its undamped end.
    fn jacobian(&self, x: &[Real; 2], r: &[Real]) -> Result<[Vec<Real>; 2], CollisionError> {
        let column = |k: usize, h: Real| -> Result<Vec<Real>, CollisionError> {
            let mut xh = *x;
            xh[k] += h;
            let rh = self.residuals(&xh)?;
            Ok(rh.iter().zip(r).map(|(a, b)| (a - b) / h).collect())
        };
        let j0 = column(0, 1e-6)?;
        let j1 = match self.fixed_damping {
            None => column(1, self.coord.step(x[1]))?,
            Some(_) => vec![0.0; r.len()],
        };
        Ok([j0, j1])
    }

    /// One Levenberg–Marquardt step that lowers the cost (raising λ until one does);
    /// `None` when no step lowers it.
    fn improve(
        &self,
        (x, r): &Point,
        jac: &[Vec<Real>; 2],
        lambda: &mut Real,
    ) -> Result<Option<Point>, CollisionError> {
        let dot = |a: &[Real], b: &[Real]| a.iter().zip(b).map(|(p, q)| p * q).sum::<Real>();
        let (a00, a01, a11) = (dot(&jac[0], &jac[0]), dot(&jac[0], &jac[1]), dot(&jac[1], &jac[1]));
        let (g0, g1) = (dot(&jac[0], r), dot(&jac[1], r));
        let s = cost(r);
        for _ in 0..30 {
            let (b00, b11) = (a00 * (1.0 + *lambda) + 1e-300, a11 * (1.0 + *lambda) + 1e-300);
            let (d0, d1) = if a11 == 0.0 {
                (-g0 / b00, 0.0)
            } else {
                let det = b00 * b11 - a01 * a01;
                (-(b11 * g0 - a01 * g1) / det, -(b00 * g1 - a01 * g0) / det)
            };
            // at most a factor e in the stiffness (and in a one-sided damping input) per
            // step, at most 0.1 in a coefficient of restitution
            let u_limit = match self.coord.0 {
                DampingRange::Restitution { .. } => 0.1,
                _ => 1.0,
            };
            let scale = (1.0 / d0.abs().max(1e-300))
                .min(u_limit / d1.abs().max(1e-300))
                .min(1.0);
            let x1 = [x[0] + d0 * scale, x[1] + d1 * scale];
            if !(x1[0].is_finite() && x1[1].is_finite()) {
                *lambda *= 10.0;
                continue;
            }
            match self.residuals(&x1) {
                Ok(r1) if cost(&r1) < s => {
                    *lambda = (*lambda / 10.0).max(1e-9);
                    return Ok(Some((x1, r1)));
                }
                // the deadline ends the fit; a trial input whose collision never ends
                // (or blows up) is a step too far
                Err(CollisionError::Budget(Limit::Time)) => return Err(CollisionError::Budget(Limit::Time)),
                Ok(_) | Err(_) => *lambda *= 10.0,
            }
        }
        Ok(None)
    }
}

fn cost(r: &[Real]) -> Real {
    r.iter().map(|x| x * x).sum()
}

/// The aims sorted by speed: the order the fit sees whatever the user's order.
pub fn sorted(aims: &[Aim]) -> Vec<Aim> {
    let mut s = aims.to_vec();
    s.sort_by(|a, b| {
        a.speed
            .total_cmp(&b.speed)
            .then(a.restitution.total_cmp(&b.restitution))
            .then(a.contact_time_s.total_cmp(&b.contact_time_s))
    });
    s
}

/// Fit the model's inputs to all `aims` in the least-squares sense.
pub fn fit_range(model: Model, setup: &Setup, aims: &[Aim], deadline: Option<Instant>) -> Result<Fitted, FitError> {
    let aims = sorted(aims);
    let mut start = fit(model, setup, aims[(aims.len() - 1) / 2], deadline)?;
    if aims.len() == 1 {
        return Ok(start);
    }
    let coord = Coordinate(model.damping_range());
    // a start at (or next to) the undamped end, the median aim elastic, while another aim
    // needs damping: start from the most dissipative aim instead
    let lowest = aims
        .iter()
        .copied()
        .min_by(|a, b| a.restitution.total_cmp(&b.restitution));
    if let Some(low) = lowest
        && start.collision.restitution > 1.0 - 1e-6
        && low.restitution < 1.0 - 1e-6
    {
        start = fit(model, setup, low, deadline)?;
    }
    let u0 = coord.u_of(start.inputs.damping);
    let p = Problem {
        model,
        setup,
        aims,
        coord,
        fixed_damping: u0.is_none().then_some(start.inputs.damping),
        deadline,
    };
    let x = [start.inputs.stiffness.ln(), u0.unwrap_or(0.0)];
    let mut point = (x, p.residuals(&x)?);
    let mut lambda = 1e-3;
    let mut iterations = start.iterations;
    for _ in 0..MAX_ITERATIONS {
        iterations += 1;
        let jac = p.jacobian(&point.0, &point.1)?;
        let Some(next) = p.improve(&point, &jac, &mut lambda)? else {
            break;
        };
        let (s, s1) = (cost(&point.1), cost(&next.1));
        point = next;
        if s - s1 <= 1e-12 * s.max(1e-300) || s1 < 1e-24 {
            break;
        }
    }
    let inputs = p.inputs(&point.0);
    let collision = collide_law(
        &model.law(setup, inputs),
        setup.contact_mass(),
        p.aims[0].speed,
        deadline,
    )?;
    Ok(Fitted {
        inputs,
        collision,
        iterations,
    })
}
