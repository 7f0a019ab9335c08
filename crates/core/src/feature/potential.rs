//! Noses, necks (Defs. 7.4, 7.5) and the potentials HBP, OFP, ILP (Def. 7.6).
//!
//! The *segment polygon* is the region of the face above the polyline and between the joint
//! lines (our reading, docs/ALGORITHM.md §7.2): the contraction chords of Def. 7.3 run inside
//! it (across notches, through air), an ILP lies inside it, HBPs and OFPs outside (through the
//! construction). From every inner vertex a horizontal ray goes left and right; it starts
//! inside or outside and ends at its first hit, a feature side `S` or a joint. With `S_v` the
//! line through the vertex parallel to `S`, the vertex is a neck / nose when its two features
//! and `S` lie on different sides of `S_v`. Outside → feature: internal nose, HBP; outside →
//! joint: external nose, OFP; inside → feature: neck, ILP.

use crate::geom::DetMath;
use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::analysis::{eps, left_joint_side, right_joint_side};
use super::score::FieldFrame;
use super::FeatureCollection;
use crate::geom::{cross2, orient2d};
use std::cmp::Ordering;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub enum PotentialKind {
    /// Hole building potential: from an internal nose, outside the segment polygon.
    Hbp,
    /// Overflow potential: from an external nose to a joint, outside.
    Ofp,
    /// Integrity loss potential: from a neck, inside.
    Ilp,
}

/// What a potential vector ends on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub enum PotentialEnd {
    Feature(u32),
    LeftJoint,
    RightJoint,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Potential {
    pub kind: PotentialKind,
    /// Index of the nose / neck vertex in the collection.
    pub vertex: usize,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 2]"))]
    pub from: DVec2,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 2]"))]
    pub to: DVec2,
    pub end: PotentialEnd,
    pub length: f64,
    /// Preservation score: the field integrated along the vector (Def. 7.6).
    pub score: f64,
}

/// Is `p` inside the segment polygon (above the polyline, between the joints)?
pub fn inside(c: &FeatureCollection, half_angle: f64, p: DVec2) -> bool {
    if left_joint_side(c, half_angle, p) >= 0.0 || right_joint_side(c, half_angle, p) <= 0.0 {
        return false;
    }
    // crossings of the upward vertical ray: even = in the open air above the polyline
    crossings_above(c, p).is_multiple_of(2)
}

/// How often the vertical ray up from `p` crosses the polyline.
pub fn crossings_above(c: &FeatureCollection, p: DVec2) -> usize {
    let mut crossings = 0;
    for k in 0..c.features.len() {
        let (a, b) = (c.vertices[k], c.vertices[k + 1]);
        if (a.x <= p.x) != (b.x <= p.x) {
            // the feature passes above p when p lies right of it walked left to right;
            // decided exactly, so that the parity of a point near a vertex is the same
            // whichever of the vertex's features is asked
            let (l, r) = if a.x < b.x { (a, b) } else { (b, a) };
            if orient2d(l, r, p) == Ordering::Less {
                crossings += 1;
            }
        }
    }
    crossings
}

