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
    /// The open ends where one face stops and the other goes on past the end along the
    /// edge's own line (a "T" in the boundary): (the face that stops, the face that goes
    /// on).
    pub(super) tees: BTreeMap<End, (u32, u32)>,
}

/// The direction of an edge at one of its ends, pointing out of the edge (its end piece's
/// axis).
pub(super) fn out_of(e: &crate::skeleton::extract::BuildingEdge, k: u8) -> DVec3 {
    let piece = if k == 0 {
        e.pieces.first()
    } else {
        e.pieces.last()
    };
    let chord = if k == 0 {
        e.start - e.end
    } else {
        e.end - e.start
    };
    let axis = piece.map(|p| p.axis).unwrap_or(chord).normalize_or_zero();
    if axis.dot(chord) < 0.0 {
        -axis
    } else {
        axis
    }
}

impl OpenBoundary {
    pub(super) fn new(b: &BuildingSkeleton) -> OpenBoundary {
        let places = open_end_places(b);
        let mut at_vertex: BTreeMap<(usize, usize), Vec<End>> = BTreeMap::new();
        for (&end, &place) in &places {
            at_vertex.entry(place).or_default().push(end);
        }
        let unit = |f: u32| b.faces[f as usize].normal.normalize_or_zero();
        let line_tol = crate::skeleton::extract::DEFAULT_COLLINEAR_FACTOR * b.tolerance;
        let mut next = BTreeMap::new();
        let mut tees = BTreeMap::new();
        for (&(ei, k), &(l, i)) in &places {
            let e = &b.edges[ei as usize];
            let ring = &b.open_loops[l];
            let m = ring.len();
            let p = ring[i];
            // A neighbour of the end on the edge's own line, beyond the end: the face
            // that owns that boundary edge goes on past the end (a "T"); the other
            // neighbour tells which face stops.
            let t = out_of(e, k);
            let beyond = |q: DVec3| (q - p).cross(t).length() <= line_tol && (q - p).dot(t) > 0.0;
            let (ahead, behind) = (ring[(i + 1) % m], ring[(i + m - 1) % m]);
            let tee = match (beyond(ahead), beyond(behind)) {
                (true, false) => Some((behind, true)),
                (false, true) => Some((ahead, false)),
                _ => None,
            };
            let tee_faces = tee.map(|(q, _)| {
                let u = (q - p).normalize_or_zero();
                let [f, g] = e.faces;
                if u.dot(unit(f)).abs() < u.dot(unit(g)).abs() {
                    (f, g)
                } else {
                    (g, f)
                }
            });
            if let Some(faces) = tee_faces {
                tees.insert((ei, k), faces);
            }
            for (side, &f) in e.faces.iter().enumerate() {
                let g = e.faces[1 - side];
                // The loop leaves the end in face f on the side whose first step lies in
                // f's plane rather than in g's (the edge is where the two planes meet);
                // at a "T", the face that goes on takes the step along the edge's line.
                let in_f = |q: DVec3| {
                    if let (Some((_, on_ahead)), Some((stops, _))) = (tee, tee_faces) {
                        let along = if on_ahead { q == ahead } else { q == behind };
                        return along != (f == stops);
                    }
                    let u = (q - p).normalize_or_zero();
                    u.dot(unit(f)).abs() < u.dot(unit(g)).abs()
                };
                let (fwd, back) = (in_f(ahead), in_f(behind));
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
        OpenBoundary { next, tees }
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
