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

/// Buildability thresholds of §5.3 (Fig. 5.6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Buildability {
    /// Minimal segment length T (metres).
    pub t: f64,
    /// Minimal angle α (degrees).
    pub alpha_deg: f64,
}

/// Parse a `cornerfold-detail/1` JSON document; `file` names it in errors.
pub fn parse_detail_json(bytes: &[u8], file: &str) -> Result<Detail, DetailError> {
    let value: serde_json::Value = serde_json::from_slice(bytes).map_err(|e| DetailError::Invalid {
        file: file.into(),
        place: format!("line {}, column {}", e.line(), e.column()),
        message: e.to_string(),
    })?;
    detail_from_json_value(&value, file)
}

/// Interpret an already parsed `cornerfold-detail/1` object (embedded in a configuration).
pub fn detail_from_json_value(_value: &serde_json::Value, file: &str) -> Result<Detail, DetailError> {
    Err(DetailError::Invalid { file: file.into(), place: "document".into(), message: "not implemented yet: detail reader".into() })
}

/// A built-in library detail by name (`public/library/NAME.detail.json`, compiled in).
pub fn library_detail(name: &str) -> Result<Detail, DetailError> {
    Err(DetailError::Invalid { file: format!("library:{name}"), place: "name".into(), message: "not implemented yet: library".into() })
}

/// The template instance of `detail` for the axes angle `theta_deg` (§5.3, Fig. 5.5/5.8),
/// repaired for buildability.
pub fn instance(detail: &Detail, theta_deg: f64, _b: &Buildability) -> Result<Detail, DetailError> {
    if (detail.theta_deg - theta_deg).abs() < 1e-12 {
        return Ok(detail.clone());
    }
    Err(DetailError::Internal("not implemented yet: template instances".into()))
}
