//! The mesh a building is stitched into and the pieces it is made of: the corner rings,
//! the plain runs of their faces and the builder the edge sweeps (`sweep`) and face
//! interiors (`faces`) add polygons to. Below `stitch`, which drives them.

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;
use serde::Serialize;

use super::boundary::{End, OpenBoundary};
use crate::solution::{Mesh, MeshPiece};
use crate::steplog::PieceKind;

/// What a piece of the building mesh is (parallel to `Mesh::pieces`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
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
    pub(super) roles: Vec<PieceRole>,
    pub(super) corner_boundary: BTreeSet<(u32, u32)>,
    pub(super) tol: f64,
    /// T, the shortest buildable length (`Params::t`): how far a face's band keeps clear of
    /// the corners' runs it wraps (`faces::open_bands`).
    pub(super) t: f64,
    /// Per (edge, face): the vertices an edge sweep made on its way between its corners
    /// (the mitre points of a curved edge, `sweep`) on the face's side of the section,
    /// from the edge's start corner to its end corner. The face interior runs through them.
    pub(super) mitres: BTreeMap<(u32, u32), Vec<u32>>,
    /// Seams a face interior passes through (`sweep::cuts`): keyed by the end of a face's
    /// run at a corner, the seam's points from it outward.
    pub(super) seams: BTreeMap<u32, Vec<u32>>,
    /// Per open end of an edge: the plane of the model's open boundary there (a point
    /// and its unit normal; `stitch::open_planes`), or why there is none.
    pub(super) open: BTreeMap<End, Result<(DVec3, DVec3), String>>,
    /// Per (open end, face) of an edge swept to the open boundary: its section's point
    /// there on the face's side (the face's loop runs through it along the boundary).
    pub(super) open_ends: BTreeMap<(End, u32), u32>,
    /// Per (edge, face) of an edge with no corner (`sweep::free_sweep`): the height of its
    /// detail's free end in the face, above the face's plane.
    pub(super) free_heights: BTreeMap<(u32, u32), f64>,
    /// Per face, the planes its interior is cut by at its corners' open ends
    /// (`stitch::past_planes`): a piece wholly past one is not built.
    pub(super) past: BTreeMap<u32, Vec<(DVec3, DVec3)>>,
    /// Per (open end, face) of an edge with no corner: its section's point next to the one
    /// in `open_ends` (the section's last point but one on that face's side).
    pub(super) free_inner: BTreeMap<(End, u32), u32>,
    /// Per (open end, face) at a "T" (`OpenBoundary::tees`, the face going on past the
    /// end): the corner of the face's loop beside the cut (`sweep::tee_point`).
    pub(super) tee_points: BTreeMap<(End, u32), u32>,
    /// Per (open end, face) of an edge with no corner whose detail steps to the face's
    /// field (`faces::step_to_field`): the field's copy of the section's end point there
    /// and the field's height above the face's plane (`faces::meet_fields` reads them).
    pub(super) field_steps: BTreeMap<(End, u32), (u32, f64)>,
    /// Per edge with one corner swept to the open boundary (`sweep::open_sweep`): the
    /// direction its section was carried along to the boundary's plane (the corner's own
    /// edge direction, or a curved edge's last piece), for the bands cut there too.
    pub(super) open_dirs: BTreeMap<u32, DVec3>,
    /// The open boundary's loops read per face (`stitch::OpenBoundary`).
    pub(super) boundary: OpenBoundary,
    /// The vertices where a face's way along the open boundary turns inside the face
    /// (`faces::along_boundary`): points of the face's field, put at its height once the
    /// field's height is known (`faces::bends_to_field`).
    pub(super) bends: BTreeSet<u32>,
    /// Per face: its plane and the model's warp (`BuildingFace::unevenness`), for a planar
    /// face; a face interior off its plane within the warp is built faceted.
    pub(super) warps: Vec<Option<Warp>>,
    /// The face interiors built faceted, and their pieces (one per triangle: their planes
    /// are refitted once the mesh is welded, `refit_faceted`).
    pub(super) faceted: Vec<Faceted>,
}

#[derive(Debug, Clone, Copy)]
pub(super) struct Warp {
    pub(super) normal: DVec3,
    pub(super) offset: f64,
    pub(super) unevenness: f64,
}

