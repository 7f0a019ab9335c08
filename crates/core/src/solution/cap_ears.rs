//! The last cap candidate (Fig. 9.28; `cap::cap_opening`): ear clipping of the opening in
//! 3d, guided by the corner around it. When no fan and no projection closes an opening
//! cleanly (an opening that winds round the top beyond base line length zero, or one whose
//! projection on its mean plane is not simple), the opening is cut ear by ear: at each step
//! the ear (three consecutive opening vertices) whose triangle crosses no triangle of the
//! corner or of the cap so far, and whose new diagonal is no edge of the mesh yet, is cut —
//! the one with the largest smallest angle (the same quality rule as
//! `triangulate_polygon`). Each cap triangle is its own planar piece.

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

/// Close `polygon` (opening vertices in the order whose edges the cap triangles use) by
/// guided ear clipping; false (and the mesh unchanged) when some step finds no clean ear.
pub(super) fn clip_ears(mesh: &mut Mesh, polygon: &[u32], step: u32, tol: f64) -> bool {
    let snapshot = (mesh.triangles.len(), mesh.pieces.len());
    let mut ring: Vec<u32> = polygon.to_vec();
    let mut ok = true;
    while ring.len() >= 3 {
        let m = ring.len();
        let uses = edge_uses(&mesh.triangles);
        let mut best: Option<(f64, usize)> = None;
        for k in 0..m {
            let (a, b, c) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
            if a == c {
                continue;
            }
            let [pa, pb, pc] = [a, b, c].map(|i| mesh.positions[i as usize]);
            let area = (pb - pa).cross(pc - pa).length() * 0.5;
            let longest = (pb - pa)
                .length()
                .max((pc - pb).length())
                .max((pa - pc).length());
            if area <= tol * longest {
                continue; // a sliver or a collinear triple: not an ear
            }
            // the diagonal closes the last triangle's own edge when m == 3
            if m > 3 && uses.contains_key(&(a.min(c), a.max(c))) {
                continue;
            }
            if crosses_mesh(mesh, [a, b, c], tol) {
                continue;
            }
            let q = smallest_angle(pa, pb, pc);
            if best.is_none_or(|(bq, _)| q > bq + 1e-12) {
                best = Some((q, k));
            }
        }
        let Some((_, k)) = best else {
            ok = false;
            break;
        };
        let (a, b, c) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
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
        ring.remove(k);
    }
    if !ok {
        mesh.triangles.truncate(snapshot.0);
        mesh.triangle_piece.truncate(snapshot.0);
        mesh.pieces.truncate(snapshot.1);
    }
    ok
}
