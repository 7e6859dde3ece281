//! Seeded random deviates.

use crate::math::Real;
use rand::distr::Distribution;
use rand_chacha::ChaCha8Rng;

/// One standard normal deviate (Box–Muller).
pub fn standard_normal(rng: &mut ChaCha8Rng) -> Real {
    let u = rand::distr::Uniform::new(Real::EPSILON, 1.0).expect("valid range");
    let (a, b): (Real, Real) = (u.sample(rng), u.sample(rng));
    (-2.0 * a.ln()).sqrt() * (2.0 * crate::math::PI * b).cos()
}
