//! The cap (Fig. 9.28, §8.1 end): what the contraction leaves open — every face's last
//! section and the seam segments between mismatched joint ends — is found topologically
//! (a boundary loop of the assembled strips that is not the outer boundary) and closed.
//!
//! `extend` (default): a planar opening is closed by one planar polygon. Otherwise the cap
//! is a fan from the point where the planes of the pieces around the opening meet (least
//! squares, regularised toward the opening's centroid): each cap triangle over an opening
//! edge then lies in the plane of the piece beyond that edge whenever those planes share
//! a point, i.e. the remaining features are *extended* until they close the corner (our
//! reading of "the higher feature was extended to cap", §9.3.1). Coplanar neighbouring cap
//! triangles form one piece.
//! `fan`: planar triangles from the centroid of the opening.

use crate::geom::DetMath;
use std::collections::{BTreeMap, BTreeSet};

use glam::{DMat3, DVec3};

use super::boundary::distance_to_loop;
use super::topology::{edge_uses, uses_of};
use super::{weld_tolerance, Mesh, MeshPiece, SolutionError};
use crate::config::CapStyle;
use crate::geom::triangulate::{newell_normal, triangulate_polygon};
use crate::skeleton::CornerSkeleton;
use crate::steplog::PieceKind;

/// Close what the contraction left open. The boundary edges of the assembled strips
/// are either *outer* (between two boundary vertices that follow each other along the
/// expected boundary `outer`) or *inner* (the last sections and the seam pieces between
/// mismatched joint ends). Where the outer curve is not covered by a mesh edge (a *gap*:
/// a seam segment at s = d beyond the strip of the face whose joint point lies nearer
/// the top), the gap's edge joins the inner chains; the closed loops of inner and gap
/// edges are the openings, each closed by the cap. The gap edges then become outer
/// boundary edges of cap triangles.
pub(crate) fn close_openings(
    mesh: &mut Mesh,
    outer: &[DVec3],
    skeleton: &CornerSkeleton,
    style: CapStyle,
    step: u32,
) -> Result<(), SolutionError> {
    let tol = weld_tolerance(mesh.size_about(skeleton.top));
    let on_outer = 100.0 * tol;
    let boundary: Vec<(u32, u32)> = boundary_edges(&mesh.triangles);
    if boundary.is_empty() || outer.len() < 2 {
        return Ok(());
    }
    // the ring: boundary vertices on the outer curve, sorted by arc length along it
    let mut on_ring: BTreeSet<u32> = BTreeSet::new();
    for &(a, b) in &boundary {
        for v in [a, b] {
            if distance_to_loop(mesh.positions[v as usize], outer) <= on_outer {
                on_ring.insert(v);
            }
        }
    }
    // expected points that no boundary edge passes through are added as vertices
    for &e in outer {
        let covered = boundary.iter().any(|&(a, b)| {
            segment_distance(e, mesh.positions[a as usize], mesh.positions[b as usize]) <= on_outer
        });
        if !covered {
            mesh.positions.push(e);
            on_ring.insert((mesh.positions.len() - 1) as u32);
        }
    }
    let mut ring: Vec<(f64, u32)> = on_ring
        .iter()
        .map(|&v| (arc_parameter(mesh.positions[v as usize], outer), v))
        .collect();
    ring.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let directed: BTreeSet<(u32, u32)> = boundary.iter().copied().collect();
    let r = ring.len();
    let (mut forward, mut backward) = (0usize, 0usize);
    let mut outer_edges: BTreeSet<(u32, u32)> = BTreeSet::new();
    let mut gaps: Vec<(u32, u32)> = Vec::new();
    for k in 0..r {
        let (u, v) = (ring[k].1, ring[(k + 1) % r].1);
        if u == v {
            continue;
        }
        if directed.contains(&(u, v)) {
            forward += 1;
            outer_edges.insert((u, v));
        } else if directed.contains(&(v, u)) {
            backward += 1;
            outer_edges.insert((v, u));
        } else {
            gaps.push((u, v));
        }
    }
    // a gap edge runs against the outer boundary's direction (as an opening's edge does)
    let gap_edges: Vec<(u32, u32)> = gaps
        .iter()
        .map(|&(u, v)| if forward >= backward { (v, u) } else { (u, v) })
        .collect();
    let mut next: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for &(a, b) in boundary
        .iter()
        .filter(|e| !outer_edges.contains(e))
        .chain(gap_edges.iter())
    {
        next.entry(a).or_default().push(b);
    }
    let openings: Vec<Vec<u32>> = super::topology::chain_loops(next)
        .into_iter()
        .flat_map(split_at_pinches)
        .collect();
    for opening in openings {
        if opening.len() < 3 {
            return Err(SolutionError::Internal(format!(
                "an open chain of {} vertices is left after the contraction",
                opening.len()
            )));
        }
        // The cap runs against the opening's edges: reverse its direction.
        let polygon: Vec<u32> = opening.iter().rev().copied().collect();
        cap_opening(mesh, &polygon, style, step, tol);
    }
    super::assemble::compact(mesh);
    Ok(())
}

