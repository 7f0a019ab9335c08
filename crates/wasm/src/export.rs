//! Bindings for the exports of a corner solution: OBJ, glTF binary and IFC4 (groups per owner
//! edge, `cornerfold::io`). They solve the configuration again: solving is deterministic,
//! so the file holds exactly the mesh the page shows.

use wasm_bindgen::prelude::*;

use cornerfold::ErrorKind;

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

/// `file` with its extension replaced by `.ifc` (the IFC header's FILE_NAME).
fn ifc_name(file: &str) -> String {
    let base = file.rsplit(['/', '\\']).next().unwrap_or(file);
    let stem = base.strip_suffix(".json").unwrap_or(base);
    let stem = stem.rsplit_once('.').map_or(stem, |(s, _)| s);
    format!("{stem}.ifc")
}

/// The corner solution of a configuration as an IFC4 file (STEP text; docs/formats.md
/// "IFC4 export"): one IfcBuildingElementProxy per export group.
#[wasm_bindgen(js_name = exportIfc)]
pub fn export_ifc(config_json: &str, file: &str) -> Result<String, JsError> {
    let config = cornerfold::config::parse_corner_config(config_json.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))?;
    let solved = cornerfold::solve_config(&config, file).map_err(|e| to_js(e.kind(), &e))?;
    let (text, _) = cornerfold::io::ifc_groups::corner_ifc(&config, &solved, file, &ifc_name(file)).map_err(|e| to_js(e.kind(), &e))?;
    Ok(text)
}

/// A whole building as an IFC4 file: the OBJ model `model` (named `file`, unit `scale`
/// "m"/"cm"/"mm", "" = metres) solved with the `cornerfold-building/1` configuration
/// `config_json` ("" = the default details by edge type). Corners that cannot be solved
/// are left out of the file (as from the mesh); a model without corners is an error.
#[wasm_bindgen(js_name = exportBuildingIfc)]
pub fn export_building_ifc(model: &[u8], file: &str, scale: &str, config_json: &str) -> Result<String, JsError> {
    use cornerfold::building::{parse_building_config, solve_building, BuildingConfig, ModelRef};
    use cornerfold::skeleton::extract::ExtractOptions;
    let config = match config_json.trim() {
        "" => BuildingConfig::new(ModelRef { model: file.into(), scale: (!scale.is_empty()).then(|| scale.into()), tolerance: None }),
        text => parse_building_config(text.as_bytes(), "building configuration").map_err(|e| to_js(e.kind(), &e))?,
    };
    let unit_text = config.skeleton.scale.clone().unwrap_or_else(|| scale.to_string());
    let unit = match unit_text.as_str() {
        "" => cornerfold::io::obj::Unit::M,
        s => cornerfold::io::obj::Unit::parse(s).ok_or_else(|| to_js(ErrorKind::BadInput, &format!("{file}: scale: '{s}' is not m, cm or mm")))?,
    };
    let soup = cornerfold::io::obj::read_obj(model, file, unit).map_err(|e| to_js(e.kind(), &e))?;
    let options = ExtractOptions { tolerance: config.skeleton.tolerance, ..ExtractOptions::default() };
    let skeleton = cornerfold::skeleton::extract::extract(&soup, &options).map_err(|e| to_js(e.kind(), &format!("{file}: {e}")))?;
    let solved = solve_building(&skeleton, &config, file).map_err(|e| to_js(ErrorKind::BadInput, &e))?;
    let (text, _) = cornerfold::io::ifc_groups::building_ifc(&solved, file, &ifc_name(file)).map_err(|e| to_js(e.kind(), &e))?;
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
