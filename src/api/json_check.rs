//! The strict reading of a JSON body, in one pass over its bytes without building a
//! tree: one object, no key twice in an object, no explicit `null`, finite numbers,
//! nothing after it. Each problem is named by its JSON pointer.

use serde::de::{DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use std::collections::HashSet;
use std::fmt;

/// Most `null`s reported at once.
const MAX_NULLS: usize = 20;

/// What is wrong with a body's JSON.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Not JSON: the message (without the body's text), line and column.
    Malformed(String, usize, usize),
    /// The body ends early.
    Truncated,
    /// Text after the object: line and column.
    Trailing(usize, usize),
    /// The body is not an object: what it is, in words.
    NotObject(&'static str),
    /// A key given twice: the pointer of its second occurrence.
    Duplicate(String),
    /// Explicit nulls: their pointers.
    Nulls(Vec<String>),
    /// A number beyond the range of doubles: its pointer, line and column.
    NotFinite(String, usize, usize),
}

#[derive(Default)]
struct Walk {
    path: Vec<String>,
    nulls: Vec<String>,
    duplicate: Option<String>,
}

impl Walk {
    fn pointer(&self) -> String {
        self.path.iter().map(|s| format!("/{s}")).collect()
    }
}

/// A JSON pointer segment (RFC 6901: `~` as `~0`, `/` as `~1`).
pub fn segment(key: &str) -> String {
    key.replace('~', "~0").replace('/', "~1")
}

struct Node<'a>(&'a mut Walk);

impl<'de> DeserializeSeed<'de> for Node<'_> {
    type Value = ();
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Node<'_> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, _: bool) -> Result<(), E> {
        Ok(())
    }
    fn visit_i64<E>(self, _: i64) -> Result<(), E> {
        Ok(())
    }
    fn visit_u64<E>(self, _: u64) -> Result<(), E> {
        Ok(())
    }
    fn visit_f64<E>(self, _: f64) -> Result<(), E> {
        Ok(())
    }
    fn visit_str<E>(self, _: &str) -> Result<(), E> {
        Ok(())
    }
    fn visit_unit<E>(self) -> Result<(), E> {
        if self.0.nulls.len() < MAX_NULLS {
            self.0.nulls.push(self.0.pointer());
        }
        Ok(())
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        let mut i = 0usize;
        loop {
            self.0.path.push(i.to_string());
            if seq.next_element_seed(Node(self.0))?.is_none() {
                self.0.path.pop();
                return Ok(());
            }
            self.0.path.pop();
            i += 1;
        }
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        let mut seen = HashSet::new();
        while let Some(key) = map.next_key::<String>()? {
            self.0.path.push(segment(&key));
            if !seen.insert(key) {
                self.0.duplicate = Some(self.0.pointer());
                return Err(serde::de::Error::custom("duplicate key"));
            }
            map.next_value_seed(Node(self.0))?;
            self.0.path.pop();
        }
        Ok(())
    }
}

/// The first non-blank byte's kind of value, in words, unless it opens an object.
fn not_object(bytes: &[u8]) -> Option<&'static str> {
    match bytes.iter().find(|b| !b.is_ascii_whitespace())? {
        b'{' => None,
        b'[' => Some("a list"),
        b'"' => Some("a string"),
        b't' | b'f' => Some("a boolean"),
        b'n' => Some("null"),
        b'-' | b'0'..=b'9' => Some("a number"),
        _ => None, // malformed: the parser says where
    }
}

/// Check a body's JSON (see the module's doc).
pub fn check(bytes: &[u8]) -> Result<(), Shape> {
    if let Some(kind) = not_object(bytes) {
        return Err(Shape::NotObject(kind));
    }
    let mut walk = Walk::default();
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let read = Node(&mut walk).deserialize(&mut de).and_then(|_| de.end());
    if let Err(e) = read {
        if let Some(p) = walk.duplicate {
            return Err(Shape::Duplicate(p));
        }
        let text = e.to_string();
        let message = text.split(" at line ").next().unwrap_or("").to_string();
        return Err(if e.is_eof() {
            Shape::Truncated
        } else if message.starts_with("trailing characters") {
            Shape::Trailing(e.line(), e.column())
        } else if message.starts_with("number out of range") {
            Shape::NotFinite(walk.pointer(), e.line(), e.column())
        } else {
            Shape::Malformed(message, e.line(), e.column())
        });
    }
    if walk.nulls.is_empty() {
        Ok(())
    } else {
        Err(Shape::Nulls(walk.nulls))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_problem_at_its_pointer() {
        assert_eq!(check(br#"{"a": 1, "b": {"c": 2}}"#), Ok(()));
        assert_eq!(
            check(br#"{"a": 1, "b": {"c": 2, "c": 3}}"#),
            Err(Shape::Duplicate("/b/c".into()))
        );
        assert_eq!(
            check(br#"{"a/b": [1, {"x": 1, "x": 1}]}"#),
            Err(Shape::Duplicate("/a~1b/1/x".into()))
        );
        assert_eq!(
            check(br#"{"a": null, "b": [0, null]}"#),
            Err(Shape::Nulls(vec!["/a".into(), "/b/1".into()]))
        );
        assert_eq!(
            check(br#"{"a": [1, 1e999]}"#),
            Err(Shape::NotFinite("/a/1".into(), 1, 15))
        );
        assert_eq!(check(br#"{"a": 1} x"#), Err(Shape::Trailing(1, 10)));
        assert_eq!(check(br#"{"a": "#), Err(Shape::Truncated));
        assert_eq!(check(b" [1]"), Err(Shape::NotObject("a list")));
        assert!(matches!(check(br#"{"a" 1}"#), Err(Shape::Malformed(_, 1, 6))));
    }
}
