//! Building a corner skeleton from what a user wrote (§6.1): validation and the
//! normalisation of the cyclic order.
//!
//! Convention (docs/ALGORITHM.md "Frames"): the edges wind counter-clockwise around the
//! *outward* direction `w = −normalize(Σ e_k)` (right-hand rule), so that for a convex
//! corner `e_i × e_{i+1}` points out of the building. A list that winds the other way
//! is the same corner: it is reversed (edge 0 stays first) and the caller gets the
//! permutation so that per-edge assignments follow their edge.

use crate::geom::DetMath;
use glam::DVec3;

use super::{CornerSkeleton, SkeletonError};
use crate::config::ExplicitSkeleton;

/// Two unit directions closer than this are the same direction.
use crate::tolerance::EPS_ANGLE as SAME_DIRECTION;
/// |sin| below which three directions are taken as coplanar, or a face as flat.
use crate::tolerance::EPS_ANGLE as COPLANAR;
/// A direction vector shorter than this is "zero length".
use crate::tolerance::NEAR_ZERO as ZERO_LENGTH;

fn invalid(place: impl Into<String>, message: impl Into<String>) -> SkeletonError {
    SkeletonError::Invalid {
        place: place.into(),
        message: message.into(),
    }
}

/// A validated skeleton and, for each of its edges, the index of that edge in the
/// list as given (`order[i]` = given index of normalised edge `i`).
#[derive(Debug, Clone, PartialEq)]
pub struct NormalisedSkeleton {
    pub skeleton: CornerSkeleton,
    /// Per skeleton edge, the written index of the edge; for a virtual edge (below), the
    /// written index of the reflex face it splits.
    pub order: Vec<usize>,
    /// Per skeleton edge: a *virtual* flat edge (θ = 180°) along the bisector of a reflex
    /// face's angle, which splits that face in two faces of less than 180° each
    /// (docs/ALGORITHM.md, "Re-entrant edges"). All false without reflex faces.
    pub virtual_edges: Vec<bool>,
}

impl NormalisedSkeleton {
    /// Whether the corner has virtual edges (a written face was reflex).
    pub fn has_virtual_edges(&self) -> bool {
        self.virtual_edges.iter().any(|&v| v)
    }
}

/// The per-edge scales of a written skeleton (`ExplicitSkeleton::scales`, one per written
/// edge, each in (0, 1]) in the normalised order; a virtual edge takes the larger of its
/// two nearest real edges' (it carries the reflex face's plain section only, so any d fits
/// it).
fn normalised_scales(scales: &[f64], k: &NormalisedSkeleton) -> Result<Vec<f64>, SkeletonError> {
    let written = scales.len();
    let real = k.virtual_edges.iter().filter(|v| !**v).count();
    if written != real {
        return Err(invalid(
            "skeleton.scales",
            format!("{written} scales for {real} edges: one per edge"),
        ));
    }
    if let Some((j, s)) = scales
        .iter()
        .enumerate()
        .find(|(_, s)| !(s.is_finite() && **s > 0.0 && **s <= 1.0))
    {
        return Err(invalid(
            format!("skeleton.scales[{j}]"),
            format!("must lie in (0, 1], found {s}"),
        ));
    }
    let n = k.order.len();
    let own = |i: usize| (!k.virtual_edges[i]).then(|| scales[k.order[i]]);
    Ok((0..n)
        .map(|i| {
            own(i).unwrap_or_else(|| {
                let before = own(nearest_real(&k.virtual_edges, i, n - 1)).unwrap_or(1.0);
                let after = own(nearest_real(&k.virtual_edges, i, 1)).unwrap_or(1.0);
                before.max(after)
            })
        })
        .collect())
}

/// The first real edge from `i` stepping by `step` (1: forward, n − 1: backward) round the
/// normalised edges (`i` itself when every other edge is virtual): a reflex face split in
/// three parts has two virtual edges side by side.
pub(crate) fn nearest_real(virtual_edges: &[bool], i: usize, step: usize) -> usize {
    let n = virtual_edges.len();
    let mut j = (i + step) % n;
    while virtual_edges[j] && j != i {
        j = (j + step) % n;
    }
    j
}

