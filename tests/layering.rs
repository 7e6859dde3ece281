//! The layering of the crate, read from the `use` lines and `crate::`/`super::` paths of
//! every file under `src/`:
//!
//! * nothing imports `api/` except `reproduction/` (which runs its rows through the router),
//!   `bin/`, `main.rs` and `lib.rs`;
//! * the core (`contact/`, `closed_form/`, `numerics/`, `materials/`) imports nothing from
//!   `impact/`, `rigs/`, `dem/`, `api/` or `serve/`;
//! * `impact/` imports nothing from `rigs/` (the impact engine does not need the drop rig);
//! * no import cycles between the files of one folder (a file and its siblings, a sibling
//!   folder counting as one node), but the one of [`ALLOWED_CYCLES`], with its reason;
//! * `src/api/` does not grow: at most [`API_LINES_LIMIT`] lines today (7.8k), on the way to
//!   the target of 3k lines of a thin API (deserialize, convert to a spec, submit, serialize,
//!   map errors).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Lines of `src/api/` allowed today; lower it as the API thins (target: 3000).
/// (7.6k when the test was written; 7.7k after the analysis of raw CSV curves, the film's
/// frame-time and mask fields and the reproduction row route landed beside the first specs;
/// 7.8k after the DEM export's granule–granule contacts, the compression programs' dry run
/// and the typed split of the series, sweep, frames and DEM bodies: the API grew by 66 lines
/// with them, the drop and DEM requests are still to move into their planners, issue 19.)
const API_LINES_LIMIT: usize = 7_800;

/// The one cycle allowed, with its reason: the reproduction report is a client of the API
/// (it sends each row's request through the router), and the API serves one row recomputed
/// (`GET /api/v1/reproduction/rows/{id}`, `api/reproduction_row.rs`). Breaking it needs the
/// row route registered from outside `api/` (e.g. by `main.rs` and the tests' app).
const ALLOWED_CYCLES: &[&[&str]] = &[&["api", "reproduction"]];

/// A module path of the crate, e.g. `impact/engine` for src/impact/engine.rs and `impact`
/// for src/impact/mod.rs.
type Module = String;

struct Crate {
    /// Module → its source without comments.
    sources: BTreeMap<Module, String>,
}

