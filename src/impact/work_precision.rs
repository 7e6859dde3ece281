//! Work-precision sweeps: methods × (tolerance or step) on a scene, each point's error
//! against the exact answer and its cost, timed as the minimum over repeats (the SciML
//! convention).

use super::options::DEFAULT_QUADRATURE_POINTS;
use super::{ImpactScene, MethodChoice, OnUnstable, Outcome, SolverOptions, simulate};
use crate::math::Real;

/// Gauss points per piece of the energy_quadrature line of the charts.
const QUADRATURE_POINTS: [usize; 7] = [2, 3, 4, 6, 8, 12, 16];
use crate::closed_form::hertz_impact::HertzImpact;
use crate::closed_form::restitution;
use crate::contact::elastic_plastic::ElasticPlastic;
use crate::contact::hertz::Hertz;
use crate::contact::kelvin_voigt::KelvinVoigt;
use crate::contact::thornton::Thornton;
use crate::contact::unloading::Unloading;
use crate::contact::walton_braun::WaltonBraun;
use crate::contact::yield_point::YieldPoint;
use crate::contact::{AnyLaw, ContactEnd};
use crate::numerics::ode::Method;
use serde::Serialize;
use std::time::Instant;

/// The chart scenes (γ-Al2O3: d = 1.8 mm, ρ = 1040 kg/m³, E = 14.5 GPa, ν = 0.25, rigid wall).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ChartScene {
    /// Hertz at 2 m/s: exact contact time (constant 2.868266, usual modulus), e = 1.
    Hertz,
    /// Kelvin–Voigt k = 2e6 N/m, η = 0.358 N s/m, no tension, at 2 m/s: closed form.
    KelvinVoigt,
    /// Walton–Braun k_L = 1819, k_U = 3368 N/mm at 2 m/s: e = √(k_L/k_U), exact t_c.
    WaltonBraun,
    /// Thornton p_y = 700 MPa at 4 m/s: closed-form e(v).
    Thornton,
    /// Elastic-plastic (route-B γ preset, Hertzian unloading) at 4 m/s: reference from an
    /// independent quadrature of Eq. 25 written out in this file.
    ElasticPlastic,
}

impl ChartScene {
    /// Every scene.
    pub const ALL: [ChartScene; 5] = [
        ChartScene::Hertz,
        ChartScene::KelvinVoigt,
        ChartScene::WaltonBraun,
        ChartScene::Thornton,
        ChartScene::ElasticPlastic,
    ];

