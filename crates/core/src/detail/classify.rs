//! Default classification of bare segments and regularisation (§5.2).
//!
//! A bare contour (OBJ, DXF, or a JSON contour without descriptors) gets an orientation
//! class from its geometry: `=` when its line is within `CLASSIFY_TOLERANCE_DEG` of axis 1,
//! `|` when within that of axis 2, `<` otherwise. Per-segment overrides in the file win
//! ("user intent takes precedence", §5.2). Regularisation then makes the classes exact:
//! each `=` segment is moved onto the line parallel to axis 1 through its midpoint (so its
//! parallel-set distance is the midpoint's distance, as Table 5.2 lists F01 at 50 and F03 at
//! 75 although both are drawn with a slope), each `|` segment onto the parallel to axis 2
//! through its midpoint, `<` segments keep their line, and neighbours are re-intersected.

use glam::DVec2;

use super::attributes::line_angle_deg;
use super::model::{axis2_direction, Contour, Orientation, SegmentDescriptor};

/// Angle tolerance of the default classification, degrees. Table 5.1's expert classed
/// F01 (drawn 0.57° off axis 1), F03 (1.78°) and F06 (≈1°) as parallel; 2° reproduces
/// those choices while a real slope (a 5% fall is 2.9°) stays `<`.
pub const CLASSIFY_TOLERANCE_DEG: f64 = 2.0;

/// A problem found in a contour: where and what (the caller adds the file).
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub place: String,
    pub message: String,
}

/// The default class of the segment `p → q` at axes angle θ (radians).
pub fn infer_orientation(p: DVec2, q: DVec2, theta: f64) -> Orientation {
    let d = q - p;
    let to_axis1 = line_angle_deg(d, DVec2::X);
    let to_axis2 = line_angle_deg(d, axis2_direction(theta));
    if to_axis1 <= CLASSIFY_TOLERANCE_DEG && to_axis1 <= to_axis2 {
        Orientation::ParallelAxis1
    } else if to_axis2 <= CLASSIFY_TOLERANCE_DEG {
        Orientation::ParallelAxis2
    } else {
        Orientation::Angled
    }
}

/// Descriptors with inferred classes for every segment of a bare polyline.
pub fn infer_descriptors(points: &[DVec2], theta: f64) -> Vec<SegmentDescriptor> {
    points
        .windows(2)
        .map(|w| SegmentDescriptor::plain(infer_orientation(w[0], w[1], theta)))
        .collect()
}

/// The line (a point and a direction) a segment must lie on after regularisation.
fn regular_line(p: DVec2, q: DVec2, orientation: Orientation, theta: f64) -> (DVec2, DVec2) {
    let mid = 0.5 * (p + q);
    match orientation {
        Orientation::ParallelAxis1 => (mid, DVec2::X),
        Orientation::ParallelAxis2 => (mid, axis2_direction(theta)),
        Orientation::Angled => (p, q - p),
    }
}

fn project(point: DVec2, (base, dir): (DVec2, DVec2)) -> DVec2 {
    let u = dir.normalize();
    base + u * (point - base).dot(u)
}

fn lines_coincide((p, u): (DVec2, DVec2), (q, _): (DVec2, DVec2)) -> bool {
    crate::geom::cross2(u.normalize(), q - p).abs() <= 1e-9
}

/// Make `=` and `|` segments exactly parallel to their axes at axes angle θ (radians);
/// consecutive segments on one line are merged (the first one's descriptor is kept).
pub fn regularise(contour: &Contour, theta: f64, contour_index: usize) -> Result<Contour, Problem> {
    regularise_keeping(contour, theta, contour_index, &[])
}

