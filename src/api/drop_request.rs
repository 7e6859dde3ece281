//! The request of `POST /api/v1/drop` (and of its series, sweep and frames): parsed,
//! checked (every problem at once, each with its JSON pointer), the model sized to the
//! scene by the rig's effect estimates, and turned into a drop.

use super::drop_fields::{AirChoice, CameraChoice, PlateKind, Target};
pub use super::drop_fields::{CameraSpec, FieldOfView};
use super::error::{ApiError, FieldError};
use super::impact_request::{TangentialSpec, law_pointer, preset_by_id};
use super::law_echo::law_json;
use super::law_parse::parse_law;
use super::validate::Checker;
use crate::contact::assembly::{Granule, Partner, PresetValues, assemble};
use crate::contact::geometry::ElasticBody;
use crate::contact::law_table::LawParams;
use crate::contact::tangential::CundallStrack;
use crate::contact::{AnyLaw, NormalLaw};
use crate::impact::SolverOptions;
use crate::materials::{Material, library};
use crate::math::{GRAVITY, Real, readable};
use crate::rigs::drop::camera::Camera;
use crate::rigs::drop::effects::{
    Decision, Effect, Scene, Warning, decide, impact_estimates, law_yields, yield_velocity_of,
};
use crate::rigs::drop::flight::{Body, Fluid};
use crate::rigs::drop::inputs::{
    FluidProblem, MIN_HEIGHT_M, MIN_IMPACT_SPEED_M_PER_S, check_flight, check_fluid, default_exposure_s,
};
use crate::rigs::drop::plate::{Plate, PlateMaterial};
use crate::rigs::drop::presets::calibration;
use crate::rigs::drop::{Drop, Filming, Release};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// Largest frame of the camera, pixels.
pub const MAX_CAMERA_PIXELS: u64 = 4_194_304;
/// Most frames in one film.
pub const MAX_FRAMES: usize = 5000;
/// The flight time each fit spans by default, s.
pub const FIT_WINDOW_S: f64 = 2.5e-3;
/// Fewest frames per fit by default: the noise of the fits is estimated from their residuals
/// pooled over both sides and both axes, and a film at 1000 fps gives 2.5 frames in 2.5 ms.
pub const MIN_DEFAULT_FIT_FRAMES: usize = 8;
/// Most trajectory points.
pub const MAX_TRAJECTORY_POINTS: usize = 10_000;

/// Solver of the impact.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DropSolverSpec {
    /// `auto` (default) or an integrator.
    pub method: Option<String>,
    /// Relative tolerance of the adaptive methods.
    pub rtol: Option<f64>,
}

/// The request of one drop.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DropRequest {
    /// Preset id.
    pub material: Option<String>,
    /// Diameter, m.
    pub diameter_m: Option<f64>,
    /// Density, kg/m³.
    pub density_kg_m3: Option<f64>,
    /// Contact law (default: the preset's drop-rig law).
    pub law: Option<Value>,
    /// Release height of the granule's lowest point above the plate, m.
    pub height_m: Option<f64>,
    /// Impact speed, m/s (instead of a height: no fall is simulated).
    pub impact_velocity_m_per_s: Option<f64>,
    /// `"air"` (default, the library's), `"vacuum"` or {density_kg_m3, viscosity_pa_s}.
    pub air: Option<AirChoice>,
    /// g, m/s² (default 9.81).
    pub gravity_m_per_s2: Option<f64>,
    /// The target plate.
    pub target: Option<Target>,
    /// Tangential law (default: the preset's fitted μ; frictionless without a preset).
    pub tangential: Option<TangentialSpec>,
    /// The camera, or `false`.
    pub camera: Option<CameraChoice>,
    /// Relative tolerance of the model's reduction (default 1e-3).
    pub tolerance: Option<f64>,
    /// `reduced` (default) or `full`.
    pub model: Option<String>,
    /// Solver of the impact.
    pub solver: Option<DropSolverSpec>,
    /// Trajectory points (default 200).
    pub trajectory_points: Option<usize>,
    /// Include the frame table (default true).
    pub frames: Option<bool>,
    /// Add both charts (SVG) to the JSON.
    pub svg: Option<bool>,
}

