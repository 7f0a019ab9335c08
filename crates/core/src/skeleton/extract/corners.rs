//! Corners (§9.1 Fig. 9.6–9.8): a node where three or more sharp edges meet. Its point is
//! where the incident edge lines (the PCA lines of the chain pieces at the node) come
//! closest in the least-squares sense; its edges are put in the skeleton's cyclic order by
//! walking the oriented triangle fan round the node (face i between e_i and e_{i+1},
//! outward normal e_i × e_{i+1}), which is right for convex and re-entrant corners alike.

use crate::geom::DetMath;
use glam::DVec3;

use super::chains::{Chain, SharpGraph};
use super::neighbours::{MeshEdge, Neighbours};
use super::pca::closest_point_to_lines;
use super::weld::Welded;

/// One edge of a corner before ordering.
#[derive(Debug, Clone, Copy)]
pub struct Incidence {
    pub chain: u32,
    /// The welded vertex next to the corner along the chain.
    pub neighbour: u32,
    pub direction: DVec3,
    pub pivot: DVec3,
    pub convex: bool,
}

#[derive(Debug, Clone)]
pub struct RawCorner {
    pub vertex: u32,
    pub top: DVec3,
    /// In cyclic order, e_0 the most downward edge.
    pub incidences: Vec<Incidence>,
    /// Per face i (between e_i and e_{i+1}) its region, when the fan walk found it.
    pub faces: Vec<Option<u32>>,
    /// False when the cyclic order came from the geometric fallback.
    pub fan_ordered: bool,
}

pub fn find_corners(
    mesh: &Welded,
    nb: &Neighbours,
    graph: &SharpGraph,
    chains: &[Chain],
    fan: &VertexFan,
) -> Vec<RawCorner> {
    let mut at_vertex: Vec<(u32, Incidence)> = Vec::new();
    for (ci, c) in chains.iter().enumerate() {
        let (Some(first), Some(last)) = (c.pieces.first(), c.pieces.last()) else {
            continue;
        };
        let edge_convex = |e: u32| nb.edges[e as usize].convex;
        at_vertex.push((
            c.vertices[0],
            Incidence {
                chain: ci as u32,
                neighbour: c.vertices[1],
                direction: first.line.axis,
                pivot: first.line.pivot,
                convex: edge_convex(c.edges[0]),
            },
        ));
        let m = c.vertices.len();
        at_vertex.push((
            c.vertices[m - 1],
            Incidence {
                chain: ci as u32,
                neighbour: c.vertices[m - 2],
                direction: -last.line.axis,
                pivot: last.line.pivot,
                convex: edge_convex(c.edges[m - 2]),
            },
        ));
    }
    at_vertex.sort_by_key(|(v, i)| (*v, i.neighbour));
    let mut out = Vec::new();
    let mut i = 0;
    while i < at_vertex.len() {
        let v = at_vertex[i].0;
        let mut j = i;
        while j < at_vertex.len() && at_vertex[j].0 == v {
            j += 1;
        }
        let inc: Vec<Incidence> = at_vertex[i..j].iter().map(|x| x.1).collect();
        i = j;
        if graph.degree(v) < 3 || inc.len() < 3 {
            continue; // §9.1 needs three or more edge lines: a bend of two is not a corner
        }
        let vp = mesh.positions[v as usize];
        let lines: Vec<(DVec3, DVec3)> = inc.iter().map(|x| (x.pivot, x.direction)).collect();
        let shortest = inc
            .iter()
            .map(|x| 2.0 * x.pivot.distance(vp))
            .fold(f64::INFINITY, f64::min);
        let top = match closest_point_to_lines(&lines) {
            Some(p) if p.distance(vp) <= 0.25 * shortest => p,
            _ => vp,
        };
        let (ordered, faces, fan_ordered) = match fan.cyclic_order(v, &inc, &nb.region_of) {
            Some((o, f)) => (o, f, true),
            None => {
                let o = geometric_order(&inc, fan.outward(v, nb));
                let k = o.len();
                (o, vec![None; k], false)
            }
        };
        // e_0: the most downward edge (a wall edge for a roof corner); keeps the order.
        let start = (0..ordered.len())
            .min_by(|&a, &b| ordered[a].direction.z.total_cmp(&ordered[b].direction.z))
            .unwrap_or(0);
        let mut incidences = ordered.clone();
        incidences.rotate_left(start);
        let mut faces = faces;
        faces.rotate_left(start);
        out.push(RawCorner {
            vertex: v,
            top,
            incidences,
            faces,
            fan_ordered,
        });
    }
    out
}

