//! Prints the OpenAPI schemas of the law object (from the core's law table) as YAML, to
//! paste into openapi.yaml under components/schemas (a test checks they agree):
//!     cargo run --bin law_schemas
//! Free texts are quoted, as scripts/check_openapi.py requires of the whole document.
fn main() {
    let schemas = granulab::api::law_schema::law_schemas();
    let yaml = serde_yaml_ng::to_string(&schemas).expect("yaml");
    for line in yaml.lines() {
        let trimmed = line.trim_start();
        let indent = &line[..line.len() - trimmed.len()];
        match trimmed.strip_prefix("title: ") {
            Some(t) if !t.starts_with(['\'', '"']) => println!("{indent}title: {t:?}"),
            _ => println!("{line}"),
        }
    }
}
