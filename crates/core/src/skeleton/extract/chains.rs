//! Edge chains (§9.1 Fig. 9.4) and their straight pieces (Fig. 9.5).
//!
//! The sharp edges form a graph on the welded vertices. A *chain* runs between two
//! *nodes* — vertices where the number of sharp edges is not two, or where the two faces
//! beside the sharp edges change (only possible at a vertex of the model's open
//! boundary: elsewhere a third face would meet there, and a third sharp edge) — or round
//! a loop.
//! (Welding has already turned the thesis' "double edge chains" of two meshes into
//! single ones.) Each chain is cut into *pieces*: maximal runs of segments whose
//! directions are all within the merge angle (thesis: 25°) of one another; each piece gets
//! its PCA axis and pivot. A straight building edge split by T-junctions or fine
//! tessellation is one piece; a faceted arc becomes several, none of which makes a corner.

use crate::geom::DetMath;
use glam::DVec3;

use super::neighbours::MeshEdge;
use super::pca::{fit_line, LineFit};

#[derive(Debug, Clone)]
pub struct Chain {
    pub vertices: Vec<u32>,
    /// Mesh edge indices, `edges[k]` joins `vertices[k]` and `vertices[k+1]`.
    pub edges: Vec<u32>,
    pub pieces: Vec<Piece>,
}

#[derive(Debug, Clone)]
pub struct Piece {
    /// Range of `Chain::vertices` (inclusive ends).
    pub first: usize,
    pub last: usize,
    /// The PCA line, its axis oriented from `first` to `last`.
    pub line: LineFit,
}

/// Sharp edges per vertex: sorted (vertex, neighbour, mesh edge) triples.
pub struct SharpGraph {
    pub incidence: Vec<(u32, u32, u32)>,
    pub start: Vec<u32>,
}

impl SharpGraph {
    pub fn new(vertex_count: usize, edges: &[MeshEdge]) -> Self {
        let mut incidence = Vec::new();
        for (i, e) in edges.iter().enumerate() {
            if e.sharp {
                incidence.push((e.a, e.b, i as u32));
                incidence.push((e.b, e.a, i as u32));
            }
        }
        incidence.sort_unstable();
        let mut start = vec![0u32; vertex_count + 1];
        for &(v, _, _) in &incidence {
            start[v as usize + 1] += 1;
        }
        for v in 0..vertex_count {
            start[v + 1] += start[v];
        }
        SharpGraph { incidence, start }
    }

    pub fn at(&self, v: u32) -> &[(u32, u32, u32)] {
        &self.incidence[self.start[v as usize] as usize..self.start[v as usize + 1] as usize]
    }

    pub fn degree(&self, v: u32) -> usize {
        self.at(v).len()
    }
}

/// `sides`: per mesh edge, the two faces beside it (sorted). `collinear`: the largest
/// distance of a piece's vertices from its chord (metres).
pub fn chains(
    graph: &SharpGraph,
    sides: &[(u32, u32)],
    positions: &[DVec3],
    merge_angle: f64,
    collinear: f64,
) -> Vec<Chain> {
    let edge_count = sides.len();
    // A vertex of two sharp edges whose faces differ (the open boundary passes there: an
    // edge between a roof and a small wall going on between the roof and another wall)
    // ends both: each is its own building edge, between its own two faces.
    let node = |v: u32| match graph.at(v) {
        [a, b] => sides[a.2 as usize] != sides[b.2 as usize],
        _ => true,
    };
    let mut used = vec![false; edge_count];
    let mut out = Vec::new();
    let n = positions.len() as u32;
    let walk = |start: u32, first: (u32, u32, u32), used: &mut Vec<bool>| -> Chain {
        let mut vertices = vec![start];
        let mut edges = Vec::new();
        let (mut cur, mut step) = (start, first);
        loop {
            used[step.2 as usize] = true;
            edges.push(step.2);
            let next = step.1;
            vertices.push(next);
            if node(next) || next == start {
                break;
            }
            match graph.at(next).iter().find(|e| !used[e.2 as usize]) {
                Some(&e) => {
                    cur = next;
                    step = e;
                }
                None => break,
            }
        }
        let _ = cur;
        Chain {
            vertices,
            edges,
            pieces: Vec::new(),
        }
    };
    for v in 0..n {
        if graph.degree(v) == 0 || !node(v) {
            continue;
        }
        for &e in graph.at(v) {
            if !used[e.2 as usize] {
                out.push(walk(v, e, &mut used));
            }
        }
    }
    // Loops without nodes.
    for v in 0..n {
        for &e in graph.at(v) {
            if !used[e.2 as usize] {
                out.push(walk(v, e, &mut used));
            }
        }
    }
    for c in &mut out {
        c.pieces = pieces(&c.vertices, positions, merge_angle, collinear);
    }
    out
}

