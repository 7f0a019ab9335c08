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