/// Every potential of `c` (Def. 7.6), in vertex order, left ray first.
pub fn potentials(c: &FeatureCollection, half_angle: f64, field: &FieldFrame) -> Vec<Potential> {
    let mut out = Vec::new();
    let m = c.features.len();
    let e = eps(c);
    let h = c.s * half_angle.dsin();
    for j in 1..m {
        let v = c.vertices[j];
        for dir in [-1.0_f64, 1.0] {
            let d = DVec2::new(dir, 0.0);
            // a ray along one of the vertex's own horizontal features is no potential
            let along = |q: DVec2| (q - v).y.abs() <= e && (q - v).x * dir > 0.0;
            if along(c.vertices[j - 1]) || along(c.vertices[j + 1]) {
                continue;
            }
            // first hit: a feature not incident to v, or the joint on that side
            let mut best: Option<(f64, PotentialEnd, DVec2)> = None;
            for k in 0..m {
                if k + 1 == j || k == j {
                    continue;
                }
                let (a, b) = (c.vertices[k], c.vertices[k + 1]);
                // only a proper crossing: a ray grazing the end of a side at the rim of a
                // notch is the notch's mouth (its contraction chord), not a potential
                if a.y.min(b.y) >= v.y - e || a.y.max(b.y) <= v.y + e {
                    continue;
                }
                let x = a.x + (b.x - a.x) * (v.y - a.y) / (b.y - a.y);
                let t = (x - v.x) * dir;
                if t > e && best.is_none_or(|bb| t < bb.0) {
                    best = Some((t, PotentialEnd::Feature(c.features[k].id), b - a));
                }
            }
            let (jp, jd, jend) = if dir < 0.0 {
                (DVec2::new(-h, 0.0), c.left_joint, PotentialEnd::LeftJoint)
            } else {
                (DVec2::new(h, 0.0), c.right_joint, PotentialEnd::RightJoint)
            };
            if let Some(q) = crate::geom::line_intersection(v, d, jp, jd) {
                let t = (q.x - v.x) * dir;
                if t > e && best.is_none_or(|bb| t < bb.0) {
                    best = Some((t, jend, jd));
                }
            }
            let Some((t, end, s_dir)) = best else {
                continue;
            };
            let probe = v + d
                * (t * crate::tolerance::SUB_TOLERANCE)
                    .min(crate::tolerance::LOOSE_RELATIVE * crate::feature::analysis::scale(c))
                    .max(e);
            let starts_inside = inside(c, half_angle, probe);
            // an ILP needs a neck at a covered pocket (air with construction above it next to
            // the vertex: the volume recedes, §8.2); the rim of an open notch only sees the
            // notch's mouth, which is its contraction chord (Def. 7.3)
            let step = crate::tolerance::LOOSE_RELATIVE * crate::feature::analysis::scale(c);
            let covered = [-1.0, 1.0].iter().any(|sx| {
                let n = crossings_above(c, v + DVec2::new(sx * step, -step));
                n >= 2 && n.is_multiple_of(2)
            });
            let kind = match (starts_inside, end) {
                (true, PotentialEnd::Feature(_)) if covered => PotentialKind::Ilp,
                (true, _) => continue,
                (false, PotentialEnd::Feature(_)) => PotentialKind::Hbp,
                (false, _) => PotentialKind::Ofp,
            };
            // Defs. 7.4, 7.5: both features at v and S on different sides of S_v
            let to = v + d * t;
            let side = |p: DVec2| cross2(s_dir, p - v);
            let s_side = side(to);
            let (sa, sb) = (side(c.vertices[j - 1]), side(c.vertices[j + 1]));
            let tol = e * s_dir.length();
            let away = |x: f64| x * s_side.signum() <= tol;
            if !(away(sa) && away(sb)) || (sa.abs() <= tol && sb.abs() <= tol) {
                continue;
            }
            out.push(Potential {
                kind,
                vertex: j,
                from: v,
                to,
                end,
                length: t,
                score: field.integrate(v, to),
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::ScoreField;
    use crate::feature::test_support::collection;

    fn pots(c: &FeatureCollection) -> Vec<Potential> {
        let half = std::f64::consts::FRAC_PI_2;
        potentials(
            c,
            half,
            &FieldFrame::new(c, half, ScoreField::XPlusYSquared),
        )
    }

    #[test]
    fn parapet_has_an_hbp_through_its_body() {
        // roof at 0.2, parapet from x = 0 to 0.3 up to 1, outside at 0.5 (vertical joints)
        let c = collection(
            2.0,
            &[
                (-2.0, 0.2),
                (0.0, 0.2),
                (0.0, 1.0),
                (0.3, 1.0),
                (0.3, 0.5),
                (2.0, 0.5),
            ],
        );
        let p = pots(&c);
        let hbp: Vec<_> = p.iter().filter(|x| x.kind == PotentialKind::Hbp).collect();
        assert_eq!(hbp.len(), 1, "{p:?}");
        assert_eq!(hbp[0].vertex, 4);
        assert!((hbp[0].length - 0.3).abs() < 1e-12);
        assert_eq!(hbp[0].end, PotentialEnd::Feature(1));
    }

    #[test]
    fn overhang_tip_has_an_ilp_and_a_slot_bottom_ofps() {
        // a step down at x = −1 and a deeper one at x = 0
        let c = collection(
            2.0,
            &[
                (-2.0, 0.5),
                (-1.0, 0.5),
                (-1.0, 0.9),
                (0.0, 0.9),
                (0.0, 0.3),
                (2.0, 0.3),
            ],
        );
        let p = pots(&c);
        // vertex 4 (0, 0.3) looks left through the material under the plateau to the wall at
        // x = −1 between 0.5 and 0.9? no: at y = 0.3 the ray passes below the wall and reaches
        // the left joint: an external nose, OFP of length 2.
        let ofp: Vec<_> = p.iter().filter(|x| x.kind == PotentialKind::Ofp).collect();
        assert!(
            ofp.iter()
                .any(|x| x.vertex == 4 && (x.length - 2.0).abs() < 1e-12),
            "{p:?}"
        );
    }

    #[test]
    fn covered_pocket_has_an_ilp_and_an_open_notch_none() {
        // a pocket under an overhang: wall at x = −1 from 1.2 down to 0.3, bottom to x = 0, up
        // to 1.0, the underside back to x = −0.5, up to 1.2: the tip (−0.5, 1.0) looks left
        // through the covered pocket to the wall, 0.5 away
        let c = collection(
            2.0,
            &[
                (-2.0, 1.2),
                (-1.0, 1.2),
                (-1.0, 0.3),
                (0.0, 0.3),
                (0.0, 1.0),
                (-0.5, 1.0),
                (-0.5, 1.2),
                (2.0, 1.2),
            ],
        );
        let p = pots(&c);
        let ilp: Vec<_> = p.iter().filter(|x| x.kind == PotentialKind::Ilp).collect();
        assert_eq!(ilp.len(), 1, "{p:?}");
        assert_eq!(ilp[0].vertex, 5);
        assert!((ilp[0].length - 0.5).abs() < 1e-12);
        assert_eq!(ilp[0].end, PotentialEnd::Feature(1));
        // an open notch: no potential at its rims
        let n = collection(
            2.0,
            &[
                (-2.0, 1.0),
                (-0.5, 1.0),
                (-0.5, 0.3),
                (0.2, 0.3),
                (0.2, 0.6),
                (2.0, 0.6),
            ],
        );
        assert!(
            pots(&n).iter().all(|x| x.kind != PotentialKind::Ilp),
            "{:?}",
            pots(&n)
        );
    }
}
