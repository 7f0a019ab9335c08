//! The whole building (thesis Abstract, §4, Fig. 1.1 d): every corner solved
//! with its edges' details, the edge sweeps between neighbouring corner solutions, the
//! plain face interiors, one mesh, validated as a whole.
//!
//! Steps: `config` (`cornerfold-building/1`), `assign` (default detail by edge type and
//! the axis-1 face rule), `corners` (d per corner, one `CornerConfig` per corner,
//! `pipeline::solve_config`), `stitch` (edge sweeps, face interiors, one mesh).
//! docs/ALGORITHM.md, "The building", records the decisions.

use serde::Serialize;

pub mod assign;
mod boundary;
mod builder;
pub mod cityjson;
mod clip;
pub mod compound;
pub mod config;
pub mod corners;
mod faces;
pub mod ifc;
mod narrow;
mod sections;
mod short_edge;
pub mod staged;
pub mod stitch;
mod sweep;
mod weld;

pub use assign::{default_assignment, uniform_assignment};
pub use builder::{Faceted, PieceRole};
pub use config::{parse_building_config, BuildingConfig, EdgeAssign, ModelRef};
pub use corners::CornerOutcome;
pub use narrow::is_narrow_part;

use crate::skeleton::extract::BuildingSkeleton;
use crate::solution::Mesh;
use crate::validate::{Failure, Report};

/// The verdict on the whole building mesh.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildingVerdict {
    pub vertices: usize,
    pub triangles: usize,
    /// V − E + F of the whole mesh (2 for a closed genus-0 surface).
    pub euler_characteristic: i64,
    pub boundary_edges: usize,
    pub boundary_loops: usize,
    /// Connected parts of the mesh (10 for a street of detached houses).
    pub components: usize,
    /// No boundary edge, χ = 2 per part (each part a closed genus-0 surface, as the
    /// conceptual models are), and every other check of the validator passed.
    pub closed_manifold: bool,
    pub ok: bool,
    /// The validator's failures other than its one-disc checks (`euler_characteristic`,
    /// `boundary_loops`, which a corner solution needs and a building does not).
    pub failures: Vec<Failure>,
}

#[derive(Debug, Clone, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildingSolved {
    pub assign: Vec<EdgeAssign>,
    pub corners: Vec<CornerOutcome>,
    /// Edges not swept and faces not built, with the reason.
    pub messages: Vec<String>,
    /// Face interiors built faceted, as the model warps them (docs/ALGORITHM.md, "A
    /// warped face").
    pub faceted: Vec<Faceted>,
    #[serde(skip)]
    pub mesh: Mesh,
    pub roles: Vec<PieceRole>,
    #[serde(skip)]
    pub report: Report,
    pub verdict: BuildingVerdict,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BuildingError {
    #[error("{file}: the model has no corner (no point where three or more sharp edges meet): there is nothing to solve")]
    NoCorners { file: String },
}

/// Solve a building: its skeleton (extracted by the caller) and configuration. Every
/// corner that can be solved is; the rest are named in `corners` and `messages`.
pub fn solve_building(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    file: &str,
) -> Result<BuildingSolved, BuildingError> {
    if b.corners.is_empty() && !b.open_without_corners() {
        return Err(BuildingError::NoCorners { file: file.into() });
    }
    let (local, origin) = local_frame(b);
    let assign = assignment(&local, config);
    let (solved, outcomes) = corners::solve_corners(&local, config, &assign, file, origin);
    Ok(assemble(&local, config, assign, &solved, outcomes, origin))
}

/// Every edge's detail (docs/ALGORITHM.md, "The building", step 1): the default by edge
/// type, then the configuration's `assign` and `overrides`, then the edges too short for
/// their default detail at any per-edge d given the plain layer (`short_edge::plain_where_short`:
/// it measures the corners with the user's choices in place and never changes them).
pub(crate) fn assignment(local: &BuildingSkeleton, config: &BuildingConfig) -> Vec<EdgeAssign> {
    let mut assign = corners::effective_assignment(config, &default_assignment(local));
    short_edge::plain_where_short(local, config, &mut assign);
    short_edge::plain_beside_short(local, config, &mut assign);
    assign
}

