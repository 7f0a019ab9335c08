//! Procedural shape contraction (§8, §9.3): repeatedly choose the HBP, else the
//! contractible feature, with the lowest preservation score over all faces, and apply
//! the matching procedure. Every step is recorded in the step log.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::error::ErrorKind;
use crate::feature::FeatureCollection;

pub mod check;
pub mod close;
mod engine;
pub mod overlap;
pub mod select;

/// The procedure a step applied (§8.1, §8.2, §9.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Procedure {
    FullHorizontal,
    FullSlanted,
    /// A vertical feature or one of infinite contraction length eliminated as a side effect.
    SideEffect,
    PartialToT,
    HoleClosing,
    HbpContraction,
    IlpShapeExtraction,
    OfpLimited,
    /// A contraction limited so the face's joint points stop where the neighbour's joints
    /// meet on the seam (partial overlapping beyond base line length zero, §7.3).
    OverlapLimited,
    ParentChild,
    Merge,
    BeyondZero,
    FinalPartial,
    Cap,
}

/// What kind of surface piece a swept polygon is (the validator's faithfulness check).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PieceKind {
    /// Swept by a feature: its segment and the edge its side moved along.
    FeatureSweep,
    /// The polygon closed by the hole closing procedure (§8.1).
    HoleClosing,
    /// A capping polygon of shape extraction (§8.2).
    Capping,
    /// The cap that closes the corner (Fig. 9.28).
    Cap,
}

/// A point of a face's segment plane at parameter `s` (maps to 3d by `FaceFrame::point`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FacePoint {
    pub s: f64,
    pub p: DVec2,
}

/// One planar polygon swept during a step, in face coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweptPiece {
    pub kind: PieceKind,
    pub face: u32,
    /// Id of the feature that swept it, when there is one.
    pub feature: Option<u32>,
    pub owner_edge: Option<u32>,
    /// Counter-clockwise seen from outside; consecutive duplicates removed.
    pub polygon: Vec<FacePoint>,
}

/// One step of the contraction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Step {
    pub index: u32,
    pub face: u32,
    pub procedure: Procedure,
    /// Feature ids chosen (several when exact ties contract together).
    pub chosen: Vec<u32>,
    /// Why: score, contraction length, the limiting potential or neighbour, in words.
    pub reason: String,
    pub score: f64,
    pub contraction_length: f64,
    /// Upper limit from potentials (`None` = infinite).
    pub limit: Option<f64>,
    pub delta_a: f64,
    pub delta_h: f64,
    pub s_before: f64,
    pub s_after: f64,
    pub pieces: Vec<SweptPiece>,
    /// The face's collection after the step.
    pub after: FeatureCollection,
    /// §8 rules that knowingly allowed a feature < T or an angle < α in this step.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub allowances: Vec<String>,
}

impl Step {
    /// A step that moves no section (δa = δh = 0, s unchanged): hole closing, chord
    /// replacement, merge and cap. Its index and pieces are set by the caller.
    fn still(
        face: u32,
        procedure: Procedure,
        chosen: Vec<u32>,
        reason: String,
        s: f64,
        after: FeatureCollection,
    ) -> Step {
        Step {
            index: 0,
            face,
            procedure,
            chosen,
            reason,
            score: 0.0,
            contraction_length: 0.0,
            limit: None,
            delta_a: 0.0,
            delta_h: 0.0,
            s_before: s,
            s_after: s,
            pieces: Vec::new(),
            after,
            allowances: Vec::new(),
        }
    }
}

/// The whole step log: the collections before the first step and every step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepLog {
    pub initial: Vec<FeatureCollection>,
    pub steps: Vec<Step>,
    /// The collections after the last step, one per face.
    pub last: Vec<FeatureCollection>,
}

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