/// A reflex face wider than this (radians) is split in three parts along its edges' lines
/// through the top when the skeleton asks for it (`ExplicitSkeleton::reflex_along_edges`):
/// above it the three parts' widest, max(λ − 180°, 360° − λ), is narrower than the
/// bisector's halves, λ/2.
const THREE_PARTS_ABOVE: f64 = 4.0 * std::f64::consts::FRAC_PI_3;

impl CornerSkeleton {
    /// Validate and normalise a skeleton written in a configuration. Places are named
    /// `skeleton.top`, `skeleton.edges`, `skeleton.edges[k]` (k as given).
    pub fn from_spec(spec: &ExplicitSkeleton) -> Result<NormalisedSkeleton, SkeletonError> {
        let top = DVec3::from_array(spec.top);
        let edges: Vec<DVec3> = spec.edges.iter().map(|e| DVec3::from_array(*e)).collect();
        // A kept order (reflex faces, or every edge re-entrant) is the outside's
        // counter-clockwise order as written; `split_reflex` with no reflex face keeps it
        // and splits nothing.
        let mut k = if spec.reflex_faces.is_empty() && !spec.keep_order {
            CornerSkeleton::normalised(top, &edges)
        } else {
            CornerSkeleton::split_reflex_by(
                top,
                &edges,
                &spec.reflex_faces,
                spec.reflex_along_edges,
            )
        }?;
        if !spec.scales.is_empty() {
            k.skeleton.scales = normalised_scales(&spec.scales, &k)?;
        }
        Ok(k)
    }

    /// A corner with reflex faces (angle at the top > 180°), written in its own cyclic
    /// order: seen from outside, face k turns from edge k to edge k+1 counter-clockwise
    /// (right-hand rule about its outward normal), so the order is kept as written (its
    /// reverse is the complementary solid). Each reflex face k is split by a virtual edge
    /// along the bisector of its angle, `v = −normalize(e_k + e_{k+1})`, into two faces of
    /// λ_k/2 < 180° each; then `e_i × e_{i+1}` is the outward normal of every face and
    /// every module works on the split skeleton unchanged.
    pub fn split_reflex(
        top: DVec3,
        edges: &[DVec3],
        reflex_faces: &[u32],
    ) -> Result<NormalisedSkeleton, SkeletonError> {
        CornerSkeleton::split_reflex_by(top, edges, reflex_faces, false)
    }

