//! The corner solution (§7.3): the pieces swept in every step, mapped to 3d, stitched
//! along the joints and closed by the cap, as one indexed triangle mesh.
//!
//! Mesh layout (also what crosses to JS): `positions` xyz, `triangles` counter-clockwise
//! seen from outside, `triangle_piece[t]` indexes `pieces`.
//!
//! Tolerance policy: every "same point" decision uses `weld_tolerance(size)`, relative to
//! the corner's size (the largest distance of a piece vertex from the top), never an
//! absolute epsilon; see docs/ALGORITHM.md "Corner solution".

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::error::ErrorKind;
use crate::steplog::PieceKind;

mod assemble;
mod boundary;
mod cap;
mod cap_ears;
mod cdt;
mod faces;
pub mod topology;

pub use crate::geom::triangulate::triangulate_polygon;
pub use crate::tolerance::weld_tolerance;
/// Vertices no triangle uses dropped, the rest in order (also after the building's plane cut).
pub(crate) use assemble::compact;
pub use boundary::{distance_to_loop, expected_boundary};
pub use cdt::triangulate_region;
pub use faces::PlanarFace;

/// The planar piece a triangle was swept from (faithfulness, SPEC invariants).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MeshPiece {
    pub kind: PieceKind,
    pub owner_edge: Option<u32>,
    pub face: Option<u32>,
    pub step: u32,
    pub feature: Option<u32>,
    /// Plane of the piece: `normal · p = offset`.
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub normal: DVec3,
    pub offset: f64,
}

#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Mesh {
    pub positions: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
    pub triangle_piece: Vec<u32>,
    pub pieces: Vec<MeshPiece>,
}

impl Mesh {
    /// FNV-1a (64 bit) over the little-endian bits of every position coordinate, then
    /// every triangle index, as 16 hex digits: equal hashes ⇔ bit-identical geometry
    /// (the determinism check native ↔ WASM).
    pub fn hash(&self) -> String {
        const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
        const PRIME: u64 = 0x0000_0100_0000_01b3;
        let mut h = OFFSET;
        let mut eat = |bytes: &[u8]| {
            for &b in bytes {
                h ^= u64::from(b);
                h = h.wrapping_mul(PRIME);
            }
        };
        for p in &self.positions {
            for c in [p.x, p.y, p.z] {
                eat(&c.to_bits().to_le_bytes());
            }
        }
        for t in &self.triangles {
            for i in t {
                eat(&i.to_le_bytes());
            }
        }
        format!("{h:016x}")
    }

    /// Twice the area vector of triangle `t` (its direction is the outward normal).
    pub fn triangle_cross(&self, t: usize) -> DVec3 {
        let [a, b, c] = self.triangles[t].map(|i| self.positions[i as usize]);
        (b - a).cross(c - a)
    }

    /// Largest distance of a vertex from `center` (the corner's size for tolerances).
    pub fn size_about(&self, center: DVec3) -> f64 {
        self.positions
            .iter()
            .map(|p| (*p - center).length())
            .fold(0.0, f64::max)
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolutionError {
    #[error("face {face}: {message}")]
    Unsolvable { face: u32, message: String },
    #[error("not implemented yet: {0}")]
    NotImplemented(&'static str),
    #[error("internal error in corner solution (please file an issue): {0}")]
    Internal(String),
}

impl SolutionError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            SolutionError::Unsolvable { .. } => ErrorKind::Unsolvable,
            SolutionError::NotImplemented(_) => ErrorKind::NotImplemented,
            SolutionError::Internal(_) => ErrorKind::Internal,
        }
    }
}

/// Build the corner solution from the step log (§7.3): sweep, stitch, cap.
///
/// 1. every step's swept pieces are mapped to 3d (`FaceFrame::point`) and welded;
/// 2. every piece edge is split at the welded vertices lying on it (the other face's
///    event points on the shared seam: no T-junctions);
/// 3. every piece is triangulated in its own plane (ear clipping), zero-area pieces
///    are dropped;
/// 4. what is left open besides the outer boundary (the last sections of the faces and
///    the seam segments between them) is closed by the cap (`params.cap`).
pub fn build(
    skeleton: &crate::skeleton::CornerSkeleton,
    log: &crate::steplog::StepLog,
    params: &crate::config::Params,
) -> Result<Mesh, SolutionError> {
    if skeleton.n() < 3 {
        return Err(SolutionError::Internal(format!(
            "corner skeleton with {} edges",
            skeleton.n()
        )));
    }
    let mut mesh = assemble::assemble(skeleton, log)?;
    let outer = expected_boundary(skeleton, log);
    let cap_step = log
        .steps
        .iter()
        .find(|s| s.procedure == crate::steplog::Procedure::Cap)
        .map(|s| s.index);
    let cap_step = cap_step.unwrap_or(log.steps.len() as u32);
    cap::close_openings(&mut mesh, &outer, skeleton, params.cap, cap_step)?;
    Ok(mesh)
}

/// Record in the log's `Cap` step what the cap closed in `mesh` (Fig. 9.28): its
/// triangles and their share of the area, and the share in the step's reason, so that the
/// log says how much no §8 rule closed.
pub fn record_cap(log: &mut crate::steplog::StepLog, mesh: &Mesh) {
    let Some(step) = log
        .steps
        .iter_mut()
        .find(|s| s.procedure == crate::steplog::Procedure::Cap)
    else {
        return;
    };
    let mut total = 0.0;
    let mut area = 0.0;
    let mut triangles = Vec::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let a = 0.5 * mesh.triangle_cross(t).length();
        total += a;
        let is_cap = mesh
            .triangle_piece
            .get(t)
            .and_then(|&p| mesh.pieces.get(p as usize))
            .is_some_and(|p| p.kind == PieceKind::Cap);
        if is_cap {
            area += a;
            triangles.push(tri.map(|i| mesh.positions[i as usize]));
        }
    }
    let share = if total > 0.0 { area / total } else { 0.0 };
    step.reason.push_str(&format!(
        "; the cap closes {:.2} % of the corner's area ({} triangles)",
        100.0 * share,
        triangles.len()
    ));
    step.cap = Some(crate::steplog::CapRecord {
        share,
        area,
        triangles,
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hash_changes_with_one_bit() {
        let mut m = Mesh {
            positions: vec![DVec3::ZERO, DVec3::X, DVec3::Y],
            triangles: vec![[0, 1, 2]],
            ..Default::default()
        };
        let h1 = m.hash();
        assert_eq!(h1.len(), 16);
        m.positions[1].x = f64::from_bits(1.0f64.to_bits() + 1);
        assert_ne!(h1, m.hash());
        // FNV-1a of no bytes is the offset basis.
        assert_eq!(Mesh::default().hash(), "cbf29ce484222325");
    }
}
