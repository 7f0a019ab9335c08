//! Solve every corner of a building with its edges' details (issue 10, step 2): one
//! `CornerConfig` per corner, d chosen per corner, `pipeline::solve_config`.

use serde::Serialize;

use super::config::{BuildingConfig, EdgeAssign};
use crate::config::{AssignRef, CornerConfig, DetailKey, ExplicitSkeleton, MirroredAssign, SkeletonSpec, CORNER_FORMAT};
use crate::skeleton::extract::BuildingSkeleton;
use crate::skeleton::CornerSkeleton;
use crate::Solved;

/// A solved corner, in the normalised skeleton order, with the building's names for its
/// edges and faces.
#[derive(Debug, Clone)]
pub struct SolvedCorner {
    pub corner: u32,
    pub solved: Solved,
    /// Per normalised skeleton edge: the building edge.
    pub edges: Vec<u32>,
    /// Per normalised skeleton face: the building face, when known.
    pub faces: Vec<Option<u32>>,
}

/// What happened at one corner (the summary lists every corner).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CornerOutcome {
    pub corner: u32,
    pub solved: bool,
    pub d: Option<f64>,
    pub vertices: usize,
    pub triangles: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kind: Option<crate::ErrorKind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
}

fn failed(corner: u32, d: Option<f64>, kind: crate::ErrorKind, message: String) -> CornerOutcome {
    CornerOutcome { corner, solved: false, d, vertices: 0, triangles: 0, kind: Some(kind), message: Some(message) }
}

/// The assignment of every building edge: `config.assign` (or `defaults` where it has no
/// entry), then `config.overrides` in order.
pub fn effective_assignment(config: &BuildingConfig, defaults: &[EdgeAssign]) -> Vec<EdgeAssign> {
    let mut out: Vec<EdgeAssign> = defaults.to_vec();
    for a in config.assign.iter().chain(config.overrides.iter()) {
        if let Some(slot) = out.get_mut(a.edge as usize) {
            *slot = a.clone();
        }
    }
    out
}

/// d of a corner: what its details need (§4: the diameter of the smallest circle around
/// v0 enclosing every contour point, `compose::default_d`), which must not exceed
/// `d_share` × its shortest edge, so that the two corners of an edge never overlap
/// (d_A + d_B ≤ 2·d_share·L < L). Err names the edge and the lengths.
fn corner_d(b: &BuildingSkeleton, corner: u32, details: &[crate::detail::Detail], d_share: f64) -> Result<f64, String> {
    let need = crate::compose::default_d(details);
    let c = &b.corners[corner as usize];
    for &e in &c.edges {
        let edge = &b.edges[e as usize];
        if need > d_share * edge.length {
            return Err(format!(
                "edge {e} (corners {:?}) is too short for its corners' details: length {:.4} m, corner {corner} needs d = {need:.4} m, at most {d_share} × length = {:.4} m",
                edge.corners,
                edge.length,
                d_share * edge.length
            ));
        }
    }
    Ok(need)
}

/// Solve every corner; a corner that cannot be solved gives a message, the others go on.
pub fn solve_corners(b: &BuildingSkeleton, config: &BuildingConfig, assign: &[EdgeAssign], file: &str) -> (Vec<SolvedCorner>, Vec<CornerOutcome>) {
    let mut solved = Vec::new();
    let mut outcomes = Vec::new();
    for (ci, c) in b.corners.iter().enumerate() {
        let ci = ci as u32;
        let place = format!("{file}: corner {ci} at ({:.3}, {:.3}, {:.3})", c.skeleton.top.x, c.skeleton.top.y, c.skeleton.top.z);
        match solve_one(b, config, assign, ci, &place) {
            Ok((s, d)) => {
                outcomes.push(CornerOutcome { corner: ci, solved: true, d: Some(d), vertices: s.solved.mesh.positions.len(), triangles: s.solved.mesh.triangles.len(), kind: None, message: None });
                solved.push(s);
            }
            Err((kind, d, message)) => outcomes.push(failed(ci, d, kind, format!("{place}: {message}"))),
        }
    }
    (solved, outcomes)
}

type Failed = (crate::ErrorKind, Option<f64>, String);

fn solve_one(b: &BuildingSkeleton, config: &BuildingConfig, assign: &[EdgeAssign], ci: u32, place: &str) -> Result<(SolvedCorner, f64), Failed> {
    use crate::ErrorKind::*;
    let c = &b.corners[ci as usize];
    let explicit = ExplicitSkeleton { top: c.skeleton.top.to_array(), edges: c.skeleton.edges.iter().map(|e| e.to_array()).collect(), reflex_faces: Vec::new() };
    let normalised = CornerSkeleton::from_spec(&explicit).map_err(|e| (e.kind(), None, e.to_string()))?;
    let order = &normalised.order;
    let n = order.len();
    let written_face = |j: usize| -> Option<u32> {
        // Normalised face j lies between written edges order[j] and order[j+1].
        let (p, q) = (order[j], order[(j + 1) % n]);
        let w = if (p + 1) % n == q { p } else { q };
        c.faces.get(w).copied().flatten()
    };
    let edges: Vec<u32> = order.iter().map(|&w| c.edges[w]).collect();
    let faces: Vec<Option<u32>> = (0..n).map(written_face).collect();
    let mut sources = Vec::new();
    let mut refs = Vec::new();
    for (i, &e) in edges.iter().enumerate() {
        let a = assign.get(e as usize).ok_or((Internal, None, format!("no assignment for edge {e}")))?;
        let Some(source) = &a.detail else {
            return Err((NotImplemented, None, format!("edge {e} has no detail: {}", a.reason.as_deref().unwrap_or("none assigned"))));
        };
        let after = faces[i];
        let mirror = after.is_some_and(|f| f != a.axis1_face);
        sources.push(source.clone());
        refs.push((i, AssignRef::Mirrored(MirroredAssign { detail: DetailKey::Index(i as u32), mirror })));
    }
    // The CornerConfig lists assignments in written edge order.
    let mut assign_written = vec![AssignRef::Index(0); n];
    let mut details_written = vec![sources[0].clone(); n];
    for (i, r) in refs {
        assign_written[order[i]] = match r {
            AssignRef::Mirrored(m) => AssignRef::Mirrored(MirroredAssign { detail: DetailKey::Index(order[i] as u32), mirror: m.mirror }),
            other => other,
        };
        details_written[order[i]] = sources[i].clone();
    }
    let mut corner_config = CornerConfig { format: CORNER_FORMAT.into(), skeleton: SkeletonSpec::Explicit(explicit), details: details_written, assign: assign_written, params: config.params.clone(), step: None };
    let resolved = crate::config::resolve_details(&corner_config, place).map_err(|e| (e.kind(), None, e.to_string()))?;
    let d = match config.params.d {
        Some(d) => d,
        None => corner_d(b, ci, &resolved, config.d_share).map_err(|m| (BadInput, None, m))?,
    };
    corner_config.params.d = Some(d);
    let solved = crate::solve_config(&corner_config, place).map_err(|e| (e.kind(), Some(d), e.to_string()))?;
    Ok((SolvedCorner { corner: ci, solved, edges, faces }, d))
}
