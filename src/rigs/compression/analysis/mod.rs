//! Analysis of a compression curve (a user's measured one or a simulated one), as the lab
//! does it, built to survive measured data: the frame's stated compliance taken out, the
//! contact point and the force baseline found ([`first_loading`]), E1 from Hertz (Eq. 10)
//! and the yield point fitted together with the elastic-plastic branch (Eqs. 25/32, p_F of
//! Eq. 26), the window from the detected yield; p_F by Eq. 26 and route B, the stiffnesses
//! of Table 3 ([`stiffness`]), the cycles separated with a hysteresis above the noise
//! ([`reversals`]), their works, e_eq, residual displacement and k_U ([`cycles`],
//! [`unloading`]), α and s_pl,1 of Eq. 57, and breakage as a fall during loading
//! ([`breakage`]). Every fitted value carries its standard error (sandwich covariance of
//! the least squares, [`lm`]).

pub mod breakage;
pub mod csv_reading;
pub mod cycles;
pub mod first_loading;
pub mod lm;
pub mod noise;
pub mod report;
pub mod reversals;
pub mod stiffness;
pub mod units;
pub mod unloading;

pub use cycles::AnalysedCycle;
pub use report::Analysis;

use crate::math::Real;
use serde::Serialize;

/// A value with its uncertainty.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Fitted {
    /// The value.
    pub value: Real,
    /// Its standard error.
    pub uncertainty: Real,
}

/// A contact needs the first loading's force to rise this many noise standard deviations
/// above its baseline.
pub const CONTACT_SIGMAS: Real = 20.0;

/// The largest relative standard error of E1 the analysis answers with.
pub const MAX_RELATIVE_E1_ERROR: Real = 0.3;

/// Why a curve cannot be analysed.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalysisError {
    /// The field (`curve`, `diameter_m`, …).
    pub field: &'static str,
    /// What is wrong.
    pub message: String,
}

/// The granule and the machine of a curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// Granule diameter, m.
    pub diameter: Real,
    /// ν1.
    pub poisson_ratio: Real,
    /// (1 − ν2²)/E2 of the plates, 1/Pa (0: rigid).
    pub plate_compliance: Real,
    /// The frame's compliance in series, m/N (its deflection C·F is taken out).
    pub frame_compliance: Real,
}

/// Analyse displacements (m, total of both contacts; any zero) and forces (N; any
/// baseline) of a granule in `setup`.
pub fn analyse(s: &[Real], f: &[Real], setup: &Setup) -> Result<Analysis, AnalysisError> {
    let err = |message: String| AnalysisError {
        field: "curve",
        message,
    };
    if s.len() != f.len() {
        return Err(err("displacement and force must have the same number of samples".into()));
    }
    if s.len() < 10 {
        return Err(err(format!("{} samples; the analysis needs at least 10", s.len())));
    }
    if s.iter().chain(f).any(|v| !v.is_finite()) {
        return Err(err("holds a number that is not finite".into()));
    }
    let s: Vec<Real> = s.iter().zip(f).map(|(a, b)| a - setup.frame_compliance * b).collect();
    report::build(&s, f, setup).map_err(err)
}
