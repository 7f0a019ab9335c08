//! Bindings for conceptual models (§9.1): an OBJ polygon soup → its building skeleton,
//! plus the soup's triangles for the page's translucent model layer (the core's
//! triangulation, so non-convex polygons are drawn right).

use cornerfold::io::obj::{read_obj, Unit};
use cornerfold::skeleton::extract::{extract, ExtractOptions};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

#[wasm_bindgen]
pub struct ExtractedModel {
    positions: Vec<f64>,
    triangles: Vec<u32>,
    skeleton: String,
}

#[wasm_bindgen]
impl ExtractedModel {
    /// xyz per vertex of the model as read (metres).
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f64> {
        self.positions.clone()
    }
    /// Three vertex indices per triangle.
    #[wasm_bindgen(getter)]
    pub fn triangles(&self) -> Vec<u32> {
        self.triangles.clone()
    }
    /// `BuildingSkeleton` as JSON.
    #[wasm_bindgen(getter)]
    pub fn skeleton(&self) -> String {
        self.skeleton.clone()
    }
}

/// Read an OBJ model (metres) and extract its building skeleton with the default options.
#[wasm_bindgen(js_name = extractModel)]
pub fn extract_model(text: &str, file: &str) -> Result<ExtractedModel, JsError> {
    let soup = read_obj(text.as_bytes(), file, Unit::M).map_err(|e| to_js(e.kind(), &e))?;
    let skeleton = extract(&soup, &ExtractOptions::default()).map_err(|e| to_js(e.kind(), &format!("{file}: {e}")))?;
    Ok(ExtractedModel {
        positions: soup.positions.iter().flat_map(|p| p.to_array()).collect(),
        triangles: soup.triangles.iter().flatten().copied().collect(),
        skeleton: to_json(&skeleton, "building skeleton")?,
    })
}
