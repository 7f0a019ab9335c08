//! The validator (SPEC "Invariants"): manifold with boundary, one disc whose boundary is
//! the segment composition at s = d, no self-intersection, no degenerate triangle,
//! buildability of every step's collection, faithfulness of every triangle to its piece,
//! and buildability of the 3d surface (`surface`: arrises ≥ T, face corners ≥ α).
//! One check per type (`Failure`), gathered in one serde `Report`; every test runs it.
//!
//! The surface check is *measured, not yet enforced*: its failures go to
//! `Report::advisory`, not `failures`, while the corner solution does not yet meet it by
//! construction (docs/ALGORITHM.md "Surface buildability" has the figures). It moves to
//! `failures` once the corpus and the random corners meet it.
//!
//! Tolerances (the `tolerance` room's scaling rule), all relative to the corner's size (largest vertex distance from the
//! centre of the mesh's bounding box, at least 1 mm), `tol = tolerance::weld_tolerance`:
//! - same point / on a line: `tol` (1e-8 × size);
//! - a triangle lies in its piece's plane, a boundary vertex on the expected boundary:
//!   `100 × tol`;
//! - two triangles intersect when their overlap is longer than `tol` (touching is not
//!   crossing); degenerate: a triangle's height below `tol`;
//! - a sweep plane contains a direction when the sine of their angle is below
//!   `tolerance::LOOSE_RELATIVE` (1e-6);
//! - buildability: `tolerance::is_short` (below T·(1 − 1e-9)) and `tolerance::is_sharp`
//!   (below α − 1e-9 rad), as the contraction's checks and the repairs ask (T and α
//!   themselves are the user's thresholds, never tolerances).

use glam::DVec3;
use serde::Serialize;

use crate::config::Params;
use crate::skeleton::CornerSkeleton;
use crate::solution::Mesh;
use crate::steplog::StepLog;

mod buildable;
mod edges;
mod faithful;
mod intersect;
mod manifold;
mod surface;

pub use buildable::{BuildabilityReport, Violation};
pub use faithful::FaithfulnessReport;
pub use intersect::IntersectionReport;
pub use manifold::{DiscReport, ManifoldReport};
pub use surface::{
    arris_origin, measure_surface, PieceRef, SharpCorner, ShortArris, SurfaceReport,
};

/// What the validator needs from the solve besides the mesh (absent for a bare OBJ mesh).
#[derive(Debug, Clone, Copy)]
pub struct SolveContext<'a> {
    pub skeleton: &'a CornerSkeleton,
    pub log: &'a StepLog,
}

/// One failed invariant, named after its check.
#[derive(Debug, Clone, PartialEq, Serialize, thiserror::Error)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(tag = "check", rename_all = "snake_case")]
pub enum Failure {
    #[error("edge incidence: {count} edges are used by more than two triangles (first {first:?})")]
    EdgeIncidence { count: usize, first: [u32; 2] },
    #[error("orientation: {count} interior edges are used twice in the same direction (first {first:?})")]
    Orientation { count: usize, first: [u32; 2] },
    #[error("duplicate triangles: {count} triangles repeat another's vertices (first {first})")]
    DuplicateTriangles { count: usize, first: u32 },
    #[error("non-manifold vertex: {count} vertices whose fan is not one disc or half-disc (first {first})")]
    NonManifoldVertex { count: usize, first: u32 },
    #[error("euler characteristic: V − E + F = {found}, expected 1")]
    EulerCharacteristic { found: i64 },
    #[error("boundary loops: {found}, expected 1")]
    BoundaryLoops { found: usize },
    #[error("boundary mismatch: the boundary deviates by {max_deviation} from the segment composition at s = d ({missing} expected points missing)")]
    BoundaryMismatch { max_deviation: f64, missing: usize },
    #[error(
        "self-intersection: {count} pairs of triangles sharing no vertex cross (first {first:?})"
    )]
    SelfIntersection { count: usize, first: [u32; 2] },
    #[error("degenerate triangles: {count} (first {first})")]
    DegenerateTriangles { count: usize, first: u32 },
    #[error(
        "buildability: {count} features shorter than T or angles below α that no §8 rule allows"
    )]
    Buildability { count: usize },
    #[error(
        "faithfulness: {count} triangles do not lie in the plane of their piece (first {first})"
    )]
    OffPlane { count: usize, first: u32 },
    #[error("faithfulness: {count} feature-sweep pieces whose plane does not contain their feature and edge (first {first})")]
    SweepPlane { count: usize, first: u32 },
    #[error("surface: {count} arrises shorter than T (shortest {shortest}, made by step {step} face {face:?})")]
    ShortArris {
        count: usize,
        shortest: f64,
        step: u32,
        face: Option<u32>,
    },
    #[error("surface: {count} face corners below α (sharpest {sharpest_deg}°, made by step {step} face {face:?})")]
    SharpCorner {
        count: usize,
        sharpest_deg: f64,
        step: u32,
        face: Option<u32>,
    },
}

