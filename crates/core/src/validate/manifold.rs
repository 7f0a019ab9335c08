//! Manifold with boundary and one disc (SPEC invariants): edge incidence 1 or 2,
//! consistent orientation, no duplicated triangle, every vertex's fan one disc or
//! half-disc; V − E + F = 1 and one boundary loop equal to the segment composition.

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;
use serde::Serialize;

use super::{BoundaryReport, Failure};
use crate::solution::topology::{boundary_loops, edge_uses};
use crate::solution::{distance_to_loop, Mesh};

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ManifoldReport {
    pub boundary_edges: usize,
    pub interior_edges: usize,
    /// Edges with more than two triangles.
    pub overused_edges: Vec<[u32; 2]>,
    /// Interior edges used twice in the same direction.
    pub misoriented_edges: Vec<[u32; 2]>,
    pub duplicate_triangles: Vec<u32>,
    pub non_manifold_vertices: Vec<u32>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DiscReport {
    /// V − E + F.
    pub euler_characteristic: i64,
    pub boundary_loops: usize,
    /// Vertices per boundary loop.
    pub loop_lengths: Vec<usize>,
}

pub(super) fn check_manifold(mesh: &Mesh, failures: &mut Vec<Failure>) -> (ManifoldReport, usize) {
    let uses = edge_uses(&mesh.triangles);
    let mut report = ManifoldReport {
        boundary_edges: 0,
        interior_edges: 0,
        overused_edges: Vec::new(),
        misoriented_edges: Vec::new(),
        duplicate_triangles: Vec::new(),
        non_manifold_vertices: Vec::new(),
    };
    for (&(a, b), list) in &uses {
        match list.len() {
            1 => report.boundary_edges += 1,
            2 => {
                report.interior_edges += 1;
                if list[0].0 == list[1].0 {
                    report.misoriented_edges.push([a, b]);
                }
            }
            _ => report.overused_edges.push([a, b]),
        }
    }
    let mut seen: BTreeMap<[u32; 3], u32> = BTreeMap::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let mut key = *tri;
        key.sort_unstable();
        if seen.insert(key, t as u32).is_some() {
            report.duplicate_triangles.push(t as u32);
        }
    }
    report.non_manifold_vertices = non_manifold_vertices(mesh);
    if let Some(&first) = report.overused_edges.first() {
        failures.push(Failure::EdgeIncidence {
            count: report.overused_edges.len(),
            first,
        });
    }
    if let Some(&first) = report.misoriented_edges.first() {
        failures.push(Failure::Orientation {
            count: report.misoriented_edges.len(),
            first,
        });
    }
    if let Some(&first) = report.duplicate_triangles.first() {
        failures.push(Failure::DuplicateTriangles {
            count: report.duplicate_triangles.len(),
            first,
        });
    }
    if let Some(&first) = report.non_manifold_vertices.first() {
        failures.push(Failure::NonManifoldVertex {
            count: report.non_manifold_vertices.len(),
            first,
        });
    }
    (report, uses.len())
}

/// A vertex is manifold when the triangles around it form one edge-connected fan.
fn non_manifold_vertices(mesh: &Mesh) -> Vec<u32> {
    let mut around: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for &v in tri {
            around.entry(v).or_default().push(t as u32);
        }
    }
    let mut bad = Vec::new();
    for (&v, tris) in &around {
        // union-find over the fan: triangles sharing an edge (v, w) are connected
        let mut parent: Vec<usize> = (0..tris.len()).collect();
        fn find(p: &mut [usize], i: usize) -> usize {
            let mut r = i;
            while p[r] != r {
                r = p[r];
            }
            p[i] = r;
            r
        }
        let mut by_other: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
        for (k, &t) in tris.iter().enumerate() {
            for &w in &mesh.triangles[t as usize] {
                if w != v {
                    by_other.entry(w).or_default().push(k);
                }
            }
        }
        for ks in by_other.values() {
            for pair in ks.windows(2) {
                let (a, b) = (find(&mut parent, pair[0]), find(&mut parent, pair[1]));
                parent[a] = b;
            }
        }
        let roots: BTreeSet<usize> = (0..tris.len()).map(|k| find(&mut parent, k)).collect();
        if roots.len() > 1 {
            bad.push(v);
        }
    }
    bad
}

pub(super) fn check_disc(mesh: &Mesh, edges: usize, failures: &mut Vec<Failure>) -> DiscReport {
    let chi = mesh.positions.len() as i64 - edges as i64 + mesh.triangles.len() as i64;
    let loops = boundary_loops(&mesh.triangles);
    if chi != 1 {
        failures.push(Failure::EulerCharacteristic { found: chi });
    }
    if loops.len() != 1 {
        failures.push(Failure::BoundaryLoops { found: loops.len() });
    }
    DiscReport {
        euler_characteristic: chi,
        boundary_loops: loops.len(),
        loop_lengths: loops.iter().map(Vec::len).collect(),
    }
}

/// Every boundary vertex lies on the expected closed polyline and every expected point
/// is a boundary vertex (within `tol`).
pub(super) fn check_boundary(
    mesh: &Mesh,
    expected: &[DVec3],
    tol: f64,
    failures: &mut Vec<Failure>,
) -> BoundaryReport {
    let loops = boundary_loops(&mesh.triangles);
    let boundary: Vec<DVec3> = loops
        .iter()
        .flatten()
        .map(|&i| mesh.positions[i as usize])
        .collect();
    let max_deviation = boundary
        .iter()
        .map(|&p| distance_to_loop(p, expected))
        .fold(0.0, f64::max);
    let missing_points = expected
        .iter()
        .filter(|&&e| !boundary.iter().any(|&b| (b - e).length() <= tol))
        .count();
    let max_deviation = if boundary.is_empty() {
        f64::INFINITY
    } else {
        max_deviation
    };
    if max_deviation > tol || missing_points > 0 {
        failures.push(Failure::BoundaryMismatch {
            max_deviation,
            missing: missing_points,
        });
    }
    BoundaryReport {
        expected_points: expected.len(),
        max_deviation,
        missing_points,
        tolerance: tol,
    }
}
