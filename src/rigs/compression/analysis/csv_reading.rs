//! A testing machine's CSV export read as a curve: a few metadata lines before the header
//! (skipped and kept), `,`, `;` or tab as separator, a decimal comma with `;` or tab, the
//! columns found by name (displacement_m / displacement / deformation / position / travel
//! / s and force_n / force / load / f), their units from the header (`force [kN]`,
//! `displacement_mm`), from a units row under it, or given.

use super::units::{DISPLACEMENT_UNITS, FORCE_UNITS, allowed, factor};
use crate::math::Real;

/// Lines searched for the header.
pub const MAX_METADATA_LINES: usize = 50;

/// A curve read from CSV, in m and N.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CsvCurve {
    /// m.
    pub displacement: Vec<Real>,
    /// N.
    pub force: Vec<Real>,
    /// The lines before the header.
    pub metadata: Vec<String>,
    /// The separator found.
    pub separator: char,
    /// Whether numbers were written with a decimal comma.
    pub decimal_comma: bool,
    /// The units read (displacement, force).
    pub units: (String, String),
}

const DISPLACEMENT_NAMES: [&str; 8] = [
    "displacement",
    "deformation",
    "position",
    "travel",
    "deflection",
    "extension",
    "weg",
    "s",
];
const FORCE_NAMES: [&str; 5] = ["force", "load", "kraft", "standard force", "f"];

/// A header cell split into its name and its unit (from `[..]`, `(..)` or a `_unit`
/// suffix), lower-cased name.
fn name_and_unit(cell: &str) -> (String, Option<String>) {
    let c = cell.trim().trim_matches('"').trim();
    if let Some(i) = c.find(['[', '(']) {
        let unit = c[i + 1..].trim_end_matches([']', ')']).trim().to_string();
        return (c[..i].trim().to_lowercase(), Some(unit));
    }
    if let Some((n, u)) = c.rsplit_once('_')
        && (factor(&DISPLACEMENT_UNITS, u).is_some() || factor(&FORCE_UNITS, u).is_some())
    {
        return (n.trim().to_lowercase(), Some(u.to_string()));
    }
    (c.to_lowercase(), None)
}

fn column(cells: &[(String, Option<String>)], names: &[&str]) -> Option<usize> {
    names.iter().find_map(|n| cells.iter().position(|(c, _)| c == n))
}

fn separator(line: &str) -> char {
    if line.contains(';') {
        ';'
    } else if line.contains('\t') {
        '\t'
    } else {
        ','
    }
}

fn number(cell: &str, comma: bool) -> Option<Real> {
    let c = cell.trim().trim_matches('"').trim();
    let v = if comma { c.replace(',', ".").parse() } else { c.parse() };
    v.ok().filter(|x: &Real| x.is_finite())
}

/// The unit of a column: from the header or the units row, else `given`, else SI; a
/// stated unit that disagrees with the given one is an error.
fn unit_of(
    table: &[(&str, Real)],
    stated: Option<&str>,
    given: Option<&str>,
    what: &str,
) -> Result<(String, Real), String> {
    let name = match (stated, given) {
        (Some(s), Some(g)) if factor(table, s) != factor(table, g) => {
            return Err(format!("the CSV states the {what} in {s:?} but the request says {g:?}"));
        }
        (Some(s), _) => s,
        (None, Some(g)) => g,
        (None, None) => table[0].0,
    };
    factor(table, name)
        .map(|f| (name.to_string(), f))
        .ok_or_else(|| format!("{name:?} is not a {what} unit the analysis knows: {}", allowed(table)))
}

/// Read `text`; `units` are the request's (displacement, force) units for columns that
/// state none.
pub fn read_csv(text: &str, units: (Option<&str>, Option<&str>)) -> Result<CsvCurve, String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut header = None;
    for (i, line) in lines.iter().enumerate().take(MAX_METADATA_LINES + 1) {
        let cells: Vec<_> = line.split(separator(line)).map(name_and_unit).collect();
        if let (Some(a), Some(b)) = (column(&cells, &DISPLACEMENT_NAMES), column(&cells, &FORCE_NAMES)) {
            header = Some((i, cells, a, b));
            break;
        }
    }
    let Some((h, cells, is, iff)) = header else {
        return Err(format!(
            "no header with a displacement and a force column in the first {} lines (names understood: {} and {})",
            MAX_METADATA_LINES + 1,
            DISPLACEMENT_NAMES.join(", "),
            FORCE_NAMES.join(", ")
        ));
    };
    let sep = separator(lines[h]);
    let mut out = CsvCurve {
        metadata: lines[..h].iter().map(|l| l.to_string()).collect(),
        separator: sep,
        ..CsvCurve::default()
    };
    let (mut su, mut fu) = (cells[is].1.clone(), cells[iff].1.clone());
    let mut rows = lines[h + 1..]
        .iter()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .peekable();
    // a units row: the first row whose two cells are not numbers
    if let Some((_, l)) = rows.peek() {
        let c: Vec<&str> = l.split(sep).collect();
        let text = |k: usize| c.get(k).map(|x| x.trim().trim_matches('"').trim().to_string());
        if let (Some(a), Some(b)) = (text(is), text(iff))
            && number(&a, true).is_none()
            && number(&b, true).is_none()
        {
            su = su.or(Some(a).filter(|x| !x.is_empty()));
            fu = fu.or(Some(b).filter(|x| !x.is_empty()));
            rows.next();
        }
    }
    let (sn, sf) = unit_of(&DISPLACEMENT_UNITS, su.as_deref(), units.0, "displacement")?;
    let (fname, ff) = unit_of(&FORCE_UNITS, fu.as_deref(), units.1, "force")?;
    out.units = (sn, fname);
    out.decimal_comma = sep != ',' && rows.clone().take(20).any(|(_, l)| l.contains(','));
    for (n, line) in rows {
        let c: Vec<&str> = line.split(sep).collect();
        match (
            c.get(is).and_then(|x| number(x, out.decimal_comma)),
            c.get(iff).and_then(|x| number(x, out.decimal_comma)),
        ) {
            (Some(a), Some(b)) => {
                out.displacement.push(a * sf);
                out.force.push(b * ff);
            }
            _ => {
                return Err(format!(
                    "line {}: the displacement and force cells must be numbers",
                    h + n + 2
                ));
            }
        }
    }
    Ok(out)
}
