//! The planner of one impact: an [`ImpactSpec`] checked (every problem at once, each at
//! its field), the contact assembled, the scene built (oblique, spinning, with its
//! preloaded history), the solver options, the model report (what is included and why)
//! and the echo of what will run.

use super::effects::Effect;
use super::flight::FlightRequest;
use super::spec::{
    FLIGHT_POINTS, MAX_ANGLE_DEG, MAX_CURVE_POINTS, MAX_DIAMETER_M, MAX_DT_S, MAX_FRICTION, MAX_GAP_M,
    MAX_GRAVITY_M_PER_S2, MAX_REBOUND_TIME_S, MAX_SPEED_M_PER_S, MAX_SPIN_RAD_PER_S, MAX_STEPS, MAX_STIFFNESS_RATIO,
    RTOL_RANGE,
};
use super::spec::{FlightSpec, ImpactSpec, SolverSpec, defaults};
use super::{ImpactScene, MethodChoice, OnUnstable, SolverOptions};
use crate::contact::assembly::{Contact, Partner};
use crate::contact::field_problem::{FieldProblem, Problems};
use crate::contact::tangential::CundallStrack;
use crate::contact::{AnyLaw, History, Kinematics, NormalLaw};
use crate::materials::granule::{GranuleRules, LawSpec, ResolvedGranule, law_path};
use crate::math::{Real, readable};

/// The model that will run, for the echo.
#[derive(Clone, Debug, PartialEq)]
pub struct ImpactEcho {
    /// Preset used, if any.
    pub material: Option<String>,
    /// The law with its effective constants.
    pub law: AnyLaw,
    /// Where the law's parameters came from.
    pub parameter_route: &'static str,
    /// The target in words.
    pub target: String,
    /// Whether the target's compliance entered the law (Eq. 4), and why not otherwise.
    pub target_compliance: String,
    /// m*, kg.
    pub effective_mass: Real,
    /// d1, m.
    pub diameter: Real,
    /// ρ1, kg/m³.
    pub density: Real,
    /// Impact speed, m/s.
    pub velocity: Real,
    /// Angle from the normal, degrees.
    pub angle_deg: Real,
    /// Spin at impact, rad/s.
    pub spin: Real,
}

/// An impact ready to run.
#[derive(Clone, Debug)]
pub struct ImpactPlan {
    /// The scene.
    pub scene: ImpactScene,
    /// Solver options.
    pub options: SolverOptions,
    /// What will run.
    pub echo: ImpactEcho,
    /// Notes on the request itself (options the method does not use).
    pub notes: Vec<String>,
    /// The effects of this scene, their estimated sizes and whether they are modelled.
    pub report: Vec<Effect>,
}

/// The checked scalars of a spec.
struct Approach {
    velocity: Real,
    angle_deg: Real,
    spin: Real,
    gap: Real,
    gravity: Real,
}

/// Check a spec and plan the impact, without computing it. An empty list of problems
/// means the law could not be read (its reader reported why).
pub fn plan(spec: &ImpactSpec) -> Result<ImpactPlan, Vec<FieldProblem>> {
    let mut p = Problems::default();
    let rules = GranuleRules {
        max_diameter: MAX_DIAMETER_M,
        density_default: None,
        compression_law: false,
    };
    let g = spec.granule.resolve(&rules, &mut p).map_err(|e| vec![e])?;
    let a = approach(spec, g.granule.diameter, &mut p);
    let (method, rtol, on_unstable, notes) = solver(&spec.solver, &mut p);
    if !p.0.is_empty() || spec.granule.law == LawSpec::Unreadable {
        return Err(p.0);
    }
    let contact = g.assemble()?;
    let mut scene = scene(spec, &contact, &a).map_err(|e| vec![e])?;
    scene.initial_gap = a.gap;
    scene.normal_gravity = a.gravity;
    let options = SolverOptions {
        method,
        rtol,
        dt: spec.solver.dt,
        events: spec.solver.events.unwrap_or(true),
        on_unstable,
        curve_points: spec.curve_points.unwrap_or(defaults::CURVE_POINTS),
        flight: spec.flight.map(|f| FlightRequest {
            rebound_time: f.rebound_time,
            points: f.points.unwrap_or(defaults::FLIGHT_POINTS),
        }),
        ..Default::default()
    };
    refuse_too_long(&scene, &options).map_err(|e| vec![e])?;
    let report = super::model_report::as_asked(&scene, &contact, &g, a.gravity);
    Ok(ImpactPlan {
        echo: echo(spec, &g, &contact, &a),
        scene,
        options,
        notes,
        report,
    })
}

