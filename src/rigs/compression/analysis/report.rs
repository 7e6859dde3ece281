//! The analysis's answer, assembled from its parts.

use super::breakage::{BREAK_DROP, find_break};
use super::cycles::{AnalysedCycle, cycles};
use super::first_loading::{LoadingFit, WINDOW, fit_first_loading};
use super::noise::noise_std;
use super::reversals::{HYSTERESIS_SIGMAS, hysteresis, turning_points};
use super::stiffness::elastic_plastic_stiffness;
use super::{CONTACT_SIGMAS, Fitted, MAX_RELATIVE_E1_ERROR, Setup};
use crate::math::{PI, Real, readable};
use serde::Serialize;

/// The analysis.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Analysis {
    /// The contact point on the curve's displacement axis (after the frame's deflection
    /// is taken out), m; every displacement below is from it.
    pub contact_displacement_m: Fitted,
    /// The force before contact (the sensor's zero offset), N; forces below are above it.
    pub force_offset_n: Fitted,
    /// E* (paper convention) of the plates' contact from the Hertz fit, Pa.
    pub effective_modulus_paper_pa: Fitted,
    /// E1 = (1 − ν1²)/(2/E* − plate compliance), Pa.
    pub youngs_modulus_pa: Fitted,
    /// Yield displacement s_F (total, from contact), m.
    pub yield_displacement_m: Option<Real>,
    /// Yield force F_F, N.
    pub yield_force_n: Option<Real>,
    /// Eq. 26 in compression, p_F = (E*/π)√(s_F/d), Pa.
    pub yield_pressure_eq26_pa: Option<Real>,
    /// Route B, p_F = 6F_F/(π d s_F), Pa.
    pub yield_pressure_route_b_pa: Option<Real>,
    /// k_el,g = 3F_F/s_F (Table 3's granule stiffness), N/m.
    pub stiffness_elastic_n_per_m: Option<Real>,
    /// k_el-pl,g at 0.98 of the first loading's largest force (loading samples only), N/m.
    pub stiffness_elastic_plastic_n_per_m: Option<Real>,
    /// κ_A at 0.98 of the largest force (Eq. 32 inverted with route B's p_F).
    pub area_coefficient: Option<Real>,
    /// Standard errors of the values above that are given as bare numbers.
    pub standard_errors: StandardErrors,
    /// The cycles.
    pub cycles: Vec<AnalysedCycle>,
    /// s_pl,1 of Eq. 57 fitted over cycles 1 … n (log-log regression), m.
    pub first_plastic_displacement_m: Option<Fitted>,
    /// α of Eq. 57.
    pub saturation_alpha: Option<Fitted>,
    /// Breakage force, N (the peak before a fall during loading).
    pub breakage_force_n: Option<Real>,
    /// Displacement at breakage, from contact, m.
    pub breakage_displacement_m: Option<Real>,
    /// The noise found on the curve (robust, from second differences).
    pub noise: Noise,
    /// The hysteresis a reversal needs, m.
    pub reversal_hysteresis_m: Real,
    /// How a value may be wrong, in words.
    pub warnings: Vec<String>,
    /// The criteria used, in words.
    pub criteria: Vec<String>,
}

/// Standard errors of the bare values.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct StandardErrors {
    /// m.
    pub yield_displacement_m: Option<Real>,
    /// N.
    pub yield_force_n: Option<Real>,
    /// N/m.
    pub stiffness_elastic_n_per_m: Option<Real>,
    /// N/m.
    pub stiffness_elastic_plastic_n_per_m: Option<Real>,
    /// Pa.
    pub yield_pressure_route_b_pa: Option<Real>,
    /// Pa.
    pub yield_pressure_eq26_pa: Option<Real>,
}

/// The noise of a curve.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Noise {
    /// N.
    pub force_n: Real,
    /// m.
    pub displacement_m: Real,
}

fn fitted(fit: &LoadingFit, (v, g): (Real, [Real; 4])) -> Fitted {
    Fitted {
        value: v,
        uncertainty: fit.fit.std_of(&g),
    }
}

/// E* and E1 with their standard errors, or why E1 cannot be told.
fn moduli(fit: &LoadingFit, setup: &Setup) -> Result<(Fitted, Fitted), String> {
    let d = setup.diameter;
    let c = fitted(fit, fit.hertz_constant());
    let e_star = Fitted {
        value: 6.0 * c.value / d.sqrt(),
        uncertainty: 6.0 * c.uncertainty / d.sqrt(),
    };
    let granule = 2.0 / e_star.value - setup.plate_compliance;
    let se = 2.0 * e_star.uncertainty / (e_star.value * e_star.value);
    if !(granule > 2.0 * se && granule.is_finite()) {
        let plates = if setup.plate_compliance > 0.0 {
            format!(
                ", while these plates allow at most {} Pa for a rigid granule",
                readable(2.0 / setup.plate_compliance)
            )
        } else {
            String::new()
        };
        return Err(format!(
            "the Hertz fit of the initial loading gives E* = {} Pa (± {}){plates}: the granule's Young's modulus would come out negative or without bound. Check the units of the displacement (the total of both contacts) and the force, the plates (\"rigid\" for a rigid rig) and the frame compliance",
            readable(e_star.value),
            readable(e_star.uncertainty)
        ));
    }
    let nu = setup.poisson_ratio;
    let e1 = (1.0 - nu * nu) / granule;
    let se_e1 = e1 * se / granule;
    if se_e1 > MAX_RELATIVE_E1_ERROR * e1 {
        return Err(format!(
            "E1 = {} Pa ± {} is not resolved by the curve (standard error over {} %): too few or too noisy samples in the Hertz part",
            readable(e1),
            readable(se_e1),
            MAX_RELATIVE_E1_ERROR * 100.0
        ));
    }
    Ok((
        e_star,
        Fitted {
            value: e1,
            uncertainty: se_e1,
        },
    ))
}

