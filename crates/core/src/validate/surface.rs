//! Buildability of the 3d surface (SPEC invariants, §7.3 read with §8's thresholds): the
//! 2d check (`buildable`) sees every step's features; this one sees what a builder gets —
//! the corner solution's planar faces, their arrises and their corners.
//!
//! Independent of the solve's own bookkeeping: triangles are grouped into planar faces
//! from their positions alone (neighbours across an edge whose apexes lie in each other's
//! plane), never from the piece planes the solve claims. The piece table is read only to
//! name what made a violation (step, face, feature, kind of every piece on either side).
//!
//! - An *arris* is a maximal chain of interior mesh edges between the same two planar
//!   faces (a vertex where a straight arris is split for a T-junction does not end it).
//!   Every arris is at least T long.
//! - A *face corner* is the angle of a planar face's polygon at a boundary vertex where it
//!   turns, measured on the face's side. Every corner with an interior side is at least α,
//!   except where the skeleton's own face angle λ at the top is smaller than α and the
//!   corner is not sharper than it (the model's narrowness, not the method's). Corners
//!   between two outer-boundary edges are the detail's own profile and are not judged.

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;
use serde::Serialize;

use super::edges::EdgeTable;
use crate::config::Params;
use crate::geom::DetMath;
use crate::skeleton::CornerSkeleton;
use crate::solution::topology::union_find_root as find;
use crate::solution::Mesh;
use crate::steplog::PieceKind;