/// `regularise`, but segment `k` goes onto `keep[k]` (a point and a direction) when given:
/// an interpolated instance keeps its fixed shapes exactly in their pose (§5.3).
pub fn regularise_keeping(
    contour: &Contour,
    theta: f64,
    contour_index: usize,
    keep: &[Option<(DVec2, DVec2)>],
) -> Result<Contour, Problem> {
    let pts = &contour.points;
    let n = contour.segments.len();
    let lines: Vec<(DVec2, DVec2)> = (0..n)
        .map(|k| match keep.get(k).copied().flatten() {
            Some(line) => line,
            None => regular_line(pts[k], pts[k + 1], contour.segments[k].orientation, theta),
        })
        .collect();
    let mut points = Vec::with_capacity(pts.len());
    let mut segments: Vec<SegmentDescriptor> = Vec::with_capacity(n);
    points.push(project(pts[0], lines[0]));
    segments.push(contour.segments[0].clone());
    for k in 1..n {
        let (a, b) = (lines[k - 1], lines[k]);
        match crate::geom::line_intersection(a.0, a.1, b.0, b.1) {
            Some(v) => {
                points.push(v);
                segments.push(contour.segments[k].clone());
            }
            None if lines_coincide(a, b) => {
                // Collinear neighbours: one segment (the drawing split a line in two).
                if let Some(last) = segments.last_mut() {
                    last.significant |= contour.segments[k].significant;
                }
            }
            None => {
                return Err(Problem {
                    place: format!("contour {contour_index}, segments {} and {k}", k - 1),
                    message: format!(
                        "consecutive segments are both classed '{}' but lie on different parallel lines; \
                         insert the segment that joins them or change a class",
                        contour.segments[k].orientation.symbol()
                    ),
                });
            }
        }
    }
    points.push(project(pts[n], lines[n - 1]));
    // A class override that contradicts the drawing too much can fold a segment over.
    for k in 0..segments.len() {
        let len = (points[k + 1] - points[k]).length();
        if len <= 1e-9 {
            return Err(Problem {
                place: format!("contour {contour_index}, segment {k}"),
                message: "segment has zero length once made exactly parallel to its axis".into(),
            });
        }
    }
    Ok(Contour {
        name: contour.name.clone(),
        points,
        segments,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::DetMath;

    #[test]
    fn tolerance_reproduces_table_5_1_expert_classes() {
        let theta = 90f64.to_radians();
        // F03 is drawn 1.78° off axis 1 (L1 = 100, L2 = 3.11): classed `=`.
        assert_eq!(
            infer_orientation(DVec2::new(0.0, 73.445), DVec2::new(-100.0, 76.555), theta),
            Orientation::ParallelAxis1
        );
        // F05 at 45°: `<`; a wall face 1° off vertical: `|`.
        assert_eq!(
            infer_orientation(DVec2::new(-100.0, 25.0), DVec2::new(-50.0, -25.0), theta),
            Orientation::Angled
        );
        assert_eq!(
            infer_orientation(
                DVec2::ZERO,
                DVec2::new(1.0f64.to_radians().dtan(), -1.0),
                theta
            ),
            Orientation::ParallelAxis2
        );
        // A 5% fall (2.86°) stays angled.
        assert_eq!(
            infer_orientation(DVec2::ZERO, DVec2::new(1.0, 0.05), theta),
            Orientation::Angled
        );
    }

    #[test]
    fn regularise_puts_sloped_roof_on_its_midpoint_line() {
        // Roof drawn with a slope from (125, 49.375) to (0, 50.625), then up to (0, 60).
        let c = Contour {
            name: None,
            points: vec![
                DVec2::new(125.0, 49.375),
                DVec2::new(0.0, 50.625),
                DVec2::new(0.0, 60.0),
            ],
            segments: vec![
                SegmentDescriptor::plain(Orientation::ParallelAxis1),
                SegmentDescriptor::plain(Orientation::ParallelAxis2),
            ],
        };
        let r = regularise(&c, 90f64.to_radians(), 0).unwrap();
        assert_eq!(r.points[0], DVec2::new(125.0, 50.0));
        assert!((r.points[1] - DVec2::new(0.0, 50.0)).length() < 1e-12);
    }

    #[test]
    fn collinear_pieces_merge_and_distinct_parallels_are_rejected() {
        let theta = 90f64.to_radians();
        let plain = SegmentDescriptor::plain;
        let c = Contour {
            name: None,
            points: vec![
                DVec2::new(2.0, 1.0),
                DVec2::new(1.0, 1.0),
                DVec2::new(0.0, 1.0),
                DVec2::new(0.0, -1.0),
            ],
            segments: vec![
                plain(Orientation::ParallelAxis1),
                plain(Orientation::ParallelAxis1),
                plain(Orientation::ParallelAxis2),
            ],
        };
        let r = regularise(&c, theta, 0).unwrap();
        assert_eq!(r.points.len(), 3);
        let mut bad = c.clone();
        bad.points[2].y = 1.2;
        let e = regularise(&bad, theta, 0).unwrap_err();
        assert!(e.place.contains("segments 0 and 1"), "{e:?}");
    }
}
