//! The model's open boundary as the building stage reads it (docs/ALGORITHM.md, "Real
//! buildings", "Open boundaries"): which edge ends lie on the open loops the extraction
//! found (`BuildingSkeleton::open_loops`), and per such end and face of its edge the way
//! round the boundary inside that face to the next open end. Below `builder`, which keeps
//! it for the sweeps and the face interiors.

use std::collections::BTreeMap;

use glam::DVec3;

use crate::geom::DetMath;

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
                .flat_map(|(l, ring)| ring.points.iter().enumerate().map(move |(i, q)| (l, i, *q)))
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
        let cos_merge = crate::skeleton::extract::DEFAULT_MERGE_ANGLE_DEG
            .to_radians()
            .dcos();
        let mut next = BTreeMap::new();
        let mut tees = BTreeMap::new();
        for (&(ei, k), &(l, i)) in &places {
            let e = &b.edges[ei as usize];
            let ring = &b.open_loops[l];
            let m = ring.points.len();
            let p = ring.points[i];
            let (ahead, behind) = (ring.points[(i + 1) % m], ring.points[(i + m - 1) % m]);
            // The faces of the loop's two edges at the end: the one leaving it and the one
            // arriving.
            let (f_ahead, f_behind) = (ring.faces[i], ring.faces[(i + m - 1) % m]);
            // A "T": the loop's edge in one of the edge's faces runs on along the edge's
            // own line beyond the end (within the angle inside which the extraction reads
            // two segments as one straight piece, §9.1 Fig. 9.5): that face goes on past
            // the end, the other stops there.
            let t = out_of(e, k);
            let along = |q: DVec3| (q - p).normalize_or_zero().dot(t) >= cos_merge;
            let tee = [(ahead, f_ahead), (behind, f_behind)]
                .into_iter()
                .find(|&(q, f)| along(q) && e.faces.contains(&f))
                .map(|(_, f)| {
                    (
                        if e.faces[0] == f {
                            e.faces[1]
                        } else {
                            e.faces[0]
                        },
                        f,
                    )
                });
            if let Some(faces) = tee {
                tees.insert((ei, k), faces);
            }
            for &f in &e.faces {
                // Another edge of the face ending at the same vertex: the face's outline
                // turns there from one edge to the other and its way is empty.
                let here = at_vertex.get(&(l, i)).map(Vec::as_slice).unwrap_or(&[]);
                if let Some(&other) = here
                    .iter()
                    .find(|&&x| x != (ei, k) && b.edges[x.0 as usize].faces.contains(&f))
                {
                    next.insert(((ei, k), f), Ok((other, Vec::new())));
                    continue;
                }
                // The loop leaves the end in face f along the loop edge that bounds f.
                let forward = match (f_ahead == f, f_behind == f) {
                    (true, false) => true,
                    (false, true) => false,
                    _ => {
                        next.insert(((ei, k), f), Err(format!("the open boundary at its end does not run into face {f} on one side: the face's way along it is unknown")));
                        continue;
                    }
                };
                let mut path = Vec::new();
                let mut j = i;
                let found = loop {
                    // The loop edge to the next vertex must still bound face f.
                    let face = if forward {
                        ring.faces[j]
                    } else {
                        ring.faces[(j + m - 1) % m]
                    };
                    if face != f {
                        break None;
                    }
                    j = if forward {
                        (j + 1) % m
                    } else {
                        (j + m - 1) % m
                    };
                    if j == i {
                        break None;
                    }
                    path.push(ring.points[j]);
                    let ends = at_vertex.get(&(l, j)).map(Vec::as_slice).unwrap_or(&[]);
                    if let Some(&other) = ends
                        .iter()
                        .find(|&&(x, _)| b.edges[x as usize].faces.contains(&f))
                    {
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
