//! No self-intersection (SPEC invariants): no two triangles that share no vertex cross.
//! Candidate pairs come from a uniform grid (each pair is tested once, in the first
//! cell both bounding boxes share), so the check scales to 100k triangles. The test is a
//! careful f64 plane/interval test (Möller 1997) with the documented tolerance: two
//! triangles cross when their common part is longer than `tol` — touching is not crossing.

use std::collections::HashMap;

use glam::{DVec2, DVec3};
use serde::Serialize;

use super::Failure;
use crate::solution::Mesh;

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IntersectionReport {
    /// Candidate pairs tested exactly (bounding boxes overlap, no shared vertex).
    pub tested_pairs: usize,
    /// Crossing pairs (at most 100 listed).
    pub pairs: Vec<[u32; 2]>,
    pub count: usize,
}

type Cell = (i64, i64, i64);

pub(super) fn check_self_intersection(
    mesh: &Mesh,
    tol: f64,
    failures: &mut Vec<Failure>,
) -> IntersectionReport {
    let tris: Vec<[DVec3; 3]> = mesh
        .triangles
        .iter()
        .map(|t| t.map(|i| mesh.positions[i as usize]))
        .collect();
    let boxes: Vec<(DVec3, DVec3)> = tris
        .iter()
        .map(|t| {
            (
                t[0].min(t[1]).min(t[2]) - DVec3::splat(tol),
                t[0].max(t[1]).max(t[2]) + DVec3::splat(tol),
            )
        })
        .collect();
    let mut report = IntersectionReport {
        tested_pairs: 0,
        pairs: Vec::new(),
        count: 0,
    };
    if tris.len() < 2 {
        return report;
    }
    let lo = boxes
        .iter()
        .fold(DVec3::splat(f64::INFINITY), |a, b| a.min(b.0));
    let hi = boxes
        .iter()
        .fold(DVec3::splat(f64::NEG_INFINITY), |a, b| a.max(b.1));
    let mean_extent =
        boxes.iter().map(|b| (b.1 - b.0).max_element()).sum::<f64>() / boxes.len() as f64;
    let cell = mean_extent.max((hi - lo).max_element() / 64.0).max(tol);
    let to_cell = |p: DVec3| -> Cell {
        let q = (p - lo) / cell;
        (q.x.floor() as i64, q.y.floor() as i64, q.z.floor() as i64)
    };
    let mut grid: HashMap<Cell, Vec<u32>> = HashMap::new();
    for (t, b) in boxes.iter().enumerate() {
        let (c0, c1) = (to_cell(b.0), to_cell(b.1));
        for x in c0.0..=c1.0 {
            for y in c0.1..=c1.1 {
                for z in c0.2..=c1.2 {
                    grid.entry((x, y, z)).or_default().push(t as u32);
                }
            }
        }
    }
    let mut crossing = Vec::new();
    for t in 0..tris.len() {
        let (c0, c1) = (to_cell(boxes[t].0), to_cell(boxes[t].1));
        for x in c0.0..=c1.0 {
            for y in c0.1..=c1.1 {
                for z in c0.2..=c1.2 {
                    let Some(list) = grid.get(&(x, y, z)) else {
                        continue;
                    };
                    for &u in list {
                        let u = u as usize;
                        if u <= t {
                            continue;
                        }
                        let (a, b) = (boxes[t], boxes[u]);
                        if a.0.cmpgt(b.1).any() || b.0.cmpgt(a.1).any() {
                            continue;
                        }
                        // test the pair only in the first cell both boxes share
                        if to_cell(a.0.max(b.0)) != (x, y, z) {
                            continue;
                        }
                        let (ta, tb) = (mesh.triangles[t], mesh.triangles[u]);
                        if ta.iter().any(|i| tb.contains(i)) {
                            continue;
                        }
                        report.tested_pairs += 1;
                        if triangles_intersect(&tris[t], &tris[u], tol) {
                            crossing.push([t as u32, u as u32]);
                        }
                    }
                }
            }
        }
    }
    crossing.sort_unstable();
    report.count = crossing.len();
    if let Some(&first) = crossing.first() {
        failures.push(Failure::SelfIntersection {
            count: crossing.len(),
            first,
        });
    }
    crossing.truncate(100);
    report.pairs = crossing;
    report
}

/// Signed distances of `t`'s vertices to the plane of `p` (unit normal); `None` when `p`
/// has no plane.
fn distances(p: &[DVec3; 3], t: &[DVec3; 3]) -> Option<(DVec3, [f64; 3])> {
    let n = (p[1] - p[0]).cross(p[2] - p[0]);
    if n.length() == 0.0 {
        return None;
    }
    let n = n.normalize();
    Some((n, t.map(|q| n.dot(q - p[0]))))
}

