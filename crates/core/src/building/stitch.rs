//! Edge sweeps and face interiors between the corner solutions, stitched into one mesh
//! (issue 10, step 3). No new vertex is made: every strip and face polygon runs through
//! the corners' boundary vertices, so sharing vertices is by construction
//! (docs/ALGORITHM.md, "The building").

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;
use serde::Serialize;

use super::corners::SolvedCorner;
use crate::contract::PieceKind;
use crate::skeleton::extract::BuildingSkeleton;
use crate::solution::{Mesh, MeshPiece};

/// What a piece of the building mesh is (parallel to `Mesh::pieces`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(tag = "role", rename_all = "snake_case")]
pub enum PieceRole {
    Corner { corner: u32 },
    EdgeSweep { edge: u32 },
    FaceInterior { face: u32 },
}

/// The boundary of one corner solution, in the expected order (face 0 left → right, …).
pub(super) struct Ring {
    pub(super) ids: Vec<u32>,
    /// Per normalised face j: ring positions of its plain run's ends and its height.
    pub(super) runs: Vec<Option<Run>>,
    pub(super) is_key: Vec<bool>,
}

pub struct Stitched {
    pub mesh: Mesh,
    pub roles: Vec<PieceRole>,
    pub messages: Vec<String>,
}

pub(super) fn newell(points: &[DVec3]) -> DVec3 {
    let mut n = DVec3::ZERO;
    for k in 0..points.len() {
        let (a, b) = (points[k], points[(k + 1) % points.len()]);
        n += DVec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    n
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

/// A flat piece of a face's section: ring positions (or collection vertex indices) of its
/// two ends, and its height above the base line.
pub(super) type Piece = (usize, usize, f64);

/// The plain part of a face's section at a corner: the free end of its left edge's detail
/// and that of its right edge's (§6.3). When the join made them one horizontal feature
/// both are that one run; when it put a step between them (their heights differ by more
/// than T, Fig. 6.7) they are the two flat features on either side of the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Run {
    pub(super) left: Piece,
    pub(super) right: Piece,
}

impl Run {
    pub(super) fn single(&self) -> bool {
        self.left == self.right
    }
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

/// Ring positions from a to b going forward (both included).
pub(super) fn range(m: usize, a: usize, b: usize) -> Vec<usize> {
    let mut out = vec![a];
    let mut k = a;
    while k != b {
        k = (k + 1) % m;
        out.push(k);
    }
    out
}

pub(super) struct Builder {
    pub(super) mesh: Mesh,
    roles: Vec<PieceRole>,
    corner_boundary: BTreeSet<(u32, u32)>,
    pub(super) tol: f64,
    /// Per (edge, face): the vertices an edge sweep made on its way between its corners
    /// (the mitre points of a curved edge, `sweep`) on the face's side of the section,
    /// from the edge's start corner to its end corner. The face interior runs through them.
    pub(super) mitres: BTreeMap<(u32, u32), Vec<u32>>,
    /// Seams a face interior passes through (`sweep::cuts`): keyed by the end of a face's
    /// run at a corner, the seam's points from it outward.
    pub(super) seams: BTreeMap<u32, Vec<u32>>,
}

impl Builder {
    /// Whether a polygon must be reversed: one of its edges runs the same way as a corner
    /// boundary edge (a corner triangle's); None when it shares none.
    pub(super) fn reversal(&self, ids: &[u32]) -> Option<bool> {
        let m = ids.len();
        let same = (0..m).any(|k| self.corner_boundary.contains(&(ids[k], ids[(k + 1) % m])));
        let opposite = (0..m).any(|k| self.corner_boundary.contains(&(ids[(k + 1) % m], ids[k])));
        if same {
            Some(true)
        } else if opposite {
            Some(false)
        } else {
            None
        }
    }

    /// Add a planar polygon of existing vertices, oriented against the corner boundaries
    /// it shares an edge with, triangulated in its own plane.
    pub(super) fn polygon(&mut self, ids: Vec<u32>, role: PieceRole) -> Result<(), String> {
        let reverse = self.reversal(&ids).unwrap_or(false);
        self.polygon_as(ids, role, reverse)
    }

    /// Add a planar polygon, reversed when `reverse` (the caller knows its orientation).
    pub(super) fn polygon_as(
        &mut self,
        mut ids: Vec<u32>,
        role: PieceRole,
        reverse: bool,
    ) -> Result<(), String> {
        ids.dedup();
        while ids.len() > 1 && ids.first() == ids.last() {
            ids.pop();
        }
        if ids.len() < 3 {
            return Ok(());
        }
        if reverse {
            ids.reverse();
        }
        let pts: Vec<DVec3> = ids
            .iter()
            .map(|&v| self.mesh.positions[v as usize])
            .collect();
        let normal = newell(&pts);
        if normal.length() <= self.tol * self.tol {
            let extent = pts
                .iter()
                .map(|p| (*p - pts[0]).length())
                .fold(0.0, f64::max);
            if extent <= self.tol {
                return Ok(()); // collapsed to a point: nothing to span
            }
            return Err(format!("a piece collapsed to a line ({} points over {extent:.4} m): its boundary stays open", pts.len()));
        }
        let n = normal.normalize();
        let offset = pts.iter().map(|p| p.dot(n)).sum::<f64>() / pts.len() as f64;
        let off_plane = pts
            .iter()
            .map(|p| (p.dot(n) - offset).abs())
            .fold(0.0, f64::max);
        if off_plane > 10.0 * self.tol {
            return Err(format!(
                "a piece of {} points is not planar ({off_plane:.2e} m off its plane): not built",
                pts.len()
            ));
        }
        // Face interiors: spade's constrained Delaunay triangulation (SPEC stage 7) — their
        // boundaries carry every event point of the pieces round them, where ear clipping
        // fans out slivers. Should it refuse the loop, ear clipping spans the same vertices.
        let cdt = match role {
            PieceRole::FaceInterior { .. } => {
                crate::solution::triangulate_region(&pts, n, &[(0..pts.len()).collect()]).ok()
            }
            _ => None,
        };
        let tris = match cdt {
            Some(t) => t,
            None => crate::solution::triangulate_polygon(&pts, n, self.tol)?,
        };
        // Ear clipping lets a last thin triangle go when its area is below the tolerance ×
        // the polygon's extent (a noisy corner's micro-seam at a strip's end): that leaves
        // a hole. Then a fan from a vertex that sees the whole polygon spans it.
        let tris = if covers_boundary(&tris, ids.len()) {
            tris
        } else {
            star_fan(&pts, n, self.tol).unwrap_or(tris)
        };
        let piece = self.mesh.pieces.len() as u32;
        let (owner_edge, face) = match role {
            PieceRole::EdgeSweep { edge } => (Some(edge), None),
            PieceRole::FaceInterior { face } => (None, Some(face)),
            PieceRole::Corner { .. } => (None, None),
        };
        self.mesh.pieces.push(MeshPiece {
            kind: PieceKind::FeatureSweep,
            owner_edge,
            face,
            step: 0,
            feature: None,
            normal: n,
            offset,
        });
        self.roles.push(role);
        for [a, b, c] in tris {
            let t = [ids[a], ids[b], ids[c]];
            let cross = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
            self.mesh.triangles.push(if cross.dot(n) >= 0.0 {
                t
            } else {
                [t[0], t[2], t[1]]
            });
            self.mesh.triangle_piece.push(piece);
        }
        Ok(())
    }
}

/// Every side (k, k+1) of a polygon of `m` points is a side of one of the triangles.
fn covers_boundary(tris: &[[usize; 3]], m: usize) -> bool {
    let mut sides: Vec<(usize, usize)> = tris
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    sides.sort_unstable();
    (0..m).all(|k| {
        sides
            .binary_search(&(k.min((k + 1) % m), k.max((k + 1) % m)))
            .is_ok()
    })
}

/// A fan from the first vertex whose every triangle turns the polygon's way (seen along
/// `n`) and stands above `tol` (the validator's smallest height): then the polygon is
/// star-shaped from it and the fan covers it exactly once.
fn star_fan(pts: &[DVec3], n: DVec3, tol: f64) -> Option<Vec<[usize; 3]>> {
    let m = pts.len();
    let sign = if newell(pts).dot(n) >= 0.0 { 1.0 } else { -1.0 };
    (0..m).find_map(|v| {
        let fan: Vec<[usize; 3]> = (1..m - 1)
            .map(|k| [v, (v + k) % m, (v + k + 1) % m])
            .collect();
        fan.iter()
            .all(|&[a, b, c]| {
                let cross = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
                let longest = pts[a]
                    .distance(pts[b])
                    .max(pts[b].distance(pts[c]))
                    .max(pts[c].distance(pts[a]));
                sign * cross.dot(n) > 0.0 && cross.length() > tol * longest
            })
            .then_some(fan)
    })
}

/// Put the corner meshes together and span the edge sweeps and face interiors between them.
pub fn stitch(b: &BuildingSkeleton, corners: &[SolvedCorner]) -> Stitched {
    let tol = crate::solution::weld_tolerance(b.size);
    let mut builder = Builder {
        mesh: Mesh::default(),
        roles: Vec::new(),
        corner_boundary: BTreeSet::new(),
        tol,
        mitres: BTreeMap::new(),
        seams: BTreeMap::new(),
    };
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
            crate::solution::weld_tolerance(m.size_about(c.solved.composition.skeleton.top)),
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
    for (ei, e) in b.edges.iter().enumerate() {
        if let Err(m) = super::sweep::edge_sweep(&mut builder, b, corners, &rings, ei as u32, &at) {
            messages.push(format!("edge {ei} ({}): {m}", e.ends_label()));
        }
    }
    for fi in 0..b.faces.len() {
        if let Err(m) =
            super::faces::face_interior(&mut builder, b, corners, &rings, fi as u32, &at)
        {
            messages.push(format!("face {fi}: {m}"));
        }
    }
    // Ten times the tolerance: a noisy corner's micro-steps along an edge reach 5·10⁻⁷ m on
    // the 14 m box (docs/ALGORITHM.md, "The building"); no clean model has such pairs.
    super::weld::weld(&mut builder.mesh, 10.0 * tol);
    // The validator's tolerance: 10⁻⁸ × the mesh's size about its box centre.
    let centre = builder.mesh.positions.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    );
    let check_tol =
        crate::solution::weld_tolerance(builder.mesh.size_about((centre.0 + centre.1) * 0.5));
    super::weld::flip_slivers(&mut builder.mesh, check_tol);
    Stitched {
        mesh: builder.mesh,
        roles: builder.roles,
        messages,
    }
}

pub(super) type At<'a> = dyn Fn(u32) -> Option<usize> + 'a;

#[cfg(test)]
mod fan_tests {
    use super::*;

    #[test]
    fn a_polygon_whose_triangles_miss_a_side_is_spanned_by_a_star_fan() {
        // A strip with a 10⁻⁵ micro-seam on its long side (points 3, 4, 5 on one line).
        let pts = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(0.0, 0.04, 0.0),
            DVec3::new(2.0, 0.04, 0.0),
            DVec3::new(2.0, 0.0, 0.0),
            DVec3::new(2.0 - 1e-5, 0.0, 0.0),
        ];
        // The ear clipping's answer without the thin last triangle (0, 3, 4)... misses side 3–4.
        let partial = vec![[0, 1, 2], [0, 2, 3]];
        assert!(!covers_boundary(&partial, pts.len()));
        let fan = star_fan(&pts, DVec3::Z, 1e-8).unwrap();
        assert!(covers_boundary(&fan, pts.len()));
        let area: f64 = fan
            .iter()
            .map(|&[a, b, c]| 0.5 * (pts[b] - pts[a]).cross(pts[c] - pts[a]).z)
            .sum();
        assert!((area.abs() - 2.0 * 0.04).abs() < 1e-12, "{area}"); // in the polygon's own winding
    }
}
