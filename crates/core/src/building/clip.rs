//! A plane cut of the building mesh near one corner (docs/ALGORITHM.md, "Open boundaries",
//! "Corners past the open end"): a corner a few centimetres from the model's open boundary
//! is solved at the d it needs, so its pieces, the sweeps of its edges and its faces'
//! interiors may reach past the missing wall's plane; everything of them on the far side
//! goes, the triangles that straddle the plane are split at it, and the cut edges are the
//! mesh's boundary there.

use std::collections::BTreeMap;

use glam::DVec3;

use super::builder::PieceRole;
use crate::solution::Mesh;

/// Which side of the plane a vertex is on, within `tol` (the weld tolerance: a vertex that
/// close is on the plane and kept as it is).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    Kept,
    On,
    Gone,
}

fn side(s: f64, tol: f64) -> Side {
    if crate::tolerance::same_point(DVec3::new(s, 0.0, 0.0), DVec3::ZERO, tol) {
        Side::On
    } else if s > 0.0 {
        Side::Kept
    } else {
        Side::Gone
    }
}

/// Cut the triangles of the pieces `cut` selects by the plane through `point` with unit
/// `normal` pointing to the model's side: triangles wholly past it go, triangles across it
/// keep their model side (one or two triangles, in the original winding), each cut edge's
/// new vertex shared by both triangles on that edge (`made`, kept across the cuts of one
/// mesh: a triangle cut by one corner's plane and its neighbour by another's). Returns how many triangles changed.
pub(super) fn clip(
    mesh: &mut Mesh,
    roles: &[PieceRole],
    cut: &dyn Fn(PieceRole) -> bool,
    point: DVec3,
    normal: DVec3,
    tol: f64,
    made: &mut BTreeMap<(u32, u32), u32>,
) -> usize {
    let dist = |p: DVec3| (p - point).dot(normal);
    let mut triangles = Vec::with_capacity(mesh.triangles.len());
    let mut pieces = Vec::with_capacity(mesh.triangles.len());
    let mut changed = 0;
    let old_t = std::mem::take(&mut mesh.triangles);
    let old_p = std::mem::take(&mut mesh.triangle_piece);
    for (t, piece) in old_t.into_iter().zip(old_p) {
        let selected = roles.get(piece as usize).is_some_and(|&r| cut(r));
        let s = t.map(|v| dist(mesh.positions[v as usize]));
        let sides = s.map(|x| side(x, tol));
        if !selected || !sides.contains(&Side::Gone) {
            triangles.push(t);
            pieces.push(piece);
            continue;
        }
        changed += 1;
        if !sides.contains(&Side::Kept) {
            continue; // wholly past the plane (or on it): gone
        }
        // Sutherland–Hodgman on one triangle: its model side is a triangle or a quad.
        let mut poly: Vec<u32> = Vec::with_capacity(4);
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let (sa, sb) = (sides[k], sides[(k + 1) % 3]);
            if sa != Side::Gone {
                poly.push(a);
            }
            let crosses = matches!(
                (sa, sb),
                (Side::Kept, Side::Gone) | (Side::Gone, Side::Kept)
            );
            if crosses {
                let key = (a.min(b), a.max(b));
                // The same cut of the same edge, by this plane or one within `tol` of it
                // (another corner's cut by the same missing wall), is the same vertex:
                // the two triangles on the edge stay joined.
                let known = made
                    .get(&key)
                    .copied()
                    .filter(|&id| side(dist(mesh.positions[id as usize]), tol) == Side::On);
                let id = match known {
                    Some(id) => id,
                    None => {
                        let (pa, pb) = (mesh.positions[a as usize], mesh.positions[b as usize]);
                        let (da, db) = (s[k], s[(k + 1) % 3]);
                        let x = pa + (pb - pa) * (da / (da - db));
                        // On the plane exactly (the line's point, then projected).
                        let x = x - normal * dist(x);
                        mesh.positions.push(x);
                        let id = mesh.positions.len() as u32 - 1;
                        made.insert(key, id);
                        id
                    }
                };
                poly.push(id);
            }
        }
        // The kept part is convex (a triangle less a triangle): a fan keeps the winding.
        // A quad is split by the diagonal whose thinner triangle is the less thin (a kept
        // vertex near the plane leaves a thin one on the other diagonal).
        let start = if poly.len() == 4 {
            let thinness = |t: [u32; 3]| {
                let [a, b, c] = t.map(|v| mesh.positions[v as usize]);
                let longest = a.distance(b).max(b.distance(c)).max(c.distance(a));
                (b - a).cross(c - a).length() / longest.max(f64::MIN_POSITIVE)
            };
            let worst = |k: usize| {
                let q = |i: usize| poly[(k + i) % 4];
                thinness([q(0), q(1), q(2)]).min(thinness([q(0), q(2), q(3)]))
            };
            if worst(1) > worst(0) {
                1
            } else {
                0
            }
        } else {
            0
        };
        let m = poly.len();
        for k in 1..m.saturating_sub(1) {
            triangles.push([
                poly[start],
                poly[(start + k) % m],
                poly[(start + k + 1) % m],
            ]);
            pieces.push(piece);
        }
    }
    mesh.triangles = triangles;
    mesh.triangle_piece = pieces;
    changed
}

/// The pieces near corner `corner` (its own, the sweeps of its edges, its faces'
/// interiors): the ones a plane at its open end may cut.
pub(super) fn near_corner(corner: u32, edges: &[u32], faces: &[Option<u32>], r: PieceRole) -> bool {
    match r {
        PieceRole::Corner { corner: c } => c == corner,
        PieceRole::EdgeSweep { edge } => edges.contains(&edge),
        PieceRole::FaceInterior { face } => faces.contains(&Some(face)),
    }
}
