//! CityJSON models in the building view (docs/formats.md "CityJSON"): `cityModel` lists a
//! file's Building / BuildingPart objects with their corner counts; a building session (and
//! every export) of one object is asked for by the model name `FILE#ID`, the name the CLI
//! gives it too, so the building bindings take a city object where they take an OBJ model.

use cornerfold::{
    object_skeleton, CityModel, CityObjectSoup, ErrorKind, ExtractOptions, ObjectKind, ReadOptions,
};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

/// One Building or BuildingPart as the page lists it.
#[derive(serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CityObjectInfo {
    pub id: String,
    /// "Building" or "BuildingPart".
    pub kind: String,
    pub parent: Option<String>,
    /// The LOD read (the highest the object has); `None` without geometry.
    pub lod: Option<String>,
    /// CityJSON type of the geometry read ("Solid", "MultiSurface", …).
    pub geometry_type: Option<String>,
    /// Surfaces (polygons) of that geometry.
    pub surfaces: usize,
    /// Corners of its skeleton (§9.1); `None` when it has no surface or does not extract.
    pub corners: Option<usize>,
    /// Why it cannot be built (no surface of its own, or the extraction's error).
    pub problem: Option<String>,
    /// The reader's notes (what was skipped or changed).
    pub notes: Vec<String>,
    /// The model name its building is asked for by: `FILE#ID`.
    pub model: String,
}

/// What `cityModel` returns.
#[derive(serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CityModelInfo {
    pub file: String,
    /// "1.0", "1.1" or "2.0".
    pub version: String,
    pub objects: Vec<CityObjectInfo>,
    /// About the file as a whole (object types skipped).
    pub notes: Vec<String>,
}

/// A model name naming a city object: `FILE#ID` where FILE is a CityJSON file (`.json`,
/// `.jsonl`). Returns (FILE, ID).
pub fn city_ref(model: &str) -> Option<(&str, &str)> {
    let (file, id) = model.split_once('#')?;
    let lower = file.to_ascii_lowercase();
    (lower.ends_with(".json") || lower.ends_with(".jsonl")).then_some((file, id))
}

/// Read a CityJSON file or CityJSONSeq (told apart by its first line).
fn read(bytes: &[u8], file: &str, options: &ReadOptions) -> Result<CityModel, JsError> {
    let model = if cornerfold::is_cityjson_seq(bytes) {
        cornerfold::read_cityjson_seq(bytes, file, options)
    } else {
        cornerfold::read_cityjson(bytes, file, options)
    };
    model.map_err(|e| to_js(e.kind(), &e))
}

fn no_surface(o: &CityObjectSoup) -> String {
    format!("no surface to build: {}", o.notes.join("; "))
}

/// Object `id` of a CityJSON file: its soup in its local frame (docs/formats.md "CityJSON")
/// and its surfaces' semantics.
pub fn city_object(bytes: &[u8], file: &str, id: &str) -> Result<CityObjectSoup, JsError> {
    let options = ReadOptions {
        object: Some(id.to_string()),
        ..ReadOptions::default()
    };
    let model = read(bytes, file, &options)?;
    let Some(o) = model.objects.into_iter().find(|o| o.id == id) else {
        return Err(to_js(
            ErrorKind::BadInput,
            &format!("{file}: object \"{id}\": no Building or BuildingPart of this id in the file"),
        ));
    };
    if o.soup.triangles.is_empty() {
        return Err(to_js(
            ErrorKind::BadInput,
            &format!("{file}: object \"{id}\": {}", no_surface(&o)),
        ));
    }
    Ok(o)
}

/// Every Building and BuildingPart of a CityJSON file or CityJSONSeq, with its skeleton's
/// corner count. Returns `CityModelInfo` JSON; a reader error names the file, the object
/// and the place.
#[wasm_bindgen(js_name = cityModel)]
pub fn city_model(bytes: &[u8], file: &str) -> Result<String, JsError> {
    let model = read(bytes, file, &ReadOptions::default())?;
    let objects = model
        .objects
        .iter()
        .map(|o| {
            let (corners, problem) = if o.soup.triangles.is_empty() {
                (None, Some(no_surface(o)))
            } else {
                match object_skeleton(o, &ExtractOptions::default()) {
                    Ok(s) => (Some(s.corners.len()), None),
                    Err(e) => (None, Some(format!("{file}: object \"{}\": {e}", o.id))),
                }
            };
            CityObjectInfo {
                id: o.id.clone(),
                kind: match o.kind {
                    ObjectKind::Building => "Building",
                    ObjectKind::BuildingPart => "BuildingPart",
                }
                .into(),
                parent: o.parent.clone(),
                lod: o.lod.clone(),
                geometry_type: o.geometry_type.clone(),
                surfaces: o.face_semantics.len(),
                corners,
                problem,
                notes: o.notes.clone(),
                model: format!("{file}#{}", o.id),
            }
        })
        .collect();
    to_json(
        &CityModelInfo {
            file: file.into(),
            version: model.version,
            objects,
            notes: model.notes,
        },
        "city model",
    )
}

#[cfg(test)]
mod tests {
    use super::city_ref;

    #[test]
    fn a_city_object_is_named_file_hash_id() {
        assert_eq!(city_ref("a.city.json#NL.1"), Some(("a.city.json", "NL.1")));
        assert_eq!(city_ref("a.city.jsonl#x#y"), Some(("a.city.jsonl", "x#y")));
        assert_eq!(city_ref("model#1.obj"), None);
        assert_eq!(city_ref("box.obj"), None);
    }
}
