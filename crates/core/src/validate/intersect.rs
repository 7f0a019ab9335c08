//! No self-intersection (SPEC invariants): no two triangles that share no vertex cross.
//! Candidate pairs come from a uniform grid (each pair is tested once, in the first
//! cell both bounding boxes share), so the check scales to 100k triangles. The test is a
//! careful f64 plane/interval test (Möller 1997) with the documented tolerance: two
//! triangles cross when their common part is longer than `tol` — touching is not crossing.

use std::collections::HashMap;

use glam::DVec3;
use serde::Serialize;

use super::Failure;
use crate::geom::triangles_intersect;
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