impl DropRequest {
    /// The fields that shape one drop's response, refused by the routes that answer
    /// otherwise (series, sweep, frames), so that nothing sent is silently ignored.
    pub fn refuse_single_drop_fields(&self, route: &str) -> Result<(), ApiError> {
        let given = [
            ("trajectory_points", self.trajectory_points.is_some()),
            ("frames", self.frames.is_some()),
            ("svg", self.svg.is_some()),
        ];
        let errors: Vec<FieldError> = given
            .iter()
            .filter(|(_, g)| *g)
            .map(|(name, _)| FieldError {
                field: format!("/{name}"),
                message: format!("shapes the answer of one drop (/api/v1/drop); {route} does not return it"),
            })
            .collect();
        if errors.is_empty() {
            Ok(())
        } else {
            Err(ApiError::invalid(errors))
        }
    }
}

/// What was simulated, echoed.
#[derive(Clone, Debug, Serialize)]
pub struct DropEcho {
    /// Preset.
    pub material: Option<String>,
    /// Diameter, m.
    pub diameter_m: f64,
    /// Density, kg/m³.
    pub density_kg_m3: f64,
    /// The law with its effective constants.
    pub law: Value,
    /// Where its parameters came from.
    pub parameter_route: &'static str,
    /// Release.
    pub release: Value,
    /// Air.
    pub air: Value,
    /// g, m/s².
    pub gravity_m_per_s2: f64,
    /// The target.
    pub target: Value,
    /// Tangential law.
    pub tangential: Value,
    /// The camera as used, or null.
    pub camera: Value,
    /// Tolerance.
    pub tolerance: f64,
    /// `reduced` or `full`.
    pub model: &'static str,
    /// Calibrated values used, and how they were obtained.
    pub calibrations: Vec<String>,
}

/// A validated drop.
pub struct DropJob {
    /// The drop.
    pub drop: Drop,
    /// The report.
    pub report: Vec<Effect>,
    /// Warnings, with their codes.
    pub warnings: Vec<Warning>,
    /// Echo.
    pub model: DropEcho,
    /// Trajectory points.
    pub trajectory_points: usize,
    /// Include the frame table.
    pub frames: bool,
    /// The preset, if any.
    pub preset: Option<&'static Material>,
    /// The granule's law at another diameter (for series).
    pub law_source: LawSource,
}

/// What the law of a granule of another diameter is built from (series).
#[derive(Clone)]
pub struct LawSource {
    params: Option<LawParams>,
    preset_values: PresetValues,
    partner: Partner,
    density: Real,
}

impl LawSource {
    /// The law for diameter `d` (m).
    pub fn law_for(&self, d: Real) -> Option<AnyLaw> {
        let plate = library().target.elastic_body();
        assemble(
            Granule {
                diameter: d,
                density: self.density,
            },
            self.partner,
            self.params.as_ref(),
            &self.preset_values,
            plate,
        )
        .ok()
        .map(|c| c.law)
    }
}

fn air(v: Option<&AirChoice>, c: &mut Checker) -> (Option<Fluid>, Value) {
    let lib = &library().air;
    let default = Fluid {
        density: lib.density.value,
        viscosity: lib.viscosity.value,
    };
    let echo = |f: &Fluid, name: &str| json!({"name": name, "density_kg_m3": f.density, "viscosity_pa_s": f.viscosity});
    match v {
        None => (Some(default), echo(&default, "air at 25 °C (the library's, default)")),
        Some(AirChoice::Air) => (Some(default), echo(&default, "air at 25 °C (the library's)")),
        Some(AirChoice::Vacuum) => (None, json!({"name": "vacuum"})),
        Some(AirChoice::Fluid(f)) => {
            // the rig's plausibility (density below the granule's, viscosity in range)
            // is checked once the granule is known
            let f = Fluid {
                density: c.range("/air/density_kg_m3", f.density_kg_m3, 0.0, 2000.0, true),
                viscosity: c.range("/air/viscosity_pa_s", f.viscosity_pa_s, 0.0, 10.0, true),
            };
            (Some(f), echo(&f, "as given"))
        }
    }
}

