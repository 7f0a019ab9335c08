//! Bindings for the whole building, in the core's stages (`cornerfold::plan_building`,
//! `solve_building_corner`, `finish_building`): `planBuilding` (extract + assign) →
//! `solveCorner(i)` for every corner (the worker posts a progress notice after each) →
//! `finish` (edge sweeps, face interiors, one mesh, verdict). `exportBuildingObj` / `exportBuildingGlb` /
//! `exportBuildingIfc` solve the building again in one go (deterministic: the same mesh
//! the page shows).

use cornerfold::{
    extract, object_skeleton, parse_building_config, read_obj, solve_building, BuildingConfig,
    BuildingPlan, BuildingSkeleton, BuildingSolved, CornerOutcome, EdgeAssign, ErrorKind,
    ExtractOptions, ModelRef, ObjWarning, SolvedCorner, Unit,
};
use wasm_bindgen::prelude::*;

use crate::error::{to_js, to_json};

/// The configuration (`""` = every default for `file`) and the skeleton of its model.
fn load(
    bytes: &[u8],
    file: &str,
    config_json: &str,
) -> Result<(BuildingConfig, BuildingSkeleton, Warnings), JsError> {
    let config = match config_json.trim() {
        "" => BuildingConfig::new(ModelRef {
            model: file.into(),
            scale: None,
            tolerance: None,
        }),
        text => parse_building_config(text.as_bytes(), "building configuration")
            .map_err(|e| to_js(e.kind(), &e))?,
    };
    let unit = match config.skeleton.scale.as_deref() {
        None | Some("") => Unit::M,
        Some(s) => Unit::parse(s).ok_or_else(|| {
            to_js(
                ErrorKind::BadInput,
                &format!("building configuration: skeleton.scale: '{s}' is not m, cm or mm"),
            )
        })?,
    };
    let options = ExtractOptions {
        tolerance: config.skeleton.tolerance,
        ..ExtractOptions::default()
    };
    // `FILE#ID`: object ID of a CityJSON file (city.rs), read in its local frame in metres,
    // its faces labelled with the model's semantics
    let (soup, skeleton) = match crate::city::city_ref(file) {
        Some((city, id)) => {
            let object = crate::city::city_object(bytes, city, id)?;
            let skeleton = object_skeleton(&object, &options)
                .map_err(|e| to_js(e.kind(), &format!("{city}: object \"{id}\": {e}")))?;
            (object.soup, skeleton)
        }
        None => {
            let soup = read_obj(bytes, file, unit).map_err(|e| to_js(e.kind(), &e))?;
            let skeleton =
                extract(&soup, &options).map_err(|e| to_js(e.kind(), &format!("{file}: {e}")))?;
            (soup, skeleton)
        }
    };
    let warnings = Warnings {
        kept: soup.warnings,
        count: soup.warning_count,
    };
    Ok((config, skeleton, warnings))
}

/// The OBJ reader's warnings: the first few kept, all counted.
struct Warnings {
    kept: Vec<ObjWarning>,
    count: usize,
}

/// What `BuildingSession.plan()` returns: the skeleton and every edge's detail before any
/// corner is solved.
#[derive(serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildingPlanInfo<'a> {
    pub skeleton: &'a BuildingSkeleton,
    pub assign: &'a Vec<EdgeAssign>,
    /// The configuration as read (normalised).
    pub config: &'a BuildingConfig,
    pub warnings: &'a Vec<ObjWarning>,
    pub warning_count: usize,
}

fn building_error(e: &cornerfold::BuildingError) -> JsError {
    // A model without corners is the user's input, not a bug.
    to_js(ErrorKind::BadInput, e)
}

/// A building being solved corner by corner (state kept in the worker's WASM memory).
#[wasm_bindgen]
pub struct BuildingSession {
    skeleton: BuildingSkeleton,
    config: BuildingConfig,
    plan: BuildingPlan,
    warnings: Warnings,
    solved: Vec<SolvedCorner>,
    outcomes: Vec<CornerOutcome>,
}

/// Stage 1: read the OBJ model (or the city object `FILE#ID` names, city.rs), extract its skeleton, fix every edge's detail. `config_json`
/// is a `cornerfold-building/1` configuration, or `""` for every default.
#[wasm_bindgen(js_name = planBuilding)]
pub fn plan_building(
    bytes: &[u8],
    file: &str,
    config_json: &str,
) -> Result<BuildingSession, JsError> {
    let (config, skeleton, warnings) = load(bytes, file, config_json)?;
    let plan =
        cornerfold::plan_building(&skeleton, &config, file).map_err(|e| building_error(&e))?;
    Ok(BuildingSession {
        skeleton,
        config,
        plan,
        warnings,
        solved: Vec::new(),
        outcomes: Vec::new(),
    })
}

#[wasm_bindgen]
impl BuildingSession {
    #[wasm_bindgen(getter, js_name = cornerCount)]
    pub fn corner_count(&self) -> u32 {
        self.skeleton.corners.len() as u32
    }

