//! Fit a granule's law to a cyclic compression test given as per-cycle rows: each row an
//! amplitude loaded and unloaded `repeats` times, its first cycle's measured loading work
//! W_L, elastic work W_el, e_eq (Eq. 61) or plastic displacement, any of them. The model's
//! rows come from the rig itself (the same program, quasi-static, stiff frame), so any
//! law family the rig runs can be fitted; the minimiser is the project's Nelder–Mead
//! (`numerics::optimize`: derivative-free, as the rig's works are piecewise smooth in the
//! parameters, bounded by an evaluation budget) in transformed parameters (logarithms,
//! and bounds by mapping). Uncertainties: the Gauss–Newton covariance s²(JᵀJ)⁻¹ of the
//! scaled residuals at the optimum, s² = SSR/(m − p) (1 when m ≤ p).

use super::hardening::Hardening;
use super::program::{Control, ExecutedStep, Program, Step, Until};
use super::{Breakage, Machine, Specimen, run};
use crate::contact::AnyLaw;
use crate::contact::power_law_plastic::{PowerLawPlastic, PowerUnloading};
use crate::math::Real;
use crate::numerics::optimize::nelder_mead;

/// One row of a cyclic test: an amplitude and its first cycle's measurements.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Row {
    /// Load amplitude, N.
    pub amplitude: Real,
    /// Load–unload cycles at it (the measurements are the first's), ≥ 1.
    pub repeats: u32,
    /// W_L, J.
    pub loading_work: Option<Real>,
    /// W_el, J.
    pub elastic_work: Option<Real>,
    /// e_eq.
    pub restitution: Option<Real>,
    /// Plastic displacement of the cycle, m.
    pub plastic_displacement: Option<Real>,
}

/// Relative scale of the residuals: W and s_pl as log ratios over `relative`, e_eq as a
/// difference over `restitution`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scales {
    /// Relative uncertainty of the works and displacements.
    pub relative: Real,
    /// Absolute uncertainty of e_eq.
    pub restitution: Real,
}

/// The law families the fit knows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Family {
    /// [`PowerLawPlastic`] with the power unloading: p_F, n, λ_P.
    PowerLawPlastic,
    /// [`PowerLawPlastic`] with the Hertzian unloading: p_F, n, E*, β.
    PowerLawPlasticHertzian,
}

/// A fit problem.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The rows, in the order they were run.
    pub rows: Vec<Row>,
    /// Diameter, m.
    pub diameter: Real,
    /// Mass, kg.
    pub mass: Real,
    /// The family.
    pub family: Family,
    /// α of the hardening (Eq. 57) of the repeats, if they harden.
    pub alpha: Option<Real>,
    /// Residual scales.
    pub scales: Scales,
    /// Largest number of rig runs.
    pub max_evaluations: usize,
    /// Wall-clock deadline of the whole fit (each rig run stops at it).
    pub deadline: Option<std::time::Instant>,
}

/// One fitted parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fitted {
    /// API name.
    pub name: &'static str,
    /// Value, SI.
    pub value: Real,
    /// Standard uncertainty, SI.
    pub std: Real,
}

/// A model row beside its measurement.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ModelRow {
    /// The model's W_L, W_el, e_eq, s_pl of the row's first cycle.
    pub loading_work: Real,
    /// J.
    pub elastic_work: Real,
    /// e_eq.
    pub restitution: Real,
    /// m.
    pub plastic_displacement: Real,
}

/// The fit.
#[derive(Clone, Debug, PartialEq)]
pub struct Fit {
    /// The law.
    pub law: AnyLaw,
    /// Its parameters.
    pub parameters: Vec<Fitted>,
    /// The model's rows.
    pub rows: Vec<ModelRow>,
    /// Sum of the squared scaled residuals.
    pub chi_square: Real,
    /// Measured values used.
    pub observations: usize,
    /// Rig runs used.
    pub evaluations: usize,
    /// Whether the simplex converged within the budget.
    pub converged: bool,
}

/// The rig program of the rows.
pub fn program(rows: &[Row]) -> Vec<ExecutedStep> {
    let steps = rows
        .iter()
        .map(|r| Step::Cycle {
            count: r.repeats.max(1),
            steps: vec![
                Step::Load {
                    control: Control::Position,
                    speed: 2e-5,
                    force_rate: 0.0,
                    until: Until::Force(r.amplitude),
                },
                Step::Unload {
                    control: Control::Position,
                    speed: 2e-5,
                    force_rate: 0.0,
                    until: Until::Force(0.0),
                },
            ],
        })
        .collect();
    Program { pretest: None, steps }.expand().unwrap_or_default()
}

/// The law of a family at transformed parameters x.
fn law_of(family: Family, radius: Real, x: &[Real]) -> Option<AnyLaw> {
    match family {
        Family::PowerLawPlastic => law_natural(
            family,
            radius,
            &[
                x[0].exp(),
                1.0 + 2.0 / (1.0 + (-x[1]).exp()),
                1.0 / (1.0 + (-x[2]).exp()),
            ],
        ),
        Family::PowerLawPlasticHertzian => law_natural(
            family,
            radius,
            &[
                x[0].exp(),
                1.0 + 2.0 / (1.0 + (-x[1]).exp()),
                x[2].exp(),
                2.0 / (1.0 + (-x[3]).exp()),
            ],
        ),
    }
}

