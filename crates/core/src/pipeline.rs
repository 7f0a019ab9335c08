//! The whole corner pipeline on a configuration: resolve → compose → contract →
//! solution → validate. The CLI, the WASM binding and the tests all call these.

use crate::compose::{compose_labelled, mirror_detail, ComposeError, Composition};
use crate::config::{self, CornerConfig};
use crate::detail::{self, Buildability, DetailError};
use crate::skeleton::{Convexity, CornerSkeleton, SkeletonError};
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

/// Resolve the skeleton and details of a configuration and align them (§6): the skeleton
/// is validated and normalised, each edge's θ computed (eq. 6.3, checked directly), its
/// detail instanced for θ (§5.3) and mirrored if assigned so, then composed.
/// `file` names the configuration in errors; places are `skeleton.edges[k]`,
/// `details[k]…`, `assign[k]`, `params.…` with k as written in the file.
pub fn compose_config(config: &CornerConfig, file: &str) -> Result<Composition, SolveError> {
    crate::limits::check_config_size(config, file)?;
    config::validate_params(&config.params, file)?;
    let explicit = config.skeleton.explicit(file)?;
    if config.assign.len() != explicit.edges.len() {
        return Err(config::ConfigError::Invalid {
            file: file.to_string(),
            place: "assign".into(),
            message: format!("{} assignments for {} edges: one detail per edge, in edge order", config.assign.len(), explicit.edges.len()),
        }
        .into());
    }
    let normalised = CornerSkeleton::from_spec(explicit).map_err(|e| match e {
        SkeletonError::Invalid { place, message } => SkeletonError::Invalid { place: format!("{file}: {place}"), message },
        other => other,
    })?;
    let skeleton = &normalised.skeleton;
    let mut details = config::resolve_details(config, file)?;
    let assign = config::resolve_assign(config, &mut details, explicit.edges.len(), file)?;
    let buildability = Buildability { t: config.params.t, alpha_deg: config.params.alpha_deg };
    let mut placed = Vec::with_capacity(skeleton.n());
    let mut labels = Vec::with_capacity(skeleton.n());
    for (i, &given) in normalised.order.iter().enumerate() {
        let a = assign[given];
        let source = &details[a.detail];
        let label = format!("assign[{given}] (detail \"{}\")", source.name);
        if skeleton.convexity(i) != Convexity::Convex {
            // Say so before the template is asked for an angle ≥ 180°.
            return Err(ComposeError::NotImplementedAt {
                place: format!("{file}: {label}"),
                what: format!("composition at a non-convex edge (θ = {:.4}°)", skeleton.theta(i).to_degrees()),
            }
            .into());
        }
        let theta_deg = skeleton.theta(i).to_degrees();
        let instance = detail::instance(source, theta_deg, &buildability).map_err(|e| match e {
            DetailError::Invalid { file: inner, place, message } => {
                DetailError::Invalid { file: file.to_string(), place: format!("{label} at θ = {theta_deg:.4}°: {inner}: {place}"), message }
            }
            other => other,
        })?;
        placed.push(if a.mirror { mirror_detail(&instance) } else { instance });
        labels.push(label);
    }
    Ok(compose_labelled(skeleton, &placed, &labels, &config.params).map_err(|e| e.in_file(file))?)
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