    /// API name.
    pub fn name(self) -> &'static str {
        match self {
            ChartScene::Hertz => "hertz",
            ChartScene::KelvinVoigt => "kelvin_voigt",
            ChartScene::WaltonBraun => "walton_braun",
            ChartScene::Thornton => "thornton",
            ChartScene::ElasticPlastic => "elastic_plastic",
        }
    }

    /// The scene in words: material, law, velocity, target.
    pub fn description(self) -> &'static str {
        match self {
            ChartScene::Hertz => {
                "γ-Al2O3 granule (d = 1.8 mm, ρ = 1040 kg/m³, E1 = 14.5 GPa, ν1 = 0.25), Hertz law, 2 m/s, rigid wall"
            }
            ChartScene::KelvinVoigt => {
                "γ-Al2O3 granule (d = 1.8 mm, ρ = 1040 kg/m³), Kelvin–Voigt k = 2e6 N/m, η = 0.358 N s/m, no tension, 2 m/s, rigid wall"
            }
            ChartScene::WaltonBraun => {
                "γ-Al2O3 granule (d = 1.8 mm, ρ = 1040 kg/m³), Walton–Braun k_L = 1819, k_U = 3368 N/mm, 2 m/s, rigid wall"
            }
            ChartScene::Thornton => {
                "γ-Al2O3 granule (d = 1.8 mm, ρ = 1040 kg/m³, E1 = 14.5 GPa, ν1 = 0.25), Thornton p_y = 700 MPa, 4 m/s, rigid wall"
            }
            ChartScene::ElasticPlastic => {
                "γ-Al2O3 granule (d = 1.8 mm, ρ = 1040 kg/m³), elastic-plastic Eq. 25 with the route-B preset (F_F = 8.5 N, s_F = 12.5 µm), Hertzian unloading, 4 m/s, rigid wall"
            }
        }
    }

    /// Scene from its API name.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The scene and its exact answer.
    pub fn build(self) -> (ImpactScene, Reference) {
        let d = 1.8e-3;
        let r = 0.5 * d;
        let m = crate::contact::geometry::sphere_mass(d, 1040.0);
        let e_usual = 14.5e9 / (1.0 - 0.25f64.powi(2));
        let e_star = 2.0 * e_usual;
        let scene = |law: AnyLaw, v: Real| ImpactScene::normal(law, m, r, v).expect("valid chart scene");
        match self {
            ChartScene::Hertz => {
                let hz = HertzImpact {
                    mass: m,
                    velocity: 2.0,
                    e_star,
                    radius: r,
                };
                (
                    scene(AnyLaw::Hertz(Hertz::new(e_star, r).expect("valid")), 2.0),
                    Reference {
                        restitution: 1.0,
                        contact_time_s: Some(hz.contact_time()),
                        source: "exact: e = 1, t_c = 3.784699 (m²/(vRE*²))^{1/5}",
                    },
                )
            }
            ChartScene::KelvinVoigt => {
                let (k, eta) = (2e6, 0.358);
                let (e, tc) = restitution::kelvin_voigt_zero_force(m, k, eta);
                (
                    scene(
                        AnyLaw::KelvinVoigt(KelvinVoigt::new(k, eta, ContactEnd::ZeroForce).expect("valid")),
                        2.0,
                    ),
                    Reference {
                        restitution: e,
                        contact_time_s: Some(tc),
                        source: "closed form, contact ending at zero force",
                    },
                )
            }
            ChartScene::WaltonBraun => {
                let (kl, ku) = (1.819e6, 3.368e6);
                let tc = 0.5 * std::f64::consts::PI * ((m / kl).sqrt() + (m / ku).sqrt());
                (
                    scene(AnyLaw::WaltonBraun(WaltonBraun::new(kl, ku).expect("valid")), 2.0),
                    Reference {
                        restitution: restitution::walton_braun(kl, ku),
                        contact_time_s: Some(tc),
                        source: "exact: e = √(k_L/k_U), t_c = (π/2)(√(m/k_L) + √(m/k_U))",
                    },
                )
            }
            ChartScene::Thornton => {
                let law = Thornton::new(e_usual, r, 700e6).expect("valid");
                let e = restitution::thornton(4.0, law.yield_velocity(1040.0));
                (
                    scene(AnyLaw::Thornton(law), 4.0),
                    Reference {
                        restitution: e,
                        contact_time_s: None,
                        source: "Thornton (1997) closed-form e(v)",
                    },
                )
            }
            ChartScene::ElasticPlastic => {
                let y = YieldPoint::from_compression_yield(8.5, 12.5e-6, d).expect("valid");
                let law = ElasticPlastic::new(y, Unloading::Hertzian).expect("valid");
                let sc = scene(AnyLaw::ElasticPlastic(law), 4.0);
                let (restitution, contact_time) = eq25_reference(y.e_star, r, y.yield_pressure, m, 4.0);
                (
                    sc,
                    Reference {
                        restitution,
                        contact_time_s: Some(contact_time),
                        source: "independent of both methods: Eq. 25 written out, s_max by bisection of its closed-form work (Eq. 39), loading time by adaptive Gauss–Kronrod (1e-14) of ds/v, Hertzian unloading (radius R_p) in closed form",
                    },
                )
            }
        }
    }
}

