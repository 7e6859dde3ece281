//! Populations of drops (the paper's 50 valid drops per material): granules that vary in
//! diameter within the fraction, in stiffness, and in the direction of the contact normal
//! (non-sphericity and roughness, a seeded random tilt), dropped until enough rebounds
//! are valid (rebound angle below a limit, measured by the camera when it films).

use super::run::{Drop, DropError, DropResult, run};
use crate::contact::AnyLaw;
use crate::contact::walton_braun::{WaltonBraun, WaltonBraunUnloading};
use crate::math::Real;
use crate::numerics::random::standard_normal;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// How the granules of a population differ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variability {
    /// Smallest and largest diameter (uniform between), m.
    pub diameter_range: [Real; 2],
    /// Relative standard deviation of the stiffness.
    pub stiffness_std: Real,
    /// Standard deviation of the tilt of the contact normal, rad.
    pub tilt_std: Real,
    /// Relative standard deviation of a Walton–Braun granule's restitution (k_U drawn
    /// so that e = √(k_L/k_U) varies by it; other laws keep theirs).
    pub restitution_std: Real,
}

/// A series.
pub struct Series<'a> {
    /// The drop of a mean granule.
    pub drop: Drop,
    /// The law of a granule of diameter d (m), the contact assembled for it.
    pub law_for_diameter: &'a dyn Fn(Real) -> Option<AnyLaw>,
    /// The variability.
    pub variability: Variability,
    /// Valid drops wanted.
    pub valid_drops: usize,
    /// Most drops.
    pub max_drops: usize,
    /// Largest rebound angle of a valid drop, degrees.
    pub max_rebound_angle_deg: Real,
    /// Seed of the population.
    pub seed: u64,
}

/// Why a series ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeriesEnd {
    /// The valid drops wanted were reached.
    Complete,
    /// The largest number of drops was reached first.
    MaxDrops,
    /// The time budget ran out.
    TimeLimit,
}

/// One drop of a series.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesDrop {
    /// Its number (1-based).
    pub index: usize,
    /// Diameter, m.
    pub diameter: Real,
    /// Stiffness factor.
    pub stiffness_factor: Real,
    /// Tilt of the contact normal, rad.
    pub tilt: Real,
    /// Normal restitution as measured (the camera's, else the true one).
    pub restitution: Real,
    /// Rebound angle as measured, degrees.
    pub rebound_angle_deg: Real,
    /// Whether the rebound was valid.
    pub valid: bool,
    /// The whole drop.
    pub result: DropResult,
}

/// Mean, sample standard deviation and count.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Stats {
    /// Mean.
    pub mean: Real,
    /// Sample standard deviation (n − 1).
    pub std: Real,
    /// Count.
    pub n: usize,
}

impl Stats {
    /// Of a sample.
    pub fn of(x: &[Real]) -> Stats {
        let n = x.len();
        let mean = if n > 0 {
            x.iter().sum::<Real>() / n as Real
        } else {
            Real::NAN
        };
        let std = if n > 1 {
            (x.iter().map(|v| (v - mean).powi(2)).sum::<Real>() / (n - 1) as Real).sqrt()
        } else {
            0.0
        };
        Stats { mean, std, n }
    }
}

/// The series' result.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesResult {
    /// Drops made.
    pub drops: Vec<SeriesDrop>,
    /// Why it ended.
    pub end: SeriesEnd,
}

impl SeriesResult {
    /// The valid drops.
    pub fn valid(&self) -> impl Iterator<Item = &SeriesDrop> {
        self.drops.iter().filter(|d| d.valid)
    }
    /// e_n of the valid drops.
    pub fn restitution(&self) -> Stats {
        Stats::of(&self.valid().map(|d| d.restitution).collect::<Vec<_>>())
    }
    /// The tilt's bias on e_n: the mean over the valid drops of the true e_n against the
    /// plate less the e_n along each drop's tilted contact normal (the granule's own),
    /// and that mean of the latter (the bias is relative to it).
    pub fn tilt_bias(&self) -> Option<(Real, Real)> {
        let d: Vec<(Real, Real)> = self
            .valid()
            .map(|d| (d.result.restitution_normal, d.result.restitution_contact_normal))
            .collect();
        if d.is_empty() {
            return None;
        }
        let n = d.len() as Real;
        let bias = d.iter().map(|(p, c)| p - c).sum::<Real>() / n;
        Some((bias, d.iter().map(|(_, c)| c).sum::<Real>() / n))
    }
    /// Rebound angles of the valid drops.
    pub fn rebound_angle(&self) -> Stats {
        Stats::of(&self.valid().map(|d| d.rebound_angle_deg).collect::<Vec<_>>())
    }
    /// Histogram of the valid e_n in bins of 0.01: (lower edges, counts).
    pub fn histogram(&self) -> (Vec<Real>, Vec<usize>) {
        let e: Vec<Real> = self.valid().map(|d| d.restitution).collect();
        if e.is_empty() {
            return (Vec::new(), Vec::new());
        }
        let lo = (e.iter().copied().fold(Real::INFINITY, Real::min) * 100.0).floor();
        let hi = (e.iter().copied().fold(Real::NEG_INFINITY, Real::max) * 100.0).floor();
        let bins = (hi - lo) as usize + 1;
        let mut counts = vec![0; bins];
        for x in e {
            counts[((x * 100.0).floor() - lo).clamp(0.0, (bins - 1) as Real) as usize] += 1;
        }
        ((0..bins).map(|i| (lo + i as Real) / 100.0).collect(), counts)
    }
}

