//! Facts measured on a corner solution for the corpus checks, computed here from the
//! mesh and the step log alone (independent of the validator's own code).

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;

use crate::solution::Mesh;
use crate::steplog::{PieceKind, Procedure, StepLog};

/// Vertices on edges that only one triangle uses.
pub fn boundary_vertex_count(mesh: &Mesh) -> usize {
    let mut uses: BTreeMap<(u32, u32), u32> = BTreeMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *uses.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut on_boundary = BTreeSet::new();
    for ((a, b), n) in uses {
        if n == 1 {
            on_boundary.insert(a);
            on_boundary.insert(b);
        }
    }
    on_boundary.len()
}

fn triangle_area(mesh: &Mesh, t: &[u32; 3]) -> f64 {
    let [a, b, c] = t.map(|i| {
        mesh.positions
            .get(i as usize)
            .copied()
            .unwrap_or(DVec3::NAN)
    });
    0.5 * (b - a).cross(c - a).length()
}

pub fn total_area(mesh: &Mesh) -> f64 {
    mesh.triangles.iter().map(|t| triangle_area(mesh, t)).sum()
}

/// Area share of cap and hole-closing pieces (SPEC "Faithful").
pub fn cap_share(mesh: &Mesh) -> f64 {
    let total = total_area(mesh);
    if total <= 0.0 {
        return 0.0;
    }
    let generated: f64 = mesh
        .triangles
        .iter()
        .zip(&mesh.triangle_piece)
        .filter(|(_, &p)| {
            mesh.pieces
                .get(p as usize)
                .is_some_and(|piece| matches!(piece.kind, PieceKind::Cap | PieceKind::HoleClosing))
        })
        .map(|(t, _)| triangle_area(mesh, t))
        .sum();
    generated / total
}

/// Indices of triangles that lie in none of `planes` (all three vertices within `tol`).
pub fn triangles_off_planes(mesh: &Mesh, planes: &[[f64; 4]], tol: f64) -> Vec<usize> {
    let on = |p: DVec3, q: &[f64; 4]| {
        let n = DVec3::new(q[0], q[1], q[2]);
        (n.dot(p) / n.length() - q[3] / n.length()).abs() <= tol
    };
    mesh.triangles
        .iter()
        .enumerate()
        .filter(|(_, t)| {
            let pts = t.map(|i| {
                mesh.positions
                    .get(i as usize)
                    .copied()
                    .unwrap_or(DVec3::NAN)
            });
            !planes.iter().any(|q| pts.iter().all(|&p| on(p, q)))
        })
        .map(|(k, _)| k)
        .collect()
}

pub fn has_vertex_near(mesh: &Mesh, p: DVec3, tol: f64) -> bool {
    mesh.positions.iter().any(|&q| q.distance(p) <= tol)
}

/// The procedures the step log used, in first-use order without repeats.
pub fn procedures_used(log: &StepLog) -> Vec<Procedure> {
    let mut used = Vec::new();
    for s in &log.steps {
        if !used.contains(&s.procedure) {
            used.push(s.procedure);
        }
    }
    used
}

/// Distinct faces with a step other than the cap.
pub fn faces_contracted(log: &StepLog) -> usize {
    log.steps
        .iter()
        .filter(|s| s.procedure != Procedure::Cap)
        .map(|s| s.face)
        .collect::<BTreeSet<_>>()
        .len()
}

/// snake_case name of a procedure (as in the step log JSON).
pub fn procedure_name(p: Procedure) -> String {
    serde_json::to_value(p)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_else(|| format!("{p:?}"))
}
