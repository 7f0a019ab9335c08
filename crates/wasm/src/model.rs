//! Binding for skeleton extraction from a conceptual model (§9.1): OBJ bytes in, the
//! building skeleton (its corners are what a configuration's model skeleton indexes) out.

use cornerfold::io::obj::{read_obj, Unit};
use cornerfold::skeleton::extract::{extract, ExtractOptions};
use cornerfold::ErrorKind;
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

/// Extract the building skeleton of an OBJ model. `scale` is the model's unit ("m", "cm",
/// "mm"; "" = metres); `options_json` is `ExtractOptions` JSON ("" = defaults). Returns
/// `{"skeleton": BuildingSkeleton, "warnings": [{line, message}], "warning_count": n,
/// "triangles": n}`.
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
    let out = serde_json::json!({
        "skeleton": skeleton,
        "warnings": soup.warnings,
        "warning_count": soup.warning_count,
        "triangles": soup.triangles.len(),
    });
    to_json(&out, "building skeleton")
}