fn strip_comments(src: &str) -> String {
    src.lines()
        .map(|l| match l.find("//") {
            Some(i) if !l[..i].contains('"') => &l[..i],
            _ => l,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn module_of(rel: &Path) -> Module {
    let s = rel.with_extension("").to_string_lossy().replace('\\', "/");
    s.strip_suffix("/mod").map(str::to_string).unwrap_or(s)
}

fn read_crate() -> Crate {
    fn walk(dir: &Path, root: &Path, out: &mut BTreeMap<Module, String>) {
        for e in std::fs::read_dir(dir).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(&p, root, out);
            } else if p.extension().is_some_and(|x| x == "rs") {
                let src = std::fs::read_to_string(&p).unwrap();
                out.insert(module_of(p.strip_prefix(root).unwrap()), strip_comments(&src));
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut sources = BTreeMap::new();
    walk(&root, &root, &mut sources);
    Crate { sources }
}

/// Every path of a file that starts at `crate`, `super` or `self`, with the names of a
/// `{…}` group appended one by one: `use super::{a, b::C}` gives `super::a`, `super::b::C`.
fn paths(src: &str) -> Vec<String> {
    let mut out = Vec::new();
    let bytes = src.as_bytes();
    let is_ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut i = 0;
    while i < bytes.len() {
        if !src.is_char_boundary(i) {
            i += 1;
            continue;
        }
        let rest = &src[i..];
        let starts = ["crate::", "super::", "self::"].iter().any(|k| rest.starts_with(k));
        if !starts || (i > 0 && (is_ident(bytes[i - 1]) || bytes[i - 1] == b':')) {
            i += 1;
            continue;
        }
        let mut j = i;
        while j < bytes.len() && (is_ident(bytes[j]) || bytes[j] == b':') {
            j += 1;
        }
        let head = src[i..j].trim_end_matches(':').to_string();
        if src[j..].starts_with('{') {
            let end = src[j..].find('}').map_or(src.len(), |k| j + k);
            for item in src[j + 1..end].split(',') {
                let item = item.split(" as ").next().unwrap().trim().trim_start_matches('{');
                if !item.is_empty() && item != "self" {
                    out.push(format!("{head}::{item}"));
                }
            }
            out.push(head);
            i = end;
        } else {
            out.push(head);
            i = j;
        }
    }
    out
}

impl Crate {
    /// The module a path names (its longest prefix that is a module), followed through a
    /// `pub use child::Item` re-export of that module.
    fn resolve(&self, from: &str, path: &str) -> Option<Module> {
        let mut parts: Vec<&str> = path.split("::").collect();
        let mut base: Vec<&str> = Vec::new();
        match parts[0] {
            "crate" => {
                parts.remove(0);
            }
            "self" | "super" => {
                base = from.split('/').collect();
                while let Some(&p) = parts.first() {
                    match p {
                        "super" => {
                            base.pop();
                        }
                        "self" => {}
                        _ => break,
                    }
                    parts.remove(0);
                }
            }
            _ => return None,
        }
        for n in (0..=parts.len()).rev() {
            let m: Vec<&str> = base.iter().chain(&parts[..n]).copied().collect();
            let m = m.join("/");
            if self.sources.contains_key(&m) {
                let item = parts.get(n).copied();
                return Some(item.and_then(|it| self.reexported(&m, it)).unwrap_or(m));
            }
        }
        None
    }

    /// The child module of `m` that `m` re-exports `item` from (`pub use child::item`).
    fn reexported(&self, m: &str, item: &str) -> Option<Module> {
        let src = &self.sources[m];
        src.split(';').find_map(|stmt| {
            let stmt = stmt.trim();
            let rest = stmt.strip_prefix("pub use ")?;
            let rest = rest.strip_prefix("self::").unwrap_or(rest);
            let (child, names) = rest.split_once("::")?;
            let child_module = format!("{m}/{child}");
            if !self.sources.contains_key(&child_module) {
                return None;
            }
            let names = names.trim_start_matches('{').trim_end_matches('}');
            names
                .split(',')
                .any(|n| n.split(" as ").last().unwrap().trim() == item)
                .then_some(child_module)
        })
    }

    /// Module → the modules it imports (itself excluded).
    fn imports(&self) -> BTreeMap<Module, BTreeSet<Module>> {
        self.sources
            .iter()
            .map(|(m, src)| {
                let to = paths(src)
                    .iter()
                    .filter_map(|p| self.resolve(m, p))
                    .filter(|t| t != m)
                    .collect();
                (m.clone(), to)
            })
            .collect()
    }
}

fn top(m: &str) -> &str {
    m.split('/').next().unwrap()
}

/// Every (importer, imported) pair where the importer's top folder is in `from` and the
/// imported module's in `to`.
fn crossings(from: &[&str], to: &[&str]) -> Vec<(Module, Module)> {
    let graph = read_crate().imports();
    let mut out = Vec::new();
    for (m, ts) in &graph {
        if !from.contains(&top(m)) {
            continue;
        }
        for t in ts {
            if to.contains(&top(t)) {
                out.push((m.clone(), t.clone()));
            }
        }
    }
    out
}

#[test]
fn only_the_reproduction_report_and_the_binaries_import_the_api() {
    let graph = read_crate().imports();
    let allowed = |m: &str| m == "main" || m == "lib" || ["api", "reproduction", "bin"].contains(&top(m));
    let bad: Vec<_> = graph
        .iter()
        .filter(|(m, _)| !allowed(m))
        .flat_map(|(m, ts)| {
            ts.iter()
                .filter(|t| top(t) == "api")
                .map(move |t| (m.clone(), t.clone()))
        })
        .collect();
    assert!(bad.is_empty(), "imports of api/ from below it: {bad:#?}");
    // the test reads the imports it claims to read
    assert!(
        graph["reproduction"].iter().any(|t| t == "api"),
        "{:?}",
        graph["reproduction"]
    );
}

#[test]
fn the_core_imports_no_instrument_and_no_service() {
    let core = ["contact", "closed_form", "numerics", "materials"];
    let bad = crossings(&core, &["impact", "rigs", "dem", "api", "serve"]);
    assert!(bad.is_empty(), "the core imports upwards: {bad:#?}");
    // and it does import itself, so the check reads something
    assert!(!crossings(&["materials"], &["contact"]).is_empty());
}

#[test]
fn the_impact_engine_does_not_import_the_rigs() {
    let bad = crossings(&["impact"], &["rigs"]);
    assert!(bad.is_empty(), "impact/ imports rigs/: {bad:#?}");
    assert!(
        !crossings(&["rigs"], &["impact"]).is_empty(),
        "the rigs drive the engine"
    );
}

/// The node of `m` within `folder`: the sibling file or folder it belongs to, if any.
fn node_in(folder: &str, m: &str) -> Option<Module> {
    let rest = if folder.is_empty() {
        m
    } else {
        m.strip_prefix(folder)?.strip_prefix('/')?
    };
    let first = rest.split('/').next().filter(|s| !s.is_empty())?;
    Some(if folder.is_empty() {
        first.to_string()
    } else {
        format!("{folder}/{first}")
    })
}

/// Cycles among the nodes of one folder (strongly connected components of more than one
/// node), each sorted.
fn cycles_in(folder: &str, graph: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<Vec<Module>> {
    let mut edges: BTreeMap<Module, BTreeSet<Module>> = BTreeMap::new();
    for (m, ts) in graph {
        let Some(a) = node_in(folder, m) else { continue };
        if a == folder {
            continue;
        }
        let entry = edges.entry(a.clone()).or_default();
        for t in ts {
            if let Some(b) = node_in(folder, t).filter(|b| *b != a && b != folder) {
                entry.insert(b);
            }
        }
    }
    // a node is on a cycle with every node it reaches that reaches it back
    let reach = |from: &Module| -> BTreeSet<Module> {
        let mut seen = BTreeSet::new();
        let mut stack = vec![from.clone()];
        while let Some(x) = stack.pop() {
            for y in edges.get(&x).into_iter().flatten() {
                if seen.insert(y.clone()) {
                    stack.push(y.clone());
                }
            }
        }
        seen
    };
    let reached: BTreeMap<_, _> = edges.keys().map(|n| (n.clone(), reach(n))).collect();
    let mut out: BTreeSet<Vec<Module>> = BTreeSet::new();
    for (n, r) in &reached {
        if r.contains(n) {
            let comp: Vec<_> = r.iter().filter(|x| reached[*x].contains(n)).cloned().collect();
            out.insert(comp);
        }
    }
    out.into_iter().collect()
}

#[test]
fn no_import_cycles_between_the_files_of_a_folder() {
    let graph = read_crate().imports();
    let mut folders: BTreeSet<String> = BTreeSet::new();
    for m in graph.keys() {
        folders.insert(m.rsplit_once('/').map_or(String::new(), |(f, _)| f.to_string()));
    }
    let found: Vec<_> = folders
        .iter()
        .flat_map(|f| cycles_in(f, &graph))
        .filter(|c| {
            !ALLOWED_CYCLES
                .iter()
                .any(|a| c.iter().map(String::as_str).eq(a.iter().copied()))
        })
        .collect();
    assert!(found.is_empty(), "import cycles: {found:#?}");
}

#[test]
fn the_cycle_finder_finds_a_cycle() {
    let g: BTreeMap<Module, BTreeSet<Module>> = [
        ("x/a", vec!["x/b"]),
        ("x/b", vec!["x/c/d"]),
        ("x/c/d", vec!["x/a", "y"]),
        ("x/e", vec!["x/a"]),
    ]
    .into_iter()
    .map(|(m, ts)| (m.to_string(), ts.into_iter().map(String::from).collect()))
    .collect();
    assert_eq!(
        cycles_in("x", &g),
        vec![vec!["x/a".to_string(), "x/b".into(), "x/c".into()]]
    );
    assert!(cycles_in("x/c", &g).is_empty());
}

#[test]
fn paths_are_read_from_groups_and_re_exports() {
    let p = paths("use super::{a, b::C as D};\nlet x = crate::numerics::roots::brent(f);");
    assert_eq!(
        p,
        vec!["super::a", "super::b::C", "super", "crate::numerics::roots::brent"]
    );
    let c = read_crate();
    // `numerics::ode::Step` is defined in numerics/ode/step.rs and re-exported by mod.rs
    assert_eq!(
        c.resolve("impact/integration", "crate::numerics::ode::Step").as_deref(),
        Some("numerics/ode/step")
    );
    assert_eq!(
        c.resolve("impact/engine", "super::error::ImpactError").as_deref(),
        Some("impact/error")
    );
}

#[test]
fn the_api_does_not_grow() {
    fn lines(dir: &Path) -> usize {
        std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .map(|p| {
                if p.is_dir() {
                    lines(&p)
                } else {
                    std::fs::read_to_string(&p).map_or(0, |s| s.lines().count())
                }
            })
            .sum()
    }
    let n = lines(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src/api"));
    assert!(n > 1000, "src/api/ read: {n} lines");
    assert!(
        n <= API_LINES_LIMIT,
        "src/api/ has {n} lines, above {API_LINES_LIMIT} (target 3000)"
    );
}
