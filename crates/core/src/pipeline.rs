//! The whole corner pipeline on a configuration: resolve → compose → contract →
//! solution → validate. The CLI, the WASM binding and the tests all call these.

use crate::compose::Composition;
use crate::config::CornerConfig;
use crate::contract::StepLog;
use crate::solution::Mesh;
use crate::validate::Report;
use crate::SolveError;

/// Everything a solve produces, with the validator's report on the mesh.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Solved {
    pub composition: Composition,
    pub log: StepLog,
    pub mesh: Mesh,
    pub report: Report,
}

/// Resolve the skeleton and details of a configuration and align them (§6).
/// `file` names the configuration in errors.
pub fn compose_config(_config: &CornerConfig, _file: &str) -> Result<Composition, SolveError> {
    Err(SolveError::NotImplemented("compose_config"))
}

/// Solve a configuration end to end and validate the mesh; a mesh that fails an
/// invariant is an error (`SolveError::Invalid`), never a result.
pub fn solve_config(config: &CornerConfig, file: &str) -> Result<Solved, SolveError> {
    let solved = solve_config_unchecked(config, file)?;
    if !solved.report.ok() {
        return Err(SolveError::Invalid(Box::new(solved.report)));
    }
    Ok(solved)
}

/// Solve and validate, returning the mesh and its report even when an invariant fails
/// (`cornerfold check` prints the full report; nothing else should show such a mesh).
pub fn solve_config_unchecked(config: &CornerConfig, file: &str) -> Result<Solved, SolveError> {
    let composition = compose_config(config, file)?;
    let log = crate::contract::contract(&composition.skeleton, &composition.collections, &config.params)?;
    let mesh = crate::solution::build(&composition.skeleton, &log, &config.params)?;
    let boundary = crate::solution::expected_boundary(&composition.skeleton, &log);
    let context = crate::validate::SolveContext { skeleton: &composition.skeleton, log: &log };
    let report = crate::validate::validate(&mesh, Some(&boundary), Some(context), &config.params);
    Ok(Solved { composition, log, mesh, report })
}
