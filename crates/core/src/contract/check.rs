//! The checks a step's result must pass (§8: buildable; the segment polygon stays simple and
//! inside its joints), and the validation of the collections handed in.

use super::ContractError;
use crate::feature::analysis::{
    eps, left_joint_side, length, right_joint_side, self_intersection, vertex_angle,
};
use crate::feature::FeatureCollection;
use crate::skeleton::CornerSkeleton;

/// Why a simulated step was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum Refusal {
    /// An angle between new neighbours below α (§8.1, Fig. 8.3).
    Angle {
        at_features: (u32, u32),
        degrees: f64,
    },
    /// A feature in the reach shortened below T but not to zero (§8.1, §9.3.1).
    Short { feature: u32, length: f64 },
    /// The polyline would cross itself (what HBP/ILP guard against, §8.2).
    SelfIntersection { features: (u32, u32) },
    /// A vertex would leave the face across a joint (what an OFP guards against, §8.2).
    Overflow { feature: u32 },
}

impl Refusal {
    pub fn describe(&self) -> String {
        match self {
            Refusal::Angle {
                at_features,
                degrees,
            } => {
                format!(
                    "angle {degrees:.2}° < α between features {} and {}",
                    at_features.0, at_features.1
                )
            }
            Refusal::Short { feature, length } => {
                format!("feature {feature} would be {length:.4} < T")
            }
            Refusal::SelfIntersection { features } => {
                format!(
                    "features {} and {} would intersect (hole or integrity loss)",
                    features.0, features.1
                )
            }
            Refusal::Overflow { feature } => {
                format!("feature {feature} would cross a joint (overflow)")
            }
        }
    }
}

/// Check `after` against `before` for the thresholds T and α (radians). Only what the step
/// changed is judged: an angle between a pair of features that were already neighbours, or
/// a feature whose length did not change, was accepted before.
pub fn judge(
    before: &FeatureCollection,
    after: &FeatureCollection,
    half_angle: f64,
    t: f64,
    alpha: f64,
) -> Result<(), Refusal> {
    let e = eps(before);
    for k in 0..after.features.len() {
        let id = after.features[k].id;
        let l = length(after, k);
        let old = before
            .features
            .iter()
            .position(|f| f.id == id)
            .map(|i| length(before, i));
        let changed = old.is_none_or(|o| (o - l).abs() > e);
        if changed && l < t - e {
            return Err(Refusal::Short {
                feature: id,
                length: l,
            });
        }
    }
    for j in 1..after.vertices.len().saturating_sub(1) {
        let pair = (after.features[j - 1].id, after.features[j].id);
        let existed = (1..before.vertices.len().saturating_sub(1)).any(|i| {
            (before.features[i - 1].id, before.features[i].id) == pair
                && (vertex_angle(before, i) - vertex_angle(after, j)).abs()
                    < crate::tolerance::EPS_ANGLE
        });
        let angle = vertex_angle(after, j);
        if !existed && crate::tolerance::is_sharp(angle, alpha) {
            return Err(Refusal::Angle {
                at_features: pair,
                degrees: angle.to_degrees(),
            });
        }
    }
    if let Some((i, j)) = self_intersection(after) {
        return Err(Refusal::SelfIntersection {
            features: (after.features[i].id, after.features[j].id),
        });
    }
    let m = after.vertices.len();
    for j in 1..m.saturating_sub(1) {
        let p = after.vertices[j];
        if left_joint_side(after, half_angle, p) > -e || right_joint_side(after, half_angle, p) < e
        {
            return Err(Refusal::Overflow {
                feature: after.features[j].id,
            });
        }
    }
    // The joint vertices lie on their own joint line by construction; beyond base line
    // length zero (Fig. 7.9) the joint lines cross at the joints' intersection point, and a
    // joint vertex below it lies outside the *other* joint: the face's section would have
    // crossed that edge's bisector plane into the neighbour face (its strips overlap).
    if m >= 2 {
        if right_joint_side(after, half_angle, after.vertices[0]) < -e {
            return Err(Refusal::Overflow {
                feature: after.features[0].id,
            });
        }
        if left_joint_side(after, half_angle, after.vertices[m - 1]) > e {
            return Err(Refusal::Overflow {
                feature: after.features[m - 2].id,
            });
        }
        // Both ends clipped onto the *other* joint line (`close::clip_to_joints`) while the
        // face still has a positive width there: the section turned over during the step
        // (its first vertex now right of its last) and its two end strips cross in 3d.
        let (first, last) = (after.vertices[0], after.vertices[m - 1]);
        let first_swapped = right_joint_side(after, half_angle, first).abs() <= e
            && left_joint_side(after, half_angle, first) < -e;
        let last_swapped = left_joint_side(after, half_angle, last).abs() <= e
            && right_joint_side(after, half_angle, last) > e;
        // One end clipped onto the joint line the other end lies on: the section has turned
        // over too when the clipped end passed the other along that line (the clipped end
        // slides away from the joints' intersection point, so it must stay nearer to it).
        let along = |joint: glam::DVec2, origin_x: f64, p: glam::DVec2| {
            (p - glam::DVec2::new(origin_x, 0.0)).dot(joint.normalize_or_zero())
        };
        let h = crate::feature::analysis::half_base(after, half_angle);
        let last_on_right = right_joint_side(after, half_angle, last).abs() <= e;
        let first_on_left = left_joint_side(after, half_angle, first).abs() <= e;
        let passed_on_right = first_swapped
            && last_on_right
            && along(after.right_joint, h, first) > along(after.right_joint, h, last) + e;
        let passed_on_left = last_swapped
            && first_on_left
            && along(after.left_joint, -h, last) > along(after.left_joint, -h, first) + e;
        if (first_swapped && last_swapped) || passed_on_right || passed_on_left {
            return Err(Refusal::SelfIntersection {
                features: (after.features[0].id, after.features[m - 2].id),
            });
        }
    }
    Ok(())
}

