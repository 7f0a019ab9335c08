//! Template instances (§5.3): the rotation algorithm of Fig. 5.5 and the interpolation
//! between stored instances of Fig. 5.8.
//!
//! Rotation (Fig. 5.5), from the stored angle θ0 to θ, Δ = θ − θ0, each segment's line
//! moves rigidly:
//! - fixed shapes keep their pose to their axis and v0: identity when fixed to axis 1,
//!   the rotation of axis 2 about v0 when fixed to axis 2;
//! - parallel set 1 (`=`) stays (same distance to axis 1);
//! - parallel set 2 (`|`) rotates with axis 2 about v0 (same distance to axis 2);
//! - a free `<` segment goes with the side of the bisector it lies on (before the
//!   crossing: axis 1; after it: axis 2); the `<` segment that crosses the bisector turns
//!   by Δ/2 and its crossing point keeps its distances to both axes, so a chamfer symmetric
//!   to the bisector stays symmetric and keeps cutting the corner of its neighbours (our
//!   decision, the thesis is silent).
//!
//! Neighbours are re-intersected; free ends keep their projected length on their axis.
//! A segment that the re-intersection turns over (its neighbours cross before its ends,
//! e.g. an eave soffit once the wall leans out past the fascia) is eliminated and its
//! neighbours intersected, until none is left.

use crate::geom::DetMath;
use glam::DVec2;

use super::check::bisector_crossings;
use super::model::{Contour, Detail, Orientation, SegmentDescriptor};
use super::{classify, DetailError};

/// Rigid motion of one segment's line in the rotation algorithm.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Motion {
    Stay,
    /// Rotate about v0 by −Δ (clockwise by Δ), as axis 2 does.
    WithAxis2,
    /// Turn by −Δ/2 about the crossing point, which moves to keep its distances to both axes.
    Half,
}

fn rotate_cw(v: DVec2, angle: f64) -> DVec2 {
    let (s, c) = angle.dsin_cos();
    DVec2::new(v.x * c + v.y * s, -v.x * s + v.y * c)
}

fn apply(m: Motion, v: DVec2, delta: f64) -> DVec2 {
    match m {
        Motion::Stay => v,
        Motion::WithAxis2 => rotate_cw(v, delta),
        Motion::Half => rotate_cw(v, 0.5 * delta),
    }
}

/// The class of a segment in the instance: a fixed-shape member keeps its pose, so an `|`
/// fixed to axis 1 (F02, F04 of Table 5.2: "⊥ to axis 1") is no longer parallel to axis 2
/// once θ ≠ θ0, and an `=` fixed to axis 2 no longer parallel to axis 1: both become `<`.
fn instance_descriptor(s: &SegmentDescriptor, k: usize, delta: f64) -> SegmentDescriptor {
    let mut d = SegmentDescriptor {
        origin: Some(k as u32),
        ..s.clone()
    };
    let off_axis = matches!(
        (s.fixed_to_axis(), s.orientation),
        (Some(1), Orientation::ParallelAxis2) | (Some(2), Orientation::ParallelAxis1)
    );
    if off_axis && delta.abs() > 1e-12 {
        d.orientation = Orientation::Angled;
    }
    d
}

fn motion_of(s: &SegmentDescriptor, k: usize, crossing: usize) -> Motion {
    match s.fixed_to_axis() {
        Some(1) => return Motion::Stay,
        Some(_) => return Motion::WithAxis2,
        None => {}
    }
    match s.orientation {
        Orientation::ParallelAxis1 => Motion::Stay,
        Orientation::ParallelAxis2 => Motion::WithAxis2,
        Orientation::Angled if k < crossing => Motion::Stay,
        Orientation::Angled if k > crossing => Motion::WithAxis2,
        Orientation::Angled => Motion::Half,
    }
}

pub(super) fn unbuildable(
    detail: &Detail,
    theta_deg: f64,
    place: String,
    message: impl Into<String>,
) -> DetailError {
    DetailError::Unbuildable {
        detail: detail.name.clone(),
        theta_deg,
        place,
        message: message.into(),
    }
}

/// Index of the segment where contour `c` crosses the bisector (outward half for the
/// envelope), as `check` requires of every detail.
fn crossing_segment(contour: &Contour, c: usize, theta: f64) -> Option<(usize, DVec2)> {
    let xs = bisector_crossings(&contour.points, theta);
    xs.iter()
        .find(|x| c != 0 || x.outward)
        .map(|x| (x.segment, x.point))
}

