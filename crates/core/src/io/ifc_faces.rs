//! The faces an IFC element is written with (`io::ifc`): the element's triangles joined
//! across shared edges into planar polygons, where the two triangles lie in one planar
//! face of the mesh (`Mesh::planar_faces`, coplanar neighbouring pieces merged). A joined
//! patch becomes one polygon (outer loop, holes as inner loops) when it is a disc with
//! holes whose every vertex lies on its boundary: then the polygon has exactly the
//! patch's area and a reader triangulating it gets back as many triangles as the mesh had
//! (T = V − 2 + 2H for V boundary vertices and H holes). Any other patch (an interior
//! vertex where strips of several steps meet, a boundary that touches itself) is tried
//! piece by piece, then written as its triangles, so no vertex or triangle is lost.

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;

use crate::solution::topology::{chain_loops, union_find_root as find};
use crate::solution::Mesh;

/// One face: its outer loop and its holes, as mesh vertex indices, counter-clockwise
/// seen from outside (the holes clockwise).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FaceLoops {
    pub outer: Vec<u32>,
    pub inner: Vec<Vec<u32>>,
}

/// Per piece: the index of the planar face it lies in.
pub fn face_of_piece(mesh: &Mesh) -> Vec<usize> {
    let mut out: Vec<usize> = (0..mesh.pieces.len()).collect();
    for (f, face) in mesh.planar_faces().iter().enumerate() {
        for &p in &face.pieces {
            if let Some(slot) = out.get_mut(p as usize) {
                *slot = mesh.pieces.len() + f;
            }
        }
    }
    out
}

/// Newell normal of a closed loop (twice its area vector).
fn loop_area(mesh: &Mesh, ids: &[u32]) -> DVec3 {
    let mut n = DVec3::ZERO;
    for k in 0..ids.len() {
        let (a, b) = (
            mesh.positions[ids[k] as usize],
            mesh.positions[ids[(k + 1) % ids.len()] as usize],
        );
        n += a.cross(b);
    }
    n
}

/// The triangles of `tris` joined across their shared edges where `same` holds for the
/// two triangles (and they are oriented alike), in order of their first triangle.
fn patches(mesh: &Mesh, tris: &[usize], same: impl Fn(usize, usize) -> bool) -> Vec<Vec<usize>> {
    let mut parent: Vec<usize> = (0..tris.len()).collect();
    let mut uses: BTreeMap<(u32, u32), Vec<(u32, usize)>> = BTreeMap::new();
    for (local, &t) in tris.iter().enumerate() {
        let tri = mesh.triangles[t];
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            uses.entry((a.min(b), a.max(b)))
                .or_default()
                .push((a, local));
        }
    }
    for list in uses.values() {
        // opposite directions: a consistently oriented pair
        if let [(a, s), (b, u)] = list.as_slice() {
            if a != b && same(tris[*s], tris[*u]) {
                let (rs, ru) = (find(&mut parent, *s), find(&mut parent, *u));
                parent[rs.max(ru)] = rs.min(ru);
            }
        }
    }
    let mut out: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (local, &t) in tris.iter().enumerate() {
        let root = find(&mut parent, local);
        out.entry(root).or_default().push(t);
    }
    out.into_values().collect()
}

/// The faces of one element: `tris` are its triangles (mesh order), `face_of` the planar
/// face of each piece (`face_of_piece`). A planar patch that is no polygon (see the
/// module comment) is tried piece by piece (a swept piece is a polygon of its own,
/// §7.1), and what still is none is written as its triangles.
pub fn element_faces(mesh: &Mesh, tris: &[usize], face_of: &[usize]) -> Vec<FaceLoops> {
    let piece = |t: usize| mesh.triangle_piece.get(t).copied();
    let plane = |t: usize| piece(t).and_then(|p| face_of.get(p as usize)).copied();
    let mut out = Vec::new();
    for patch in patches(mesh, tris, |s, u| {
        plane(s).is_some() && plane(s) == plane(u)
    }) {
        if let Some(face) = polygon(mesh, &patch) {
            out.push(face);
            continue;
        }
        for part in patches(mesh, &patch, |s, u| {
            piece(s).is_some() && piece(s) == piece(u)
        }) {
            match polygon(mesh, &part) {
                Some(face) => out.push(face),
                None => out.extend(part.iter().map(|&t| FaceLoops {
                    outer: mesh.triangles[t].to_vec(),
                    inner: Vec::new(),
                })),
            }
        }
    }
    out
}