/// A contact normal's tilt, rad: normal with σ = `std`, drawn again while the incidence on
/// the tilted normal of a plate at `inclination` (rad) would reach 89° (a graze: the
/// granule slides off, no drop; `inputs::MAX_SERIES_INCIDENCE_RAD`). After 100 draws the
/// tilt is clamped there.
fn tilt_below_graze(rng: &mut ChaCha8Rng, std: Real, inclination: Real) -> Real {
    let max = super::inputs::MAX_SERIES_INCIDENCE_RAD;
    let mut tilt = 0.0;
    for _ in 0..100 {
        tilt = std * standard_normal(rng);
        if (inclination + tilt).abs() < max {
            return tilt;
        }
    }
    tilt.clamp(-max - inclination, max - inclination)
}

/// Run a series, under a deadline.
pub fn run_series(s: &Series, deadline: Option<std::time::Instant>) -> Result<SeriesResult, DropError> {
    let mut rng = ChaCha8Rng::seed_from_u64(s.seed);
    let mut drops = Vec::new();
    let mut valid = 0;
    let v = s.variability;
    let end = loop {
        if valid >= s.valid_drops {
            break SeriesEnd::Complete;
        }
        if drops.len() >= s.max_drops {
            break SeriesEnd::MaxDrops;
        }
        if deadline.is_some_and(|d| std::time::Instant::now() >= d) || crate::numerics::budget::cancelled() {
            break SeriesEnd::TimeLimit;
        }
        let [d_lo, d_hi] = v.diameter_range;
        let diameter = d_lo + (d_hi - d_lo) * rng.random::<Real>();
        let factor = (1.0 + v.stiffness_std * standard_normal(&mut rng)).clamp(0.3, 3.0);
        let tilt = tilt_below_graze(&mut rng, v.tilt_std, s.drop.plate.inclination);
        let e_factor = 1.0 + v.restitution_std * standard_normal(&mut rng);
        let mut d = s.drop;
        d.body.diameter = diameter;
        d.law = (s.law_for_diameter)(diameter)
            .unwrap_or(d.law)
            .with_stiffness_factor(factor)
            .map_err(DropError::Scene)?;
        if let AnyLaw::WaltonBraun(wb) = d.law
            && let WaltonBraunUnloading::Constant(k_u) = wb.unloading
            && v.restitution_std > 0.0
        {
            // e' = e·f, at most 1 (k_U ≥ k_L)
            let e = (wb.loading_stiffness / k_u).sqrt();
            let f = e_factor.clamp(0.2, 1.0 / e);
            d.law =
                AnyLaw::WaltonBraun(WaltonBraun::new(wb.loading_stiffness, k_u / (f * f)).map_err(DropError::Scene)?);
        }
        d.tilt = tilt;
        if let Some(f) = d.filming.as_mut() {
            f.camera.seed = f.camera.seed.wrapping_add(drops.len() as u64);
        }
        let result = run(&d, deadline)?;
        let measured = result.film.as_ref().and_then(|f| f.measurement.as_ref().ok());
        let (e, angle) = match measured {
            Some(m) => (m.restitution, m.rebound_angle_deg),
            None => (result.restitution_normal, result.rebound_angle_deg),
        };
        let ok = angle.abs() <= s.max_rebound_angle_deg && (d.filming.is_none() || measured.is_some());
        valid += ok as usize;
        drops.push(SeriesDrop {
            index: drops.len() + 1,
            diameter,
            stiffness_factor: factor,
            tilt,
            restitution: e,
            rebound_angle_deg: angle,
            valid: ok,
            result,
        });
    };
    Ok(SeriesResult { drops, end })
}

/// The tilt's bias on e_n in words: `bias` (true e_n against the plate less e_n along the
/// contact normal, mean over the valid drops), `contact` the latter's mean.
pub fn tilt_bias_note(bias: Real, contact: Real, tilt_std: Real) -> String {
    use crate::math::readable;
    format!(
        "the contact normal's tilt (σ = {}°) makes the series' e_n against the plate {} {} ({} %) than the granules' own e_n along their contact normals ({}): a rebound off a tilted normal sends part of the normal velocity sideways; Fig. 36a's e_n independent of the angle holds along the contact normal",
        readable(tilt_std.to_degrees()),
        readable(bias.abs()),
        if bias <= 0.0 { "lower" } else { "higher" },
        readable(100.0 * bias / contact),
        readable(contact)
    )
}
