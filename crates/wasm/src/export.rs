//! Bindings for the exports of a corner solution: OBJ and glTF binary (groups per owner
//! edge, `cornerfold::io`). They solve the configuration again: solving is deterministic,
//! so the file holds exactly the mesh the page shows.

use wasm_bindgen::prelude::*;

use crate::error::to_js;

fn solve(config_json: &str, file: &str) -> Result<cornerfold::Solved, JsError> {
    let config = cornerfold::config::parse_corner_config(config_json.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))?;
    cornerfold::solve_config(&config, file).map_err(|e| to_js(e.kind(), &e))
}

/// The corner solution of a configuration as OBJ text.
#[wasm_bindgen(js_name = exportObj)]
pub fn export_obj(config_json: &str, file: &str) -> Result<String, JsError> {
    Ok(cornerfold::io::obj_write::write_obj(&solve(config_json, file)?.mesh))
}

/// The corner solution of a configuration as a glTF binary (.glb).
#[wasm_bindgen(js_name = exportGlb)]
pub fn export_glb(config_json: &str, file: &str) -> Result<Vec<u8>, JsError> {
    Ok(cornerfold::io::glb::write_glb(&solve(config_json, file)?.mesh))
}
