//! What the user can do about an error: every stage's own small error enum says its
//! `kind()`. The lowest room but `tolerance`, so each stage names it without depending on
//! the others; the error of a whole solve, one variant per stage, is
//! `pipeline::SolveError`, above them all.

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