/// The approach, the tangential law, the records and the history, checked.
fn approach(spec: &ImpactSpec, d: Real, p: &mut Problems) -> Approach {
    let velocity = spec.velocity.unwrap_or(defaults::SPEED_M_PER_S);
    let velocity = p.range("velocity_m_per_s", velocity, 0.0, MAX_SPEED_M_PER_S, true);
    let angle_deg = p.range("angle_deg", spec.angle_deg.unwrap_or(0.0), 0.0, MAX_ANGLE_DEG, false);
    let max_spin = MAX_SPIN_RAD_PER_S;
    let spin = p.range("spin_rad_per_s", spec.spin.unwrap_or(0.0), -max_spin, max_spin, false);
    let points = spec.curve_points.unwrap_or(defaults::CURVE_POINTS);
    p.count("curve_points", points, 0, MAX_CURVE_POINTS);
    if let Some(t) = &spec.tangential {
        p.range("tangential/friction_coefficient", t.friction, 0.0, MAX_FRICTION, false);
        if let Some(k) = t.stiffness_ratio {
            p.range("tangential/stiffness_ratio", k, 0.0, MAX_STIFFNESS_RATIO, true);
        }
    }
    let gap = p.range("initial_gap_m", spec.initial_gap.unwrap_or(0.0), 0.0, MAX_GAP_M, false);
    let gravity = spec.gravity.unwrap_or(0.0);
    let gravity = p.range("gravity_m_per_s2", gravity, 0.0, MAX_GRAVITY_M_PER_S2, false);
    if let Some(f) = spec.flight {
        flight(f, p);
    }
    if let Some(s) = spec.prior_max_overlap {
        p.range("prior_max_overlap_m", s, 0.0, 0.5 * d, false);
    }
    Approach {
        velocity,
        angle_deg,
        spin,
        gap,
        gravity,
    }
}

fn flight(f: FlightSpec, p: &mut Problems) {
    p.range(
        "record_flight/rebound_time_s",
        f.rebound_time,
        0.0,
        MAX_REBOUND_TIME_S,
        false,
    );
    let (lo, hi) = FLIGHT_POINTS;
    p.count(
        "record_flight/points",
        f.points.unwrap_or(defaults::FLIGHT_POINTS),
        lo,
        hi,
    );
}

/// The method and its options, with a note for each option the method does not use.
fn solver(spec: &SolverSpec, p: &mut Problems) -> (MethodChoice, Real, OnUnstable, Vec<String>) {
    let method = match spec.method.as_deref() {
        None => MethodChoice::Auto,
        Some(name) => MethodChoice::from_name(name).unwrap_or_else(|| {
            p.push(
                "solver/method",
                crate::spelling::respelled(name, MethodChoice::names())
                    .unwrap_or_else(|| format!("unknown method {name:?}; known: {}", MethodChoice::names().join(", "))),
            );
            MethodChoice::Auto
        }),
    };
    let (lo, hi) = RTOL_RANGE;
    let rtol = p.range("solver/rtol", spec.rtol.unwrap_or(defaults::RTOL), lo, hi, false);
    if let Some(dt) = spec.dt {
        p.range("solver/dt_s", dt, 0.0, MAX_DT_S, true);
    }
    let on_unstable = match spec.on_unstable.as_deref() {
        None | Some("refuse") => OnUnstable::Refuse,
        Some("run") => OnUnstable::Run,
        Some(other) => {
            p.push(
                "solver/on_unstable",
                format!("{other:?} is not allowed: \"refuse\" or \"run\""),
            );
            OnUnstable::Refuse
        }
    };
    (method, rtol, on_unstable, unused_options(spec, method))
}

