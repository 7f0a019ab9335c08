//! Constrained Delaunay triangulation of a planar region (spade), for the building's face
//! interiors (SPEC stage 7, issue 10: "each face's plain interior triangulated (spade CDT),
//! holes allowed"). A face interior is a large polygon whose boundary carries every event
//! point of the corner and edge pieces round it (many collinear vertices); ear clipping
//! gives fans of slivers there, Delaunay the best-shaped triangles on exactly those vertices.
//!
//! Every given vertex is kept and no Steiner point is added (the constraints are the loop
//! edges; a vertex lying exactly on one splits it, which is the conforming seam we want).
//! Inside is told topologically, not by sampling: faces are reached from the outside of the
//! convex hull, and each constraint edge crossed toggles inside/outside (so holes work).

use std::collections::VecDeque;

use glam::DVec3;
use spade::handles::{FixedFaceHandle, FixedVertexHandle, InnerTag};
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};

/// Triangulate the planar region bounded by `loops` (the outer loop and any holes, as
/// index loops into `points`, each without a repeated closing index), in the plane with
/// normal `normal`. Triangles are index triples into `points`, counter-clockwise about
/// `normal`. An error (the loops cross, two vertices coincide in the plane, a loop
/// touches another) leaves the choice of another triangulation to the caller.
pub fn triangulate_region(
    points: &[DVec3],
    normal: DVec3,
    loops: &[Vec<usize>],
) -> Result<Vec<[usize; 3]>, String> {
    let n = normal.normalize();
    if !n.is_finite() {
        return Err("the region has no plane".into());
    }
    // (u, v, n) is right-handed, so counter-clockwise in (u, v) is counter-clockwise about n
    let u = n.any_orthonormal_vector();
    let v = n.cross(u);
    let mut cdt: ConstrainedDelaunayTriangulation<Point2<f64>> =
        ConstrainedDelaunayTriangulation::new();
    let mut handle_of: Vec<Option<FixedVertexHandle>> = vec![None; points.len()];
    let mut index_of: Vec<usize> = Vec::new();
    for &i in loops.iter().flatten() {
        let p = points
            .get(i)
            .ok_or_else(|| format!("loop index {i} beyond {} points", points.len()))?;
        if handle_of[i].is_some() {
            return Err(format!(
                "vertex {i} appears twice in the loops (a pinched region)"
            ));
        }
        let h = cdt
            .insert(Point2::new(p.dot(u), p.dot(v)))
            .map_err(|e| format!("vertex {i}: {e:?}"))?;
        if h.index() != index_of.len() {
            let other = index_of.get(h.index()).copied().unwrap_or(usize::MAX);
            return Err(format!(
                "vertices {other} and {i} coincide in the face's plane"
            ));
        }
        index_of.push(i);
        handle_of[i] = Some(h);
    }
    for lp in loops {
        for k in 0..lp.len() {
            let (Some(a), Some(b)) = (handle_of[lp[k]], handle_of[lp[(k + 1) % lp.len()]]) else {
                return Err("a loop vertex was not inserted".into());
            };
            if !cdt.can_add_constraint(a, b) {
                return Err(format!(
                    "the boundary crosses itself at its edge {} → {}",
                    lp[k],
                    lp[(k + 1) % lp.len()]
                ));
            }
            cdt.add_constraint(a, b);
        }
    }
    let depth = crossing_depth(&cdt);
    let mut out = Vec::new();
    for f in cdt.inner_faces() {
        if depth[f.fix().index()] % 2 == 1 {
            out.push(f.vertices().map(|h| index_of[h.fix().index()]));
        }
    }
    // A region of N vertices in h + 1 loops has N + 2h − 2 triangles: fewer means a loop
    // vertex lay on another loop's edge or the loops touch.
    let holes = loops.len().saturating_sub(1);
    let expected = (index_of.len() + 2 * holes).saturating_sub(2);
    if out.len() != expected {
        return Err(format!(
            "{} triangles for a region that needs {expected}: its loops touch",
            out.len()
        ));
    }
    Ok(out)
}

