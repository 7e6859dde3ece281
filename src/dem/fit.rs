//! Inputs of a code's model that reproduce a calibration at one velocity: the damping
//! input solved for the restitution (Brent), the stiffness input rescaled for the contact
//! time by the model's power law t_c ∝ p_k^s, alternating until both agree to 1e-12.

use super::codes::{DampingRange, Inputs, Model, Setup};
use super::collision::{Collision, CollisionError, collide_law};
use super::dashpot::undamped_max_overlap;
use crate::math::Real;
use crate::numerics::roots::brent;
use std::time::Instant;

/// What the fit aims at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aim {
    /// Impact speed, m/s.
    pub speed: Real,
    /// Restitution.
    pub restitution: Real,
    /// Contact time, s.
    pub contact_time_s: Real,
}

/// A fitted set of inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fitted {
    /// The inputs.
    pub inputs: Inputs,
    /// What the code's model gives with them at the aim's speed.
    pub collision: Collision,
    /// Outer iterations.
    pub iterations: u32,
}

/// Why no inputs reproduce the aim.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// The model cannot reach a restitution this low.
    #[error("the model's lowest restitution is {lowest:.4}; {asked:.4} cannot be reached")]
    TooLow {
        /// Lowest reachable.
        lowest: Real,
        /// Asked for.
        asked: Real,
    },
    /// The budget ran out.
    #[error(transparent)]
    Budget(#[from] CollisionError),
    /// The alternation did not settle.
    #[error("the fit did not converge")]
    NoConvergence,
}

/// Fit the model's inputs to `aim`.
pub fn fit(model: Model, setup: &Setup, aim: Aim, deadline: Option<Instant>) -> Result<Fitted, FitError> {
    let mut stiffness = model.stiffness_guess(setup, aim.contact_time_s, aim.speed);
    let s_model = model.contact_time_exponent();
    let mut previous: Option<(Real, Real)> = None;
    for iteration in 1..=60 {
        let damping = solve_damping(model, setup, stiffness, aim, deadline)?;
        let inputs = Inputs { stiffness, damping };
        let c = collide_law(&model.law(setup, inputs), setup.contact_mass(), aim.speed, deadline)?;
        let ratio = c.contact_time_s / aim.contact_time_s;
        if (ratio - 1.0).abs() < 1e-12 && iteration > 1 {
            return Ok(Fitted {
                inputs,
                collision: c,
                iterations: iteration,
            });
        }
        // ln t_c against ln p_k: the model's exponent first, then the secant's
        let (lk, lt) = (stiffness.ln(), c.contact_time_s.ln());
        let slope = match previous {
            Some((lk0, lt0)) if (lk - lk0).abs() > 1e-14 => {
                let s = (lt - lt0) / (lk - lk0);
                if s.is_finite() && s * s_model > 0.0 { s } else { s_model }
            }
            _ => s_model,
        };
        previous = Some((lk, lt));
        stiffness = (lk - ratio.ln() / slope).exp();
    }
    Err(FitError::NoConvergence)
}

fn restitution(
    model: Model,
    setup: &Setup,
    inputs: Inputs,
    speed: Real,
    deadline: Option<Instant>,
) -> Result<Real, CollisionError> {
    Ok(collide_law(&model.law(setup, inputs), setup.contact_mass(), speed, deadline)?.restitution)
}

/// The damping input giving the aim's restitution at this stiffness; at the undamped end
/// when the aim is at or above what the model gives there.
fn solve_damping(
    model: Model,
    setup: &Setup,
    stiffness: Real,
    aim: Aim,
    deadline: Option<Instant>,
) -> Result<Real, FitError> {
    let e_of = |d: Real| restitution(model, setup, Inputs { stiffness, damping: d }, aim.speed, deadline);
    let (lo, hi, rising) = match bracket(model, setup, stiffness, aim, &e_of)? {
        Bracket::At(d) => return Ok(d),
        Bracket::Between(lo, hi, rising) => (lo, hi, rising),
    };
    let mut failure = None;
    let root = brent(
        |d| match e_of(d) {
            Ok(e) => {
                if rising {
                    e - aim.restitution
                } else {
                    aim.restitution - e
                }
            }
            Err(err) => {
                failure = Some(err);
                0.0
            }
        },
        lo,
        hi,
        1e-14 * hi,
    );
    if let Some(err) = failure {
        return Err(err.into());
    }
    root.map(|r| r.x).ok_or(FitError::NoConvergence)
}

