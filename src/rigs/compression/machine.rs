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
    /// Pause of the punch at each reversal from loading to unloading, s (default 0: an
    /// instant reversal). The paper's machine needs about 10 s (Fig. 20); the granule
    /// creeps at the held position meanwhile (creep.rs), so the force relaxes at each peak.
    pub reversal_pause: Real,
}

impl Default for Machine {
    fn default() -> Self {
        Machine {
            sampling_hz: 1000.0,
            frame_stiffness: None,
            force_noise: 0.0,
            force_resolution: 0.0,
            seed: 1,
            reversal_pause: 0.0,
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
    /// Time the force takes to fall from F_B to the residual force, s (default 2 ms).
    pub fall_time: Real,
    /// Force the fragments still carry after the fall, as a fraction of F_B (default 0.02).
    pub residual_fraction: Real,
}

/// Fall time of the force at breakage by default, s.
pub const DEFAULT_FALL_TIME_S: Real = 2.0e-3;
/// Residual force after breakage by default, as a fraction of F_B.
pub const DEFAULT_RESIDUAL_FRACTION: Real = 0.02;

impl Breakage {
    /// The true force `dt` (s) after the breakage: a linear fall from F_B over the fall
    /// time to the residual force, N.
    pub fn after_break(&self, dt: Real) -> Real {
        let fb = self.force.unwrap_or(0.0);
        let r = self.residual_fraction;
        let u = if self.fall_time > 0.0 {
            (dt / self.fall_time).clamp(0.0, 1.0)
        } else {
            1.0
        };
        fb * (r + (1.0 - r) * (1.0 - u))
    }

    /// Whether the detection can fire on the true force after the fall (the residual
    /// below the drop threshold).
    pub fn detectable(&self) -> bool {
        self.residual_fraction < 1.0 - self.drop_percent_of_peak / 100.0
    }
}

impl Default for Breakage {
    fn default() -> Self {
        Breakage {
            force: None,
            drop_percent_of_peak: 80.0,
            activation_force: 0.1,
            fall_time: DEFAULT_FALL_TIME_S,
            residual_fraction: DEFAULT_RESIDUAL_FRACTION,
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