/// An opening that passes through one vertex twice (two openings touching at a point: the
/// strips around it meet there from four sides) is split there into its two loops, each
/// capped on its own; capped as one polygon its triangles met the pinch vertex from both
/// sides and used an edge there three or four times (random corners 1110, 1271, 1293).
fn split_at_pinches(opening: Vec<u32>) -> Vec<Vec<u32>> {
    let mut out = Vec::new();
    let mut todo = vec![opening];
    while let Some(lp) = todo.pop() {
        let mut first: BTreeMap<u32, usize> = BTreeMap::new();
        let pinch = lp
            .iter()
            .enumerate()
            .find_map(|(q, &v)| match first.get(&v) {
                Some(&p) => Some((p, q)),
                None => {
                    first.insert(v, q);
                    None
                }
            });
        match pinch {
            Some((p, q)) => {
                // v = lp[p] = lp[q]: the loop v … (before the second v), and v … (round to p)
                todo.push(lp[p..q].to_vec());
                let mut rest = lp[q..].to_vec();
                rest.extend_from_slice(&lp[..p]);
                todo.push(rest);
            }
            None => out.push(lp),
        }
    }
    out.reverse();
    out
}

/// Directed boundary edges (used by one triangle), in edge order.
fn boundary_edges(triangles: &[[u32; 3]]) -> Vec<(u32, u32)> {
    edge_uses(triangles)
        .values()
        .filter_map(|u| {
            if let [(a, b, _)] = u.as_slice() {
                Some((*a, *b))
            } else {
                None
            }
        })
        .collect()
}

fn segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let ab = b - a;
    let r = if ab.length_squared() > 0.0 {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * r - p).length()
}

