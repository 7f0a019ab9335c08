//! A plane cut of the building mesh near one corner (docs/ALGORITHM.md, "Open boundaries",
//! "Corners past the open end"): a corner a few centimetres from the model's open boundary
//! is solved at the d it needs, so its pieces, the sweeps of its edges and its faces'
//! interiors may reach past the missing wall's plane; everything of them on the far side
//! goes, the triangles that straddle the plane are split at it, and the cut edges are the
//! mesh's boundary there.

use std::collections::BTreeMap;

use glam::DVec3;

use super::builder::PieceRole;
use crate::solution::Mesh;

/// The cut points made so far, per mesh edge (its two vertices, the lower first): one per
/// plane that cut it (an edge crossing both planes of a wedge has two).
pub(super) type Made = BTreeMap<(u32, u32), Vec<u32>>;

/// Which side of the plane a vertex is on, within `tol` (the weld tolerance: a vertex that
/// close is on the plane and kept as it is).
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    Kept,
    On,
    Gone,
}

fn side(s: f64, tol: f64) -> Side {
    if crate::tolerance::same_point(DVec3::new(s, 0.0, 0.0), DVec3::ZERO, tol) {
        Side::On
    } else if s > 0.0 {
        Side::Kept
    } else {
        Side::Gone
    }
}

/// Cut the triangles of the pieces `cut` selects by the plane through `point` with unit
/// `normal` pointing to the model's side: triangles wholly past it go, triangles across it
/// keep their model side (one or two triangles, in the original winding), each cut edge's
/// new vertex shared by both triangles on that edge (`made`, kept across the cuts of one
/// mesh: a triangle cut by one corner's plane and its neighbour by another's). Returns how many triangles changed.
pub(super) fn clip(
    mesh: &mut Mesh,
    cut: &dyn Fn(u32) -> bool,
    point: DVec3,
    normal: DVec3,
    tol: f64,
    made: &mut Made,
) -> usize {
    let dist = |p: DVec3| (p - point).dot(normal);
    let mut triangles = Vec::with_capacity(mesh.triangles.len());
    let mut pieces = Vec::with_capacity(mesh.triangles.len());
    let mut changed = 0;
    let old_t = std::mem::take(&mut mesh.triangles);
    let old_p = std::mem::take(&mut mesh.triangle_piece);
    for (t, piece) in old_t.into_iter().zip(old_p) {
        let selected = cut(piece);
        let s = t.map(|v| dist(mesh.positions[v as usize]));
        let sides = s.map(|x| side(x, tol));
        if !selected || !sides.contains(&Side::Gone) {
            triangles.push(t);
            pieces.push(piece);
            continue;
        }
        changed += 1;
        if !sides.contains(&Side::Kept) {
            continue; // wholly past the plane (or on it): gone
        }
        // Sutherland–Hodgman on one triangle: its model side is a triangle or a quad.
        let mut poly: Vec<u32> = Vec::with_capacity(4);
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let (sa, sb) = (sides[k], sides[(k + 1) % 3]);
            if sa != Side::Gone && poly.last() != Some(&a) {
                poly.push(a);
            }
            let crosses = matches!(
                (sa, sb),
                (Side::Kept, Side::Gone) | (Side::Gone, Side::Kept)
            );
            if crosses {
                let (da, db) = (s[k], s[(k + 1) % 3]);
                let id = cut_point(mesh, (a, da), (b, db), &dist, normal, tol, made);
                if poly.last() != Some(&id) && poly.first() != Some(&id) {
                    poly.push(id);
                }
                continue;
            }
        }
        // The kept part is convex (a triangle less a triangle): a fan keeps the winding.
        // A quad is split by the diagonal whose thinner triangle is the less thin (a kept
        // vertex near the plane leaves a thin one on the other diagonal).
        let start = if poly.len() == 4 {
            let thinness = |t: [u32; 3]| {
                let [a, b, c] = t.map(|v| mesh.positions[v as usize]);
                let longest = a.distance(b).max(b.distance(c)).max(c.distance(a));
                (b - a).cross(c - a).length() / longest.max(f64::MIN_POSITIVE)
            };
            let worst = |k: usize| {
                let q = |i: usize| poly[(k + i) % 4];
                thinness([q(0), q(1), q(2)]).min(thinness([q(0), q(2), q(3)]))
            };
            if worst(1) > worst(0) {
                1
            } else {
                0
            }
        } else {
            0
        };
        let m = poly.len();
        for k in 1..m.saturating_sub(1) {
            triangles.push([
                poly[start],
                poly[(start + k) % m],
                poly[(start + k + 1) % m],
            ]);
            pieces.push(piece);
        }
    }
    mesh.triangles = triangles;
    mesh.triangle_piece = pieces;
    changed
}

