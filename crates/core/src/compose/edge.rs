//! Edge composition (§6.2, §9.2 Fig. 9.14): a detail placed in the plane normal to its
//! edge at distance d from the top, and its split by the outward bisector of its axes.

use crate::geom::DetMath;
use glam::{DVec2, DVec3};

use super::polyline::{Polyline, SegmentInfo};
use super::ComposeError;
use crate::detail::{Detail, Orientation};
use crate::feature::FeatureSource;
use crate::geom::{cross2, EPS_LEN};
use crate::skeleton::CornerSkeleton;

/// The default d (§4): the diameter of the smallest circle around v0 that encloses all
/// details used, i.e. 2 × the largest distance of any contour point from v0. The edge
/// compositions then keep clear of the top and of each other's planes.
pub fn default_d(details: &[Detail]) -> f64 {
    let radius = details
        .iter()
        .flat_map(|d| d.contours.iter())
        .flat_map(|c| c.points.iter())
        .map(|p| p.length())
        .fold(0.0, f64::max);
    2.0 * radius
}

/// The mirror image of a detail (an assignment with `mirror: true`): reflected across
/// the bisector of its structural axes, which swaps axis 1 and axis 2 and keeps the
/// outside outside, and with every contour reversed so that it again runs from the
/// (new) axis-1 free end to the (new) axis-2 free end. `=` and `|` swap.
pub fn mirror_detail(detail: &Detail) -> Detail {
    let half = 0.5 * detail.theta_deg.to_radians();
    let c = DVec2::new(half.dcos(), -half.dsin());
    let reflect = |v: DVec2| c * (2.0 * v.dot(c)) - v;
    let mut out = detail.clone();
    for contour in &mut out.contours {
        contour.points = contour.points.iter().rev().map(|p| reflect(*p)).collect();
        contour.segments.reverse();
        for s in &mut contour.segments {
            s.orientation = match s.orientation {
                Orientation::ParallelAxis1 => Orientation::ParallelAxis2,
                Orientation::ParallelAxis2 => Orientation::ParallelAxis1,
                Orientation::Angled => Orientation::Angled,
            };
        }
    }
    out
}

/// 3d position of the detail point `p` of edge `i` at distance `d` (docs/ALGORITHM.md
/// "Frames": x → u1, y → N_i).
pub fn place(skeleton: &CornerSkeleton, i: usize, d: f64, p: DVec2) -> DVec3 {
    let f = skeleton.edge_frame(i);
    skeleton.top + f.edge * (d * skeleton.scale(i)) + f.u1 * p.x + f.normal * p.y
}

/// Every contour of edge `i`'s detail as a 3d polyline in the edge's normal plane.
pub fn edge_composition(
    skeleton: &CornerSkeleton,
    i: usize,
    d: f64,
    detail: &Detail,
) -> Vec<Vec<DVec3>> {
    detail
        .contours
        .iter()
        .map(|c| c.points.iter().map(|p| place(skeleton, i, d, *p)).collect())
        .collect()
}

/// The outward bisector of the structural axes for the angle θ (radians): the ray from
/// v0 away from the building, halfway between axis 1 (+x) and axis 2 (cos θ, −sin θ).
pub fn outward_bisector(theta: f64) -> DVec2 {
    DVec2::new(-(0.5 * theta).dcos(), (0.5 * theta).dsin())
}

/// The envelope (first contour) split at its single crossing with the outward
/// bisector ray: `(axis-1 part, axis-2 part)`, both in detail coordinates, both running
/// in the contour's direction; the crossing is the last point of the first part and the
/// first point of the second.
pub(crate) fn split_envelope(
    detail: &Detail,
    theta: f64,
    owner: u32,
    label: &str,
) -> Result<(Polyline, Polyline), ComposeError> {
    let place = format!("{label}: contours[0]");
    let contour = detail
        .contours
        .first()
        .ok_or_else(|| ComposeError::Invalid {
            place: label.to_string(),
            message: "the detail has no contour".into(),
        })?;
    let pts = &contour.points;
    if pts.len() < 2 || contour.segments.len() + 1 != pts.len() {
        return Err(ComposeError::Invalid {
            place,
            message: format!("the envelope needs at least 2 points and one descriptor per segment ({} points, {} descriptors)", pts.len(), contour.segments.len()),
        });
    }
    if let Some(k) = pts.iter().position(|p| !p.is_finite()) {
        return Err(ComposeError::Invalid {
            place: format!("{place}.points[{k}]"),
            message: "coordinates must be finite".into(),
        });
    }
    let b = outward_bisector(theta);
    let side: Vec<f64> = pts.iter().map(|p| cross2(b, *p)).collect();
    let mut crossings = Vec::new();
    for k in 0..pts.len() - 1 {
        let (s0, s1) = (side[k], side[k + 1]);
        if (s0 >= 0.0) != (s1 >= 0.0) {
            let t = s0 / (s0 - s1);
            let x = pts[k] + (pts[k + 1] - pts[k]) * t;
            if x.dot(b) > 0.0 {
                crossings.push((k, x));
            }
        }
    }
    if crossings.len() != 1 {
        return Err(ComposeError::Invalid {
            place,
            message: format!(
                "the outward bisector of the structural axes (at {:.4}° from axis 1) crosses the envelope {} times; \
                 it must cross it exactly once so that the detail divides between its two faces",
                0.5 * theta.to_degrees(),
                crossings.len()
            ),
        });
    }
    let (k, x) = crossings[0];
    let info = |j: usize| SegmentInfo {
        owner,
        source: Some(FeatureSource {
            contour: 0,
            segment: j as u32,
        }),
        fixed_shape: contour.segments[j].fixed_shape,
        parent: contour.segments[j].parent,
        child: contour.segments[j].child,
        significant: contour.segments[j].significant,
        exact: None,
        detail_class: Some(contour.segments[j].orientation),
    };
    let mut first = Polyline {
        vertices: pts[..=k].to_vec(),
        segments: (0..k).map(info).collect(),
    };
    if (x - pts[k]).length() > EPS_LEN {
        first.vertices.push(x);
        first.segments.push(info(k));
    }
    let mut second = Polyline {
        vertices: vec![x],
        segments: Vec::new(),
    };
    let start = if (x - pts[k + 1]).length() > EPS_LEN {
        k
    } else {
        k + 1
    };
    for j in start..pts.len() - 1 {
        second.vertices.push(pts[j + 1]);
        second.segments.push(info(j));
    }
    for (part, name) in [(&first, "axis 1"), (&second, "axis 2")] {
        if part.segments.is_empty() {
            return Err(ComposeError::Invalid {
                place: format!("{label}: contours[0]"),
                message: format!("the envelope has no part on the {name} side of the bisector of the structural axes"),
            });
        }
    }
    Ok((first, second))
}
