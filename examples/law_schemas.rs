//! Prints the OpenAPI schemas of the law object (from the core's law table) as YAML, to
//! paste into openapi.yaml under components/schemas (a test checks they agree):
//!     cargo run --example law_schemas
fn main() {
    let schemas = granulab::api::law_schema::law_schemas();
    print!("{}", serde_yaml_ng::to_string(&schemas).expect("yaml"));
}
