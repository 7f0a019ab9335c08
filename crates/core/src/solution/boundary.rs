//! The boundary of the corner solution: the segment composition at s = d (§6.3), i.e. the
//! initial collections mapped to 3d, face after face, joined at each joint by the seam
//! segment between the two faces' joint points. For a symmetric corner both faces' joint
//! points coincide; for an irregular one the two faces' segment planes meet the seam (the
//! line parallel to the edge through the detail's joint point) at different points, and
//! the straight seam segment between them closes the loop (docs/ALGORITHM.md).

use std::collections::BTreeMap;

use glam::DVec3;

use crate::skeleton::CornerSkeleton;
use crate::steplog::StepLog;

/// The expected boundary loop: vertices of the closed polyline (the last joins the first),
/// consecutive coincident points removed. Faces in skeleton order, each left → right.
pub fn expected_boundary(skeleton: &CornerSkeleton, log: &StepLog) -> Vec<DVec3> {
    sections(skeleton, &log.initial)
}

/// Every face's section mapped to 3d, face after face (the seam segments between a face's
/// last and the next face's first point are the straight joins of the returned loop).
pub(crate) fn sections(
    skeleton: &CornerSkeleton,
    collections: &[crate::feature::FeatureCollection],
) -> Vec<DVec3> {
    let mut by_face: BTreeMap<u32, &crate::feature::FeatureCollection> = BTreeMap::new();
    for c in collections {
        by_face.entry(c.face).or_insert(c);
    }
    let mut out: Vec<DVec3> = Vec::new();
    for (face, c) in by_face {
        let f = skeleton.face_frame(face as usize);
        for v in &c.vertices {
            let p = f.point(c.s, *v);
            if out
                .last()
                .is_none_or(|q| (*q - p).length() > crate::geom::EPS_LEN)
            {
                out.push(p);
            }
        }
    }
    while out.len() > 1
        && out
            .first()
            .zip(out.last())
            .is_some_and(|(a, b)| (*a - *b).length() <= crate::geom::EPS_LEN)
    {
        out.pop();
    }
    out
}

/// Distance from `p` to the closed polyline `loop_points`.
pub fn distance_to_loop(p: DVec3, loop_points: &[DVec3]) -> f64 {
    let m = loop_points.len();
    if m == 0 {
        return f64::INFINITY;
    }
    (0..m)
        .map(|k| {
            let (a, b) = (loop_points[k], loop_points[(k + 1) % m]);
            let ab = b - a;
            let r = if ab.length_squared() > 0.0 {
                ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (a + ab * r - p).length()
        })
        .fold(f64::INFINITY, f64::min)
}
