//! The cap (Fig. 9.28, §8.1 end): what the contraction leaves open — every face's last
//! section and the seam segments between mismatched joint ends — is found topologically
//! (a boundary loop of the assembled strips that is not the outer boundary) and closed.
//!
//! `extend` (default): a planar opening is closed by one planar polygon. Otherwise the cap
//! is a fan from the point where the planes of the pieces around the opening meet (least
//! squares, regularised toward the opening's centroid): each cap triangle over an opening
//! edge then lies in the plane of the piece beyond that edge whenever those planes share
//! a point, i.e. the remaining features are *extended* until they close the corner (our
//! reading of "the higher feature was extended to cap", §9.3.1). Coplanar neighbouring cap
//! triangles form one piece.
//! `fan`: planar triangles from the centroid of the opening.

use std::collections::BTreeSet;

use glam::{DMat3, DVec3};

use super::boundary::distance_to_loop;
use super::topology::{boundary_loops, edge_uses};
use super::triangulate::{newell_normal, triangulate_polygon};
use super::{weld_tolerance, Mesh, MeshPiece, SolutionError};
use crate::config::CapStyle;
use crate::contract::PieceKind;
use crate::skeleton::CornerSkeleton;

/// Close every boundary loop of `mesh` that is not the outer boundary `outer`.
pub(crate) fn close_openings(mesh: &mut Mesh, outer: &[DVec3], skeleton: &CornerSkeleton, style: CapStyle, step: u32) -> Result<(), SolutionError> {
    let tol = weld_tolerance(mesh.size_about(skeleton.top));
    let on_outer = 100.0 * tol;
    let loops = boundary_loops(&mesh.triangles);
    for opening in loops {
        if opening.iter().all(|&i| distance_to_loop(mesh.positions[i as usize], outer) <= on_outer) {
            continue;
        }
        if opening.len() < 3 {
            return Err(SolutionError::Internal(format!("an open chain of {} vertices is left after the contraction", opening.len())));
        }
        // The cap runs against the opening's edges: reverse its direction.
        let polygon: Vec<u32> = opening.iter().rev().copied().collect();
        cap_opening(mesh, &polygon, style, step, tol);
    }
    Ok(())
}

fn cap_opening(mesh: &mut Mesh, polygon: &[u32], style: CapStyle, step: u32, tol: f64) {
    let pts: Vec<DVec3> = polygon.iter().map(|&i| mesh.positions[i as usize]).collect();
    let centroid = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
    let area_vector = newell_normal(&pts);
    if style == CapStyle::Extend && area_vector.length() > 0.0 {
        let normal = area_vector.normalize();
        let planar = pts.iter().all(|p| (p - centroid).dot(normal).abs() <= tol);
        if planar {
            if let Ok(tris) = triangulate_polygon(&pts, normal, tol) {
                if !tris.is_empty() {
                    let piece = push_piece(mesh, normal, normal.dot(centroid), step);
                    for [a, b, c] in tris {
                        mesh.triangles.push([polygon[a], polygon[b], polygon[c]]);
                        mesh.triangle_piece.push(piece);
                    }
                    return;
                }
            }
        }
    }
    let apex = match style {
        CapStyle::Extend => extension_point(mesh, polygon, centroid).unwrap_or(centroid),
        CapStyle::Fan => centroid,
    };
    fan(mesh, polygon, apex, step, tol);
}

/// Least-squares meeting point of the planes of the pieces that border the opening,
/// regularised toward `centroid`; `None` when it lies far from the opening.
fn extension_point(mesh: &Mesh, polygon: &[u32], centroid: DVec3) -> Option<DVec3> {
    let uses = edge_uses(&mesh.triangles);
    let m = polygon.len();
    let mut pieces = BTreeSet::new();
    for k in 0..m {
        let (a, b) = (polygon[k], polygon[(k + 1) % m]);
        if let Some(list) = uses.get(&(a.min(b), a.max(b))) {
            for &(_, _, t) in list {
                pieces.insert(mesh.triangle_piece[t as usize]);
            }
        }
    }
    let mut a = DMat3::ZERO;
    let mut rhs = DVec3::ZERO;
    for &p in &pieces {
        let piece = &mesh.pieces[p as usize];
        let n = piece.normal;
        a += DMat3::from_cols(n * n.x, n * n.y, n * n.z);
        rhs += n * piece.offset;
    }
    // Planes that meet in one point: solve exactly. Planes sharing a line (or parallel):
    // regularise toward the centroid, which picks the point of the line nearest to it.
    let scale = (a.x_axis.x + a.y_axis.y + a.z_axis.z) / 3.0;
    let apex = if a.determinant().abs() > 1e-9 * scale.powi(3) {
        a.inverse() * rhs
    } else {
        let mu = 1e-9 * scale.max(1.0);
        (a + DMat3::from_diagonal(DVec3::splat(mu))).inverse() * (rhs + centroid * mu)
    };
    let diameter = polygon.iter().map(|&i| (mesh.positions[i as usize] - centroid).length()).fold(0.0, f64::max) * 2.0;
    (apex.is_finite() && (apex - centroid).length() <= diameter).then_some(apex)
}

