//! Partial overlapping beyond base line length zero (§7.3, Figs. 7.11–7.12): "the
//! intersection lines of the bisector planes of each pair of neighbour edges … differ from
//! each other. The consequence of this is the partial overlapping of the feature collections
//! of each corner side, which poses additional restrictions on the contraction length of
//! individual features."
//!
//! Our reading (docs/ALGORITHM.md, §8 "Partial overlapping"). The joint point of face `i` on
//! edge `i` runs along one fixed line, the *seam*, which it shares with the right joint point
//! of face `i−1`; the seam lies in the bisector plane `B_i` of edge `i`. Face `i−1`'s joint
//! lines meet on the seam where the seam crosses `B_{i−1}` (at the height of its right joint
//! vertex): there face `i−1` has width zero, and beyond that point it no longer borders the
//! seam. Face `i`'s joint point running further down the seam would sweep a strip on the far
//! side of `B_{i−1}` — over the region that belongs to face `i−1`'s other neighbour, the
//! overlap of Fig. 7.11. So each joint point has a *floor* on its seam: the point where the
//! neighbour's joints meet. Only one of the two meeting points on a seam is ever reached (the
//! one nearer the boundary ends the seam); the face's own is its ordinary collapse. For
//! n = 3 the three bisector planes share one line, the floors are the faces' own collapse
//! points and this adds nothing.
//!
//! Both joint points of a face move with `s` only (the joint invariant), so the floor is a
//! lower bound on `s`, hence an upper bound on δa for every contraction of the face.

use crate::feature::FeatureCollection;
use crate::skeleton::FaceFrame;

/// Where the joints of face `c` (frame `f`) meet at height `y`: the point of `c`'s segment
/// plane family where its width at `y` is zero (`None` when the joints are parallel).
fn joints_meet_at_height(c: &FeatureCollection, f: &FaceFrame, y: f64) -> Option<glam::DVec3> {
    let (jl, jr) = (c.left_joint, c.right_joint);
    if jl.y.abs() < crate::tolerance::NEAR_ZERO || jr.y.abs() < crate::tolerance::NEAR_ZERO {
        return None;
    }
    // left: x = −s·sin(λ/2) + (jl.x/jl.y)·y; right: x = s·sin(λ/2) + (jr.x/jr.y)·y
    let (a, b) = (jl.x / jl.y, jr.x / jr.y);
    let sh = crate::geom::DetMath::dsin(f.half_angle);
    if sh.abs() < crate::tolerance::NEAR_ZERO {
        return None;
    }
    let s = (a - b) * y / (2.0 * sh);
    let x = s * sh + b * y;
    let q = f.point(s, glam::DVec2::new(x, y));
    q.is_finite().then_some(q)
}

/// The smallest `s` face `i` may reach without one of its joint points running past the
/// point where the neighbour on that seam has closed (`None`: no such floor).
pub fn seam_floor(faces: &[FeatureCollection], frames: &[FaceFrame], i: usize) -> Option<f64> {
    let n = faces.len();
    let c = &faces[i];
    let f = &frames[i];
    let (first, last) = (*c.vertices.first()?, *c.vertices.last()?);
    let scale = crate::feature::analysis::scale(c).max(crate::tolerance::EPS_LEN);
    let mut floor: Option<f64> = None;
    // left seam: edge i, shared with face i−1's right joint; right seam: edge i+1, face i+1's left
    let prev = (i + n - 1) % n;
    let next = (i + 1) % n;
    let sides = [
        (
            f.point(c.s, first),
            f.left,
            &faces[prev],
            &frames[prev],
            faces[prev].vertices.last().map(|v| v.y),
        ),
        (
            f.point(c.s, last),
            f.right,
            &faces[next],
            &frames[next],
            faces[next].vertices.first().map(|v| v.y),
        ),
    ];
    for (p, edge, nc, nf, ny) in sides {
        if n < 4 {
            break; // the bisector planes of a trihedral corner share one line (see above)
        }
        let Some(y) = ny else { continue };
        let Some(q) = joints_meet_at_height(nc, nf, y) else {
            continue;
        };
        // the joint point moves by −Δs·edge: it reaches q after Δs = (p − q)·edge
        let along = (p - q).dot(edge);
        let off = ((p - q) - edge * along).length();
        if off > crate::tolerance::LOOSE_RELATIVE * scale {
            continue; // not on this face's seam (the details' joint points differ)
        }
        let s = c.s - along;
        floor = Some(floor.map_or(s, |x: f64| x.max(s)));
    }
    floor
}

