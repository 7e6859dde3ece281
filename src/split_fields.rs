//! One map read as two typed structs, split by field names, straight from the
//! deserializer (no tree of the map in between): a request that extends another
//! route's request (a drop series is a drop plus the series' fields) reads its own
//! fields in one pass ([`Keys::Only`]) and the rest in another ([`Keys::Except`]), each
//! struct refusing the fields it does not know. Format-agnostic serde plumbing: it knows
//! no HTTP and no JSON.

use serde::Deserialize;
use serde::de::value::StringDeserializer;
use serde::de::{self, DeserializeSeed, Deserializer, IgnoredAny, IntoDeserializer, MapAccess, Visitor};
use std::fmt;

/// The field names of struct `T` as its `Deserialize` states them (serde's derive hands
/// them to `deserialize_struct`); empty for a type that is not a plain struct.
pub fn field_names<'de, T: Deserialize<'de>>() -> &'static [&'static str] {
    struct Names<'a>(&'a mut &'static [&'static str]);
    impl<'de> Deserializer<'de> for Names<'_> {
        type Error = de::value::Error;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
            Err(de::Error::custom("not a struct"))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, Self::Error> {
            *self.0 = fields;
            Err(de::Error::custom("names read"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes
            byte_buf option unit unit_struct newtype_struct seq tuple tuple_struct map enum
            identifier ignored_any
        }
    }
    let mut names: &'static [&'static str] = &[];
    let _ = T::deserialize(Names(&mut names));
    names
}

/// Which keys of the map one pass reads.
#[derive(Clone, Copy, Debug)]
pub enum Keys {
    /// Only these.
    Only(&'static [&'static str]),
    /// All but these.
    Except(&'static [&'static str]),
}

impl Keys {
    fn keeps(self, key: &str) -> bool {
        match self {
            Keys::Only(names) => names.contains(&key),
            Keys::Except(names) => !names.contains(&key),
        }
    }
}

/// A deserializer of a map that shows its reader only the keys `keys` keeps; the values
/// of the others are skipped unread (`IgnoredAny`).
pub struct Filtered<D> {
    /// The map's deserializer.
    pub inner: D,
    /// The keys shown.
    pub keys: Keys,
}

impl<'de, D: Deserializer<'de>> Deserializer<'de> for Filtered<D> {
    type Error = D::Error;
    fn deserialize_any<V: Visitor<'de>>(self, v: V) -> Result<V::Value, D::Error> {
        self.inner.deserialize_map(Only {
            inner: v,
            keys: self.keys,
        })
    }
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, D::Error> {
        let only = Only {
            inner: v,
            keys: self.keys,
        };
        self.inner.deserialize_struct(name, fields, only)
    }
    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        option unit unit_struct newtype_struct seq tuple tuple_struct map enum identifier
        ignored_any
    }
}

/// The visitor (and map access) that hides the keys `keys` does not keep.
struct Only<V> {
    inner: V,
    keys: Keys,
}

impl<'de, V: Visitor<'de>> Visitor<'de> for Only<V> {
    type Value = V::Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        self.inner.expecting(f)
    }
    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<V::Value, A::Error> {
        self.inner.visit_map(Only {
            inner: map,
            keys: self.keys,
        })
    }
}

impl<'de, A: MapAccess<'de>> MapAccess<'de> for Only<A> {
    type Error = A::Error;
    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, A::Error> {
        while let Some(key) = self.inner.next_key::<String>()? {
            if self.keys.keeps(&key) {
                let key: StringDeserializer<A::Error> = key.into_deserializer();
                return seed.deserialize(key).map(Some);
            }
            self.inner.next_value::<IgnoredAny>()?;
        }
        Ok(None)
    }
    fn next_value_seed<S: DeserializeSeed<'de>>(&mut self, seed: S) -> Result<S::Value, A::Error> {
        self.inner.next_value_seed(seed)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Own {
        a: u32,
        b: Option<String>,
    }

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Rest {
        c: [f64; 2],
    }

    fn pass<T: for<'de> Deserialize<'de>>(text: &str, keys: Keys) -> Result<T, String> {
        let mut de = serde_json::Deserializer::from_str(text);
        T::deserialize(Filtered { inner: &mut de, keys }).map_err(|e| e.to_string())
    }

    #[test]
    fn each_struct_reads_its_own_keys_and_refuses_unknown_ones() {
        assert_eq!(field_names::<Own>(), ["a", "b"]);
        assert!(field_names::<u32>().is_empty());
        let own = field_names::<Own>();
        let text = r#"{"c": [1, 2.5], "a": 3, "b": "x"}"#;
        assert_eq!(
            pass::<Own>(text, Keys::Only(own)),
            Ok(Own {
                a: 3,
                b: Some("x".into())
            })
        );
        assert_eq!(pass::<Rest>(text, Keys::Except(own)), Ok(Rest { c: [1.0, 2.5] }));
        let unknown = pass::<Rest>(r#"{"a": 1, "d": {"deep": [1]}}"#, Keys::Except(own)).unwrap_err();
        assert!(unknown.starts_with("unknown field `d`, expected `c`"), "{unknown}");
        let missing = pass::<Own>(r#"{"c": 1}"#, Keys::Only(own)).unwrap_err();
        assert!(missing.starts_with("missing field `a`"), "{missing}");
    }
}
