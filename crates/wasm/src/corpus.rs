//! The corpus check in the browser (tests/e2e/corpus.test.mjs): the very same
//! `cornerfold::run_case` that `cornerfold corpus` and `cargo test` run, so a
//! hash computed here must equal the native one in tests/cases/golden.json.

use cornerfold::{parse_expectation, run_case, ErrorKind, GoldenEntry};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

/// Solve and check one corpus case; returns the `CaseOutcome` as JSON. `golden_json` is
/// the case's entry of golden.json as JSON, or an empty string when it has none.
#[wasm_bindgen(js_name = corpusCase)]
pub fn corpus_case(
    case: &str,
    config_json: &str,
    expect_json: &str,
    golden_json: &str,
) -> Result<String, JsError> {
    let expect = parse_expectation(expect_json.as_bytes(), case)
        .map_err(|e| to_js(ErrorKind::BadInput, &e))?;
    let golden: Option<GoldenEntry> = if golden_json.trim().is_empty() {
        None
    } else {
        Some(
            serde_json::from_str(golden_json)
                .map_err(|e| to_js(ErrorKind::BadInput, &format!("{case}: golden entry: {e}")))?,
        )
    };
    let outcome = run_case(case, config_json.as_bytes(), &expect, golden.as_ref());
    to_json(&outcome, "corpus outcome")
}
