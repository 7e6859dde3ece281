//! The OpenAPI schemas of the `law` object, derived from the core's law table; a test
//! checks that openapi.yaml holds exactly these.

use crate::contact::law_table::{LAWS, LawEntry, ParamKind};
use serde_json::{Map, Value, json};

/// The schema name of one law (`LawHertz`, `LawElasticPlastic`, …).
pub fn schema_name(l: &LawEntry) -> String {
    let mut name = String::from("Law");
    for part in l.name.split('_') {
        let mut c = part.chars();
        if let Some(f) = c.next() {
            name.push(f.to_ascii_uppercase());
            name.extend(c);
        }
    }
    name
}

/// The schema of one law.
pub fn law_schema(l: &LawEntry) -> Value {
    let mut props = Map::new();
    props.insert("type".into(), json!({"const": l.name}));
    for p in l.params {
        let unit = if p.unit.is_empty() || p.unit == "1" {
            String::new()
        } else {
            format!(", {}", p.unit)
        };
        let description = format!("{}{unit}; default: {}", p.description, p.default);
        let v = match p.kind {
            ParamKind::Number {
                min,
                max,
                min_open,
                max_open,
            } => {
                let mut v = json!({"type": "number", "description": description});
                v[if min_open { "exclusiveMinimum" } else { "minimum" }] = json!(min);
                v[if max_open { "exclusiveMaximum" } else { "maximum" }] = json!(max);
                v
            }
            ParamKind::Choice(values) => json!({"type": "string", "enum": values, "description": description}),
        };
        props.insert(p.name.into(), v);
    }
    json!({
        "type": "object",
        "title": l.title,
        "description": format!("{}. Equations: {}. Validity: {}.", l.title, l.equations, l.validity),
        "additionalProperties": false,
        "required": ["type"],
        "properties": props,
    })
}

/// `Law` and every `Law…` schema, keyed by name.
pub fn law_schemas() -> Map<String, Value> {
    let mut m = Map::new();
    let refs: Vec<Value> = LAWS
        .iter()
        .map(|l| json!({"$ref": format!("#/components/schemas/{}", schema_name(l))}))
        .collect();
    m.insert(
        "Law".into(),
        json!({
            "description": "A normal force law: `type` and that law's parameters (SI). Elastic constants are the granule's own (E1, ν1) and default to the preset's; the engine combines them with the target by Eq. (4). Generated from the core's law table (GET /api/v1/models lists the same); other fields are refused, every problem reported at once.",
            "oneOf": refs,
        }),
    );
    for l in LAWS {
        m.insert(schema_name(l), law_schema(l));
    }
    m
}
