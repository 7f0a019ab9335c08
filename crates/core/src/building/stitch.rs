//! Edge sweeps and face interiors between the corner solutions, stitched into one mesh
//! (the building's third step). No new vertex is made: every strip and face polygon runs through
//! the corners' boundary vertices, so sharing vertices is by construction
//! (docs/ALGORITHM.md, "The building").

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;

use super::boundary::{open_index, End, OpenBoundary};
use super::builder::{Builder, Piece, PieceRole, Ring, Run};
use super::corners::SolvedCorner;
use crate::skeleton::extract::BuildingSkeleton;
use crate::solution::{Mesh, MeshPiece};

pub struct Stitched {
    pub mesh: Mesh,
    pub roles: Vec<PieceRole>,
    pub messages: Vec<String>,
    pub faceted: Vec<super::builder::Faceted>,
}

fn ring_of(corner: &SolvedCorner, offset: u32, tol: f64) -> Result<Ring, String> {
    let mesh = &corner.solved.mesh;
    let loops = crate::solution::topology::boundary_loops(&mesh.triangles);
    let [ring] = loops.as_slice() else {
        return Err(format!("{} boundary loops, expected 1", loops.len()));
    };
    let skeleton = &corner.solved.composition.skeleton;
    let find = |p: DVec3, ring: &[u32]| -> Option<usize> {
        ring.iter()
            .position(|&v| (mesh.positions[v as usize] - p).length() <= 100.0 * tol)
    };
    let mut ring = ring.clone();
    let mut faces = corner.solved.log.initial.clone();
    faces.sort_by_key(|c| c.face);
    // Expected order runs face 0, face 1, face 2, … each left to right: follow the ring
    // that way (the first points of three faces decide; a face may hold most of the ring).
    let firsts: Vec<usize> = faces
        .iter()
        .take(3)
        .map(|c| {
            let frame = skeleton.face_frame(c.face as usize);
            c.vertices
                .first()
                .and_then(|v| find(frame.point(c.s, *v), &ring))
        })
        .collect::<Option<Vec<_>>>()
        .ok_or("a face's joint point is not on the boundary")?;
    let m = ring.len();
    if let [p0, p1, p2] = firsts[..] {
        if (p1 + m - p0) % m > (p2 + m - p0) % m {
            ring.reverse();
        }
    } else {
        return Err("fewer than three faces".into());
    }
    let m = ring.len();
    let mut is_key = vec![false; m];
    let mut runs = Vec::new();
    let mut order = Vec::new();
    for c in &faces {
        let frame = skeleton.face_frame(c.face as usize);
        let mut pos = Vec::new();
        for v in &c.vertices {
            let k = find(frame.point(c.s, *v), &ring).ok_or(format!(
                "face {}: a section vertex is not on the boundary",
                c.face
            ))?;
            is_key[k] = true;
            pos.push(k);
            order.push(k);
        }
        let at = |(k0, k1, h): Piece| (pos[k0], pos[k1], h);
        runs.push(plain_run(c, skeleton.n(), tol).map(|r| Run {
            left: at(r.left),
            right: at(r.right),
        }));
    }
    // A slightly irregular corner's boundary can step back 10⁻⁶ m at a run's outer end:
    // a ring vertex that is no key point, next to the end inside the run. Left in the
    // run, the face's loop would turn back there (a spike: "not simple"); the run ends at
    // it instead, and the edge sweep's section starts there, where `sweep::units` takes
    // it into the end key point's unit and `sweep::cuts` gives it to the strip or the
    // face like any seam.
    let near = |a: usize, b: usize| {
        mesh.positions[ring[a] as usize].distance(mesh.positions[ring[b] as usize]) <= 100.0 * tol
    };
    for run in runs.iter_mut().flatten() {
        let single = run.single();
        let (mut a0, a1) = (run.left.0, run.left.1);
        let (b0, mut b1) = (run.right.0, run.right.1);
        loop {
            let next = (a0 + 1) % m;
            if next == a1 || is_key[next] || !near(a0, next) {
                break;
            }
            a0 = next;
        }
        loop {
            let prev = (b1 + m - 1) % m;
            if prev == b0 || prev == a0 || is_key[prev] || !near(b1, prev) {
                break;
            }
            b1 = prev;
        }
        if single {
            run.left = (a0, b1, run.left.2);
            run.right = run.left;
        } else {
            run.left.0 = a0;
            run.right.1 = b1;
        }
    }
    // Every section point in the expected order must follow the ring once round.
    let mut turn = 0;
    for w in order.windows(2) {
        if w[1] < w[0] {
            turn += 1;
        }
    }
    if turn > 1 {
        return Err("the section points do not follow the boundary in order".into());
    }
    Ok(Ring {
        ids: ring.iter().map(|v| v + offset).collect(),
        runs,
        is_key,
    })
}

