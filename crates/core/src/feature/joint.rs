//! jC (§6.3, "the polyline segment continues in the neighboring segment"): a joint-adjacent
//! feature that the joint cut from one detail segment continues in the neighbour face as the
//! rest of that segment (same owner edge, same source segment, both jC). In 3d both parts lie
//! in one plane, the segment's sweep along the edge: one physical face, whose size is the
//! segment's width across the edge — the sum of both parts' components normal to the edge.
//! The validator allows a part shorter than T when that sum is ≥ T
//! (`validate::buildable`); the contraction keeps the sum ≥ T while it relies on it
//! (`contract::check::keeps_joint_continuations`).

use super::FeatureCollection;
use crate::skeleton::CornerSkeleton;

/// One continuation of an end feature across its joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointContinuation {
    /// The edge (joint) the two parts meet at.
    pub edge: usize,
    /// The neighbour face and the index of the continuing feature in its collection.
    pub face: usize,
    pub feature: usize,
    /// Widths across the edge (metres) of this part and of the continuing one.
    pub own: f64,
    pub other: f64,
}

/// Width across edge `edge` of feature `k` of `c` (face `face`) in 3d.
fn across(
    skeleton: &CornerSkeleton,
    c: &FeatureCollection,
    face: usize,
    k: usize,
    edge: usize,
) -> f64 {
    let e = skeleton.edges[edge].normalize();
    let fr = skeleton.face_frame(face);
    let d = fr.point(c.s, c.vertices[k + 1]) - fr.point(c.s, c.vertices[k]);
    (d - e * d.dot(e)).length()
}

/// The continuations of feature `k` of face `i`'s collection `c` across the joints it ends
/// at, with `face_of(j)` the current collection of face `j`.
pub fn joint_continuations<'a>(
    skeleton: &CornerSkeleton,
    i: usize,
    c: &FeatureCollection,
    k: usize,
    face_of: &dyn Fn(usize) -> Option<&'a FeatureCollection>,
) -> Vec<JointContinuation> {
    let n = skeleton.n();
    let m = c.features.len();
    let mut out = Vec::new();
    if k >= m || c.vertices.len() != m + 1 {
        return out;
    }
    // (this end's edge, the neighbour face, the neighbour's feature index at that joint)
    let mut ends = Vec::new();
    if k == 0 {
        ends.push((i, (i + n - 1) % n, None));
    }
    if k + 1 == m {
        ends.push(((i + 1) % n, (i + 1) % n, Some(0)));
    }
    for (edge, j, at) in ends {
        let Some(o) = face_of(j) else { continue };
        let Some(kj) = at.or(o.features.len().checked_sub(1)) else {
            continue;
        };
        let (f, Some(g)) = (&c.features[k], o.features.get(kj)) else {
            continue;
        };
        if o.vertices.len() != o.features.len() + 1 {
            continue;
        }
        let same = f.owner_edge as usize == edge
            && g.owner_edge as usize == edge
            && f.descriptor.joint_continuity
            && g.descriptor.joint_continuity
            && f.source.is_some()
            && f.source == g.source;
        if same {
            out.push(JointContinuation {
                edge,
                face: j,
                feature: kj,
                own: across(skeleton, c, i, k, edge),
                other: across(skeleton, o, j, kj, edge),
            });
        }
    }
    out
}
