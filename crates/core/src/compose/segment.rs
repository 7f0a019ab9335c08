//! Segment composition (§6.2 Fig. 6.4/6.5, §9.2 Fig. 9.17): each part of a placed detail
//! is projected along its edge onto the segment plane of its face at s = d and expressed
//! in the face's 2d frame. Heights stay, horizontal distances from the joint grow by
//! 1/cos(λ/2) (§6.2); the tests check both against this projection.

use glam::DVec2;

use super::edge::place;
use super::polyline::Polyline;
use crate::detail::Orientation;
use crate::feature::FeatureOrientation;
use crate::skeleton::CornerSkeleton;

/// The detail point `p` of edge `edge`, placed at distance `d`, projected along the
/// edge onto the segment plane of face `face` (one of the edge's two faces) at s = d,
/// in that face's 2d coordinates.
pub fn project_point(
    skeleton: &CornerSkeleton,
    edge: usize,
    face: usize,
    d: f64,
    p: DVec2,
) -> DVec2 {
    let frame = skeleton.face_frame(face);
    let e = skeleton.edges[edge % skeleton.n()];
    let q = place(skeleton, edge, d, p);
    let c = frame.plane_normal();
    // The segment plane passes through top + d·e (the base line's end on this edge).
    let on_plane = skeleton.top + e * (d * skeleton.scale(edge));
    let t = -(q - on_plane).dot(c) / e.dot(c);
    frame.coords(d, q + e * t)
}

/// A part of edge `edge`'s envelope projected onto face `face`. Segments whose class
/// makes them parallel to the face's structural axis (`=` in axis 1's face, `|` in
/// axis 2's face) are marked horizontal exactly (§6.3).
pub(crate) fn project_part(
    skeleton: &CornerSkeleton,
    edge: usize,
    face: usize,
    d: f64,
    part: &Polyline,
) -> Polyline {
    let n = skeleton.n();
    let axis_class = if face % n == edge % n {
        Orientation::ParallelAxis1
    } else {
        Orientation::ParallelAxis2
    };
    let vertices = part
        .vertices
        .iter()
        .map(|p| project_point(skeleton, edge, face, d, *p))
        .collect();
    let segments = part
        .segments
        .iter()
        .map(|s| {
            let mut s = s.clone();
            if s.detail_class == Some(axis_class) {
                s.exact = Some(FeatureOrientation::Horizontal);
            }
            s
        })
        .collect();
    Polyline { vertices, segments }
}
