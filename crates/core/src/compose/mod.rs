//! Alignment (§6.2, §6.3, §9.2): edge composition at distance d, segment composition
//! on the segment planes, and one feature collection per face.
//!
//! Frames: docs/ALGORITHM.md "Frames" and "Composition". A detail point (x, y) of edge i
//! sits at `top + d·e_i + x·u1 + y·N_i` (`edge::place`); its envelope is split by the
//! outward bisector of the axes (`edge::split_envelope`), the axis-1 part projected along
//! e_i onto face i's segment plane, the axis-2 part onto face i−1's (`segment`); each
//! face's two polylines are joined at their free ends (`join`), repaired for T and α
//! (`repair`, §5.3) and become features (`features`).

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::config::Params;
use crate::detail::Detail;
use crate::error::ErrorKind;
use crate::feature::FeatureCollection;
use crate::skeleton::{Convexity, CornerSkeleton};

mod edge;
mod features;
mod join;
mod polyline;
pub mod reflex;
mod repair;
mod segment;

pub use edge::{default_d, edge_composition, mirror_detail, outward_bisector, place};
pub use segment::project_point;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ComposeError {
    #[error("{place}: {message}")]
    Invalid { place: String, message: String },
    #[error("not implemented yet: {0}")]
    NotImplemented(&'static str),
    /// A case the composition has no rule for yet, with the place it occurs.
    #[error("{place}: not implemented yet: {what}")]
    NotImplementedAt { place: String, what: String },
    #[error("internal error in composition (please file an issue): {0}")]
    Internal(String),
}

impl ComposeError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            ComposeError::Invalid { .. } => ErrorKind::BadInput,
            ComposeError::NotImplemented(_) | ComposeError::NotImplementedAt { .. } => {
                ErrorKind::NotImplemented
            }
            ComposeError::Internal(_) => ErrorKind::Internal,
        }
    }

    /// The same error with `prefix: ` in front of its place (the pipeline adds the file).
    pub fn in_file(self, prefix: &str) -> ComposeError {
        match self {
            ComposeError::Invalid { place, message } => ComposeError::Invalid {
                place: format!("{prefix}: {place}"),
                message,
            },
            ComposeError::NotImplementedAt { place, what } => ComposeError::NotImplementedAt {
                place: format!("{prefix}: {place}"),
                what,
            },
            other => other,
        }
    }
}

/// The result of alignment: everything the contraction and the views need.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Composition {
    pub skeleton: CornerSkeleton,
    /// Distance of the edge composition from the top.
    pub d: f64,
    /// Structural axes angle θ per edge, degrees (eq. 6.3).
    pub theta_deg: Vec<f64>,
    /// Edge composition (§6.2): per edge, each contour of its θ-instance as 3d polylines
    /// in the plane normal to the edge at distance d.
    #[cfg_attr(feature = "ts", ts(as = "Vec<Vec<Vec<[f64; 3]>>>"))]
    pub edge_composition: Vec<Vec<Vec<DVec3>>>,
    /// One feature collection per face, at s = d (§6.3).
    pub collections: Vec<FeatureCollection>,
    /// Skeleton edges that are virtual flat edges splitting a reflex face (docs/ALGORITHM.md,
    /// "Re-entrant edges"); the faces on both sides are the two halves of one face.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub virtual_edges: Vec<u32>,
}

/// Align one detail per edge with the corner skeleton (§6.2, §6.3, §9.2). `details[i]`
/// is edge i's detail already instanced for θ_i (and mirrored if assigned so). Errors
/// name the edge as `edge i (detail "NAME")`.
pub fn compose(
    skeleton: &CornerSkeleton,
    details: &[Detail],
    params: &Params,
) -> Result<Composition, ComposeError> {
    let labels: Vec<String> = details
        .iter()
        .enumerate()
        .map(|(i, d)| format!("edge {i} (detail \"{}\")", d.name))
        .collect();
    compose_labelled(skeleton, details, &labels, params)
}

/// `compose` with a caller's name for each edge in errors (e.g. `assign[2] (detail "x")`).
pub fn compose_labelled(
    skeleton: &CornerSkeleton,
    details: &[Detail],
    labels: &[String],
    params: &Params,
) -> Result<Composition, ComposeError> {
    compose_split(
        skeleton,
        details,
        labels,
        params,
        &vec![false; skeleton.n()],
    )
}

/// `compose_labelled` for a skeleton whose reflex faces were split
/// (`CornerSkeleton::split_reflex`): `virtual_edges[i]` marks edge i as a virtual flat
/// edge, whose detail is the face's build-up (`reflex::flat_detail`).
pub fn compose_split(
    skeleton: &CornerSkeleton,
    details: &[Detail],
    labels: &[String],
    params: &Params,
    virtual_edges: &[bool],
) -> Result<Composition, ComposeError> {
    compose_split_fit(skeleton, details, labels, params, virtual_edges).map(|(c, _)| c)
}

