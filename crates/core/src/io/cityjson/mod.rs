//! CityJSON in and out (SPEC "File formats"; docs/formats.md, "CityJSON"): city models of
//! buildings read into one polygon soup per Building / BuildingPart, with the semantic
//! surface (ground, wall, roof) of every polygon kept for the default detail assignment,
//! and the detailed surface written back into the model it came from.
//!
//! Read: CityJSON 1.0, 1.1 and 2.0 files and CityJSONSeq (`.city.jsonl`: a metadata line,
//! then one CityJSONFeature per line); the `transform`; geometries Solid, MultiSolid,
//! CompositeSolid, MultiSurface and CompositeSurface at the highest LOD (or a chosen one);
//! polygons with inner rings (kept: triangulated as regions with holes); semantic surfaces.
//! Geometry templates, point and line geometries and other city object types are skipped
//! with a note.
//!
//! Frame (precision policy): national grids put buildings at 10⁵–10⁷ m, where an f64 keeps
//! only ~10⁻¹¹ m and every cross product loses digits. Each object is read into a *local*
//! frame: its origin is the integer vertex (in the file's grid units, before `transform`)
//! nearest the centre of its bounding box, and a local coordinate is
//! `(vertex − origin) × scale`: an exact integer difference times the scale, one rounding.
//! The origin is kept (`CityObjectSoup::origin_grid`), so every writer puts the output back
//! into the input's coordinates (`CityObjectSoup::to_world`, `write`).
//!
//! Errors name the file, the city object and the place in its geometry
//! (`rotterdam.city.json: object "x", geometry 0, boundary [2][0]: vertex index 9999 out
//! of range (383 vertices)`); every error of the input is `ErrorKind::BadInput`.

mod boundary;
mod error;
mod raw;
mod read;
mod rings;
mod seq;
mod write;

pub use error::CityJsonError;
pub use read::read_cityjson;
pub use seq::{is_cityjson_seq, read_cityjson_seq, read_seq_feature, read_seq_header, SeqHeader};
pub use write::{
    detailed_surface, write_cityjson, write_seq_feature, write_seq_header, DetailedSurface,
    SurfaceGroup,
};

use glam::DVec3;
use serde::Serialize;

use crate::io::obj::PolygonSoup;

/// Largest CityJSON file, or CityJSONSeq line, in bytes. Lower than the OBJ reader's
/// limit: a CityJSON file is parsed whole (a JSON tree of ~8 bytes of memory per byte);
/// a city-sized model streams as CityJSONSeq, one building per line.
pub const MAX_CITYJSON_BYTES: usize = 256 * 1024 * 1024;
/// Most vertices in one file or CityJSONSeq line (as `io::obj::MAX_OBJ_VERTICES`).
pub const MAX_CITYJSON_VERTICES: usize = crate::io::obj::MAX_OBJ_VERTICES;
/// Most corners of one ring (as `io::obj::MAX_POLYGON_CORNERS`).
pub const MAX_RING_CORNERS: usize = crate::io::obj::MAX_POLYGON_CORNERS;
/// Deepest JSON nesting: serde_json's recursion limit, which stops a file of 100,000
/// brackets with an error before the stack could overflow. CityJSON needs 8 levels.
pub const MAX_JSON_NESTING: usize = 128;
/// Largest |coordinate| after the `transform`, metres: beyond any map projection.
pub const MAX_WORLD_COORDINATE: f64 = 1e9;
/// Largest extent of one city object, metres.
pub const MAX_OBJECT_EXTENT: f64 = 1e6;
/// Notes kept per object (the count of all is said in the last).
pub const MAX_NOTES: usize = 20;

/// The object attribute that marks the geometry `write` added (its index in the object's
/// `geometry`); the reader skips it unless `ReadOptions::detailed` asks for it.
pub const DETAILED_GEOMETRY_ATTRIBUTE: &str = "cornerfold_geometry";
/// The object attribute listing the detail names of the added geometry.
pub const DETAILS_ATTRIBUTE: &str = "cornerfold_details";

/// What to read.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ReadOptions {
    /// The LOD to read ("2", "2.2"); `None` = the highest each object has.
    pub lod: Option<String>,
    /// Read only this city object.
    pub object: Option<String>,
    /// Read the detailed geometry a previous `write` added instead of the input geometry.
    pub detailed: bool,
}

/// The file's `transform` (grid value × scale + translate = coordinate in metres of the
/// file's reference system). A file without one has scale 1 and translate 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Frame {
    pub scale: DVec3,
    pub translate: DVec3,
    pub has_transform: bool,
}