/// A face interior built as the model has it, warped: one planar triangle per piece
/// (docs/ALGORITHM.md, "A warped face"). Reported, so the warp is never followed silently.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Faceted {
    pub face: u32,
    /// How far its vertices lie from one plane parallel to the face's (half their spread
    /// across it; metres): the interior stands at its details' field height above the face.
    pub off_plane: f64,
    /// The model's own warp of the face (metres), which bounds `off_plane`.
    pub unevenness: f64,
    pub triangles: u32,
    #[serde(skip)]
    pub(super) pieces: Vec<u32>,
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
        // Wholly past a plane the cut at an open end takes it away by (`stitch::past_planes`):
        // nothing of it stays, so it is not built (its loop may cross itself out there).
        if let PieceRole::FaceInterior { face } = role {
            let gone = |&(point, inward): &(DVec3, DVec3)| {
                pts.iter()
                    .all(|p| (*p - point).dot(inward) <= 10.0 * self.tol)
            };
            if self
                .past
                .get(&face)
                .is_some_and(|planes| planes.iter().any(gone))
            {
                return Ok(());
            }
        }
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
        // Off its plane: built faceted when its face's warp in the model explains it
        // (`within_warp`), else refused.
        let mut warped = None;
        if off_plane > 10.0 * self.tol {
            if let PieceRole::FaceInterior { face } = role {
                let warp = self.warps.get(face as usize).copied().flatten();
                warped = warp
                    .and_then(|w| within_warp(w, self.tol, &pts))
                    .map(|off| (face, off));
            }
            if warped.is_none() {
                return Err(format!(
                    "a piece of {} points is not planar ({off_plane:.2e} m off its plane): not built",
                    pts.len()
                ));
            }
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
        if let Some((face, off)) = warped {
            return self.faceted_polygon(&ids, &pts, &tris, n, face, off);
        }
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

impl Builder {
    /// A warped face interior, triangulated in its mean plane as a flat one is
    /// (`polygon_as`): each triangle its own planar piece.
    fn faceted_polygon(
        &mut self,
        ids: &[u32],
        pts: &[DVec3],
        tris: &[[usize; 3]],
        n: DVec3,
        face: u32,
        off_plane: f64,
    ) -> Result<(), String> {
        // Every triangle oriented and planed first: a degenerate one refuses the piece
        // before any of its triangles is in the mesh.
        let mut planed = Vec::with_capacity(tris.len());
        for &[a, b, c] in tris {
            let cross = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
            let (t, normal) = if cross.dot(n) >= 0.0 {
                ([ids[a], ids[b], ids[c]], cross.normalize())
            } else {
                ([ids[a], ids[c], ids[b]], -cross.normalize())
            };
            if !normal.is_finite() {
                return Err(format!(
                    "a warped piece of {} points has a degenerate triangle: not built",
                    pts.len()
                ));
            }
            planed.push((t, normal, normal.dot(pts[a])));
        }
        let mut pieces = Vec::with_capacity(planed.len());
        for (t, normal, offset) in planed {
            let piece = self.mesh.pieces.len() as u32;
            self.mesh.pieces.push(MeshPiece {
                kind: PieceKind::FeatureSweep,
                owner_edge: None,
                face: Some(face),
                step: 0,
                feature: None,
                normal,
                offset,
            });
            self.roles.push(PieceRole::FaceInterior { face });
            self.mesh.triangles.push(t);
            self.mesh.triangle_piece.push(piece);
            pieces.push(piece);
        }
        let w = self.warps[face as usize].map_or(0.0, |w| w.unevenness);
        self.faceted.push(Faceted {
            face,
            off_plane,
            unevenness: w,
            triangles: pieces.len() as u32,
            pieces,
        });
        Ok(())
    }

    /// Each faceted piece's plane from its triangle as it stands after the weld and the
    /// cuts at the open boundary (which move vertices by up to their tolerance and cut
    /// triangles in their own planes): a piece of one triangle is that triangle's plane.
    pub(super) fn refit_faceted(&mut self) {
        let pieces: BTreeSet<u32> = self
            .faceted
            .iter()
            .flat_map(|f| f.pieces.iter().copied())
            .collect();
        // per piece its largest triangle (a cut leaves thin ones beside it)
        let mut largest: BTreeMap<u32, (f64, DVec3, DVec3)> = BTreeMap::new();
        for (t, tri) in self.mesh.triangles.iter().enumerate() {
            let p = self.mesh.triangle_piece[t];
            if !pieces.contains(&p) {
                continue;
            }
            let [a, b, c] = tri.map(|i| self.mesh.positions[i as usize]);
            let cross = (b - a).cross(c - a);
            if largest.get(&p).is_none_or(|l| cross.length() > l.0) {
                largest.insert(p, (cross.length(), cross, a));
            }
        }
        for (p, (_, cross, a)) in largest {
            let normal = cross.normalize();
            if normal.is_finite() {
                let piece = &mut self.mesh.pieces[p as usize];
                piece.normal = normal;
                piece.offset = normal.dot(a);
            }
        }
    }
}

/// How far a face interior's points lie from one plane parallel to its face's (the
/// interior stands at its details' field height above the face), when every one lies
/// within the model's own warp of that face (and ten tolerances): the piece follows the
/// model, not a defect of ours. None for a face the model has flat to the tolerance.
/// The interior stands at its field height H off the face, and where the model's face
/// bends (a façade turning at a curved edge's vertex) a point at H along the bend's mitre
/// lies H·(sec β − 1) farther out than the bend itself, β the turn of the face from its
/// mean plane there — at most the extraction's planar angle (a tenth of the default sharp
/// angle) for a face read as planar; so the warp allows that much besides.
fn within_warp(w: Warp, tol: f64, pts: &[DVec3]) -> Option<f64> {
    let heights = pts.iter().map(|p| w.normal.dot(*p) - w.offset);
    let (lo, hi) = heights
        .clone()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), h| {
            (lo.min(h), hi.max(h))
        });
    let off = (hi - lo) * 0.5;
    let lift = heights.fold(0.0, |m: f64, h| m.max(h.abs()));
    let planar = (0.1 * crate::skeleton::extract::DEFAULT_SHARP_ANGLE_DEG).to_radians();
    let bend = lift * (1.0 / crate::geom::DetMath::dcos(planar) - 1.0);
    (w.unevenness > 10.0 * tol && off <= w.unevenness + 10.0 * tol + bend).then_some(off)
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

