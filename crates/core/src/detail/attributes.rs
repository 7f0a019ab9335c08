//! Computed geometric attributes of a segment (Table 5.1) and the derived invariants of
//! Table 5.2 (parallel-set distance to its axis).
//!
//! All angles are angles between *lines* (undirected), in degrees in [0°, 90°], as in
//! Table 5.1; projected lengths are unsigned.

use glam::DVec2;
use serde::Serialize;

use super::model::{axis2_direction, distance_to_axis1, distance_to_axis2, Contour, Orientation};

/// Table 5.1 for one segment, plus the Table 5.2 distance of its parallel set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SegmentAttributes {
    /// `L`: Euclidean length.
    pub length: f64,
    /// `A1`: angle to axis 1, degrees.
    pub angle_axis1_deg: f64,
    /// `L1`: projected length on axis 1.
    pub projected_axis1: f64,
    /// `A2`: angle to axis 2, degrees.
    pub angle_axis2_deg: f64,
    /// `L2`: projected length on axis 2.
    pub projected_axis2: f64,
    /// Signed distance of the segment's midpoint to axis 1 (outward positive).
    pub distance_axis1: f64,
    /// Signed distance of the segment's midpoint to axis 2 (outward positive).
    pub distance_axis2: f64,
    /// Table 5.2 "dist. to Axis i" of the segment's parallel set: `distance_axis1` for
    /// `=`, `distance_axis2` for `|`, `None` for `<`. For a regular detail every point of
    /// the segment has this distance.
    pub parallel_set_distance: Option<f64>,
}

/// Angle between the lines spanned by `a` and `b`, degrees in [0, 90].
pub fn line_angle_deg(a: DVec2, b: DVec2) -> f64 {
    let angle = crate::geom::angle_between2(a, b).to_degrees();
    if angle > 90.0 {
        180.0 - angle
    } else {
        angle
    }
}

/// Table 5.1 attributes of the segment `p → q` for the axes angle θ (radians).
pub fn segment_attributes(
    p: DVec2,
    q: DVec2,
    theta: f64,
    orientation: Orientation,
) -> SegmentAttributes {
    let d = q - p;
    let a2 = axis2_direction(theta);
    let mid = 0.5 * (p + q);
    let distance_axis1 = distance_to_axis1(mid);
    let distance_axis2 = distance_to_axis2(mid, theta);
    SegmentAttributes {
        length: d.length(),
        angle_axis1_deg: line_angle_deg(d, DVec2::X),
        projected_axis1: d.x.abs(),
        angle_axis2_deg: line_angle_deg(d, a2),
        projected_axis2: d.dot(a2).abs(),
        distance_axis1,
        distance_axis2,
        parallel_set_distance: match orientation {
            Orientation::ParallelAxis1 => Some(distance_axis1),
            Orientation::ParallelAxis2 => Some(distance_axis2),
            Orientation::Angled => None,
        },
    }
}

/// Table 5.1 for every segment of a contour drawn at θ (degrees).
pub fn contour_attributes(contour: &Contour, theta_deg: f64) -> Vec<SegmentAttributes> {
    let theta = theta_deg.to_radians();
    contour
        .points
        .windows(2)
        .zip(&contour.segments)
        .map(|(w, s)| segment_attributes(w[0], w[1], theta, s.orientation))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_5_1_f05_attributes() {
        // F05 of Table 5.1: L = 70.71, A1 = A2 = 45°, L1 = L2 = 50 (a 45° chamfer).
        let a = segment_attributes(
            DVec2::new(-100.0, 25.0),
            DVec2::new(-50.0, -25.0),
            90f64.to_radians(),
            Orientation::Angled,
        );
        assert!((a.length - 70.710678).abs() < 1e-5);
        assert!((a.angle_axis1_deg - 45.0).abs() < 1e-9 && (a.angle_axis2_deg - 45.0).abs() < 1e-9);
        assert!((a.projected_axis1 - 50.0).abs() < 1e-9 && (a.projected_axis2 - 50.0).abs() < 1e-9);
        assert_eq!(a.parallel_set_distance, None);
    }

    #[test]
    fn distance_to_axis2_is_outward_positive() {
        // At θ = 120° a point 0.2 outside the wall face: p = 0.2·n2 + t·a2.
        let theta = 120f64.to_radians();
        let p =
            0.2 * super::super::model::axis2_outward_normal(theta) + 3.0 * axis2_direction(theta);
        let a = segment_attributes(
            p,
            p + axis2_direction(theta),
            theta,
            Orientation::ParallelAxis2,
        );
        assert!((a.parallel_set_distance.unwrap() - 0.2).abs() < 1e-12);
        assert!(a.angle_axis2_deg.abs() < 1e-9);
        assert!((a.angle_axis1_deg - 60.0).abs() < 1e-9);
    }
}