    /// `split_reflex`, and with `along_edges` a reflex face wider than 240° split in three
    /// parts by virtual edges along −e_{k+1} and −e_k (its edges' lines carried through the
    /// top) instead of at its bisector: at the inner corner of an L (λ ≈ 270°) three parts
    /// of about 90° instead of two of 135°. A detail's overhang beyond its edge (a coping,
    /// an eave) lands tan(λ_part/2) times its offset beyond d along that edge in the part
    /// beside it (2.4 times at 135°, once at 90°), and the corner's pieces must stay within
    /// the edge's share (docs/ALGORITHM.md, "Re-entrant edges", "Three parts").
    pub fn split_reflex_by(
        top: DVec3,
        edges: &[DVec3],
        reflex_faces: &[u32],
        along_edges: bool,
    ) -> Result<NormalisedSkeleton, SkeletonError> {
        let unit = unit_edges(top, edges)?;
        let n = unit.len();
        let mut reflex = vec![false; n];
        for (j, &k) in reflex_faces.iter().enumerate() {
            let k = k as usize;
            if k >= n || reflex[k] {
                return Err(invalid(
                    format!("skeleton.reflex_faces[{j}]"),
                    format!("must name each face once, 0 ≤ face < {n}, found {k}"),
                ));
            }
            reflex[k] = true;
        }
        let (mut out, mut order, mut virtual_edges) = (Vec::new(), Vec::new(), Vec::new());
        for k in 0..n {
            out.push(unit[k]);
            order.push(k);
            virtual_edges.push(false);
            if reflex[k] {
                let sum = unit[k] + unit[(k + 1) % n];
                if sum.length() < COPLANAR {
                    return Err(invalid(
                        format!("skeleton.edges[{k}], skeleton.edges[{}]", (k + 1) % n),
                        "a reflex face whose edges are opposite (angle 180°) has no bisector to split it",
                    ));
                }
                let lambda =
                    std::f64::consts::TAU - crate::geom::angle_between(unit[k], unit[(k + 1) % n]);
                // Along the edges' lines only where no other edge runs there (an edge
                // carried straight on through the top would be a virtual edge's twin).
                let free = |v: DVec3| unit.iter().all(|e| (*e - v).length() >= SAME_DIRECTION);
                let lines = [-unit[(k + 1) % n], -unit[k]];
                let splits: Vec<DVec3> = if along_edges
                    && lambda > THREE_PARTS_ABOVE
                    && lines.iter().all(|v| free(*v))
                {
                    lines.to_vec()
                } else {
                    vec![-sum.normalize()]
                };
                for v in splits {
                    out.push(v);
                    order.push(k);
                    virtual_edges.push(true);
                }
            }
        }
        for (i, v) in out.iter().enumerate().filter(|(i, _)| virtual_edges[*i]) {
            if let Some(j) = out
                .iter()
                .enumerate()
                .position(|(j, e)| j != i && (*e - *v).length() < SAME_DIRECTION)
            {
                return Err(invalid(
                    format!("skeleton.reflex_faces (face {})", order[i]),
                    format!("the bisector of the reflex face runs along skeleton.edges[{}]: the face is not reflex there", order[j]),
                ));
            }
        }
        let skeleton = CornerSkeleton {
            top,
            edges: out,
            scales: Vec::new(),
        };
        let m = skeleton.n();
        for i in 0..m {
            let lambda = crate::geom::angle_between(skeleton.edges[i], skeleton.edges[(i + 1) % m]);
            if lambda.dsin() < COPLANAR {
                return Err(invalid(
                    format!(
                        "skeleton.edges[{}], skeleton.edges[{}]",
                        order[i],
                        order[(i + 1) % m]
                    ),
                    format!(
                        "the face between these edges is degenerate (face angle {:.6}°)",
                        lambda.to_degrees()
                    ),
                ));
            }
        }
        Ok(NormalisedSkeleton {
            skeleton,
            order,
            virtual_edges,
        })
    }

    /// Validate and normalise: any positive lengths, either cyclic direction.
    pub fn normalised(top: DVec3, edges: &[DVec3]) -> Result<NormalisedSkeleton, SkeletonError> {
        let unit = unit_edges(top, edges)?;
        let n = unit.len();
        let order = cyclic_order(&unit)?;
        let skeleton = CornerSkeleton {
            top,
            edges: order.iter().map(|&k| unit[k]).collect(),
            scales: Vec::new(),
        };
        for i in 0..n {
            let lambda = crate::geom::angle_between(skeleton.edges[i], skeleton.edges[(i + 1) % n]);
            if lambda.dsin() < COPLANAR {
                return Err(invalid(
                    format!(
                        "skeleton.edges[{}], skeleton.edges[{}]",
                        order[i],
                        order[(i + 1) % n]
                    ),
                    format!(
                        "the face between these edges is degenerate (face angle {:.6}°)",
                        lambda.to_degrees()
                    ),
                ));
            }
        }
        let virtual_edges = vec![false; n];
        Ok(NormalisedSkeleton {
            skeleton,
            order,
            virtual_edges,
        })
    }
}

/// The faces (k between edges k and k+1) that are reflex, given each face's outward
/// normal where known: the normal points against `e_k × e_{k+1}` (a face swept the long
/// way round). For the `reflex_faces` of a model corner (`skeleton::extract` walks the
/// fan, so its order is the outside's counter-clockwise order).
pub fn reflex_faces_of(edges: &[DVec3], normals: &[Option<DVec3>]) -> Vec<u32> {
    let n = edges.len();
    (0..n)
        .filter(|&k| {
            normals.get(k).copied().flatten().is_some_and(|normal| {
                crate::geom::triple_sign(normal, edges[k], edges[(k + 1) % n])
                    == std::cmp::Ordering::Less
            })
        })
        .map(|k| k as u32)
        .collect()
}

