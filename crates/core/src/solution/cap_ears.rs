//! The last cap candidate (Fig. 9.28; `cap::cap_opening`): a triangulation of the opening in
//! 3d, guided by the corner around it. When no fan and no projection closes an opening
//! cleanly (an opening that winds round the top beyond base line length zero, or one whose
//! projection on its mean plane is not simple), the opening is triangulated with its own
//! vertices only, each triangle crossing no triangle of the corner and adding no diagonal
//! that is an edge of the mesh already. Among all such triangulations the one whose worst
//! triangle has the largest smallest angle is taken (the same quality rule as
//! `triangulate_polygon`), found by the interval recursion over the polygon's diagonals
//! (`best_triangulation`): it finds a clean triangulation whenever one exists, where cutting
//! the best ear first could end on a last ear that crosses a strip. Openings too large for
//! the cubic recursion are cut ear by ear. Each cap triangle is its own planar piece.

use glam::DVec3;

use super::topology::edge_uses;
use super::{Mesh, MeshPiece};
use crate::steplog::PieceKind;

fn smallest_angle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let angle = |p: DVec3, q: DVec3, r: DVec3| crate::geom::angle_between(q - p, r - p);
    angle(a, b, c).min(angle(b, c, a)).min(angle(c, a, b))
}

/// Does the triangle `t` (vertex indices) cross a mesh triangle sharing no vertex with it?
fn crosses_mesh(mesh: &Mesh, t: [u32; 3], tol: f64) -> bool {
    let a = t.map(|i| mesh.positions[i as usize]);
    let (lo, hi) = (a[0].min(a[1]).min(a[2]), a[0].max(a[1]).max(a[2]));
    mesh.triangles.iter().any(|u| {
        if u.iter().any(|i| t.contains(i)) {
            return false;
        }
        let b = u.map(|i| mesh.positions[i as usize]);
        let (blo, bhi) = (b[0].min(b[1]).min(b[2]), b[0].max(b[1]).max(b[2]));
        if lo.cmpgt(bhi + DVec3::splat(tol)).any() || blo.cmpgt(hi + DVec3::splat(tol)).any() {
            return false;
        }
        crate::geom::triangles_intersect(&a, &b, tol)
    })
}

/// Openings with more vertices than this are cut ear by ear (the recursion tests ~m³/6
/// triangles against the corner).
const MAX_RECURSION_VERTICES: usize = 96;

/// Fold-free triangulations tried before falling back to ear cutting: each fold found
/// bans one of its two triangles and asks the recursion again (`clip_ears`).
const MAX_FOLD_BANS: usize = 32;

/// Close `polygon` (opening vertices in the order whose edges the cap triangles use) by the
/// best clean triangulation; false (and the mesh unchanged) when there is none.
///
/// The recursion tests each triangle against the corner, not against its siblings: a
/// non-planar opening's best triangulation can fold onto itself (two of its triangles
/// cross). A fold-free triangulation lacks at least one of the two, so the search branches
/// on the fold: the recursion is asked again with the one or the other triangle banned,
/// fewest bans first (a long tongue of an opening down the wedge of a face that stopped
/// early, beside a neighbour's strip beyond zero, §7.3: its best triangulation fanned from
/// the tongue's foot up across the section that ends the neighbour's strip). Only when no
/// fold-free one is found within `MAX_FOLD_BANS` recursions is the opening cut ear by ear.
pub(super) fn clip_ears(mesh: &mut Mesh, polygon: &[u32], step: u32, tol: f64) -> bool {
    if polygon.len() > MAX_RECURSION_VERTICES {
        return cut_ears(mesh, polygon, step, tol);
    }
    let mut clean = Clean::new(mesh, polygon, tol);
    let mut queue: std::collections::VecDeque<Vec<[usize; 3]>> = vec![Vec::new()].into();
    let mut seen = std::collections::BTreeSet::new();
    let mut asked = 0;
    while let Some(banned) = queue.pop_front() {
        if asked == MAX_FOLD_BANS {
            break;
        }
        asked += 1;
        let Some(triangles) = best_triangulation(mesh, polygon, &mut clean, &banned) else {
            if banned.is_empty() {
                return false; // no clean triangulation at all: ear cutting finds none either
            }
            continue;
        };
        let Some((x, y)) = first_fold(mesh, polygon, &triangles, tol) else {
            for t in triangles {
                push_triangle(mesh, t.map(|k| polygon[k]), step);
            }
            return true;
        };
        for t in [x, y] {
            let mut more = banned.clone();
            more.push(t);
            more.sort_unstable();
            if seen.insert(more.clone()) {
                queue.push_back(more);
            }
        }
    }
    cut_ears(mesh, polygon, step, tol)
}

