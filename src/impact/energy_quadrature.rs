//! Method `energy_quadrature`: a normal impact of a rate-independent law solved from
//! its energy balance instead of integrated in time.
//!
//! On each branch of a rate-independent law the motion is conservative:
//! ½m v(s)² = ½m v_c² − W_L(s) + m g s while loading, and
//! ½m v(s)² = W_R(s) − m g (s_max − s) while unloading, with W_R(s) the work the
//! unloading curve releases from s_max down to s. So
//! * s_max solves W_L(s_max) − m g s_max = ½m v_c² (safeguarded Newton, f' = F − m g);
//! * the rebound speed follows from the released work W_R(s_p) (Eq. 43 exactly);
//! * the contact time is t_c = ∫ ds/v(s) over both branches. With s = s_max sin²φ
//!   (loading) and s − s_p = (s_max − s_p) sin²φ (unloading) the integrand
//!   2(s_max − s_0) sinφ cosφ / v is smooth on [0, π/2]: the inverse-square-root
//!   singularity at s_max and the power-law singularity at the contact point both
//!   disappear, and Gauss–Legendre converges exponentially. A kink of the loading
//!   curve (the yield point) splits the interval.
//!
//! Applies to normal impacts of Hertz, elastic-plastic, plastic, elastic-perfectly
//! plastic, Walton–Braun and Thornton, with or without gravity, target compliance and a
//! starting gap; not to viscous laws, Maxwell or oblique impacts.

use super::error::ImpactError;
use super::options::SolverOptions;
use super::power_branch::branch_shape;
use super::result::{ContactHistory, Curves, EndReason, ImpactResult, Outcome, SolverReport};
use super::scene::ImpactScene;
use crate::contact::{History, Kinematics, NormalLaw};
use crate::math::{PI, Real};
use crate::numerics::cumulative::cumulative_table;
use crate::numerics::gauss_legendre::{quarter_circle, rule};
use crate::numerics::roots::bracket_increasing;
use std::cell::Cell;
use std::time::Instant;

/// Below this fraction of the travel from the maximum, the loading potential difference is
/// integrated from the force directly (no cancellation of two nearly equal works).
const NEAR_MAX: Real = 0.05;

/// Gauss nodes per piece when a curve is asked for (its running times within 1e-11 of the
/// contact time on the Hertz impact, where 12 nodes leave 2e-8; tests/impact_curves.rs).
const CURVE_NODES: usize = 24;

/// Why a scene cannot be solved from its energy balance, or None when it can.
pub fn not_applicable(scene: &ImpactScene) -> Option<&'static str> {
    let law = &scene.law;
    if scene.is_oblique() {
        Some("oblique impacts couple the tangential motion to the normal one: integrate them in time (dop853)")
    } else if law.is_rate_dependent() || law.has_internal_variable() {
        Some(
            "the law is viscous (rate-dependent): its branches are not conservative, so there is no energy balance to solve",
        )
    } else if law.closed_loading_work(1e-3 * scene.radius).is_none() {
        Some("the law has no closed-form loading work")
    } else {
        None
    }
}

/// One branch of the contact, for the quadrature of its travel time.
struct Branch<'a> {
    /// Overlap where the branch starts (0 for loading, s_p for unloading), m.
    s0: Real,
    /// Extent s_max − s0, m.
    extent: Real,
    /// ½m v² at overlap s, J, given s and its distance to the maximum s_max − s
    /// (computed as extent·cos²φ, free of cancellation near the maximum).
    kinetic: &'a dyn Fn(Real, Real) -> Real,
    /// Gauss points of the quadrature.
    points: usize,
}

impl Branch<'_> {
    /// dt/dφ at φ (s = s0 + extent·sin²φ).
    #[inline]
    fn rate(&self, phi: Real, mass: Real) -> Real {
        let (sin, cos) = phi.sin_cos();
        self.rate_at(sin, cos, mass)
    }

    /// dt/dφ from sin φ and cos φ.
    #[inline]
    fn rate_at(&self, sin: Real, cos: Real, mass: Real) -> Real {
        let s = self.s0 + self.extent * sin * sin;
        let ke = (self.kinetic)(s, self.extent * cos * cos).max(0.0);
        let v = (2.0 * ke / mass).sqrt();
        if v > 0.0 {
            2.0 * self.extent * sin * cos / v
        } else {
            0.0
        }
    }

    /// dt/dφ at the Gauss nodes of [φ_a, φ_b] (the quadrature's own evaluations, kept
    /// for the curve), and the travel time over the piece, s.
    fn piece(&self, a: Real, b: Real, mass: Real) -> Piece {
        let rates: Vec<Real> = if a == 0.0 && b == 0.5 * PI {
            // The whole branch: nodes and their sines cached.
            quarter_circle(self.points)
                .iter()
                .map(|&(sin, cos, _)| self.rate_at(sin, cos, mass))
                .collect()
        } else {
            let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
            rule(self.points)
                .nodes
                .iter()
                .map(|x| self.rate(c + h * x, mass))
                .collect()
        };
        let h = 0.5 * (b - a);
        let time = h * rule(self.points)
            .weights
            .iter()
            .zip(&rates)
            .map(|(w, r)| w * r)
            .sum::<Real>();
        Piece { a, b, rates, time }
    }
}