fn bad(face: u32, feature: Option<u32>, message: String) -> ContractError {
    ContractError::Unsolvable {
        face,
        feature,
        rule: "§7 feature collection (input)".into(),
        message,
    }
}

/// Validate the collections handed to `contract`: one per face, finite numbers, the first
/// and last vertex on their joint lines, joint directions those of the skeleton.
pub fn validate_input(k: &CornerSkeleton, cs: &[FeatureCollection]) -> Result<(), ContractError> {
    let n = k.n();
    if cs.len() != n {
        return Err(bad(
            0,
            None,
            format!("{} collections for {n} faces", cs.len()),
        ));
    }
    for (i, c) in cs.iter().enumerate() {
        let f = c.face;
        if f as usize != i {
            return Err(bad(f, None, format!("collection {i} names face {f}")));
        }
        if c.features.is_empty() || c.vertices.len() != c.features.len() + 1 {
            return Err(bad(
                f,
                None,
                format!(
                    "{} vertices for {} features",
                    c.vertices.len(),
                    c.features.len()
                ),
            ));
        }
        if !c.s.is_finite() || c.s <= 0.0 {
            return Err(bad(
                f,
                None,
                format!("s = {} must be finite and positive", c.s),
            ));
        }
        if c.vertices.iter().any(|v| !v.is_finite())
            || !c.left_joint.is_finite()
            || !c.right_joint.is_finite()
        {
            return Err(bad(f, None, "a coordinate is NaN or infinite".into()));
        }
        let frame = k.face_frame(i);
        let jl = k.joint_direction(i, i);
        let jr = k.joint_direction(i, (i + 1) % n);
        if (jl - c.left_joint).length() > 1e-6 || (jr - c.right_joint).length() > 1e-6 {
            return Err(bad(
                f,
                None,
                format!(
                    "joint directions {} / {} differ from the skeleton's {jl} / {jr}",
                    c.left_joint, c.right_joint
                ),
            ));
        }
        let tol = crate::tolerance::LOOSE_RELATIVE * crate::feature::analysis::scale(c);
        let m = c.features.len();
        if left_joint_side(c, frame.half_angle, c.vertices[0]).abs() > tol {
            return Err(bad(
                f,
                Some(c.features[0].id),
                "first vertex is not on the left joint line".into(),
            ));
        }
        if right_joint_side(c, frame.half_angle, c.vertices[m]).abs() > tol {
            return Err(bad(
                f,
                Some(c.features[m - 1].id),
                "last vertex is not on the right joint line".into(),
            ));
        }
        for kk in 0..m {
            if length(c, kk) <= eps(c) {
                return Err(bad(
                    f,
                    Some(c.features[kk].id),
                    "feature of length zero".into(),
                ));
            }
        }
        let mut ids: Vec<u32> = c.features.iter().map(|x| x.id).collect();
        ids.sort_unstable();
        if ids.windows(2).any(|w| w[0] == w[1]) {
            return Err(bad(f, None, "feature ids repeat".into()));
        }
    }
    Ok(())
}

/// jC (§6.3, `feature::joint`): a neighbour's end part shorter than T is buildable while,
/// with its continuation in face `i`, the detail segment is ≥ T wide across their edge. A
/// step of face `i` that takes that width below T (shortens or eliminates the continuation —
/// say the face collapsing to its joints' intersection point) leaves the neighbour's part a
/// strip thinner than T in 3d from there on, which no §8 rule allows: refused. `after` is
/// face `i`'s collection after the step; `Ok` when no neighbour relies on face `i`.
pub fn keeps_joint_continuations<'a>(
    k: &CornerSkeleton,
    faces: &'a [FeatureCollection],
    i: usize,
    after: &'a FeatureCollection,
    t: f64,
) -> Result<(), String> {
    for (j, kj) in relying_neighbours(k, faces, i, t) {
        let o = &faces[j];
        let width = |face_of: &dyn Fn(usize) -> Option<&'a FeatureCollection>| {
            crate::feature::joint::joint_continuations(k, j, o, kj, face_of)
                .iter()
                .filter(|c| c.face == i)
                .map(|c| c.own + c.other)
                .fold(0.0, f64::max)
        };
        let now = width(&|f| faces.get(f));
        let then = width(&|f| if f == i { Some(after) } else { faces.get(f) });
        if crate::tolerance::long_enough(now, t) && !crate::tolerance::long_enough(then, t) {
            return Err(format!(
                "feature {} of face {j} (jC, {:.4} < T) would lose its continuation here: the detail segment would be {then:.4} < T wide across their edge",
                o.features[kj].id,
                length(o, kj)
            ));
        }
    }
    Ok(())
}

/// The neighbours of face `i` whose end feature at the joint shared with it is a part
/// shorter than T (face, feature index): the ones a step of face `i` may leave too thin.
pub fn relying_neighbours(
    k: &CornerSkeleton,
    faces: &[FeatureCollection],
    i: usize,
    t: f64,
) -> Vec<(usize, usize)> {
    let n = k.n();
    if faces.len() != n || n < 3 {
        return Vec::new();
    }
    [((i + n - 1) % n, true), ((i + 1) % n, false)]
        .into_iter()
        .filter_map(|(j, last)| {
            let o = &faces[j];
            let m = o.features.len();
            if m == 0 || o.vertices.len() != m + 1 {
                return None;
            }
            let kj = if last { m - 1 } else { 0 };
            let l = length(o, kj);
            (o.features[kj].descriptor.joint_continuity
                && l > eps(o)
                && crate::tolerance::is_short(l, t))
            .then_some((j, kj))
        })
        .collect()
}