/// The target: `{type, inclination_deg, thickness_m, width_m}` with `type` `steel`
/// (default), `rigid` or an elastic body `{youngs_modulus_pa, poisson_ratio,
/// density_kg_m3}`; a bare string is the type.
fn target(v: Option<&Target>, c: &mut Checker) -> (Plate, Partner, Value) {
    let lib = &library().target;
    let steel = lib.elastic_body();
    let mut plate = Plate {
        material: PlateMaterial::Elastic {
            body: steel,
            density: lib.density.value,
        },
        inclination: 0.0,
        thickness: lib.thickness.value,
        width: lib.width.value,
    };
    let mut partner = Partner::Wall(steel);
    let mut name = "the rig's hardened steel plate (E = 210 GPa, ν = 0.25, ρ = 7850 kg/m³)".to_string();
    let spec = v.map(|t| t.0).unwrap_or_default();
    match spec.kind {
        None | Some(PlateKind::Steel) => {}
        Some(PlateKind::Rigid) => {
            plate.material = PlateMaterial::Rigid;
            partner = Partner::Rigid;
            name = "a rigid plate".into();
        }
        Some(PlateKind::Elastic(e)) => {
            let b = ElasticBody {
                youngs_modulus: c.range("/target/type/youngs_modulus_pa", e.youngs_modulus_pa, 1e6, 1e13, false),
                poisson_ratio: c.range("/target/type/poisson_ratio", e.poisson_ratio, 0.0, 0.4999, false),
            };
            let density = c.range("/target/type/density_kg_m3", e.density_kg_m3, 1.0, 30_000.0, true);
            plate.material = PlateMaterial::Elastic { body: b, density };
            partner = Partner::Wall(b);
            name = format!(
                "an elastic plate (E = {} Pa, ν = {})",
                readable(b.youngs_modulus),
                readable(b.poisson_ratio)
            );
        }
    }
    let inclination = c.range(
        "/target/inclination_deg",
        spec.inclination_deg.unwrap_or(0.0),
        0.0,
        80.0,
        false,
    );
    plate.inclination = inclination.to_radians();
    if let Some(t) = spec.thickness_m {
        plate.thickness = c.range("/target/thickness_m", t, 1e-4, 10.0, false);
    }
    if let Some(w) = spec.width_m {
        plate.width = c.range("/target/width_m", w, 1e-3, 100.0, false);
    }
    let echo = json!({
        "type": name,
        "inclination_deg": inclination,
        "thickness_m": plate.thickness,
        "width_m": plate.width,
    });
    (plate, partner, echo)
}

fn camera(v: Option<&CameraChoice>, c: &mut Checker) -> Option<(Filming, Value)> {
    let spec = match v {
        None | Some(CameraChoice::On(true)) => CameraSpec::default(),
        Some(CameraChoice::On(false)) => return None,
        Some(CameraChoice::Spec(s)) => *s,
    };
    let d = Camera::default();
    let fps = c.range("/camera/fps", spec.fps.unwrap_or(d.fps), 1.0, 1e6, false);
    let w = spec.width_px.unwrap_or(d.width_px as u64);
    let h = spec.height_px.unwrap_or(d.height_px as u64);
    for (k, v) in [("width_px", w), ("height_px", h)] {
        if !(16..=65_536).contains(&v) {
            c.push(
                &format!("/camera/{k}"),
                format!("{v} is out of range: allowed [16, 65536]"),
            );
        }
    }
    if w.saturating_mul(h) > MAX_CAMERA_PIXELS {
        c.push(
            "/camera",
            format!(
                "a frame of {w} × {h} = {} px is larger than the {} px allowed (2048 × 2048)",
                w.saturating_mul(h),
                MAX_CAMERA_PIXELS
            ),
        );
    }
    let pixel = c.range(
        "/camera/pixel_size_m",
        spec.pixel_size_m.unwrap_or(d.pixel_size_m),
        1e-7,
        1e-2,
        false,
    );
    // the default exposure follows the frame rate (at most one frame period)
    let exposure = match spec.exposure_s {
        Some(x) if x > 1.0 / fps && x.is_finite() => {
            c.push(
                "/camera/exposure_s",
                format!(
                    "{} s is longer than one frame period (1/fps = {} s): an exposure ends before the next frame",
                    readable(x),
                    readable(1.0 / fps)
                ),
            );
            x
        }
        Some(x) => c.range("/camera/exposure_s", x, 0.0, 1.0, false),
        None => default_exposure_s(fps),
    };
    let noise = c.range("/camera/noise", spec.noise.unwrap_or(d.noise), 0.0, 50.0, false);
    // by default the fits span 2.5 ms of flight on each side (10 frames at 4000 fps)
    let fit = spec
        .fit_frames
        .unwrap_or(((FIT_WINDOW_S * fps).round() as usize).clamp(MIN_DEFAULT_FIT_FRAMES, 1000));
    if !(4..=1000).contains(&fit) {
        c.push(
            "/camera/fit_frames",
            format!("{fit} is out of range: allowed [4, 1000]"),
        );
    }
    if let Some(n) = spec.frames_around_impact
        && !(fit..=MAX_FRAMES / 2).contains(&n)
    {
        c.push(
            "/camera/frames_around_impact",
            format!("{n} is out of range: allowed [fit_frames = {fit}, {}]", MAX_FRAMES / 2),
        );
    }
    let fov = spec.field_of_view.unwrap_or_default();
    let col = fov.target_column_px.unwrap_or(0.5 * w as f64);
    let row = fov.target_row_px.unwrap_or(0.85 * h as f64);
    c.range("/camera/field_of_view/target_column_px", col, 0.0, w as f64, false);
    c.range("/camera/field_of_view/target_row_px", row, 0.0, h as f64, false);
    let camera = Camera {
        fps,
        width_px: w.min(65_536) as u32,
        height_px: h.min(65_536) as u32,
        pixel_size_m: pixel,
        origin_px: [col, row],
        exposure_s: exposure,
        noise,
        seed: spec.seed.unwrap_or(1),
        marker: spec.marker.unwrap_or(true),
    };
    let echo = json!({
        "fps": fps, "width_px": w, "height_px": h, "pixel_size_m": pixel,
        "field_of_view": {"target_column_px": col, "target_row_px": row},
        "exposure_s": exposure, "noise": noise, "seed": camera.seed, "marker": camera.marker, "fit_frames": fit,
        "frames_around_impact": spec.frames_around_impact,
    });
    Some((
        Filming {
            camera,
            fit_frames: fit,
            max_frames: MAX_FRAMES,
            window: spec.frames_around_impact,
        },
        echo,
    ))
}