/// Reference e and t_c of the Eq. 25 impact with Hertzian unloading (docs/PHYSICS.md §5.7a),
/// from formulas written out here rather than the law objects.
fn eq25_reference(e_star: Real, r: Real, p_f: Real, m: Real, v0: Real) -> (Real, Real) {
    use crate::numerics::quadrature::integrate;
    use std::f64::consts::PI;
    let s_f = PI * PI * r * p_f * p_f / (e_star * e_star);
    let f_f = 2.0 / 3.0 * e_star * r.sqrt() * s_f.powf(1.5);
    let force = |s: Real| {
        if s <= s_f {
            2.0 / 3.0 * e_star * r.sqrt() * s.max(0.0).powf(1.5)
        } else {
            PI * r * p_f * (1.0 - (s_f / s).cbrt() / 3.0) * s
        }
    };
    // W(s) = (2/5)F_F s_F + ∫_{s_F}^{s} πRp_F (u − (1/3)s_F^{1/3} u^{2/3}) du, whose
    // primitive is πRp_F [u²/2 − (1/5) s_F^{1/3} u^{5/3}] (Eq. 39 for a point contact)
    let prim = |s: Real| PI * r * p_f * (0.5 * s * s - 0.2 * s_f.cbrt() * s.powf(5.0 / 3.0));
    let work = |s: Real| {
        if s <= s_f {
            0.4 * force(s) * s
        } else {
            0.4 * f_f * s_f + prim(s) - prim(s_f)
        }
    };
    let e0 = 0.5 * m * v0 * v0;
    let (mut lo, mut hi) = (0.0, 1e-3 * r);
    while work(hi) < e0 {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if work(mid) < e0 { lo = mid } else { hi = mid }
    }
    let s_max = 0.5 * (lo + hi);
    // t = ∫ ds/v with s = s_max sin²φ (smooth integrand), split at the yield point
    let rate = |phi: Real| {
        let (sin, cos) = phi.sin_cos();
        let s = s_max * sin * sin;
        // near the maximum: ∫_{s_max − gap}^{s_max} F ds = gap × its mean (Gauss–Kronrod
        // on [0, 1]), with gap = s_max cos²φ free of cancellation
        let gap = s_max * cos * cos;
        let ke = if cos * cos < 0.05 {
            gap * integrate(|u| force(s_max - gap * u), 0.0, 1.0, 1e-15, 0.0).value
        } else {
            e0 - work(s)
        };
        let v = (2.0 * ke.max(0.0) / m).sqrt();
        if v > 0.0 { 2.0 * s_max * sin * cos / v } else { 0.0 }
    };
    let phi_f = (s_f / s_max).sqrt().asin();
    let t_load = integrate(rate, 0.0, phi_f, 1e-14, 0.0).value + integrate(rate, phi_f, 0.5 * PI, 1e-14, 0.0).value;
    let f_max = force(s_max);
    let a = (r * s_max).sqrt();
    let r_p = 2.0 / 3.0 * e_star * a.powi(3) / f_max;
    let s_e = (1.5 * f_max / (e_star * r_p.sqrt())).powf(2.0 / 3.0);
    let w_el = 0.4 * f_max * s_e;
    let v_sep = (2.0 * w_el / m).sqrt();
    // the unloading branch is half a Hertz impact of radius R_p at v_sep (Eq. 17, exact)
    let t_unload = 0.5
        * HertzImpact {
            mass: m,
            velocity: v_sep,
            e_star,
            radius: r_p,
        }
        .contact_time();
    (v_sep / v0, t_load + t_unload)
}

/// The exact (or reference) answer of a scene.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Reference {
    /// Normal restitution.
    pub restitution: Real,
    /// Contact time, s, where known.
    pub contact_time_s: Option<Real>,
    /// Where it comes from.
    pub source: &'static str,
}

/// What to sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepConfig {
    /// Methods (integrators, and energy_quadrature where the scene allows it).
    pub methods: Vec<MethodChoice>,
    /// Tolerances of the adaptive methods.
    pub tolerances: Vec<Real>,
    /// Steps per contact time of the fixed-step methods (dt = t_c/n).
    pub steps_per_contact: Vec<Real>,
    /// Whether fixed-step methods locate events.
    pub events: bool,
    /// Timing repeats (the minimum is kept).
    pub repeats: usize,
    /// Wall-clock deadline of the whole sweep (each run gets it; the sweep stops there).
    pub deadline: Option<Instant>,
}

impl Default for SweepConfig {
    fn default() -> Self {
        SweepConfig {
            methods: Method::ALL
                .iter()
                .map(|&m| MethodChoice::Integrate(m))
                .chain([MethodChoice::EnergyQuadrature])
                .collect(),
            tolerances: vec![1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12],
            steps_per_contact: vec![5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 3000.0, 10000.0],
            events: true,
            repeats: 5,
            deadline: None,
        }
    }
}

