//! Analysis of a compression curve (a user's own or a simulated one), as the lab does it:
//! E1 from the Hertz part (Eq. 10), the yield point where the curve leaves Hertz, p_F
//! (Eq. 26 and route B), the stiffnesses of Table 3, the works and e_eq of every cycle,
//! α and s_pl,1 of a cyclic test (Eq. 57), and breakage. Each fitted value comes with its
//! standard error or fit residual.

use crate::math::{PI, Real};
use serde::Serialize;

/// The criterion of the yield point: the first loading sample whose force lies this
/// fraction below the Hertz fit of the initial part.
pub const YIELD_DEVIATION: Real = 0.02;

/// The initial part of the first loading fitted by Hertz: forces up to this fraction of
/// the first loading's largest force.
pub const HERTZ_RANGE: Real = 0.1;

/// A value with its uncertainty.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Fitted {
    /// The value.
    pub value: Real,
    /// Its standard error (regression) or the relative rms residual of the fit.
    pub uncertainty: Real,
}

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
    /// Displacement where the unloading reaches zero force, less the previous one, m.
    pub plastic_displacement_m: Real,
}

/// The analysis.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Analysis {
    /// E* (paper convention) of the plates' contact from the Hertz fit, Pa.
    pub effective_modulus_paper_pa: Fitted,
    /// E1 = E*(1 − ν1²)/2 less the plates' compliance, Pa.
    pub youngs_modulus_pa: Fitted,
    /// Yield point: total displacement, m, and force, N.
    pub yield_displacement_m: Option<Real>,
    /// Yield force, N.
    pub yield_force_n: Option<Real>,
    /// Eq. 26 in compression, p_F = (E*/π)√(s_F/d), Pa.
    pub yield_pressure_eq26_pa: Option<Real>,
    /// Route B, p_F = 6F_F/(π d s_F), Pa.
    pub yield_pressure_route_b_pa: Option<Real>,
    /// k_el,g = 3F_F/s_F (Table 3, granule stiffness = twice the rig's), N/m.
    pub stiffness_elastic_n_per_m: Option<Real>,
    /// k_el-pl,g at 0.98 of the largest force, twice the slope there, N/m.
    pub stiffness_elastic_plastic_n_per_m: Option<Real>,
    /// κ_A at 0.98 of the largest force (Eq. 32 inverted with route B's p_F).
    pub area_coefficient: Option<Real>,
    /// The cycles.
    pub cycles: Vec<AnalysedCycle>,
    /// s_pl,1 of Eq. 57 fitted over cycles 1 … n (log-log regression), m.
    pub first_plastic_displacement_m: Option<Fitted>,
    /// α of Eq. 57.
    pub saturation_alpha: Option<Fitted>,
    /// Breakage: force, N, and displacement, m (a drop of 80 % from the peak).
    pub breakage_force_n: Option<Real>,
    /// Displacement at breakage, m.
    pub breakage_displacement_m: Option<Real>,
    /// The criteria used, in words.
    pub criteria: Vec<String>,
}

/// Why a curve cannot be analysed.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisError {
    /// The field (`curve`, `diameter_m`, …).
    pub field: &'static str,
    /// What is wrong.
    pub message: String,
}

/// Least squares through the origin y = a x: (a, standard error of a).
fn through_origin(x: &[Real], y: &[Real]) -> (Real, Real) {
    let sxx: Real = x.iter().map(|v| v * v).sum();
    let sxy: Real = x.iter().zip(y).map(|(a, b)| a * b).sum();
    let a = sxy / sxx;
    let n = x.len() as Real;
    let res: Real = x.iter().zip(y).map(|(a_, b)| (b - a * a_).powi(2)).sum();
    let se = if n > 1.0 { (res / (n - 1.0) / sxx).sqrt() } else { 0.0 };
    (a, se)
}

/// Least squares y = b + a x: (a, b, se_a, se_b).
fn line(x: &[Real], y: &[Real]) -> (Real, Real, Real, Real) {
    let n = x.len() as Real;
    let mx = x.iter().sum::<Real>() / n;
    let my = y.iter().sum::<Real>() / n;
    let sxx: Real = x.iter().map(|v| (v - mx).powi(2)).sum();
    let sxy: Real = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let a = sxy / sxx;
    let b = my - a * mx;
    let res: Real = x.iter().zip(y).map(|(xi, yi)| (yi - b - a * xi).powi(2)).sum();
    let s2 = if n > 2.0 { res / (n - 2.0) } else { 0.0 };
    (a, b, (s2 / sxx).sqrt(), (s2 * (1.0 / n + mx * mx / sxx)).sqrt())
}

