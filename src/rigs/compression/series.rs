//! A series of granules (the paper tested 100): each granule drawn from the material's
//! variability (diameter within the stated range, yield point, stiffness and breakage
//! force with their standard deviations, seeded), tested with the same program, and the
//! statistics of every summary value (mean ± std, like Table 3).

use super::machine::{Breakage, Machine, standard_normal};
use super::program::ExecutedStep;
use super::result::{CompressionResult, EndReason};
use super::run::{Specimen, run};
use super::specimen_results::{CycleResult, specimen_results};
use crate::contact::AnyLaw;
use crate::contact::geometry::sphere_mass;
use crate::materials::Material;
use crate::math::{PI, Real};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// Mean, standard deviation and count of one quantity over the series.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Statistic {
    /// Mean.
    pub mean: Real,
    /// Sample standard deviation (n − 1).
    pub std: Real,
    /// Granules that have the value.
    pub n: usize,
}

impl Statistic {
    /// Of a list of values.
    pub fn of(values: &[Real]) -> Self {
        let n = values.len();
        if n == 0 {
            return Statistic::default();
        }
        let mean = values.iter().sum::<Real>() / n as Real;
        let var = if n > 1 {
            values.iter().map(|v| (v - mean).powi(2)).sum::<Real>() / (n - 1) as Real
        } else {
            0.0
        };
        Statistic {
            mean,
            std: var.sqrt(),
            n,
        }
    }
}

/// One granule of the series.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GranuleResult {
    /// 1-based.
    pub index: usize,
    /// Its diameter, m.
    pub diameter_m: Real,
    /// Its breakage force, N (None: breakage off).
    pub breakage_force_n: Option<Real>,
    /// Why its test ended.
    pub end_reason: EndReason,
    /// Its largest force, N.
    pub max_force_n: Real,
    /// e_eq of its first cycle (Eq. 61).
    pub first_cycle_equivalent_restitution: Option<Real>,
    /// Plastic displacement of its first cycle, m.
    pub first_cycle_plastic_displacement_m: Option<Real>,
    /// Its work to breakage, J.
    pub work_to_breakage_j: Option<Real>,
    /// F_F of its model's yield point, N.
    pub yield_force_n: Option<Real>,
    /// s_F (both contacts), m.
    pub yield_displacement_m: Option<Real>,
    /// s_B (both contacts), m (None: not broken).
    pub breakage_displacement_m: Option<Real>,
    /// k_el,g at the yield point, N/m.
    pub elastic_stiffness_n_per_m: Option<Real>,
    /// k_el-pl,g at 0.98 F_B, N/m.
    pub elastic_plastic_stiffness_n_per_m: Option<Real>,
    /// κ_A at 0.98 s_B (Eq. 23).
    pub area_coefficient_at_breakage: Option<Real>,
    /// Diameter of each contact at breakage, m.
    pub breakage_contact_diameter_m: Option<Real>,
    /// e_eq and s_pl of every cycle.
    pub cycles: Vec<CycleResult>,
}

/// A drawn value, normal with mean and std, at least 5 % of the mean.
fn normal(rng: &mut ChaCha8Rng, mean: Real, std: Option<Real>) -> Real {
    (mean + std.unwrap_or(0.0) * standard_normal(rng)).max(0.05 * mean)
}

/// The i-th granule of a material: (specimen, breakage force).
pub fn draw(material: &Material, seed: u64, i: usize, breakage: bool) -> (Specimen, Option<Real>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(1_000_003).wrapping_add(i as u64));
    let [lo, hi] = material.diameter_range_m;
    let d = rng.random_range(lo..=hi);
    let ff = material
        .yield_force
        .as_ref()
        .map_or(0.0, |p| normal(&mut rng, p.value, p.std));
    let sf = material
        .yield_displacement
        .as_ref()
        .map_or(0.0, |p| normal(&mut rng, p.value, p.std));
    let kp = match (material.compression_law, material.stiffness_plastic.as_ref()) {
        (AnyLaw::Plastic(_), Some(k)) => normal(&mut rng, k.value, k.std),
        (AnyLaw::Plastic(p), None) => 2.0 * PI * p.radius * p.yield_pressure,
        _ => 0.0,
    };
    let law = material.compression_law_at(d, ff, sf, kp);
    let fb = breakage.then(|| normal(&mut rng, material.breakage_force.value, material.breakage_force.std));
    (
        Specimen {
            law,
            diameter: d,
            mass: sphere_mass(d, material.density.value),
            hardening: material
                .cyclic_alpha
                .as_ref()
                .and_then(|a| super::hardening::Hardening::of(&law, d, a.value, None)),
        },
        fb,
    )
}

