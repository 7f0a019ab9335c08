//! Procedural shape contraction (§8, §9.3): repeatedly choose the HBP, else the
//! contractible feature, with the lowest preservation score over all faces, and apply
//! the matching procedure. Every step is recorded in the step log.

use crate::error::ErrorKind;
use crate::feature::FeatureCollection;
pub use crate::steplog::{FacePoint, PieceKind, Procedure, Step, StepLog, SweptPiece};

pub mod check;
pub mod close;
mod engine;
pub mod overlap;
pub mod select;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContractError {
    #[error("face {face}, feature {feature:?}: rule {rule}: {message}")]
    Unsolvable {
        face: u32,
        feature: Option<u32>,
        rule: String,
        message: String,
    },
    #[error("contraction did not finish within {0} steps")]
    StepCap(usize),
    #[error("not implemented yet: {0}")]
    NotImplemented(&'static str),
    #[error("internal error in contraction (please file an issue): {0}")]
    Internal(String),
}

impl ContractError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            ContractError::Unsolvable { .. } | ContractError::StepCap(_) => ErrorKind::Unsolvable,
            ContractError::NotImplemented(_) => ErrorKind::NotImplemented,
            ContractError::Internal(_) => ErrorKind::Internal,
        }
    }
}

/// Contract every face's collection until the corner can be capped (§8, §9.3).
/// See docs/ALGORITHM.md §8 for the rules and where each lives.
pub fn contract(
    skeleton: &crate::skeleton::CornerSkeleton,
    collections: &[FeatureCollection],
    params: &crate::config::Params,
) -> Result<StepLog, ContractError> {
    engine::contract(skeleton, collections, params)
}
