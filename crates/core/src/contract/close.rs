//! The `close` operation of the step model (docs/ALGORITHM.md, "How a step moves the
//! geometry"), the elimination of features that reach length zero, the merging of collinear
//! neighbours and the cancelling of antiparallel overlapping neighbours, and the swept pieces
//! of a step.

use glam::DVec2;

use super::{FacePoint, PieceKind, SweptPiece};
use crate::feature::analysis::{close_vertices, eps, Cut};
use crate::feature::FeatureCollection;
use crate::geom::{cross2, EPS_ANGLE};
use crate::skeleton::FaceFrame;

/// The result of closing one face by δa.
pub struct Closed {
    /// The collection after the step (zero-length features eliminated, not yet merged).
    pub after: FeatureCollection,
    /// One piece per feature present before the step.
    pub pieces: Vec<SweptPiece>,
    /// Ids of the features eliminated by reaching length zero.
    pub eliminated: Vec<u32>,
}

/// Close `c` at `cut` by `delta_a` (§7.3, §8.1): every vertex moves with its group, a
/// sliding vertex to the intersection of its features' shifted lines; `s` decreases by
/// `δa / (2 sin(λ/2))`.
pub fn close(c: &FeatureCollection, frame: &FaceFrame, cut: Cut, delta_a: f64) -> Option<Closed> {
    let moved = close_vertices(c, cut, delta_a)?;
    let s_after = c.s - frame.delta_s(delta_a);
    let e = eps(c);
    let pieces = (0..c.features.len())
        .map(|k| {
            let ring = [
                FacePoint { s: c.s, p: c.vertices[k] },
                FacePoint { s: c.s, p: c.vertices[k + 1] },
                FacePoint { s: s_after, p: moved[k + 1] },
                FacePoint { s: s_after, p: moved[k] },
            ];
            SweptPiece {
                kind: PieceKind::FeatureSweep,
                face: c.face,
                feature: Some(c.features[k].id),
                owner_edge: Some(c.features[k].owner_edge),
                polygon: drop_coincident(frame, &ring, e),
            }
        })
        .collect();
    let mut after = c.clone();
    after.s = s_after;
    after.vertices = moved;
    let eliminated = eliminate_points(&mut after);
    Some(Closed { after, pieces, eliminated })
}

/// Drop consecutive points that coincide in 3d (a triangle when a feature collapses).
pub fn drop_coincident(frame: &FaceFrame, ring: &[FacePoint], e: f64) -> Vec<FacePoint> {
    let mut out: Vec<FacePoint> = Vec::with_capacity(ring.len());
    for p in ring {
        let q = frame.point(p.s, p.p);
        if out.last().is_none_or(|l| (frame.point(l.s, l.p) - q).length() > e) {
            out.push(*p);
        }
    }
    while out.len() > 1 {
        let (f, l) = (out[0], out[out.len() - 1]);
        if (frame.point(f.s, f.p) - frame.point(l.s, l.p)).length() <= e {
            out.pop();
        } else {
            break;
        }
    }
    out
}

/// Remove every feature whose end points coincide; its neighbours are joined. A joint
/// vertex keeps its place (it stays on its joint); two inner vertices meet at their middle.
pub fn eliminate_points(c: &mut FeatureCollection) -> Vec<u32> {
    let e = eps(c);
    let mut removed = Vec::new();
    let mut k = 0;
    while k < c.features.len() {
        if (c.vertices[k + 1] - c.vertices[k]).length() <= e {
            let m = c.features.len();
            let keep = if m == 1 {
                (c.vertices[0] + c.vertices[1]) * 0.5
            } else if k == 0 {
                c.vertices[0]
            } else if k + 1 == m {
                c.vertices[m]
            } else {
                (c.vertices[k] + c.vertices[k + 1]) * 0.5
            };
            removed.push(c.features[k].id);
            c.features.remove(k);
            c.vertices.remove(k + 1);
            c.vertices[k] = keep;
        } else {
            k += 1;
        }
    }
    removed
}