/// The series and its statistics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SeriesResult {
    /// Granules tested.
    pub repeats: usize,
    /// Statistics by quantity.
    pub statistics: Vec<(&'static str, Statistic)>,
    /// The single granules.
    pub granules: Vec<GranuleResult>,
}

/// Test `repeats` granules of `material` with the same program.
#[allow(clippy::too_many_arguments)]
pub fn series(
    material: &Material,
    repeats: usize,
    seed: u64,
    steps: &[ExecutedStep],
    machine: &Machine,
    detection: &Breakage,
    breakage: bool,
    deadline: Option<std::time::Instant>,
) -> SeriesResult {
    let mut granules = Vec::with_capacity(repeats);
    for i in 0..repeats {
        if deadline.is_some_and(|d| std::time::Instant::now() >= d) || crate::numerics::budget::cancelled() {
            break;
        }
        let (spec, fb) = draw(material, seed, i, breakage);
        let b = Breakage {
            force: fb,
            ..*detection
        };
        let m = Machine {
            seed: machine.seed.wrapping_add(i as u64),
            ..*machine
        };
        let r: CompressionResult = run(&spec, None, steps, &m, &b, deadline);
        let sr = specimen_results(&spec, &r);
        granules.push(GranuleResult {
            index: i + 1,
            diameter_m: spec.diameter,
            breakage_force_n: fb,
            end_reason: r.end_reason,
            max_force_n: r.summary.max_force_n,
            first_cycle_equivalent_restitution: r.cycles.first().map(|c| c.equivalent_restitution),
            first_cycle_plastic_displacement_m: r.cycles.first().map(|c| c.plastic_displacement_m),
            work_to_breakage_j: r.summary.work_to_breakage_j,
            yield_force_n: sr.yield_force_n,
            yield_displacement_m: sr.yield_displacement_m,
            breakage_displacement_m: sr.breakage_displacement_m,
            elastic_stiffness_n_per_m: sr.elastic_stiffness_n_per_m,
            elastic_plastic_stiffness_n_per_m: sr.elastic_plastic_stiffness_n_per_m,
            area_coefficient_at_breakage: sr.area_coefficient_at_breakage,
            breakage_contact_diameter_m: sr.breakage_contact_diameter_m,
            cycles: sr.cycles,
        });
    }
    let pick =
        |f: &dyn Fn(&GranuleResult) -> Option<Real>| Statistic::of(&granules.iter().filter_map(f).collect::<Vec<_>>());
    let statistics = vec![
        ("diameter_m", pick(&|g| Some(g.diameter_m))),
        ("max_force_n", pick(&|g| Some(g.max_force_n))),
        (
            "breakage_force_n",
            pick(&|g| g.breakage_force_n.filter(|_| g.end_reason == EndReason::BreakDetected)),
        ),
        ("work_to_breakage_j", pick(&|g| g.work_to_breakage_j)),
        (
            "first_cycle_equivalent_restitution",
            pick(&|g| g.first_cycle_equivalent_restitution),
        ),
        (
            "first_cycle_plastic_displacement_m",
            pick(&|g| g.first_cycle_plastic_displacement_m),
        ),
        ("yield_force_n", pick(&|g| g.yield_force_n)),
        ("yield_displacement_m", pick(&|g| g.yield_displacement_m)),
        ("breakage_displacement_m", pick(&|g| g.breakage_displacement_m)),
        ("elastic_stiffness_n_per_m", pick(&|g| g.elastic_stiffness_n_per_m)),
        (
            "elastic_plastic_stiffness_n_per_m",
            pick(&|g| g.elastic_plastic_stiffness_n_per_m),
        ),
        (
            "area_coefficient_at_breakage",
            pick(&|g| g.area_coefficient_at_breakage),
        ),
        ("breakage_contact_diameter_m", pick(&|g| g.breakage_contact_diameter_m)),
    ];
    SeriesResult {
        repeats: granules.len(),
        statistics,
        granules,
    }
}