impl Failure {
    /// The check's name (as in the JSON report).
    pub fn check(&self) -> &'static str {
        match self {
            Failure::EdgeIncidence { .. } => "edge_incidence",
            Failure::Orientation { .. } => "orientation",
            Failure::DuplicateTriangles { .. } => "duplicate_triangles",
            Failure::NonManifoldVertex { .. } => "non_manifold_vertex",
            Failure::EulerCharacteristic { .. } => "euler_characteristic",
            Failure::BoundaryLoops { .. } => "boundary_loops",
            Failure::BoundaryMismatch { .. } => "boundary_mismatch",
            Failure::SelfIntersection { .. } => "self_intersection",
            Failure::DegenerateTriangles { .. } => "degenerate_triangles",
            Failure::Buildability { .. } => "buildability",
            Failure::OffPlane { .. } => "off_plane",
            Failure::SweepPlane { .. } => "sweep_plane",
            Failure::ShortArris { .. } => "short_arris",
            Failure::SharpCorner { .. } => "sharp_corner",
        }
    }
}

/// The boundary check: how far the mesh's boundary is from the expected loop.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BoundaryReport {
    pub expected_points: usize,
    /// Largest distance of a boundary vertex from the expected polyline.
    pub max_deviation: f64,
    /// Expected points with no boundary vertex within the tolerance.
    pub missing_points: usize,
    pub tolerance: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Report {
    pub vertices: usize,
    pub edges: usize,
    pub triangles: usize,
    /// The same-point tolerance used (metres).
    pub tolerance: f64,
    pub manifold: ManifoldReport,
    pub disc: DiscReport,
    pub boundary: Option<BoundaryReport>,
    pub self_intersection: IntersectionReport,
    pub degenerate_triangles: Vec<u32>,
    pub buildability: Option<BuildabilityReport>,
    pub faithfulness: FaithfulnessReport,
    pub surface: SurfaceReport,
    pub failures: Vec<Failure>,
    /// Failed checks that are measured but not yet enforced (the surface check).
    pub advisory: Vec<Failure>,
}

impl Report {
    /// True when every invariant holds.
    pub fn ok(&self) -> bool {
        self.failures.is_empty()
    }

    /// Is a check of this name among the failures?
    pub fn failed(&self, check: &str) -> bool {
        self.failures.iter().any(|f| f.check() == check)
    }
}

/// Size of a mesh for tolerances: the largest distance from its bounding box's centre.
fn mesh_size(mesh: &Mesh) -> f64 {
    if mesh.positions.is_empty() {
        return 0.0;
    }
    let lo = mesh
        .positions
        .iter()
        .copied()
        .fold(DVec3::splat(f64::INFINITY), DVec3::min);
    let hi = mesh
        .positions
        .iter()
        .copied()
        .fold(DVec3::splat(f64::NEG_INFINITY), DVec3::max);
    mesh.size_about((lo + hi) * 0.5)
}

