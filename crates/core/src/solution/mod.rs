//! The corner solution (§7.3): the pieces swept in every step, mapped to 3d, stitched
//! along the joints and closed by the cap, as one indexed triangle mesh.
//!
//! Mesh layout (also what crosses to JS): `positions` xyz, `triangles` counter-clockwise
//! seen from outside, `triangle_piece[t]` indexes `pieces`.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::contract::PieceKind;
use crate::error::ErrorKind;

/// The planar piece a triangle was swept from (faithfulness, SPEC invariants).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeshPiece {
    pub kind: PieceKind,
    pub owner_edge: Option<u32>,
    pub face: Option<u32>,
    pub step: u32,
    pub feature: Option<u32>,
    /// Plane of the piece: `normal · p = offset`.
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
pub fn build(
    _skeleton: &crate::skeleton::CornerSkeleton,
    _log: &crate::contract::StepLog,
    _params: &crate::config::Params,
) -> Result<Mesh, SolutionError> {
    Err(SolutionError::NotImplemented("corner solution"))
}
