//! What a compression test or series asks for, in the core's words (SI; `None`: the
//! default): the granule and the plates, the machine, breakage and its detection, the
//! program and cyclic hardening. [`super::plan`] checks it and builds the test.

use super::hardening_spec::HardeningSpec;
use super::machine::{Breakage, Machine};
use super::program::Program;
use crate::contact::field_problem::Problems;
use crate::materials::granule::GranuleSpec;
use crate::math::Real;

/// Largest granule diameter of the compression rig, m.
pub const MAX_DIAMETER_M: Real = 0.1;
/// Density assumed without a preset, kg/m³ (it enters only the inertia estimate).
pub const DENSITY_WITHOUT_PRESET_KG_M3: Real = 1000.0;
/// Sampling rates, Hz.
pub const SAMPLING_RANGE_HZ: (Real, Real) = (1.0, 1.0e5);
/// Frame stiffnesses, N/m.
pub const FRAME_STIFFNESS_RANGE_N_PER_M: (Real, Real) = (1.0, 1.0e12);
/// Largest force noise, N.
pub const MAX_FORCE_NOISE_N: Real = 100.0;
/// Largest force resolution, N.
pub const MAX_FORCE_RESOLUTION_N: Real = 10.0;
/// Longest pause of the punch at a reversal, s.
pub const MAX_REVERSAL_PAUSE_S: Real = 60.0;
/// Largest breakage force, N.
pub const MAX_BREAKAGE_FORCE_N: Real = 1.0e4;
/// Largest activation force of the break detection, N.
pub const MAX_ACTIVATION_FORCE_N: Real = 1.0e4;
/// Granules of a series: fewest, most.
pub const SERIES_REPEATS: (usize, usize) = (1, 1000);
/// Granules of a series by default.
pub const SERIES_DEFAULT_REPEATS: usize = 100;
/// Seed of the draws by default.
pub const DEFAULT_SEED: u64 = 1;

/// The machine as asked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MachineSpec {
    /// Sampling rate, Hz.
    pub sampling_hz: Option<Real>,
    /// Frame stiffness, N/m (absent: a stiff frame).
    pub frame_stiffness: Option<Real>,
    /// Force noise (standard deviation), N.
    pub force_noise: Option<Real>,
    /// Force resolution, N.
    pub force_resolution: Option<Real>,
    /// Seed of the noise.
    pub seed: Option<u64>,
    /// Pause at each reversal, s.
    pub reversal_pause: Option<Real>,
}

/// Breakage as asked.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BreakageSpec {
    /// Whether the granule can break (default: when the preset has F_B or a force is given).
    pub enabled: Option<bool>,
    /// F_B, N (default: drawn from the preset's mean and standard deviation).
    pub force: Option<Real>,
    /// Seed of the draw.
    pub seed: Option<u64>,
    /// Which granule of the preset: `drawn` (default: F_B drawn, seeded) or `mean`.
    pub granule: Option<String>,
    /// Fall time of the force at breakage, s.
    pub fall_time: Option<Real>,
    /// Residual force after breakage, fraction of F_B.
    pub residual_fraction: Option<Real>,
}

/// Longest fall time of the force at breakage, s.
pub const MAX_FALL_TIME_S: Real = 1.0;

/// Break detection as asked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DetectionSpec {
    /// Drop from the peak that counts as a break, %.
    pub drop_percent_of_peak: Option<Real>,
    /// Detection armed above this force, N.
    pub activation_force: Option<Real>,
}

/// One test as asked.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CompressionSpec {
    /// The granule, its law and the plates (steel or rigid).
    pub granule: GranuleSpec,
    /// The machine.
    pub machine: MachineSpec,
    /// Breakage.
    pub breakage: BreakageSpec,
    /// Break detection.
    pub detection: DetectionSpec,
    /// The program as read.
    pub program: Program,
    /// Cyclic hardening.
    pub hardening: HardeningSpec,
}

/// A series as asked.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SeriesSpec {
    /// Preset id.
    pub material: String,
    /// Granules to test.
    pub repeats: Option<usize>,
    /// Seed of the draws.
    pub seed: Option<u64>,
    /// The machine.
    pub machine: MachineSpec,
    /// Whether the granules can break (default true).
    pub breakage: Option<bool>,
    /// Break detection.
    pub detection: DetectionSpec,
    /// The program as read (no pretest).
    pub program: Program,
}

impl MachineSpec {
    /// The machine, its ranges checked at `machine/…`.
    pub fn machine(&self, p: &mut Problems) -> Machine {
        let d = Machine::default();
        let (lo, hi) = SAMPLING_RANGE_HZ;
        let (klo, khi) = FRAME_STIFFNESS_RANGE_N_PER_M;
        let noise = self.force_noise.unwrap_or(d.force_noise);
        let resolution = self.force_resolution.unwrap_or(d.force_resolution);
        Machine {
            sampling_hz: p.range(
                "machine/sampling_hz",
                self.sampling_hz.unwrap_or(d.sampling_hz),
                lo,
                hi,
                false,
            ),
            frame_stiffness: (self.frame_stiffness)
                .map(|k| p.range("machine/frame_stiffness_n_per_m", k, klo, khi, false)),
            force_noise: p.range("machine/force_noise_n", noise, 0.0, MAX_FORCE_NOISE_N, false),
            force_resolution: p.range(
                "machine/force_resolution_n",
                resolution,
                0.0,
                MAX_FORCE_RESOLUTION_N,
                false,
            ),
            seed: self.seed.unwrap_or(d.seed),
            reversal_pause: p.range(
                "machine/reversal_pause_s",
                self.reversal_pause.unwrap_or(d.reversal_pause),
                0.0,
                MAX_REVERSAL_PAUSE_S,
                false,
            ),
        }
    }
}

impl DetectionSpec {
    /// The detection (breakage force not yet known), checked at `break_detection/…`.
    pub fn detection(&self, p: &mut Problems) -> Breakage {
        let d = Breakage::default();
        let drop = self.drop_percent_of_peak.unwrap_or(d.drop_percent_of_peak);
        let activation = self.activation_force.unwrap_or(d.activation_force);
        Breakage {
            force: None,
            fall_time: d.fall_time,
            residual_fraction: d.residual_fraction,
            drop_percent_of_peak: p.range("break_detection/drop_percent_of_peak", drop, 0.0, 100.0, true),
            activation_force: p.range(
                "break_detection/activation_force_n",
                activation,
                0.0,
                MAX_ACTIVATION_FORCE_N,
                false,
            ),
        }
    }
}
