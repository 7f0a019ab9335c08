//! The model's open boundary as the building stage reads it (docs/ALGORITHM.md, "Real
//! buildings", "Open boundaries"): which edge ends lie on the open loops the extraction
//! found (`BuildingSkeleton::open_loops`), and per such end and face of its edge the way
//! round the boundary inside that face to the next open end. Below `builder`, which keeps
//! it for the sweeps and the face interiors.

use std::collections::BTreeMap;

use glam::DVec3;

use crate::skeleton::extract::BuildingSkeleton;

/// An end of an edge: (edge, 0 at its start, 1 at its end).
pub(super) type End = (u32, u8);

/// The ends of every edge that lie on the model's open boundary (no corner there), each
/// with its place on an open loop (`BuildingSkeleton::open_loops`: the vertex nearest to
/// it, within the extraction's weld tolerance).
fn open_end_places(b: &BuildingSkeleton) -> BTreeMap<End, (usize, usize)> {
    let mut out = BTreeMap::new();
    for (ei, e) in b.edges.iter().enumerate() {
        for (k, p) in [(0u8, e.start), (1u8, e.end)] {
            if e.corners[k as usize].is_some() {
                continue;
            }
            let nearest = b
                .open_loops
                .iter()
                .enumerate()
                .flat_map(|(l, ring)| ring.iter().enumerate().map(move |(i, q)| (l, i, *q)))
                .map(|(l, i, q)| (q.distance(p), l, i))
                .min_by(|x, y| x.0.total_cmp(&y.0));
            if let Some((dist, l, i)) = nearest {
                if dist <= b.tolerance {
                    out.insert((ei as u32, k), (l, i));
                }
            }
        }
    }
    out
}

/// The way from an open end round the boundary inside one face: the open end it comes
/// to and the loop's points between (neither end included).
pub(super) type Way = (End, Vec<DVec3>);

/// The model's open boundary as the building stage reads it (docs/ALGORITHM.md, "Real
/// buildings", "Open boundaries"): per open end and face of its edge, the way round the
/// boundary inside that face — the loop's points from the end up to the next open end of
/// an edge of the same face, and that end.
pub(super) struct OpenBoundary {
    pub(super) next: BTreeMap<(End, u32), Result<Way, String>>,
}

impl OpenBoundary {
    pub(super) fn new(b: &BuildingSkeleton) -> OpenBoundary {
        let places = open_end_places(b);
        let mut at_vertex: BTreeMap<(usize, usize), Vec<End>> = BTreeMap::new();
        for (&end, &place) in &places {
            at_vertex.entry(place).or_default().push(end);
        }
        let unit = |f: u32| b.faces[f as usize].normal.normalize_or_zero();
        let mut next = BTreeMap::new();
        for (&(ei, k), &(l, i)) in &places {
            let e = &b.edges[ei as usize];
            let ring = &b.open_loops[l];
            let m = ring.len();
            let p = ring[i];
            for (side, &f) in e.faces.iter().enumerate() {
                let g = e.faces[1 - side];
                // The loop leaves the end in face f on the side whose first step lies in
                // f's plane rather than in g's (the edge is where the two planes meet).
                let in_f = |q: DVec3| {
                    let u = (q - p).normalize_or_zero();
                    u.dot(unit(f)).abs() < u.dot(unit(g)).abs()
                };
                let (fwd, back) = (in_f(ring[(i + 1) % m]), in_f(ring[(i + m - 1) % m]));
                let step = match (fwd, back) {
                    (true, false) => 1,
                    (false, true) => m - 1,
                    _ => {
                        next.insert(((ei, k), f), Err(format!("the open boundary at its end does not run into face {f} on one side: the face's way along it is unknown")));
                        continue;
                    }
                };
                let mut path = Vec::new();
                let mut j = i;
                let found = loop {
                    j = (j + step) % m;
                    if j == i {
                        break None;
                    }
                    path.push(ring[j]);
                    let ends = at_vertex.get(&(l, j)).map(Vec::as_slice).unwrap_or(&[]);
                    let mut of_face = ends
                        .iter()
                        .filter(|&&(x, _)| b.edges[x as usize].faces.contains(&f));
                    if let Some(&other) = of_face.next() {
                        break Some(other);
                    }
                };
                let entry = match found {
                    Some(other) => {
                        path.pop();
                        Ok((other, path))
                    }
                    None => Err(format!("the open boundary from its end in face {f} meets no other edge of the face")),
                };
                next.insert(((ei, k), f), entry);
            }
        }
        OpenBoundary { next }
    }
}

/// The end of edge `e` that is open when it has exactly one corner.
pub(super) fn open_index(e: &crate::skeleton::extract::BuildingEdge) -> Option<u8> {
    match e.corners {
        [Some(_), None] => Some(1),
        [None, Some(_)] => Some(0),
        _ => None,
    }
}