/// One piece [φ_a, φ_b] of a branch between kinks: dt/dφ at its Gauss nodes and its time.
struct Piece {
    a: Real,
    b: Real,
    rates: Vec<Real>,
    time: Real,
}

/// Solve one impact from its energy balance.
pub fn solve(scene: &ImpactScene, opts: &SolverOptions) -> Result<ImpactResult, ImpactError> {
    if let Some(reason) = not_applicable(scene) {
        return Err(ImpactError::NotApplicable {
            method: "energy_quadrature",
            reason,
        });
    }
    let clock = Instant::now();
    // A curve's times on a branch that is not a power law come from the polynomial through
    // the nodes' values: enough nodes that it is as accurate as the contact time. A power-law
    // branch without gravity scales its shape (`power_branch`) and keeps the rule's nodes.
    let curve_nodes = if opts.curve_points > 0 {
        opts.quadrature_points.max(CURVE_NODES)
    } else {
        opts.quadrature_points
    };
    let law = scene.law;
    let m = scene.mass;
    let g = scene.normal_gravity;
    let evaluations = Cell::new(0u64);
    let h0 = scene.initial_history;
    // A contact loaded before reloads elastically from its permanent overlap s_p0 along
    // its unloading curve up to the earlier maximum s_prev, then flows on the virgin
    // loading curve: W(s) = W_reload(min(s, s_prev)) + W_L(s) − W_L(s_prev) above it.
    let s0 = h0.plastic_overlap;
    let s_prev = h0.max_overlap;
    let reload = if s_prev > s0 {
        unloading_power_law(&law, &h0, s_prev, s_prev - s0).ok_or(ImpactError::NotApplicable {
            method: "energy_quadrature",
            reason: "the reloading curve of this history is not a power law",
        })?
    } else {
        (1.0, 0.0)
    };
    let w_l_prev = if s_prev > 0.0 {
        law.closed_loading_work(s_prev).unwrap_or(Real::NAN)
    } else {
        0.0
    };
    let w_reload = |s: Real| reload.1 * (s.min(s_prev) - s0).max(0.0).powf(reload.0 + 1.0) / (reload.0 + 1.0);
    let force = |s: Real| {
        evaluations.set(evaluations.get() + 1);
        law.force(&Kinematics::at(s), &h0)
    };
    let work = |s: Real| {
        evaluations.set(evaluations.get() + 1);
        if s_prev <= 0.0 {
            law.closed_loading_work(s).unwrap_or(Real::NAN)
        } else if s <= s_prev {
            w_reload(s)
        } else {
            w_reload(s_prev) + law.closed_loading_work(s).unwrap_or(Real::NAN) - w_l_prev
        }
    };
    // Free approach over the gap (gravity towards the target).
    let v0 = scene.normal_velocity();
    let gap = scene.initial_gap;
    let v_c = (v0 * v0 + 2.0 * g * gap).sqrt();
    let e_c = 0.5 * m * v_c * v_c;
    let mut warnings = Vec::new();

    // s_max: W(s) − m g (s − s0) = E_c, searched as the travel x = s − s0.
    let f = |x: Real| work(s0 + x) - m * g * x - e_c;
    let x_max = max_overlap(&f, &|x| force(s0 + x) - m * g, scene.radius).ok_or(ImpactError::NotApplicable {
        method: "energy_quadrature",
        reason: "no maximum overlap found from the energy balance (the loading work never reaches the impact energy)",
    })?;
    let s_max = s0 + x_max;
    super::validity::check_strain(scene, s_max).map_err(ImpactError::OutOfValidity)?;
    let f_max = force(s_max);
    if f_max <= m * g {
        return Err(ImpactError::NotApplicable {
            method: "energy_quadrature",
            reason: "the contact force at the maximum overlap does not exceed the weight: the granule comes to rest on the target",
        });
    }
    let w_l = work(s_max);
    let phi_max = w_l - m * g * x_max;

    // Loading time.
    let loading_kinetic = |s: Real, gap: Real| {
        if gap < NEAR_MAX * x_max {
            // ∫_{s_max − gap}^{s_max} F ds as gap × the mean force (4 Gauss points)
            let r = rule(4);
            let mean: Real = r
                .nodes
                .iter()
                .zip(&r.weights)
                .map(|(u, w)| 0.5 * w * force(s_max - 0.5 * gap * (1.0 + u)))
                .sum();
            gap * (mean - m * g)
        } else {
            phi_max - (work(s) - m * g * (s - s0))
        }
    };
    let mut kinks: Vec<Real> = [Some(s_prev), law.kink_overlap()]
        .into_iter()
        .flatten()
        .filter(|&k| k > s0 && k < s_max && k >= s_prev)
        .collect();
    kinks.sort_by(|a, b| a.total_cmp(b));
    kinks.dedup();
    // The loading branch is a power law F = c s^n from the virgin contact without gravity
    // (checked at s_max/2 to 1e-12): its curve is its shape scaled (`power_branch`).
    let loading_power = (opts.curve_points > 0 && g == 0.0 && s0 == 0.0 && s_prev <= 0.0 && kinks.is_empty())
        .then(|| {
            let k = law.stiffness(&Kinematics::at(s_max), &h0);
            super::analytic_ends::power_law(f_max, k, force(0.5 * s_max), s_max, 1e-12)
        })
        .flatten()
        .map(|(n, _)| n);
    let loading = Branch {
        s0,
        extent: x_max,
        kinetic: &loading_kinetic,
        points: if loading_power.is_some() {
            opts.quadrature_points
        } else {
            curve_nodes
        },
    };
    let mut phis: Vec<Real> = vec![0.0];
    phis.extend(kinks.iter().map(|k| ((k - s0) / x_max).sqrt().asin()));
    phis.push(0.5 * PI);
    let load_pieces: Vec<Piece> = phis.windows(2).map(|w| loading.piece(w[0], w[1], m)).collect();
    let t_load: Real = load_pieces.iter().map(|p| p.time).sum();

    // Unloading from the maximum: a power law c x^n of x = s − s_p.
    let mut history = h0;
    law.advance(&Kinematics::moving(s_max, -0.0), &mut history);
    let s_p = history.plastic_overlap.clamp(0.0, s_max);
    let x_m = s_max - s_p;
    let unloading = unloading_power_law(&law, &history, s_max, x_m);
    let mut unload_piece = None;
    let (t_unload, v_sep, w_el, captured) = match unloading {
        None if x_m > 0.0 => {
            return Err(ImpactError::NotApplicable {
                method: "energy_quadrature",
                reason: "the unloading curve of this law is not a power law",
            });
        }
        // Rigid-plastic: no elastic recovery, the granule stops at s_max.
        None => {
            warnings.push(
                "the unloading curve has no elastic recovery: the granule stops on the target at the maximum overlap (captured, e = 0)".into(),
            );
            (0.0, 0.0, 0.0, true)
        }
        Some((n, c)) => {
            let w_el = c * x_m.powf(n + 1.0) / (n + 1.0);
            let kinetic = released_kinetic(w_el, n, x_m, m * g);
            let ke_sep = w_el - m * g * x_m;
            if ke_sep <= 0.0 {
                warnings.push(
                    "the released elastic work does not lift the granule off against gravity: captured (e = 0)".into(),
                );
                (0.0, 0.0, w_el, true)
            } else {
                let branch = Branch {
                    s0: s_p,
                    extent: x_m,
                    kinetic: &kinetic,
                    points: if g == 0.0 { opts.quadrature_points } else { curve_nodes },
                };
                let piece = branch.piece(0.0, 0.5 * PI, m);
                let time = piece.time;
                unload_piece = Some(piece);
                (time, (2.0 * ke_sep / m).sqrt(), w_el, false)
            }
        }
    };

    let contact_time = t_load + t_unload;
    let restitution = v_sep / v_c;
    // Impulses of the contact force: m Δv + m g Δt on each branch.
    let j_c = m * v_c + m * g * t_load;
    let j_r = m * v_sep + m * g * t_unload;
    let end_reason = if captured {
        EndReason::Captured
    } else {
        EndReason::Separated
    };
    let curve = (opts.curve_points > 0).then(|| {
        let branches = Branches {
            loading: (s0, x_max, &load_pieces),
            unloading: unload_piece.as_ref().map(|p| (s_p, x_m, p)),
            loading_power,
            unloading_power: unloading.filter(|_| g == 0.0).map(|(n, _)| n),
            unload_history: history,
            t_load,
            contact_time: t_load + t_unload,
        };
        sample_curves(scene, &branches, opts.curve_points)
    });
    let wall_time_s = clock.elapsed().as_secs_f64();
    Ok(ImpactResult {
        restitution,
        restitution_from_impulse: if captured { 0.0 } else { j_r / j_c },
        restitution_from_energies: (w_el / w_l).max(0.0).sqrt(),
        contact_time_s: contact_time,
        max_force_n: f_max,
        max_overlap_m: s_max,
        permanent_overlap_m: s_p,
        dissipated_energy_j: w_l - w_el,
        impact_energy_j: e_c,
        rebound_velocity_m_per_s: v_sep,
        tangential: None,
        history_after: Some(ContactHistory::from_history(&history)),
        flight: opts.flight.map(|req| {
            let t_app = super::analytic_ends::approach(gap, v0, g).0;
            super::flight::record(scene, req, t_app, t_app + contact_time, v_sep, s_p)
        }),
        curve,
        solver: SolverReport {
            method: "energy_quadrature",
            rtol: None,
            dt_s: None,
            events: false,
            steps: 0,
            rejected_steps: 0,
            rhs_evaluations: evaluations.get(),
            wall_time_s,
            outcome: Outcome::Ok,
            end_reason,
            omega_dt: None,
            stability_bound: None,
            warnings,
            method_reason: String::new(),
        },
    })
}