/// The plain run of a face's section (see `Run`), found at the change of feature owner
/// from the left edge to the right edge. None when neither side has a horizontal free end
/// there (the join intersected them: no face interior can start there).
fn plain_run(c: &crate::feature::FeatureCollection, n: usize, tol: f64) -> Option<Run> {
    let v = &c.vertices;
    let nf = c.features.len();
    if v.len() != nf + 1 {
        return None;
    }
    let right_edge = (c.face as usize + 1) % n;
    let t = c
        .features
        .iter()
        .position(|f| f.owner_edge as usize == right_edge)
        .unwrap_or(nf);
    let flat = |k: usize| (v[k + 1].y - v[k].y).abs() <= tol && v[k + 1].x - v[k].x > tol;
    let piece = |k: usize| (k, k + 1, v[k].y);
    // The left edge's last flat feature before the owner change, the right edge's first
    // after it — past one step the join generated (a feature from no detail segment).
    let step = |k: usize| c.features[k].source.is_none() && !flat(k);
    let left = match t.checked_sub(1) {
        Some(a) if flat(a) => Some(a),
        Some(a) if a >= 1 && step(a) && flat(a - 1) => Some(a - 1),
        _ => None,
    };
    let right = match t {
        b if b < nf && flat(b) => Some(b),
        b if b + 1 < nf && step(b) && flat(b + 1) => Some(b + 1),
        _ => None,
    };
    match (left, right) {
        (Some(a), Some(b)) if b == a + 1 && (v[a].y - v[b].y).abs() <= tol => Some(Run {
            left: (a, b + 1, v[a].y),
            right: (a, b + 1, v[a].y),
        }),
        (Some(a), Some(b)) if b == a + 2 && step(a + 1) => Some(Run {
            left: piece(a),
            right: piece(b),
        }),
        // Both flat but no step of the join between them: one belongs to the detail
        // proper; the longer one is taken (the free ends are drawn long).
        (Some(a), Some(b)) => {
            let k = if v[a + 1].x - v[a].x >= v[b + 1].x - v[b].x {
                a
            } else {
                b
            };
            Some(Run {
                left: piece(k),
                right: piece(k),
            })
        }
        // Merged free ends are one feature with the longer one's owner: it serves both.
        (Some(k), None) | (None, Some(k)) => Some(Run {
            left: piece(k),
            right: piece(k),
        }),
        (None, None) => None,
    }
}

/// The plane at a one-corner edge's open end read from the faces' other open edges (the
/// rule before the open loops, kept where a loop does not say which way it runs into a
/// face: a face going on past the end along the edge's own line, a "T" in the boundary):
/// in each of the edge's two faces the boundary runs from its end to the end of the face's
/// only other edge that ends open, and the plane through the three is the missing wall's.
fn plane_by_faces(b: &BuildingSkeleton, ei: usize, tol: f64) -> Result<(DVec3, DVec3), String> {
    let e = &b.edges[ei];
    let end = super::builder::open_end(e).ok_or("no open end")?;
    let neighbours: Vec<Result<DVec3, String>> = e
        .faces
        .iter()
        .map(|&f| {
            let others: Vec<DVec3> = b
                .edges
                .iter()
                .enumerate()
                .filter(|(k, x)| *k != ei && x.faces.contains(&f))
                .filter_map(|(_, x)| super::builder::open_end(x))
                .collect();
            match others[..] {
                [p] => Ok(p),
                _ => Err(format!("face {f} has {} other edges ending open: the open boundary's plane at this end is unknown; not swept (not implemented yet)", others.len())),
            }
        })
        .collect();
    match (&neighbours[0], &neighbours[1]) {
        (Ok(p), Ok(q)) => {
            let n = (*p - end).cross(*q - end);
            if n.length() <= 10.0 * tol * (*p - end).length().max((*q - end).length()) {
                Err("the open boundary's next ends on either side lie on a line with this one: its plane is unknown; not swept (not implemented yet)".to_string())
            } else {
                Ok((end, n.normalize()))
            }
        }
        (Err(m), _) | (_, Err(m)) => Err(m.clone()),
    }
}

