//! openapi.yaml as a document: the served JSON is the YAML converted, every schema uses
//! only the keywords of JSON Schema and OpenAPI (a description that a YAML parser split
//! into extra keys fails here), limits are numbers and free texts strings. The YAML 1.1
//! reading (PyYAML) and openapi-spec-validator run in scripts/check_openapi.py.

mod common;

use axum::body::Body;
use axum::http::{Request, StatusCode};
use common::http::{send, spec};
use serde_json::Value;

const KEYWORDS: &[&str] = &[
    "$ref",
    "type",
    "properties",
    "required",
    "additionalProperties",
    "items",
    "prefixItems",
    "oneOf",
    "anyOf",
    "allOf",
    "not",
    "enum",
    "const",
    "default",
    "description",
    "title",
    "minimum",
    "maximum",
    "exclusiveMinimum",
    "exclusiveMaximum",
    "multipleOf",
    "minLength",
    "maxLength",
    "pattern",
    "minItems",
    "maxItems",
    "uniqueItems",
    "minProperties",
    "maxProperties",
    "examples",
    "format",
    "contentMediaType",
    "contentEncoding",
    "deprecated",
    "readOnly",
    "writeOnly",
    "discriminator",
    "if",
    "then",
    "else",
    "patternProperties",
];
const NUMERIC: &[&str] = &[
    "minimum",
    "maximum",
    "exclusiveMinimum",
    "exclusiveMaximum",
    "multipleOf",
    "minLength",
    "maxLength",
    "minItems",
    "maxItems",
    "minProperties",
    "maxProperties",
];

/// Every problem of one schema and the schemas inside it, with its JSON pointer.
fn check_schema(s: &Value, at: &str, problems: &mut Vec<String>) {
    let Some(obj) = s.as_object() else {
        if !s.is_boolean() {
            problems.push(format!("{at}: a schema must be an object, is {s}"));
        }
        return;
    };
    for (k, v) in obj {
        let here = format!("{at}/{k}");
        if !KEYWORDS.contains(&k.as_str()) {
            problems.push(format!(
                "{here}: not a schema keyword (a description split by the YAML parser?)"
            ));
        }
        if NUMERIC.contains(&k.as_str()) && !v.is_number() {
            problems.push(format!("{here}: {v} is not a number"));
        }
        if ["description", "title", "pattern", "format"].contains(&k.as_str()) && !v.is_string() {
            problems.push(format!("{here}: {v} is not a text"));
        }
        if k == "default" && obj.get("type").and_then(Value::as_str) == Some("number") && !v.is_number() {
            problems.push(format!("{here}: the default {v} of a number is not a number"));
        }
        match k.as_str() {
            "properties" | "patternProperties" => {
                for (name, sub) in v.as_object().into_iter().flatten() {
                    check_schema(sub, &format!("{here}/{name}"), problems);
                }
            }
            "items" | "additionalProperties" | "not" | "if" | "then" | "else" => check_schema(v, &here, problems),
            "oneOf" | "anyOf" | "allOf" | "prefixItems" => {
                for (i, sub) in v.as_array().into_iter().flatten().enumerate() {
                    check_schema(sub, &format!("{here}/{i}"), problems);
                }
            }
            _ => {}
        }
    }
}

/// The schemas of the paths: parameters, request bodies and responses.
fn check_paths(spec: &Value, problems: &mut Vec<String>) {
    for (path, ops) in spec["paths"].as_object().unwrap() {
        for (method, op) in ops.as_object().unwrap() {
            let at = format!("/paths/{}/{method}", path.replace('/', "~1"));
            for (i, p) in op["parameters"].as_array().into_iter().flatten().enumerate() {
                check_schema(&p["schema"], &format!("{at}/parameters/{i}/schema"), problems);
            }
            let mut contents = vec![(format!("{at}/requestBody"), &op["requestBody"]["content"])];
            for (code, r) in op["responses"].as_object().into_iter().flatten() {
                contents.push((format!("{at}/responses/{code}"), &r["content"]));
            }
            for (where_, content) in contents {
                for (mime, media) in content.as_object().into_iter().flatten() {
                    check_schema(&media["schema"], &format!("{where_}/content/{mime}/schema"), problems);
                }
            }
        }
    }
}

#[test]
fn every_schema_uses_only_schema_keywords_with_numbers_for_limits() {
    let spec = spec();
    let mut problems = Vec::new();
    for (name, s) in spec["components"]["schemas"].as_object().unwrap() {
        check_schema(s, &format!("/components/schemas/{name}"), &mut problems);
    }
    check_paths(&spec, &mut problems);
    assert!(problems.is_empty(), "openapi.yaml: {problems:#?}");
}

#[test]
fn the_checker_finds_a_description_split_into_keys() {
    // the defect of issue 26: `{ description: preset id (its law, d50) }` unquoted
    let broken: Value =
        serde_yaml_ng::from_str("{ type: string, description: preset id (its law, d50, ρ and force) }").unwrap();
    let mut problems = Vec::new();
    check_schema(&broken, "", &mut problems);
    assert_eq!(problems.len(), 2, "{problems:#?}");
    let unquoted: Value = serde_yaml_ng::from_str("{ type: number, maximum: \"1.0e13\" }").unwrap();
    let mut problems = Vec::new();
    check_schema(&unquoted, "", &mut problems);
    assert_eq!(problems, ["/maximum: \"1.0e13\" is not a number"]);
}

#[tokio::test]
async fn openapi_json_is_the_yaml_converted() {
    let (status, ct, body) = send(Request::get("/openapi.json").body(Body::empty()).unwrap()).await;
    assert_eq!(status, StatusCode::OK);
    assert_eq!(ct, "application/json");
    let served: Value = serde_json::from_slice(&body).unwrap();
    assert_eq!(served, spec());
    // a limit the YAML writes with an exponent is a JSON number
    let fps = &served["components"]["schemas"]["FilmTableRequest"]["properties"]["fps"]["maximum"];
    assert_eq!(fps.as_f64(), Some(1.0e7));
}
