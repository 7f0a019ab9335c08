//! Neighbouring faces, the global consistency check of the orientation (§3.1) and sharp
//! edges by dihedral angle (§3.4, §9.1 Fig. 9.3).
//!
//! Orientation: every connected piece (triangles joined by edges with exactly two
//! triangles) is made consistent by a breadth-first walk from its lowest triangle. A
//! *closed* piece is then turned outward by its signed volume. An *open* piece is turned
//! so that its signed volume seen from the centre of the whole model's bounding box is
//! positive — right for pieces of a building envelope, arbitrary for a lone flat sheet
//! (which has no corner anyway). Edges with three or more triangles are neither walked
//! across nor used as sharp edges (counted in the repair statistics).

use glam::DVec3;

use super::weld::Welded;

/// An edge of the welded mesh with exactly two triangles.
#[derive(Debug, Clone, Copy)]
pub struct MeshEdge {
    pub a: u32,
    pub b: u32,
    /// The triangle traversing a → b and the one traversing b → a (after orientation).
    pub tris: [u32; 2],
    /// Angle between the two outward normals (0 = flat), radians.
    pub turn: f64,
    /// True when the building is convex across the edge (the outside angle exceeds π).
    pub convex: bool,
    pub sharp: bool,
}

pub struct Neighbours {
    pub normals: Vec<DVec3>,
    pub areas: Vec<f64>,
    pub edges: Vec<MeshEdge>,
    /// Per face region (building face), its triangles; regions are separated by sharp,
    /// open and non-manifold edges, ordered by their lowest triangle.
    pub region_of: Vec<u32>,
    pub region_count: usize,
    /// Half-edges on a region's boundary (sharp, open or non-manifold edges), as
    /// (region, from, to) in the winding of their triangle, sorted.
    pub boundary: Vec<(u32, u32, u32)>,
}

struct HalfEdge {
    lo: u32,
    hi: u32,
    tri: u32,
    forward: bool,
}

fn half_edges(triangles: &[[u32; 3]]) -> Vec<HalfEdge> {
    let mut h: Vec<HalfEdge> = Vec::with_capacity(triangles.len() * 3);
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            h.push(HalfEdge {
                lo: a.min(b),
                hi: a.max(b),
                tri: t as u32,
                forward: a < b,
            });
        }
    }
    h.sort_unstable_by_key(|e| (e.lo, e.hi, e.tri));
    h
}

/// Groups of half-edges on the same undirected edge: (start, end) ranges.
fn groups(h: &[HalfEdge]) -> Vec<(usize, usize)> {
    let mut out = Vec::with_capacity(h.len() / 2);
    let mut i = 0;
    while i < h.len() {
        let mut j = i + 1;
        while j < h.len() && h[j].lo == h[i].lo && h[j].hi == h[i].hi {
            j += 1;
        }
        out.push((i, j));
        i = j;
    }
    out
}

/// Make the orientation consistent and outward (module docs); flips `mesh.triangles`.
pub fn orient(mesh: &mut Welded) {
    let nt = mesh.triangles.len();
    let h = half_edges(&mesh.triangles);
    let g = groups(&h);
    // Adjacency across manifold edges: (neighbour, same_direction).
    let mut adj: Vec<Vec<(u32, bool)>> = vec![Vec::new(); nt];
    let mut open_in: Vec<bool> = vec![false; nt];
    for &(i, j) in &g {
        match j - i {
            2 => {
                let (x, y) = (&h[i], &h[i + 1]);
                let same = x.forward == y.forward;
                adj[x.tri as usize].push((y.tri, same));
                adj[y.tri as usize].push((x.tri, same));
            }
            1 => open_in[h[i].tri as usize] = true,
            _ => {
                mesh.stats.non_manifold_edges += 1;
                for e in &h[i..j] {
                    open_in[e.tri as usize] = true;
                }
            }
        }
    }
    let (lo, hi) = bounds(&mesh.positions);
    let centre = (lo + hi) * 0.5;
    let mut flip = vec![false; nt];
    let mut seen = vec![false; nt];
    let mut queue = std::collections::VecDeque::new();
    for start in 0..nt {
        if seen[start] {
            continue;
        }
        mesh.stats.pieces += 1;
        let mut members = vec![start as u32];
        let mut closed = !open_in[start];
        seen[start] = true;
        queue.push_back(start as u32);
        while let Some(t) = queue.pop_front() {
            for &(u, same) in &adj[t as usize] {
                if !seen[u as usize] {
                    seen[u as usize] = true;
                    flip[u as usize] = flip[t as usize] ^ same;
                    closed &= !open_in[u as usize];
                    members.push(u);
                    queue.push_back(u);
                }
            }
        }
        // Signed volume (×6) of the piece, seen from the model's centre.
        let volume: f64 = members
            .iter()
            .map(|&t| {
                let [a, b, c] =
                    mesh.triangles[t as usize].map(|v| mesh.positions[v as usize] - centre);
                let v = a.dot(b.cross(c));
                if flip[t as usize] {
                    -v
                } else {
                    v
                }
            })
            .sum();
        if closed {
            mesh.stats.closed_pieces += 1;
        }
        if volume < 0.0 {
            for &t in &members {
                flip[t as usize] = !flip[t as usize];
            }
        }
    }
    for (t, f) in flip.iter().enumerate() {
        if *f {
            mesh.triangles[t].swap(1, 2);
            mesh.stats.triangles_flipped += 1;
        }
    }
}