impl Default for Frame {
    fn default() -> Self {
        Frame {
            scale: DVec3::ONE,
            translate: DVec3::ZERO,
            has_transform: false,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum ObjectKind {
    Building,
    BuildingPart,
}

/// The semantic surface of a polygon (CityJSON `semantics`), as the default detail
/// assignment needs it.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub enum SurfaceSemantic {
    Ground,
    Wall,
    Roof,
    /// Any other type (`ClosureSurface`, `OuterCeilingSurface`, an extension's `+…`).
    Other(String),
}

impl SurfaceSemantic {
    pub fn from_type(t: &str) -> SurfaceSemantic {
        match t {
            "GroundSurface" => SurfaceSemantic::Ground,
            "WallSurface" => SurfaceSemantic::Wall,
            "RoofSurface" => SurfaceSemantic::Roof,
            other => SurfaceSemantic::Other(other.to_string()),
        }
    }

    /// The CityJSON type name.
    pub fn type_name(&self) -> &str {
        match self {
            SurfaceSemantic::Ground => "GroundSurface",
            SurfaceSemantic::Wall => "WallSurface",
            SurfaceSemantic::Roof => "RoofSurface",
            SurfaceSemantic::Other(t) => t,
        }
    }
}

/// One Building or BuildingPart: its chosen geometry as a polygon soup in its local frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CityObjectSoup {
    pub id: String,
    pub kind: ObjectKind,
    /// The first of its `parents` (a BuildingPart's Building).
    pub parent: Option<String>,
    /// LOD of the geometry read; `None` when the object has none to read.
    pub lod: Option<String>,
    /// Index of the geometry read in the object's `geometry`.
    pub geometry_index: Option<usize>,
    /// CityJSON type of that geometry ("Solid", "MultiSurface", …).
    pub geometry_type: Option<String>,
    /// In the local frame (metres from `origin_grid`). One soup polygon per CityJSON
    /// surface; `objects` is `[id]`; `polygon_line` is the CityJSONSeq line (0 in a file).
    pub soup: PolygonSoup,
    /// Per soup polygon: its semantic surface, when the geometry has one for it.
    pub face_semantics: Vec<Option<SurfaceSemantic>>,
    /// Per soup polygon: its place in the geometry's boundaries (`[0][3]`).
    pub face_place: Vec<String>,
    /// Per soup polygon: the number of inner rings (holes) it has.
    pub face_holes: Vec<u32>,
    /// Origin of the local frame in the file's grid units (integer-valued when the file
    /// has a `transform`).
    pub origin_grid: DVec3,
    /// What was skipped or changed while reading, for a person.
    pub notes: Vec<String>,
}

impl CityObjectSoup {
    /// The coordinates in the file's reference system (metres) of a local point.
    pub fn to_world(&self, frame: &Frame, local: DVec3) -> DVec3 {
        frame.translate + self.origin_grid * frame.scale + local
    }

    /// Per semantic type name ("RoofSurface"; "none" without one): the number of polygons
    /// and their area (m²), in name order.
    pub fn semantic_areas(&self) -> Vec<(String, usize, f64)> {
        let mut out: std::collections::BTreeMap<String, (usize, f64)> = Default::default();
        let mut area = vec![0.0; self.face_semantics.len()];
        for (t, &p) in self.soup.triangles.iter().zip(&self.soup.triangle_polygon) {
            let [a, b, c] = t.map(|i| self.soup.positions[i as usize]);
            if let Some(slot) = area.get_mut(p as usize) {
                *slot += 0.5 * (b - a).cross(c - a).length();
            }
        }
        for (s, a) in self.face_semantics.iter().zip(area) {
            let name = s.as_ref().map_or("none", |s| s.type_name()).to_string();
            let e = out.entry(name).or_default();
            e.0 += 1;
            e.1 += a;
        }
        out.into_iter().map(|(k, (n, a))| (k, n, a)).collect()
    }
}

/// A city model's buildings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CityModel {
    /// "1.0", "1.1" or "2.0" as the file says.
    pub version: String,
    pub frame: Frame,
    /// Every Building and BuildingPart in file order (or the one asked for).
    pub objects: Vec<CityObjectSoup>,
    /// About the file as a whole (object types skipped).
    pub notes: Vec<String>,
}

pub(crate) fn push_note(notes: &mut Vec<String>, dropped: &mut usize, note: String) {
    if notes.len() < MAX_NOTES {
        notes.push(note);
    } else {
        *dropped += 1;
    }
}

#[cfg(test)]
mod tests;
