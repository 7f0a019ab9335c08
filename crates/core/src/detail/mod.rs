//! Detail descriptions (§5): directed contours in the plane of the two structural axes.
//!
//! Frame (see docs/formats.md): origin `v0` where the axes cross; axis 1 along +x (it lies
//! in the face *after* the edge, F_i); axis 2 at angle θ measured *clockwise* from axis 1,
//! direction (cos θ, −sin θ) (it lies in the face *before* the edge, F_{i−1}). The building
//! occupies the wedge between the axes; +y is the outward normal of axis 1's face, so the
//! construction layers of a roof edge are drawn above y = 0, as on a section drawing.

use glam::DVec2;
use serde::{Deserialize, Serialize};

use crate::error::ErrorKind;

/// Orientation class of a segment relative to the structural axes (Table 5.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Orientation {
    /// `=`: parallel to axis 1.
    #[serde(rename = "=")]
    ParallelAxis1,
    /// `|`: parallel to axis 2.
    #[serde(rename = "|")]
    ParallelAxis2,
    /// `<`: at an angle to both axes.
    #[serde(rename = "<")]
    Angled,
}

/// The human-confirmed descriptor of one contour segment (Tables 5.1/5.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegmentDescriptor {
    pub orientation: Orientation,
    /// Fixed-shape group (`f`), fixed in pose to axis 1 and v0 (§5.3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fixed_shape: Option<u32>,
    /// Parent of the pair with this id (`p`, §8.2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub parent: Option<u32>,
    /// Child (Kind) of the pair with this id (`k`, §8.2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub child: Option<u32>,
    /// Significant (`S` in Table 5.1), e.g. `vol` segments.
    #[serde(default)]
    pub significant: bool,
}

/// One directed polyline of a detail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Contour {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    pub points: Vec<DVec2>,
    /// `segments[k]` describes `points[k] → points[k+1]`.
    pub segments: Vec<SegmentDescriptor>,
}

/// A detail description at one structural-axes angle θ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Detail {
    pub name: String,
    /// Angle between the structural axes in degrees for which `contours` are drawn.
    pub theta_deg: f64,
    /// The first contour is the envelope that the contraction uses (docs/ALGORITHM.md).
    pub contours: Vec<Contour>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DetailError {
    #[error("{file}: {place}: {message}")]
    Invalid { file: String, place: String, message: String },
    #[error("internal error in detail template (please file an issue): {0}")]
    Internal(String),
}

impl DetailError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            DetailError::Invalid { .. } => ErrorKind::BadInput,
            DetailError::Internal(_) => ErrorKind::Internal,
        }
    }
}

/// Placeholder so the frame convention is written once in code: the unit direction of
/// axis 2 for an axes angle θ (radians).
pub fn axis2_direction(theta: f64) -> DVec2 {
    DVec2::new(theta.cos(), -theta.sin())
}