/// The point with the same signed distances to both axes as `p` (at θ0) for the axes angle
/// θ (radians): y = d1 and p · (−sin θ, −cos θ) = d2.
fn same_axis_distances(p: DVec2, theta0: f64, theta: f64) -> DVec2 {
    let d1 = super::model::distance_to_axis1(p);
    let d2 = super::model::distance_to_axis2(p, theta0);
    DVec2::new(-(d2 + d1 * theta.dcos()) / theta.dsin(), d1)
}

/// One contour by the rotation algorithm.
fn rotate_contour(detail: &Detail, c: usize, theta_deg: f64) -> Result<Contour, DetailError> {
    let contour = &detail.contours[c];
    let theta0 = detail.theta_deg.to_radians();
    let delta = (theta_deg - detail.theta_deg).to_radians();
    let (crossing, crossing_point) = crossing_segment(contour, c, theta0).ok_or_else(|| {
        DetailError::Internal(format!(
            "contour {c} of {} does not cross its bisector",
            detail.name
        ))
    })?;
    let pts = &contour.points;
    let n = contour.segments.len();
    let motions: Vec<Motion> = contour
        .segments
        .iter()
        .enumerate()
        .map(|(k, s)| motion_of(s, k, crossing))
        .collect();
    // Moved line of every segment: (point, direction).
    let lines: Vec<(DVec2, DVec2)> = (0..n)
        .map(|k| {
            let dir = apply(motions[k], pts[k + 1] - pts[k], delta);
            match motions[k] {
                Motion::Half => (
                    same_axis_distances(crossing_point, theta0, theta_deg.to_radians()),
                    dir,
                ),
                m => (apply(m, pts[k], delta), dir),
            }
        })
        .collect();
    let mut alive: Vec<usize> = (0..n).collect();
    for _ in 0..=n {
        // Vertices between consecutive alive segments; `from[j]` is the original segment
        // of output segment j, `None` for a connector between parallel lines.
        let mut points = vec![DVec2::ZERO];
        let mut from: Vec<Option<usize>> = vec![Some(alive[0])];
        for w in alive.windows(2) {
            let (a, b) = (w[0], w[1]);
            if b == a + 1 && (motions[a] == motions[b] || delta == 0.0) {
                points.push(apply(motions[a], pts[b], delta));
            } else {
                let (p, u) = lines[a];
                let (q, v) = lines[b];
                match crate::geom::line_intersection(p, u, q, v) {
                    Some(x) => points.push(x),
                    None => {
                        // The moved lines became parallel (the parapet's 45° F05 and its
                        // wall at θ = 45°): join them by the perpendicular from the end
                        // of the first at its old vertex; the repair judges its length.
                        let guess = apply(motions[a], pts[a + 1], delta);
                        let ua = u.normalize();
                        let end = p + ua * (guess - p).dot(ua);
                        let un = v.normalize();
                        points.push(end);
                        points.push(q + un * (end - q).dot(un));
                        from.push(None);
                    }
                }
            }
            from.push(Some(b));
        }
        // Free ends keep their projected length on their axis (§5.3).
        points[0] = points[1] - lines[0].1;
        let last = lines[n - 1].1;
        points.push(points[points.len() - 1] + last);
        // A segment turned over by its neighbours is eliminated.
        let turned = (1..from.len().saturating_sub(1)).find_map(|j| {
            let k = from[j]?;
            let d = points[j + 1] - points[j];
            (d.dot(lines[k].1) <= 0.0 || d.length() <= crate::geom::EPS_LEN).then_some(k)
        });
        match turned {
            Some(k) => alive.retain(|&x| x != k),
            None => {
                let segments = from
                    .iter()
                    .map(|f| match f {
                        Some(k) => instance_descriptor(&contour.segments[*k], *k, delta),
                        None => SegmentDescriptor {
                            generated: true,
                            ..SegmentDescriptor::plain(Orientation::Angled)
                        },
                    })
                    .collect();
                return Ok(Contour {
                    name: contour.name.clone(),
                    points,
                    segments,
                });
            }
        }
    }
    Err(DetailError::Internal(format!(
        "rotation of contour {c} of {} did not settle",
        detail.name
    )))
}

/// The θ-instance by the rotation algorithm of Fig. 5.5 (before buildability repair).
pub fn rotate(detail: &Detail, theta_deg: f64) -> Result<Detail, DetailError> {
    super::check::check_theta(theta_deg, &detail.name, "θ")?;
    let contours = (0..detail.contours.len())
        .map(|c| rotate_contour(detail, c, theta_deg))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Detail {
        name: detail.name.clone(),
        theta_deg,
        contours,
        description: detail.description.clone(),
        instances: Vec::new(),
    })
}