impl super::extract::BuildingCorner {
    /// Whether the model says every edge of the corner is re-entrant (a lower roof meeting
    /// two walls of a taller part, a room's inner corner): the air, not the material,
    /// fills the cone of its edges, so the cyclic-order normalisation (outside = −Σe)
    /// would read the air's corner; its written order, the outside's counter-clockwise
    /// order, is kept instead (`ExplicitSkeleton::keep_order`, docs/ALGORITHM.md §13,
    /// "Corners whose edges are all re-entrant"). False where a convexity is unknown.
    pub fn all_reentrant(&self) -> bool {
        self.convex.len() == self.edges.len() && self.convex.iter().all(|&cv| !cv)
    }

    /// Two neighbouring edges of the corner (written k and k+1) that join the same two
    /// corners, with the face between them: that face is a sliver of the model, no wider
    /// at this corner than the two edges' directions differ (a ledge of zero width between
    /// a wall's foot and the ground's outline). Named where the corner is refused.
    pub fn twin_edges(
        &self,
        building: &super::extract::BuildingSkeleton,
    ) -> Option<(u32, u32, Option<u32>)> {
        let n = self.edges.len();
        let ends = |k: usize| {
            let mut c = building.edges.get(self.edges[k] as usize)?.corners;
            c.sort();
            c.iter().all(|x| x.is_some()).then_some(c)
        };
        (0..n).find_map(|k| {
            let j = (k + 1) % n;
            (ends(k).is_some() && ends(k) == ends(j)).then(|| {
                (
                    self.edges[k],
                    self.edges[j],
                    self.faces.get(k).copied().flatten(),
                )
            })
        })
    }

    /// The corner's reflex faces (for `ExplicitSkeleton::reflex_faces`), from the normals
    /// of the building faces round it.
    pub fn reflex_faces(&self, building: &super::extract::BuildingSkeleton) -> Vec<u32> {
        let normals: Vec<Option<DVec3>> = self
            .faces
            .iter()
            .map(|f| {
                f.and_then(|f| building.faces.get(f as usize))
                    .map(|face| face.normal)
            })
            .collect();
        reflex_faces_of(&self.skeleton.edges, &normals)
    }
}

/// The checks every written corner skeleton passes (a finite top, at least three finite
/// edges of non-zero length, no two in one direction, not all in one plane), and its edge
/// directions as unit vectors in the written order.
fn unit_edges(top: DVec3, edges: &[DVec3]) -> Result<Vec<DVec3>, SkeletonError> {
    if !top.is_finite() {
        return Err(invalid(
            "skeleton.top",
            "coordinates must be finite numbers (no NaN or infinity)",
        ));
    }
    let n = edges.len();
    if n < 3 {
        return Err(invalid(
            "skeleton.edges",
            format!("a corner needs at least 3 edges, found {n}"),
        ));
    }
    let mut unit = Vec::with_capacity(n);
    for (k, e) in edges.iter().enumerate() {
        if !e.is_finite() {
            return Err(invalid(
                format!("skeleton.edges[{k}]"),
                "coordinates must be finite numbers (no NaN or infinity)",
            ));
        }
        let len = e.length();
        if len.is_nan() || len <= ZERO_LENGTH || !len.is_finite() {
            return Err(invalid(
                format!("skeleton.edges[{k}]"),
                "the edge direction has zero length",
            ));
        }
        unit.push(*e / len);
    }
    for a in 0..n {
        for b in a + 1..n {
            if (unit[a] - unit[b]).length() < SAME_DIRECTION {
                return Err(invalid(
                    format!("skeleton.edges[{b}]"),
                    format!("has the same direction as skeleton.edges[{a}]"),
                ));
            }
        }
    }
    check_not_coplanar(&unit)?;
    Ok(unit)
}

