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
            if a != b && crate::tolerance::same_point(pa, pb, tol) {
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