/// Why the rig starts at 1 mm, in words.
pub const HEIGHT_REASON: &str = "below 1 mm the air cushion between the granule and the plate and the granule's own size govern the approach, and the camera sees no fall to fit";
/// Why the rig starts at 1 cm/s, in words.
pub const SPEED_REASON: &str =
    "slower approaches are governed by the air cushion (squeeze film) and adhesion, which the rig does not model";

/// A height or speed of the rig: at least `min` (with the reason), at most 100.
pub fn at_least(c: &mut Checker, field: &str, v: f64, min: f64, why: &str) -> f64 {
    if v.is_finite() && v < min {
        c.push(
            field,
            format!(
                "{} is out of range: allowed [{}, 100], the rig's smallest being {}: {why}",
                readable(v),
                readable(min),
                readable(min)
            ),
        );
        return v;
    }
    c.range(field, v, min, 100.0, false)
}

/// The rig's refusal of a fluid, at the field the user sent.
fn fluid_problem(req: &DropRequest, p: FluidProblem) -> ApiError {
    let own = matches!(req.air, Some(AirChoice::Fluid(_)));
    let (field, message) = match p {
        FluidProblem::Density(m) if own => ("/air/density_kg_m3", m),
        FluidProblem::Viscosity(m) if own => ("/air/viscosity_pa_s", m),
        FluidProblem::Density(m) | FluidProblem::Viscosity(m) => {
            let sent = [
                ("/air", req.air.is_some()),
                ("/diameter_m", req.diameter_m.is_some()),
                ("/density_kg_m3", req.density_kg_m3.is_some()),
                ("/height_m", req.height_m.is_some()),
            ];
            let field = sent.iter().find(|(_, s)| *s).map_or("/air", |(f, _)| *f);
            (field, format!("in the library's air: {m}"))
        }
    };
    ApiError::field(field, message)
}

