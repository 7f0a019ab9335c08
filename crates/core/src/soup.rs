//! A triangulated polygon soup: what a building model is read into (`io::obj::read_obj`)
//! and what skeleton extraction (§9.1) reads. Below both, so the extraction does not
//! depend on the file reader.

use glam::DVec3;
use serde::Serialize;

/// A warning of the reader that made the soup, at a line of its file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjWarning {
    pub line: u32,
    pub message: String,
}

/// A triangulated polygon soup in metres.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct PolygonSoup {
    pub positions: Vec<DVec3>,
    /// Triangles with the winding of the polygon they come from.
    pub triangles: Vec<[u32; 3]>,
    /// Per triangle: index of its polygon (`f` statement, 0-based, in file order).
    pub triangle_polygon: Vec<u32>,
    /// Per polygon: index into `objects`.
    pub polygon_object: Vec<u32>,
    /// Per polygon: its line in the file (1-based).
    pub polygon_line: Vec<u32>,
    /// Object names (`o` / `g`); `"default"` for faces before any name.
    pub objects: Vec<String>,
    pub warnings: Vec<ObjWarning>,
    /// All warnings, also those not kept.
    pub warning_count: usize,
}
