//! Skeleton extraction (§9.1) from OBJ text: read the polygon soup, extract the building
//! skeleton, return it as JSON (`BuildingSkeleton`). Units: metres.

use cornerfold::io::obj::{read_obj, Unit};
use cornerfold::skeleton::extract::{extract, ExtractOptions};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

#[wasm_bindgen(js_name = extractSkeleton)]
pub fn extract_skeleton(obj_text: &str, file: &str) -> Result<String, JsError> {
    let soup = read_obj(obj_text.as_bytes(), file, Unit::M).map_err(|e| to_js(e.kind(), &e))?;
    let skeleton = extract(&soup, &ExtractOptions::default()).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&skeleton, "building skeleton")
}