/// Nothing is silently ignored: a note for each option `method` does not use.
fn unused_options(spec: &SolverSpec, method: MethodChoice) -> Vec<String> {
    let mut notes = Vec::new();
    let name = method.name();
    if spec.rtol.is_some() && !method.takes_rtol() {
        notes.push(format!("solver.rtol is not used by {name} and was ignored"));
    }
    let fixed = method.takes_fixed_step();
    if spec.dt.is_some() && !fixed {
        notes.push(format!(
            "solver.dt_s is not used by {name} (it chooses its own steps) and was ignored"
        ));
    }
    if spec.events.is_some() && !fixed {
        notes.push(format!(
            "solver.events switches event location of the fixed-step methods only; {name} was not affected"
        ));
    }
    if spec.on_unstable.is_some() && !fixed {
        notes.push(format!(
            "solver.on_unstable concerns fixed steps only and was not used by {name}"
        ));
    }
    notes
}

/// The scene of an assembled contact: normal, oblique or spinning, with a history.
fn scene(spec: &ImpactSpec, contact: &Contact, a: &Approach) -> Result<ImpactScene, FieldProblem> {
    let mut scene = ImpactScene::normal(contact.law, contact.effective_mass, contact.granule_radius, a.velocity)
        .map_err(|e| FieldProblem::at(&law_path(e.parameter), e.to_string()))?;
    if let Some(s) = spec.prior_max_overlap.filter(|s| *s > 0.0) {
        scene.initial_history = preloaded(&contact.law, s)?;
    }
    if a.angle_deg > 0.0 || a.spin != 0.0 {
        // ν1 from whatever gives it: the law, else the preset, else the assumed 0.25.
        let mindlin = CundallStrack::mindlin_ratio_or_assumed(contact.poisson_ratio);
        let (mu, kappa) = match spec.tangential {
            Some(t) => (t.friction, t.stiffness_ratio.unwrap_or(mindlin)),
            None => (0.0, mindlin),
        };
        let t = CundallStrack::new(mu, kappa).map_err(|e| FieldProblem::at("tangential", e.to_string()))?;
        scene = scene
            .oblique(a.angle_deg.to_radians(), t)
            .map_err(|e| FieldProblem::at("angle_deg", e.to_string()))?;
        scene.spin = a.spin;
    }
    Ok(scene)
}

/// The history of a contact loaded once to `s_max` and unloaded (rate-independent laws).
fn preloaded(law: &AnyLaw, s_max: Real) -> Result<History, FieldProblem> {
    if law.is_rate_dependent() || law.has_internal_variable() {
        return Err(FieldProblem::at(
            "prior_max_overlap_m",
            format!(
                "a load history applies to rate-independent laws; the {} law keeps none",
                law.name()
            ),
        ));
    }
    let mut h = History::default();
    law.advance(&Kinematics::moving(s_max, 1.0), &mut h);
    law.advance(&Kinematics::moving(s_max, -0.0), &mut h);
    Ok(h)
}

/// Refuse before computing what would take too long for one request.
fn refuse_too_long(scene: &ImpactScene, options: &SolverOptions) -> Result<(), FieldProblem> {
    if !options.method.takes_fixed_step() {
        return Ok(());
    }
    let tc = scene.contact_time_estimate();
    let dt = options.dt.unwrap_or(tc / 100.0);
    let steps = tc / dt;
    if steps <= MAX_STEPS {
        return Ok(());
    }
    Err(FieldProblem::at(
        "solver/dt_s",
        format!(
            "{} s would take about {} steps for an estimated contact time of {} s; one request may take at most {} steps (dt_s >= {} s)",
            readable(dt),
            readable(steps),
            readable(tc),
            readable(MAX_STEPS),
            readable(tc / MAX_STEPS)
        ),
    ))
}

fn echo(spec: &ImpactSpec, g: &ResolvedGranule, contact: &Contact, a: &Approach) -> ImpactEcho {
    ImpactEcho {
        material: spec.granule.material.clone(),
        law: contact.law,
        parameter_route: contact.parameter_route,
        target_compliance: match (g.partner, contact.partner_compliance_entered) {
            (Partner::Rigid, _) => "none: a rigid wall".into(),
            (_, true) => "included in E* by Eq. 4".into(),
            (_, false) => format!(
                "did not enter: the {} law's stiffnesses are given directly and do not use E*",
                contact.law.name()
            ),
        },
        target: g.partner_name.clone(),
        effective_mass: contact.effective_mass,
        diameter: g.granule.diameter,
        density: g.granule.density,
        velocity: a.velocity,
        angle_deg: a.angle_deg,
        spin: a.spin,
    }
}
