//! Thin wasm-bindgen layer: JSON in, JSON (or typed arrays for meshes) out. Every core
//! error becomes a JS exception carrying the core's message and its kind.

use wasm_bindgen::prelude::*;

/// Installed once so that a bug shows a readable message instead of "unreachable".
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// Version of the core.
#[wasm_bindgen]
pub fn version() -> String {
    cornerfold::VERSION.to_string()
}

/// Parse a corner configuration and return it normalised as JSON.
#[wasm_bindgen(js_name = parseCornerConfig)]
pub fn parse_corner_config(json: &str, file: &str) -> Result<String, JsError> {
    let config = cornerfold::config::parse_corner_config(json.as_bytes(), file)
        .map_err(|e| JsError::new(&e.to_string()))?;
    serde_json::to_string(&config).map_err(|e| JsError::new(&e.to_string()))
}