/// Arc length along the closed polyline to the point of it nearest to `p` (first
/// nearest segment wins, so a polyline vertex gets its smaller parameter).
fn arc_parameter(p: DVec3, polyline: &[DVec3]) -> f64 {
    let m = polyline.len();
    let (mut best, mut best_d, mut along) = (0.0, f64::INFINITY, 0.0);
    for k in 0..m {
        let (a, b) = (polyline[k], polyline[(k + 1) % m]);
        let ab = b - a;
        let len = ab.length();
        let r = if len > 0.0 {
            ((p - a).dot(ab) / (len * len)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let d = (a + ab * r - p).length();
        if d < best_d {
            best_d = d;
            best = along + r * len;
        }
        along += len;
    }
    best
}

/// The ways of closing one opening, in the order they are tried.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Candidate {
    /// The opening is planar: one planar polygon.
    Planar,
    /// Fan from the meeting point of the bordering pieces' planes (the features extended).
    Extension,
    /// Fan from the opening's centroid.
    Centroid,
    /// The opening projected on its mean plane and ear-clipped (planar triangles).
    Projected,
    /// Fan from the opening's k-th vertex.
    FromVertex(usize),
    /// Ear clipping in 3d guided by the corner around it (`cap_ears`), the last resort.
    Ears,
}

/// Close one opening with the first candidate whose triangles close it (no hole left where
/// a fan's run could not be triangulated) and cross neither the corner nor each other; when
/// none is clean, the style's own choice stays (and the validator names the crossing).
fn cap_opening(mesh: &mut Mesh, polygon: &[u32], style: CapStyle, step: u32, tol: f64) {
    let mut order = match style {
        CapStyle::Extend => vec![
            Candidate::Planar,
            Candidate::Extension,
            Candidate::Centroid,
            Candidate::Projected,
        ],
        CapStyle::Fan => vec![Candidate::Centroid, Candidate::Projected],
    };
    order.extend((0..polygon.len()).map(Candidate::FromVertex));
    order.push(Candidate::Ears);
    let snapshot = (
        mesh.positions.len(),
        mesh.triangles.len(),
        mesh.pieces.len(),
    );
    let mut first_applied = None;
    for &candidate in &order {
        if !apply(mesh, polygon, candidate, step, tol) {
            continue;
        }
        first_applied.get_or_insert(candidate);
        if closes(mesh, polygon, snapshot.1)
            && !crosses(mesh, snapshot.1, tol)
            && !overuses_edges(mesh, snapshot.1)
        {
            return;
        }
        restore(mesh, snapshot);
    }
    if let Some(candidate) = first_applied {
        apply(mesh, polygon, candidate, step, tol);
    }
}

fn restore(mesh: &mut Mesh, (positions, triangles, pieces): (usize, usize, usize)) {
    mesh.positions.truncate(positions);
    mesh.triangles.truncate(triangles);
    mesh.triangle_piece.truncate(triangles);
    mesh.pieces.truncate(pieces);
}

/// Does a triangle from `first_new` on use an edge a third time, or in the direction a
/// neighbour already uses it (a cap folded back onto a strip)?
fn overuses_edges(mesh: &Mesh, first_new: usize) -> bool {
    let uses = uses_of(&mesh.triangles, new_edges(mesh, first_new));
    mesh.triangles[first_new..].iter().any(|tri| {
        (0..3).any(|k| {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            let list = &uses[&(a.min(b), a.max(b))];
            list.len() > 2 || (list.len() == 2 && list[0].0 == list[1].0)
        })
    })
}

/// The edge keys of the triangles from `first_new` on.
fn new_edges(mesh: &Mesh, first_new: usize) -> impl Iterator<Item = (u32, u32)> + '_ {
    mesh.triangles[first_new..].iter().flat_map(|tri| {
        (0..3).map(move |k| {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            (a.min(b), a.max(b))
        })
    })
}

/// Do the triangles from `first_new` on close the opening `polygon`: every opening edge
/// used by one of them, and every other edge they add shared by two triangles (no slit, no
/// hole left inside the cap)?
fn closes(mesh: &Mesh, polygon: &[u32], first_new: usize) -> bool {
    let m = polygon.len();
    let opening: BTreeSet<(u32, u32)> = (0..m)
        .map(|k| {
            let (a, b) = (polygon[k], polygon[(k + 1) % m]);
            (a.min(b), a.max(b))
        })
        .collect();
    let uses = uses_of(
        &mesh.triangles,
        new_edges(mesh, first_new).chain(opening.iter().copied()),
    );
    let new = |list: &[(u32, u32, u32)]| list.iter().any(|&(_, _, t)| t as usize >= first_new);
    opening
        .iter()
        .all(|key| uses.get(key).is_some_and(|list| new(list)))
        && mesh.triangles[first_new..].iter().all(|tri| {
            (0..3).all(|k| {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                let key = (a.min(b), a.max(b));
                opening.contains(&key) || uses[&key].len() == 2
            })
        })
}

/// Does a triangle from `first_new` on cross another triangle sharing no vertex with it?
fn crosses(mesh: &Mesh, first_new: usize, tol: f64) -> bool {
    let tri = |t: usize| mesh.triangles[t].map(|i| mesh.positions[i as usize]);
    (first_new..mesh.triangles.len()).any(|t| {
        let a = tri(t);
        let (lo, hi) = (a[0].min(a[1]).min(a[2]), a[0].max(a[1]).max(a[2]));
        (0..t).any(|u| {
            if mesh.triangles[u]
                .iter()
                .any(|i| mesh.triangles[t].contains(i))
            {
                return false;
            }
            let b = tri(u);
            let (blo, bhi) = (b[0].min(b[1]).min(b[2]), b[0].max(b[1]).max(b[2]));
            if lo.cmpgt(bhi + DVec3::splat(tol)).any() || blo.cmpgt(hi + DVec3::splat(tol)).any() {
                return false;
            }
            crate::geom::triangles_intersect(&a, &b, tol)
        })
    })
}

