//! Bindings for the core's exporters (issue 9): the corner solution of a configuration
//! as OBJ (a group per owner edge) or glTF binary. The configuration is solved again
//! here (milliseconds), so the page never sends a mesh back to the worker.

use wasm_bindgen::prelude::*;

use crate::error::to_js;

/// Solve `config_json` and write its mesh as `format` ("obj" or "glb"); returns the bytes.
#[wasm_bindgen(js_name = exportCorner)]
pub fn export_corner(config_json: &str, file: &str, format: &str) -> Result<Vec<u8>, JsError> {
    let config = cornerfold::config::parse_corner_config(config_json.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))?;
    let solved = cornerfold::solve_config(&config, file).map_err(|e| to_js(e.kind(), &e))?;
    match format {
        "obj" => Ok(cornerfold::io::obj_write::write_obj(&solved.mesh).into_bytes()),
        "glb" => Ok(cornerfold::io::glb::write_glb(&solved.mesh)),
        other => Err(to_js(cornerfold::ErrorKind::BadInput, &format!("export format \"{other}\": expected \"obj\" or \"glb\""))),
    }
}