/// The end of the first loading (its largest displacement, or the peak before a break)
/// and the break there, if any.
fn first_loading_end(s: &[Real], f: &[Real], turns: &[usize], floor: Real) -> (usize, Option<(usize, usize)>) {
    let first = turns.first().copied().unwrap_or(s.len() - 1);
    match find_break(s, f, 0..first + 1, floor) {
        Some((peak, fall)) => (peak, Some((peak, fall))),
        None => (first, None),
    }
}

/// Whether the first loading holds a contact above the noise.
fn contact_found(f: &[Real], sigma: Real) -> Result<(), String> {
    let mut sorted = f.to_vec();
    let k = sorted.len() / 20;
    let (_, low, _) = sorted.select_nth_unstable_by(k, |a, b| a.total_cmp(b));
    let low = *low;
    let top = f.iter().cloned().fold(Real::NEG_INFINITY, Real::max);
    if top - low > CONTACT_SIGMAS * sigma && top > low {
        return Ok(());
    }
    Err(format!(
        "no contact found: the force of the first loading rises {} N above its baseline, less than {CONTACT_SIGMAS} times its noise ({} N)",
        readable(top - low),
        readable(sigma)
    ))
}

/// The analysis of a curve (s already free of the frame's deflection).
pub fn build(s: &[Real], f: &[Real], setup: &Setup) -> Result<Analysis, String> {
    let noise = Noise {
        force_n: noise_std(f),
        displacement_m: noise_std(s),
    };
    let h = hysteresis(s, noise.displacement_m);
    let turns = turning_points(s, h);
    let (end, first_break) = first_loading_end(s, f, &turns, CONTACT_SIGMAS * noise.force_n);
    contact_found(&f[..=end], noise.force_n)?;
    let fit = fit_first_loading(&s[..=end], &f[..=end])
        .ok_or_else(|| "no contact found: no Hertz contact (Eq. 10) fits the first loading".to_string())?;
    let (e_star, e1) = moduli(&fit, setup)?;
    let contact = fitted(&fit, fit.contact());
    let offset = fitted(&fit, fit.baseline());
    let x: Vec<Real> = s.iter().map(|v| v - contact.value).collect();
    let fx: Vec<Real> = f.iter().map(|v| v - offset.value).collect();
    let mut a = assemble(&fit, setup, e_star, e1, contact, offset, noise, h);
    a.stiffness_elastic_plastic_n_per_m = None;
    if let Some((k, se, at)) = elastic_plastic_stiffness(&x[..=end], &fx[..=end]) {
        a.stiffness_elastic_plastic_n_per_m = Some(k);
        a.standard_errors.stiffness_elastic_plastic_n_per_m = Some(se);
        let top = fx[..=end].iter().cloned().fold(0.0, Real::max);
        a.area_coefficient = a
            .yield_pressure_route_b_pa
            .map(|p| 2.0 * 0.98 * top / (PI * 0.5 * setup.diameter * p * at));
    }
    let brk = first_break.or_else(|| later_break(&x, &fx, &turns, CONTACT_SIGMAS * noise.force_n));
    let stop = brk.map(|b| b.0).unwrap_or(s.len());
    a.cycles = cycles(&x, &fx, &turns, stop);
    (a.first_plastic_displacement_m, a.saturation_alpha) = saturation(&a.cycles);
    a.breakage_force_n = brk.map(|b| fx[b.0]);
    a.breakage_displacement_m = brk.map(|b| x[b.0]);
    a.warnings.extend(warnings(&fit, &a));
    Ok(a)
}

/// A break in a loading run after the first.
fn later_break(x: &[Real], f: &[Real], turns: &[usize], floor: Real) -> Option<(usize, usize)> {
    turns
        .windows(2)
        .skip(1)
        .step_by(2)
        .find_map(|w| find_break(x, f, w[0]..w[1] + 1, floor))
}

