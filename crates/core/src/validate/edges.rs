//! The validator's one edge table: the directed uses of every undirected edge of the mesh,
//! exactly as `solution::topology::edge_uses` lists them (keys `(min, max)` ascending, each
//! key's uses in triangle order), built once per `validate` in one sorted array instead of
//! a map of vectors. The manifold, disc, boundary and surface checks all read it; before,
//! each built its own map of the same mesh (four maps and a boundary chain per call, most
//! of the validator's time on a building's corners, and worse in WASM, where every small
//! allocation costs more).

use std::collections::BTreeMap;

use crate::solution::topology::chain_loops;

/// A directed use of an edge: `(from, to, triangle)`.
pub(super) type Use = (u32, u32, u32);

pub(super) struct EdgeTable {
    /// One key per undirected edge, ascending.
    keys: Vec<(u32, u32)>,
    /// `uses[starts[i]..starts[i + 1]]` are the uses of `keys[i]`, in triangle order.
    starts: Vec<usize>,
    uses: Vec<Use>,
}

impl EdgeTable {
    pub(super) fn new(triangles: &[[u32; 3]]) -> EdgeTable {
        // (key, position in the triangle list): sorting by both gives the keys ascending
        // and each key's uses in the order `edge_uses` pushes them (triangle, then side).
        let mut order: Vec<(u64, u32)> = Vec::with_capacity(3 * triangles.len());
        for (t, tri) in triangles.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                let key = (u64::from(a.min(b)) << 32) | u64::from(a.max(b));
                order.push((key, (3 * t + k) as u32));
            }
        }
        order.sort_unstable();
        let mut keys = Vec::new();
        let mut starts = Vec::new();
        let mut uses = Vec::with_capacity(order.len());
        for (i, &(key, at)) in order.iter().enumerate() {
            if i == 0 || order[i - 1].0 != key {
                keys.push(((key >> 32) as u32, key as u32));
                starts.push(uses.len());
            }
            let (t, k) = (at as usize / 3, at as usize % 3);
            let tri = triangles[t];
            uses.push((tri[k], tri[(k + 1) % 3], t as u32));
        }
        starts.push(uses.len());
        EdgeTable { keys, starts, uses }
    }

    /// The number of undirected edges.
    pub(super) fn len(&self) -> usize {
        self.keys.len()
    }

    /// Every undirected edge with its uses, keys ascending (as iterating `edge_uses`).
    pub(super) fn iter(&self) -> impl Iterator<Item = ((u32, u32), &[Use])> + '_ {
        self.keys
            .iter()
            .enumerate()
            .map(|(i, &k)| (k, &self.uses[self.starts[i]..self.starts[i + 1]]))
    }

    /// The uses of the edge `key` (`(min, max)`), none when the mesh has no such edge.
    pub(super) fn uses_of(&self, key: (u32, u32)) -> &[Use] {
        match self.keys.binary_search(&key) {
            Ok(i) => &self.uses[self.starts[i]..self.starts[i + 1]],
            Err(_) => &[],
        }
    }

    /// `solution::topology::boundary_loops` of the same triangles: the edges used once,
    /// chained in their triangle's direction.
    pub(super) fn boundary_loops(&self) -> Vec<Vec<u32>> {
        let mut next: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
        for (_, uses) in self.iter() {
            if let [(a, b, _)] = uses {
                next.entry(*a).or_default().push(*b);
            }
        }
        chain_loops(next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::topology::{boundary_loops, edge_uses};

    /// The table lists what `edge_uses` and `boundary_loops` give, also for a fan with a
    /// repeated triangle, an edge used three times and a degenerate triangle.
    #[test]
    fn table_is_edge_uses() {
        let cases: [&[[u32; 3]]; 4] = [
            &[],
            &[[0, 1, 2], [0, 2, 3]],
            &[
                [0, 1, 2],
                [2, 1, 0],
                [1, 3, 2],
                [1, 2, 4],
                [5, 5, 6],
                [7, 0, 3],
            ],
            &[
                [3, 1, 2],
                [9, 8, 7],
                [1, 3, 0],
                [0, 3, 8],
                [8, 3, 9],
                [2, 0, 1],
            ],
        ];
        for tris in cases {
            let table = EdgeTable::new(tris);
            let want = edge_uses(tris);
            let got: Vec<((u32, u32), Vec<Use>)> =
                table.iter().map(|(k, u)| (k, u.to_vec())).collect();
            let want: Vec<((u32, u32), Vec<Use>)> = want.into_iter().collect();
            assert_eq!(got, want, "{tris:?}");
            assert_eq!(table.len(), want.len());
            assert_eq!(table.boundary_loops(), boundary_loops(tris), "{tris:?}");
            for (k, u) in &want {
                assert_eq!(table.uses_of(*k), u.as_slice());
            }
            assert!(table.uses_of((100, 101)).is_empty());
        }
    }
}
