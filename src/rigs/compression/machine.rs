//! The testing machine: its sampling, its frame in series with the granule, its force
//! sensor (noise and resolution, seeded), breakage and its detection.

use crate::math::Real;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The machine's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Machine {
    /// Sampling rate, Hz (default 1000).
    pub sampling_hz: Real,
    /// Frame stiffness in series with the granule, N/m (None: a stiff frame).
    pub frame_stiffness: Option<Real>,
    /// Standard deviation of the force sensor's noise, N (0: none).
    pub force_noise: Real,
    /// Resolution of the force sensor, N (0: continuous).
    pub force_resolution: Real,
    /// Seed of the noise.
    pub seed: u64,
}

impl Default for Machine {
    fn default() -> Self {
        Machine {
            sampling_hz: 1000.0,
            frame_stiffness: None,
            force_noise: 0.0,
            force_resolution: 0.0,
            seed: 1,
        }
    }
}

/// Breakage of the granule and the machine's detection of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Breakage {
    /// Breakage force F_B, N (None: the granule does not break).
    pub force: Option<Real>,
    /// Detection: the force falls by this percentage of the peak (default 80).
    pub drop_percent_of_peak: Real,
    /// Detection is armed once the force exceeds this, N.
    pub activation_force: Real,
}

impl Default for Breakage {
    fn default() -> Self {
        Breakage {
            force: None,
            drop_percent_of_peak: 80.0,
            activation_force: 0.1,
        }
    }
}

/// A breakage force drawn for one granule: normal with the preset's mean and standard
/// deviation, seeded, at least 5 % of the mean.
pub fn draw_breakage_force(mean: Real, std: Real, seed: u64) -> Real {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let z = standard_normal(&mut rng);
    (mean + std * z).max(0.05 * mean)
}

pub use crate::numerics::random::standard_normal;

/// The force sensor: noise and resolution.
pub struct Sensor {
    rng: ChaCha8Rng,
    noise: Real,
    resolution: Real,
}

impl Sensor {
    /// The sensor of a machine.
    pub fn new(m: &Machine) -> Self {
        Sensor {
            rng: ChaCha8Rng::seed_from_u64(m.seed),
            noise: m.force_noise,
            resolution: m.force_resolution,
        }
    }

    /// The reading of a true force, N.
    pub fn read(&mut self, force: Real) -> Real {
        let noisy = if self.noise > 0.0 {
            force + self.noise * standard_normal(&mut self.rng)
        } else {
            force
        };
        if self.resolution > 0.0 {
            (noisy / self.resolution).round() * self.resolution
        } else {
            noisy
        }
    }
}
