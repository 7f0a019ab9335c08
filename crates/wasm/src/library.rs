//! Bindings for detail descriptions (§5): the built-in library and user detail files.

use cornerfold::ErrorKind;
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

/// Names of the built-in library details (`public/library/*.detail.json`).
#[wasm_bindgen(js_name = libraryNames)]
pub fn library_names() -> Result<Vec<String>, JsError> {
    // The core has no list of library names yet (the detail reader will add one).
    Err(to_js(ErrorKind::NotImplemented, &"not implemented yet: library names"))
}

/// A built-in library detail by name; returns `Detail` JSON.
#[wasm_bindgen(js_name = libraryDetail)]
pub fn library_detail(name: &str) -> Result<String, JsError> {
    let detail = cornerfold::detail::library_detail(name).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&detail, "detail")
}

/// Parse a `cornerfold-detail/1` document; `file` names it in errors. Returns `Detail` JSON.
#[wasm_bindgen(js_name = parseDetail)]
pub fn parse_detail(text: &str, file: &str) -> Result<String, JsError> {
    let detail = cornerfold::detail::parse_detail_json(text.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&detail, "detail")
}
