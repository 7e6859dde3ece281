//! The free-fall rig's two calibrations of the presets, each marked as fitted:
//! * the friction coefficient μ, fitted so that the tangential restitution e_t(Θ) of an
//!   oblique impact at the paper's 2.3 m/s has its minimum at the angle of Fig. 36;
//! * the spread of the contact normal's tilt (non-sphericity, roughness), fitted so that
//!   the fraction of valid drops (rebound angle ≤ 8°) is the paper's.

use super::flight::FlightModel;
use super::plate::Plate;
use super::run::{Drop, Release, run};
use crate::contact::tangential::CundallStrack;
use crate::math::Real;
use crate::numerics::special::erf_inv;

/// The impact speed of the paper's oblique impacts, m/s.
pub const OBLIQUE_SPEED: Real = 2.3;

/// e_t of a drop at the given inclination (rad) and friction, in vacuum at 2.3 m/s.
pub fn tangential_restitution(
    base: &Drop,
    plate: Plate,
    inclination: Real,
    friction: Real,
    stiffness_ratio: Real,
) -> Option<Real> {
    let mut d = *base;
    d.release = Release::Velocity(OBLIQUE_SPEED);
    d.flight = FlightModel::vacuum(base.flight.gravity);
    d.plate = Plate { inclination, ..plate };
    d.tilt = 0.0;
    d.filming = None;
    d.tangential = Some(CundallStrack::new(friction, stiffness_ratio).ok()?);
    run(&d, None).ok()?.restitution_tangential
}

/// The angle (rad, in [3°, 75°]) of the minimum of e_t(Θ) by golden section.
pub fn angle_of_minimum(base: &Drop, plate: Plate, friction: Real, stiffness_ratio: Real) -> Option<Real> {
    let f = |a: Real| tangential_restitution(base, plate, a, friction, stiffness_ratio).unwrap_or(Real::INFINITY);
    // a coarse scan first: e_t may be flat at small angles
    let grid: Vec<Real> = (1..=25).map(|i| (3.0 * i as Real).to_radians()).collect();
    let values: Vec<Real> = grid.iter().map(|a| f(*a)).collect();
    let k = (0..grid.len()).min_by(|a, b| values[*a].total_cmp(&values[*b]))?;
    let (lo, hi) = (grid[k.saturating_sub(1)], grid[(k + 1).min(grid.len() - 1)]);
    // the minimum of e_t is the maximum of −e_t
    Some(crate::numerics::roots::golden_max(|a| -f(a), lo, hi, 1e-4).0)
}

/// μ whose e_t minimum lies at `angle` (rad), by bisection on μ in [0.005, 1].
pub fn friction_for_minimum_at(base: &Drop, plate: Plate, angle: Real, stiffness_ratio: Real) -> Option<Real> {
    let (mut lo, mut hi) = (0.005f64, 1.0f64);
    let at = |mu: Real| angle_of_minimum(base, plate, mu, stiffness_ratio);
    if at(lo)? > angle || at(hi)? < angle {
        return None;
    }
    for _ in 0..30 {
        let mid = (lo * hi).sqrt();
        if at(mid)? < angle {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi / lo < 1.0 + 1e-4 {
            break;
        }
    }
    Some((lo * hi).sqrt())
}

/// The rebound angle's growth with the tilt of the contact normal, κ = dθ_R/dψ at small
/// ψ (a drop at ψ = 0.5°).
pub fn rebound_angle_per_tilt(base: &Drop) -> Option<Real> {
    let psi: Real = 0.5f64.to_radians();
    let mut d = *base;
    d.tilt = psi;
    d.filming = None;
    let r = run(&d, None).ok()?;
    Some(r.rebound_angle_deg.to_radians().abs() / psi)
}

/// The standard deviation of the tilt (rad) for which a fraction `valid_fraction` of the
/// rebound angles stays within `max_angle` (rad): P(|κψ| ≤ θ) = erf(θ/(κσ√2)).
pub fn tilt_std_for(valid_fraction: Real, max_angle: Real, kappa: Real) -> Real {
    max_angle / (kappa * std::f64::consts::SQRT_2 * erf_inv(valid_fraction.clamp(1e-6, 1.0 - 1e-6)))
}