/// Whether E1 can be told from the fitted E*: the granule's share 2/E* − (1 − ν2²)/E2 of
/// the contact's compliance must be positive and larger than twice its standard error
/// (2 σ(E*)/E*²), else E1 would come out negative or without bound.
fn resolvable(e_star: Real, se_e: Real, plate_compliance: Real) -> Result<(), String> {
    let granule = 2.0 / e_star - plate_compliance;
    let se = 2.0 * se_e / (e_star * e_star);
    if granule > 2.0 * se && granule.is_finite() {
        return Ok(());
    }
    let plates_alone = if plate_compliance > 0.0 {
        format!(
            ", while these plates allow at most {} Pa for a rigid granule",
            crate::math::readable(2.0 / plate_compliance)
        )
    } else {
        String::new()
    };
    Err(format!(
        "the Hertz fit of the initial loading gives E* = {} Pa (± {}){plates_alone}: the granule's Young's modulus would come out negative or without bound. Check the units of displacement_m (m, the total of both contacts) and force_n (N), and the plates (\"rigid\" for a rigid rig)",
        crate::math::readable(e_star),
        crate::math::readable(se_e),
    ))
}

/// Analyse a curve of displacements (m, total of both contacts) and forces (N) of a
/// granule of diameter `d` (m), Poisson ratio `nu`, pressed between plates of compliance
/// `plate_compliance` ((1 − ν2²)/E2, 1/Pa; 0 for rigid plates).
pub fn analyse(s: &[Real], f: &[Real], d: Real, nu: Real, plate_compliance: Real) -> Result<Analysis, AnalysisError> {
    let err = |field, message: &str| AnalysisError {
        field,
        message: message.into(),
    };
    if s.len() != f.len() {
        return Err(err("curve", "displacement_m and force_n must have the same length"));
    }
    if s.len() < 10 {
        return Err(err("curve", "needs at least 10 samples"));
    }
    if s.iter().chain(f).any(|v| !v.is_finite()) {
        return Err(err("curve", "holds a number that is not finite"));
    }
    // the first loading: up to the first reversal (the largest displacement before the
    // displacement falls by more than 1 % of it)
    let mut end = s.len();
    let mut s_peak = Real::NEG_INFINITY;
    for (i, &si) in s.iter().enumerate() {
        if si > s_peak {
            s_peak = si;
        } else if s_peak > 0.0 && si < 0.99 * s_peak {
            end = i;
            break;
        }
    }
    let (sl, fl) = (&s[..end], &f[..end]);
    let f_top = fl.iter().cloned().fold(0.0, Real::max);
    if f_top <= 0.0 {
        return Err(err(
            "curve",
            "no contact found: the force of the first loading never rises above zero",
        ));
    }
    // Hertz fit on the initial part: F = c s^{3/2}, c = E*√d/6 (Eq. 10)
    let (mut x, mut y) = (Vec::new(), Vec::new());
    for (si, fi) in sl.iter().zip(fl) {
        if *fi > 0.0 && *si > 0.0 && *fi <= HERTZ_RANGE * f_top {
            x.push(si.powf(1.5));
            y.push(*fi);
        }
    }
    if x.len() < 5 {
        return Err(err(
            "curve",
            "too few samples in the initial (Hertz) part: record more densely",
        ));
    }
    let (c, se_c) = through_origin(&x, &y);
    let e_star = 6.0 * c / d.sqrt();
    let se_e = 6.0 * se_c / d.sqrt();
    // E1 from E* = 2/((1−ν1²)/E1 + plate compliance)
    let granule = 2.0 / e_star - plate_compliance;
    resolvable(e_star, se_e, plate_compliance).map_err(|m| err("curve", &m))?;
    let e1 = (1.0 - nu * nu) / granule;
    let se_e1 = e1 * (se_e / e_star) * (2.0 / e_star) / granule;
    // yield: the first sample beyond the fitted range that falls YIELD_DEVIATION below Hertz
    let mut yield_point = None;
    for (si, fi) in sl.iter().zip(fl) {
        if *fi > HERTZ_RANGE * f_top && *fi < (1.0 - YIELD_DEVIATION) * c * si.powf(1.5) {
            yield_point = Some((*si, *fi));
            break;
        }
    }
    let (s_f, f_f) = yield_point.unzip();
    let p26 = s_f.map(|sf| e_star / PI * (sf / d).sqrt());
    let pb = yield_point.map(|(sf, ff)| 6.0 * ff / (PI * d * sf));
    let k_el = yield_point.map(|(sf, ff)| 3.0 * ff / sf);
    // k_el-pl at 0.98 F_top: twice the slope of a line through the samples 0.96–1.0 F_top
    let (xs, ys): (Vec<Real>, Vec<Real>) = sl
        .iter()
        .zip(fl)
        .filter(|(_, fi)| **fi >= 0.96 * f_top && **fi <= f_top)
        .map(|(a, b)| (*a, *b))
        .unzip();
    let slope = (xs.len() >= 3).then(|| line(&xs, &ys).0);
    let k_elpl = slope.map(|k| 2.0 * k);
    let kappa = match (pb, sl.iter().zip(fl).find(|(_, fi)| **fi >= 0.98 * f_top)) {
        (Some(p), Some((s98, f98))) => Some(2.0 * f98 / (PI * 0.5 * d * p * s98)),
        _ => None,
    };
    // cycles: loading runs and unloading runs split at the reversals
    let cycles = cycles_of(s, f);
    let (spl1, alpha) = if cycles.len() >= 3 {
        let (lx, ly): (Vec<Real>, Vec<Real>) = cycles
            .iter()
            .filter(|c| c.plastic_displacement_m > 0.0)
            .map(|c| ((c.index as Real).ln(), c.plastic_displacement_m.ln()))
            .unzip();
        if lx.len() >= 3 {
            let (a, b, sa, sb) = line(&lx, &ly);
            (
                Some(Fitted {
                    value: b.exp(),
                    uncertainty: b.exp() * sb,
                }),
                Some(Fitted {
                    value: -a,
                    uncertainty: sa,
                }),
            )
        } else {
            (None, None)
        }
    } else {
        (None, None)
    };
    // breakage: the first fall by 80 % of the running peak during loading
    let mut peak: (Real, Real) = (0.0, 0.0);
    let mut breakage = None;
    for w in s.iter().zip(f) {
        if *w.1 > peak.1 {
            peak = (*w.0, *w.1);
        } else if peak.1 > 0.0 && *w.1 < 0.2 * peak.1 && *w.0 >= peak.0 {
            breakage = Some(peak);
            break;
        }
    }
    Ok(Analysis {
        effective_modulus_paper_pa: Fitted {
            value: e_star,
            uncertainty: se_e,
        },
        youngs_modulus_pa: Fitted {
            value: e1,
            uncertainty: se_e1.abs(),
        },
        yield_displacement_m: s_f,
        yield_force_n: f_f,
        yield_pressure_eq26_pa: p26,
        yield_pressure_route_b_pa: pb,
        stiffness_elastic_n_per_m: k_el,
        stiffness_elastic_plastic_n_per_m: k_elpl,
        area_coefficient: kappa,
        cycles,
        first_plastic_displacement_m: spl1,
        saturation_alpha: alpha,
        breakage_force_n: breakage.map(|b| b.1),
        breakage_displacement_m: breakage.map(|b| b.0),
        criteria: vec![
            format!("Hertz (Eq. 10) fitted through the origin on the first loading up to {} of its largest force; the uncertainty is the standard error", HERTZ_RANGE),
            format!("yield point: the first sample beyond that range whose force lies {} % below the Hertz fit", YIELD_DEVIATION * 100.0),
            "k_el-pl: twice the slope of a line through the samples at 0.96–1.0 of the largest force of the first loading (Table 3's granule stiffness)".into(),
            "cycles: split at the reversals of the displacement; works by the trapezoid rule".into(),
            "α and s_pl,1: log-log regression of the plastic displacement per cycle (Eq. 57)".into(),
            "breakage: the first fall of the force below 20 % of its running peak".into(),
        ],
    })
}