/// The variable on which stored instances are interpolated linearly (Fig. 5.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InterpolationVariable {
    /// Linear in θ: Fig. 5.8 (a), "inaccurate".
    Angle,
    /// Linear in tan(θ − 90°) = −cot θ: the tangent of the deviation from the default
    /// instance, Fig. 5.8 (b). Unlike tan θ it has no pole inside (0°, 180°), so the
    /// intervals next to 90° interpolate too.
    #[default]
    Tangent,
}

impl InterpolationVariable {
    fn value(self, theta_deg: f64) -> f64 {
        match self {
            InterpolationVariable::Angle => theta_deg,
            InterpolationVariable::Tangent => (theta_deg - 90.0).to_radians().dtan(),
        }
    }
}

/// All stored angles of a detail, its own θ included, sorted, with the point lists.
fn stored_angles(detail: &Detail) -> Vec<(f64, Vec<Vec<DVec2>>)> {
    let mut all: Vec<(f64, Vec<Vec<DVec2>>)> = vec![(
        detail.theta_deg,
        detail.contours.iter().map(|c| c.points.clone()).collect(),
    )];
    for inst in &detail.instances {
        all.push((inst.theta_deg, inst.contours.clone()));
    }
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    all
}

/// True when the detail stores instances on both sides of θ (or exactly at θ).
pub fn stored_instances_cover(detail: &Detail, theta_deg: f64) -> bool {
    if detail.instances.is_empty() {
        return false;
    }
    let all = stored_angles(detail);
    all.first().is_some_and(|f| f.0 <= theta_deg) && all.last().is_some_and(|l| l.0 >= theta_deg)
}

/// The θ-instance interpolated between the two stored instances around θ (Fig. 5.8),
/// then made regular with the detail's descriptors. Segments keep their index (`origin`).
pub fn interpolate_stored(
    detail: &Detail,
    theta_deg: f64,
    variable: InterpolationVariable,
) -> Result<Detail, DetailError> {
    super::check::check_theta(theta_deg, &detail.name, "θ")?;
    let all = stored_angles(detail);
    let upper = all.iter().position(|s| s.0 >= theta_deg).ok_or_else(|| {
        unbuildable(
            detail,
            theta_deg,
            "instances".into(),
            "θ lies outside the stored instances; use the rotation algorithm",
        )
    })?;
    let lower = if all[upper].0 == theta_deg || upper == 0 {
        upper
    } else {
        upper - 1
    };
    let (ta, pa) = (&all[lower].0, &all[lower].1);
    let (tb, pb) = (&all[upper].0, &all[upper].1);
    let w = if lower == upper {
        0.0
    } else {
        (variable.value(theta_deg) - variable.value(*ta))
            / (variable.value(*tb) - variable.value(*ta))
    };
    let theta = theta_deg.to_radians();
    let delta = (theta_deg - detail.theta_deg).to_radians();
    let mut contours = Vec::with_capacity(detail.contours.len());
    for (c, base) in detail.contours.iter().enumerate() {
        let points: Vec<DVec2> = pa[c]
            .iter()
            .zip(&pb[c])
            .map(|(a, b)| *a + (*b - *a) * w)
            .collect();
        let segments = base
            .segments
            .iter()
            .enumerate()
            .map(|(k, s)| instance_descriptor(s, k, delta))
            .collect();
        // The invariants of Table 5.2 hold exactly, whatever the stored drawings say: fixed
        // shapes keep their pose, parallel sets their distance to their axis. Only free `<`
        // segments and the free ends' lengths come from the interpolation.
        let keep: Vec<Option<(DVec2, DVec2)>> = base
            .segments
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let m = match (s.fixed_to_axis(), s.orientation) {
                    (Some(1), _) | (None, Orientation::ParallelAxis1) => Motion::Stay,
                    (Some(_), _) | (None, Orientation::ParallelAxis2) => Motion::WithAxis2,
                    (None, Orientation::Angled) => return None,
                };
                Some((
                    apply(m, base.points[k], delta),
                    apply(m, base.points[k + 1] - base.points[k], delta),
                ))
            })
            .collect();
        let raw = Contour {
            name: base.name.clone(),
            points,
            segments,
        };
        let regular = classify::regularise_keeping(&raw, theta, c, &keep)
            .map_err(|p| unbuildable(detail, theta_deg, p.place, p.message))?;
        contours.push(regular);
    }
    Ok(Detail {
        name: detail.name.clone(),
        theta_deg,
        contours,
        description: detail.description.clone(),
        instances: Vec::new(),
    })
}
