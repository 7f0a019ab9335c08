//! The building mesh welded at ten times the building's tolerance (the caller's choice).
//! Each corner solution is welded
//! at its own tolerance (10⁻⁸ × the corner's size), the building at 10⁻⁸ × the building's:
//! a slightly irregular corner (a noisy model's idealised building, §9.1 "one plane per
//! face") can leave two of its vertices between the two — distinct for the corner,
//! one point for the building's validator, which then finds degenerate triangles on the
//! edge between them. Such pairs are one vertex (the lower index keeps its position, so
//! the pieces stay in their planes); the triangles on the collapsed edge go. A mesh
//! without such pairs (every clean model) is returned unchanged.

use crate::solution::Mesh;

pub fn weld(mesh: &mut Mesh, tol: f64) {
    let n = mesh.positions.len();
    let mut order: Vec<u32> = (0..n as u32).collect();
    order.sort_by(|&a, &b| {
        mesh.positions[a as usize]
            .x
            .total_cmp(&mesh.positions[b as usize].x)
            .then(a.cmp(&b))
    });
    let mut root: Vec<u32> = (0..n as u32).collect();
    fn find(root: &mut [u32], mut v: u32) -> u32 {
        while root[v as usize] != v {
            root[v as usize] = root[root[v as usize] as usize];
            v = root[v as usize];
        }
        v
    }
    let mut merged = false;
    for i in 0..n {
        let a = order[i];
        let pa = mesh.positions[a as usize];
        for &b in &order[i + 1..] {
            let pb = mesh.positions[b as usize];
            if pb.x - pa.x > tol {
                break;
            }
            if a != b && pa.distance(pb) <= tol {
                let (ra, rb) = (find(&mut root, a), find(&mut root, b));
                if ra != rb {
                    root[ra.max(rb) as usize] = ra.min(rb);
                    merged = true;
                }
            }
        }
    }
    if !merged {
        return;
    }
    let target: Vec<u32> = (0..n as u32).map(|v| find(&mut root, v)).collect();
    let mut keep_tri = Vec::with_capacity(mesh.triangles.len());
    let mut keep_piece = Vec::with_capacity(mesh.triangles.len());
    for (t, p) in mesh.triangles.iter().zip(&mesh.triangle_piece) {
        let t = t.map(|v| target[v as usize]);
        if t[0] != t[1] && t[1] != t[2] && t[0] != t[2] {
            keep_tri.push(t);
            keep_piece.push(*p);
        }
    }
    // Compact: only referenced vertices, in their old order.
    let mut used = vec![false; n];
    for t in &keep_tri {
        for &v in t {
            used[v as usize] = true;
        }
    }
    let mut new_index = vec![u32::MAX; n];
    let mut positions = Vec::new();
    for v in 0..n {
        if used[v] {
            new_index[v] = positions.len() as u32;
            positions.push(mesh.positions[v]);
        }
    }
    mesh.positions = positions;
    mesh.triangles = keep_tri
        .into_iter()
        .map(|t| t.map(|v| new_index[v as usize]))
        .collect();
    mesh.triangle_piece = keep_piece;
}