/// Validate a request and size the model, without computing.
pub fn prepare(req: &DropRequest) -> Result<DropJob, ApiError> {
    let preset = req.material.as_deref().map(preset_by_id).transpose()?;
    let mut c = Checker::default();
    let d = req.diameter_m.or(preset.map(|m| m.diameter.value));
    let rho = req.density_kg_m3.or(preset.map(|m| m.density.value));
    if d.is_none() {
        c.push("/diameter_m", "is required without a material preset");
    }
    if rho.is_none() {
        c.push("/density_kg_m3", "is required without a material preset");
    }
    let d = d.map(|d| c.range("/diameter_m", d, 1e-6, 0.1, true)).unwrap_or(1e-3);
    let rho = rho
        .map(|r| c.range("/density_kg_m3", r, 1.0, 30_000.0, true))
        .unwrap_or(1000.0);
    let g = c.range(
        "/gravity_m_per_s2",
        req.gravity_m_per_s2.unwrap_or(GRAVITY),
        // a free fall needs gravity: from the Moon's sixteenth (0.1 m/s²) up
        0.1,
        1e3,
        false,
    );
    let release = match (req.height_m, req.impact_velocity_m_per_s) {
        (Some(h), None) => Release::Height(at_least(&mut c, "/height_m", h, MIN_HEIGHT_M, HEIGHT_REASON)),
        (None, Some(v)) => Release::Velocity(at_least(
            &mut c,
            "/impact_velocity_m_per_s",
            v,
            MIN_IMPACT_SPEED_M_PER_S,
            SPEED_REASON,
        )),
        (None, None) => Release::Height(0.1),
        (Some(_), Some(_)) => {
            c.push(
                "/impact_velocity_m_per_s",
                "give height_m or impact_velocity_m_per_s, not both",
            );
            Release::Height(0.1)
        }
    };
    let (fluid, air_echo) = air(req.air.as_ref(), &mut c);
    let (plate, partner, target_echo) = target(req.target.as_ref(), &mut c);
    let filming = camera(req.camera.as_ref(), &mut c);
    let tolerance = c.range("/tolerance", req.tolerance.unwrap_or(1e-3), 0.0, 1.0, true);
    let full = match req.model.as_deref() {
        None | Some("reduced") => false,
        Some("full") => true,
        Some(other) => {
            c.push("/model", format!("{other:?} is not a model: \"reduced\" or \"full\""));
            false
        }
    };
    let points = req.trajectory_points.unwrap_or(200);
    if points > MAX_TRAJECTORY_POINTS {
        c.push(
            "/trajectory_points",
            format!("{points} is out of range: allowed [0, {MAX_TRAJECTORY_POINTS}]"),
        );
    }
    if let Some(t) = &req.tangential {
        c.range(
            "/tangential/friction_coefficient",
            t.friction_coefficient,
            0.0,
            2.0,
            false,
        );
        if let Some(k) = t.stiffness_ratio {
            c.range("/tangential/stiffness_ratio", k, 0.0, 10.0, true);
        }
    }
    let solver = req.solver.clone().unwrap_or_default();
    let method = match solver.method.as_deref() {
        None => crate::impact::MethodChoice::Auto,
        Some(name) => crate::impact::MethodChoice::from_name(name).unwrap_or_else(|| {
            c.push(
                "/solver/method",
                super::spelling::respelled(name, crate::impact::MethodChoice::names()).unwrap_or_else(|| {
                    format!(
                        "unknown method {name:?}; known: {}",
                        crate::impact::MethodChoice::names().join(", ")
                    )
                }),
            );
            crate::impact::MethodChoice::Auto
        }),
    };
    if method.takes_fixed_step() {
        c.push("/solver/method", "the drop rig integrates with adaptive methods or energy_quadrature only: \"auto\", \"dopri5\" or \"dop853\"");
    }
    let rtol = c.range("/solver/rtol", solver.rtol.unwrap_or(1e-8), 1e-14, 0.1, false);
    let law_params: Option<LawParams> = match &req.law {
        Some(v) => parse_law(v, "/law").map_err(|e| c.errors.extend(e)).ok(),
        None if preset.is_none() => {
            c.push("/law", "is required without a material preset");
            None
        }
        None => None,
    };
    c.finish().map_err(ApiError::invalid)?;

    let steel = library().target.elastic_body();
    let preset_values = preset.map(|m| m.preset_values(steel, d)).unwrap_or_default();
    let granule = Granule {
        diameter: d,
        density: rho,
    };
    let problems = |ps: Vec<crate::contact::assembly::ParameterProblem>| {
        ApiError::invalid(
            ps.into_iter()
                .map(|p| FieldError {
                    field: law_pointer(p.parameter),
                    message: p.message,
                })
                .collect(),
        )
    };
    let contact = assemble(granule, partner, law_params.as_ref(), &preset_values, steel).map_err(problems)?;
    let rigid = match partner {
        Partner::Rigid => None,
        _ => assemble(granule, Partner::Rigid, law_params.as_ref(), &preset_values, steel).ok(),
    };
    let body = Body {
        diameter: d,
        density: rho,
    };
    let speed = match release {
        Release::Height(h) => (2.0 * g * h).sqrt(),
        Release::Velocity(v) => v,
    };
    let (max_force, contact_time, compliance_change) =
        impact_estimates(contact.law, rigid.as_ref().map(|r| r.law), body.mass(), 0.5 * d, speed);
    let law_yields = law_yields(&contact.law);
    let yield_velocity = yield_velocity_of(&contact.law, preset.map(|m| m.yield_pressure.value), rho);
    // friction: as given, else the preset's fitted μ, else none
    let nu = contact.poisson_ratio.or(preset.map(|m| m.poisson_ratio.value));
    let mindlin = CundallStrack::mindlin_ratio_or_assumed(nu);
    let mut calibrations = Vec::new();
    let tangential = match (&req.tangential, preset) {
        (Some(t), _) => Some((t.friction_coefficient, t.stiffness_ratio.unwrap_or(mindlin), "as given")),
        (None, Some(m)) => {
            let cal = calibration(m);
            calibrations.push(format!(
                "friction coefficient μ = {}: {}",
                readable(cal.friction),
                cal.friction_note
            ));
            Some((cal.friction, mindlin, "the preset's fitted μ (Fig. 36)"))
        }
        (None, None) => None,
    };
    let tangential_law = match tangential {
        Some((mu, k, _)) => Some(CundallStrack::new(mu, k).map_err(|e| ApiError::field("/tangential", e.to_string()))?),
        None => None,
    };
    let oblique = tangential_law.is_some_and(|t| t.friction > 0.0) && plate.inclination > 0.0;
    let scene = Scene {
        body,
        fluid,
        gravity: g,
        height: match release {
            Release::Height(h) => Some(h),
            Release::Velocity(_) => None,
        },
        impact_speed: speed,
        plate,
        max_force,
        contact_time,
        compliance_change,
        law_yields,
        yield_velocity,
        oblique,
    };
    let Decision {
        flight,
        gravity_during_contact,
        target_compliance,
        mut report,
        mut warnings,
    } = decide(&scene, tolerance, full);
    if let Some(f) = &fluid {
        check_fluid(&body, f).map_err(|p| fluid_problem(req, p))?;
        if let (false, Release::Height(h)) = (flight.is_ballistic(), release) {
            check_flight(&body, f, g, h).map_err(|p| fluid_problem(req, p))?;
        }
    }
    let law = if target_compliance || rigid.is_none() {
        contact.law
    } else {
        rigid.as_ref().map_or(contact.law, |r| r.law)
    };
    if let Release::Velocity(_) = release {
        report.push(Effect {
            effect: "fall",
            estimate: 0.0,
            included: false,
            reason: "the impact speed is given: no fall is simulated (the camera films the last part of a fall in vacuum that ends at this speed)".into(),
        });
    }
    if matches!(contact.law, AnyLaw::WaltonBraun(_))
        && let Some(e) = preset.and_then(|m| m.restitution_normal.as_ref())
    {
        calibrations.push(format!(
            "Walton–Braun k_U fitted to Table 7's e_n = {}",
            readable(e.value)
        ));
    }
    if contact.law.is_rate_dependent() && gravity_during_contact {
        warnings.push(Warning::new(
            "gravity_rate_dependent",
            "gravity during the contact with a rate-dependent law: the engine integrates in time",
        ));
    }
    let model = DropEcho {
        material: req.material.clone(),
        diameter_m: d,
        density_kg_m3: rho,
        law: law_json(&law),
        parameter_route: contact.parameter_route,
        release: match release {
            Release::Height(h) => json!({"height_m": h}),
            Release::Velocity(v) => json!({"impact_velocity_m_per_s": v}),
        },
        air: air_echo,
        gravity_m_per_s2: g,
        target: target_echo,
        tangential: match tangential {
            Some((mu, k, why)) => json!({"friction_coefficient": mu, "stiffness_ratio": k, "source": why}),
            None => {
                json!({"friction_coefficient": 0.0, "source": "frictionless: no tangential law given and no preset"})
            }
        },
        camera: filming.as_ref().map_or(Value::Null, |f| f.1.clone()),
        tolerance,
        model: if full { "full" } else { "reduced" },
        calibrations,
    };
    let drop = Drop {
        body,
        law,
        tangential: tangential_law,
        release,
        flight,
        gravity_during_contact,
        plate,
        tilt: 0.0,
        solver: SolverOptions {
            method,
            rtol,
            ..Default::default()
        },
        filming: filming.map(|f| f.0),
    };
    Ok(DropJob {
        drop,
        report,
        warnings,
        model,
        trajectory_points: points,
        frames: req.frames.unwrap_or(true),
        preset,
        law_source: LawSource {
            params: law_params,
            preset_values,
            partner: if target_compliance { partner } else { Partner::Rigid },
            density: rho,
        },
    })
}