/// One pass of merging collinear neighbours and cancelling antiparallel overlapping
/// neighbours (issue 4). Returns the ids removed; empty when nothing changed.
pub fn merge_neighbours(c: &mut FeatureCollection) -> Vec<u32> {
    let e = eps(c);
    let mut removed = Vec::new();
    let mut j = 1;
    while j < c.vertices.len().saturating_sub(1) {
        let a = c.vertices[j] - c.vertices[j - 1];
        let b = c.vertices[j + 1] - c.vertices[j];
        let (la, lb) = (a.length(), b.length());
        let parallel = cross2(a, b).abs() <= EPS_ANGLE * la * lb;
        if !parallel || la <= e || lb <= e {
            j += 1;
            continue;
        }
        if a.dot(b) > 0.0 {
            // collinear, same direction: one feature; the joint-adjacent or left one stays
            let keep_right = c.features[j].descriptor.joint_continuity && !c.features[j - 1].descriptor.joint_continuity;
            let (stay, gone) = if keep_right { (j, j - 1) } else { (j - 1, j) };
            let jc = c.features[j - 1].descriptor.joint_continuity || c.features[j].descriptor.joint_continuity;
            c.features[stay].descriptor.joint_continuity = jc;
            removed.push(c.features[gone].id);
            c.features.remove(gone);
            c.vertices.remove(j);
        } else {
            // antiparallel and overlapping: the shorter is eliminated, the longer shortened
            if (la - lb).abs() <= e {
                removed.push(c.features[j - 1].id);
                removed.push(c.features[j].id);
                let last = j + 1 == c.vertices.len() - 1;
                let keep = if last { c.vertices[j + 1] } else { c.vertices[j - 1] };
                c.features.drain(j - 1..=j);
                c.vertices.drain(j..=j + 1);
                c.vertices[j - 1] = keep;
            } else if la > lb {
                removed.push(c.features[j].id);
                c.features.remove(j);
                c.vertices.remove(j);
            } else {
                removed.push(c.features[j - 1].id);
                c.features.remove(j - 1);
                c.vertices.remove(j);
            }
            j = j.saturating_sub(1).max(1);
        }
    }
    removed
}

/// Is `p` the same point as `q` within this collection's tolerance?
pub fn same_point(c: &FeatureCollection, p: DVec2, q: DVec2) -> bool {
    (p - q).length() <= eps(c)
}

/// The hole closing procedure (§8.1, Fig. 8.3, §9.3.1): feature `nid` (just brought down
/// to T) is cut at its lower end `P`; its contraction chord — the horizontal line from its
/// upper end `U` to the line of its neighbour `M` at `P` — becomes a new generated feature
/// `g` (score 0, contracted next); `M` is clipped at the chord's end `Q`. The triangle
/// `U, P, Q` (in the polyline's order) is the hole-closing polygon, flat in the segment
/// plane at the current `s`. Only a chord that ends on `M` itself is handled.
pub fn hole_close(c: &FeatureCollection, frame: &FaceFrame, nid: u32, g_id: u32) -> Result<(FeatureCollection, SweptPiece), String> {
    let n = c.features.iter().position(|f| f.id == nid).ok_or(format!("feature {nid} vanished before hole closing"))?;
    let m = c.features.len();
    let (p_idx, u_idx) = if c.vertices[n].y < c.vertices[n + 1].y { (n, n + 1) } else { (n + 1, n) };
    if p_idx == 0 || p_idx == m {
        return Err(format!("feature {nid}: lower end on a joint, no chord"));
    }
    let mi = if p_idx == n { n - 1 } else { n + 1 };
    let (pv, uv) = (c.vertices[p_idx], c.vertices[u_idx]);
    let (ma, mb) = (c.vertices[mi], c.vertices[mi + 1]);
    let q = crate::geom::line_intersection(uv, DVec2::X, ma, mb - ma).ok_or(format!("feature {nid}: its neighbour is horizontal, no chord"))?;
    let t = (q - ma).dot(mb - ma) / (mb - ma).length_squared();
    let e = eps(c);
    let tol = e / (mb - ma).length().max(e);
    if !(-tol..=1.0 + tol).contains(&t) {
        return Err(format!("feature {nid}: the chord leaves its neighbour {} (hole closing across several features is not implemented)", c.features[mi].id));
    }
    let mut out = c.clone();
    out.vertices[p_idx] = q;
    let g = &mut out.features[n];
    g.id = g_id;
    g.descriptor.generated = true;
    g.descriptor.joint_continuity = false;
    g.descriptor.orientation = crate::feature::FeatureOrientation::Horizontal;
    g.descriptor.fixed_shape = None;
    g.descriptor.parent = None;
    g.descriptor.child = None;
    g.source = None;
    let ring: Vec<FacePoint> = if p_idx == n { [q, pv, uv] } else { [uv, pv, q] }
        .iter()
        .map(|&p| FacePoint { s: c.s, p })
        .collect();
    let piece = SweptPiece { kind: PieceKind::HoleClosing, face: c.face, feature: Some(g_id), owner_edge: None, polygon: drop_coincident(frame, &ring, e) };
    let removed = eliminate_points(&mut out);
    if !removed.is_empty() {
        return Err(format!("hole closing of {nid} left a zero-length feature {removed:?}"));
    }
    Ok((out, piece))
}