/// All edges in one plane (or on one line) span no corner.
fn check_not_coplanar(unit: &[DVec3]) -> Result<(), SkeletonError> {
    // The pair with the largest cross product defines the candidate plane.
    let mut best = (0, 1, 0.0);
    for a in 0..unit.len() {
        for b in a + 1..unit.len() {
            let c = unit[a].cross(unit[b]).length();
            if c > best.2 {
                best = (a, b, c);
            }
        }
    }
    if best.2 < COPLANAR {
        return Err(invalid(
            "skeleton.edges",
            "all edges lie on one line: they span no corner",
        ));
    }
    let normal = unit[best.0].cross(unit[best.1]) / best.2;
    if unit.iter().all(|e| e.dot(normal).abs() < COPLANAR) {
        return Err(invalid(
            "skeleton.edges",
            "all edges lie in one plane: they span no corner",
        ));
    }
    Ok(())
}

/// The permutation that makes the edges wind once counter-clockwise around the outward
/// direction; an error when they do not wind exactly once in either direction.
fn cyclic_order(unit: &[DVec3]) -> Result<Vec<usize>, SkeletonError> {
    let n = unit.len();
    let sum: DVec3 = unit.iter().copied().sum();
    if sum.length() < SAME_DIRECTION {
        return Err(invalid(
            "skeleton.edges",
            "the edges have no mean direction (they surround the top on all sides)",
        ));
    }
    let outward = -sum.normalize();
    let projected: Vec<_> = unit.iter().map(|e| *e - outward * e.dot(outward)).collect();
    for (k, p) in projected.iter().enumerate() {
        if p.length() < COPLANAR {
            return Err(invalid(
                format!("skeleton.edges[{k}]"),
                "points along the corner's mean direction: the cyclic order is undefined",
            ));
        }
    }
    let mut total = 0.0;
    let mut sign = 0.0;
    for k in 0..n {
        let (p, q) = (projected[k], projected[(k + 1) % n]);
        let step = p.cross(q).dot(outward).datan2(p.dot(q));
        // Why the order fails, named: a model corner refused here is most often a sliver
        // of the model, not a saddle (docs/ALGORITHM.md §13, "What remains").
        let why = if step.abs() < COPLANAR {
            Some(format!("seen from outside, skeleton.edges[{k}] and skeleton.edges[{}] point the same way ({:.4}° apart): a face of no width between them (a sliver of the model)", (k + 1) % n, step.abs().to_degrees()))
        } else if std::f64::consts::PI - step.abs() < COPLANAR {
            Some(format!("seen from outside, skeleton.edges[{k}] and skeleton.edges[{}] are opposite ({:.4}° apart): a face of 180° between them as written (the corner on one straight line of edges, or the edges out of order)", (k + 1) % n, step.abs().to_degrees()))
        } else if sign != 0.0 && step.signum() != sign {
            Some(format!("the edges turn back at skeleton.edges[{}]: they do not wind once around the corner's mean direction (a saddle, or a self-crossing order)", (k + 1) % n))
        } else {
            None
        };
        if let Some(why) = why {
            return Err(invalid(
                format!("skeleton.edges[{}]", (k + 1) % n),
                format!("edges not in cyclic order: {why}"),
            ));
        }
        sign = step.signum();
        total += step;
    }
    let turns = total / std::f64::consts::TAU;
    if (turns.abs() - 1.0).abs() > crate::tolerance::LOOSE_RELATIVE {
        return Err(invalid(
            "skeleton.edges",
            format!("edges not in cyclic order: they wind {:.0} times around the corner's mean direction instead of once", turns.abs()),
        ));
    }
    if total > 0.0 {
        Ok((0..n).collect())
    } else {
        Ok(std::iter::once(0).chain((1..n).rev()).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(edges: &[[f64; 3]]) -> ExplicitSkeleton {
        ExplicitSkeleton {
            top: [0.0; 3],
            edges: edges.to_vec(),
            reflex_faces: Vec::new(),
            scales: Vec::new(),
            keep_order: false,
            reflex_along_edges: false,
        }
    }

    #[test]
    fn cube_keeps_its_order_and_reversed_cube_is_normalised() {
        let k = CornerSkeleton::from_spec(&spec(&[[-1., 0., 0.], [0., -2., 0.], [0., 0., -3.]]))
            .unwrap();
        assert_eq!(k.order, vec![0, 1, 2]);
        assert!((k.skeleton.edges[1] + DVec3::Y).length() < 1e-15);
        let r = CornerSkeleton::from_spec(&spec(&[[-1., 0., 0.], [0., 0., -1.], [0., -1., 0.]]))
            .unwrap();
        assert_eq!(r.order, vec![0, 2, 1]);
        assert_eq!(r.skeleton.edges, k.skeleton.edges);
    }

    fn place_of(e: SkeletonError) -> String {
        match e {
            SkeletonError::Invalid { place, .. } => place,
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn a_reflex_face_is_split_by_its_bisector_and_the_order_is_kept() {
        // The inner top corner of an L: −z (re-entrant), +y, +x; the roof (face 1) is 270°.
        let mut s = spec(&[[0., 0., -1.], [0., 1., 0.], [1., 0., 0.]]);
        s.reflex_faces = vec![1];
        let k = CornerSkeleton::from_spec(&s).unwrap();
        assert_eq!(k.order, vec![0, 1, 1, 2]);
        assert_eq!(k.virtual_edges, vec![false, false, true, false]);
        let v = -DVec3::new(1.0, 1.0, 0.0).normalize();
        assert!((k.skeleton.edges[2] - v).length() < 1e-15);
        // every face's e_i × e_{i+1} is its outward normal: walls +x, +y, both roof halves +z
        let normals: Vec<DVec3> = (0..4).map(|i| k.skeleton.face_frame(i).normal).collect();
        for (n, want) in normals.iter().zip([DVec3::X, DVec3::Z, DVec3::Z, DVec3::Y]) {
            assert!((*n - want).length() < 1e-12, "{normals:?}");
        }
        assert!((k.skeleton.theta(0).to_degrees() - 270.0).abs() < 1e-9);
        assert!((k.skeleton.theta(2).to_degrees() - 180.0).abs() < 1e-9);
        // the flat edge's bisector plane contains the edge and the roof normal
        let m = k.skeleton.bisector_normal(2);
        assert!(m.dot(v).abs() < 1e-12 && m.dot(DVec3::Z).abs() < 1e-12 && m.is_normalized());
    }

    #[test]
    fn a_kept_order_reads_every_edge_re_entrant() {
        // A lower roof meeting two walls of a taller part: edges +x, +y, +z written in the
        // outside's counter-clockwise order (e_0 × e_1 = +z, the roof's outward normal).
        let mut s = spec(&[[1., 0., 0.], [0., 1., 0.], [0., 0., 1.]]);
        let plain = CornerSkeleton::from_spec(&s).unwrap();
        // normalised: the air's octant read as the material, every edge at 90°
        assert_eq!(plain.order, vec![0, 2, 1]);
        s.keep_order = true;
        let kept = CornerSkeleton::from_spec(&s).unwrap();
        assert_eq!(kept.order, vec![0, 1, 2]);
        assert!(!kept.has_virtual_edges());
        for i in 0..3 {
            assert!((plain.skeleton.theta(i).to_degrees() - 90.0).abs() < 1e-9);
            assert!((kept.skeleton.theta(i).to_degrees() - 270.0).abs() < 1e-9);
            assert_eq!(
                kept.skeleton.convexity(i),
                super::super::Convexity::Reentrant
            );
        }
        let normals: Vec<DVec3> = (0..3).map(|i| kept.skeleton.face_frame(i).normal).collect();
        for (n, want) in normals.iter().zip([DVec3::Z, DVec3::X, DVec3::Y]) {
            assert!((*n - want).length() < 1e-12, "{normals:?}");
        }
    }

    #[test]
    fn bad_reflex_faces_are_named() {
        let mut s = spec(&[[0., 0., -1.], [0., 1., 0.], [1., 0., 0.]]);
        s.reflex_faces = vec![1, 1];
        assert_eq!(
            place_of(CornerSkeleton::from_spec(&s).unwrap_err()),
            "skeleton.reflex_faces[1]"
        );
        s.reflex_faces = vec![5];
        assert_eq!(
            place_of(CornerSkeleton::from_spec(&s).unwrap_err()),
            "skeleton.reflex_faces[0]"
        );
        // a reflex face between opposite edges has no bisector
        let mut s = spec(&[[0., 0., -1.], [0., 1., 0.], [0., -1., 0.], [1., 0., 0.]]);
        s.reflex_faces = vec![1];
        assert!(CornerSkeleton::from_spec(&s)
            .unwrap_err()
            .to_string()
            .contains("opposite"));
        // a reflex face's bisector along another edge
        let mut s = spec(&[[0., 0., -1.], [0., 1., 0.], [1., 0., 0.], [-1., -1., 0.]]);
        s.reflex_faces = vec![1];
        assert_eq!(
            place_of(CornerSkeleton::from_spec(&s).unwrap_err()),
            "skeleton.reflex_faces (face 1)"
        );
    }

    #[test]
    fn bad_skeletons_name_the_place() {
        assert_eq!(
            place_of(
                CornerSkeleton::from_spec(&spec(&[[-1., 0., 0.], [0., -1., 0.]])).unwrap_err()
            ),
            "skeleton.edges"
        );
        assert_eq!(
            place_of(
                CornerSkeleton::from_spec(&spec(&[
                    [-1., 0., 0.],
                    [0., f64::NAN, 0.],
                    [0., 0., -1.]
                ]))
                .unwrap_err()
            ),
            "skeleton.edges[1]"
        );
        assert_eq!(
            place_of(
                CornerSkeleton::from_spec(&spec(&[[-1., 0., 0.], [0., 0., 0.], [0., 0., -1.]]))
                    .unwrap_err()
            ),
            "skeleton.edges[1]"
        );
        assert_eq!(
            place_of(
                CornerSkeleton::from_spec(&spec(&[[-1., 0., 0.], [0., -1., 0.], [-2., 0., 0.]]))
                    .unwrap_err()
            ),
            "skeleton.edges[2]"
        );
        // coplanar: three directions in the plane z = 0
        assert_eq!(
            place_of(
                CornerSkeleton::from_spec(&spec(&[[-1., 0., 0.], [0., -1., 0.], [1., 1., 0.]]))
                    .unwrap_err()
            ),
            "skeleton.edges"
        );
        // a square pyramid listed as 0, 2, 1, 3: crosses itself
        let e = CornerSkeleton::from_spec(&spec(&[
            [1., 0., -1.],
            [-1., 0., -1.],
            [0., 1., -1.],
            [0., -1., -1.],
        ]))
        .unwrap_err();
        assert!(e.to_string().contains("cyclic order"), "{e}");
        assert!(e.to_string().contains("are opposite"), "{e}");
        // a regular pentagon pyramid listed 0, 1, 3, 2, 4: its order turns back at edge 3
        let p = |k: f64| {
            let a = k * std::f64::consts::TAU / 5.0;
            [a.dcos(), a.dsin(), -1.0]
        };
        let e = CornerSkeleton::from_spec(&spec(&[p(0.), p(1.), p(3.), p(2.), p(4.)])).unwrap_err();
        assert!(e.to_string().contains("turn back"), "{e}");
        // a straight line of edges through the corner (a face of 180° at it), named so
        let e = CornerSkeleton::from_spec(&spec(&[
            [0., 0., -1.],
            [0., 0., 1.],
            [1., 0., 0.],
            [0., 1., 0.],
        ]))
        .unwrap_err();
        assert_eq!(place_of(e.clone()), "skeleton.edges[1]");
        assert!(e.to_string().contains("are opposite"), "{e}");
        let mut s = spec(&[[-1., 0., 0.], [0., -1., 0.], [0., 0., -1.]]);
        s.top[2] = f64::INFINITY;
        assert_eq!(
            place_of(CornerSkeleton::from_spec(&s).unwrap_err()),
            "skeleton.top"
        );
    }
}
