//! Checks that make a detail usable by the later stages; each error names the file and
//! the place (contour, segment or point index).
//!
//! Beyond well-formedness (finite coordinates, ≥ 2 points, one descriptor per segment):
//! - §5.1 "the structural axes lie within the detail description": every contour crosses
//!   the edge's bisector line exactly once, the envelope (contour 0) on its outward half.
//!   The composition splits contours there (§6.3, clipping by the bisector plane).
//! - Free ends (§5.3): the first segment is classed `=` (it continues in axis 1's face),
//!   the last `|` (axis 2's face), so that the composition can join free ends in a face.

use glam::DVec2;

use super::model::{outward_bisector, Contour, Detail, Orientation};
use super::DetailError;

fn invalid(file: &str, place: String, message: impl Into<String>) -> DetailError {
    DetailError::Invalid {
        file: file.to_string(),
        place,
        message: message.into(),
    }
}

/// Where a contour crosses the edge's bisector line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BisectorCrossing {
    /// Index of the segment that contains the crossing (a vertex on the line belongs to
    /// the segment that ends there).
    pub segment: usize,
    pub point: DVec2,
    /// True on the outward half of the line (between the two outward normals).
    pub outward: bool,
}

/// Every crossing of the polyline with the bisector line of the axes at θ (radians).
/// A vertex exactly on the line counts once when the polyline passes through it and not
/// at all when it only touches it (half-open rule).
pub fn bisector_crossings(points: &[DVec2], theta: f64) -> Vec<BisectorCrossing> {
    let b = outward_bisector(theta);
    let side = |p: DVec2| crate::geom::cross2(b, p) >= 0.0;
    let mut crossings = Vec::new();
    for (k, w) in points.windows(2).enumerate() {
        let (p, q) = (w[0], w[1]);
        if side(p) == side(q) {
            continue;
        }
        let (sp, sq) = (crate::geom::cross2(b, p), crate::geom::cross2(b, q));
        let t = if sp == sq { 0.0 } else { sp / (sp - sq) };
        let point = p + (q - p) * t;
        crossings.push(BisectorCrossing {
            segment: k,
            point,
            outward: point.dot(b) > 0.0,
        });
    }
    crossings
}

/// Well-formedness of one contour as read (before regularisation).
pub fn check_contour_shape(contour: &Contour, c: usize, file: &str) -> Result<(), DetailError> {
    if contour.points.len() < 2 {
        return Err(invalid(
            file,
            format!("contour {c}"),
            format!(
                "a contour needs at least 2 points, found {}",
                contour.points.len()
            ),
        ));
    }
    for (k, p) in contour.points.iter().enumerate() {
        if !p.is_finite() {
            return Err(invalid(
                file,
                format!("contour {c}, point {k}"),
                format!("coordinate is not a finite number: ({}, {})", p.x, p.y),
            ));
        }
    }
    if contour.segments.len() + 1 != contour.points.len() {
        return Err(invalid(
            file,
            format!("contour {c}"),
            format!(
                "{} points need {} segment descriptors, found {}",
                contour.points.len(),
                contour.points.len() - 1,
                contour.segments.len()
            ),
        ));
    }
    for (k, w) in contour.points.windows(2).enumerate() {
        if (w[1] - w[0]).length() <= crate::geom::EPS_LEN {
            return Err(invalid(
                file,
                format!("contour {c}, segment {k}"),
                "segment has zero length (repeated point)",
            ));
        }
    }
    for (k, s) in contour.segments.iter().enumerate() {
        if let Some(axis) = s.fixed_axis {
            if axis != 1 && axis != 2 {
                return Err(invalid(
                    file,
                    format!("contour {c}, segment {k}"),
                    format!("fixed_axis must be 1 or 2, found {axis}"),
                ));
            }
        }
    }
    Ok(())
}