fn pieces(vertices: &[u32], positions: &[DVec3], merge_angle: f64, collinear: f64) -> Vec<Piece> {
    let p: Vec<DVec3> = vertices.iter().map(|&v| positions[v as usize]).collect();
    let dirs: Vec<DVec3> = p
        .windows(2)
        .map(|w| (w[1] - w[0]).normalize_or_zero())
        .collect();
    let cos_merge = merge_angle.dcos();
    let mut out = Vec::new();
    let mut first = 0;
    while first < dirs.len() {
        let mut last = first + 1; // vertex index of the piece's end
        while last < dirs.len()
            && dirs[first..last]
                .iter()
                .all(|d| d.dot(dirs[last]) >= cos_merge)
            && within_chord(&p[first..=last + 1], collinear)
        {
            last += 1;
        }
        if let Some(mut line) = fit_line(&p[first..=last]) {
            if line.axis.dot(p[last] - p[first]) < 0.0 {
                line.axis = -line.axis;
            }
            out.push(Piece { first, last, line });
        }
        first = last;
    }
    out
}

/// True when every point lies within `collinear` of the chord from the first to the last.
fn within_chord(p: &[DVec3], collinear: f64) -> bool {
    let (a, b) = (p[0], p[p.len() - 1]);
    let d = (b - a).normalize_or_zero();
    p.iter().all(|&x| {
        let r = x - a;
        (r - d * r.dot(d)).length() <= collinear
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arc_is_cut_into_pieces_within_the_merge_angle() {
        // A quarter circle of 12 segments (7.5° turns): pieces of 4 segments (≤ 22.5°).
        let pos: Vec<DVec3> = (0..=12)
            .map(|k| {
                let a = (k as f64) * 7.5f64.to_radians();
                DVec3::new(a.dcos(), a.dsin(), 0.0)
            })
            .collect();
        let verts: Vec<u32> = (0..=12).collect();
        let ps = pieces(&verts, &pos, 25f64.to_radians(), 1.0);
        assert_eq!(
            ps.iter().map(|p| (p.first, p.last)).collect::<Vec<_>>(),
            vec![(0, 4), (4, 8), (8, 12)]
        );
        // A straight line with uneven vertices is one piece.
        let pos: Vec<DVec3> = [0.0, 0.1, 0.5, 3.0]
            .iter()
            .map(|&x| DVec3::new(x, 0.0, 0.0))
            .collect();
        let ps = pieces(&[0, 1, 2, 3], &pos, 25f64.to_radians(), 1e-9);
        assert_eq!(ps.len(), 1);
        assert!((ps[0].line.axis - DVec3::X).length() < 1e-12);
        // A long straight run continued by an arc: the arc does not bend the straight piece.
        let mut pos: Vec<DVec3> = vec![DVec3::new(0.0, 0.0, -4.0)];
        pos.extend((0..=6).map(|k| {
            let a = (k as f64) * 7.5f64.to_radians();
            DVec3::new(1.0 - a.dcos(), 0.0, a.dsin())
        }));
        let verts: Vec<u32> = (0..pos.len() as u32).collect();
        let ps = pieces(&verts, &pos, 25f64.to_radians(), 1e-3);
        assert_eq!((ps[0].first, ps[0].last), (0, 1));
        assert!((ps[0].line.axis - DVec3::Z).length() < 1e-12);
    }
}
