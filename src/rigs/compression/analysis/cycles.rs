//! The cycles of a curve (displacements from the contact point, forces above the
//! baseline): each loading run and the unloading run after it, with the works by the
//! trapezoid rule, e_eq (Eq. 61), the unloading fit's residual displacement and k_U, and
//! the plastic displacement of the cycle (Eqs. 56–59) as the difference of residual
//! displacements.

use super::Fitted;
use super::unloading::{fit_unloading, residual_displacement};
use crate::math::Real;
use serde::Serialize;

/// One cycle found in the curve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AnalysedCycle {
    /// 1-based.
    pub index: usize,
    /// Largest force, N.
    pub max_force_n: Real,
    /// Loading work, J.
    pub loading_work_j: Real,
    /// Released work, J.
    pub elastic_work_j: Real,
    /// Eq. (61).
    pub equivalent_restitution: Real,
    /// Residual displacement after the unload (where the fitted unloading reaches zero
    /// force), from the contact point, m.
    pub residual_displacement_m: Option<Fitted>,
    /// This cycle's residual displacement less the previous one's (the first: less the
    /// contact point), m.
    pub plastic_displacement_m: Real,
    /// Standard error of the plastic displacement, m.
    pub plastic_displacement_std_m: Option<Real>,
    /// k_U: twice the slope of the fitted unloading at its start (granule stiffness, as
    /// Table 3's), N/m.
    pub unloading_stiffness_n_per_m: Option<Fitted>,
}

/// ∫F ds over `range` by the trapezoid rule, J.
fn work(s: &[Real], f: &[Real], range: std::ops::Range<usize>) -> Real {
    let (a, b) = (range.start, range.end.min(s.len()));
    (a + 1..b).map(|i| 0.5 * (f[i] + f[i - 1]) * (s[i] - s[i - 1])).sum()
}

/// The cycles of (x, F') given its turning points (maxima at even positions), up to the
/// sample `stop` (a break: its loading run is no cycle).
pub fn cycles(x: &[Real], f: &[Real], turns: &[usize], stop: usize) -> Vec<AnalysedCycle> {
    let mut out = Vec::new();
    let (mut start, mut last_residual, mut last_var) = (0usize, 0.0, 0.0);
    let mut k = 0;
    while k + 1 < turns.len() {
        let (peak, low) = (turns[k], turns[k + 1]);
        if low > stop {
            break;
        }
        let wl = work(x, f, start..peak + 1);
        let we = -work(x, f, peak..low + 1);
        let fit = fit_unloading(&x[peak..=low], &f[peak..=low]);
        let residual = residual_displacement(&x[peak..=low], &f[peak..=low]).or(fit.map(|u| u.residual_displacement()));
        let (r, rv) = residual
            .map(|(v, e)| (v, e * e))
            .unwrap_or((x[low].max(last_residual), 0.0));
        out.push(AnalysedCycle {
            index: out.len() + 1,
            max_force_n: f[start..=peak].iter().cloned().fold(0.0, Real::max),
            loading_work_j: wl,
            elastic_work_j: we,
            equivalent_restitution: if wl > 0.0 { (we / wl).max(0.0).sqrt() } else { 0.0 },
            residual_displacement_m: residual.map(|(v, e)| Fitted {
                value: v,
                uncertainty: e,
            }),
            plastic_displacement_m: r - last_residual,
            plastic_displacement_std_m: residual.map(|_| (rv + last_var).sqrt()),
            unloading_stiffness_n_per_m: fit.map(|u| {
                let (v, e) = u.stiffness();
                Fitted {
                    value: v,
                    uncertainty: e,
                }
            }),
        });
        (start, last_residual, last_var) = (low, r, rv);
        k += 2;
    }
    out
}
