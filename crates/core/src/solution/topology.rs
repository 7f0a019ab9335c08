//! Edge topology of an indexed triangle mesh: undirected edge use counts and the boundary
//! loops (edges used by one triangle, followed in that triangle's direction). BTreeMaps
//! only, so every list comes out in the same order on every platform.

use std::collections::BTreeMap;

/// Per undirected edge `(min, max)`: the directed uses `(from, to, triangle)`.
pub type EdgeUses = BTreeMap<(u32, u32), Vec<(u32, u32, u32)>>;

/// The directed uses of every undirected edge.
/// The uses of the given edges only (keys `(min, max)`), in triangle order: what
/// `edge_uses` gives for them, without building the map of every edge (a cap candidate
/// asks about its own few triangles' edges against the whole corner mesh).
pub fn uses_of(triangles: &[[u32; 3]], keys: impl IntoIterator<Item = (u32, u32)>) -> EdgeUses {
    let mut uses: EdgeUses = keys.into_iter().map(|k| (k, Vec::new())).collect();
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            if let Some(list) = uses.get_mut(&(a.min(b), a.max(b))) {
                list.push((a, b, t as u32));
            }
        }
    }
    uses
}

pub fn edge_uses(triangles: &[[u32; 3]]) -> EdgeUses {
    let mut uses = EdgeUses::new();
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            uses.entry((a.min(b), a.max(b)))
                .or_default()
                .push((a, b, t as u32));
        }
    }
    uses
}

/// Chain directed edges (`from → [to, …]`) into loops, each starting at the smallest free
/// vertex (deterministic: BTreeMap order); chains that do not close are returned as they are.
pub fn chain_loops(mut next: BTreeMap<u32, Vec<u32>>) -> Vec<Vec<u32>> {
    let mut loops = Vec::new();
    while let Some((&start, _)) = next.iter().find(|(_, v)| !v.is_empty()) {
        let mut chain = vec![start];
        let mut at = start;
        while let Some(list) = next.get_mut(&at) {
            if list.is_empty() {
                break;
            }
            let to = list.remove(0);
            if to == start {
                break;
            }
            chain.push(to);
            at = to;
        }
        loops.push(chain);
    }
    loops
}

/// Boundary loops: closed chains of directed boundary edges, each starting at its
/// smallest vertex index; chains that do not close are returned as they are.
pub fn boundary_loops(triangles: &[[u32; 3]]) -> Vec<Vec<u32>> {
    let mut next: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for uses in edge_uses(triangles).values() {
        if let [(a, b, _)] = uses.as_slice() {
            next.entry(*a).or_default().push(*b);
        }
    }
    chain_loops(next)
}

/// The root of `i` in a union-find forest stored as parent indices, with path compression
/// (planar faces merge coplanar neighbouring pieces; the IFC writer merges triangles).
pub fn union_find_root(parent: &mut [usize], i: usize) -> usize {
    let mut r = i;
    while parent[r] != r {
        r = parent[r];
    }
    let mut j = i;
    while parent[j] != r {
        let next = parent[j];
        parent[j] = r;
        j = next;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_of_two_triangles_has_one_loop() {
        let loops = boundary_loops(&[[0, 1, 2], [0, 2, 3]]);
        assert_eq!(loops, vec![vec![0, 1, 2, 3]]);
    }
}
