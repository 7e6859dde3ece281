//! The thin API: the route files below only deserialize, convert to a spec of the core,
//! submit to the pool, serialize and map errors. They hold no physics and no physical
//! defaults — no numeric literal other than 0 and 1 (indices, empty defaults) and the
//! HTTP status codes, outside named limits (`const`) — and no function over 60 lines. Limits and defaults live in the
//! core (`impact::spec`, `rigs::compression::spec`, `materials::granule`).
//!
//! Not yet thin, so not listed: the drop routes (`drop*.rs`, being moved into
//! `rigs::drop::plan`), the DEM export (`dem_export.rs`, moving into `dem::plan`), the
//! compression analysis and fit (`compression/analysis.rs`, `compression_fit.rs`, their
//! own rework), `work_precision.rs`, the film and upload plumbing (byte and frame limits
//! of the transport) and `materials.rs`, which still writes the library's own serde form.

use std::fs;

/// The files made thin.
const THIN: [&str; 8] = [
    "src/api/impact.rs",
    "src/api/impact_request.rs",
    "src/api/compression/mod.rs",
    "src/api/compression/request.rs",
    "src/api/compression/test.rs",
    "src/api/compression/series.rs",
    "src/api/compression/view.rs",
    "src/api/models.rs",
];

/// Literals allowed anywhere: nothing, one, and the HTTP status codes.
fn allowed(literal: &str) -> bool {
    let plain = literal
        .trim_end_matches("usize")
        .trim_end_matches("u32")
        .trim_end_matches("u16");
    matches!(plain, "0" | "1" | "0.0" | "1.0")
        || plain
            .parse::<u16>()
            .is_ok_and(|code| (100..=599).contains(&code) && plain.len() == 3)
}

/// The code of a file with comments, strings and character literals blanked out.
fn code_only(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c == '/' && chars.get(i + 1) == Some(&'/') {
            while i < chars.len() && chars[i] != '\n' {
                i += 1;
            }
            continue;
        }
        if c == '"' {
            i += 1;
            while i < chars.len() && chars[i] != '"' {
                i += if chars[i] == '\\' { 2 } else { 1 };
            }
            out.push_str("\"\"");
            i += 1;
            continue;
        }
        if c == '\'' && chars.get(i + 2) == Some(&'\'') {
            out.push_str("' '");
            i += 3;
            continue;
        }
        out.push(c);
        i += 1;
    }
    out
}

/// Every numeric literal of a line of code (a token that starts with a digit and is not
/// part of a name).
fn literals(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let chars: Vec<char> = line.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let starts = chars[i].is_ascii_digit() && (i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_'));
        if !starts {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < chars.len()
            && (chars[j].is_alphanumeric()
                || chars[j] == '_'
                || (chars[j] == '.' && chars.get(j + 1).is_some_and(|c| c.is_ascii_digit()))
                || ((chars[j] == '-' || chars[j] == '+') && matches!(chars[j - 1], 'e' | 'E')))
        {
            j += 1;
        }
        out.push(chars[i..j].iter().collect::<String>().replace('_', ""));
        i = j;
    }
    out
}

#[test]
fn thin_route_files_hold_no_numbers_but_limits_codes_zero_and_one() {
    let mut found = Vec::new();
    for file in THIN {
        let text = fs::read_to_string(file).unwrap_or_else(|e| panic!("{file}: {e}"));
        for (n, line) in code_only(&text).lines().enumerate() {
            // a named limit is what the rule asks for
            if line.trim_start().starts_with("pub const ") || line.trim_start().starts_with("const ") {
                continue;
            }
            for lit in literals(line).into_iter().filter(|l| !allowed(l)) {
                found.push(format!("{file}:{}: {lit}", n + 1));
            }
        }
    }
    assert!(
        found.is_empty(),
        "numeric literals in thin API files:\n{}",
        found.join("\n")
    );
}

/// The length in lines of every function of a file's code, by brace depth.
fn function_lengths(code: &str) -> Vec<(usize, usize)> {
    let lines: Vec<&str> = code.lines().collect();
    let mut out = Vec::new();
    for (start, line) in lines.iter().enumerate() {
        let t = line.trim_start();
        let is_fn = ["fn ", "pub fn ", "async fn ", "pub async fn ", "pub(crate) fn "]
            .iter()
            .any(|p| t.starts_with(p));
        if !is_fn || t.ends_with(';') {
            continue;
        }
        let mut depth = 0i32;
        let mut opened = false;
        for (k, l) in lines.iter().enumerate().skip(start) {
            for c in l.chars() {
                match c {
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => depth -= 1,
                    _ => {}
                }
            }
            if opened && depth == 0 {
                out.push((start + 1, k - start + 1));
                break;
            }
        }
    }
    out
}

#[test]
fn no_function_of_a_thin_route_file_is_over_60_lines() {
    let mut long = Vec::new();
    for file in THIN {
        let text = fs::read_to_string(file).unwrap_or_else(|e| panic!("{file}: {e}"));
        for (line, len) in function_lengths(&code_only(&text)) {
            if len > 60 {
                long.push(format!("{file}:{line}: {len} lines"));
            }
        }
    }
    assert!(long.is_empty(), "functions over 60 lines:\n{}", long.join("\n"));
}

#[test]
fn the_scanners_find_what_they_look_for() {
    // a test that cannot fail is a defect: the scanners on code that breaks both rules
    let code = code_only("let x = 0.857; // 0.25\nlet s = \"1e-3\"; let c = 'a'; let v = y2 + 2.0e-5 + 404;");
    let lits: Vec<String> = code.lines().flat_map(literals).collect();
    assert_eq!(lits, ["0.857", "2.0e-5", "404"]);
    assert!(!allowed("0.857") && !allowed("2.0e-5") && allowed("404") && allowed("0"));
    let long = format!("fn f() {{\n{}}}\n", "    x;\n".repeat(61));
    assert_eq!(function_lengths(&long), [(1, 63)]);
}
