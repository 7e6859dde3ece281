//! The rows of the report: each a number of the paper, the request that computes it, the
//! tolerance and the status expected, stated here before anything is computed.

use serde_json::Value;

mod analysis;
mod closed_forms;
mod cyclic;
mod drop_text;
mod figures;
mod table1;
mod table2;
mod table3;
mod table3_more;
mod table4;
mod table5;
mod table6;
mod table7;
mod text;

use analysis::{table3_analysis, yield_pressure_routes};
use closed_forms::closed_forms;
use cyclic::cyclic_rows;
use drop_text::{heights, oblique};
use figures::figures;
use table1::table1;
use table2::table2;
use table3::{table3, table3_at_breakage};
use table3_more::table3_more;
use table4::{breakage_strength, table4, table4_pressure};
use table5::table5;
use table6::{table6, table6_fitted};
use table7::table7;
use text::text_checks;

/// What kind of claim a row makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Class {
    /// A paper number computed from other paper data.
    Prediction,
    /// A round trip through a value fitted to the paper's number (it says so; a fitted one
    /// cannot fail).
    Calibration,
    /// True by construction, or an input read back.
    Identity,
    /// The paper against itself or against arithmetic.
    PaperCheck,
}

impl Class {
    /// The wire name.
    pub fn name(self) -> &'static str {
        match self {
            Class::Prediction => "prediction",
            Class::Calibration => "calibration",
            Class::Identity => "identity",
            Class::PaperCheck => "paper_check",
        }
    }
}

/// How a row's status is decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect {
    /// By the tolerance: `reproduced` within it, else `not_reproduced` (the note says why).
    Tolerance,
    /// `paper_inconsistent`: the paper contradicts itself or arithmetic (the note shows both
    /// sides).
    PaperInconsistent,
    /// `not_reproducible`: the paper does not publish an input (the note names it).
    NotReproducible,
}

/// A prediction judged by its tolerance.
pub const PREDICTION: (Class, Expect) = (Class::Prediction, Expect::Tolerance);
/// A prediction whose inputs the paper does not publish.
pub const UNPUBLISHED: (Class, Expect) = (Class::Prediction, Expect::NotReproducible);
/// A calibration round trip.
pub const CALIBRATION: (Class, Expect) = (Class::Calibration, Expect::Tolerance);
/// An identity or an input read back.
pub const IDENTITY: (Class, Expect) = (Class::Identity, Expect::Tolerance);
/// The paper against itself, judged by the tolerance.
pub const CHECK: (Class, Expect) = (Class::PaperCheck, Expect::Tolerance);
/// The paper against itself, where it contradicts itself.
pub const INCONSISTENT: (Class, Expect) = (Class::PaperCheck, Expect::PaperInconsistent);

/// Half a unit of the last printed digit of `x` printed with `decimals` decimals, relative
/// to `x` (6 significant digits, so that the report's JSON reads back to the same number):
/// the tolerance of a number the paper gives without a ±.
pub fn printed(x: f64, decimals: i32) -> f64 {
    super::sig6(0.5 * 10f64.powi(-decimals) / x.abs())
}

/// The paper's ± relative to its value.
pub fn pm(x: f64, plus_minus: f64) -> f64 {
    super::sig6(plus_minus / x.abs())
}

/// A row before computing.
pub struct RowSpec {
    /// Stable id.
    pub id: String,
    /// Section of the report.
    pub section: &'static str,
    /// Where in the paper.
    pub source: &'static str,
    /// What.
    pub quantity: String,
    /// Unit.
    pub unit: &'static str,
    /// As printed.
    pub paper: f64,
    /// Relative tolerance, from the paper's printed precision or its ±.
    pub tolerance: f64,
    /// The kind of claim.
    pub class: Class,
    /// How the status is decided.
    pub expect: Expect,
    /// Why: a sentence that stands on its own.
    pub note: &'static str,
    /// `GET` or `POST`.
    pub method: &'static str,
    /// Route.
    pub route: String,
    /// Body (POST).
    pub body: Value,
    /// JSON pointer of the value in the answer.
    pub pointer: String,
    /// From the value read (and the whole answer) to the paper's quantity and unit.
    pub transform: fn(f64, &Value) -> f64,
    /// The figure of docs/figures/ drawn for this row, if any.
    pub figure: Option<&'static str>,
    /// The paper's printed precision (relative), for a row judged at another tolerance
    /// stated before computing: the note then gives the deviation at the printed precision too.
    pub printed_precision: Option<f64>,
}

impl RowSpec {
    /// The same row, judged at its own tolerance, its note also stating the deviation at the
    /// paper's printed precision `p` (relative).
    pub fn with_printed_precision(mut self, p: f64) -> Self {
        self.printed_precision = Some(p);
        self
    }

    /// The same row, linked to a figure of docs/figures/.
    pub fn with_figure(mut self, file: &'static str) -> Self {
        self.figure = Some(file);
        self
    }
}

pub fn same(v: f64, _: &Value) -> f64 {
    v
}
pub fn milli(v: f64, _: &Value) -> f64 {
    v * 1e3
}
pub fn micro(v: f64, _: &Value) -> f64 {
    v * 1e6
}

#[allow(clippy::too_many_arguments)]
pub fn row(
    id: &str,
    section: &'static str,
    source: &'static str,
    quantity: &str,
    unit: &'static str,
    paper: f64,
    tolerance: f64,
    (class, expect): (Class, Expect),
    note: &'static str,
    (method, route, body, pointer): (&'static str, &str, Value, &str),
    transform: fn(f64, &Value) -> f64,
) -> RowSpec {
    RowSpec {
        // row ids are kebab-case slugs (like the routes), built from snake_case preset ids
        id: id.replace('_', "-"),
        section,
        source,
        quantity: quantity.into(),
        unit,
        paper,
        tolerance,
        class,
        expect,
        note,
        method,
        route: route.into(),
        body,
        pointer: pointer.into(),
        transform,
        figure: None,
        printed_precision: None,
    }
}

pub const PRESETS: [(&str, &str); 4] = [
    ("gamma_alumina", "γ-Al₂O₃"),
    ("zeolite_4a", "zeolite 4A"),
    ("zeolite_13x", "zeolite 13X"),
    ("sodium_benzoate_coarse", "sodium benzoate"),
];

/// Every row, in the report's order.
pub fn rows() -> Vec<RowSpec> {
    let mut out = table2();
    out.extend(table3());
    out.extend(table3_at_breakage());
    out.extend(table3_more());
    out.extend(table3_analysis());
    out.extend(yield_pressure_routes());
    out.extend(table4());
    out.extend(breakage_strength());
    out.extend(table4_pressure());
    out.extend(table5());
    out.extend(table6());
    out.extend(table6_fitted());
    out.extend(cyclic_rows());
    out.extend(table7());
    out.extend(closed_forms());
    out.extend(table1());
    out.extend(text_checks());
    out.extend(figures());
    out.extend(heights());
    out.extend(oblique());
    out
}