/// Slivers (a triangle whose apex lies within the tolerance of its longest edge, e.g. a
/// corner solution's ear at a vertex that is straight to its own tolerance but not to the
/// building's) are removed: with the triangle across the longest edge in the same piece
/// (one plane) the edge is flipped to the one from the apex to that triangle's far vertex;
/// across a crease (another piece) that triangle is split at the apex, which lies on its
/// edge within the tolerance, and the sliver goes — when the new triangles stand above
/// the tolerance and make no edge twice. A mesh without slivers (every clean model) is
/// unchanged.
pub fn flip_slivers(mesh: &mut Mesh, tol: f64) {
    use std::collections::BTreeMap;
    let height = |m: &Mesh, t: [u32; 3]| {
        let [a, b, c] = t.map(|i| m.positions[i as usize]);
        let longest = (b - a).length().max((c - b).length()).max((a - c).length());
        if longest > 0.0 {
            (b - a).cross(c - a).length() / longest
        } else {
            0.0
        }
    };
    let slivers: Vec<usize> = (0..mesh.triangles.len())
        .filter(|&t| height(mesh, mesh.triangles[t]) <= tol)
        .collect();
    if slivers.is_empty() {
        return;
    }
    let mut by_edge: BTreeMap<(u32, u32), usize> = BTreeMap::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            by_edge.insert((tri[k], tri[(k + 1) % 3]), t);
        }
    }
    let mut removed = false;
    for t in slivers {
        let tri = mesh.triangles[t];
        if tri[0] == tri[1] {
            continue;
        }
        if height(mesh, tri) > tol {
            continue; // already flipped with a neighbour
        }
        // Rotate so that (a, b) is the longest edge and c the apex.
        let len = |k: usize| {
            mesh.positions[tri[k] as usize].distance(mesh.positions[tri[(k + 1) % 3] as usize])
        };
        let k = (0..3)
            .max_by(|&i, &j| len(i).total_cmp(&len(j)))
            .unwrap_or(0);
        let (a, b, c) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
        let Some(&u) = by_edge.get(&(b, a)) else {
            continue;
        };
        let ut = mesh.triangles[u];
        let Some(&x) = ut.iter().find(|&&v| v != a && v != b) else {
            continue;
        };
        let (n1, n2) = ([a, x, c], [x, b, c]);
        if height(mesh, n1) <= tol
            || height(mesh, n2) <= tol
            || by_edge.contains_key(&(x, c))
            || by_edge.contains_key(&(c, x))
        {
            continue;
        }
        if mesh.triangle_piece[u] != mesh.triangle_piece[t] {
            // A crease: the neighbour keeps its plane. The apex lies on its edge (within the
            // tolerance), so the neighbour is split there into (b, c, x) and (c, a, x) and the
            // sliver goes.
            let (p, q) = ([b, c, x], [c, a, x]);
            if height(mesh, p) <= tol || height(mesh, q) <= tol {
                continue;
            }
            for tri in [tri, ut] {
                for k in 0..3 {
                    by_edge.remove(&(tri[k], tri[(k + 1) % 3]));
                }
            }
            mesh.triangles[u] = p;
            mesh.triangles.push(q);
            mesh.triangle_piece.push(mesh.triangle_piece[u]);
            mesh.triangles[t] = [c, c, c]; // removed below
            for (i, tri) in [(u, p), (mesh.triangles.len() - 1, q)] {
                for k in 0..3 {
                    by_edge.insert((tri[k], tri[(k + 1) % 3]), i);
                }
            }
            removed = true;
            continue;
        }
        for tri in [tri, ut] {
            for k in 0..3 {
                by_edge.remove(&(tri[k], tri[(k + 1) % 3]));
            }
        }
        mesh.triangles[t] = n1;
        mesh.triangles[u] = n2;
        for (i, tri) in [(t, n1), (u, n2)] {
            for k in 0..3 {
                by_edge.insert((tri[k], tri[(k + 1) % 3]), i);
            }
        }
    }
    if removed {
        let keep: Vec<bool> = mesh.triangles.iter().map(|t| t[0] != t[1]).collect();
        let mut k = keep.iter();
        mesh.triangles.retain(|_| *k.next().unwrap_or(&true));
        let mut k = keep.iter();
        mesh.triangle_piece.retain(|_| *k.next().unwrap_or(&true));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    fn mesh(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>) -> Mesh {
        let n = triangles.len();
        Mesh {
            positions,
            triangles,
            triangle_piece: vec![0; n],
            pieces: Vec::new(),
        }
    }

    #[test]
    fn a_sliver_is_flipped_with_its_neighbour_in_the_same_piece() {
        // c lies 10⁻⁹ above the segment a–b (tolerance 10⁻⁷): triangle (a, b, c) is a sliver.
        let p = vec![
            DVec3::ZERO,
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(1.0, 1e-9, 0.0),
            DVec3::new(1.0, -1.0, 0.0),
        ];
        let mut m = mesh(p, vec![[0, 1, 2], [1, 0, 3]]);
        flip_slivers(&mut m, 1e-7);
        assert_eq!(m.triangles, vec![[0, 3, 2], [3, 1, 2]]);
        // In different pieces (a crease) the neighbour is split at the apex instead, in
        // its own piece, and the sliver goes.
        let mut m2 = mesh(m.positions.clone(), vec![[0, 1, 2], [1, 0, 3]]);
        m2.triangle_piece = vec![0, 1];
        flip_slivers(&mut m2, 1e-7);
        assert_eq!(m2.triangles, vec![[1, 2, 3], [2, 0, 3]]);
        assert_eq!(m2.triangle_piece, vec![1, 1]);
    }

    #[test]
    fn vertices_closer_than_the_tolerance_are_one_and_the_collapsed_triangle_goes() {
        // Vertex 3 is vertex 1 moved by 10⁻⁹: the strip (1, 3, 2) collapses.
        let p = vec![
            DVec3::ZERO,
            DVec3::X,
            DVec3::Y,
            DVec3::new(1.0, 1e-9, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
        ];
        let mut m = mesh(p, vec![[0, 1, 2], [1, 3, 2], [3, 4, 2]]);
        weld(&mut m, 1e-7);
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.triangles, vec![[0, 1, 2], [1, 3, 2]]); // old 4 is new 3
        assert_eq!(m.triangle_piece.len(), 2);
    }
}
