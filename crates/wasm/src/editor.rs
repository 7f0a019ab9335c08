//! Bindings for the page's detail editor (§5.1–5.3): the drawing as read, Table 5.1 per
//! segment with its classes, the §5.1 rule failures with their places, the θ-instance with
//! the Fig. 5.6 repairs marked. The editor's document is a `Detail` as drawn (JSON).

use cornerfold::{
    contour_attributes, Buildability, Detail, ErrorKind, SegmentAttributes, SegmentDescriptor,
};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

fn read_detail(detail_json: &str) -> Result<Detail, JsError> {
    serde_json::from_str(detail_json).map_err(|e| {
        to_js(
            ErrorKind::BadInput,
            &format!("detail: line {}, column {}: {e}", e.line(), e.column()),
        )
    })
}

/// A `cornerfold-detail/1` document as drawn (not made regular): `Detail` JSON.
#[wasm_bindgen(js_name = readDetailDrawing)]
pub fn read_detail_drawing(text: &str, file: &str) -> Result<String, JsError> {
    let d =
        cornerfold::read_detail_drawing(text.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&d, "detail")
}

/// One segment of the editor's table: Table 5.1 of the drawing, the classes (Table 5.2),
/// and the parallel-set distance once the classes are made exact (absent while the detail
/// breaks a rule or the regular form merged segments).
#[derive(Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub(crate) struct SegmentRow<'a> {
    contour: usize,
    segment: usize,
    drawn: SegmentAttributes,
    classes: &'a SegmentDescriptor,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    regular_distance: Option<f64>,
}

/// Table 5.1 (+ classes) for every segment of a drawn `Detail` (JSON): `SegmentRow[]` JSON.
#[wasm_bindgen(js_name = detailAttributes)]
pub fn detail_attributes(detail_json: &str) -> Result<String, JsError> {
    let raw = read_detail(detail_json)?;
    let regular = cornerfold::finish_detail(raw.clone(), &raw.name).ok();
    let mut rows = Vec::new();
    for (c, contour) in raw.contours.iter().enumerate() {
        let same_count = regular
            .as_ref()
            .and_then(|r| r.contours.get(c))
            .filter(|r| r.segments.len() == contour.segments.len());
        let regular_attrs = same_count.map(|r| contour_attributes(r, raw.theta_deg));
        for (k, drawn) in contour_attributes(contour, raw.theta_deg)
            .into_iter()
            .enumerate()
        {
            let regular_distance = regular_attrs
                .as_ref()
                .and_then(|a| a.get(k))
                .and_then(|a| a.parallel_set_distance);
            rows.push(SegmentRow {
                contour: c,
                segment: k,
                drawn,
                classes: &contour.segments[k],
                regular_distance,
            });
        }
    }
    to_json(&rows, "attributes")
}

/// The §5.1 rule failures of a drawn `Detail` (JSON), each with its place: `RuleFailure[]`.
#[wasm_bindgen(js_name = checkDetail)]
pub fn check_detail(detail_json: &str) -> Result<String, JsError> {
    let raw = read_detail(detail_json)?;
    to_json(&cornerfold::rule_failures(&raw), "rule failures")
}

/// The θ-instance of a drawn `Detail` (made regular first) with the repairs of Fig. 5.6
/// for T and α marked: `MarkedInstance` JSON.
#[wasm_bindgen(js_name = detailInstance)]
pub fn detail_instance(
    detail_json: &str,
    theta_deg: f64,
    t: f64,
    alpha_deg: f64,
) -> Result<String, JsError> {
    let raw = read_detail(detail_json)?;
    let name = raw.name.clone();
    let regular = cornerfold::finish_detail(raw, &name).map_err(|e| to_js(e.kind(), &e))?;
    let marked =
        cornerfold::instance_with_repairs(&regular, theta_deg, &Buildability { t, alpha_deg })
            .map_err(|e| to_js(e.kind(), &e))?;
    to_json(&marked, "instance")
}