/// A lower bound on a face's `s` and what it guards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Floor {
    pub s: f64,
    /// The floor makes the face's joint point stop where its neighbour's stops on their
    /// shared seam (`seam_stops`), rather than partial overlapping's closing point.
    pub seam_stop: bool,
}

/// The higher of two floors (the one that binds).
pub fn higher(a: Option<Floor>, b: Option<Floor>) -> Option<Floor> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if y.s > x.s { y } else { x }),
        (x, None) => x,
        (None, y) => y,
    }
}

/// Seam points of neighbouring faces that nearly coincide become one point. Where the two
/// faces sharing edge `i` stop with their joint points on the seam closer than T apart (and
/// not at the same point), the face whose joint point ran further swept the seam between the
/// two stops, and the cap closes the gap beside it: an arris shorter than T in 3d, although
/// every feature of both collections is ≥ T (docs/ALGORITHM.md, "Surface buildability").
/// Returns `(face, s)`: the face that ran further and the `s` at which its joint point is at
/// the other's stop — a floor for that face, so that the two stops are one point.
pub fn seam_stops(faces: &[FeatureCollection], frames: &[FaceFrame], t: f64) -> Vec<(usize, f64)> {
    let n = faces.len();
    let mut out = Vec::new();
    for i in 0..n {
        let prev = (i + n - 1) % n;
        let (Some(first), Some(last)) = (faces[i].vertices.first(), faces[prev].vertices.last())
        else {
            continue;
        };
        // face i's left joint point and face i−1's right joint point, both on seam i
        let p = frames[i].point(faces[i].s, *first);
        let q = frames[prev].point(faces[prev].s, *last);
        let edge = frames[i].left;
        let scale = crate::feature::analysis::scale(&faces[i])
            .max(crate::feature::analysis::scale(&faces[prev]));
        let gap = (p - q).dot(edge);
        let off = ((p - q) - edge * gap).length();
        if off > crate::tolerance::LOOSE_RELATIVE * scale {
            continue; // the details' joint points are not on one seam line
        }
        let size = crate::tolerance::size_of([(p - frames[i].top).length()]);
        if crate::tolerance::same_point(p, q, crate::tolerance::weld_tolerance(size))
            || !crate::tolerance::is_short(gap.abs(), t)
        {
            continue;
        }
        // a joint point moves by −Δs·edge: the one with the smaller `·edge` ran further and
        // meets the other's stop at s + |gap|
        if gap > 0.0 {
            out.push((prev, faces[prev].s + gap));
        } else {
            out.push((i, faces[i].s - gap));
        }
    }
    out
}

/// The 3d triangles of a swept piece of face `frame`'s contraction.
fn piece_triangles(
    frame: &FaceFrame,
    piece: &crate::steplog::SweptPiece,
    tol: f64,
) -> Vec<[glam::DVec3; 3]> {
    let pts: Vec<glam::DVec3> = piece
        .polygon
        .iter()
        .map(|q| frame.point(q.s, q.p))
        .collect();
    if pts.len() < 3 {
        return Vec::new();
    }
    // Newell's normal of the planar polygon
    let mut normal = glam::DVec3::ZERO;
    for (k, a) in pts.iter().enumerate() {
        normal += a.cross(pts[(k + 1) % pts.len()]);
    }
    if normal.length() <= crate::tolerance::NEAR_ZERO {
        return Vec::new();
    }
    let ids = crate::geom::triangulate::triangulate_polygon(&pts, normal, tol)
        .unwrap_or_else(|_| (1..pts.len() - 1).map(|k| [0, k, k + 1]).collect());
    ids.into_iter().map(|t| t.map(|k| pts[k])).collect()
}

