//! Assembly of the swept pieces (§7.3): map every step's pieces to 3d, weld coincident
//! vertices, split piece edges at welded vertices lying on them (no T-junctions where the
//! strips of two faces meet along a seam), triangulate each piece in its plane.

use std::collections::HashMap;

use glam::DVec3;

use super::cdt::triangulate_region;
use super::{Mesh, MeshPiece, SolutionError};
use crate::geom::triangulate::{newell_normal, triangulate_polygon};
use crate::skeleton::CornerSkeleton;
use crate::steplog::StepLog;
use crate::tolerance::weld_tolerance;

/// Deterministic vertex welding: a uniform grid of cells of the tolerance's size;
/// a new point joins the lowest-index vertex within the tolerance (HashMap only for
/// look-up, never iterated for output).
pub(crate) struct Welder {
    tol: f64,
    cells: HashMap<(i64, i64, i64), Vec<u32>>,
    pub positions: Vec<DVec3>,
}

impl Welder {
    pub fn new(tol: f64) -> Self {
        Welder {
            tol,
            cells: HashMap::new(),
            positions: Vec::new(),
        }
    }

    fn cell(&self, p: DVec3) -> (i64, i64, i64) {
        let q = p / self.tol;
        (q.x.floor() as i64, q.y.floor() as i64, q.z.floor() as i64)
    }

    pub fn insert(&mut self, p: DVec3) -> u32 {
        let (cx, cy, cz) = self.cell(p);
        let mut best: Option<u32> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(list) = self.cells.get(&(cx + dx, cy + dy, cz + dz)) {
                        for &i in list {
                            if (self.positions[i as usize] - p).length() <= self.tol
                                && best.is_none_or(|b| i < b)
                            {
                                best = Some(i);
                            }
                        }
                    }
                }
            }
        }
        if let Some(i) = best {
            return i;
        }
        let i = self.positions.len() as u32;
        self.positions.push(p);
        self.cells.entry((cx, cy, cz)).or_default().push(i);
        i
    }
}

/// A welded planar polygon with its piece description.
struct Polygon {
    vertices: Vec<u32>,
    piece: MeshPiece,
    place: String,
}

/// Largest distance of any logged point from the top.
fn corner_size(skeleton: &CornerSkeleton, log: &StepLog) -> f64 {
    let mut size: f64 = 0.0;
    for c in log.initial.iter().chain(log.last.iter()) {
        let f = skeleton.face_frame(c.face as usize);
        for v in &c.vertices {
            size = size.max((f.point(c.s, *v) - skeleton.top).length());
        }
    }
    for step in &log.steps {
        for piece in &step.pieces {
            let f = skeleton.face_frame(piece.face as usize);
            for q in &piece.polygon {
                size = size.max((f.point(q.s, q.p) - skeleton.top).length());
            }
        }
    }
    size
}

/// Every piece of every step, welded, split and triangulated (no cap yet).
pub(crate) fn assemble(skeleton: &CornerSkeleton, log: &StepLog) -> Result<Mesh, SolutionError> {
    let n = skeleton.n() as u32;
    let size = corner_size(skeleton, log);
    if !size.is_finite() {
        return Err(SolutionError::Internal(
            "a logged point is not finite".into(),
        ));
    }
    let tol = weld_tolerance(size);
    let mut welder = Welder::new(tol);
    // The initial sections first: the outer boundary's vertices get the lowest indices.
    for c in &log.initial {
        let f = skeleton.face_frame(c.face as usize % n as usize);
        for v in &c.vertices {
            welder.insert(f.point(c.s, *v));
        }
    }
    let mut polygons = Vec::new();
    for step in &log.steps {
        for (k, piece) in step.pieces.iter().enumerate() {
            if piece.face >= n {
                return Err(SolutionError::Internal(format!(
                    "step {} piece {k}: face {} of {n}",
                    step.index, piece.face
                )));
            }
            let place = format!(
                "step {}, face {}, piece {k} (feature {:?})",
                step.index, piece.face, piece.feature
            );
            let f = skeleton.face_frame(piece.face as usize);
            let mut vertices: Vec<u32> = Vec::with_capacity(piece.polygon.len());
            for q in &piece.polygon {
                let p = f.point(q.s, q.p);
                if !p.is_finite() {
                    return Err(SolutionError::Internal(format!(
                        "{place}: a vertex is not finite"
                    )));
                }
                let i = welder.insert(p);
                if vertices.last() != Some(&i) {
                    vertices.push(i);
                }
            }
            while vertices.len() > 1 && vertices.first() == vertices.last() {
                vertices.pop();
            }
            if vertices.len() < 3 {
                continue; // a piece collapsed to a point or a segment sweeps no area
            }
            let pts: Vec<DVec3> = vertices
                .iter()
                .map(|&i| welder.positions[i as usize])
                .collect();
            let area_vector = newell_normal(&pts);
            if area_vector.length() * 0.5 <= crate::tolerance::scaled(tol, size) {
                continue; // zero-area piece
            }
            let normal = area_vector.normalize();
            let centroid = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
            let piece = MeshPiece {
                kind: piece.kind,
                owner_edge: piece.owner_edge,
                face: Some(piece.face),
                step: step.index,
                feature: piece.feature,
                normal,
                offset: normal.dot(centroid),
            };
            polygons.push(Polygon {
                vertices,
                piece,
                place,
            });
        }
    }
    let positions = welder.positions;
    for poly in &mut polygons {
        poly.vertices = split_at_vertices(&poly.vertices, &positions, tol);
    }
    let mut mesh = Mesh {
        positions,
        ..Default::default()
    };
    for poly in polygons {
        let pts: Vec<DVec3> = poly
            .vertices
            .iter()
            .map(|&i| mesh.positions[i as usize])
            .collect();
        // spade's CDT (a non-convex piece by constrained Delaunay), ear clipping
        // when spade refuses the loop (a collapsed piece, vertices within the weld tolerance)
        let local = match triangulate_region(&pts, poly.piece.normal, &[(0..pts.len()).collect()]) {
            Ok(t) => t,
            Err(_) => triangulate_polygon(&pts, poly.piece.normal, tol)
                .map_err(|m| SolutionError::Internal(format!("{}: {m}", poly.place)))?,
        };
        if local.is_empty() {
            continue;
        }
        let piece_index = mesh.pieces.len() as u32;
        mesh.pieces.push(poly.piece);
        for [a, b, c] in local {
            mesh.triangles
                .push([poly.vertices[a], poly.vertices[b], poly.vertices[c]]);
            mesh.triangle_piece.push(piece_index);
        }
    }
    compact(&mut mesh);
    Ok(mesh)
}

