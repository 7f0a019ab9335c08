//! No self-intersection (SPEC invariants): no two triangles that share no vertex cross.
//! Candidate pairs come from a uniform grid (each pair is tested once, in the first
//! cell both bounding boxes share), so the check scales to 100k triangles. The grid is one
//! sorted list of (cell, triangle) rather than a hash map of lists: no hashing and one
//! allocation per mesh. The test is a
//! careful f64 plane/interval test (Möller 1997) with the documented tolerance: two
//! triangles cross when their common part is longer than `tol` — touching is not crossing.

use glam::DVec3;
use serde::Serialize;

use super::Failure;
use crate::geom::triangles_intersect;
use crate::solution::Mesh;

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
    // Each box's cells, and the grid as one sorted list of (cell, triangle): each cell's
    // triangles ascending. The cells lie in 0..=to_cell(hi) on every axis (to_cell is
    // monotone, a NaN goes to 0), at most 65 a side (cell ≥ extent / 64), so the cell's
    // linear index is its key.
    let span: Vec<(Cell, Cell)> = boxes.iter().map(|b| (to_cell(b.0), to_cell(b.1))).collect();
    let top = to_cell(hi);
    let (ny, nz) = (top.1 + 1, top.2 + 1);
    let key = |c: Cell| -> u64 { ((c.0 * ny + c.1) * nz + c.2) as u64 };
    let mut grid: Vec<(u64, u32)> = Vec::with_capacity(boxes.len());
    for (t, &(c0, c1)) in span.iter().enumerate() {
        for x in c0.0..=c1.0 {
            for y in c0.1..=c1.1 {
                for z in c0.2..=c1.2 {
                    grid.push((key((x, y, z)), t as u32));
                }
            }
        }
    }
    grid.sort_unstable();
    // Within a cell, the triangles by the low x of their boxes: a pair whose x ranges are
    // apart fails the box test, so each triangle's scan stops at the first box that starts
    // beyond its own (the pairs tested are the same as over every pair of the cell). Only
    // for finite boxes: a NaN coordinate fails no box test, so there every pair is scanned.
    let sweep = boxes.iter().all(|b| b.0.is_finite() && b.1.is_finite());
    let mut crossing = Vec::new();
    let mut order: Vec<usize> = Vec::new();
    for list in grid.chunk_by(|p, q| p.0 == q.0) {
        let cell = list[0].0;
        order.clear();
        order.extend(list.iter().map(|&(_, t)| t as usize));
        if sweep {
            order.sort_unstable_by(|&t, &u| boxes[t].0.x.total_cmp(&boxes[u].0.x));
        }
        for (i, &first) in order.iter().enumerate() {
            for &second in &order[i + 1..] {
                if sweep && boxes[second].0.x > boxes[first].1.x {
                    break;
                }
                let (t, u) = (first.min(second), first.max(second));
                // test the pair only in the first cell both boxes share: the cell of the
                // larger of their lower corners (to_cell of a max is the max of to_cells)
                let (ct, cu) = (span[t].0, span[u].0);
                if key((ct.0.max(cu.0), ct.1.max(cu.1), ct.2.max(cu.2))) != cell {
                    continue;
                }
                let (a, b) = (boxes[t], boxes[u]);
                if a.0.cmpgt(b.1).any() || b.0.cmpgt(a.1).any() {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The grid finds exactly the pairs a scan of every pair finds: boxes (grown by `tol`)
    /// that overlap, sharing no vertex; and the same crossings. Triangles of very different
    /// sizes (a few large ones over many small ones, as a building's faces over its
    /// corners' details), some crossing, some sharing vertices, one with a NaN corner.
    #[test]
    fn grid_tests_the_pairs_of_every_pair_scan() {
        let mut seed = 7u64;
        let mut next = move || {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for with_nan in [false, true] {
            let mut positions = Vec::new();
            let mut triangles = Vec::new();
            for k in 0..300 {
                let size = if k % 50 == 0 { 4.0 } else { 0.05 };
                let c = DVec3::new(next(), next(), next()) * 3.0;
                let base = positions.len() as u32;
                for _ in 0..3 {
                    positions.push(c + DVec3::new(next(), next(), next()) * size);
                }
                triangles.push([base, base + 1, base + 2]);
                if k % 7 == 0 && base > 0 {
                    triangles.push([base - 1, base, base + 2]);
                }
            }
            if with_nan {
                positions[4].y = f64::NAN;
            }
            let mesh = Mesh {
                positions,
                triangles,
                triangle_piece: Vec::new(),
                pieces: Vec::new(),
            };
            let tol = 1e-9;
            let report = check_self_intersection(&mesh, tol, &mut Vec::new());
            let (mut tested, mut crossing) = (0, Vec::new());
            let tri = |t: usize| mesh.triangles[t].map(|i| mesh.positions[i as usize]);
            let bbox = |t: usize| {
                let p = tri(t);
                (
                    p[0].min(p[1]).min(p[2]) - DVec3::splat(tol),
                    p[0].max(p[1]).max(p[2]) + DVec3::splat(tol),
                )
            };
            for t in 0..mesh.triangles.len() {
                for u in t + 1..mesh.triangles.len() {
                    let (a, b) = (bbox(t), bbox(u));
                    let shared = mesh.triangles[t]
                        .iter()
                        .any(|i| mesh.triangles[u].contains(i));
                    if a.0.cmpgt(b.1).any() || b.0.cmpgt(a.1).any() || shared {
                        continue;
                    }
                    tested += 1;
                    if triangles_intersect(&tri(t), &tri(u), tol) {
                        crossing.push([t as u32, u as u32]);
                    }
                }
            }
            assert!(
                tested > 100 && !crossing.is_empty(),
                "{tested} {crossing:?}"
            );
            assert_eq!(report.tested_pairs, tested, "NaN: {with_nan}");
            assert_eq!(report.count, crossing.len());
            crossing.truncate(100);
            assert_eq!(report.pairs, crossing);
        }
    }
}
