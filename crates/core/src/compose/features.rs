//! From a joined segment composition to a feature collection (§6.3, Fig. 6.8, Fig. 9.19):
//! collinear consecutive segments of the same owner and descriptor merged, every segment
//! a feature with its rich descriptor, the joint-adjacent ones `jC`.

use crate::geom::DetMath;
use glam::DVec2;

use super::polyline::{Polyline, SegmentInfo};
use crate::feature::{Descriptor, Feature, FeatureCollection, FeatureOrientation};
use crate::geom::cross2;

/// Angle (radians) within which a measured segment counts as horizontal or vertical in
/// the face frame. Only numerical noise lives here: drawing inaccuracies were resolved
/// by the detail's own classes, and the classes that make a segment parallel to the
/// face's structural axis are carried over exactly.
pub const ORIENTATION_TOLERANCE: f64 = 1e-6;

/// |sin| of the angle below which two consecutive segments are collinear.
const COLLINEAR_SIN: f64 = 1e-9;

fn mergeable(a: &SegmentInfo, b: &SegmentInfo, da: DVec2, db: DVec2) -> bool {
    a.owner == b.owner
        && a.fixed_shape == b.fixed_shape
        && a.parent == b.parent
        && a.child == b.child
        && da.dot(db) > 0.0
        && cross2(da, db).abs() <= COLLINEAR_SIN * da.length() * db.length()
}

/// Merge collinear consecutive segments (same owner, same `f`/`p`/`k`).
pub(crate) fn merge_collinear(p: Polyline) -> Polyline {
    let mut vertices = vec![p.vertices[0]];
    let mut segments: Vec<SegmentInfo> = Vec::new();
    for (k, info) in p.segments.into_iter().enumerate() {
        let end = p.vertices[k + 1];
        if let Some(last) = segments.last_mut() {
            let n = vertices.len();
            let da = vertices[n - 1] - vertices[n - 2];
            let db = end - vertices[n - 1];
            if mergeable(last, &info, da, db) {
                last.significant |= info.significant;
                if last.exact != info.exact {
                    last.exact = None;
                }
                vertices[n - 1] = end;
                continue;
            }
        }
        segments.push(info);
        vertices.push(end);
    }
    Polyline { vertices, segments }
}

/// Orientation relative to the base line (§6.3): `=`, `|` or `<`.
pub fn classify(a: DVec2, b: DVec2) -> FeatureOrientation {
    let d = b - a;
    let angle = d.y.abs().datan2(d.x.abs());
    if angle <= ORIENTATION_TOLERANCE {
        FeatureOrientation::Horizontal
    } else if std::f64::consts::FRAC_PI_2 - angle <= ORIENTATION_TOLERANCE {
        FeatureOrientation::Vertical
    } else {
        FeatureOrientation::Slanted
    }
}

/// The feature collection of `face` at `s`; ids are taken from `next_id` onwards.
pub(crate) fn collection(
    face: u32,
    s: f64,
    joints: (DVec2, DVec2),
    p: Polyline,
    next_id: &mut u32,
) -> FeatureCollection {
    let last = p.segments.len().saturating_sub(1);
    let features = p
        .segments
        .iter()
        .enumerate()
        .map(|(k, info)| {
            let (a, b) = p.segment(k);
            let id = *next_id;
            *next_id += 1;
            Feature {
                id,
                descriptor: Descriptor {
                    orientation: info.exact.unwrap_or_else(|| classify(a, b)),
                    joint_continuity: k == 0 || k == last,
                    fixed_shape: info.fixed_shape,
                    parent: info.parent,
                    child: info.child,
                    generated: false,
                    active: false,
                },
                owner_edge: info.owner,
                source: info.source,
            }
        })
        .collect();
    FeatureCollection {
        face,
        s,
        left_joint: joints.0,
        right_joint: joints.1,
        vertices: p.vertices,
        features,
    }
}