/// The pieces near corner `corner` (its own, the sweeps of its edges, its faces'
/// interiors): the ones a plane at its open end may cut.
pub(super) fn near_corner(corner: u32, edges: &[u32], faces: &[Option<u32>], r: PieceRole) -> bool {
    match r {
        PieceRole::Corner { corner: c } => c == corner,
        PieceRole::EdgeSweep { edge } => edges.contains(&edge),
        PieceRole::FaceInterior { face } => faces.contains(&Some(face)),
    }
}

/// Cut the triangles of the pieces `cut` selects by a *wedge*: what lies past both planes
/// (`(point, normal)` each, the normals pointing to the kept side) goes, what lies on the
/// kept side of either stays. Used at a "T" end (docs/ALGORITHM.md, "Open boundaries",
/// "A corner past a T"): the going face's layer is kept above the stop (the first plane,
/// the cut along the stopping face's line) and, below it, on the model's side of the
/// missing wall (the second, the stopping face's own plane). A triangle the wedge reaches
/// is split by the first plane into its kept side and its far side, the far side cut by the
/// second plane; the points where the second plane crosses a first-plane cut inside a
/// triangle are put on every triangle edge they lie on (`split_at`), so no edge of the
/// mesh ends inside another. Returns the vertices made.
#[allow(clippy::too_many_arguments)]
pub(super) fn clip_wedge(
    mesh: &mut Mesh,
    cut: &dyn Fn(u32) -> bool,
    (p1, n1): (DVec3, DVec3),
    (p2, n2): (DVec3, DVec3),
    tol: f64,
    made: &mut Made,
) -> Vec<u32> {
    let first = mesh.positions.len() as u32;
    let d1 = |p: DVec3| (p - p1).dot(n1);
    let d2 = |p: DVec3| (p - p2).dot(n2);
    // The triangles cut besides the selected pieces: a cut that crosses an edge crosses
    // the triangle on its other side too, whatever piece it is of (a face's step strip
    // beside the going face's band, both a few 10⁻⁵ m past the stopping face's plane) —
    // cut on one side only, the mesh would tear along that edge (the one side's cut point
    // on the other's edge, edges used thrice). So the cut spreads across every edge it
    // crosses to the triangles the wedge reaches there, until none is left.
    let mut forced: std::collections::BTreeSet<[u32; 3]> = std::collections::BTreeSet::new();
    for _ in 0..=mesh.triangles.len() {
        let old_t = std::mem::take(&mut mesh.triangles);
        let old_p = std::mem::take(&mut mesh.triangle_piece);
        let mut triangles = Vec::with_capacity(old_t.len());
        let mut pieces = Vec::with_capacity(old_t.len());
        let mut crossed: std::collections::BTreeSet<(u32, u32)> = Default::default();
        let reached = |mesh: &Mesh, t: &[u32; 3]| {
            let pts = t.map(|v| mesh.positions[v as usize]);
            let gone =
                |d: &dyn Fn(DVec3) -> f64| pts.iter().any(|&p| side(d(p), tol) == Side::Gone);
            gone(&d1) && gone(&d2)
        };
        for (t, piece) in old_t.into_iter().zip(old_p) {
            let selected = cut(piece) || forced.contains(&t);
            if !selected || !reached(mesh, &t) {
                triangles.push(t);
                pieces.push(piece);
                continue;
            }
            // The far side of the first plane, then cut by the second.
            let far = half_poly(mesh, &t, &|p| -d1(p), -n1, tol, made);
            let kept_far = half_poly(mesh, &far, &d2, n2, tol, made);
            if kept_far == far {
                triangles.push(t);
                pieces.push(piece);
                continue;
            }
            crossed.extend(
                (0..3)
                    .map(|k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3])))
                    .filter(|key| {
                        made.get(key).into_iter().flatten().any(|&id| {
                            let p = mesh.positions[id as usize];
                            side(d1(p), tol) == Side::On || side(d2(p), tol) == Side::On
                        })
                    }),
            );
            let near = half_poly(mesh, &t, &d1, n1, tol, made);
            for poly in [near, kept_far] {
                for tri in fan(mesh, &poly) {
                    triangles.push(tri);
                    pieces.push(piece);
                }
            }
        }
        mesh.triangles = triangles;
        mesh.triangle_piece = pieces;
        let more: Vec<[u32; 3]> = mesh
            .triangles
            .iter()
            .zip(&mesh.triangle_piece)
            .filter(|(t, &p)| !cut(p) && !forced.contains(*t))
            .filter(|(t, _)| {
                (0..3).any(|k| {
                    crossed.contains(&(t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3])))
                })
            })
            .filter(|(t, _)| reached(mesh, t))
            .map(|(t, _)| *t)
            .collect();
        if more.is_empty() {
            break;
        }
        forced.extend(more);
    }
    split_made(mesh, first, tol)
}