/// The plane of the open boundary at each open end (docs/ALGORITHM.md, "Real buildings",
/// "Open boundaries"). In each of the edge's two faces the boundary leaves the end along
/// a line (the face's plane meets the missing wall's); the plane through the end and
/// the farthest boundary point of each face still on that line (up to the next open end
/// of the face, within the extraction's collinearity) is the missing wall's plane.
/// Measured at each end alone, so a house whose walls on both sides were left out gets
/// each wall's plane.
fn open_planes(
    b: &BuildingSkeleton,
    boundary: &OpenBoundary,
    tol: f64,
) -> BTreeMap<End, Result<(DVec3, DVec3), String>> {
    let line_tol = crate::skeleton::extract::DEFAULT_COLLINEAR_FACTOR * b.tolerance;
    let mut out = BTreeMap::new();
    for (ei, e) in b.edges.iter().enumerate() {
        for (k, end) in [(0u8, e.start), (1u8, e.end)] {
            if e.corners[k as usize].is_some() {
                continue;
            }
            let key = (ei as u32, k);
            let read = e
                .faces
                .iter()
                .all(|&f| matches!(boundary.next.get(&(key, f)), Some(Ok(_))));
            if !read {
                let fallback = if open_index(e).is_some() {
                    plane_by_faces(b, ei, tol)
                } else {
                    Err(
                        "its open end's way along the open boundary is unknown: not swept"
                            .to_string(),
                    )
                };
                out.insert(key, fallback);
                continue;
            }
            let far = |f: u32| -> Result<DVec3, String> {
                let (other, path) = boundary.next[&(key, f)]
                    .as_ref()
                    .map_err(|m| format!("{m}: not swept"))?;
                let o = &b.edges[other.0 as usize];
                let mut last = if other.1 == 0 { o.start } else { o.end };
                // The face's next edge ends at the same vertex (its outline turns there
                // from this edge to that one): the boundary runs on along that edge.
                if path.is_empty() && last.distance(end) <= b.tolerance {
                    last = if other.1 == 0 { o.end } else { o.start };
                }
                let mut pts: Vec<DVec3> = path.clone();
                pts.push(last);
                // The farthest point such that every point before it lies on the line to it.
                let mut best = pts[0];
                for (j, q) in pts.iter().enumerate() {
                    let u = (*q - end).normalize_or_zero();
                    if pts[..j]
                        .iter()
                        .all(|x| (*x - end).cross(u).length() <= line_tol)
                    {
                        best = *q;
                    } else {
                        break;
                    }
                }
                Ok(best)
            };
            if let Some(&(stops, goes_on)) = boundary.tees.get(&key) {
                // A "T": the face that goes on does so along the edge's line, so its way
                // says nothing of the cut. The detail is cut along the line where the
                // other face stops, square to the face that goes on (through that line
                // and the direction in it normal to the edge).
                let t = super::boundary::out_of(e, k);
                let n_on = b.faces[goes_on as usize].normal.normalize_or_zero();
                let plane = far(stops).and_then(|p| {
                    let n = (p - end).cross(t.cross(n_on));
                    if n.length() <= 10.0 * tol * (p - end).length() {
                        Err("the face that stops at this end does so along the edge: the cut's plane is unknown; not swept (not implemented yet)".to_string())
                    } else {
                        Ok((end, n.normalize()))
                    }
                });
                out.insert(key, plane);
                continue;
            }
            let plane = match (far(e.faces[0]), far(e.faces[1])) {
                (Ok(p), Ok(q)) => {
                    let n = (p - end).cross(q - end);
                    if n.length() <= 10.0 * tol * (p - end).length().max((q - end).length()) {
                        Err("the open boundary's next points on either side lie on a line with this end: its plane is unknown; not swept (not implemented yet)".to_string())
                    } else {
                        Ok((end, n.normalize()))
                    }
                }
                (Err(m), _) | (_, Err(m)) => Err(m),
            };
            out.insert(key, plane);
        }
    }
    out
}

