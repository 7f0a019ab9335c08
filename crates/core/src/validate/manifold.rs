//! Manifold with boundary and one disc (SPEC invariants): edge incidence 1 or 2,
//! consistent orientation, no duplicated triangle, every vertex's fan one disc or
//! half-disc; V − E + F = 1 and one boundary loop equal to the segment composition.

use glam::DVec3;
use serde::Serialize;

use super::edges::EdgeTable;
use super::{BoundaryReport, Failure};
use crate::solution::{distance_to_loop, Mesh};

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct DiscReport {
    /// V − E + F.
    pub euler_characteristic: i64,
    pub boundary_loops: usize,
    /// Vertices per boundary loop.
    pub loop_lengths: Vec<usize>,
}

pub(super) fn check_manifold(
    mesh: &Mesh,
    uses: &EdgeTable,
    failures: &mut Vec<Failure>,
) -> (ManifoldReport, usize) {
    let mut report = ManifoldReport {
        boundary_edges: 0,
        interior_edges: 0,
        overused_edges: Vec::new(),
        misoriented_edges: Vec::new(),
        duplicate_triangles: Vec::new(),
        non_manifold_vertices: Vec::new(),
    };
    for ((a, b), list) in uses.iter() {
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
    report.duplicate_triangles = duplicate_triangles(&mesh.triangles);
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

/// Triangles whose vertex set an earlier triangle already has, ascending.
fn duplicate_triangles(triangles: &[[u32; 3]]) -> Vec<u32> {
    // sorted by (vertex set, index): every entry after the first of its set repeats it
    let mut keyed: Vec<([u32; 3], u32)> = triangles
        .iter()
        .enumerate()
        .map(|(t, tri)| {
            let mut key = *tri;
            key.sort_unstable();
            (key, t as u32)
        })
        .collect();
    keyed.sort_unstable();
    let mut out: Vec<u32> = keyed
        .windows(2)
        .filter(|w| w[0].0 == w[1].0)
        .map(|w| w[1].1)
        .collect();
    out.sort_unstable();
    out
}

/// A vertex is manifold when the triangles around it form one edge-connected fan.
/// Ascending; `mesh`'s indices are all in range (the validator's sane mesh).
fn non_manifold_vertices(mesh: &Mesh) -> Vec<u32> {
    // the triangles around each vertex, in triangle order (a vertex twice in a triangle
    // has it twice), as one array indexed by vertex
    let nv = mesh.positions.len();
    let mut start = vec![0usize; nv + 1];
    for tri in &mesh.triangles {
        for &v in tri {
            start[v as usize + 1] += 1;
        }
    }
    for v in 0..nv {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut around = vec![0u32; start[nv]];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for &v in tri {
            around[fill[v as usize]] = t as u32;
            fill[v as usize] += 1;
        }
    }
    let mut bad = Vec::new();
    let mut parent: Vec<usize> = Vec::new();
    let mut by_other: Vec<(u32, usize)> = Vec::new();
    for v in 0..nv {
        let tris = &around[start[v]..start[v + 1]];
        if tris.is_empty() {
            continue;
        }
        // union-find over the fan: triangles sharing an edge (v, w) are connected
        parent.clear();
        parent.extend(0..tris.len());
        by_other.clear();
        for (k, &t) in tris.iter().enumerate() {
            for &w in &mesh.triangles[t as usize] {
                if w as usize != v {
                    by_other.push((w, k));
                }
            }
        }
        by_other.sort_unstable();
        for pair in by_other.windows(2) {
            if pair[0].0 == pair[1].0 {
                let (a, b) = (find(&mut parent, pair[0].1), find(&mut parent, pair[1].1));
                parent[a] = b;
            }
        }
        let one = (0..tris.len()).all(|k| find(&mut parent, k) == find(&mut parent, 0));
        if !one {
            bad.push(v as u32);
        }
    }
    bad
}

fn find(p: &mut [usize], i: usize) -> usize {
    let mut r = i;
    while p[r] != r {
        r = p[r];
    }
    p[i] = r;
    r
}

pub(super) fn check_disc(
    mesh: &Mesh,
    edges: usize,
    loops: &[Vec<u32>],
    failures: &mut Vec<Failure>,
) -> DiscReport {
    let chi = mesh.positions.len() as i64 - edges as i64 + mesh.triangles.len() as i64;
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
/// is a boundary vertex (within `tol`). `loops`: the mesh's boundary loops.
pub(super) fn check_boundary(
    mesh: &Mesh,
    loops: &[Vec<u32>],
    expected: &[DVec3],
    tol: f64,
    failures: &mut Vec<Failure>,
) -> BoundaryReport {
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
        .filter(|&&e| {
            !boundary
                .iter()
                .any(|&b| crate::tolerance::same_point(b, e, tol))
        })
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
