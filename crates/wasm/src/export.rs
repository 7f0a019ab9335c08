//! Bindings for the exports of a corner solution: OBJ, glTF binary and IFC4 (groups per owner
//! edge, `cornerfold::io`). They solve the configuration again: solving is deterministic,
//! so the file holds exactly the mesh the page shows.

use wasm_bindgen::prelude::*;

use crate::error::to_js;

fn solve(config_json: &str, file: &str) -> Result<cornerfold::Solved, JsError> {
    let config = cornerfold::parse_corner_config(config_json.as_bytes(), file)
        .map_err(|e| to_js(e.kind(), &e))?;
    cornerfold::solve_config(&config, file).map_err(|e| to_js(e.kind(), &e))
}

/// The corner solution of a configuration as OBJ text.
#[wasm_bindgen(js_name = exportObj)]
pub fn export_obj(config_json: &str, file: &str) -> Result<String, JsError> {
    Ok(cornerfold::write_obj(&solve(config_json, file)?.mesh))
}

/// The corner solution of a configuration as a glTF binary (.glb).
#[wasm_bindgen(js_name = exportGlb)]
pub fn export_glb(config_json: &str, file: &str) -> Result<Vec<u8>, JsError> {
    Ok(cornerfold::write_glb(&solve(config_json, file)?.mesh))
}

/// `file` with its extension replaced by `.ifc` (the IFC header's FILE_NAME).
pub(crate) fn ifc_name(file: &str) -> String {
    let base = file.rsplit(['/', '\\']).next().unwrap_or(file);
    let stem = base.strip_suffix(".json").unwrap_or(base);
    let stem = stem.rsplit_once('.').map_or(stem, |(s, _)| s);
    format!("{stem}.ifc")
}

/// The corner solution of a configuration as an IFC4 file (STEP text; docs/formats.md
/// "IFC4 export"): one IfcBuildingElementProxy per export group.
#[wasm_bindgen(js_name = exportIfc)]
pub fn export_ifc(config_json: &str, file: &str) -> Result<String, JsError> {
    let config = cornerfold::parse_corner_config(config_json.as_bytes(), file)
        .map_err(|e| to_js(e.kind(), &e))?;
    let solved = cornerfold::solve_config(&config, file).map_err(|e| to_js(e.kind(), &e))?;
    let (text, _) = cornerfold::corner_ifc(&config, &solved, file, &ifc_name(file))
        .map_err(|e| to_js(e.kind(), &e))?;
    Ok(text)
}

#[cfg(test)]
mod tests {
    #[test]
    fn ifc_name_replaces_the_extension() {
        assert_eq!(super::ifc_name("models/box.obj"), "box.ifc");
        assert_eq!(super::ifc_name("corner.json"), "corner.ifc");
        assert_eq!(super::ifc_name("lib-eave.corner.json"), "lib-eave.ifc");
        assert_eq!(super::ifc_name("x"), "x.ifc");
    }
}