/// The first two triangles of a triangulation (polygon positions) that share no vertex
/// and cross each other.
fn first_fold(
    mesh: &Mesh,
    polygon: &[u32],
    triangles: &[[usize; 3]],
    tol: f64,
) -> Option<([usize; 3], [usize; 3])> {
    let corners = |t: &[usize; 3]| t.map(|k| mesh.positions[polygon[k] as usize]);
    triangles.iter().enumerate().find_map(|(x, t)| {
        let a = corners(t);
        triangles[..x]
            .iter()
            .find(|u| {
                !u.iter().any(|i| t.contains(i))
                    && crate::geom::triangles_intersect(&a, &corners(u), tol)
            })
            .map(|u| (*t, *u))
    })
}

/// The corner's triangles that can meet a cap triangle: every cap triangle lies in the
/// opening's bounding box, so only the triangles whose boxes reach into it are kept, with
/// their corners and boxes (the recursion tests each candidate triangle against them).
struct Near {
    triangles: Vec<([u32; 3], [DVec3; 3], DVec3, DVec3)>,
}

impl Near {
    fn new(mesh: &Mesh, polygon: &[u32], tol: f64) -> Near {
        let pad = DVec3::splat(tol);
        let (lo, hi) = polygon.iter().fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), &i| {
                let p = mesh.positions[i as usize];
                (lo.min(p), hi.max(p))
            },
        );
        let triangles = mesh
            .triangles
            .iter()
            .filter_map(|&u| {
                let b = u.map(|i| mesh.positions[i as usize]);
                let (blo, bhi) = (b[0].min(b[1]).min(b[2]), b[0].max(b[1]).max(b[2]));
                let apart = blo.cmpgt(hi + pad).any() || lo.cmpgt(bhi + pad).any();
                (!apart).then_some((u, b, blo, bhi))
            })
            .collect();
        Near { triangles }
    }

    /// Does the triangle `t` cross one of them sharing no vertex with it?
    fn crossed_by(&self, mesh: &Mesh, t: [u32; 3], tol: f64) -> bool {
        let pad = DVec3::splat(tol);
        let a = t.map(|i| mesh.positions[i as usize]);
        let (lo, hi) = (a[0].min(a[1]).min(a[2]), a[0].max(a[1]).max(a[2]));
        self.triangles.iter().any(|(u, b, blo, bhi)| {
            !(u.iter().any(|i| t.contains(i))
                || lo.cmpgt(*bhi + pad).any()
                || blo.cmpgt(hi + pad).any())
                && crate::geom::triangles_intersect(&a, b, tol)
        })
    }
}

/// Is the triangle `[a, b, c]` (a, b, c in opening order) a clean cap triangle: not a
/// sliver, no side that is a mesh edge unless it is an opening edge (`opening_edges` for
/// the sides ab, bc, ca), crossing no triangle of the corner? Its smallest angle if so.
fn clean_triangle(
    mesh: &Mesh,
    near: &Near,
    uses: &super::topology::EdgeUses,
    t: [u32; 3],
    opening_edges: [bool; 3],
    tol: f64,
) -> Option<f64> {
    let [a, b, c] = t;
    if a == b || b == c || a == c {
        return None;
    }
    let [pa, pb, pc] = t.map(|i| mesh.positions[i as usize]);
    if is_sliver(pa, pb, pc, tol) {
        return None; // a sliver or a collinear triple
    }
    for ((u, v), opening) in [(a, b), (b, c), (c, a)].into_iter().zip(opening_edges) {
        if !opening && uses.contains_key(&(u.min(v), u.max(v))) {
            return None;
        }
    }
    if near.crossed_by(mesh, t, tol) {
        return None;
    }
    Some(smallest_angle(pa, pb, pc))
}

/// Which triangles of an opening's own vertices are clean (`clean_triangle`), each judged
/// once however often the recursion asks (it is asked again after a fold, `clip_ears`).
struct Clean {
    near: Near,
    uses: super::topology::EdgeUses,
    known: std::collections::HashMap<[usize; 3], Option<f64>>,
    tol: f64,
}

impl Clean {
    fn new(mesh: &Mesh, polygon: &[u32], tol: f64) -> Clean {
        Clean {
            near: Near::new(mesh, polygon, tol),
            uses: edge_uses(&mesh.triangles),
            known: std::collections::HashMap::new(),
            tol,
        }
    }

    /// The smallest angle of the triangle on polygon positions `i < k < j` if it is clean.
    fn quality(&mut self, mesh: &Mesh, polygon: &[u32], [i, k, j]: [usize; 3]) -> Option<f64> {
        if let Some(&q) = self.known.get(&[i, k, j]) {
            return q;
        }
        let m = polygon.len();
        let q = clean_triangle(
            mesh,
            &self.near,
            &self.uses,
            [polygon[i], polygon[k], polygon[j]],
            [k == i + 1, j == k + 1, i == 0 && j == m - 1],
            self.tol,
        );
        self.known.insert([i, k, j], q);
        q
    }
}