/// The stopping face's plane of a wedge cut (`(point, normal)`), or the plane of an earlier
/// wedge cut of the building (`known`) that is the same wall to the input's precision:
/// parallel (`tolerance::same_normal`) and within `tol` (the extraction's weld tolerance)
/// of it. Two faces of one missing wall (a party wall's strips above two lower roofs, two
/// faces of the model fitted 1.3·10⁻⁴ m apart) were cut by their own planes: the second
/// cut, spreading across the edges it crossed, cut the first one's triangles again along
/// it and left slivers, edges used thrice and duplicate triangles there. The plane
/// returned is remembered in `known`.
pub(super) fn one_wall(
    known: &mut Vec<(DVec3, DVec3)>,
    (point, normal): (DVec3, DVec3),
    tol: f64,
) -> (DVec3, DVec3) {
    let plane = known
        .iter()
        .copied()
        .find(|&(p, n)| crate::tolerance::same_normal(n, normal) && (point - p).dot(n).abs() <= tol)
        .unwrap_or((point, normal));
    known.push(plane);
    plane
}

/// Put each vertex made since `first` and used by a triangle (a cut point of a triangle
/// left whole is not) on every triangle edge it lies inside (`split_at`). Returns them.
pub(super) fn split_made(mesh: &mut Mesh, first: u32, tol: f64) -> Vec<u32> {
    let used: std::collections::BTreeSet<u32> = mesh.triangles.iter().flatten().copied().collect();
    let new: Vec<u32> = (first..mesh.positions.len() as u32)
        .filter(|v| used.contains(v))
        .collect();
    split_at(mesh, &new, tol);
    new
}

