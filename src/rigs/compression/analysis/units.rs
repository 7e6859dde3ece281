//! The units a testing machine writes: displacement in m, mm, µm or nm, force in N, kN,
//! mN or µN, as factors to SI.

use crate::math::Real;

/// The displacement units understood, with their factor to m.
pub const DISPLACEMENT_UNITS: [(&str, Real); 6] = [
    ("m", 1.0),
    ("mm", 1e-3),
    ("µm", 1e-6),
    ("μm", 1e-6),
    ("um", 1e-6),
    ("nm", 1e-9),
];

/// The force units understood, with their factor to N.
pub const FORCE_UNITS: [(&str, Real); 6] = [
    ("N", 1.0),
    ("kN", 1e3),
    ("mN", 1e-3),
    ("µN", 1e-6),
    ("μN", 1e-6),
    ("uN", 1e-6),
];

/// The factor of a unit `name` among `table`: an exact match, or one in another case
/// unless it begins with `M` (mega, not milli).
pub fn factor(table: &[(&str, Real)], name: &str) -> Option<Real> {
    let name = name.trim().trim_matches(|c| matches!(c, '[' | ']' | '(' | ')' | '"'));
    let exact = table.iter().find(|(u, _)| *u == name);
    let loose = || {
        (!name.starts_with('M'))
            .then(|| table.iter().find(|(u, _)| u.eq_ignore_ascii_case(name)))
            .flatten()
    };
    exact.or_else(loose).map(|(_, f)| *f)
}

/// The allowed units of a table, in words.
pub fn allowed(table: &[(&str, Real)]) -> String {
    table
        .iter()
        .map(|(u, _)| *u)
        .filter(|u| !u.starts_with('μ'))
        .collect::<Vec<_>>()
        .join(", ")
}