/// One mesh piece on a side of a violation: what made it (the mesh's piece table).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PieceRef {
    pub piece: u32,
    pub step: u32,
    pub face: Option<u32>,
    pub feature: Option<u32>,
    pub kind: PieceKind,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ShortArris {
    /// Length of the arris (metres).
    pub length: f64,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub from: DVec3,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub to: DVec3,
    /// The pieces of the triangles on either side.
    pub sides: [Vec<PieceRef>; 2],
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SharpCorner {
    pub angle_deg: f64,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub at: DVec3,
    /// The pieces of the face's triangles at the corner.
    pub pieces: Vec<PieceRef>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SurfaceReport {
    pub t: f64,
    pub alpha_deg: f64,
    pub planar_faces: usize,
    pub arrises: usize,
    pub min_arris: Option<f64>,
    /// Interior mesh edges between two planar faces shorter than T, each counted alone
    /// (a straight arris split at a T-junction vertex counts its parts here; the
    /// builder's figure is `short_arrises`).
    pub short_arris_edges: usize,
    /// Smallest judged face corner (degrees).
    pub min_corner_deg: Option<f64>,
    pub short_arrises: Vec<ShortArris>,
    pub sharp_corners: Vec<SharpCorner>,
    /// Corners below α excused by the skeleton's own smaller face angle.
    pub excused_corners: usize,
    /// Area share of the cap pieces alone (hole closing is a §8 rule, not counted).
    pub cap_share: f64,
}

impl SurfaceReport {
    pub fn ok(&self) -> bool {
        self.short_arrises.is_empty() && self.sharp_corners.is_empty()
    }
}

/// Group triangles into planar faces by their geometry: two triangles across an interior
/// edge are coplanar when each one's apex lies within `plane_tol` of the other's plane.
fn planar_groups(mesh: &Mesh, uses: &EdgeTable, plane_tol: f64) -> Vec<usize> {
    let n = mesh.triangles.len();
    let mut parent: Vec<usize> = (0..n).collect();
    let pos = |i: u32| mesh.positions[i as usize];
    let unit = |t: usize| mesh.triangle_cross(t).normalize_or_zero();
    for ((a, b), uses) in uses.iter() {
        let [(_, _, t), (_, _, u)] = uses else {
            continue;
        };
        let (t, u) = (*t as usize, *u as usize);
        let apex = |tri: usize| mesh.triangles[tri].into_iter().find(|&v| v != a && v != b);
        let (Some(at), Some(au)) = (apex(t), apex(u)) else {
            continue;
        };
        let (nt, nu) = (unit(t), unit(u));
        if nt == DVec3::ZERO || nu == DVec3::ZERO || nt.dot(nu) <= 0.0 {
            continue;
        }
        let base = pos(a);
        if (pos(au) - base).dot(nt).abs() <= plane_tol
            && (pos(at) - base).dot(nu).abs() <= plane_tol
        {
            let (rt, ru) = (find(&mut parent, t), find(&mut parent, u));
            parent[rt.max(ru)] = rt.min(ru);
        }
    }
    (0..n).map(|t| find(&mut parent, t)).collect()
}

fn piece_ref(mesh: &Mesh, t: usize) -> Option<PieceRef> {
    let p = *mesh.triangle_piece.get(t)?;
    let piece = mesh.pieces.get(p as usize)?;
    Some(PieceRef {
        piece: p,
        step: piece.step,
        face: piece.face,
        feature: piece.feature,
        kind: piece.kind,
    })
}

fn refs(mesh: &Mesh, tris: &BTreeSet<usize>) -> Vec<PieceRef> {
    let set: BTreeSet<PieceRef> = tris.iter().filter_map(|&t| piece_ref(mesh, t)).collect();
    set.into_iter().collect()
}

/// An interior mesh edge `(a, b)` between two planar faces, with the triangle on the
/// lower-numbered face's side and the one on the other side.
type ArrisEdge = (u32, u32, usize, usize);

/// Measure the surface. `tol` is the validator's same-point tolerance.
pub fn measure_surface(
    mesh: &Mesh,
    skeleton: Option<&CornerSkeleton>,
    params: &Params,
    tol: f64,
) -> SurfaceReport {
    measure_surface_with(
        mesh,
        &EdgeTable::new(&mesh.triangles),
        skeleton,
        params,
        tol,
    )
}

/// `measure_surface` with the mesh's edge table (the validator's, built once).
pub(super) fn measure_surface_with(
    mesh: &Mesh,
    uses: &EdgeTable,
    skeleton: Option<&CornerSkeleton>,
    params: &Params,
    tol: f64,
) -> SurfaceReport {
    let t_min = crate::tolerance::short_below(params.t);
    let alpha = params.alpha_deg.to_radians();
    let group = planar_groups(mesh, uses, 100.0 * tol);
    let pos = |i: u32| mesh.positions[i as usize];

    // Arrises: interior edges between two groups, chained per group pair.
    let mut by_pair: BTreeMap<(usize, usize), Vec<ArrisEdge>> = BTreeMap::new();
    let mut short_edges = 0;
    for ((a, b), u) in uses.iter() {
        let [(_, _, t), (_, _, s)] = u else {
            continue;
        };
        let (gt, gs) = (group[*t as usize], group[*s as usize]);
        if gt != gs {
            short_edges += usize::from((pos(b) - pos(a)).length() < t_min);
            let (lo, hi) = if gt < gs {
                ((gt, *t), (gs, *s))
            } else {
                ((gs, *s), (gt, *t))
            };
            by_pair
                .entry((lo.0, hi.0))
                .or_default()
                .push((a, b, lo.1 as usize, hi.1 as usize));
        }
    }
    let mut report = SurfaceReport {
        t: params.t,
        alpha_deg: params.alpha_deg,
        // each group is named by its root, the one triangle that is its own group
        planar_faces: group.iter().enumerate().filter(|&(t, &g)| g == t).count(),
        arrises: 0,
        min_arris: None,
        short_arris_edges: short_edges,
        min_corner_deg: None,
        short_arrises: Vec::new(),
        sharp_corners: Vec::new(),
        excused_corners: 0,
        cap_share: cap_share(mesh),
    };
    for edges in by_pair.values() {
        // connected chains of this pair's edges (union over shared vertices)
        let mut parent: Vec<usize> = (0..edges.len()).collect();
        let mut at_vertex: BTreeMap<u32, usize> = BTreeMap::new();
        for (k, &(a, b, _, _)) in edges.iter().enumerate() {
            for v in [a, b] {
                if let Some(&other) = at_vertex.get(&v) {
                    let (r1, r2) = (find(&mut parent, k), find(&mut parent, other));
                    parent[r1.max(r2)] = r1.min(r2);
                } else {
                    at_vertex.insert(v, k);
                }
            }
        }
        let mut chains: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
        for k in 0..edges.len() {
            let r = find(&mut parent, k);
            chains.entry(r).or_default().push(k);
        }
        for chain in chains.values() {
            report.arrises += 1;
            let length: f64 = chain
                .iter()
                .map(|&k| (pos(edges[k].1) - pos(edges[k].0)).length())
                .sum();
            report.min_arris = Some(report.min_arris.map_or(length, |m: f64| m.min(length)));
            if length < t_min {
                // the chain's ends: vertices used by one of its edges only
                let mut count: BTreeMap<u32, usize> = BTreeMap::new();
                for &k in chain {
                    *count.entry(edges[k].0).or_default() += 1;
                    *count.entry(edges[k].1).or_default() += 1;
                }
                let ends: Vec<u32> = count
                    .iter()
                    .filter(|(_, &c)| c == 1)
                    .map(|(&v, _)| v)
                    .collect();
                let (from, to) = match ends.as_slice() {
                    [a, b] => (pos(*a), pos(*b)),
                    _ => (pos(edges[chain[0]].0), pos(edges[chain[0]].1)),
                };
                let lo: BTreeSet<usize> = chain.iter().map(|&k| edges[k].2).collect();
                let hi: BTreeSet<usize> = chain.iter().map(|&k| edges[k].3).collect();
                report.short_arrises.push(ShortArris {
                    length,
                    from,
                    to,
                    sides: [refs(mesh, &lo), refs(mesh, &hi)],
                });
            }
        }
    }

    // Face corners: every group's boundary loops, corners where the polygon turns.
    let face_angles: Vec<f64> = skeleton
        .map(|s| (0..s.n()).map(|i| s.face_angle(i)).collect())
        .unwrap_or_default();
    let mut members: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for (t, &g) in group.iter().enumerate() {
        members.entry(g).or_default().push(t);
    }
    // an edge used once, and an arris edge (interior, between two groups)
    let boundary_edge = |a: u32, b: u32| uses.uses_of((a.min(b), a.max(b))).len() == 1;
    let arris_edge = |a: u32, b: u32| match uses.uses_of((a.min(b), a.max(b))) {
        [(_, _, t), (_, _, s)] => group[*t as usize] != group[*s as usize],
        _ => false,
    };
    for tris in members.values() {
        let normal = tris
            .iter()
            .map(|&t| mesh.triangle_cross(t))
            .fold(DVec3::ZERO, |s, c| s + c)
            .normalize_or_zero();
        if normal == DVec3::ZERO {
            continue;
        }
        let list: Vec<[u32; 3]> = tris.iter().map(|&t| mesh.triangles[t]).collect();
        // the model's own narrowest face angle among the skeleton faces of this group
        let lambda = tris
            .iter()
            .filter_map(|&t| piece_ref(mesh, t).and_then(|r| r.face))
            .filter_map(|f| face_angles.get(f as usize).copied())
            .fold(f64::INFINITY, f64::min);
        for lp in EdgeTable::new(&list).boundary_loops() {
            // drop repeated points (a loop through a welded pair)
            let mut ring: Vec<u32> = Vec::with_capacity(lp.len());
            for &v in &lp {
                if ring
                    .last()
                    .is_none_or(|&l| (pos(l) - pos(v)).length() > 100.0 * tol)
                {
                    ring.push(v);
                }
            }
            while ring.len() > 1
                && (pos(ring[0]) - pos(ring[ring.len() - 1])).length() <= 100.0 * tol
            {
                ring.pop();
            }
            let m = ring.len();
            if m < 3 {
                continue;
            }
            for k in 0..m {
                let (u, v, w) = (ring[(k + m - 1) % m], ring[k], ring[(k + 1) % m]);
                let (a, b) = (pos(w) - pos(v), pos(u) - pos(v));
                let angle = normal.dot(a.cross(b)).datan2(a.dot(b));
                let angle = if angle < 0.0 {
                    angle + std::f64::consts::TAU
                } else {
                    angle
                };
                if (angle - std::f64::consts::PI).abs() < crate::tolerance::EPS_ANGLE {
                    continue; // straight: no corner
                }
                let interior = arris_edge(u, v) || arris_edge(v, w);
                if !interior && (boundary_edge(u, v) && boundary_edge(v, w)) {
                    continue; // the detail's own profile at s = d
                }
                let deg = angle.to_degrees();
                report.min_corner_deg =
                    Some(report.min_corner_deg.map_or(deg, |x: f64| x.min(deg)));
                if angle >= crate::tolerance::sharp_below(alpha) {
                    continue;
                }
                if lambda < alpha && angle >= crate::tolerance::sharp_below(lambda) {
                    report.excused_corners += 1;
                    continue;
                }
                let at: BTreeSet<usize> = tris
                    .iter()
                    .copied()
                    .filter(|&t| mesh.triangles[t].contains(&v))
                    .collect();
                report.sharp_corners.push(SharpCorner {
                    angle_deg: deg,
                    at: pos(v),
                    pieces: refs(mesh, &at),
                });
            }
        }
    }
    report
}

/// Where a short arris comes from, read from the pieces on its two sides (the census of
/// docs/ALGORITHM.md, "Surface buildability"): `cap` (cap on both sides), `cap_strip` (a
/// strip ending beside the cap), `hole_closing` (a hole-closing or capping polygon),
/// `across_faces` (two faces' strips meeting near their shared seam), `one_step` (one face,
/// both sides swept in the same step: a vertex's track over a step thinner than T),
/// `one_face` (one face, several steps).
pub fn arris_origin(a: &ShortArris) -> &'static str {
    let has = |side: &[PieceRef], k: PieceKind| side.iter().any(|r| r.kind == k);
    let (l, r) = (&a.sides[0], &a.sides[1]);
    if has(l, PieceKind::Cap) && has(r, PieceKind::Cap) {
        return "cap";
    }
    if has(l, PieceKind::Cap) || has(r, PieceKind::Cap) {
        return "cap_strip";
    }
    let special = |s: &[PieceRef]| has(s, PieceKind::HoleClosing) || has(s, PieceKind::Capping);
    if special(l) || special(r) {
        return "hole_closing";
    }
    let faces = |s: &[PieceRef]| s.iter().filter_map(|p| p.face).collect::<BTreeSet<u32>>();
    if faces(l) != faces(r) {
        return "across_faces";
    }
    let steps: BTreeSet<u32> = l.iter().chain(r.iter()).map(|p| p.step).collect();
    if steps.len() == 1 {
        "one_step"
    } else {
        "one_face"
    }
}

/// Area share of the pieces of kind `cap`.
fn cap_share(mesh: &Mesh) -> f64 {
    let mut total = 0.0;
    let mut cap = 0.0;
    for t in 0..mesh.triangles.len() {
        let a = 0.5 * mesh.triangle_cross(t).length();
        total += a;
        if piece_ref(mesh, t).is_some_and(|r| r.kind == PieceKind::Cap) {
            cap += a;
        }
    }
    if total > 0.0 {
        cap / total
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solution::MeshPiece;

    fn piece(step: u32) -> MeshPiece {
        MeshPiece {
            kind: PieceKind::FeatureSweep,
            owner_edge: None,
            face: Some(0),
            step,
            feature: Some(step),
            normal: DVec3::Z,
            offset: 0.0,
        }
    }

    /// Two unit squares folded along x = 1, the second one only `w` wide across the fold
    /// line's neighbour: an L of planar faces whose arris is 1 long, plus a thin strip.
    #[test]
    fn fold_arris_and_thin_strip_are_measured() {
        let w = 0.004;
        let positions = vec![
            DVec3::new(0.0, 0.0, 0.0),
            DVec3::new(1.0, 0.0, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 1.0, 0.0),
            DVec3::new(1.0, 0.0, 1.0),
            DVec3::new(1.0, 1.0, 1.0),
            // a thin strip beyond y = 1 folded up
            DVec3::new(0.0, 1.0, w),
            DVec3::new(1.0, 1.0, w),
        ];
        let triangles = vec![
            [0, 1, 2],
            [0, 2, 3],
            [1, 4, 5],
            [1, 5, 2],
            [3, 2, 7],
            [3, 7, 6],
        ];
        let mesh = Mesh {
            positions,
            triangles,
            triangle_piece: vec![0, 0, 1, 1, 2, 2],
            pieces: vec![piece(0), piece(1), piece(2)],
        };
        let params = Params {
            t: 0.01,
            alpha_deg: 30.0,
            ..Params::default()
        };
        let r = measure_surface(&mesh, None, &params, 1e-9);
        assert_eq!(r.planar_faces, 3);
        assert_eq!(r.arrises, 2);
        assert!((r.min_arris.unwrap_or(0.0) - 1.0).abs() < 1e-12);
        assert!(r.short_arrises.is_empty());
        // the strip's polygon is 1 × w: four right angles, nothing sharp
        assert!(r.sharp_corners.is_empty(), "{:?}", r.sharp_corners);
    }

    #[test]
    fn sliver_face_has_a_sharp_corner() {
        // a big face and a thin wedge standing up from its edge 1-2: the wedge's corner
        // at 2 is below α
        let p = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
        let positions = vec![
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(1.0, 1.0, 0.0),
            p(0.0, 1.0, 0.0),
            p(1.0, 0.0, 0.005),
        ];
        let triangles = vec![[0, 1, 2], [0, 2, 3], [1, 4, 2]];
        let mesh = Mesh {
            positions,
            triangles,
            triangle_piece: vec![0, 0, 1],
            pieces: vec![piece(0), piece(1)],
        };
        let params = Params {
            t: 0.01,
            alpha_deg: 10.0,
            ..Params::default()
        };
        let r = measure_surface(&mesh, None, &params, 1e-9);
        assert_eq!(r.planar_faces, 2);
        assert_eq!(r.sharp_corners.len(), 1, "{:?}", r.sharp_corners);
        assert!((r.sharp_corners[0].angle_deg - 0.005f64.datan2(1.0).to_degrees()).abs() < 1e-9);
        assert_eq!(r.sharp_corners[0].pieces[0].step, 1);
    }

    #[test]
    fn short_arris_names_its_pieces() {
        // the flat face's edge x = 1 is split at y = 0.005; a wedge stands on the short part
        let p = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
        let positions = vec![
            p(0.0, 0.0, 0.0),
            p(1.0, 0.0, 0.0),
            p(1.0, 1.0, 0.0),
            p(0.0, 1.0, 0.0),
            p(1.0, 0.0, 0.01),
            p(1.0, 0.005, 0.0),
        ];
        let triangles = vec![[0, 1, 5], [0, 5, 2], [0, 2, 3], [1, 4, 5]];
        let mesh = Mesh {
            positions,
            triangles,
            triangle_piece: vec![0, 0, 0, 1],
            pieces: vec![piece(0), piece(1)],
        };
        let params = Params {
            t: 0.01,
            alpha_deg: 10.0,
            ..Params::default()
        };
        let r = measure_surface(&mesh, None, &params, 1e-9);
        assert_eq!(r.arrises, 1);
        assert_eq!(r.short_arrises.len(), 1);
        let a = &r.short_arrises[0];
        assert!((a.length - 0.005).abs() < 1e-12);
        assert_eq!((a.sides[0][0].step, a.sides[1][0].step), (0, 1));
        assert!(r.sharp_corners.is_empty(), "{:?}", r.sharp_corners);
    }
}