/// The patch as one polygon with holes, or None when it is not a disc with holes without
/// interior vertices (see the module comment).
fn polygon(mesh: &Mesh, patch: &[usize]) -> Option<FaceLoops> {
    if patch.len() == 1 {
        return Some(FaceLoops {
            outer: mesh.triangles[patch[0]].to_vec(),
            inner: Vec::new(),
        });
    }
    let mut count: BTreeMap<(u32, u32), usize> = BTreeMap::new();
    let mut vertices = BTreeSet::new();
    for &t in patch {
        let tri = mesh.triangles[t];
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
            vertices.insert(a);
        }
    }
    let mut next: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for &t in patch {
        let tri = mesh.triangles[t];
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if count[&(a.min(b), a.max(b))] == 1 {
                next.entry(a).or_default().push(b);
            }
        }
    }
    // every vertex on the boundary, once (no interior vertex, no pinch)
    if next.len() != vertices.len() || next.values().any(|v| v.len() != 1) {
        return None;
    }
    let succ: BTreeMap<u32, u32> = next.iter().map(|(&a, v)| (a, v[0])).collect();
    let loops = chain_loops(next);
    if loops
        .iter()
        .any(|l| l.len() < 3 || succ.get(&l[l.len() - 1]) != Some(&l[0]))
    {
        return None;
    }
    let holes = loops.len() - 1;
    if patch.len() + 2 != vertices.len() + 2 * holes {
        return None;
    }
    let normal: DVec3 = patch.iter().map(|&t| mesh.triangle_cross(t)).sum();
    let signed: Vec<f64> = loops
        .iter()
        .map(|l| loop_area(mesh, l).dot(normal))
        .collect();
    let positive: Vec<usize> = (0..loops.len()).filter(|&k| signed[k] > 0.0).collect();
    let [outer] = positive.as_slice() else {
        return None;
    };
    let inner = (0..loops.len())
        .filter(|k| k != outer)
        .map(|k| loops[k].clone())
        .collect();
    Some(FaceLoops {
        outer: loops[*outer].clone(),
        inner,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::MeshPiece;
    use crate::steplog::PieceKind;

    fn piece(normal: DVec3, offset: f64) -> MeshPiece {
        MeshPiece {
            kind: PieceKind::FeatureSweep,
            owner_edge: Some(0),
            face: None,
            step: 0,
            feature: None,
            normal,
            offset,
        }
    }

    /// A planar grid of (n+1)² vertices in z = 0, two triangles per cell, one piece per cell.
    fn grid(n: u32) -> Mesh {
        let mut m = Mesh::default();
        for j in 0..=n {
            for i in 0..=n {
                m.positions.push(DVec3::new(i as f64, j as f64, 0.0));
            }
        }
        let v = |i: u32, j: u32| j * (n + 1) + i;
        for j in 0..n {
            for i in 0..n {
                let p = m.pieces.len() as u32;
                m.pieces.push(piece(DVec3::Z, 0.0));
                m.triangles.push([v(i, j), v(i + 1, j), v(i + 1, j + 1)]);
                m.triangles.push([v(i, j), v(i + 1, j + 1), v(i, j + 1)]);
                m.triangle_piece.extend([p, p]);
            }
        }
        m
    }

    #[test]
    fn one_cell_is_one_quad() {
        let m = grid(1);
        let faces = element_faces(&m, &[0, 1], &face_of_piece(&m));
        assert_eq!(
            faces,
            vec![FaceLoops {
                outer: vec![0, 1, 3, 2],
                inner: vec![]
            }]
        );
    }

    #[test]
    fn interior_vertex_falls_back_to_pieces_then_triangles() {
        // a 2×2 grid: vertex 4 is interior; each cell is a piece, so four quads
        let mut m = grid(2);
        let tris: Vec<usize> = (0..8).collect();
        let faces = element_faces(&m, &tris, &face_of_piece(&m));
        assert_eq!(faces.len(), 4);
        assert!(faces
            .iter()
            .all(|f| f.outer.len() == 4 && f.inner.is_empty()));
        // one piece with the interior vertex: its 8 triangles as they are
        m.pieces.truncate(1);
        m.triangle_piece = vec![0; 8];
        let faces = element_faces(&m, &tris, &face_of_piece(&m));
        assert_eq!(faces.len(), 8);
        assert!(faces.iter().all(|f| f.outer.len() == 3));
    }

    #[test]
    fn ring_of_cells_is_a_face_with_a_hole() {
        // a 3×3 grid without its middle cell: 16 boundary vertices, 16 triangles, one hole
        let m = grid(3);
        let tris: Vec<usize> = (0..18).filter(|t| t / 2 != 4).collect();
        let faces = element_faces(&m, &tris, &face_of_piece(&m));
        assert_eq!(faces.len(), 1);
        assert_eq!(faces[0].outer.len(), 12);
        assert_eq!(faces[0].inner.len(), 1);
        let hole: BTreeSet<u32> = faces[0].inner[0].iter().copied().collect();
        assert_eq!(hole, BTreeSet::from([5, 6, 9, 10]));
        // outer counter-clockwise seen from +z, the hole clockwise
        assert!(loop_area(&m, &faces[0].outer).z > 0.0);
        assert!(loop_area(&m, &faces[0].inner[0]).z < 0.0);
    }

    #[test]
    fn pinched_patch_falls_back_and_folds_split() {
        // seven cells of a 4×4 grid joined by edges into a loop around the missing cell
        // (2, 1), touching itself at vertex (2, 2): a pinched boundary, written as triangles
        let m = grid(4);
        let cells = [(1, 1), (1, 0), (2, 0), (3, 0), (3, 1), (3, 2), (2, 2)];
        let tris: Vec<usize> = cells
            .iter()
            .flat_map(|&(i, j)| [2 * (j * 4 + i), 2 * (j * 4 + i) + 1])
            .collect();
        let faces = element_faces(&m, &tris, &face_of_piece(&m));
        assert_eq!(faces.len(), 7);
        assert!(faces.iter().all(|f| f.outer.len() == 4));
        // two cells sharing only a vertex are two patches, two quads
        let m = grid(2);
        let faces = element_faces(&m, &[0, 1, 6, 7], &face_of_piece(&m));
        assert_eq!(faces.len(), 2);
        assert!(faces.iter().all(|f| f.outer.len() == 4));
        // a fold: cell 1 tilted into another plane is another face
        let mut m = grid(1);
        m.positions
            .extend([DVec3::new(2.0, 0.0, 1.0), DVec3::new(2.0, 1.0, 1.0)]);
        m.pieces
            .push(piece(DVec3::new(-1.0, 0.0, 1.0).normalize(), 0.0));
        m.triangles.extend([[1, 4, 5], [1, 5, 3]]);
        m.triangle_piece.extend([1, 1]);
        let faces = element_faces(&m, &[0, 1, 2, 3], &face_of_piece(&m));
        assert_eq!(faces.len(), 2);
        assert!(faces.iter().all(|f| f.outer.len() == 4));
    }
}
