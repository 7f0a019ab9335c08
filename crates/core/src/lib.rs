//! cornerfold — procedural shape contraction (Paskaleva 2023, "the thesis").
//!
//! Pipeline, one module per stage, named after the thesis' terms:
//! `detail` (§5) → `skeleton` (§6.1, §9.1) → `compose` (§6.2–6.3, §9.2) →
//! `feature` (§7) → `contract` (§8, §9.3) → `solution` (§7.3) → `validate`.
//!
//! Tolerance policy: all geometry is f64; lengths are in metres. `geom::EPS_LEN`
//! is the absolute length below which two points are the same point; thresholds that
//! the user sets (T, α) are never mixed with numerical tolerances.
//!
//! The core is pure: no I/O except parsing bytes that the caller hands in.

pub mod building;
pub mod compose;
pub mod config;
pub mod contract;
pub mod corpus;
pub mod detail;
pub mod error;
pub mod feature;
pub mod geom;
pub mod io;
pub mod limits;
pub mod pipeline;
pub mod skeleton;
pub mod solution;
pub mod soup;
pub mod steplog;
pub mod tolerance;
pub mod validate;

pub use error::ErrorKind;
pub use pipeline::{
    compose_config, solve_config, solve_config_classified, solve_config_unchecked, SolveError,
    Solved,
};

/// Version of the core, shown by the CLI and the page.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
