//! The error of a whole solve: one variant per stage, each wrapping that stage's own
//! small enum. `kind()` separates bad input (the user can fix it) from a corner the
//! method cannot solve and from internal bugs (please file an issue).

use serde::Serialize;

/// What the user can do about an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorKind {
    /// The input is malformed or out of range: the message names file and place.
    BadInput,
    /// The input is valid but the method has no rule for it (names rule, face, feature).
    Unsolvable,
    /// A feature that is not built yet.
    NotImplemented,
    /// A bug in cornerfold: an invariant that should hold did not.
    Internal,
}

#[derive(Debug, thiserror::Error)]
pub enum SolveError {
    #[error(transparent)]
    Config(#[from] crate::config::ConfigError),
    #[error(transparent)]
    Detail(#[from] crate::detail::DetailError),
    #[error(transparent)]
    Skeleton(#[from] crate::skeleton::SkeletonError),
    #[error(transparent)]
    Compose(#[from] crate::compose::ComposeError),
    #[error(transparent)]
    Contract(#[from] crate::contract::ContractError),
    #[error(transparent)]
    Solution(#[from] crate::solution::SolutionError),
    #[error("not implemented yet: {0}")]
    NotImplemented(&'static str),
    /// The corner solution broke an invariant (the validator's report names which).
    #[error("the corner solution fails the validator (please file an issue): {}", .0.failures.iter().map(|f| f.to_string()).collect::<Vec<_>>().join("; "))]
    Invalid(Box<crate::validate::Report>),
}

impl SolveError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            SolveError::Config(e) => e.kind(),
            SolveError::Detail(e) => e.kind(),
            SolveError::Skeleton(e) => e.kind(),
            SolveError::Compose(e) => e.kind(),
            SolveError::Contract(e) => e.kind(),
            SolveError::Solution(e) => e.kind(),
            SolveError::NotImplemented(_) => ErrorKind::NotImplemented,
            SolveError::Invalid(_) => ErrorKind::Internal,
        }
    }
}
