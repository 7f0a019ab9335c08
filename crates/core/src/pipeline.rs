//! The whole corner pipeline on a configuration: resolve → compose → contract →
//! solution → validate. The CLI, the WASM binding and the tests all call these.

use crate::compose::{compose_split_fit, mirror_detail, ComposeError, Composition};
use crate::config::{self, CornerConfig};
use crate::detail::{self, Buildability, DetailError};
use crate::error::ErrorKind;
use crate::skeleton::{Convexity, CornerSkeleton, SkeletonError};
use crate::solution::Mesh;
use crate::steplog::StepLog;
use crate::validate::Report;

/// The error of a whole solve: one variant per stage, each wrapping that stage's own
/// small enum. `kind()` separates bad input (the user can fix it) from a corner the
/// method cannot solve and from internal bugs (please file an issue).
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

impl From<config::ResolveError> for SolveError {
    fn from(e: config::ResolveError) -> Self {
        match e {
            config::ResolveError::Config(e) => SolveError::Config(e),
            config::ResolveError::Detail(e) => SolveError::Detail(e),
        }
    }
}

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
    compose_config_fit(config, file).map(|(c, _)| c)
}

/// `compose_config`, and the faces (normalised order) whose join had to cut a detail
/// before its free end (`compose::compose_split_fit`): the building measures the d a
/// corner needs on it.
pub fn compose_config_fit(
    config: &CornerConfig,
    file: &str,
) -> Result<(Composition, Vec<u32>), SolveError> {
    config::check_config_size(config, file)?;
    config::validate_params(&config.params, file)?;
    let explicit = config.skeleton.explicit(file)?;
    if config.assign.len() != explicit.edges.len() {
        return Err(config::ConfigError::Invalid {
            file: file.to_string(),
            place: "assign".into(),
            message: format!(
                "{} assignments for {} edges: one detail per edge, in edge order",
                config.assign.len(),
                explicit.edges.len()
            ),
        }
        .into());
    }
    let normalised = CornerSkeleton::from_spec(explicit).map_err(|e| match e {
        SkeletonError::Invalid { place, message } => SkeletonError::Invalid {
            place: format!("{file}: {place}"),
            message,
        },
        other => other,
    })?;
    let skeleton = &normalised.skeleton;
    let mut details = config::resolve_details(config, file)?;
    let assign = config::resolve_assign(config, &mut details, explicit.edges.len(), file)?;
    let buildability = Buildability {
        t: config.params.t,
        alpha_deg: config.params.alpha_deg,
    };
    let n = skeleton.n();
    let mut placed: Vec<Option<detail::Detail>> = Vec::with_capacity(n);
    let mut labels = Vec::with_capacity(n);
    for (i, &given) in normalised.order.iter().enumerate() {
        if normalised.virtual_edges[i] {
            // Filled in below, from the free ends of its two neighbours.
            placed.push(None);
            labels.push(format!(
                "skeleton.reflex_faces (face {given}, virtual edge)"
            ));
            continue;
        }
        let a = assign[given];
        let source = &details[a.detail];
        let label = format!("assign[{given}] (detail \"{}\")", source.name);
        if skeleton.convexity(i) == Convexity::Flat {
            // Say so before the template is asked for θ = 180° (no structural corner).
            return Err(ComposeError::NotImplementedAt {
                place: format!("{file}: {label}"),
                what: "composition at a flat edge (θ = 180°): its two faces are one plane".into(),
            }
            .into());
        }
        let theta_deg = skeleton.theta(i).to_degrees();
        let instance = detail::instance(source, theta_deg, &buildability).map_err(|e| match e {
            DetailError::Invalid {
                file: inner,
                place,
                message,
            } => DetailError::Invalid {
                file: file.to_string(),
                place: format!("{label} at θ = {theta_deg:.4}°: {inner}: {place}"),
                message,
            },
            other => other,
        })?;
        placed.push(Some(if a.mirror {
            mirror_detail(&instance)
        } else {
            instance
        }));
        labels.push(label);
    }
    let placed = virtual_sections(placed, &labels, config.params.t, file)?;
    Ok(compose_split_fit(
        skeleton,
        &placed,
        &labels,
        &config.params,
        &normalised.virtual_edges,
    )
    .map_err(|e| e.in_file(file))?)
}

