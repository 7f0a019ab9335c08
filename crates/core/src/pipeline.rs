//! The whole corner pipeline on a configuration: resolve → compose → contract →
//! solution → validate. The CLI, the WASM binding and the tests all call these.

use crate::compose::Composition;
use crate::config::CornerConfig;
use crate::contract::StepLog;
use crate::solution::Mesh;
use crate::SolveError;

/// Everything a solve produces (the report is added by the validator).
#[derive(Debug, Clone, serde::Serialize)]
pub struct Solved {
    pub composition: Composition,
    pub log: StepLog,
    pub mesh: Mesh,
}

/// Resolve the skeleton and details of a configuration and align them (§6).
/// `file` names the configuration in errors.
pub fn compose_config(_config: &CornerConfig, _file: &str) -> Result<Composition, SolveError> {
    Err(SolveError::NotImplemented("compose_config"))
}

/// Solve a configuration end to end.
pub fn solve_config(config: &CornerConfig, file: &str) -> Result<Solved, SolveError> {
    let composition = compose_config(config, file)?;
    let log = crate::contract::contract(&composition.skeleton, &composition.collections, &config.params)?;
    let mesh = crate::solution::build(&composition.skeleton, &log, &config.params)?;
    Ok(Solved { composition, log, mesh })
}