/// The part of convex polygon `poly` on the kept side of a plane (Sutherland–Hodgman), each
/// cut edge's vertex shared through `made` (keyed by the edge's two vertices).
fn half_poly(
    mesh: &mut Mesh,
    poly: &[u32],
    d: &dyn Fn(DVec3) -> f64,
    normal: DVec3,
    tol: f64,
    made: &mut Made,
) -> Vec<u32> {
    let m = poly.len();
    let s: Vec<f64> = poly
        .iter()
        .map(|&v| d(mesh.positions[v as usize]))
        .collect();
    let sides: Vec<Side> = s.iter().map(|&x| side(x, tol)).collect();
    if !sides.contains(&Side::Kept) {
        return Vec::new(); // wholly past the plane or on it
    }
    let mut out = Vec::with_capacity(m + 1);
    for k in 0..m {
        let (a, b) = (poly[k], poly[(k + 1) % m]);
        let (sa, sb) = (sides[k], sides[(k + 1) % m]);
        if sa != Side::Gone && out.last() != Some(&a) {
            out.push(a);
        }
        if matches!(
            (sa, sb),
            (Side::Kept, Side::Gone) | (Side::Gone, Side::Kept)
        ) {
            let id = cut_point(mesh, (a, s[k]), (b, s[(k + 1) % m]), d, normal, tol, made);
            if out.last() != Some(&id) {
                out.push(id);
            }
        }
    }
    // A cut point that is an earlier vertex (one within the weld's distance) can close
    // the loop on its first vertex.
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

/// The vertex where the plane (`d` its signed distance, `normal` its unit normal) cuts the
/// mesh edge from `a` to `b` (`da`, `db`: their distances, on opposite sides). The same
/// cut of the same edge, by this plane or one within `tol` of it (another corner's cut by
/// the same missing wall), is the same vertex, so the two triangles on the edge stay
/// joined; so is a cut point within the weld's distance of one made before on the same
/// plane (the cuts of two edges leaving one vertex just past the plane, at a small angle
/// to each other and to the plane — a thin fan of a face along the missing wall's line —
/// fall within 10⁻⁷ m of each other: two points would leave a sliver between them and
/// the neighbouring triangles' edges crossing it, where the weld makes one point).
fn cut_point(
    mesh: &mut Mesh,
    (a, da): (u32, f64),
    (b, db): (u32, f64),
    d: &dyn Fn(DVec3) -> f64,
    normal: DVec3,
    tol: f64,
    made: &mut Made,
) -> u32 {
    let key = (a.min(b), a.max(b));
    let on = |mesh: &Mesh, id: u32| side(d(mesh.positions[id as usize]), tol) == Side::On;
    if let Some(&id) = made
        .get(&key)
        .into_iter()
        .flatten()
        .find(|&&id| on(mesh, id))
    {
        return id;
    }
    let (pa, pb) = (mesh.positions[a as usize], mesh.positions[b as usize]);
    let x = pa + (pb - pa) * (da / (da - db));
    // On the plane exactly (the line's point, then projected).
    let x = x - normal * d(x);
    let near = made.values().flatten().copied().find(|&id| {
        on(mesh, id) && crate::tolerance::same_point(mesh.positions[id as usize], x, tol)
    });
    let id = near.unwrap_or_else(|| {
        mesh.positions.push(x);
        mesh.positions.len() as u32 - 1
    });
    made.entry(key).or_default().push(id);
    id
}

/// Triangles of a convex polygon, in its winding, fanned from the vertex whose worst
/// triangle is the least thin (a vertex between two collinear neighbours, a cut point on
/// an edge, is never the fan's start when another will do).
fn fan(mesh: &Mesh, poly: &[u32]) -> Vec<[u32; 3]> {
    let m = poly.len();
    if m < 3 {
        return Vec::new();
    }
    let thinness = |t: [u32; 3]| {
        let [a, b, c] = t.map(|v| mesh.positions[v as usize]);
        let longest = a.distance(b).max(b.distance(c)).max(c.distance(a));
        (b - a).cross(c - a).length() / longest.max(f64::MIN_POSITIVE)
    };
    let tris = |s: usize| -> Vec<[u32; 3]> {
        (1..m - 1)
            .map(|k| [poly[s], poly[(s + k) % m], poly[(s + k + 1) % m]])
            .collect()
    };
    let worst = |s: usize| {
        tris(s)
            .into_iter()
            .map(thinness)
            .fold(f64::INFINITY, f64::min)
    };
    let best = (0..m)
        .max_by(|&a, &b| worst(a).total_cmp(&worst(b)))
        .unwrap_or(0);
    tris(best)
}

/// Put each vertex of `points` on every triangle edge whose inside it lies on (within
/// `tol`): the triangle is split in two there, so no edge of the mesh ends inside another.
pub(super) fn split_at(mesh: &mut Mesh, points: &[u32], tol: f64) {
    for &v in points {
        let x = mesh.positions[v as usize];
        let mut k = 0;
        while k < mesh.triangles.len() {
            let t = mesh.triangles[k];
            let mut split = None;
            for j in (0..3).filter(|_| !t.contains(&v)) {
                let (a, b) = (t[j], t[(j + 1) % 3]);
                let (pa, pb) = (mesh.positions[a as usize], mesh.positions[b as usize]);
                let ab = pb - pa;
                let u = (x - pa).dot(ab) / ab.length_squared().max(f64::MIN_POSITIVE);
                if u > 0.0
                    && u < 1.0
                    && crate::tolerance::same_point(pa + ab * u, x, tol)
                    && !crate::tolerance::same_point(pa, x, tol)
                    && !crate::tolerance::same_point(pb, x, tol)
                {
                    split = Some(j);
                }
            }
            if let Some(j) = split {
                let (a, b, c) = (t[j], t[(j + 1) % 3], t[(j + 2) % 3]);
                let piece = mesh.triangle_piece[k];
                mesh.triangles[k] = [a, v, c];
                mesh.triangles.push([v, b, c]);
                mesh.triangle_piece.push(piece);
                continue; // the same slot again: it may hold the point on another edge
            }
            k += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(positions: Vec<DVec3>, triangles: Vec<[u32; 3]>, pieces: Vec<u32>) -> Mesh {
        Mesh {
            positions,
            triangles,
            triangle_piece: pieces,
            ..Default::default()
        }
    }

    /// Every edge used at most twice, twice only in opposite directions.
    fn manifold(m: &Mesh) -> bool {
        let mut uses: BTreeMap<(u32, u32), Vec<bool>> = BTreeMap::new();
        for t in &m.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                uses.entry((a.min(b), a.max(b))).or_default().push(a < b);
            }
        }
        uses.values()
            .all(|u| u.len() == 1 || (u.len() == 2 && u[0] != u[1]))
    }

    fn thinnest(m: &Mesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|v| m.positions[v as usize]);
                let longest = a.distance(b).max(b.distance(c)).max(c.distance(a));
                (b - a).cross(c - a).length() / longest
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// A vertex just past the plane with two edges leaving it nearly in one direction (a
    /// thin fan along the missing wall's line): their cut points fall within the weld's
    /// distance of each other and are one vertex — two would leave a sliver between them.
    #[test]
    fn cut_points_within_the_weld_distance_are_one_vertex() {
        let tol = 1e-6;
        let b = DVec3::new(0.0, 0.0, -5e-6);
        let a1 = DVec3::new(10.0, 0.0, 1.0);
        let a2 = DVec3::new(10.0, 1e-3, 1.0);
        let a3 = DVec3::new(-10.0, 10.0, 1.0);
        let mut m = mesh(vec![b, a1, a2, a3], vec![[0, 1, 2], [0, 2, 3]], vec![0, 0]);
        let mut made = Made::new();
        clip(&mut m, &|_| true, DVec3::ZERO, DVec3::Z, tol, &mut made);
        assert!(manifold(&m));
        assert!(thinnest(&m) > tol, "a sliver is left: {}", thinnest(&m));
        // Three cut points would be made by a plain Sutherland–Hodgman: two of them are one.
        assert_eq!(m.positions.len(), 4 + 2, "{:?}", m.positions);
        assert!(m.triangles.iter().flatten().all(|&v| v != 0));
    }

    /// A face's plane parallel to an earlier cut's and within the input's precision of it
    /// is that wall; one farther off, or turned, is its own.
    #[test]
    fn two_faces_of_one_missing_wall_are_cut_by_one_plane() {
        let tol = 1e-3;
        let mut known = Vec::new();
        let first = (DVec3::new(0.0, 0.0, 4.0), DVec3::X);
        assert_eq!(one_wall(&mut known, first, tol), first);
        // 1.3·10⁻⁴ m off, elsewhere on the wall: the first plane.
        let near = (DVec3::new(1.3e-4, 6.0, 2.0), DVec3::X);
        assert_eq!(one_wall(&mut known, near, tol), first);
        // 1 cm off: another wall.
        let far = (DVec3::new(1e-2, 6.0, 2.0), DVec3::X);
        assert_eq!(one_wall(&mut known, far, tol), far);
        // Turned by about 1°: another wall.
        let turned = (
            DVec3::new(0.0, 6.0, 2.0),
            DVec3::new(1.0, 0.0175, 0.0).normalize(),
        );
        assert_eq!(one_wall(&mut known, turned, tol), turned);
    }

    /// A wedge cut of one piece that crosses the edge it shares with another piece's
    /// triangle cuts that triangle too: otherwise the mesh tears along the edge (the cut
    /// points of one side on the other's edge) and the other keeps what lies past both
    /// planes.
    #[test]
    fn a_wedge_cut_crosses_every_edge_it_cuts() {
        let tol = 1e-6;
        let p = DVec3::new(-1.0, 0.0, -1.0); // past both planes
        let q = DVec3::new(1.0, 0.0, 1.0);
        let s1 = DVec3::new(1.0, -1.0, -1.0);
        let s2 = DVec3::new(1.0, 1.0, -1.0);
        let mut m = mesh(vec![p, q, s1, s2], vec![[0, 1, 2], [1, 0, 3]], vec![0, 1]);
        let mut made = Made::new();
        // Only piece 0 is selected; piece 1 shares the edge p–q with it.
        clip_wedge(
            &mut m,
            &|piece| piece == 0,
            (DVec3::ZERO, DVec3::Z),
            (DVec3::ZERO, DVec3::X),
            tol,
            &mut made,
        );
        assert!(manifold(&m));
        let past_both = |v: u32| {
            let x = m.positions[v as usize];
            x.z < -tol && x.x < -tol
        };
        assert!(
            !m.triangles.iter().flatten().any(|&v| past_both(v)),
            "a triangle keeps a vertex past both planes: {:?}",
            m.triangles
        );
        // Both pieces keep their part outside the wedge.
        assert!(m.triangle_piece.contains(&0) && m.triangle_piece.contains(&1));
    }
}