/// The building in its local frame (docs/ALGORITHM.md, "The building", "Local frame"):
/// the skeleton moved by −origin (`BuildingSkeleton::local_origin`), and the origin. Every
/// corner, sweep and check works there; `assemble` moves the mesh back.
pub(crate) fn local_frame(b: &BuildingSkeleton) -> (BuildingSkeleton, glam::DVec3) {
    let origin = b.local_origin();
    (b.translated(-origin), origin)
}

/// The mesh moved from the local frame back to the input's coordinates (positions and
/// the pieces' planes).
fn to_input_frame(mesh: &mut Mesh, origin: glam::DVec3) {
    if origin == glam::DVec3::ZERO {
        return;
    }
    for p in &mut mesh.positions {
        *p += origin;
    }
    for piece in &mut mesh.pieces {
        piece.offset += piece.normal.dot(origin);
    }
}

/// The edge sweeps and face interiors between the solved corners, one mesh, validated as
/// a whole (in the local frame: `b` and `solved` are there), then moved back by `origin`:
/// the last step of `solve_building` and of `staged::finish`.
pub(crate) fn assemble(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: Vec<EdgeAssign>,
    solved: &[corners::SolvedCorner],
    outcomes: Vec<CornerOutcome>,
    origin: glam::DVec3,
) -> BuildingSolved {
    let mut stitched = stitch::stitch(b, solved, &assign, &config.params);
    let report = crate::validate::validate(&stitched.mesh, None, None, &config.params);
    let failures: Vec<Failure> = report
        .failures
        .iter()
        .filter(|f| {
            !matches!(
                f,
                Failure::EulerCharacteristic { .. } | Failure::BoundaryLoops { .. }
            )
        })
        .cloned()
        .collect();
    let all_solved = outcomes.iter().all(|o| o.solved) && stitched.messages.is_empty();
    let components = components(&stitched.mesh);
    let closed = report.manifold.boundary_edges == 0
        && report.disc.euler_characteristic == 2 * components as i64
        && failures.is_empty();
    to_input_frame(&mut stitched.mesh, origin);
    let verdict = BuildingVerdict {
        vertices: report.vertices,
        triangles: report.triangles,
        euler_characteristic: report.disc.euler_characteristic,
        boundary_edges: report.manifold.boundary_edges,
        boundary_loops: report.disc.boundary_loops,
        components,
        closed_manifold: closed,
        ok: closed && all_solved,
        failures,
    };
    BuildingSolved {
        assign,
        corners: outcomes,
        messages: stitched.messages,
        faceted: stitched.faceted,
        mesh: stitched.mesh,
        roles: stitched.roles,
        report,
        verdict,
    }
}

/// The number of connected parts of a mesh (triangles joined by shared vertices).
fn components(mesh: &Mesh) -> usize {
    let mut parent: Vec<u32> = (0..mesh.positions.len() as u32).collect();
    fn root(parent: &mut [u32], mut v: u32) -> u32 {
        while parent[v as usize] != v {
            parent[v as usize] = parent[parent[v as usize] as usize];
            v = parent[v as usize];
        }
        v
    }
    for t in &mesh.triangles {
        for k in 1..3 {
            let (a, b) = (root(&mut parent, t[0]), root(&mut parent, t[k]));
            parent[a.max(b) as usize] = a.min(b);
        }
    }
    let mut used = vec![false; mesh.positions.len()];
    for t in &mesh.triangles {
        for &v in t {
            used[v as usize] = true;
        }
    }
    (0..mesh.positions.len() as u32)
        .filter(|&v| used[v as usize] && root(&mut parent, v) == v)
        .count()
}