pub fn bounds(p: &[DVec3]) -> (DVec3, DVec3) {
    p.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), &x| (lo.min(x), hi.max(x)),
    )
}

/// Normals, dihedral angles, sharp edges (turn above `sharp_angle`, radians) and regions.
pub fn neighbours(mesh: &Welded, sharp_angle: f64) -> Neighbours {
    let p = &mesh.positions;
    let mut normals = Vec::with_capacity(mesh.triangles.len());
    let mut areas = Vec::with_capacity(mesh.triangles.len());
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|v| p[v as usize]);
        let n = (b - a).cross(c - a);
        areas.push(0.5 * n.length());
        normals.push(n.normalize_or_zero());
    }
    let h = half_edges(&mesh.triangles);
    let mut edges = Vec::new();
    let nt = mesh.triangles.len();
    let mut parent: Vec<u32> = (0..nt as u32).collect();
    let mut boundary_tri: Vec<(u32, u32, u32)> = Vec::new(); // (triangle, from, to)
    let directed = |e: &HalfEdge| {
        if e.forward {
            (e.tri, e.lo, e.hi)
        } else {
            (e.tri, e.hi, e.lo)
        }
    };
    for (i, j) in groups(&h) {
        if j - i != 2 || h[i].forward == h[i + 1].forward {
            // open, non-manifold, or (Möbius-like) inconsistent
            boundary_tri.extend(h[i..j].iter().map(directed));
            continue;
        }
        let (x, y) = (&h[i], &h[i + 1]);
        let (t_ab, t_ba) = if x.forward {
            (x.tri, y.tri)
        } else {
            (y.tri, x.tri)
        };
        let (n1, n2) = (normals[t_ab as usize], normals[t_ba as usize]);
        let turn = crate::geom::angle_between(n1, n2);
        let other = mesh.triangles[t_ba as usize]
            .iter()
            .copied()
            .find(|&v| v != x.lo && v != x.hi)
            .unwrap_or(x.lo);
        // convex when the far vertex of the other triangle lies below this one's plane,
        // decided exactly (a nearly flat edge gets one answer however it is rounded)
        let [a, b, c] = mesh.triangles[t_ab as usize].map(|v| p[v as usize]);
        let convex =
            crate::geom::plane_side(a, b, c, p[other as usize]) == std::cmp::Ordering::Less;
        let sharp = turn > sharp_angle;
        if sharp {
            boundary_tri.push(directed(x));
            boundary_tri.push(directed(y));
        } else {
            let (ra, rb) = (find(&mut parent, t_ab), find(&mut parent, t_ba));
            if ra != rb {
                parent[ra.max(rb) as usize] = ra.min(rb);
            }
        }
        edges.push(MeshEdge {
            a: x.lo,
            b: x.hi,
            tris: [t_ab, t_ba],
            turn,
            convex,
            sharp,
        });
    }
    let mut region_of = vec![u32::MAX; nt];
    let mut region_count = 0;
    for t in 0..nt {
        let r = find(&mut parent, t as u32) as usize;
        if region_of[r] == u32::MAX {
            region_of[r] = region_count as u32;
            region_count += 1;
        }
        region_of[t] = region_of[r];
    }
    let mut boundary: Vec<(u32, u32, u32)> = boundary_tri
        .iter()
        .map(|&(t, a, b)| (region_of[t as usize], a, b))
        .collect();
    boundary.sort_unstable();
    Neighbours {
        normals,
        areas,
        edges,
        region_of,
        region_count,
        boundary,
    }
}

fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let p = parent[parent[i as usize] as usize];
        parent[i as usize] = p;
        i = p;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skeleton::extract::weld::repair;

    fn tetra(flip_one: bool) -> Welded {
        let p = [DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z];
        // outward: (0,2,1) bottom, (0,1,3), (1,2,3), (0,3,2)
        let mut t = vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];
        if flip_one {
            t[2] = [1, 3, 2];
        }
        repair(&p, &t, &[0, 1, 2, 3], 1e-6)
    }

    #[test]
    fn flipped_face_of_a_closed_piece_is_turned_outward() {
        for f in [false, true] {
            let mut m = tetra(f);
            orient(&mut m);
            assert_eq!(m.stats.closed_pieces, 1);
            let n = neighbours(&m, 30f64.to_radians());
            // Every normal points away from the centroid.
            for (t, tri) in m.triangles.iter().enumerate() {
                let c = tri.iter().map(|&v| m.positions[v as usize]).sum::<DVec3>() / 3.0;
                assert!((c - DVec3::splat(0.25)).dot(n.normals[t]) > 0.0);
            }
            assert_eq!(n.edges.len(), 6);
            assert!(n.edges.iter().all(|e| e.sharp && e.convex));
        }
    }
}