/// Add the candidate's triangles; false when it does not apply to this opening.
fn apply(mesh: &mut Mesh, polygon: &[u32], candidate: Candidate, step: u32, tol: f64) -> bool {
    let before = mesh.triangles.len();
    let pts: Vec<DVec3> = polygon
        .iter()
        .map(|&i| mesh.positions[i as usize])
        .collect();
    let centroid = pts.iter().copied().sum::<DVec3>() / pts.len() as f64;
    let area_vector = newell_normal(&pts);
    match candidate {
        Candidate::Planar | Candidate::Projected => {
            if area_vector.length() == 0.0 {
                return false;
            }
            let normal = area_vector.normalize();
            let planar = pts.iter().all(|p| (p - centroid).dot(normal).abs() <= tol);
            if candidate == Candidate::Planar && !planar {
                return false;
            }
            let Ok(tris) = triangulate_polygon(&pts, normal, tol) else {
                return false;
            };
            let shared = planar.then(|| push_piece(mesh, normal, normal.dot(centroid), step));
            for [a, b, c] in tris {
                let tri = [polygon[a], polygon[b], polygon[c]];
                let piece = match shared {
                    Some(p) => p,
                    None => {
                        let [pa, pb, pc] = tri.map(|i| mesh.positions[i as usize]);
                        let n = (pb - pa).cross(pc - pa).normalize();
                        push_piece(mesh, n, n.dot(pa), step)
                    }
                };
                mesh.triangles.push(tri);
                mesh.triangle_piece.push(piece);
            }
        }
        Candidate::Extension => {
            let Some(apex) = extension_point(mesh, polygon, centroid) else {
                return false;
            };
            fan(mesh, polygon, apex, step, tol);
        }
        Candidate::Centroid => fan(mesh, polygon, centroid, step, tol),
        Candidate::FromVertex(k) => fan(mesh, polygon, pts[k], step, tol),
        Candidate::Ears => {
            if !super::cap_ears::clip_ears(mesh, polygon, step, tol) {
                return false;
            }
        }
    }
    mesh.triangles.len() > before
}

/// Least-squares meeting point of the planes of the pieces that border the opening,
/// regularised toward `centroid`; `None` when it lies far from the opening.
fn extension_point(mesh: &Mesh, polygon: &[u32], centroid: DVec3) -> Option<DVec3> {
    let uses = edge_uses(&mesh.triangles);
    let m = polygon.len();
    let mut pieces = BTreeSet::new();
    for k in 0..m {
        let (a, b) = (polygon[k], polygon[(k + 1) % m]);
        if let Some(list) = uses.get(&(a.min(b), a.max(b))) {
            for &(_, _, t) in list {
                pieces.insert(mesh.triangle_piece[t as usize]);
            }
        }
    }
    let mut a = DMat3::ZERO;
    let mut rhs = DVec3::ZERO;
    for &p in &pieces {
        let piece = &mesh.pieces[p as usize];
        let n = piece.normal;
        a += DMat3::from_cols(n * n.x, n * n.y, n * n.z);
        rhs += n * piece.offset;
    }
    // Planes that meet in one point: solve exactly. Planes sharing a line (or parallel):
    // regularise toward the centroid, which picks the point of the line nearest to it.
    let scale = (a.x_axis.x + a.y_axis.y + a.z_axis.z) / 3.0;
    let apex = if a.determinant().abs() > crate::tolerance::EXACT_RELATIVE * scale.dpowi(3) {
        a.inverse() * rhs
    } else {
        // iterated Tikhonov: each pass removes all but ~μ/λ of the error across the line,
        // so the apex lies on the planes' common line to rounding, not only to ~μ
        let mu = crate::tolerance::EXACT_RELATIVE * scale.max(1.0);
        let inv = (a + DMat3::from_diagonal(DVec3::splat(mu))).inverse();
        let mut x = centroid;
        for _ in 0..3 {
            x = inv * (rhs + x * mu);
        }
        x
    };
    let diameter = polygon
        .iter()
        .map(|&i| (mesh.positions[i as usize] - centroid).length())
        .fold(0.0, f64::max)
        * 2.0;
    (apex.is_finite() && (apex - centroid).length() <= diameter).then_some(apex)
}

fn push_piece(mesh: &mut Mesh, normal: DVec3, offset: f64, step: u32) -> u32 {
    mesh.pieces.push(MeshPiece {
        kind: PieceKind::Cap,
        owner_edge: None,
        face: None,
        step,
        feature: None,
        normal,
        offset,
    });
    (mesh.pieces.len() - 1) as u32
}

