//! The building solved in stages, for a caller that reports progress between corners (the
//! page's worker posts a notice after each corner, so a 100-corner building shows a
//! progress bar): `plan` (assignment, corner count) → `corner` i for every corner →
//! `finish` (edge sweeps, face interiors, one mesh, the verdict).
//!
//! Built on the same functions as `solve_building` (`corners::solve_one`, `stitch::stitch`,
//! `validate::validate`), so the staged result equals `solve_building`'s: checked below on
//! the sample models.

use super::corners::{self, CornerOutcome, SolvedCorner};
use super::{BuildingConfig, BuildingError, BuildingSolved, EdgeAssign};
use crate::config::CornerConfig;
use crate::skeleton::extract::BuildingSkeleton;

/// What the stages share: the effective assignment of every building edge.
#[derive(Debug, Clone)]
pub struct BuildingPlan {
    pub assign: Vec<EdgeAssign>,
    pub file: String,
    /// The skeleton in its local frame and the frame's origin (`super::local_frame`): the
    /// stages solve there; `finish` and `corner_config` give input coordinates back.
    local: BuildingSkeleton,
    origin: glam::DVec3,
}

/// Stage 1: refuse a model without corners, fix every edge's detail (default by edge
/// type, then `assign`, then `overrides`).
pub fn plan(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    file: &str,
) -> Result<BuildingPlan, BuildingError> {
    if b.corners.is_empty() && !b.open_without_corners() {
        return Err(BuildingError::NoCorners { file: file.into() });
    }
    let (local, origin) = super::local_frame(b);
    Ok(BuildingPlan {
        assign: super::assignment(&local, config),
        file: file.into(),
        local,
        origin,
    })
}

/// Stage 2: solve corner `ci`; a corner that cannot be solved gives its outcome with the
/// message (the caller goes on with the next one). `b` is the skeleton `plan` was made
/// from; the corner is solved in the plan's local frame.
pub fn corner(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    plan: &BuildingPlan,
    ci: u32,
) -> (Option<SolvedCorner>, CornerOutcome) {
    let place = corners::place(&plan.local, &plan.file, ci, plan.origin);
    if ci as usize >= b.corners.len() {
        let message = format!("{place}: the building has {} corners", b.corners.len());
        return (
            None,
            CornerOutcome {
                corner: ci,
                solved: false,
                d: None,
                vertices: 0,
                triangles: 0,
                kind: Some(crate::ErrorKind::BadInput),
                message: Some(message),
            },
        );
    }
    match corners::solve_one(&plan.local, config, &plan.assign, ci, &place) {
        Ok((s, d)) => {
            let outcome = CornerOutcome {
                corner: ci,
                solved: true,
                d: Some(d),
                vertices: s.solved.mesh.positions.len(),
                triangles: s.solved.mesh.triangles.len(),
                kind: None,
                message: None,
            };
            (Some(s), outcome)
        }
        Err((kind, d, message)) => (
            None,
            CornerOutcome {
                corner: ci,
                solved: false,
                d,
                vertices: 0,
                triangles: 0,
                kind: Some(kind),
                message: Some(format!("{place}: {message}")),
            },
        ),
    }
}

/// The corner configuration corner `ci` is solved with (the page opens the corner's own
/// 2d/3d contraction view on it), its top in the input's coordinates. Err: the outcome's
/// message (e.g. an edge too short).
pub fn corner_config(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    plan: &BuildingPlan,
    ci: u32,
) -> Result<CornerConfig, (crate::ErrorKind, String)> {
    let place = corners::place(&plan.local, &plan.file, ci, plan.origin);
    if ci as usize >= b.corners.len() {
        return Err((
            crate::ErrorKind::BadInput,
            format!("{place}: the building has {} corners", b.corners.len()),
        ));
    }
    let mut cc = corners::corner_config(&plan.local, config, &plan.assign, ci, &place)
        .map(|p| p.0)
        .map_err(|(kind, _, m)| (kind, format!("{place}: {m}")))?;
    if let crate::config::SkeletonSpec::Explicit(x) = &mut cc.skeleton {
        if plan.origin != glam::DVec3::ZERO {
            x.top = (glam::DVec3::from_array(x.top) + plan.origin).to_array();
        }
    }
    Ok(cc)
}