fn push_piece(mesh: &mut Mesh, normal: DVec3, offset: f64, step: u32) -> u32 {
    mesh.pieces.push(MeshPiece { kind: PieceKind::Cap, owner_edge: None, face: None, step, feature: None, normal, offset });
    (mesh.pieces.len() - 1) as u32
}

/// Planar pieces from `apex` over the opening edges. Consecutive edges whose triangles
/// with the apex are coplanar form one planar polygon (with the apex), and so do edges
/// whose line passes through the apex (a seam running into it): such a polygon is
/// triangulated by ear clipping, so vertices on the apex's lines stay corners (no
/// T-junction). When every edge lies in one plane the apex is inside: a plain fan.
fn fan(mesh: &mut Mesh, polygon: &[u32], apex: DVec3, step: u32, tol: f64) {
    let m = polygon.len();
    let apex_index = match polygon.iter().position(|&i| (mesh.positions[i as usize] - apex).length() <= tol) {
        Some(k) => polygon[k],
        None => {
            mesh.positions.push(apex);
            (mesh.positions.len() - 1) as u32
        }
    };
    let planes: Vec<Option<(DVec3, f64)>> = (0..m)
        .map(|k| {
            let (a, b) = (polygon[k], polygon[(k + 1) % m]);
            if a == apex_index || b == apex_index {
                return None;
            }
            let [pa, pb, pc] = [a, b, apex_index].map(|i| mesh.positions[i as usize]);
            let cross = (pb - pa).cross(pc - pa);
            let longest = (pb - pa).length().max((pc - pa).length());
            (cross.length() > tol * longest).then(|| {
                let n = cross.normalize();
                (n, n.dot(pa))
            })
        })
        .collect();
    let same = |p: (DVec3, f64), q: (DVec3, f64)| p.0.dot(q.0) > 1.0 - 1e-9 && (p.1 - q.1).abs() <= tol;
    let defined: Vec<usize> = (0..m).filter(|&k| planes[k].is_some()).collect();
    let Some(&first_defined) = defined.first() else { return };
    // a run starts at a defined edge whose previous defined edge lies in another plane
    let start = defined.iter().copied().find(|&k| {
        let prev = defined.iter().rev().copied().find(|&j| j < k).or(defined.last().copied()).unwrap_or(k);
        match (planes[prev], planes[k]) {
            (Some(p), Some(q)) => !same(p, q),
            _ => false,
        }
    });
    let Some(start) = start else {
        // one plane all round: the apex is inside, a plain fan
        let (n, d) = planes[first_defined].unwrap_or((DVec3::Z, 0.0));
        let piece = push_piece(mesh, n, d, step);
        for k in defined {
            mesh.triangles.push([polygon[k], polygon[(k + 1) % m], apex_index]);
            mesh.triangle_piece.push(piece);
        }
        return;
    };
    // An edge on a line through the apex (a seam running into it) joins the run on its
    // open side: the run before it when it runs toward the apex, the run after it when
    // it runs away (then the other side is already covered by the strip beyond it).
    let toward = |k: usize| {
        let (a, b) = (polygon[k], polygon[(k + 1) % m]);
        if b == apex_index || a == apex_index {
            return b == apex_index;
        }
        (mesh.positions[b as usize] - apex).length() < (mesh.positions[a as usize] - apex).length()
    };
    let mut runs: Vec<((DVec3, f64), Vec<usize>)> = Vec::new();
    let mut pending: Vec<usize> = Vec::new();
    for j in 0..m {
        let k = (start + j) % m;
        match planes[k] {
            Some(p) => match runs.last_mut() {
                Some((q, edges)) if same(p, *q) => {
                    edges.append(&mut pending);
                    edges.push(k);
                }
                _ => {
                    let mut edges = std::mem::take(&mut pending);
                    edges.push(k);
                    runs.push((p, edges));
                }
            },
            None => match runs.last_mut() {
                Some((_, edges)) if pending.is_empty() && toward(k) => edges.push(k),
                _ => pending.push(k),
            },
        }
    }
    if let Some((_, edges)) = runs.first_mut() {
        pending.append(edges);
        *edges = pending;
    }
    for ((n, d), edges) in runs {
        let mut ring: Vec<u32> = vec![polygon[edges[0]]];
        ring.extend(edges.iter().map(|&k| polygon[(k + 1) % m]));
        ring.push(apex_index);
        ring.dedup();
        while ring.len() > 1 && ring.first() == ring.last() {
            ring.pop();
        }
        let pts: Vec<DVec3> = ring.iter().map(|&i| mesh.positions[i as usize]).collect();
        let piece = push_piece(mesh, n, d, step);
        let tris = triangulate_polygon(&pts, n, tol).unwrap_or_default();
        for [a, b, c] in tris {
            mesh.triangles.push([ring[a], ring[b], ring[c]]);
            mesh.triangle_piece.push(piece);
        }
    }
}
