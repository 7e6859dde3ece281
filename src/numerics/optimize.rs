//! Nelder–Mead minimisation (for calibrations: fitting a granule to a table of the paper).

use crate::math::Real;

/// Result of a minimisation.
#[derive(Clone, Debug, PartialEq)]
pub struct Minimum {
    /// The best point.
    pub x: Vec<Real>,
    /// Its value.
    pub value: Real,
    /// Evaluations used.
    pub evaluations: usize,
}

/// Minimise `f` from `x0` with initial steps `step` (one per coordinate), at most
/// `max_evaluations`, stopping when the simplex's values agree to `ftol`.
pub fn nelder_mead(
    mut f: impl FnMut(&[Real]) -> Real,
    x0: &[Real],
    step: &[Real],
    ftol: Real,
    max_evaluations: usize,
) -> Minimum {
    let n = x0.len();
    let mut simplex: Vec<Vec<Real>> = vec![x0.to_vec()];
    for i in 0..n {
        let mut p = x0.to_vec();
        p[i] += step[i];
        simplex.push(p);
    }
    let mut values: Vec<Real> = simplex.iter().map(|p| f(p)).collect();
    let mut evaluations = n + 1;
    while evaluations < max_evaluations {
        let mut order: Vec<usize> = (0..=n).collect();
        order.sort_by(|a, b| values[*a].total_cmp(&values[*b]));
        simplex = order.iter().map(|&i| simplex[i].clone()).collect();
        values = order.iter().map(|&i| values[i]).collect();
        if (values[n] - values[0]).abs() <= ftol * (values[0].abs() + ftol) {
            break;
        }
        let centroid: Vec<Real> = (0..n)
            .map(|j| simplex[..n].iter().map(|p| p[j]).sum::<Real>() / n as Real)
            .collect();
        let along = |t: Real| -> Vec<Real> {
            (0..n)
                .map(|j| centroid[j] + t * (simplex[n][j] - centroid[j]))
                .collect()
        };
        let r = along(-1.0);
        let fr = f(&r);
        evaluations += 1;
        if fr < values[0] {
            let e = along(-2.0);
            let fe = f(&e);
            evaluations += 1;
            if fe < fr {
                simplex[n] = e;
                values[n] = fe;
            } else {
                simplex[n] = r;
                values[n] = fr;
            }
        } else if fr < values[n - 1] {
            simplex[n] = r;
            values[n] = fr;
        } else {
            let c = if fr < values[n] { along(-0.5) } else { along(0.5) };
            let fc = f(&c);
            evaluations += 1;
            if fc < values[n].min(fr) {
                simplex[n] = c;
                values[n] = fc;
            } else {
                // shrink towards the best
                for i in 1..=n {
                    simplex[i] = (0..n)
                        .map(|j| simplex[0][j] + 0.5 * (simplex[i][j] - simplex[0][j]))
                        .collect();
                    values[i] = f(&simplex[i]);
                    evaluations += 1;
                }
            }
        }
    }
    let best = (0..=n).min_by(|a, b| values[*a].total_cmp(&values[*b])).unwrap_or(0);
    Minimum {
        x: simplex[best].clone(),
        value: values[best],
        evaluations,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rosenbrock() {
        let m = nelder_mead(
            |x| 100.0 * (x[1] - x[0] * x[0]).powi(2) + (1.0 - x[0]).powi(2),
            &[-1.2, 1.0],
            &[0.5, 0.5],
            1e-14,
            5000,
        );
        assert!((m.x[0] - 1.0).abs() < 1e-4 && (m.x[1] - 1.0).abs() < 1e-4, "{m:?}");
    }
}