/// The interval that triangle `t` (distances `d` to the other plane) covers on the line
/// with direction `dir`.
fn interval(t: &[DVec3; 3], d: [f64; 3], dir: DVec3, tol: f64) -> Option<(f64, f64)> {
    let mut ts: Vec<f64> = Vec::with_capacity(3);
    for k in 0..3 {
        if d[k].abs() <= tol {
            ts.push(dir.dot(t[k]));
        }
        let (i, j) = (k, (k + 1) % 3);
        if (d[i] > tol && d[j] < -tol) || (d[i] < -tol && d[j] > tol) {
            let r = d[i] / (d[i] - d[j]);
            ts.push(dir.dot(t[i] + (t[j] - t[i]) * r));
        }
    }
    let lo = ts.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

/// Do the triangles cross over more than `tol`?
pub fn triangles_intersect(a: &[DVec3; 3], b: &[DVec3; 3], tol: f64) -> bool {
    let (Some((na, db)), Some((nb, da))) = (distances(a, b), distances(b, a)) else {
        return false;
    };
    let side = |d: [f64; 3]| d.iter().all(|&x| x > tol) || d.iter().all(|&x| x < -tol);
    if side(db) || side(da) {
        return false;
    }
    // Coplanar within the tolerance: every vertex of one lies within `tol` of the other's
    // plane. The planes' intersection line is then ill-defined (two strips of one plane
    // meeting at a seam differ by ~1e-8 rad after rounding) and the interval test along it
    // would report the whole projections as overlapping; test the overlap in the plane.
    if db.iter().all(|x| x.abs() <= tol) {
        return coplanar_overlap(a, b, na, tol);
    }
    if da.iter().all(|x| x.abs() <= tol) {
        return coplanar_overlap(b, a, nb, tol);
    }
    let dir = na.cross(nb);
    if dir.length() <= 1e-12 {
        return false; // parallel planes farther apart than tol
    }
    let dir = dir.normalize();
    let (Some(ia), Some(ib)) = (interval(a, da, dir, tol), interval(b, db, dir, tol)) else {
        return false;
    };
    ia.1.min(ib.1) - ia.0.max(ib.0) > tol
}

/// Coplanar triangles overlap with more than `tol` (separating axis test in the plane).
fn coplanar_overlap(a: &[DVec3; 3], b: &[DVec3; 3], n: DVec3, tol: f64) -> bool {
    let u = n.any_orthonormal_vector();
    let v = n.cross(u);
    let flat = |t: &[DVec3; 3]| t.map(|p| DVec2::new(p.dot(u), p.dot(v)));
    let (pa, pb) = (flat(a), flat(b));
    for tri in [&pa, &pb] {
        for k in 0..3 {
            let e = tri[(k + 1) % 3] - tri[k];
            let axis = DVec2::new(-e.y, e.x);
            if axis.length() == 0.0 {
                continue;
            }
            let axis = axis.normalize();
            let span = |t: &[DVec2; 3]| {
                let s = t.map(|p| p.dot(axis));
                (s[0].min(s[1]).min(s[2]), s[0].max(s[1]).max(s[2]))
            };
            let (x, y) = (span(&pa), span(&pb));
            if x.1.min(y.1) - x.0.max(y.0) <= tol {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(p: [(f64, f64, f64); 3]) -> [DVec3; 3] {
        p.map(|(x, y, z)| DVec3::new(x, y, z))
    }

    #[test]
    fn nearly_coplanar_triangles_are_judged_in_their_plane() {
        // two triangles of (almost) one plane, tilted by 2e-8 rad about the x axis, on
        // either side of the line y = 0 (a seam between two coplanar strips: found in
        // corpus/mix-rand-n4-ormn); far apart along the plane's intersection line, but
        // sharing nothing in the plane
        let k = 2e-8;
        let a = tri([(0., 0.001, 0.), (1., 0.001, 0.), (1., 0.02, 0.)]);
        let b = tri([
            (-0.01, -0.001, 0.),
            (1.2, -0.03, -1.2 * k),
            (0.0, -0.001, 0.),
        ]);
        let tol = 1e-7; // every vertex lies within tol of the other's plane
        assert!(!triangles_intersect(&a, &b, tol));
        assert!(!triangles_intersect(&b, &a, tol));
        // the same, overlapping in the plane: a crossing
        let c = tri([(0.5, -0.01, 0.), (1.2, 0.03, 1.2 * k), (0.5, 0.01, 0.)]);
        assert!(triangles_intersect(&a, &c, tol));
    }

    #[test]
    fn piercing_triangles_cross_and_separate_ones_do_not() {
        let a = tri([(0., 0., 0.), (2., 0., 0.), (0., 2., 0.)]);
        let b = tri([(0.5, 0.5, -1.), (0.5, 0.5, 1.), (1.5, -0.5, 0.)]);
        assert!(triangles_intersect(&a, &b, 1e-9));
        let c = tri([(0., 0., 1.), (2., 0., 1.), (0., 2., 1.)]);
        assert!(!triangles_intersect(&a, &c, 1e-9));
        // touching at one point only: not a crossing
        let d = tri([(0.5, 0.5, 0.), (0.5, 0.5, 1.), (1.0, 0.0, 1.)]);
        assert!(!triangles_intersect(&a, &d, 1e-9));
    }

    #[test]
    fn coplanar_overlap_counts() {
        let a = tri([(0., 0., 0.), (2., 0., 0.), (0., 2., 0.)]);
        let b = tri([(0.5, 0.5, 0.), (3., 0.5, 0.), (0.5, 3., 0.)]);
        assert!(triangles_intersect(&a, &b, 1e-9));
        let c = tri([(2., 2., 0.), (3., 2., 0.), (2., 3., 0.)]);
        assert!(!triangles_intersect(&a, &c, 1e-9));
    }
}