/// Partial overlapping of faces that are not neighbours (§7.3, Figs. 7.11–7.12). Beyond
/// base line length zero each face's joints meet on the intersection line of its two
/// bisector planes; for n ≥ 4 those lines differ, and a face running far past zero reaches
/// into the wedge of a face that is not its neighbour. No seam is shared there, so
/// `seam_floor` does not guard it: the strips of opposite faces of a 4-edge corner cross.
/// The steps from `base` on (one plan's, all of one face) are refused when one of their
/// swept pieces crosses (more than touches; triangles sharing a vertex are not tested, as in
/// the validator) a piece an earlier step swept on a face that is not that face's neighbour. Returns why, in words.
pub fn crosses_apart(
    n: usize,
    frames: &[FaceFrame],
    faces: &[FeatureCollection],
    steps: &[crate::steplog::Step],
    base: usize,
) -> Option<String> {
    if n < 4 {
        return None; // a trihedral corner's faces are all neighbours
    }
    let (old, new) = steps.split_at(base.min(steps.len()));
    let face = new.first()?.face as usize;
    let near = |j: usize| j == face || j == (face + 1) % n || (j + 1) % n == face;
    let size = crate::tolerance::size_of(
        new.iter()
            .chain(old)
            .flat_map(|st| st.pieces.iter())
            .flat_map(|pc| pc.polygon.iter().map(|q| q.p.length() + q.s.abs())),
    );
    let tol = crate::tolerance::weld_tolerance(size);
    let mine: Vec<[glam::DVec3; 3]> = new
        .iter()
        .flat_map(|st| st.pieces.iter())
        .filter(|pc| (pc.face as usize) < n && pc.face as usize == face)
        .flat_map(|pc| piece_triangles(&frames[face], pc, tol))
        .collect();
    if mine.is_empty() {
        return None;
    }
    for st in old {
        for pc in &st.pieces {
            let j = pc.face as usize;
            if j >= n || near(j) {
                continue;
            }
            for b in piece_triangles(&frames[j], pc, tol) {
                // as the validator: triangles sharing a vertex (welded in the mesh) touch
                let shares = |a: &[glam::DVec3; 3]| {
                    a.iter()
                        .any(|p| b.iter().any(|q| crate::tolerance::same_point(*p, *q, tol)))
                };
                if mine
                    .iter()
                    .any(|a| !shares(a) && crate::geom::triangles_intersect(a, &b, tol))
                {
                    return Some(format!(
                        "face {face}: its step would cross step {}'s strip of face {j}, not its neighbour (§7.3)",
                        st.index
                    ));
                }
            }
        }
    }
    // A face that has not swept yet has no strip, but its standing section is part of the
    // surface all the same (the boundary at s = d, where the cap meets it): a strip running
    // over it crosses whatever closes that face (seen at an inner wall corner under a
    // parapet, θ ≈ 271°: a roof half's parapet top swept beyond zero over the wall's section).
    for c in faces
        .iter()
        .filter(|c| (c.face as usize) < n && !near(c.face as usize))
    {
        let j = c.face as usize;
        let pts: Vec<glam::DVec3> = c
            .vertices
            .iter()
            .map(|&p| frames[j].point(c.s, p))
            .collect();
        for w in pts.windows(2) {
            let shares = |t: &[glam::DVec3; 3]| {
                t.iter()
                    .any(|q| w.iter().any(|p| crate::tolerance::same_point(*p, *q, tol)))
            };
            if mine
                .iter()
                .any(|t| !shares(t) && crate::geom::segment_crosses_triangle(w[0], w[1], t, tol))
            {
                return Some(format!(
                    "face {face}: its step would cross the section of face {j}, not its neighbour (§7.3)"
                ));
            }
        }
    }
    None
}
