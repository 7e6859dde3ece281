//! The impact engine's entry point: the method for the scene (`auto`), the validity
//! check, and the dispatch to energy_quadrature or to time integration.

use super::energy_quadrature;
use super::error::ImpactError;
use super::integration;
use super::options::{MethodChoice, SolverOptions};
use super::result::ImpactResult;
use super::scene::ImpactScene;
use crate::contact::NormalLaw;
use crate::numerics::ode::Method;

/// Simulate one impact with the method of the options (`auto`: energy_quadrature where it
/// applies, DOP853 otherwise; the result's `solver.method` and `solver.method_reason` say
/// which ran and why).
pub fn simulate(scene: &ImpactScene, opts: &SolverOptions) -> Result<ImpactResult, ImpactError> {
    // the reported wall time is the whole of this work: checks, method choice, the
    // impact, its curve and the result
    let clock = std::time::Instant::now();
    super::validity::check_energy(scene).map_err(ImpactError::OutOfValidity)?;
    let (method, reason) = match opts.method {
        MethodChoice::Auto => match energy_quadrature::not_applicable(scene) {
            None => (
                MethodChoice::EnergyQuadrature,
                "auto: a normal impact of a rate-independent law is solved exactly from the energy balance of each branch (error below 1e-12, independent of rtol)".to_string(),
            ),
            Some(why) => (
                MethodChoice::Integrate(Method::Dop853),
                format!("auto: dop853 at the requested rtol, since energy_quadrature does not apply ({why})"),
            ),
        },
        m => (m, "as requested".to_string()),
    };
    let mut result = match method {
        MethodChoice::EnergyQuadrature => energy_quadrature::solve(scene, opts)?,
        MethodChoice::Integrate(m) => {
            super::validity::check_strain(scene, scene.rough_max_overlap()).map_err(ImpactError::OutOfValidity)?;
            integrate_in_time(
                scene,
                &SolverOptions {
                    method: m.into(),
                    ..*opts
                },
                m,
            )?
        }
        MethodChoice::Auto => unreachable!("auto is resolved above"),
    };
    result.solver.method_reason = reason;
    let validity = super::validity::check_strain(scene, result.max_overlap_m).unwrap_or_default();
    result.solver.warnings.extend(validity);
    result.solver.wall_time_s = clock.elapsed().as_secs_f64();
    Ok(result)
}

fn integrate_in_time(scene: &ImpactScene, opts: &SolverOptions, method: Method) -> Result<ImpactResult, ImpactError> {
    if method.is_adaptive() && !(opts.rtol >= 1e-14 && opts.rtol <= 0.1) {
        return Err(ImpactError::InvalidOption {
            parameter: "rtol",
            value: opts.rtol,
            allowed: "[1e-14, 0.1]".into(),
        });
    }
    if let Some(dt) = opts.dt
        && !(dt.is_finite() && dt > 0.0)
    {
        return Err(ImpactError::InvalidOption {
            parameter: "dt_s",
            value: dt,
            allowed: "a finite number > 0".into(),
        });
    }
    if scene.is_oblique() {
        integration::run::<6>(scene, opts, method)
    } else if scene.law.has_internal_variable() {
        integration::run::<3>(scene, opts, method)
    } else {
        integration::run::<2>(scene, opts, method)
    }
}