/// Insert, on every edge of the polygon, the welded vertices lying on it (strictly
/// between its ends, within `tol`), in order along the edge.
pub(crate) fn split_at_vertices(polygon: &[u32], positions: &[DVec3], tol: f64) -> Vec<u32> {
    let m = polygon.len();
    let mut out = Vec::with_capacity(m);
    for k in 0..m {
        let (ia, ib) = (polygon[k], polygon[(k + 1) % m]);
        let (a, b) = (positions[ia as usize], positions[ib as usize]);
        out.push(ia);
        let ab = b - a;
        let len2 = ab.length_squared();
        if len2 <= tol * tol {
            continue;
        }
        let lo = a.min(b) - DVec3::splat(tol);
        let hi = a.max(b) + DVec3::splat(tol);
        let mut on_edge: Vec<(f64, u32)> = Vec::new();
        for (j, &p) in positions.iter().enumerate() {
            let j = j as u32;
            if j == ia || j == ib || p.cmplt(lo).any() || p.cmpgt(hi).any() {
                continue;
            }
            let r = (p - a).dot(ab) / len2;
            if r <= 0.0 || r >= 1.0 {
                continue;
            }
            if crate::tolerance::same_point(a + ab * r, p, tol) {
                on_edge.push((r, j));
            }
        }
        on_edge.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        out.extend(on_edge.into_iter().map(|(_, j)| j));
    }
    out.dedup();
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// Drop vertices that no triangle uses, keeping the order of the rest.
pub(crate) fn compact(mesh: &mut Mesh) {
    let mut used = vec![false; mesh.positions.len()];
    for t in &mesh.triangles {
        for &i in t {
            used[i as usize] = true;
        }
    }
    let mut remap = vec![u32::MAX; mesh.positions.len()];
    let mut positions = Vec::new();
    for (i, p) in mesh.positions.iter().enumerate() {
        if used[i] {
            remap[i] = positions.len() as u32;
            positions.push(*p);
        }
    }
    for t in &mut mesh.triangles {
        *t = t.map(|i| remap[i as usize]);
    }
    mesh.positions = positions;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn welder_joins_close_points_to_lowest_index() {
        let mut w = Welder::new(1e-6);
        assert_eq!(w.insert(DVec3::ZERO), 0);
        assert_eq!(w.insert(DVec3::X), 1);
        assert_eq!(w.insert(DVec3::new(5e-7, 0.0, 0.0)), 0);
        assert_eq!(w.insert(DVec3::new(1.0, 9e-7, 0.0)), 1);
        assert_eq!(w.insert(DVec3::new(0.0, 3e-6, 0.0)), 2);
    }

    #[test]
    fn edge_split_inserts_points_in_order() {
        let pos = vec![
            DVec3::ZERO,
            DVec3::new(4.0, 0.0, 0.0),
            DVec3::new(0.0, 4.0, 0.0),
            DVec3::new(3.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(2.0, 1.0, 0.0),
        ];
        let out = split_at_vertices(&[0, 1, 2], &pos, 1e-9);
        assert_eq!(out, vec![0, 4, 3, 1, 2]);
    }
}