/// Where the damping input lies: at one end of its range, or between two values with the
/// restitution rising or falling across them.
enum Bracket {
    At(Real),
    Between(Real, Real, bool),
}

/// The damping input's bracket for the aim at this stiffness.
fn bracket(
    model: Model,
    setup: &Setup,
    stiffness: Real,
    aim: Aim,
    e_of: &dyn Fn(Real) -> Result<Real, CollisionError>,
) -> Result<Bracket, FitError> {
    Ok(match model.damping_range() {
        DampingRange::Restitution { lowest } => {
            let top = e_of(1.0)?;
            if aim.restitution >= top {
                return Ok(Bracket::At(1.0));
            }
            let bottom = e_of(lowest)?;
            if aim.restitution < bottom {
                return Err(FitError::TooLow {
                    lowest: bottom,
                    asked: aim.restitution,
                });
            }
            Bracket::Between(lowest, 1.0, true)
        }
        DampingRange::Coefficient => {
            if aim.restitution >= e_of(0.0)? {
                return Ok(Bracket::At(0.0));
            }
            // a start at a damping ratio of about 0.1 at the undamped maximum overlap
            let law1 = *model
                .law(
                    setup,
                    Inputs {
                        stiffness,
                        damping: 1.0,
                    },
                )
                .dashpot()
                .expect("a damping coefficient belongs to a spring-dashpot");
            let m = setup.contact_mass();
            let s_max = undamped_max_overlap(&law1, m, aim.speed);
            let c1 = law1.damping
                * if law1.damping_exponent == 0.0 {
                    1.0
                } else {
                    s_max.powf(law1.damping_exponent)
                };
            let mut hi = 0.2 * (law1.spring_slope(s_max) * m).sqrt() / c1;
            let mut n = 0;
            while e_of(hi)? > aim.restitution {
                hi *= 2.0;
                n += 1;
                if n > 60 {
                    return Err(FitError::NoConvergence);
                }
            }
            Bracket::Between(0.0, hi, false)
        }
        DampingRange::StiffnessRatio => {
            if aim.restitution >= 1.0 - 1e-12 {
                return Ok(Bracket::At(1.0));
            }
            let mut hi = 2.0;
            let mut n = 0;
            while e_of(hi)? > aim.restitution {
                hi = 1.0 + 2.0 * (hi - 1.0);
                n += 1;
                if n > 80 {
                    return Err(FitError::NoConvergence);
                }
            }
            Bracket::Between(1.0, hi, false)
        }
        DampingRange::YieldRatio => {
            // above the contact radius of the elastic impact nothing yields (e = 1)
            let e1 = setup.effective_modulus(stiffness);
            let (m, r, v) = (setup.contact_mass(), setup.contact_radius(), aim.speed);
            let s_hertz = (15.0 * m * v * v / (16.0 * e1 * r.sqrt())).powf(0.4);
            let hi = 1.001 * (r * s_hertz).sqrt() / setup.granule.radius;
            if aim.restitution >= 1.0 - 1e-12 {
                return Ok(Bracket::At(hi));
            }
            let lo = 1e-4 * hi;
            let bottom = e_of(lo)?;
            if aim.restitution < bottom {
                return Err(FitError::TooLow {
                    lowest: bottom,
                    asked: aim.restitution,
                });
            }
            Bracket::Between(lo, hi, true)
        }
    })
}