/// One point of a work-precision chart.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkPrecisionPoint {
    /// Method name.
    pub method: &'static str,
    /// Tolerance (adaptive methods).
    pub rtol: Option<Real>,
    /// Steps per contact time (fixed-step methods).
    pub steps_per_contact: Option<Real>,
    /// Gauss points per piece (energy_quadrature).
    pub quadrature_points: Option<usize>,
    /// Fixed step, s.
    pub dt_s: Option<Real>,
    /// |e − e_ref|.
    pub restitution_error: Real,
    /// |t_c − t_ref|/t_ref where the reference has one.
    pub contact_time_error: Option<Real>,
    /// max of both errors (the chart's ordinate).
    pub error: Real,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Accepted steps.
    pub steps: u64,
    /// Minimum wall time over the repeats, s.
    pub wall_time_s: Real,
    /// Solver outcome.
    pub outcome: Outcome,
}

/// A whole sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkPrecision {
    /// Scene name.
    pub scene: &'static str,
    /// The scene in words.
    pub description: &'static str,
    /// The reference.
    pub reference: Reference,
    /// Points, grouped by method.
    pub points: Vec<WorkPrecisionPoint>,
    /// False when the deadline or a shutdown stopped the sweep early.
    pub complete: bool,
}

/// Sweep `config` on `scene`.
pub fn sweep(scene: ChartScene, config: &SweepConfig) -> WorkPrecision {
    let (sc, reference) = scene.build();
    let tc = reference.contact_time_s.unwrap_or_else(|| sc.contact_time_estimate());
    let mut points = Vec::new();
    let mut complete = true;
    'methods: for &method in &config.methods {
        // (rtol, steps per contact, quadrature points)
        let runs: Vec<(Option<Real>, Option<Real>, Option<usize>)> = match method {
            MethodChoice::EnergyQuadrature => QUADRATURE_POINTS.iter().map(|&q| (None, None, Some(q))).collect(),
            m if m.takes_rtol() => config.tolerances.iter().map(|&t| (Some(t), None, None)).collect(),
            _ => config
                .steps_per_contact
                .iter()
                .map(|&n| (None, Some(n), None))
                .collect(),
        };
        for (rtol, n, q) in runs {
            let opts = SolverOptions {
                method,
                rtol: rtol.unwrap_or(1e-8),
                dt: n.map(|n| tc / n),
                events: config.events,
                on_unstable: OnUnstable::Run,
                quadrature_points: q.unwrap_or(DEFAULT_QUADRATURE_POINTS),
                deadline: config.deadline,
                ..Default::default()
            };
            if crate::numerics::budget::cancelled() || config.deadline.is_some_and(|d| Instant::now() >= d) {
                complete = false;
                break 'methods;
            }
            let mut best = Real::INFINITY;
            let mut result = None;
            for _ in 0..config.repeats.max(1) {
                let start = Instant::now();
                let r = simulate(&sc, &opts);
                best = best.min(start.elapsed().as_secs_f64());
                result = Some(r);
            }
            let Some(Ok(r)) = result else { continue };
            if r.solver.end_reason == super::EndReason::TimeLimit {
                complete = false;
                break 'methods;
            }
            let de = (r.restitution - reference.restitution).abs();
            let dtc = reference.contact_time_s.map(|t| (r.contact_time_s - t).abs() / t);
            let error = de.max(dtc.unwrap_or(0.0));
            points.push(WorkPrecisionPoint {
                method: method.name(),
                rtol,
                steps_per_contact: n,
                quadrature_points: q,
                dt_s: opts.dt,
                restitution_error: de,
                contact_time_error: dtc,
                error: if error.is_finite() { error } else { Real::MAX },
                rhs_evaluations: r.solver.rhs_evaluations,
                steps: r.solver.steps,
                wall_time_s: best,
                outcome: r.solver.outcome,
            });
        }
    }
    WorkPrecision {
        scene: scene.name(),
        description: scene.description(),
        reference,
        points,
        complete,
    }
}
