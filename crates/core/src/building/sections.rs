//! Does a corner's edge section lie inside another edge's sweep? Each edge's sweep (§4,
//! the building's edge between two corner solutions) starts at that edge's section at
//! s = d — the features its detail put in the edge's two faces — and runs along the edge.
//! Another edge's section inside that sweep is surface inside surface, whatever the
//! contraction and the cap do: the corner's boundary itself crosses the neighbour's sweep.
//! It happens at a re-entrant edge whose two faces carry overhangs into the notch (the
//! copings of two parapets standing proud of both walls of an inner corner) when an edge's
//! d is shorter than the other's overhang (docs/ALGORITHM.md, "Real buildings", "A notch's
//! overhangs at a per-edge d").

use glam::DVec3;

use crate::compose::Composition;
use crate::geom::{segment_crosses_triangle, triangles_intersect};

/// A segment of one edge's section at s = d, in 3d.
type Segment = (DVec3, DVec3);

/// Per skeleton edge the segments of its section: the features its detail owns in the
/// collections of the composition, placed in 3d.
fn sections(c: &Composition) -> Vec<Vec<Segment>> {
    let k = &c.skeleton;
    let n = k.n();
    let mut out = vec![Vec::new(); n];
    for col in &c.collections {
        let frame = k.face_frame(col.face as usize);
        for (j, f) in col.features.iter().enumerate() {
            let owner = f.owner_edge as usize;
            if owner >= n || j + 1 >= col.vertices.len() {
                continue;
            }
            let (a, b) = (col.vertices[j], col.vertices[j + 1]);
            out[owner].push((frame.point(col.s, a), frame.point(col.s, b)));
        }
    }
    out
}

/// True when no real edge's section, nor its piece inside the corner, crosses another real
/// edge's sweep. Edge i's sweep: its section's segments swept along e_i as far as any
/// point of the sections lies from the top (farther, no other section can be met). Edge
/// j's piece: its section carried back along −e_j to the mitre of the two edges, where
/// their details meet inside the corner; whatever the contraction builds there lies on
/// that piece's side of the mitre. Virtual flat edges carry a reflex face's plain section
/// and have no sweep of their own; they are left out.
pub(super) fn sections_clear(c: &Composition, tol: f64) -> bool {
    let k = &c.skeleton;
    let n = k.n();
    let real: Vec<bool> = (0..n)
        .map(|i| !c.virtual_edges.contains(&(i as u32)))
        .collect();
    let parts = sections(c);
    let reach = parts
        .iter()
        .flatten()
        .flat_map(|(a, b)| [(*a - k.top).length(), (*b - k.top).length()])
        .fold(0.0, f64::max);
    let margin = DVec3::splat(tol);
    // The pairs of edges on either side of a re-entrant edge (θ > 180°): the two edges
    // whose details run away from the notch's two walls, the only ones whose overhangs
    // meet outside the corner's faces.
    let virtual_edges: Vec<bool> = real.iter().map(|r| !r).collect();
    let step = |from: usize, by: usize| crate::skeleton::nearest_real(&virtual_edges, from, by);
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for r in (0..n).filter(|&r| real[r] && c.theta_deg.get(r).is_some_and(|&t| t > 180.0)) {
        let (a, b) = (step(r, n - 1), step(r, 1));
        if a != b && a != r && b != r {
            pairs.push((a, b));
            pairs.push((b, a));
        }
    }
    for (i, j) in pairs {
        let run = k.edges[i] * reach;
        let strip: Vec<[DVec3; 3]> = parts[i]
            .iter()
            .flat_map(|&(a, b)| [[a, b, b + run], [a, b + run, a + run]])
            .collect();
        let Some((lo, hi)) = strip.iter().flatten().fold(None, |acc, &p| match acc {
            None => Some((p, p)),
            Some((lo, hi)) => Some((p.min(lo), p.max(hi))),
        }) else {
            continue;
        };
        {
            // Edge j's piece inside the corner: its section carried back along −e_j as far
            // as the mitre of edges i and j (the plane through the top normal to e_j − e_i,
            // where two details running along them meet).
            let (ei, ej) = (k.edges[i], k.edges[j]);
            let closing = 1.0 - ei.dot(ej);
            let back = |p: DVec3| {
                let over = ((p - k.top).dot(ej - ei) / closing).max(0.0);
                p - ej * over
            };
            // Only the parts outside both of edge j's faces (an overhang beyond the wall
            // and above the roof): a part inside a face is that face's section, which the
            // contraction may hand to the face's other detail before the mitre.
            let faces_of_j = [k.face_frame((j + n - 1) % n).normal, k.face_frame(j).normal];
            let outside = |p: DVec3| faces_of_j.iter().all(|m| (p - k.top).dot(*m) > tol);
            for &(a, b) in &parts[j] {
                let (ab, bb) = (back(a), back(b));
                let carried = outside(a) && outside(b);
                let mut piece = vec![[a, b, bb], [a, bb, ab]];
                piece.retain(|t| (t[2] - t[0]).length() > tol || (t[2] - t[1]).length() > tol);
                let (plo, phi) = (a.min(b).min(ab).min(bb), a.max(b).max(ab).max(bb));
                if plo.cmpgt(hi + margin).any() || phi.cmplt(lo - margin).any() {
                    continue;
                }
                if strip.iter().any(|t| segment_crosses_triangle(a, b, t, tol))
                    || (carried
                        && closing > crate::tolerance::NEAR_ZERO
                        && piece
                            .iter()
                            .any(|p| strip.iter().any(|t| triangles_intersect(p, t, tol))))
                {
                    return false;
                }
            }
        }
    }
    true
}
