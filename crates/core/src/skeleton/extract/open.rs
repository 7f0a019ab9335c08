//! The model's open boundary (our extension of §9.1): the loops of mesh edges used by one
//! triangle only, where a wall shared with a neighbour (or a ground) was left out of the
//! model. The building stage reads the missing wall's plane and a face's way along the
//! boundary from them (docs/ALGORITHM.md, "Real buildings", "Open boundaries").

use std::collections::BTreeMap;

use super::weld::Welded;

/// Every open loop of the (oriented) mesh, each as its vertices' positions in the order
/// of its triangles' edges, with the building face (`region_of` its triangle) of each of
/// its edges. A loop through a vertex with more than one open edge leaving it cannot be
/// followed without a choice and is left out.
pub fn open_loops(mesh: &Welded, region_of: &[u32]) -> Vec<super::OpenLoop> {
    let mut uses: BTreeMap<(u32, u32), (u32, u32, u32, u32)> = BTreeMap::new();
    for (ti, t) in mesh.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let e = uses
                .entry((a.min(b), a.max(b)))
                .or_insert((a, b, 0, ti as u32));
            e.2 += 1;
        }
    }
    let mut next: BTreeMap<u32, Vec<(u32, u32)>> = BTreeMap::new();
    for &(a, b, n, t) in uses.values() {
        if n == 1 {
            next.entry(a)
                .or_default()
                .push((b, region_of.get(t as usize).copied().unwrap_or(u32::MAX)));
        }
    }
    let mut seen: BTreeMap<u32, bool> = BTreeMap::new();
    let mut out = Vec::new();
    let starts: Vec<u32> = next.keys().copied().collect();
    for start in starts {
        if seen.contains_key(&start) {
            continue;
        }
        let mut ring = Vec::new();
        let mut faces = Vec::new();
        let mut at = start;
        let simple = loop {
            if seen.insert(at, true).is_some() {
                break at == start;
            }
            ring.push(at);
            match next.get(&at).map(Vec::as_slice) {
                Some(&[(b, face)]) => {
                    faces.push(face);
                    at = b;
                }
                _ => break false,
            }
        };
        if simple && ring.len() >= 3 {
            out.push(super::OpenLoop {
                points: ring.iter().map(|&v| mesh.positions[v as usize]).collect(),
                faces,
            });
        }
    }
    out
}
