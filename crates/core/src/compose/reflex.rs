//! Reflex faces (docs/ALGORITHM.md, "Re-entrant edges"): a face whose angle at the top
//! exceeds 180° (the roof at the inner corner of an L-shaped building) has no segment
//! plane through its two edges' points that stays inside it (Def. 7.1): the chord runs
//! through the air. It is split by a *virtual* flat edge along the bisector of its angle
//! (`skeleton::CornerSkeleton::split_reflex`), and the virtual edge carries the face's own
//! build-up: a straight section at θ = 180° at the height of the adjoining free ends, so
//! the composition (§6.2–6.3), the contraction (§8) and the solution (§7.3) see two
//! ordinary faces whose common joint line is normal to their base lines (φ = 90°).

use glam::DVec2;

use crate::detail::{distance_to_axis2, Contour, Detail, Orientation, SegmentDescriptor};

/// Height of edge `detail`'s free end in the face after the edge (axis 1: the first
/// point of the envelope) — `None` without an envelope.
pub fn free_end_height_axis1(detail: &Detail) -> Option<f64> {
    detail.contours.first()?.points.first().map(|p| p.y)
}

/// Height of the free end in the face before the edge (axis 2: the last point of the
/// envelope, its distance outside axis 2).
pub fn free_end_height_axis2(detail: &Detail) -> Option<f64> {
    let p = detail.contours.first()?.points.last()?;
    Some(distance_to_axis2(*p, detail.theta_deg.to_radians()))
}

/// The section of a plain face at a virtual flat edge: a straight line at height `h`
/// (the higher of the two free ends it meets; the join of §6.3 steps down to a lower
/// one), `reach` to both sides of v0, classed `=` then `|` (at θ = 180° both axes are
/// one line), crossing the outward bisector (the face normal) at (0, h).
pub fn flat_detail(name: String, h: f64, reach: f64) -> Detail {
    Detail {
        name,
        theta_deg: 180.0,
        contours: vec![Contour {
            name: Some("envelope".into()),
            points: vec![
                DVec2::new(reach, h),
                DVec2::new(0.0, h),
                DVec2::new(-reach, h),
            ],
            segments: vec![
                SegmentDescriptor::plain(Orientation::ParallelAxis1),
                SegmentDescriptor::plain(Orientation::ParallelAxis2),
            ],
        }],
        description: Some(
            "virtual flat edge splitting a reflex face: the face's plain build-up".into(),
        ),
        instances: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::detail::bisector_crossings;

    #[test]
    fn the_flat_section_crosses_the_face_normal_once_at_its_height() {
        let d = flat_detail("flat".into(), 0.25, 0.02);
        let x = bisector_crossings(&d.contours[0].points, std::f64::consts::PI);
        assert_eq!(x.len(), 1);
        assert!(x[0].outward && (x[0].point - DVec2::new(0.0, 0.25)).length() < 1e-15);
        // the free-end heights it is built from, on the uniform layer at 90°
        let layer = Detail {
            name: "layer".into(),
            theta_deg: 90.0,
            contours: vec![Contour {
                name: None,
                points: vec![
                    DVec2::new(1.0, 0.2),
                    DVec2::new(-0.3, 0.2),
                    DVec2::new(-0.3, -1.0),
                ],
                segments: vec![
                    SegmentDescriptor::plain(Orientation::ParallelAxis1),
                    SegmentDescriptor::plain(Orientation::ParallelAxis2),
                ],
            }],
            description: None,
            instances: Vec::new(),
        };
        assert_eq!(free_end_height_axis1(&layer), Some(0.2));
        assert!((free_end_height_axis2(&layer).unwrap() - 0.3).abs() < 1e-15);
    }
}