/// Put the corner meshes together and span the edge sweeps and face interiors between them.
pub fn stitch(
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    assign: &[super::config::EdgeAssign],
    params: &crate::config::Params,
) -> Stitched {
    let tol = crate::tolerance::weld_tolerance(b.size);
    let mut builder = Builder {
        mesh: Mesh::default(),
        roles: Vec::new(),
        corner_boundary: BTreeSet::new(),
        tol,
        t: params.t,
        mitres: BTreeMap::new(),
        seams: BTreeMap::new(),
        open: BTreeMap::new(),
        open_ends: BTreeMap::new(),
        free_heights: BTreeMap::new(),
        past: BTreeMap::new(),
        tee_points: BTreeMap::new(),
        free_inner: BTreeMap::new(),
        field_steps: BTreeMap::new(),
        open_dirs: BTreeMap::new(),
        boundary: OpenBoundary::new(b),
        bends: BTreeSet::new(),
        warps: b
            .faces
            .iter()
            .map(|f| {
                f.planar.then_some(super::builder::Warp {
                    normal: f.normal,
                    offset: f.offset,
                    unevenness: f.unevenness,
                })
            })
            .collect(),
        faceted: Vec::new(),
    };
    builder.open = open_planes(b, &builder.boundary, tol);
    let mut messages = Vec::new();
    let mut rings: Vec<Option<Ring>> = Vec::new();
    for c in corners {
        let offset = builder.mesh.positions.len() as u32;
        let m = &c.solved.mesh;
        let piece0 = builder.mesh.pieces.len() as u32;
        builder.mesh.positions.extend(m.positions.iter().copied());
        // In the building mesh a piece's owner edge and face are the building's (the
        // corner's normalised indices mapped through its tables), as for the edge sweeps
        // and face interiors: the exports group by them (io::ifc_groups).
        builder.mesh.pieces.extend(m.pieces.iter().map(|p| {
            MeshPiece {
                owner_edge: p.owner_edge.and_then(|k| c.edges.get(k as usize).copied()),
                face: p
                    .face
                    .and_then(|f| c.faces.get(f as usize).copied().flatten()),
                ..p.clone()
            }
        }));
        builder.roles.extend(
            m.pieces
                .iter()
                .map(|_| PieceRole::Corner { corner: c.corner }),
        );
        builder
            .mesh
            .triangles
            .extend(m.triangles.iter().map(|t| t.map(|v| v + offset)));
        builder
            .mesh
            .triangle_piece
            .extend(m.triangle_piece.iter().map(|p| p + piece0));
        for uses in crate::solution::topology::edge_uses(&m.triangles).values() {
            if let [(u, v, _)] = uses.as_slice() {
                builder.corner_boundary.insert((u + offset, v + offset));
            }
        }
        match ring_of(
            c,
            offset,
            crate::tolerance::weld_tolerance(m.size_about(c.solved.composition.skeleton.top)),
        ) {
            Ok(r) => rings.push(Some(r)),
            Err(e) => {
                messages.push(format!(
                    "corner {}: its boundary cannot be followed: {e}",
                    c.corner
                ));
                rings.push(None);
            }
        }
    }
    let at = |corner: u32| corners.iter().position(|c| c.corner == corner);
    // The boundary's own planes (an edge swept past its corner's section moves its entry
    // to the sweep's end plane, one meeting another edge at a vertex of the boundary to
    // where the other's section ends; the cut below is by these).
    let planes = builder.open.clone();
    // Where a face's outline turns at the open boundary from one edge to another with no
    // corner there (an empty way), each edge is cut where the other's section ends in
    // that face, so the two details meet instead of crossing (docs/ALGORITHM.md, "Open
    // boundaries").
    let pinches: Vec<(End, u32, End)> = builder
        .boundary
        .next
        .iter()
        .filter_map(|(&(end, f), way)| match way {
            Ok((other, path)) if path.is_empty() => Some((end, f, *other)),
            _ => None,
        })
        .collect();
    for (end, f, other) in pinches {
        let e = &b.edges[end.0 as usize];
        let p = if end.1 == 0 { e.start } else { e.end };
        let Some(s) = super::sweep::section_end(
            &builder, b, corners, &rings, &at, assign, params, other.0, f,
        ) else {
            continue;
        };
        let o = &b.edges[other.0 as usize];
        let q = if other.1 == 0 { o.start } else { o.end };
        if !crate::tolerance::same_point(p, q, b.tolerance) {
            continue;
        }
        let t = super::boundary::out_of(o, other.1);
        let n = b.faces[f as usize].normal.normalize_or_zero();
        let r = s - p;
        let u = r - t * r.dot(t) - n * r.dot(n);
        if u.length() > 10.0 * tol {
            builder.open.insert(end, Ok((p + u, u.normalize())));
        }
    }
    for (ei, e) in b.edges.iter().enumerate() {
        let swept = if e.corners == [None, None] {
            super::sweep::free_sweep(&mut builder, b, ei as u32, assign.get(ei), params)
        } else {
            super::sweep::edge_sweep(&mut builder, b, corners, &rings, ei as u32, &at)
        };
        if let Err(m) = swept {
            messages.push(format!("edge {ei} ({}): {m}", e.ends_label()));
        }
    }
    builder.past = past_planes(&builder, b, corners, &planes, tol);
    for fi in 0..b.faces.len() {
        if let Err(m) =
            super::faces::face_interior(&mut builder, b, corners, &rings, fi as u32, &at)
        {
            messages.push(format!("face {fi}: {m}"));
        }
    }
    super::faces::meet_fields(&mut builder, b);
    // Ten times the tolerance: a noisy corner's micro-steps along an edge reach 5·10⁻⁷ m on
    // the 14 m box (docs/ALGORITHM.md, "The building"); no clean model has such pairs.
    super::weld::weld(&mut builder.mesh, 10.0 * tol);
    // Every corner with an edge ending open is cut by that end's plane, its model side
    // kept (the side of its top): a no-op unless the corner's d runs past the open end
    // (docs/ALGORITHM.md, "Corners past the open end").
    let mut clipped = 0;
    let mut made = BTreeMap::new();
    let mut stop_planes: Vec<(DVec3, DVec3)> = Vec::new();
    for (c, (ei, k), (point, normal), top) in open_ends(b, corners, &planes) {
        let (point, normal) = (&point, &normal);
        let side = (top - *point).dot(*normal);
        if !reaches_past(&builder, c.corner, (*point, *normal * side.signum()), tol) {
            continue;
        }
        if crate::tolerance::same_point(top, top - *normal * side, tol) {
            messages.push(format!(
                "edge {ei}: corner {} lies on the open boundary's plane: not cut",
                c.corner
            ));
            continue;
        }
        let inward = *normal * side.signum();
        let near = |p: u32| {
            builder
                .roles
                .get(p as usize)
                .is_some_and(|&r| super::clip::near_corner(c.corner, &c.edges, &c.faces, r))
        };
        // At a "T" the face that goes on does so past the plane: the corner's pieces
        // on the stopping face's side (its layer, the edge's own detail and sweep) are
        // cut by the plane; the rest (the going face's layer, the other edges' details
        // on it) only where they lie past the plane *and* past the stopping face's
        // plane, where the missing wall was (docs/ALGORITHM.md, "A corner past a T").
        if let Some(&(stops, goes_on)) = builder.boundary.tees.get(&(ei, k)) {
            // A corner's piece is on the stopping side when it lies in the stopping
            // face's layer, or belongs to the edge's own detail and not to the going
            // face's layer (the corner solution names each piece's face and edge).
            let of_stop: Vec<bool> = builder
                .roles
                .iter()
                .zip(&builder.mesh.pieces)
                .map(|(&r, mp)| match r {
                    PieceRole::Corner { corner } => {
                        corner == c.corner
                            && (mp.face == Some(stops)
                                || (mp.owner_edge == Some(ei) && mp.face != Some(goes_on)))
                    }
                    PieceRole::EdgeSweep { edge } => edge == ei,
                    PieceRole::FaceInterior { face } => face == stops,
                })
                .collect();
            let stop_side = |p: u32| near(p) && of_stop[p as usize];
            let before = builder.mesh.positions.len() as u32;
            clipped += super::clip::clip(
                &mut builder.mesh,
                &stop_side,
                *point,
                inward,
                10.0 * tol,
                &mut made,
            );
            // Its cut points are put on the going side's edges they lie on (the seam
            // between the edge's detail and the going face's layer).
            super::clip::split_made(&mut builder.mesh, before, 10.0 * tol);
            // The stopping face's plane, its normal into the model, through the
            // edge's end as the face's plane has it (`sweep::stop_plane`, as the tee
            // point was put on it).
            let (n_stop, end) = super::sweep::stop_plane(b, (ei, k), stops);
            // Two faces of one missing wall are one plane to the input's precision.
            let (end, n_stop) = super::clip::one_wall(&mut stop_planes, (end, n_stop), b.tolerance);
            let going_side = |p: u32| near(p) && !of_stop[p as usize];
            clipped += super::clip::clip_wedge(
                &mut builder.mesh,
                &going_side,
                (*point, inward),
                (end, -n_stop),
                10.0 * tol,
                &mut made,
            )
            .len();
            continue;
        }
        clipped += super::clip::clip(
            &mut builder.mesh,
            &near,
            *point,
            inward,
            // Closer than the weld's distance a vertex is on the plane (one point with
            // its cut for the building's weld), so no cut leaves a sliver by it.
            10.0 * tol,
            &mut made,
        );
    }
    let _ = clipped;
    // The cut leaves the vertices past the plane unused, and so does a face that was not
    // built after its edges' cut points were made (a tee point, a step's copies): they
    // are no part of the mesh (and would count in its Euler characteristic).
    crate::solution::compact(&mut builder.mesh);
    builder.refit_faceted();
    Stitched {
        mesh: builder.mesh,
        roles: builder.roles,
        messages,
        faceted: builder.faceted,
    }
}

