//! The JSON as parsed: the top level typed, each city object kept as a JSON value (read
//! by hand, so a wrong type names the object), `CityObjects` in file order and `vertices`
//! counted against the limit while they are parsed.

use std::fmt;

use serde::de::{Deserializer, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;
use serde_json::Value;

use super::MAX_CITYJSON_VERTICES;

/// A CityJSON file, a CityJSONSeq metadata line or a CityJSONFeature.
#[derive(Deserialize)]
pub(crate) struct RawDocument {
    #[serde(rename = "type")]
    pub kind: Option<Value>,
    pub version: Option<Value>,
    pub transform: Option<Value>,
    #[serde(rename = "CityObjects", default)]
    pub city_objects: Option<Objects>,
    #[serde(default)]
    pub vertices: Option<Vertices>,
}

/// `CityObjects` in file order (serde_json's map would sort them).
pub(crate) struct Objects(pub Vec<(String, Value)>);

impl<'de> Deserialize<'de> for Objects {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Objects;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an object of city objects by id")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Objects, A::Error> {
                let mut out = Vec::new();
                while let Some((k, v)) = map.next_entry::<String, Value>()? {
                    out.push((k, v));
                }
                Ok(Objects(out))
            }
        }
        d.deserialize_map(V)
    }
}

/// `vertices`: at most `MAX_CITYJSON_VERTICES` triples of numbers.
pub(crate) struct Vertices(pub Vec<[f64; 3]>);

impl<'de> Deserialize<'de> for Vertices {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Vertices;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an array of vertices [x, y, z]")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vertices, A::Error> {
                let mut out: Vec<[f64; 3]> = Vec::new();
                while let Some(v) = seq.next_element::<[f64; 3]>()? {
                    if out.len() >= MAX_CITYJSON_VERTICES {
                        return Err(serde::de::Error::custom(format!("more than {MAX_CITYJSON_VERTICES} vertices (docs/formats.md \"Limits\")")));
                    }
                    out.push(v);
                }
                Ok(Vertices(out))
            }
        }
        d.deserialize_seq(V)
    }
}