/// The clean triangulation of `polygon` with the largest smallest angle, by the interval
/// recursion: `best[i][j]` is the best worst-angle of the sub-polygon `i..=j` closed by the
/// diagonal (i, j), over the apex k of the triangle on that diagonal. `None` when no
/// triangulation of the opening's own vertices avoids the corner (and the `banned`
/// triangles). Triangles as polygon positions `[i, k, j]`, `i < k < j`.
fn best_triangulation(
    mesh: &Mesh,
    polygon: &[u32],
    clean: &mut Clean,
    banned: &[[usize; 3]],
) -> Option<Vec<[usize; 3]>> {
    let m = polygon.len();
    if m < 3 {
        return None;
    }
    // best[i][j] for j ≥ i + 1; an edge of the polygon (j = i + 1) costs nothing
    let mut best = vec![vec![None::<f64>; m]; m];
    let mut apex = vec![vec![usize::MAX; m]; m];
    for i in 0..m - 1 {
        best[i][i + 1] = Some(f64::INFINITY);
    }
    for len in 2..m {
        for i in 0..m - len {
            let j = i + len;
            let mut here: Option<(f64, usize)> = None;
            for (k, row) in best.iter().enumerate().take(j).skip(i + 1) {
                let (Some(left), Some(right)) = (best[i][k], row[j]) else {
                    continue;
                };
                if banned.contains(&[i, k, j]) {
                    continue;
                }
                let Some(q) = clean.quality(mesh, polygon, [i, k, j]) else {
                    continue;
                };
                let worst = q.min(left).min(right);
                if here.is_none_or(|(b, _)| worst > b + crate::tolerance::NEAR_ZERO) {
                    here = Some((worst, k));
                }
            }
            if let Some((b, k)) = here {
                best[i][j] = Some(b);
                apex[i][j] = k;
            }
        }
    }
    best[0][m - 1]?;
    let mut out = Vec::with_capacity(m - 2);
    let mut stack = vec![(0, m - 1)];
    while let Some((i, j)) = stack.pop() {
        if j < i + 2 {
            continue;
        }
        let k = apex[i][j];
        out.push([i, k, j]);
        stack.push((i, k));
        stack.push((k, j));
    }
    Some(out)
}

/// A triangle whose area is within `tol` × its longest side of zero: a sliver, or three
/// points on a line.
fn is_sliver(pa: DVec3, pb: DVec3, pc: DVec3, tol: f64) -> bool {
    let area = (pb - pa).cross(pc - pa).length() * 0.5;
    let longest = (pb - pa)
        .length()
        .max((pc - pb).length())
        .max((pa - pc).length());
    area <= tol * longest
}

fn push_triangle(mesh: &mut Mesh, [a, b, c]: [u32; 3], step: u32) {
    let [pa, pb, pc] = [a, b, c].map(|i| mesh.positions[i as usize]);
    let n = (pb - pa).cross(pc - pa).normalize();
    mesh.pieces.push(MeshPiece {
        kind: PieceKind::Cap,
        owner_edge: None,
        face: None,
        step,
        feature: None,
        normal: n,
        offset: n.dot(pa),
    });
    mesh.triangles.push([a, b, c]);
    mesh.triangle_piece.push((mesh.pieces.len() - 1) as u32);
}

/// Guided ear clipping: at each step the clean ear with the largest smallest angle is cut;
/// false (and the mesh unchanged) when some step finds no clean ear.
fn cut_ears(mesh: &mut Mesh, polygon: &[u32], step: u32, tol: f64) -> bool {
    let snapshot = (mesh.triangles.len(), mesh.pieces.len());
    let mut ring: Vec<u32> = polygon.to_vec();
    let mut ok = true;
    // the edges in use, kept up to date as ears are cut (rebuilding the map of the whole
    // mesh for every ear was the cap's largest cost)
    let mut uses: std::collections::BTreeSet<(u32, u32)> =
        edge_uses(&mesh.triangles).into_keys().collect();
    while ring.len() >= 3 {
        let m = ring.len();
        let mut best: Option<(f64, usize)> = None;
        for k in 0..m {
            let (a, b, c) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
            if a == c {
                continue;
            }
            let [pa, pb, pc] = [a, b, c].map(|i| mesh.positions[i as usize]);
            if is_sliver(pa, pb, pc, tol) {
                continue; // a sliver or a collinear triple: not an ear
            }
            // the diagonal closes the last triangle's own edge when m == 3
            if m > 3 && uses.contains(&(a.min(c), a.max(c))) {
                continue;
            }
            if crosses_mesh(mesh, [a, b, c], tol) {
                continue;
            }
            let q = smallest_angle(pa, pb, pc);
            if best.is_none_or(|(bq, _)| q > bq + crate::tolerance::NEAR_ZERO) {
                best = Some((q, k));
            }
        }
        let Some((_, k)) = best else {
            ok = false;
            break;
        };
        let (a, b, c) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
        push_triangle(mesh, [a, b, c], step);
        for (x, y) in [(a, b), (b, c), (c, a)] {
            uses.insert((x.min(y), x.max(y)));
        }
        ring.remove(k);
    }
    if !ok {
        mesh.triangles.truncate(snapshot.0);
        mesh.triangle_piece.truncate(snapshot.0);
        mesh.pieces.truncate(snapshot.1);
    }
    ok
}