/// Root of the increasing-beyond-its-minimum f (f(0) < 0) by Newton steps kept inside a
/// shrinking bracket (bisection where Newton leaves it), to 1e-15 relative.
fn max_overlap(f: &dyn Fn(Real) -> Real, df: &dyn Fn(Real) -> Real, radius: Real) -> Option<Real> {
    let (mut lo, mut hi) = bracket_increasing(f, 1e-3 * radius)?;
    let mut x = hi;
    let mut fx = f(x);
    for _ in 0..100 {
        if fx > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let d = df(x);
        let newton = x - fx / d;
        let next = if d > 0.0 && newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        let step = (next - x).abs();
        x = next;
        fx = f(x);
        if step <= 1e-15 * x || fx == 0.0 {
            return Some(x);
        }
    }
    Some(x)
}

/// The unloading branch from the maximum as F = c x^n, x = s − s_p: (n, c), if it is a
/// power law (checked at x_m/2 to 1e-12); None for rigid unloading.
fn unloading_power_law(law: &impl NormalLaw, h: &History, s_max: Real, x_m: Real) -> Option<(Real, Real)> {
    if x_m <= 0.0 {
        return None;
    }
    let at = |s: Real| Kinematics::moving(s, -1.0);
    let half = law.force(&at(h.plastic_overlap + 0.5 * x_m), h);
    super::analytic_ends::power_law(law.force(&at(s_max), h), law.stiffness(&at(s_max), h), half, x_m, 1e-12)
}

