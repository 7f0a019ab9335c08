//! Bindings for detail descriptions (§5): the built-in library and user detail files.

use cornerfold::{Detail, ErrorKind};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

/// Names of the built-in library details (`public/library/*.detail.json`, compiled in).
#[wasm_bindgen(js_name = libraryNames)]
pub fn library_names() -> Vec<String> {
    cornerfold::library_names()
        .into_iter()
        .map(String::from)
        .collect()
}

/// A built-in library detail by name; returns `Detail` JSON.
#[wasm_bindgen(js_name = libraryDetail)]
pub fn library_detail(name: &str) -> Result<String, JsError> {
    let detail = cornerfold::library_detail(name).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&detail, "detail")
}

/// Parse a detail file, by its name's extension: `.obj` (polylines), `.dxf`, else
/// `cornerfold-detail/1` JSON. `file` names it in errors. Returns `Detail` JSON.
#[wasm_bindgen(js_name = parseDetail)]
pub fn parse_detail(text: &str, file: &str) -> Result<String, JsError> {
    let lower = file.to_ascii_lowercase();
    let read = if lower.ends_with(".obj") {
        cornerfold::parse_detail_obj
    } else if lower.ends_with(".dxf") {
        cornerfold::parse_detail_dxf
    } else {
        cornerfold::parse_detail_json
    };
    let detail = read(text.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&detail, "detail")
}

/// A `Detail` (as `parseDetail` returns it) written as a `cornerfold-detail/1` document.
#[wasm_bindgen(js_name = writeDetail)]
pub fn write_detail(detail_json: &str) -> Result<String, JsError> {
    let detail: Detail = serde_json::from_str(detail_json).map_err(|e| {
        to_js(
            ErrorKind::BadInput,
            &format!("detail: line {}, column {}: {e}", e.line(), e.column()),
        )
    })?;
    Ok(cornerfold::write_detail_json(&detail))
}
