//! What a compression test returns: the recorded curve, the events, one row per cycle
//! and the summary of the specimen (after testXpert's results tables).

use crate::math::Real;
use serde::Serialize;

/// Why the test ended.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EndReason {
    /// Every step ran to its criterion.
    ProgramComplete,
    /// The machine detected breakage (a drop from the peak).
    BreakDetected,
    /// The punch reached the largest displacement of the rig (half the diameter).
    PositionLimit,
    /// Stopped for another reason (`end_detail` says which).
    Aborted,
}

/// The recorded curve at the sampling rate (and at each step's end criterion).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Curve {
    /// Time since the trigger, s.
    pub time_s: Vec<Real>,
    /// Punch displacement (granule, both contacts, and frame), m.
    pub displacement_m: Vec<Real>,
    /// Force as the sensor reads it, N.
    pub force_n: Vec<Real>,
}

/// Kinds of events.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    /// The model's yield point (Eq. 27 in total displacement) was passed.
    Yield,
    /// The punch reversed.
    Reversal,
    /// The force returned to zero.
    Unloaded,
    /// A hold began.
    HoldStart,
    /// A hold ended.
    HoldEnd,
    /// The granule was turned (a fresh contact).
    Rotated,
    /// The granule broke (the model's breakage point).
    Break,
    /// The machine detected the breakage.
    BreakDetected,
}

/// One event.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Event {
    /// Kind.
    #[serde(rename = "type")]
    pub kind: EventKind,
    /// Time, s.
    pub time_s: Real,
    /// Granule displacement (both contacts), m.
    pub displacement_m: Real,
    /// True force, N.
    pub force_n: Real,
    /// Indices of the program step, outermost first.
    pub step_index: Vec<usize>,
}

/// One load–unload cycle.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct CycleRow {
    /// 1-based.
    pub index: u32,
    /// Largest force, N.
    pub max_force_n: Real,
    /// Largest granule displacement, m.
    pub max_displacement_m: Real,
    /// Diameter of each contact at the largest displacement (the law's loading geometry,
    /// Eq. 34 for the plastic law); `None` for laws without a contact geometry, m.
    pub max_contact_diameter_m: Option<Real>,
    /// Work done on the granule while loading, J.
    pub loading_work_j: Real,
    /// Work returned while unloading, J.
    pub elastic_work_j: Real,
    /// Their difference, J.
    pub dissipated_work_j: Real,
    /// Eq. (61): e_eq = √(W_el/W_L).
    pub equivalent_restitution: Real,
    /// Permanent displacement added in this cycle, m.
    pub plastic_displacement_m: Real,
    /// Permanent displacement after it, m.
    pub accumulated_plastic_displacement_m: Real,
    /// Eqs. 55/60: the elastic stiffness at the start of a hardening reload (cycle z ≥ 2 at
    /// an amplitude), ¼E*√(d Σ_{i<z} s_pl,i) for the Hertz-type laws, N/m; `None` for a
    /// first cycle.
    pub reload_stiffness_n_per_m: Option<Real>,
}

/// The specimen's summary.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Summary {
    /// Largest force read, N.
    pub max_force_n: Real,
    /// Yield force of the model's yield point, N.
    pub yield_force_n: Option<Real>,
    /// Yield displacement (total), m.
    pub yield_displacement_m: Option<Real>,
    /// Breakage force, N.
    pub breakage_force_n: Option<Real>,
    /// Granule displacement at breakage, m.
    pub breakage_displacement_m: Option<Real>,
    /// Diameter of each contact at breakage (Table 4's 2r_k,pl), m.
    pub breakage_contact_diameter_m: Option<Real>,
    /// Diameter of each contact at the largest displacement of the test, m.
    pub max_contact_diameter_m: Option<Real>,
    /// Work to breakage, J.
    pub work_to_breakage_j: Option<Real>,
}

/// The result of one test.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CompressionResult {
    /// Why it ended.
    pub end_reason: EndReason,
    /// The end reason in words, with its numbers.
    pub end_detail: String,
    /// The curve.
    pub curve: Curve,
    /// The events.
    pub events: Vec<Event>,
    /// One row per cycle.
    pub cycles: Vec<CycleRow>,
    /// The summary.
    pub summary: Summary,
    /// How the result may be wrong, in words (empty: nothing to say).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
    /// Samples recorded.
    #[serde(skip)]
    pub samples: u64,
    /// Wall time, s.
    #[serde(skip)]
    pub wall_time_s: Real,
}
