//! The planar polygonal faces of the corner solution (§7.3 output): neighbouring pieces
//! that lie in one plane (a strip and the cap triangles that extend it, the strips of one
//! feature over several steps) are merged; each face is given by its triangles and its
//! boundary loops (outer loop first when it has holes — in order of their smallest vertex).

use std::collections::BTreeMap;

use glam::DVec3;
use serde::Serialize;

use super::topology::{boundary_loops, edge_uses, union_find_root as find};
use super::{weld_tolerance, Mesh};

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlanarFace {
    /// Plane `normal · p = offset` (of the face's first piece).
    pub normal: DVec3,
    pub offset: f64,
    /// Pieces merged into this face, ascending.
    pub pieces: Vec<u32>,
    /// Triangles of the face, ascending.
    pub triangles: Vec<u32>,
    /// Boundary loops of the face (vertex indices, counter-clockwise seen from outside).
    pub loops: Vec<Vec<u32>>,
}

impl Mesh {
    /// Merge neighbouring coplanar pieces into planar polygonal faces.
    pub fn planar_faces(&self) -> Vec<PlanarFace> {
        if self.triangle_piece.len() != self.triangles.len() || self.pieces.is_empty() {
            return Vec::new();
        }
        let lo = self
            .positions
            .iter()
            .copied()
            .fold(DVec3::splat(f64::INFINITY), DVec3::min);
        let hi = self
            .positions
            .iter()
            .copied()
            .fold(DVec3::splat(f64::NEG_INFINITY), DVec3::max);
        let tol = 100.0 * weld_tolerance(self.size_about((lo + hi) * 0.5));
        let mut parent: Vec<usize> = (0..self.pieces.len()).collect();
        for uses in edge_uses(&self.triangles).values() {
            if let [(_, _, t), (_, _, u)] = uses.as_slice() {
                let (p, q) = (
                    self.triangle_piece[*t as usize] as usize,
                    self.triangle_piece[*u as usize] as usize,
                );
                let (a, b) = (&self.pieces[p], &self.pieces[q]);
                if p != q
                    && a.normal.dot(b.normal) > 1.0 - 1e-9
                    && (a.offset - b.offset).abs() <= tol
                {
                    let (rp, rq) = (find(&mut parent, p), find(&mut parent, q));
                    parent[rp.max(rq)] = rp.min(rq);
                }
            }
        }
        let mut groups: BTreeMap<usize, (Vec<u32>, Vec<u32>)> = BTreeMap::new();
        for (t, &p) in self.triangle_piece.iter().enumerate() {
            let root = find(&mut parent, p as usize);
            let entry = groups.entry(root).or_default();
            entry.0.push(t as u32);
            if !entry.1.contains(&p) {
                entry.1.push(p);
            }
        }
        groups
            .into_iter()
            .map(|(root, (triangles, mut pieces))| {
                pieces.sort_unstable();
                let tris: Vec<[u32; 3]> = triangles
                    .iter()
                    .map(|&t| self.triangles[t as usize])
                    .collect();
                PlanarFace {
                    normal: self.pieces[root].normal,
                    offset: self.pieces[root].offset,
                    pieces,
                    triangles,
                    loops: boundary_loops(&tris),
                }
            })
            .collect()
    }
}
