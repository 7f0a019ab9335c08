//! The step log of a contraction (§8, §9.3): every step's procedure, the features it chose
//! and why, and the pieces it swept. Written by `contract`, read by `solution` (the pieces
//! become the mesh), `validate` and the 2d view (`annotate`). Its own room above `feature`
//! (a step carries the face's collection after it) and below `contract`, so the readers
//! do not depend on the engine.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::feature::FeatureCollection;

pub mod annotate;

/// The procedure a step applied (§8.1, §8.2, §9.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Procedure {
    FullHorizontal,
    FullSlanted,
    /// A vertical feature or one of infinite contraction length eliminated as a side effect.
    SideEffect,
    /// A partial contraction to T: a full one would leave an angle below α between the new
    /// neighbours (§8.1, Fig. 8.3), or, as the last resort, nothing else is left.
    PartialToT,
    /// A partial contraction limited where the feature in its reach (the neighbour its
    /// lower end slides along) is T, which would vanish first (§9.3.1, tests 21C and 31H):
    /// the reach-triggered hole closing follows.
    ReachLimited,
    HoleClosing,
    HbpContraction,
    IlpShapeExtraction,
    /// A contraction limited so that an overflow potential (Def. 7.5, §8.2) stays ≥ T.
    OfpLimited,
    /// A contraction limited beyond base line length zero where an end feature, clipped
    /// by the other joint, is T (§8.2 "potential ≥ T" applied to the joints; no OFP).
    JointLimited,
    /// A contraction limited where an inner vertex that would cross a joint is T from it
    /// and no OFP stands at it (the vertex is no external nose, Def. 7.5).
    OverflowLimited,
    /// A contraction limited so the face's joint points stop where the neighbour's joints
    /// meet on the seam (partial overlapping beyond base line length zero, §7.3).
    OverlapLimited,
    /// A contraction limited so the face's joint point stops at its neighbour's stop on
    /// their shared seam, where it would otherwise run past it by less than T (an arris
    /// shorter than T beside the cap in 3d; docs/ALGORITHM.md, "Seam stops").
    SeamStopLimited,
    ParentChild,
    Merge,
    BeyondZero,
    FinalPartial,
    Cap,
}

/// What kind of surface piece a swept polygon is (the validator's faithfulness check).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct FacePoint {
    pub s: f64,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 2]"))]
    pub p: DVec2,
}

/// One planar polygon swept during a step, in face coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
    /// For `BeyondZero`: the contraction it was (`FullHorizontal`, `FullSlanted` or
    /// `SideEffect`) before the base line passed zero (Figs. 7.9–7.12).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub beyond_zero_of: Option<Procedure>,
    /// For `Cap`: what the cap closed, filled in by the corner solution
    /// (`solution::record_cap`), absent until then.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub cap: Option<CapRecord>,
}

/// The cap's geometry and share of the corner solution (Fig. 9.28): what no §8 rule closed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CapRecord {
    /// Area share of the cap pieces in the whole corner solution.
    pub share: f64,
    /// Area of the cap (m²).
    pub area: f64,
    /// The cap's triangles in 3d, counter-clockwise seen from outside.
    #[cfg_attr(feature = "ts", ts(as = "Vec<[[f64; 3]; 3]>"))]
    pub triangles: Vec<[glam::DVec3; 3]>,
}

impl Step {
    /// A step that moves no section (δa = δh = 0, s unchanged): hole closing, chord
    /// replacement, merge and cap. Its index and pieces are set by the caller.
    pub(crate) fn still(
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
            beyond_zero_of: None,
            cap: None,
        }
    }
}

/// The whole step log: the collections before the first step and every step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct StepLog {
    pub initial: Vec<FeatureCollection>,
    pub steps: Vec<Step>,
    /// The collections after the last step, one per face.
    pub last: Vec<FeatureCollection>,
}