/// `compose_split`, and the faces whose join had to cut a detail before its free end
/// (Fig. 6.7's step trimming overlapping details, `join`): at this d the details' proper
/// parts overlap in those faces, so the section of the edge there is not the detail's
/// (docs/ALGORITHM.md, "Real buildings": the need measured on the composition).
pub fn compose_split_fit(
    skeleton: &CornerSkeleton,
    details: &[Detail],
    labels: &[String],
    params: &Params,
    virtual_edges: &[bool],
) -> Result<(Composition, Vec<u32>), ComposeError> {
    let keep_sections = params.join == crate::config::JoinRule::WholeSections;
    let n = skeleton.n();
    if virtual_edges.len() != n {
        return Err(ComposeError::Internal(format!(
            "{} virtual-edge flags for {n} edges",
            virtual_edges.len()
        )));
    }
    if details.len() != n || labels.len() != n {
        return Err(ComposeError::Invalid {
            place: "details".into(),
            message: format!("{} details for {n} edges: one per edge", details.len()),
        });
    }
    if !(params.t.is_finite() && params.t > 0.0) {
        return Err(ComposeError::Invalid {
            place: "params.T".into(),
            message: format!("must be a positive length, found {}", params.t),
        });
    }
    let mut theta = Vec::with_capacity(n);
    for i in 0..n {
        match skeleton.convexity(i) {
            Convexity::Flat if virtual_edges[i] => {}
            _ if virtual_edges[i] => {
                return Err(ComposeError::Internal(format!(
                    "{}: a virtual edge that is not flat",
                    labels[i]
                )))
            }
            // A re-entrant edge (θ > 180°) is placed by the same frame (docs/ALGORITHM.md,
            // "Re-entrant edges"): its joint lines lean inward instead of outward.
            Convexity::Convex | Convexity::Reentrant => {}
            Convexity::Flat => {
                return Err(ComposeError::NotImplementedAt {
                    place: labels[i].clone(),
                    what: "a flat edge (θ = 180°): its two faces are one plane".into(),
                })
            }
        }
        let th = skeleton.theta(i);
        if (details[i].theta_deg - th.to_degrees()).abs() > crate::tolerance::LOOSE_RELATIVE {
            return Err(ComposeError::Invalid {
                place: labels[i].clone(),
                message: format!("the detail is drawn for θ = {}°, the edge needs θ = {:.9}° (use its template instance)", details[i].theta_deg, th.to_degrees()),
            });
        }
        theta.push(th);
    }
    let d = match params.d {
        Some(d) if d.is_finite() && d > 0.0 => d,
        Some(d) => {
            return Err(ComposeError::Invalid {
                place: "params.d".into(),
                message: format!("must be a positive distance, found {d}"),
            })
        }
        None => {
            let d = default_d(details);
            if !(d.is_finite() && d > 0.0) {
                return Err(ComposeError::Invalid {
                    place: "details".into(),
                    message: "all contour points lie at v0: no default d".into(),
                });
            }
            d
        }
    };
    let edge_comp = (0..n)
        .map(|i| edge_composition(skeleton, i, d, &details[i]))
        .collect();
    let mut splits = Vec::with_capacity(n);
    for i in 0..n {
        splits.push(edge::split_envelope(
            &details[i],
            theta[i],
            params.t,
            i as u32,
            &labels[i],
        )?);
    }
    let mut next_id = 0;
    let mut collections = Vec::with_capacity(n);
    let mut cut = Vec::new();
    for f in 0..n {
        let right_edge = (f + 1) % n;
        let left = segment::project_part(skeleton, f, f, d, &splits[f].0).reversed();
        let right =
            segment::project_part(skeleton, right_edge, f, d, &splits[right_edge].1).reversed();
        let (joined, deep) =
            join::join_reporting(&left, &right, params.t, keep_sections).map_err(|why| {
                ComposeError::Invalid {
                    place: format!(
                        "face {f} (between {} and {})",
                        labels[f], labels[right_edge]
                    ),
                    message: format!(
                        "cannot join the free ends of the two details (Fig. 6.7): {why}"
                    ),
                }
            })?;
        if deep {
            cut.push(f as u32);
        }
        let joined = features::merge_collinear(joined);
        // §5.3 on the projected section: the oblique projection can make angles sharper
        let joined = repair::repair(joined, params.t, params.alpha_deg)
            .map_err(|why| ComposeError::Internal(format!("face {f}: {why}")))?;
        let joints = (
            skeleton.joint_direction(f, f),
            skeleton.joint_direction(f, right_edge),
        );
        collections.push(features::collection(
            f as u32,
            d,
            joints,
            joined,
            &mut next_id,
        ));
    }
    let composition = Composition {
        skeleton: skeleton.clone(),
        d,
        theta_deg: theta.iter().map(|t| t.to_degrees()).collect(),
        edge_composition: edge_comp,
        collections,
        virtual_edges: (0..n)
            .filter(|&i| virtual_edges[i])
            .map(|i| i as u32)
            .collect(),
    };
    Ok((composition, cut))
}

#[cfg(test)]
mod tests;