/// Cycles of a curve: each loading run (displacement increasing) and the unloading run
/// after it.
fn cycles_of(s: &[Real], f: &[Real]) -> Vec<AnalysedCycle> {
    let mut out = Vec::new();
    let (mut wl, mut we, mut fmax) = (0.0, 0.0, 0.0f64);
    let mut unloading = false;
    let mut last_permanent = 0.0;
    for i in 1..s.len() {
        let ds = s[i] - s[i - 1];
        let w = 0.5 * (f[i] + f[i - 1]) * ds;
        if ds > 0.0 {
            if unloading {
                // a new loading run: close the cycle
                let permanent = s[i - 1];
                out.push(close(out.len() + 1, fmax, wl, we, permanent - last_permanent));
                last_permanent = permanent;
                wl = 0.0;
                we = 0.0;
                fmax = 0.0;
                unloading = false;
            }
            wl += w;
        } else if ds < 0.0 {
            unloading = true;
            we -= w;
        }
        fmax = fmax.max(f[i]);
    }
    if unloading {
        let permanent = *s.last().unwrap_or(&0.0);
        out.push(close(out.len() + 1, fmax, wl, we, permanent - last_permanent));
    }
    out
}

fn close(index: usize, fmax: Real, wl: Real, we: Real, pl: Real) -> AnalysedCycle {
    AnalysedCycle {
        index,
        max_force_n: fmax,
        loading_work_j: wl,
        elastic_work_j: we,
        equivalent_restitution: if wl > 0.0 { (we / wl).max(0.0).sqrt() } else { 0.0 },
        plastic_displacement_m: pl,
    }
}
