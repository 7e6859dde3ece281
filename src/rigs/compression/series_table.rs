//! The specimens of a series as a table (one row a granule): the column names with their
//! unit, a units row, and the values in SI or in lab units (mm, µm, N, mJ, N/mm).

use super::result::EndReason;
use super::series::GranuleResult;
use crate::math::Real;

/// One column: SI name and unit, lab name and unit, the factor from SI to lab units.
struct Column {
    si: (&'static str, &'static str),
    lab: (&'static str, &'static str),
    factor: Real,
    value: fn(&GranuleResult) -> Option<Real>,
}

const fn col(
    si: (&'static str, &'static str),
    lab: (&'static str, &'static str),
    factor: Real,
    value: fn(&GranuleResult) -> Option<Real>,
) -> Column {
    Column { si, lab, factor, value }
}

const COLUMNS: &[Column] = &[
    col(("diameter_m", "m"), ("diameter_mm", "mm"), 1e3, |g| Some(g.diameter_m)),
    col(("max_force_n", "N"), ("max_force_n", "N"), 1.0, |g| Some(g.max_force_n)),
    col(("breakage_force_n", "N"), ("breakage_force_n", "N"), 1.0, |g| {
        g.breakage_force_n
    }),
    col(
        ("breakage_displacement_m", "m"),
        ("breakage_displacement_um", "µm"),
        1e6,
        |g| g.breakage_displacement_m,
    ),
    col(("yield_force_n", "N"), ("yield_force_n", "N"), 1.0, |g| g.yield_force_n),
    col(
        ("yield_displacement_m", "m"),
        ("yield_displacement_um", "µm"),
        1e6,
        |g| g.yield_displacement_m,
    ),
    col(("work_to_breakage_j", "J"), ("work_to_breakage_mj", "mJ"), 1e3, |g| {
        g.work_to_breakage_j
    }),
    col(
        ("elastic_stiffness_n_per_m", "N/m"),
        ("elastic_stiffness_n_per_mm", "N/mm"),
        1e-3,
        |g| g.elastic_stiffness_n_per_m,
    ),
    col(
        ("elastic_plastic_stiffness_n_per_m", "N/m"),
        ("elastic_plastic_stiffness_n_per_mm", "N/mm"),
        1e-3,
        |g| g.elastic_plastic_stiffness_n_per_m,
    ),
    col(
        ("area_coefficient_at_breakage", "1"),
        ("area_coefficient_at_breakage", "1"),
        1.0,
        |g| g.area_coefficient_at_breakage,
    ),
    col(
        ("breakage_contact_diameter_m", "m"),
        ("breakage_contact_diameter_um", "µm"),
        1e6,
        |g| g.breakage_contact_diameter_m,
    ),
    col(
        ("first_cycle_equivalent_restitution", "1"),
        ("first_cycle_equivalent_restitution", "1"),
        1.0,
        |g| g.first_cycle_equivalent_restitution,
    ),
    col(
        ("first_cycle_plastic_displacement_m", "m"),
        ("first_cycle_plastic_displacement_um", "µm"),
        1e6,
        |g| g.first_cycle_plastic_displacement_m,
    ),
];

/// The table of a series: header, units row and one row a granule (an empty cell where
/// the granule has no value, e.g. no breakage). `lab`: mm, µm, N, mJ and N/mm.
pub fn series_table(granules: &[GranuleResult], lab: bool) -> Vec<Vec<String>> {
    let pick = |c: &Column| if lab { c.lab } else { c.si };
    let mut header = vec!["index".to_string(), "end_reason".to_string()];
    header.extend(COLUMNS.iter().map(|c| pick(c).0.to_string()));
    let mut units = vec!["1".to_string(), String::new()];
    units.extend(COLUMNS.iter().map(|c| pick(c).1.to_string()));
    let mut out = vec![header, units];
    for g in granules {
        let reason = match g.end_reason {
            EndReason::ProgramComplete => "program_complete",
            EndReason::BreakDetected => "break_detected",
            EndReason::PositionLimit => "position_limit",
            EndReason::Aborted => "aborted",
        };
        let mut row = vec![g.index.to_string(), reason.to_string()];
        row.extend(COLUMNS.iter().map(|c| {
            let scale = if lab { c.factor } else { 1.0 };
            (c.value)(g).map_or(String::new(), |v| (v * scale).to_string())
        }));
        out.push(row);
    }
    out
}

/// `units` of a series: `si` (default) or `lab`, which only its CSV takes; the refusal in
/// words otherwise.
pub fn lab_units(units: Option<&str>, csv: bool) -> Result<bool, String> {
    match units {
        None | Some("si") => Ok(false),
        Some("lab") if csv => Ok(true),
        Some("lab") => Err(
            "lab units (mm, µm, N, mJ, N/mm) apply to the CSV of the specimens (Accept: text/csv); the JSON is in SI units"
                .into(),
        ),
        Some(other) => Err(crate::spelling::respelled(other, ["si", "lab"])
            .unwrap_or_else(|| format!("{other:?} is not a unit system: si or lab"))),
    }
}

/// A table as CSV text.
pub fn table_csv(rows: &[Vec<String>]) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        let _ = w.write_record(r);
    }
    w.into_inner().unwrap_or_default()
}
