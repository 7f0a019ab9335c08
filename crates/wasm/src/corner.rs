//! Bindings for a whole corner configuration: parse, compose (§6), solve (§6–§8).

use cornerfold::{parse_corner_config as parse_config, CornerConfig};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

fn parse(json: &str, file: &str) -> Result<CornerConfig, JsError> {
    parse_config(json.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))
}

/// Parse a `cornerfold-corner/1` configuration; returns it normalised as JSON
/// (`CornerConfig`).
#[wasm_bindgen(js_name = parseCornerConfig)]
pub fn parse_corner_config(json: &str, file: &str) -> Result<String, JsError> {
    to_json(&parse(json, file)?, "configuration")
}

/// Compose a configuration (`cornerfold::compose_config`); returns `Composition` JSON.
#[wasm_bindgen(js_name = composeCorner)]
pub fn compose_corner(config_json: &str, file: &str) -> Result<String, JsError> {
    let config = parse(config_json, file)?;
    let composition = cornerfold::compose_config(&config, file).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&composition, "composition")
}

/// A solved corner. The mesh crosses as typed arrays (layout of `cornerfold::Mesh`:
/// `positions` xyz per vertex, `triangles` three vertex indices each, counter-clockwise seen
/// from outside, `trianglePiece[t]` indexes `pieces`); the rest as JSON strings.
#[wasm_bindgen]
pub struct SolvedCorner {
    positions: Vec<f64>,
    triangles: Vec<u32>,
    triangle_piece: Vec<u32>,
    pieces: String,
    log: String,
    composition: String,
    report: String,
    hash: String,
}

#[wasm_bindgen]
impl SolvedCorner {
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f64> {
        self.positions.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn triangles(&self) -> Vec<u32> {
        self.triangles.clone()
    }
    #[wasm_bindgen(getter, js_name = trianglePiece)]
    pub fn triangle_piece(&self) -> Vec<u32> {
        self.triangle_piece.clone()
    }
    /// `MeshPiece[]` as JSON.
    #[wasm_bindgen(getter)]
    pub fn pieces(&self) -> String {
        self.pieces.clone()
    }
    /// `StepLog` as JSON.
    #[wasm_bindgen(getter)]
    pub fn log(&self) -> String {
        self.log.clone()
    }
    /// `Composition` as JSON.
    #[wasm_bindgen(getter)]
    pub fn composition(&self) -> String {
        self.composition.clone()
    }
    /// The validator's `Report` as JSON (every invariant held, or solving had failed).
    #[wasm_bindgen(getter)]
    pub fn report(&self) -> String {
        self.report.clone()
    }
    /// `Mesh::hash`: equal for bit-identical meshes (native and WASM, SPEC).
    #[wasm_bindgen(getter)]
    pub fn hash(&self) -> String {
        self.hash.clone()
    }
}

/// Solve a configuration end to end (`cornerfold::solve_config`).
#[wasm_bindgen(js_name = solveCorner)]
pub fn solve_corner(config_json: &str, file: &str) -> Result<SolvedCorner, JsError> {
    let config = parse(config_json, file)?;
    let solved = cornerfold::solve_config(&config, file).map_err(|e| to_js(e.kind(), &e))?;
    let mesh = &solved.mesh;
    Ok(SolvedCorner {
        positions: mesh.positions.iter().flat_map(|p| p.to_array()).collect(),
        triangles: mesh.triangles.iter().flatten().copied().collect(),
        triangle_piece: mesh.triangle_piece.clone(),
        pieces: to_json(&mesh.pieces, "mesh pieces")?,
        // every collection annotated with scores, contraction lengths and potentials (Fig. 9.25)
        log: to_json(
            &cornerfold::annotate_log(
                &solved.composition.skeleton,
                &solved.log,
                config.params.score_field,
            ),
            "step log",
        )?,
        composition: to_json(&solved.composition, "composition")?,
        report: to_json(&solved.report, "report")?,
        hash: mesh.hash(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use cornerfold::ErrorKind;

    const CUBE: &str = r#"{"format":"cornerfold-corner/1","skeleton":{"top":[0,0,0],"edges":[[-1,0,0],[0,-1,0],[0,0,-1]]},
        "details":["library:parapet"],"assign":[0,0,0]}"#;

    #[test]
    fn parse_normalises_defaults() {
        let out = parse_corner_config(CUBE, "c.json").unwrap();
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["params"]["T"], 0.01);
        assert_eq!(v["params"]["alpha_deg"], 20.0);
    }

    #[test]
    fn parse_error_is_bad_input() {
        // Natively a JsError cannot be built (it calls into JS), so the kind is checked on
        // the core error; the message path is tested in error.rs and by vitest.
        let e = parse_config(b"{", "x.json").unwrap_err();
        assert_eq!(e.kind(), ErrorKind::BadInput);
    }
}