/// The model's first-cycle rows for a law, `None` if the rig did not run the program.
pub fn model_rows(p: &Problem, law: AnyLaw, steps: &[ExecutedStep]) -> Option<Vec<ModelRow>> {
    let spec = Specimen {
        law,
        diameter: p.diameter,
        mass: p.mass,
        hardening: p.alpha.and_then(|a| Hardening::of(&law, p.diameter, a, None)),
    };
    let machine = Machine {
        sampling_hz: 200.0,
        ..Machine::default()
    };
    let r = run(&spec, None, steps, &machine, &Breakage::default(), p.deadline);
    let total: u32 = p.rows.iter().map(|r| r.repeats.max(1)).sum();
    if r.cycles.len() != total as usize {
        return None;
    }
    let mut at = 0usize;
    Some(
        p.rows
            .iter()
            .map(|row| {
                let c = &r.cycles[at];
                at += row.repeats.max(1) as usize;
                ModelRow {
                    loading_work: c.loading_work_j,
                    elastic_work: c.elastic_work_j,
                    restitution: c.equivalent_restitution,
                    plastic_displacement: c.plastic_displacement_m,
                }
            })
            .collect(),
    )
}

/// The scaled residuals of model rows against the measurements.
pub fn residuals(p: &Problem, m: &[ModelRow]) -> Vec<Real> {
    let lr = |model: Real, meas: Real| (model.max(1e-300) / meas).ln() / p.scales.relative;
    let mut out = Vec::new();
    for (row, m) in p.rows.iter().zip(m) {
        if let Some(w) = row.loading_work {
            out.push(lr(m.loading_work, w));
        }
        if let Some(w) = row.elastic_work {
            out.push(lr(m.elastic_work, w));
        }
        if let Some(e) = row.restitution {
            out.push((m.restitution - e) / p.scales.restitution);
        }
        if let Some(s) = row.plastic_displacement {
            out.push(lr(m.plastic_displacement, s));
        }
    }
    out
}

/// Start of the search and its steps, in transformed parameters.
fn start(p: &Problem) -> (Vec<Real>, Vec<Real>) {
    match p.family {
        Family::PowerLawPlastic | Family::PowerLawPlasticHertzian => {
            // p_F from the first amplitude as if perfectly plastic: F = πR1 p_F s, s from
            // W_L = F s/2 when given, else 100 MPa
            let r1 = 0.5 * p.diameter;
            let first = p.rows.first();
            let p_f = first
                .and_then(|r| {
                    r.loading_work
                        .map(|w| r.amplitude * r.amplitude / (2.0 * w * std::f64::consts::PI * r1))
                })
                .unwrap_or(1e8);
            match p.family {
                Family::PowerLawPlastic => (vec![p_f.ln(), -1.4, 0.0], vec![0.5, 1.0, 1.0]),
                Family::PowerLawPlasticHertzian => (vec![p_f.ln(), -1.4, 5e9f64.ln(), -1.0], vec![0.5, 1.0, 1.0, 1.0]),
            }
        }
    }
}

/// Fit the family to the rows.
pub fn fit(p: &Problem) -> Option<Fit> {
    let steps = program(&p.rows);
    let radius = 0.5 * p.diameter;
    let chi = |x: &[Real]| -> Real {
        match law_of(p.family, radius, x).and_then(|l| model_rows(p, l, &steps)) {
            Some(m) => residuals(p, &m).iter().map(|r| r * r).sum(),
            None => 1e12,
        }
    };
    let (x0, step) = start(p);
    let best = nelder_mead(chi, &x0, &step, 1e-10, p.max_evaluations);
    let law = law_of(p.family, radius, &best.x)?;
    let rows = model_rows(p, law, &steps)?;
    let res = residuals(p, &rows);
    let (names, values) = natural(law);
    let cov = covariance(p, &values, &steps, res.len())?;
    let parameters = names
        .iter()
        .zip(&values)
        .enumerate()
        .map(|(i, (name, v))| Fitted {
            name,
            value: *v,
            std: cov[i][i].max(0.0).sqrt(),
        })
        .collect();
    Some(Fit {
        law,
        parameters,
        rows,
        chi_square: res.iter().map(|r| r * r).sum(),
        observations: res.len(),
        evaluations: best.evaluations,
        converged: best.evaluations < p.max_evaluations,
    })
}