pub(super) type At<'a> = dyn Fn(u32) -> Option<usize> + 'a;

/// The open end of an edge with exactly one corner (where the model stops: a wall shared
/// with a neighbour left out).
pub(super) fn open_end(e: &crate::skeleton::extract::BuildingEdge) -> Option<DVec3> {
    match e.corners {
        [Some(_), None] => Some(e.end),
        [None, Some(_)] => Some(e.start),
        _ => None,
    }
}

#[cfg(test)]
mod fan_tests {
    use super::*;

    #[test]
    fn a_face_interior_is_faceted_only_within_the_models_own_warp() {
        // A face z = 0 whose model vertices stand up to 4 cm off it; its interior at the
        // field height 0.25 m above it.
        let w = Warp {
            normal: DVec3::Z,
            offset: 0.0,
            unevenness: 0.04,
        };
        let tol = 1e-7;
        let at = |z: [f64; 4]| {
            [(0.0, 0.0), (5.0, 0.0), (5.0, 4.0), (0.0, 4.0)]
                .iter()
                .zip(z)
                .map(|(&(x, y), z)| DVec3::new(x, y, 0.25 + z))
                .collect::<Vec<_>>()
        };
        // 3 cm between its highest and lowest point: 1.5 cm off the plane between them
        let off = within_warp(w, tol, &at([0.0, 0.03, 0.0, 0.01])).unwrap();
        assert!((off - 0.015).abs() < 1e-12, "{off}");
        // 10 cm: more than the model's warp, a defect of ours: not faceted
        assert_eq!(within_warp(w, tol, &at([0.0, 0.1, 0.0, 0.0])), None);
        // a face the model has flat: never faceted
        let flat = Warp {
            unevenness: 0.0,
            ..w
        };
        assert_eq!(within_warp(flat, tol, &at([0.0, 1e-5, 0.0, 0.0])), None);
    }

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