/// Stage 3: the edge sweeps and face interiors between the solved corners, one mesh,
/// validated as a whole (the verdict of `solve_building`). `solved` in corner order.
/// `b` is the skeleton `plan` was made from; the mesh comes back in its coordinates.
pub fn finish(
    _b: &BuildingSkeleton,
    config: &BuildingConfig,
    plan: BuildingPlan,
    solved: &[SolvedCorner],
    outcomes: Vec<CornerOutcome>,
) -> BuildingSolved {
    super::assemble(
        &plan.local,
        config,
        plan.assign,
        solved,
        outcomes,
        plan.origin,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::building::{solve_building, ModelRef};
    use crate::io::obj::{read_obj, Unit};
    use crate::skeleton::extract::{extract, ExtractOptions};

    fn staged(b: &BuildingSkeleton, config: &BuildingConfig, file: &str) -> BuildingSolved {
        let p = plan(b, config, file).unwrap();
        let mut solved = Vec::new();
        let mut outcomes = Vec::new();
        for ci in 0..b.corners.len() as u32 {
            let (s, o) = corner(b, config, &p, ci);
            solved.extend(s);
            outcomes.push(o);
        }
        finish(b, config, p, &solved, outcomes)
    }

    /// The staged building is `solve_building`'s, mesh and outcomes alike, on the sample
    /// models (an independent path through the same stages would hide nothing else).
    #[test]
    fn staged_equals_solve_building_on_the_samples() {
        for (name, obj) in [
            ("box.obj", include_str!("../../../../public/models/box.obj")),
            (
                "hipped.obj",
                include_str!("../../../../public/models/hipped.obj"),
            ),
        ] {
            let soup = read_obj(obj.as_bytes(), name, Unit::M).unwrap();
            let b = extract(&soup, &ExtractOptions::default()).unwrap();
            let config = BuildingConfig::new(ModelRef {
                model: name.into(),
                scale: None,
                tolerance: None,
            });
            let whole = solve_building(&b, &config, name).unwrap();
            let parts = staged(&b, &config, name);
            assert_eq!(parts.mesh.hash(), whole.mesh.hash(), "{name}");
            assert_eq!(parts.corners, whole.corners, "{name}");
            assert_eq!(parts.messages, whole.messages, "{name}");
            assert_eq!(parts.verdict.ok, whole.verdict.ok, "{name}");
            // Every corner's configuration is the one it was solved with: solving it alone
            // gives that corner's triangle count.
            for o in parts.corners.iter().filter(|o| o.solved) {
                let cc = corner_config(&b, &config, &plan(&b, &config, name).unwrap(), o.corner)
                    .unwrap();
                let alone = crate::solve_config(&cc, name).unwrap();
                assert_eq!(
                    alone.mesh.triangles.len(),
                    o.triangles,
                    "{name} corner {}",
                    o.corner
                );
            }
        }
    }

    #[test]
    fn no_corners_and_corner_out_of_range_are_reported() {
        // (The extraction itself refuses a model without corners; a skeleton emptied by
        // hand stands for one here.)
        let soup = read_obj(
            include_str!("../../../../public/models/box.obj").as_bytes(),
            "box.obj",
            Unit::M,
        )
        .unwrap();
        let b = extract(&soup, &ExtractOptions::default()).unwrap();
        let config = BuildingConfig::new(ModelRef {
            model: "box.obj".into(),
            scale: None,
            tolerance: None,
        });
        let empty = BuildingSkeleton {
            corners: Vec::new(),
            ..b.clone()
        };
        assert!(matches!(
            plan(&empty, &config, "box.obj"),
            Err(BuildingError::NoCorners { .. })
        ));
        let p = plan(&b, &config, "box.obj").unwrap();
        let (s, o) = corner(&b, &config, &p, 99);
        assert!(s.is_none() && !o.solved && o.kind == Some(crate::ErrorKind::BadInput));
    }
}