/// The law's parameters in natural units, with their API names.
fn natural(law: AnyLaw) -> (Vec<&'static str>, Vec<Real>) {
    match law {
        AnyLaw::PowerLawPlastic(l) => match l.unloading {
            PowerUnloading::Power { plasticity_ratio } => (
                vec!["flow_pressure_pa", "flow_exponent", "plasticity_ratio"],
                vec![l.flow_pressure, l.exponent, plasticity_ratio],
            ),
            PowerUnloading::Hertzian {
                e_star,
                modulus_exponent,
            } => (
                vec![
                    "flow_pressure_pa",
                    "flow_exponent",
                    "effective_modulus_paper_pa",
                    "modulus_exponent",
                ],
                vec![l.flow_pressure, l.exponent, e_star, modulus_exponent],
            ),
        },
        _ => (Vec::new(), Vec::new()),
    }
}

/// The law of natural parameters.
fn law_natural(family: Family, radius: Real, v: &[Real]) -> Option<AnyLaw> {
    match family {
        Family::PowerLawPlastic => {
            PowerLawPlastic::new(radius, v[0], v[1], PowerUnloading::Power { plasticity_ratio: v[2] })
                .ok()
                .map(AnyLaw::PowerLawPlastic)
        }
        Family::PowerLawPlasticHertzian => PowerLawPlastic::new(
            radius,
            v[0],
            v[1],
            PowerUnloading::Hertzian {
                e_star: v[2],
                modulus_exponent: v[3],
            },
        )
        .ok()
        .map(AnyLaw::PowerLawPlastic),
    }
}

/// s²(JᵀJ)⁻¹ in natural parameters, J by central differences of 1e-4 relative.
fn covariance(p: &Problem, v: &[Real], steps: &[ExecutedStep], m: usize) -> Option<Vec<Vec<Real>>> {
    let radius = 0.5 * p.diameter;
    let n = v.len();
    let res_at = |v: &[Real]| -> Option<Vec<Real>> {
        let law = law_natural(p.family, radius, v)?;
        Some(residuals(p, &model_rows(p, law, steps)?))
    };
    let r0 = res_at(v)?;
    let mut jac = vec![vec![0.0; n]; m];
    for j in 0..n {
        let h = 1e-4 * v[j].abs().max(1e-12);
        let (mut up, mut down) = (v.to_vec(), v.to_vec());
        up[j] += h;
        down[j] -= h;
        // one-sided at a bound
        let (ru, rd, span) = match (res_at(&up), res_at(&down)) {
            (Some(a), Some(b)) => (a, b, 2.0 * h),
            (Some(a), None) => (a, r0.clone(), h),
            (None, Some(b)) => (r0.clone(), b, h),
            (None, None) => return None,
        };
        for i in 0..m {
            jac[i][j] = (ru[i] - rd[i]) / span;
        }
    }
    let mut jtj = vec![vec![0.0; n]; n];
    for a in 0..n {
        for b in 0..n {
            jtj[a][b] = (0..m).map(|i| jac[i][a] * jac[i][b]).sum();
        }
    }
    let inv = invert(jtj)?;
    let ssr: Real = r0.iter().map(|r| r * r).sum();
    let s2 = if m > n { ssr / (m - n) as Real } else { 1.0 };
    Some(
        inv.into_iter()
            .map(|row| row.into_iter().map(|x| x * s2).collect())
            .collect(),
    )
}

/// Gauss–Jordan inverse with partial pivoting; `None` when singular.
fn invert(mut a: Vec<Vec<Real>>) -> Option<Vec<Vec<Real>>> {
    let n = a.len();
    let mut inv: Vec<Vec<Real>> = (0..n).map(|i| (0..n).map(|j| Real::from(i == j)).collect()).collect();
    for c in 0..n {
        let p = (c..n).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs()))?;
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(c, p);
        inv.swap(c, p);
        let d = a[c][c];
        for j in 0..n {
            a[c][j] /= d;
            inv[c][j] /= d;
        }
        for r in 0..n {
            if r != c {
                let f = a[r][c];
                for j in 0..n {
                    a[r][j] -= f * a[c][j];
                    inv[r][j] -= f * inv[c][j];
                }
            }
        }
    }
    Some(inv)
}

/// Amplitudes within this relative difference count as the same row.
pub const SAME_AMPLITUDE: Real = 0.03;

/// The rows of a cyclic test found in a curve's cycles (the analysis's): consecutive
/// cycles of the same amplitude (within `SAME_AMPLITUDE`) make one row, measured by its
/// first cycle's W_L, W_el and plastic displacement.
pub fn rows_from_cycles(cycles: &[super::analysis::AnalysedCycle]) -> Vec<Row> {
    let mut rows: Vec<Row> = Vec::new();
    for c in cycles {
        match rows.last_mut() {
            Some(r) if (c.max_force_n / r.amplitude - 1.0).abs() <= SAME_AMPLITUDE => r.repeats += 1,
            _ => rows.push(Row {
                amplitude: c.max_force_n,
                repeats: 1,
                loading_work: Some(c.loading_work_j),
                elastic_work: Some(c.elastic_work_j),
                restitution: None,
                plastic_displacement: (c.plastic_displacement_m > 0.0).then_some(c.plastic_displacement_m),
            }),
        }
    }
    rows
}
