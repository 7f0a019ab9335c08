//! Binding for skeleton extraction from a conceptual model (§9.1): OBJ bytes in, the
//! building skeleton (its corners are what a configuration's model skeleton indexes) out.

use cornerfold::{
    extract, read_obj, BuildingSkeleton, ErrorKind, ExtractOptions, ObjWarning, Unit,
};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

/// What `extractSkeleton` returns.
#[derive(serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Extraction {
    pub skeleton: BuildingSkeleton,
    /// OBJ statements ignored, by line (a few kept; `warning_count` counts all).
    pub warnings: Vec<ObjWarning>,
    pub warning_count: usize,
    pub triangles: usize,
}

/// Extract the building skeleton of an OBJ model. `scale` is the model's unit ("m", "cm",
/// "mm"; "" = metres); `options_json` is `ExtractOptions` JSON ("" = defaults). Returns
/// `Extraction` JSON.
#[wasm_bindgen(js_name = extractSkeleton)]
pub fn extract_skeleton(
    bytes: &[u8],
    file: &str,
    scale: &str,
    options_json: &str,
) -> Result<String, JsError> {
    let unit = match scale {
        "" => Unit::M,
        s => Unit::parse(s).ok_or_else(|| {
            to_js(
                ErrorKind::BadInput,
                &format!("{file}: scale: '{s}' is not m, cm or mm"),
            )
        })?,
    };
    let options: ExtractOptions = match options_json.trim() {
        "" => ExtractOptions::default(),
        text => serde_json::from_str(text)
            .map_err(|e| to_js(ErrorKind::BadInput, &format!("extraction options: {e}")))?,
    };
    let soup = read_obj(bytes, file, unit).map_err(|e| to_js(e.kind(), &e))?;
    let skeleton =
        extract(&soup, &options).map_err(|e| to_js(e.kind(), &format!("{file}: {e}")))?;
    let out = Extraction {
        skeleton,
        warning_count: soup.warning_count,
        triangles: soup.triangles.len(),
        warnings: soup.warnings,
    };
    to_json(&out, "building skeleton")
}
