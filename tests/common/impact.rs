//! Helpers of the impact engine's tests: the γ-Al2O3 granule's mass, solver options, a
//! request turned into a scene by the API's parser, and Eq. (17).

use granulab::api::impact_request::{ImpactRequest, prepare};
use granulab::impact::{ImpactResult, ImpactScene, MethodChoice, SolverOptions};
use std::f64::consts::PI;

/// Mass of the γ-Al2O3 granule of d = 1.8 mm, ρ = 1040 kg/m³, kg.
pub fn mass() -> f64 {
    PI / 6.0 * 1.8e-3f64.powi(3) * 1040.0
}

/// Default options with a method and a tolerance.
pub fn with(method: impl Into<MethodChoice>, rtol: f64) -> SolverOptions {
    SolverOptions {
        method: method.into(),
        rtol,
        ..Default::default()
    }
}

/// The scene and options of an impact request (the API's own parser).
pub fn request(v: serde_json::Value) -> (ImpactScene, SolverOptions) {
    let req: ImpactRequest = serde_json::from_value(v).unwrap();
    let job = prepare(&req).unwrap_or_else(|e| panic!("{e:?}"));
    (job.scene, job.options)
}

/// The three restitution estimates of one result.
pub fn estimates(r: &ImpactResult) -> [f64; 3] {
    [r.restitution, r.restitution_from_impulse, r.restitution_from_energies]
}

/// Eq. (17) with the exact constant, paper E*.
pub fn hertz_contact_time(m: f64, v: f64, r: f64, e_star: f64) -> f64 {
    3.784_699_280_286_786 * (m * m / (v * r * e_star * e_star)).powf(0.2)
}
