//! The drop rig's calibrated values of each preset (computed once, on first use, and
//! marked as fitted in every response that uses them): μ fitted to Fig. 36's e_t
//! minimum and the tilt spread fitted to the paper's valid fraction.

use super::calibration::{OBLIQUE_SPEED, friction_for_minimum_at, rebound_angle_per_tilt, tilt_std_for};
use super::flight::{Body, FlightModel};
use super::plate::{Plate, PlateMaterial};
use super::run::{Drop, Release};
use crate::contact::tangential::CundallStrack;
use crate::impact::SolverOptions;
use crate::materials::{Material, library};
use crate::math::{GRAVITY, Real};
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// The paper's largest rebound angle of a valid drop, degrees.
pub const MAX_VALID_REBOUND_ANGLE_DEG: Real = 8.0;

/// A preset's drop-rig calibration.
#[derive(Clone, Debug, PartialEq)]
pub struct DropCalibration {
    /// Friction coefficient μ.
    pub friction: Real,
    /// How μ was obtained.
    pub friction_note: String,
    /// Standard deviation of the contact normal's tilt, rad.
    pub tilt_std: Real,
    /// How it was obtained.
    pub tilt_note: String,
    /// The valid fraction it was fitted to.
    pub valid_fraction: Real,
}

/// The rig's steel plate, horizontal.
pub fn steel_plate() -> Plate {
    let t = &library().target;
    Plate {
        material: PlateMaterial::Elastic {
            body: t.elastic_body(),
            density: t.density.value,
        },
        inclination: 0.0,
        thickness: t.thickness.value,
        width: t.width.value,
    }
}

/// Compute every preset's calibration now (about 60 ms once per process), so that no
/// request does it outside its computation budget.
pub fn warm() {
    for m in &library().materials {
        let _ = calibration(m);
    }
}

/// The calibration of a preset (cached).
pub fn calibration(m: &Material) -> DropCalibration {
    static CACHE: OnceLock<Mutex<HashMap<String, DropCalibration>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(c) = cache.lock().map(|c| c.get(&m.id).cloned()).ok().flatten() {
        return c;
    }
    let c = compute(m);
    if let Ok(mut map) = cache.lock() {
        map.insert(m.id.clone(), c.clone());
    }
    c
}

/// The drop of a mean granule of the preset (d50, its drop law, steel plate, vacuum).
fn base_drop(m: &Material, stiffness_ratio: Real) -> Drop {
    Drop {
        body: Body {
            diameter: m.diameter.value,
            density: m.density.value,
        },
        law: m.drop_law,
        tangential: CundallStrack::new(0.1, stiffness_ratio).ok(),
        release: Release::Velocity(OBLIQUE_SPEED),
        flight: FlightModel::vacuum(GRAVITY),
        gravity_during_contact: false,
        plate: steel_plate(),
        tilt: 0.0,
        solver: SolverOptions::default(),
        filming: None,
    }
}

fn compute(m: &Material) -> DropCalibration {
    let ratio = CundallStrack::mindlin_ratio_or_assumed(Some(m.poisson_ratio.value));
    // the fine sodium benzoate fraction has no drop data: the coarse fraction's
    let coarse = library().get("sodium_benzoate_coarse");
    let borrowed = m.valid_drop_fraction.is_none() && m.id.starts_with("sodium_benzoate");
    let (angle, angle_note) = match (m.tangential_restitution_minimum_deg, borrowed) {
        (Some(a), _) => (
            a,
            format!("fitted: e_t(Θ) at {OBLIQUE_SPEED} m/s has its minimum at Fig. 36's {a}°"),
        ),
        (None, true) => (
            coarse
                .and_then(|c| c.tangential_restitution_minimum_deg)
                .unwrap_or(20.0),
            "fitted to the coarse fraction's e_t minimum (Fig. 36; the fine fraction was not dropped)".to_string(),
        ),
        (None, false) => (
            30.0,
            "assumed: Fig. 36 shows no e_t minimum for zeolite 13X; zeolite 4A's 30° is taken, fitted as for it"
                .to_string(),
        ),
    };
    let base = base_drop(m, ratio);
    let friction = friction_for_minimum_at(&base, steel_plate(), angle.to_radians(), ratio);
    let (friction, friction_note) = match friction {
        Some(mu) => (mu, format!("{angle_note}: μ = {}", crate::math::readable(mu))),
        None => (
            0.1,
            format!("{angle_note}, but no μ in [0.005, 1] puts it there: μ = 0.1 assumed"),
        ),
    };
    let (fraction, fraction_note) = match (m.valid_drop_fraction, borrowed) {
        (Some(f), _) => (f, format!("the paper's valid fraction {} %", f * 100.0)),
        (None, _) => {
            let f = coarse.and_then(|c| c.valid_drop_fraction).unwrap_or(0.2);
            (f, format!("the coarse fraction's valid fraction {} %", f * 100.0))
        }
    };
    let mut normal = base;
    normal.tangential = CundallStrack::new(friction, ratio).ok();
    let kappa = rebound_angle_per_tilt(&normal).unwrap_or(2.0);
    let tilt_std = tilt_std_for(fraction, MAX_VALID_REBOUND_ANGLE_DEG.to_radians(), kappa);
    DropCalibration {
        friction,
        friction_note,
        tilt_std,
        tilt_note: format!(
            "fitted: a tilt of the contact normal with σ = {}° (the rebound angle grows {} times as fast as the tilt) leaves {} of the rebounds within {}°",
            crate::math::readable(tilt_std.to_degrees()),
            crate::math::readable(kappa),
            fraction_note,
            MAX_VALID_REBOUND_ANGLE_DEG
        ),
        valid_fraction: fraction,
    }
}