/// Check every invariant of the SPEC on `mesh`. `expected_boundary` is the closed
/// polyline of the segment composition at s = d (`solution::expected_boundary`); the
/// context (skeleton and step log) enables buildability and the sweep-plane check.
pub fn validate(
    mesh: &Mesh,
    expected_boundary: Option<&[DVec3]>,
    context: Option<SolveContext<'_>>,
    params: &Params,
) -> Report {
    let tol = crate::tolerance::weld_tolerance(mesh_size(mesh));
    let mut failures = Vec::new();
    let degenerate_triangles = degenerate(mesh, tol);
    if let Some(&first) = degenerate_triangles.first() {
        failures.push(Failure::DegenerateTriangles {
            count: degenerate_triangles.len(),
            first,
        });
    }
    // Geometric checks only see triangles whose indices exist.
    let nv = mesh.positions.len() as u32;
    let sane;
    let mesh = if mesh.triangles.iter().all(|t| t.iter().all(|&i| i < nv)) {
        mesh
    } else {
        let keep: Vec<usize> = (0..mesh.triangles.len())
            .filter(|&t| mesh.triangles[t].iter().all(|&i| i < nv))
            .collect();
        sane = Mesh {
            positions: mesh.positions.clone(),
            triangles: keep.iter().map(|&t| mesh.triangles[t]).collect(),
            triangle_piece: keep
                .iter()
                .filter_map(|&t| mesh.triangle_piece.get(t).copied())
                .collect(),
            pieces: mesh.pieces.clone(),
        };
        &sane
    };
    // one edge table and one set of boundary loops for every check that reads them
    let table = edges::EdgeTable::new(&mesh.triangles);
    let loops = table.boundary_loops();
    let (manifold, edges) = manifold::check_manifold(mesh, &table, &mut failures);
    let disc = manifold::check_disc(mesh, edges, &loops, &mut failures);
    let boundary = expected_boundary
        .map(|e| manifold::check_boundary(mesh, &loops, e, 100.0 * tol, &mut failures));
    let self_intersection = intersect::check_self_intersection(mesh, tol, &mut failures);
    let buildability =
        context.map(|c| buildable::check_buildability(c.skeleton, c.log, params, &mut failures));
    let faithfulness = faithful::check_faithfulness(mesh, context, 100.0 * tol, &mut failures);
    let surface =
        surface::measure_surface_with(mesh, &table, context.map(|c| c.skeleton), params, tol);
    let advisory = surface_failures(&surface);
    Report {
        vertices: mesh.positions.len(),
        edges,
        triangles: mesh.triangles.len(),
        tolerance: tol,
        manifold,
        disc,
        boundary,
        self_intersection,
        degenerate_triangles,
        buildability,
        faithfulness,
        surface,
        failures,
        advisory,
    }
}

/// The surface check's failures, each naming the step and face of its worst case (the
/// latest piece beside it: the earlier one was there first).
fn surface_failures(s: &SurfaceReport) -> Vec<Failure> {
    let mut out = Vec::new();
    let latest = |refs: &mut dyn Iterator<Item = &PieceRef>| {
        refs.max_by_key(|r| r.step)
            .map_or((0, None), |r| (r.step, r.face))
    };
    if let Some(a) = s
        .short_arrises
        .iter()
        .min_by(|a, b| a.length.total_cmp(&b.length))
    {
        let (step, face) = latest(&mut a.sides.iter().flatten());
        out.push(Failure::ShortArris {
            count: s.short_arrises.len(),
            shortest: a.length,
            step,
            face,
        });
    }
    if let Some(c) = s
        .sharp_corners
        .iter()
        .min_by(|a, b| a.angle_deg.total_cmp(&b.angle_deg))
    {
        let (step, face) = latest(&mut c.pieces.iter());
        out.push(Failure::SharpCorner {
            count: s.sharp_corners.len(),
            sharpest_deg: c.angle_deg,
            step,
            face,
        });
    }
    out
}

/// Triangles with a repeated or out-of-range index, or a height below `tol`.
fn degenerate(mesh: &Mesh, tol: f64) -> Vec<u32> {
    let nv = mesh.positions.len() as u32;
    (0..mesh.triangles.len())
        .filter(|&t| {
            let [a, b, c] = mesh.triangles[t];
            if a >= nv || b >= nv || c >= nv || a == b || b == c || a == c {
                return true;
            }
            let [pa, pb, pc] = [a, b, c].map(|i| mesh.positions[i as usize]);
            let longest = (pb - pa)
                .length()
                .max((pc - pb).length())
                .max((pa - pc).length());
            mesh.triangle_cross(t).length() <= tol * longest
        })
        .map(|t| t as u32)
        .collect()
}