    /// `BuildingPlanInfo` JSON: the skeleton, the effective assignment, the configuration
    /// as read (normalised), the reader's warnings.
    pub fn plan(&self) -> Result<String, JsError> {
        let out = BuildingPlanInfo {
            skeleton: &self.skeleton,
            assign: &self.plan.assign,
            config: &self.config,
            warnings: &self.warnings.kept,
            warning_count: self.warnings.count,
        };
        to_json(&out, "building plan")
    }

    /// Stage 2: solve corner `i`; returns its `CornerOutcome` JSON (a failed corner is an
    /// outcome with its message, not an exception).
    #[wasm_bindgen(js_name = solveCorner)]
    pub fn solve_corner(&mut self, i: u32) -> Result<String, JsError> {
        let (solved, outcome) =
            cornerfold::solve_building_corner(&self.skeleton, &self.config, &self.plan, i);
        let json = to_json(&outcome, "corner outcome")?;
        self.solved.extend(solved);
        self.outcomes.push(outcome);
        Ok(json)
    }

    /// The `cornerfold-corner/1` configuration corner `i` is solved with (its own view).
    #[wasm_bindgen(js_name = cornerConfig)]
    pub fn corner_config(&self, i: u32) -> Result<String, JsError> {
        let config =
            cornerfold::building_corner_config(&self.skeleton, &self.config, &self.plan, i)
                .map_err(|(kind, m)| to_js(kind, &m))?;
        to_json(&config, "corner configuration")
    }

    /// Stage 3: stitch the corners solved so far into one mesh and judge it.
    pub fn finish(&mut self) -> Result<BuiltBuilding, JsError> {
        let solved = std::mem::take(&mut self.solved);
        let outcomes = std::mem::take(&mut self.outcomes);
        built(cornerfold::finish_building(
            &self.skeleton,
            &self.config,
            self.plan.clone(),
            &solved,
            outcomes,
        ))
    }
}

/// The building mesh (layout of `cornerfold::Mesh`, as `SolvedCorner`'s) and
/// its summary.
#[wasm_bindgen]
pub struct BuiltBuilding {
    positions: Vec<f64>,
    triangles: Vec<u32>,
    triangle_piece: Vec<u32>,
    pieces: String,
    summary: String,
    hash: String,
}

#[wasm_bindgen]
impl BuiltBuilding {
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
    /// `MeshPiece[]` JSON.
    #[wasm_bindgen(getter)]
    pub fn pieces(&self) -> String {
        self.pieces.clone()
    }
    /// `BuildingSummary` JSON: assignment, corner outcomes, messages, roles, verdict.
    #[wasm_bindgen(getter)]
    pub fn summary(&self) -> String {
        self.summary.clone()
    }
    #[wasm_bindgen(getter)]
    pub fn hash(&self) -> String {
        self.hash.clone()
    }
}

fn built(b: BuildingSolved) -> Result<BuiltBuilding, JsError> {
    let mesh = &b.mesh;
    Ok(BuiltBuilding {
        positions: mesh.positions.iter().flat_map(|p| p.to_array()).collect(),
        triangles: mesh.triangles.iter().flatten().copied().collect(),
        triangle_piece: mesh.triangle_piece.clone(),
        pieces: to_json(&mesh.pieces, "mesh pieces")?,
        summary: to_json(&b, "building summary")?,
        hash: mesh.hash(),
    })
}

fn solve_whole(bytes: &[u8], file: &str, config_json: &str) -> Result<BuildingSolved, JsError> {
    let (config, skeleton, _) = load(bytes, file, config_json)?;
    solve_building(&skeleton, &config, file).map_err(|e| building_error(&e))
}

/// The building mesh as OBJ text (groups per owner edge, as the corner's export).
#[wasm_bindgen(js_name = exportBuildingObj)]
pub fn export_building_obj(bytes: &[u8], file: &str, config_json: &str) -> Result<String, JsError> {
    Ok(cornerfold::write_obj(
        &solve_whole(bytes, file, config_json)?.mesh,
    ))
}

/// The building mesh as a glTF binary (.glb).
#[wasm_bindgen(js_name = exportBuildingGlb)]
pub fn export_building_glb(
    bytes: &[u8],
    file: &str,
    config_json: &str,
) -> Result<Vec<u8>, JsError> {
    Ok(cornerfold::write_glb(
        &solve_whole(bytes, file, config_json)?.mesh,
    ))
}

/// The building as an IFC4 file (docs/formats.md "IFC4 export"): one
/// IfcBuildingElementProxy per building edge's detail, per face interior, per corner cap.
#[wasm_bindgen(js_name = exportBuildingIfc)]
pub fn export_building_ifc(bytes: &[u8], file: &str, config_json: &str) -> Result<String, JsError> {
    let solved = solve_whole(bytes, file, config_json)?;
    let (text, _) = cornerfold::building_ifc(&solved, file, &crate::export::ifc_name(file))
        .map_err(|e| to_js(e.kind(), &e))?;
    Ok(text)
}

/// Parse a `cornerfold-building/1` configuration; returns it normalised (JSON).
#[wasm_bindgen(js_name = parseBuildingConfig)]
pub fn parse_building(json: &str, file: &str) -> Result<String, JsError> {
    let config = parse_building_config(json.as_bytes(), file).map_err(|e| to_js(e.kind(), &e))?;
    to_json(&config, "building configuration")
}