/// For every face (by index; the outer face is 0), how many constraint edges a walk from
/// outside the convex hull must cross at least to reach it (0-1 breadth-first search).
fn crossing_depth(cdt: &ConstrainedDelaunayTriangulation<Point2<f64>>) -> Vec<u32> {
    let mut depth = vec![u32::MAX; cdt.num_all_faces()];
    let mut queue: VecDeque<(FixedFaceHandle<InnerTag>, u32)> = VecDeque::new();
    let relax = |queue: &mut VecDeque<_>,
                 depth: &mut Vec<u32>,
                 f: FixedFaceHandle<InnerTag>,
                 d: u32,
                 crossed: bool| {
        let nd = d + u32::from(crossed);
        if nd < depth[f.index()] {
            depth[f.index()] = nd;
            if crossed {
                queue.push_back((f, nd));
            } else {
                queue.push_front((f, nd));
            }
        }
    };
    for f in cdt.inner_faces() {
        for e in f.adjacent_edges() {
            if e.rev().face().is_outer() {
                relax(&mut queue, &mut depth, f.fix(), 0, e.is_constraint_edge());
            }
        }
    }
    while let Some((f, d)) = queue.pop_front() {
        if d > depth[f.index()] {
            continue;
        }
        for e in cdt.face(f).adjacent_edges() {
            if let Some(g) = e.rev().face().as_inner() {
                relax(&mut queue, &mut depth, g.fix(), d, e.is_constraint_edge());
            }
        }
    }
    depth
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(points: &[DVec3], tris: &[[usize; 3]]) -> f64 {
        tris.iter()
            .map(|t| {
                0.5 * (points[t[1]] - points[t[0]])
                    .cross(points[t[2]] - points[t[0]])
                    .z
            })
            .sum()
    }

    #[test]
    fn an_l_shaped_face_with_collinear_seam_points_keeps_every_vertex() {
        // an L of area 3 (2×2 minus the 1×1 corner), with two extra points on its long sides
        let p: Vec<DVec3> = [
            (0.0, 0.0),
            (1.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
            (0.0, 1.0),
        ]
        .iter()
        .map(|&(x, y)| DVec3::new(x, y, 0.0))
        .collect();
        let t = triangulate_region(&p, DVec3::Z, &[(0..8).collect()]).unwrap();
        assert_eq!(t.len(), 6);
        assert!(
            (area(&p, &t) - 3.0).abs() < 1e-12,
            "every triangle counter-clockwise, the L covered once"
        );
        let mut used: Vec<usize> = t.iter().flatten().copied().collect();
        used.sort_unstable();
        used.dedup();
        assert_eq!(used, (0..8).collect::<Vec<_>>());
    }

    #[test]
    fn a_square_ring_leaves_its_hole_open() {
        let sq = |s: f64| [(-s, -s), (s, -s), (s, s), (-s, s)].map(|(x, y)| DVec3::new(x, y, 0.0));
        let mut p: Vec<DVec3> = sq(2.0).to_vec();
        let mut hole = sq(1.0).to_vec();
        hole.reverse();
        p.extend(hole);
        let t = triangulate_region(&p, DVec3::Z, &[vec![0, 1, 2, 3], vec![4, 5, 6, 7]]).unwrap();
        assert_eq!(t.len(), 8, "N + 2h − 2 = 8 + 2 − 2");
        assert!((area(&p, &t) - 12.0).abs() < 1e-12, "16 − 4");
    }

    #[test]
    fn a_crossing_boundary_is_refused() {
        let p: Vec<DVec3> = [(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)]
            .iter()
            .map(|&(x, y)| DVec3::new(x, y, 0.0))
            .collect();
        assert!(triangulate_region(&p, DVec3::Z, &[(0..4).collect()]).is_err());
    }

    #[test]
    fn coincident_vertices_are_refused() {
        let p: Vec<DVec3> = [(0.0, 0.0), (1.0, 0.0), (1.0, 0.0), (0.0, 1.0)]
            .iter()
            .map(|&(x, y)| DVec3::new(x, y, 0.0))
            .collect();
        assert!(triangulate_region(&p, DVec3::Z, &[(0..4).collect()])
            .unwrap_err()
            .contains("coincide"));
    }
}