/// Planar pieces from `apex` over the opening edges. Consecutive edges whose triangles
/// with the apex are coplanar form one planar polygon (with the apex), and so do edges
/// whose line passes through the apex (a seam running into it): such a polygon is
/// triangulated (constrained Delaunay) on its own vertices, so vertices on the apex's lines
/// stay corners (no T-junction). When every edge lies in one plane the apex is inside: a plain fan.
fn fan(mesh: &mut Mesh, polygon: &[u32], apex: DVec3, step: u32, tol: f64) {
    let m = polygon.len();
    let apex_index = match polygon
        .iter()
        .position(|&i| crate::tolerance::same_point(mesh.positions[i as usize], apex, tol))
    {
        Some(k) => polygon[k],
        None => {
            mesh.positions.push(apex);
            (mesh.positions.len() - 1) as u32
        }
    };
    let planes: Vec<Option<(DVec3, f64)>> = (0..m)
        .map(|k| {
            let (a, b) = (polygon[k], polygon[(k + 1) % m]);
            if a == apex_index || b == apex_index {
                return None;
            }
            let [pa, pb, pc] = [a, b, apex_index].map(|i| mesh.positions[i as usize]);
            let cross = (pb - pa).cross(pc - pa);
            let longest = (pb - pa).length().max((pc - pa).length());
            // On the edge's line within ten tolerances (the building's edge weld): the apex
            // is met from the bordering pieces' planes, each true to the tolerance, so
            // where it should lie on an edge's line it misses it by a few; a triangle that
            // thin is a sliver to the building's larger tolerance.
            (cross.length() > 10.0 * tol * longest).then(|| {
                let n = cross.normalize();
                (n, n.dot(pa))
            })
        })
        .collect();
    let same = |p: (DVec3, f64), q: (DVec3, f64)| {
        crate::tolerance::same_normal(p.0, q.0) && (p.1 - q.1).abs() <= tol
    };
    let defined: Vec<usize> = (0..m).filter(|&k| planes[k].is_some()).collect();
    let Some(&first_defined) = defined.first() else {
        return;
    };
    // a run starts at a defined edge whose previous defined edge lies in another plane
    let start = defined.iter().copied().find(|&k| {
        let prev = defined
            .iter()
            .rev()
            .copied()
            .find(|&j| j < k)
            .or(defined.last().copied())
            .unwrap_or(k);
        match (planes[prev], planes[k]) {
            (Some(p), Some(q)) => !same(p, q),
            _ => false,
        }
    });
    let Some(start) = start else {
        // one plane all round: the apex is inside, a plain fan
        let (n, d) = planes[first_defined].unwrap_or((DVec3::Z, 0.0));
        let piece = push_piece(mesh, n, d, step);
        for k in defined {
            mesh.triangles
                .push([polygon[k], polygon[(k + 1) % m], apex_index]);
            mesh.triangle_piece.push(piece);
        }
        return;
    };
    // An edge on a line through the apex (a seam running into it) joins the run on its
    // open side: the run before it when it runs toward the apex, the run after it when
    // it runs away (then the other side is already covered by the strip beyond it).
    let toward = |k: usize| {
        let (a, b) = (polygon[k], polygon[(k + 1) % m]);
        if b == apex_index || a == apex_index {
            return b == apex_index;
        }
        (mesh.positions[b as usize] - apex).length() < (mesh.positions[a as usize] - apex).length()
    };
    let mut runs: Vec<((DVec3, f64), Vec<usize>)> = Vec::new();
    let mut pending: Vec<usize> = Vec::new();
    for j in 0..m {
        let k = (start + j) % m;
        match planes[k] {
            Some(p) => match runs.last_mut() {
                Some((q, edges)) if same(p, *q) => {
                    edges.append(&mut pending);
                    edges.push(k);
                }
                _ => {
                    let mut edges = std::mem::take(&mut pending);
                    edges.push(k);
                    runs.push((p, edges));
                }
            },
            None => match runs.last_mut() {
                Some((_, edges)) if pending.is_empty() && toward(k) => edges.push(k),
                _ => pending.push(k),
            },
        }
    }
    if let Some((_, edges)) = runs.first_mut() {
        pending.append(edges);
        *edges = pending;
    }
    for ((n, d), edges) in runs {
        let mut ring: Vec<u32> = vec![polygon[edges[0]]];
        ring.extend(edges.iter().map(|&k| polygon[(k + 1) % m]));
        ring.push(apex_index);
        ring.dedup();
        while ring.len() > 1 && ring.first() == ring.last() {
            ring.pop();
        }
        let pts: Vec<DVec3> = ring.iter().map(|&i| mesh.positions[i as usize]).collect();
        let piece = push_piece(mesh, n, d, step);
        // The run's ring by constrained Delaunay (as the pieces, `assemble`): the apex may
        // lie on the ring's first or last edge to a few tolerances (on the seam between two
        // runs' planes), where ear clipping cuts the ear at the apex — a sliver no larger
        // tolerance (a building's) accepts — and Delaunay takes the diagonal from the apex.
        // Ear clipping where spade refuses the ring.
        let tris = super::cdt::triangulate_region(&pts, n, &[(0..pts.len()).collect()])
            .or_else(|_| triangulate_polygon(&pts, n, tol))
            .unwrap_or_default();
        for [a, b, c] in tris {
            mesh.triangles.push([ring[a], ring[b], ring[c]]);
            mesh.triangle_piece.push(piece);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pinched_opening_splits_into_its_loops() {
        // 1 → 2 → 3 → 1 → 4 → 5 → (1): two triangles touching at vertex 1
        let loops = split_at_pinches(vec![1, 2, 3, 1, 4, 5]);
        assert_eq!(loops, vec![vec![1, 2, 3], vec![1, 4, 5]]);
        // pinched twice: three loops, every vertex once in each
        let loops = split_at_pinches(vec![0, 1, 2, 0, 3, 4, 0, 5, 6]);
        assert_eq!(loops.len(), 3);
        for l in &loops {
            let mut v = l.clone();
            v.sort_unstable();
            v.dedup();
            assert_eq!(v.len(), l.len(), "{l:?}");
            assert_eq!(l.len(), 3, "{l:?}");
        }
        // a simple loop stays as it is
        assert_eq!(split_at_pinches(vec![7, 8, 9, 10]), vec![vec![7, 8, 9, 10]]);
    }

    #[test]
    fn a_cap_that_leaves_a_run_open_does_not_close() {
        // a square opening 0-1-2-3 (a mesh of nothing else), one triangle of two added
        let mut mesh = Mesh {
            positions: vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y],
            ..Default::default()
        };
        mesh.triangles.push([0, 1, 2]);
        assert!(!closes(&mesh, &[0, 1, 2, 3], 0), "edges 2-3, 3-0 open");
        mesh.triangles.push([0, 2, 3]);
        assert!(closes(&mesh, &[0, 1, 2, 3], 0));
    }

    /// The smallest height of the mesh's triangles over their longest sides.
    fn thinnest(mesh: &Mesh) -> f64 {
        mesh.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                let longest = (b - a).length().max((c - b).length()).max((a - c).length());
                (b - a).cross(c - a).length() / longest
            })
            .fold(f64::INFINITY, f64::min)
    }

    #[test]
    fn an_apex_a_few_tolerances_off_the_crease_of_two_runs_leaves_no_sliver() {
        // The opening B → C → A → P: B, C, A on the floor, P over the middle of A–B, so
        // two runs meet on the line A–B (the floor's and the wall's), and the apex lies on
        // it but for 3 tolerances (planes met to their accuracy). The floor's run A, M, B, C
        // must not be cut at M (the ear B, A, M: 3·10⁻⁸ high).
        let tol = 1e-8;
        let (a, b) = (DVec3::ZERO, DVec3::new(0.05, 0.0, 0.0));
        let c = DVec3::new(0.035, -0.04, 0.0);
        let p = DVec3::new(0.02, 0.0, 0.02);
        let apex = DVec3::new(0.02, 3.0 * tol, 0.0);
        let mut mesh = Mesh {
            positions: vec![b, c, a, p],
            ..Default::default()
        };
        fan(&mut mesh, &[0, 1, 2, 3], apex, 0, tol);
        assert!(closes(&mesh, &[0, 1, 2, 3], 0));
        assert!(
            thinnest(&mesh) > 10.0 * tol,
            "a sliver: {}",
            thinnest(&mesh)
        );
    }
}
