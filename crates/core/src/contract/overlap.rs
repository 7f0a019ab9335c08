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
    if jl.y.abs() < 1e-12 || jr.y.abs() < 1e-12 {
        return None;
    }
    // left: x = −s·sin(λ/2) + (jl.x/jl.y)·y; right: x = s·sin(λ/2) + (jr.x/jr.y)·y
    let (a, b) = (jl.x / jl.y, jr.x / jr.y);
    let sh = crate::geom::DetMath::dsin(f.half_angle);
    if sh.abs() < 1e-12 {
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
    let scale = crate::feature::analysis::scale(c).max(1e-9);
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
        if off > 1e-6 * scale {
            continue; // not on this face's seam (the details' joint points differ)
        }
        let s = c.s - along;
        floor = Some(floor.map_or(s, |x: f64| x.max(s)));
    }
    floor
}