/// The values of the first loading's fit.
#[allow(clippy::too_many_arguments)]
fn assemble(
    fit: &LoadingFit,
    setup: &Setup,
    e_star: Fitted,
    e1: Fitted,
    contact: Fitted,
    offset: Fitted,
    noise: Noise,
    h: Real,
) -> Analysis {
    let d = setup.diameter;
    let [sf, ff, kel] = fit.yield_point().map(|v| fitted(fit, v));
    let y = fit.yielded;
    let pick = |v: Fitted| y.then_some(v.value);
    let pick_se = |v: Fitted| y.then_some(v.uncertainty);
    // route B, p = 6F_F/(π d s_F) = (2/(π d))·k_el: its error is k_el's
    let pb = 2.0 / (PI * d);
    // Eq. 26: p = (E*/π)√(s_F/d); relative error from E* and s_F (their covariance neglected)
    let p26 = e_star.value / PI * (sf.value / d).sqrt();
    let p26_se = p26 * ((e_star.uncertainty / e_star.value).powi(2) + (0.5 * sf.uncertainty / sf.value).powi(2)).sqrt();
    Analysis {
        contact_displacement_m: contact,
        force_offset_n: offset,
        effective_modulus_paper_pa: e_star,
        youngs_modulus_pa: e1,
        yield_displacement_m: pick(sf),
        yield_force_n: pick(ff),
        yield_pressure_eq26_pa: y.then_some(p26),
        yield_pressure_route_b_pa: y.then_some(pb * kel.value),
        stiffness_elastic_n_per_m: pick(kel),
        stiffness_elastic_plastic_n_per_m: None,
        area_coefficient: None,
        standard_errors: StandardErrors {
            yield_displacement_m: pick_se(sf),
            yield_force_n: pick_se(ff),
            stiffness_elastic_n_per_m: pick_se(kel),
            stiffness_elastic_plastic_n_per_m: None,
            yield_pressure_route_b_pa: y.then_some(pb * kel.uncertainty),
            yield_pressure_eq26_pa: y.then_some(p26_se),
        },
        cycles: Vec::new(),
        first_plastic_displacement_m: None,
        saturation_alpha: None,
        breakage_force_n: None,
        breakage_displacement_m: None,
        noise,
        reversal_hysteresis_m: h,
        warnings: Vec::new(),
        criteria: criteria(),
    }
}

/// α and s_pl,1 of Eq. 57 by a log-log regression over three or more cycles.
fn saturation(cycles: &[AnalysedCycle]) -> (Option<Fitted>, Option<Fitted>) {
    let (lx, ly): (Vec<Real>, Vec<Real>) = cycles
        .iter()
        .filter(|c| c.plastic_displacement_m > 0.0)
        .map(|c| ((c.index as Real).ln(), c.plastic_displacement_m.ln()))
        .unzip();
    if lx.len() < 3 {
        return (None, None);
    }
    let Some(fit) = crate::numerics::least_squares::fit_polynomial(&lx, &ly, 1, 0.0) else {
        return (None, None);
    };
    let (b, a) = (fit.coefficients[0], fit.coefficients[1]);
    let (sb, sa) = (
        fit.covariance[0][0].max(0.0).sqrt(),
        fit.covariance[1][1].max(0.0).sqrt(),
    );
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
}

/// How the values may be wrong.
fn warnings(fit: &LoadingFit, a: &Analysis) -> Vec<String> {
    let mut w = Vec::new();
    if !fit.yielded {
        w.push("no yield point found in the first loading: it follows Hertz (Eq. 10) to its largest force, so F_F, s_F, k_el and p_F are not given".into());
    }
    if a.cycles.iter().any(|c| c.unloading_stiffness_n_per_m.is_none()) {
        w.push("an unloading could not be fitted by a power law (too few samples or no force): its k_U and residual displacement are not given, its plastic displacement is read at its lowest displacement".into());
    }
    if a.cycles.iter().any(|c| c.plastic_displacement_m < 0.0) {
        w.push("a cycle's residual displacement lies below the previous one's (a negative plastic displacement): creep recovery, a slipping granule or a drifting sensor".into());
    }
    w
}

fn criteria() -> Vec<String> {
    vec![
        format!("contact point, force baseline, Hertz (Eq. 10) and yield fitted together by least squares over the approach and the first loading up to {WINDOW} s_F: Hertz to s_F, then Eq. 32 with p_F = (E*/π)√(s_F/d) (Eq. 26); standard errors from the sandwich covariance of the residuals"),
        "k_el = 3F_F/s_F and route B's p_F = 6F_F/(π d s_F) from the fitted yield point".into(),
        "k_el-pl: twice the slope at 0.98 of the first loading's largest force, from a quadratic through its loading samples at 0.94–1.0 of it".into(),
        format!("cycles: split at reversals of the displacement by more than {HYSTERESIS_SIGMAS} times its noise (at least 1e-4 of its range); works by the trapezoid rule above the force baseline"),
        "each unloading fitted by F = A(s − s_p)^m (1 ≤ m ≤ 3): s_p the residual displacement, k_U twice the slope at the start of the unloading; the plastic displacement of a cycle is the rise of s_p".into(),
        "α and s_pl,1: log-log regression of the plastic displacement per cycle (Eq. 57)".into(),
        format!("breakage: a fall of the force by {} % of its running peak while the punch still advances", BREAK_DROP * 100.0),
    ]
}