/// The detail of every virtual edge (a reflex face split in two or three parts,
/// docs/ALGORITHM.md "Re-entrant edges"): the face's plain section at the higher of the
/// free ends of the two nearest real edges (axis 2 of the one after it, axis 1 of the one
/// before it).
fn virtual_sections(
    placed: Vec<Option<detail::Detail>>,
    labels: &[String],
    t: f64,
    file: &str,
) -> Result<Vec<detail::Detail>, SolveError> {
    use crate::compose::reflex::{flat_detail, free_end_height_axis1, free_end_height_axis2};
    let n = placed.len();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        if let Some(d) = &placed[i] {
            out.push(d.clone());
            continue;
        }
        let virtual_edges: Vec<bool> = placed.iter().map(|p| p.is_none()).collect();
        let (before, after) = (
            placed[crate::skeleton::nearest_real(&virtual_edges, i, n - 1)].as_ref(),
            placed[crate::skeleton::nearest_real(&virtual_edges, i, 1)].as_ref(),
        );
        let (Some(h1), Some(h2)) = (
            before.and_then(free_end_height_axis1),
            after.and_then(free_end_height_axis2),
        ) else {
            return Err(ComposeError::Internal(format!(
                "{file}: {}: a virtual edge needs a real edge on both sides",
                labels[i]
            ))
            .into());
        };
        let h = h1.max(h2);
        if h.is_nan() || h <= 0.0 {
            return Err(ComposeError::NotImplementedAt {
                place: format!("{file}: {}", labels[i]),
                what: format!("a reflex face whose details end at or below its surface (free ends at heights {h1:.4} and {h2:.4})"),
            }
            .into());
        }
        out.push(flat_detail(
            format!("flat section of reflex face (virtual edge {i})"),
            h,
            2.0 * t,
        ));
    }
    Ok(out)
}

/// Solve a configuration end to end and validate the mesh; a mesh that fails an
/// invariant is an error (`SolveError::Invalid`), never a result.
pub fn solve_config(config: &CornerConfig, file: &str) -> Result<Solved, SolveError> {
    let solved = solve_config_classified(config, file)?;
    if !solved.report.ok() {
        return Err(SolveError::Invalid(Box::new(solved.report)));
    }
    Ok(solved)
}

/// `solve_config_unchecked`, except at a corner with a re-entrant edge: there an internal
/// failure after the composition (a mesh the validator rejects, a contraction or solution
/// error) is `NotImplementedAt` naming that edge. The thesis' method is for convex
/// corners; our extension (docs/ALGORITHM.md, "Re-entrant edges") covers the corners it
/// closes cleanly — the inner corners of an L-shaped building — and not yet, e.g., the
/// overlapping strips of n ≥ 4 faces beyond base line length zero (§7.3). The corpus
/// runs this (a convex corner's invalid mesh is still summarised and named).
pub fn solve_config_classified(config: &CornerConfig, file: &str) -> Result<Solved, SolveError> {
    let composition = compose_config(config, file)?;
    let solved = solve_composed(config, composition.clone()).and_then(|solved| {
        if solved.report.ok() || reentrant_edge(config, &composition).is_none() {
            Ok(solved)
        } else {
            Err(SolveError::Invalid(Box::new(solved.report)))
        }
    });
    match solved {
        Err(e) if e.kind() == crate::ErrorKind::Internal => {
            Err(match reentrant_edge(config, &composition) {
                Some((label, theta)) => ComposeError::NotImplementedAt {
                    place: format!("{file}: {label}"),
                    what: format!(
                        "the solution of this corner with a re-entrant edge (θ = {theta:.4}°); {e}"
                    ),
                }
                .into(),
                None => e,
            })
        }
        other => other,
    }
}

/// The first re-entrant edge of a composed corner, as `assign[k] (detail "NAME")` and θ.
fn reentrant_edge(config: &CornerConfig, composition: &Composition) -> Option<(String, f64)> {
    let k = &composition.skeleton;
    let i = (0..k.n()).find(|&i| k.convexity(i) == Convexity::Reentrant)?;
    let explicit = config.skeleton.explicit("").ok()?;
    let order = CornerSkeleton::from_spec(explicit).ok().map(|n| n.order[i]);
    let name = order.and_then(|g| {
        let mut details = config::resolve_details(config, "").ok()?;
        let assign = config::resolve_assign(config, &mut details, explicit.edges.len(), "").ok()?;
        Some(details[assign[g].detail].name.clone())
    });
    let label = match (order, name) {
        (Some(g), Some(name)) => format!("assign[{g}] (detail \"{name}\")"),
        (Some(g), None) => format!("assign[{g}]"),
        _ => format!("edge {i}"),
    };
    Some((label, composition.theta_deg[i]))
}

/// Solve and validate, returning the mesh and its report even when an invariant fails
/// (`cornerfold check` prints the full report; nothing else should show such a mesh).
pub fn solve_config_unchecked(config: &CornerConfig, file: &str) -> Result<Solved, SolveError> {
    solve_composed(config, compose_config(config, file)?)
}

fn solve_composed(config: &CornerConfig, composition: Composition) -> Result<Solved, SolveError> {
    let mut log = crate::contract::contract(
        &composition.skeleton,
        &composition.collections,
        &config.params,
    )?;
    let mesh = crate::solution::build(&composition.skeleton, &log, &config.params)?;
    crate::solution::record_cap(&mut log, &mesh);
    let boundary = crate::solution::expected_boundary(&composition.skeleton, &log);
    let context = crate::validate::SolveContext {
        skeleton: &composition.skeleton,
        log: &log,
    };
    let report = crate::validate::validate(&mesh, Some(&boundary), Some(context), &config.params);
    Ok(Solved {
        composition,
        log,
        mesh,
        report,
    })
}