/// ½m v² on the unloading branch F = c x^n at distance `gap` below the maximum:
/// W_R − m g gap with W_R = W_el(1 − (1 − gap/x_m)^{n+1}) (free of cancellation).
fn released_kinetic(w_el: Real, n: Real, x_m: Real, weight: Real) -> impl Fn(Real, Real) -> Real {
    move |_s: Real, gap: Real| w_el * -((n + 1.0) * (-gap / x_m).ln_1p()).exp_m1() - weight * gap
}

/// The solved branches, for the curves: (start overlap, extent, pieces) of each.
struct Branches<'a> {
    loading: (Real, Real, &'a [Piece]),
    unloading: Option<(Real, Real, &'a Piece)>,
    /// The exponents of branches that are power laws without gravity (scaled shapes).
    loading_power: Option<Real>,
    unloading_power: Option<Real>,
    unload_history: History,
    t_load: Real,
    contact_time: Real,
}

/// The curves at `n` points equally spaced in the quadrature's variable φ on each branch
/// (s = s_0 + extent·sin²φ), about half on each: the overlap and the force exactly on the
/// branch, the time by integrating the polynomial through the quadrature's own values of
/// dt/dφ (`numerics::cumulative`; CURVE_NODES make it as accurate as the contact time);
/// nothing is solved again. The times are not equally spaced: dense where the overlap
/// changes fastest relative to its size (the contact start) and at the maximum.
fn sample_curves(scene: &ImpactScene, b: &Branches<'_>, n: usize) -> Curves {
    let law = scene.law;
    let (s0, x_max, pieces) = b.loading;
    let n_load = match b.unloading {
        Some(_) if n >= 3 => n.div_ceil(2),
        Some(_) => 1,
        None => n,
    };
    // times and overlaps first (arithmetic only, into the final vectors), then the forces
    let mut time_s = vec![0.0; n];
    let mut overlap_m = vec![s0; n];
    if n_load > 1 {
        if let Some(power) = b.loading_power {
            let shape = branch_shape(power, n_load - 1);
            let rows = time_s[..n_load].iter_mut().zip(&mut overlap_m[..n_load]);
            for ((t, o), (f, s2)) in rows.zip(shape.time_fraction.iter().zip(&shape.sin2)) {
                *t = b.t_load * f;
                *o = s0 + x_max * s2;
            }
        } else {
            sample_loading(pieces, (s0, x_max), &mut time_s[..n_load], &mut overlap_m[..n_load]);
        }
    }
    if let Some((s_p, x_m, p)) = b.unloading
        && let Some(power) = b.unloading_power
    {
        // from the maximum (j = m) down to separation (j = 0): t = t_c − t_unload·τ_j/τ_m
        let m = n - n_load;
        let shape = branch_shape(power, m);
        let rows = time_s[n_load..].iter_mut().zip(&mut overlap_m[n_load..]);
        for ((t, o), j) in rows.zip((0..m).rev()) {
            *t = (b.contact_time - p.time * shape.time_fraction[j]).max(b.t_load);
            *o = s_p + x_m * shape.sin2[j];
        }
    } else if let Some((s_p, x_m, p)) = b.unloading {
        let m = n - n_load;
        let table = cumulative_table(p.rates.len(), m + 1);
        // from the maximum (j = m, the loading's last point) down to separation (j = 0):
        // t = t_c − (π/4) ∫_{−1}^{u_j}
        let (times, overlaps) = (&mut time_s[n_load..], &mut overlap_m[n_load..]);
        table.integrals_into((0..m).rev(), &p.rates, b.contact_time, -0.25 * PI, times);
        for (t, (o, j)) in times.iter_mut().zip(overlaps.iter_mut().zip((0..m).rev())) {
            *t = t.max(b.t_load);
            *o = s_p + x_m * table.sin2[j];
        }
    }
    let (load, unload) = overlap_m.split_at(n_load.min(n));
    let mut force_n = Vec::with_capacity(n);
    law.forces_into(load, 0.0, &scene.initial_history, &mut force_n);
    law.forces_into(unload, -1.0, &b.unload_history, &mut force_n);
    Curves {
        time_s,
        overlap_m,
        force_n,
        tangential_force_n: None,
    }
}

/// The loading branch's times and overlaps at `time.len()` ≥ 2 points equally spaced in φ
/// over its pieces (each piece's share in proportion to its φ-extent, at least one
/// interval), from the contact (t = 0) to the maximum.
fn sample_loading(pieces: &[Piece], (s0, x_max): (Real, Real), time: &mut [Real], overlap: &mut [Real]) {
    let span = 0.5 * PI;
    let intervals = time.len() - 1;
    let (mut t0, mut left, mut at) = (0.0, intervals, 0);
    for (i, p) in pieces.iter().enumerate() {
        let m = if i + 1 == pieces.len() {
            left
        } else {
            let share = ((p.b - p.a) / span * intervals as Real).round() as usize;
            share.clamp(1, left.saturating_sub(pieces.len() - i - 1).max(1))
        };
        left -= m.min(left);
        let table = cumulative_table(p.rates.len(), m + 1);
        let first = if i == 0 { 0 } else { 1 };
        let count = (m + 1 - first).min(time.len() - at);
        let h = 0.5 * (p.b - p.a);
        let rows = first..first + count;
        table.integrals_into(rows.clone(), &p.rates, t0, h, &mut time[at..at + count]);
        let out = &mut overlap[at..at + count];
        if p.a == 0.0 && p.b == span {
            for (o, j) in out.iter_mut().zip(rows) {
                *o = s0 + x_max * table.sin2[j];
            }
        } else {
            // sin φ_j by rotation from sin φ_first (one sine and cosine a piece, not one a
            // point; the error grows by ~1 ulp a step), the piece's end exact
            let step = (p.b - p.a) / m as Real;
            let (ds, dc) = step.sin_cos();
            let (mut sin, mut cos) = (p.a + step * first as Real).sin_cos();
            for (o, j) in out.iter_mut().zip(rows) {
                let sin_j = if j == m { p.b.sin() } else { sin };
                *o = s0 + x_max * sin_j * sin_j;
                (sin, cos) = (sin * dc + cos * ds, cos * dc - sin * ds);
            }
        }
        at += count;
        t0 += p.time;
    }
}