/// The θ of a detail or an instance request: strictly between 0° and 360°, and not 180°
/// (a flat edge has no structural corner to rotate about). θ > 180° is a re-entrant edge
/// (docs/ALGORITHM.md, "Re-entrant edges"): the rotation of Fig. 5.5 is the same rigid
/// motion of the second parallel set about v0 for any θ.
pub fn check_theta(theta_deg: f64, file: &str, place: &str) -> Result<(), DetailError> {
    if !theta_deg.is_finite()
        || theta_deg <= 0.0
        || theta_deg >= 360.0
        || (theta_deg - 180.0).abs() < FLAT_THETA_DEG
    {
        return Err(invalid(
            file,
            place.to_string(),
            format!("axes angle θ must lie strictly between 0° and 360° and not at 180° (a flat edge), found {theta_deg}"),
        ));
    }
    Ok(())
}

/// |θ − 180°| below which an axes angle counts as flat (degrees).
pub const FLAT_THETA_DEG: f64 = 1e-6;

/// Checks of a regular detail: free ends, fixed-shape axes, bisector crossings.
pub fn check_regular_detail(detail: &Detail, file: &str) -> Result<(), DetailError> {
    if detail.contours.is_empty() {
        return Err(invalid(
            file,
            "contours".into(),
            "a detail needs at least one contour",
        ));
    }
    let theta = detail.theta_deg.to_radians();
    let mut group_axis: Vec<(u32, u8, usize, usize)> = Vec::new();
    for (c, contour) in detail.contours.iter().enumerate() {
        let last = contour.segments.len() - 1;
        let first_seg = &contour.segments[0];
        if first_seg.orientation != Orientation::ParallelAxis1
            || first_seg.fixed_to_axis() == Some(2)
        {
            return Err(invalid(
                file,
                format!("contour {c}, segment 0"),
                "the free end at axis 1 (first segment) must be classed '=' (parallel to axis 1); \
                 contours run from the axis-1 free end to the axis-2 free end",
            ));
        }
        let last_seg = &contour.segments[last];
        if last_seg.orientation != Orientation::ParallelAxis2 || last_seg.fixed_to_axis() == Some(1)
        {
            return Err(invalid(
                file,
                format!("contour {c}, segment {last}"),
                "the free end at axis 2 (last segment) must be classed '|' (parallel to axis 2) and not fixed to axis 1",
            ));
        }
        for (k, s) in contour.segments.iter().enumerate() {
            if let (Some(group), Some(axis)) = (s.fixed_shape, s.fixed_to_axis()) {
                match group_axis.iter().find(|g| g.0 == group) {
                    Some(&(_, a, c0, k0)) if a != axis => {
                        return Err(invalid(
                            file,
                            format!("contour {c}, segment {k}"),
                            format!("fixed shape {group} is fixed to axis {a} at contour {c0}, segment {k0}, but to axis {axis} here"),
                        ))
                    }
                    Some(_) => {}
                    None => group_axis.push((group, axis, c, k)),
                }
            }
        }
        let crossings = bisector_crossings(&contour.points, theta);
        let wanted = if c == 0 {
            crossings.iter().filter(|x| x.outward).count()
        } else {
            crossings.len()
        };
        if crossings.len() != 1 || wanted != 1 {
            let half = if c == 0 {
                "the outward half of the bisector line of the structural axes"
            } else {
                "the bisector line of the structural axes"
            };
            return Err(invalid(
                file,
                format!("contour {c}"),
                format!(
                    "the contour must cross {half} exactly once (it crosses the line {} time(s)); \
                     the structural axes must lie within the detail (§5.1)",
                    crossings.len()
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layer_crosses_outward_bisector_once() {
        let pts = [
            DVec2::new(1.0, 0.2),
            DVec2::new(-0.2, 0.2),
            DVec2::new(-0.2, -1.0),
        ];
        let x = bisector_crossings(&pts, 90f64.to_radians());
        assert_eq!(x.len(), 1);
        // The crossing is the vertex between segments 0 and 1: either may hold it.
        assert!(x[0].outward && x[0].segment <= 1);
        assert!((x[0].point - DVec2::new(-0.2, 0.2)).length() < 1e-12);
    }

    #[test]
    fn vertex_on_line_counts_once() {
        let pts = [
            DVec2::new(1.0, -0.1),
            DVec2::new(0.6, -0.1),
            DVec2::new(0.6, -0.6),
            DVec2::new(0.1, -0.6),
            DVec2::new(0.1, -1.0),
        ];
        let x = bisector_crossings(&pts, 90f64.to_radians());
        assert_eq!(x.len(), 1);
        assert!(!x[0].outward);
    }
}