/// Triangles round each vertex (compressed rows).
pub struct VertexFan {
    start: Vec<u32>,
    tris: Vec<u32>,
    triangles: Vec<[u32; 3]>,
}

impl VertexFan {
    pub fn new(mesh: &Welded) -> Self {
        let n = mesh.positions.len();
        let mut start = vec![0u32; n + 1];
        for t in &mesh.triangles {
            for &v in t {
                start[v as usize + 1] += 1;
            }
        }
        for v in 0..n {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut tris = vec![0u32; start[n] as usize];
        for (k, t) in mesh.triangles.iter().enumerate() {
            for &v in t {
                tris[fill[v as usize] as usize] = k as u32;
                fill[v as usize] += 1;
            }
        }
        VertexFan {
            start,
            tris,
            triangles: mesh.triangles.clone(),
        }
    }

    fn around(&self, v: u32) -> &[u32] {
        &self.tris[self.start[v as usize] as usize..self.start[v as usize + 1] as usize]
    }

    /// Area-weighted outward normal round `v`.
    pub fn outward(&self, v: u32, nb: &Neighbours) -> DVec3 {
        self.around(v)
            .iter()
            .map(|&t| nb.normals[t as usize] * nb.areas[t as usize])
            .sum::<DVec3>()
            .normalize_or_zero()
    }

    /// Walk the oriented fan: a triangle (v, x, y) in winding order leads from x to y, so
    /// the edge towards x comes before the edge towards y (their cross is outward).
    fn cyclic_order(
        &self,
        v: u32,
        inc: &[Incidence],
        region_of: &[u32],
    ) -> Option<(Vec<Incidence>, Vec<Option<u32>>)> {
        let mut step: Vec<(u32, u32, u32)> = Vec::new(); // (x, y, triangle)
        for &t in self.around(v) {
            let tri = self.triangles[t as usize];
            let k = tri.iter().position(|&w| w == v)?;
            step.push((tri[(k + 1) % 3], tri[(k + 2) % 3], t));
        }
        step.sort_unstable();
        if step.windows(2).any(|w| w[0].0 == w[1].0) {
            return None; // non-manifold fan
        }
        let first = inc[0].neighbour;
        let mut cur = first;
        let mut ordered = Vec::new();
        let mut faces = Vec::new();
        for _ in 0..=step.len() {
            if let Some(x) = inc.iter().find(|x| x.neighbour == cur) {
                ordered.push(*x);
                faces.push(None);
            }
            let k = step.binary_search_by_key(&cur, |s| s.0).ok()?;
            let (_, y, t) = step[k];
            if let Some(f) = faces.last_mut() {
                f.get_or_insert(region_of[t as usize]);
            }
            cur = y;
            if cur == first {
                break;
            }
        }
        (cur == first && ordered.len() == inc.len()).then_some((ordered, faces))
    }
}

/// Fallback for an open or non-manifold fan: counter-clockwise round the outward normal.
fn geometric_order(inc: &[Incidence], outward: DVec3) -> Vec<Incidence> {
    let axis = if outward == DVec3::ZERO {
        (-inc.iter().map(|x| x.direction).sum::<DVec3>()).normalize_or_zero()
    } else {
        outward
    };
    let axis = if axis == DVec3::ZERO { DVec3::Z } else { axis };
    let u = axis.any_orthonormal_vector();
    let w = axis.cross(u);
    let mut o = inc.to_vec();
    o.sort_by(|a, b| {
        let fa = a.direction.dot(w).datan2(a.direction.dot(u));
        let fb = b.direction.dot(w).datan2(b.direction.dot(u));
        fa.total_cmp(&fb)
    });
    o
}

/// Interior angle of the building across a mesh edge (π − turn convex, π + turn re-entrant).
pub fn interior_angle(e: &MeshEdge) -> f64 {
    if e.convex {
        std::f64::consts::PI - e.turn
    } else {
        std::f64::consts::PI + e.turn
    }
}
