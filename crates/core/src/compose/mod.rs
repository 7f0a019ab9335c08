//! Alignment (§6.2, §6.3, §9.2): edge composition at distance d, segment composition
//! on the segment planes, and one feature collection per face.

use crate::error::ErrorKind;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ComposeError {
    #[error("{place}: {message}")]
    Invalid { place: String, message: String },
    #[error("not implemented yet: {0}")]
    NotImplemented(&'static str),
    #[error("internal error in composition (please file an issue): {0}")]
    Internal(String),
}

impl ComposeError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            ComposeError::Invalid { .. } => ErrorKind::BadInput,
            ComposeError::NotImplemented(_) => ErrorKind::NotImplemented,
            ComposeError::Internal(_) => ErrorKind::Internal,
        }
    }
}

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::config::Params;
use crate::detail::Detail;
use crate::feature::FeatureCollection;
use crate::skeleton::CornerSkeleton;

/// The result of alignment: everything the contraction and the views need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Composition {
    pub skeleton: CornerSkeleton,
    /// Distance of the edge composition from the top.
    pub d: f64,
    /// Structural axes angle θ per edge, degrees (eq. 6.3).
    pub theta_deg: Vec<f64>,
    /// Edge composition (§6.2): per edge, each contour of its θ-instance as 3d polylines
    /// in the plane normal to the edge at distance d.
    pub edge_composition: Vec<Vec<Vec<DVec3>>>,
    /// One feature collection per face, at s = d (§6.3).
    pub collections: Vec<FeatureCollection>,
}

/// Align one detail per edge with the corner skeleton (§6.2, §6.3, §9.2).
pub fn compose(_skeleton: &CornerSkeleton, _details: &[Detail], _params: &Params) -> Result<Composition, ComposeError> {
    Err(ComposeError::NotImplemented("composition"))
}