/// Whether corner `corner`'s own pieces reach past the plane (`point`, `inward` normal to
/// the model's side) by more than ten tolerances. Only such a corner is cut at its open end
/// (docs/ALGORITHM.md, "Corners past the open end"): elsewhere its faces may rightly go on
/// past that end's plane (a "T": the side wall's layer round a party wall that stops
/// higher up).
fn reaches_past(builder: &Builder, corner: u32, (point, inward): (DVec3, DVec3), tol: f64) -> bool {
    builder
        .mesh
        .triangles
        .iter()
        .zip(&builder.mesh.triangle_piece)
        .filter(|(_, &p)| builder.roles[p as usize] == PieceRole::Corner { corner })
        .flat_map(|(t, _)| t.iter())
        .any(|&v| (builder.mesh.positions[v as usize] - point).dot(inward) < -10.0 * tol)
}

/// Per face, the planes (point, normal to the model's side) by which the cut at its
/// corners' open ends will take away whatever of its interior lies past them: the plane of
/// an open end whose corner reaches past it, for every face of that corner — at a "T" only
/// for the stopping face, the others losing only the wedge past both planes. A face
/// interior wholly past one of them (a party wall's strip 2 cm high whose edges' details
/// reach 13 cm down it: its loop runs from the boundary down to the details' ends and
/// crosses itself) is the cut's before it is built (`Builder::polygon_as`).
fn past_planes(
    builder: &Builder,
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    planes: &BTreeMap<End, Result<(DVec3, DVec3), String>>,
    tol: f64,
) -> BTreeMap<u32, Vec<(DVec3, DVec3)>> {
    let mut out: BTreeMap<u32, Vec<(DVec3, DVec3)>> = BTreeMap::new();
    for (c, end, (point, normal), top) in open_ends(b, corners, planes) {
        let inward = normal * (top - point).dot(normal).signum();
        if !reaches_past(builder, c.corner, (point, inward), tol) {
            continue;
        }
        let faces: Vec<u32> = match builder.boundary.tees.get(&end) {
            Some(&(stops, _)) => vec![stops],
            None => c.faces.iter().flatten().copied().collect(),
        };
        for f in faces {
            out.entry(f).or_default().push((point, inward));
        }
    }
    out
}

/// Every corner's edges that end open, with that end's plane (point, normal) and the
/// corner's top: where the cut at the open boundary may apply.
fn open_ends<'a>(
    b: &'a BuildingSkeleton,
    corners: &'a [SolvedCorner],
    planes: &'a BTreeMap<End, Result<(DVec3, DVec3), String>>,
) -> impl Iterator<Item = (&'a SolvedCorner, End, (DVec3, DVec3), DVec3)> + 'a {
    corners.iter().flat_map(move |c| {
        c.edges.iter().filter_map(move |&ei| {
            let k = open_index(&b.edges[ei as usize])?;
            let Some(Ok(plane)) = planes.get(&(ei, k)) else {
                return None;
            };
            Some((
                c,
                (ei, k),
                *plane,
                b.corners[c.corner as usize].skeleton.top,
            ))
        })
    })
}
