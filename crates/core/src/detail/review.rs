//! What a designer reviewing a detail needs to see (§5.1–5.3), for the page's detail editor:
//! the drawing as read (before regularisation, so Table 5.1 measures what was drawn), every
//! §5.1 rule failure with its place (not only the first, as the readers stop at), and the
//! θ-instance with the buildability repairs of Fig. 5.6 marked where they acted.
//!
//! Nothing here changes the method: the checks end by running `finish_detail`, so "no
//! failure" is exactly "the readers accept it"; the instance is `detail::instance`'s, and the
//! repairs are found by comparing it with the instance before repair.

use glam::DVec2;
use serde::Serialize;

use super::check::bisector_crossings;
use super::model::{Contour, Detail, Orientation};
use super::{classify, template, Buildability, DetailError, InterpolationVariable};

/// A `cornerfold-detail/1` document as drawn: read and scaled to metres, missing classes
/// inferred (§5.2), but not made regular and not checked beyond syntax.
pub fn read_detail_drawing(bytes: &[u8], file: &str) -> Result<Detail, DetailError> {
    super::check_detail_bytes(bytes, file)?;
    let value: serde_json::Value =
        serde_json::from_slice(bytes).map_err(|e| DetailError::Invalid {
            file: file.into(),
            place: format!("line {}, column {}", e.line(), e.column()),
            message: e.to_string(),
        })?;
    let raw = super::json::read_raw(&value, file)?;
    super::check_detail_size(&raw, file)?;
    Ok(raw)
}

/// Which rule a failure breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    /// Fewer than 2 points, a repeated point, a descriptor count that does not match.
    Shape,
    /// §5.1: each structural axis is aligned with a line of the detail — the first segment
    /// (axis-1 free end) is `=`, the last (axis-2 free end) is `|`.
    FreeEnd,
    /// §5.1: the structural axes lie within the detail — the contour crosses the bisector
    /// line once (the envelope on its outward half).
    Bisector,
    /// §5.2: the classes cannot be made exact (consecutive parallels on different lines, a
    /// segment folded to nothing).
    Classes,
    /// Anything else the reader refuses (θ, limits, fixed-shape axes, stored instances).
    Detail,
}

/// One failed rule and where: contour, segment (or the vertex between two), a point to mark.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct RuleFailure {
    pub rule: Rule,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub contour: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub segment: Option<usize>,
    /// Where to show it, in the detail's frame (metres).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(as = "Option<[f64; 2]>", optional))]
    pub point: Option<DVec2>,
    pub place: String,
    pub message: String,
}

fn midpoint(c: &Contour, k: usize) -> Option<DVec2> {
    Some(0.5 * (*c.points.get(k)? + *c.points.get(k + 1)?))
}

/// The contour and segment named by a place of `check`/`classify` ("contour 2, segment 3",
/// "contour 0, segments 1 and 2", "contour 1, point 4", "contour 0").
fn parse_place(place: &str) -> (Option<usize>, Option<usize>) {
    let mut words = place.split([' ', ',']).filter(|w| !w.is_empty());
    let mut contour = None;
    let mut segment = None;
    while let Some(w) = words.next() {
        let next = words.clone().next().and_then(|n| n.parse::<usize>().ok());
        match w {
            "contour" => contour = next,
            "segment" | "segments" | "point" => segment = segment.or(next),
            _ => {}
        }
    }
    (contour, segment)
}

/// Every rule failure of a drawn detail, each with its place; empty exactly when the
/// readers accept it (`finish_detail`).
pub fn rule_failures(raw: &Detail) -> Vec<RuleFailure> {
    let file = raw.name.as_str();
    let mut out = Vec::new();
    let theta = raw.theta_deg.to_radians();
    if super::check::check_theta(raw.theta_deg, file, "theta_deg").is_ok() {
        for (c, contour) in raw.contours.iter().enumerate() {
            let fail =
                |rule, segment: Option<usize>, point, place: String, message: String| RuleFailure {
                    rule,
                    contour: Some(c),
                    segment,
                    point,
                    place,
                    message,
                };
            if let Err(DetailError::Invalid { place, message, .. }) =
                super::check::check_contour_shape(contour, c, file)
            {
                let (_, k) = parse_place(&place);
                let point = k.and_then(|k| contour.points.get(k).copied());
                out.push(fail(Rule::Shape, k, point, place, message));
                continue;
            }
            let regular = match classify::regularise(contour, theta, c) {
                Ok(r) => r,
                Err(p) => {
                    let (_, k) = parse_place(&p.place);
                    // For "segments k−1 and k" the place to show is the vertex between them.
                    let point = k.and_then(|k| {
                        if p.place.contains(" and ") {
                            contour.points.get(k + 1).copied()
                        } else {
                            midpoint(contour, k)
                        }
                    });
                    out.push(fail(
                        Rule::Classes,
                        k.map(|k| if p.place.contains(" and ") { k + 1 } else { k }),
                        point,
                        p.place,
                        p.message,
                    ));
                    continue;
                }
            };
            let last = regular.segments.len() - 1;
            if regular.segments[0].orientation != Orientation::ParallelAxis1
                || regular.segments[0].fixed_to_axis() == Some(2)
            {
                out.push(fail(
                    Rule::FreeEnd,
                    Some(0),
                    midpoint(contour, 0),
                    format!("contour {c}, segment 0"),
                    "the free end at axis 1 (the first segment) must be classed '=' and not fixed to axis 2: axis 1 must be aligned with a line of the detail (§5.1)".into(),
                ));
            }
            let drawn_last = contour.segments.len() - 1;
            if regular.segments[last].orientation != Orientation::ParallelAxis2
                || regular.segments[last].fixed_to_axis() == Some(1)
            {
                out.push(fail(
                    Rule::FreeEnd,
                    Some(drawn_last),
                    midpoint(contour, drawn_last),
                    format!("contour {c}, segment {drawn_last}"),
                    "the free end at axis 2 (the last segment) must be classed '|' and not fixed to axis 1: axis 2 must be aligned with a line of the detail (§5.1)".into(),
                ));
            }
            let crossings = bisector_crossings(&regular.points, theta);
            let outward = crossings.iter().filter(|x| x.outward).count();
            let ok = crossings.len() == 1 && (c != 0 || outward == 1);
            if !ok {
                let half = if c == 0 {
                    "the outward half of the bisector"
                } else {
                    "the bisector line"
                };
                let message = format!(
                    "the contour must cross {half} exactly once, it crosses the line {} time(s){}: the structural axes must lie within the detail (§5.1)",
                    crossings.len(),
                    if c == 0 && crossings.len() == 1 && outward == 0 { " on its inner half" } else { "" }
                );
                let point = crossings
                    .first()
                    .map(|x| x.point)
                    .or_else(|| contour.points.first().copied());
                out.push(fail(
                    Rule::Bisector,
                    crossings.first().map(|x| x.segment),
                    point,
                    format!("contour {c}"),
                    message,
                ));
            }
        }
    }
    if out.is_empty() {
        if let Err(e) = super::finish_detail(raw.clone(), file) {
            let (place, message) = match &e {
                DetailError::Invalid { place, message, .. }
                | DetailError::Unbuildable { place, message, .. } => {
                    (place.clone(), message.clone())
                }
                DetailError::Internal(m) => (String::new(), m.clone()),
            };
            let (contour, segment) = parse_place(&place);
            let point = contour
                .and_then(|c| raw.contours.get(c))
                .and_then(|c| segment.and_then(|k| midpoint(c, k)));
            out.push(RuleFailure {
                rule: Rule::Detail,
                contour,
                segment,
                point,
                place,
                message,
            });
        }
    }
    out
}

/// What the buildability repair (Fig. 5.6) did to an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum RepairKind {
    /// Rule 1: a free end shorter than T was lengthened.
    Lengthened,
    /// Rule 2: a segment shorter than T was eliminated (its neighbours intersected).
    Eliminated,
    /// Rule 3: an angle below α was chamfered by a new segment of length T.
    Chamfered,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct RepairMark {
    pub kind: RepairKind,
    pub contour: usize,
    /// The segment of the repaired instance (lengthened end, chamfer); for an eliminated
    /// segment, the stored segment it came from (`origin`).
    pub segment: usize,
    /// Where it acted, in the instance's frame.
    #[cfg_attr(feature = "ts", ts(as = "[f64; 2]"))]
    pub point: DVec2,
}

/// A θ-instance, the same instance before the repair, and the repairs between them.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MarkedInstance {
    pub instance: Detail,
    pub unrepaired: Detail,
    pub repairs: Vec<RepairMark>,
}

/// `detail::instance` (Fig. 5.5/5.8 then Fig. 5.6) with the repairs marked.
pub fn instance_with_repairs(
    detail: &Detail,
    theta_deg: f64,
    b: &Buildability,
) -> Result<MarkedInstance, DetailError> {
    let instance = super::instance(detail, theta_deg, b)?;
    // The same choice as `detail::instance` makes before repairing.
    let unrepaired = if template::stored_instances_cover(detail, theta_deg) {
        template::interpolate_stored(detail, theta_deg, InterpolationVariable::default())?
    } else {
        template::rotate(detail, theta_deg)?
    };
    let mut repairs = Vec::new();
    for (c, (u, r)) in unrepaired
        .contours
        .iter()
        .zip(&instance.contours)
        .enumerate()
    {
        repairs.extend(contour_repairs(c, u, r, b));
    }
    Ok(MarkedInstance {
        instance,
        unrepaired,
        repairs,
    })
}

fn seg_len(c: &Contour, k: usize) -> f64 {
    match (c.points.get(k), c.points.get(k + 1)) {
        (Some(p), Some(q)) => (*q - *p).length(),
        _ => 0.0,
    }
}

/// The repairs between one contour before (`u`) and after (`r`) Fig. 5.6's rules. The rules
/// keep `origin` on every segment they keep, remove eliminated ones and add chamfers as
/// `generated` segments without origin, exactly T long, whose ends are new points.
fn contour_repairs(c: usize, u: &Contour, r: &Contour, b: &Buildability) -> Vec<RepairMark> {
    let mut marks = Vec::new();
    let tol = crate::tolerance::EXACT_RELATIVE * b.t.max(1.0);
    let is_vertex_of_u = |p: DVec2| u.points.iter().any(|q| (*q - p).length() <= tol);
    for (k, s) in u.segments.iter().enumerate() {
        if let Some(o) = s.origin {
            if !r.segments.iter().any(|t| t.origin == Some(o)) {
                if let Some(point) = midpoint(u, k) {
                    marks.push(RepairMark {
                        kind: RepairKind::Eliminated,
                        contour: c,
                        segment: o as usize,
                        point,
                    });
                }
            }
        }
    }
    for (k, s) in r.segments.iter().enumerate() {
        let (Some(p), Some(q)) = (r.points.get(k), r.points.get(k + 1)) else {
            continue;
        };
        let chamfer = s.generated
            && s.origin.is_none()
            && ((*q - *p).length() - b.t).abs() <= tol.max(crate::tolerance::EXACT_RELATIVE * b.t)
            && !(is_vertex_of_u(*p) && is_vertex_of_u(*q));
        if chamfer {
            marks.push(RepairMark {
                kind: RepairKind::Chamfered,
                contour: c,
                segment: k,
                point: 0.5 * (*p + *q),
            });
        }
    }
    let (nu, nr) = (u.segments.len(), r.segments.len());
    if nu > 0 && nr > 0 {
        // Rule 1 moves the end point itself (an elimination next to a free end moves the
        // inner vertex instead, which lengthens the end without this rule acting).
        for (ku, kr, eu, end) in [
            (0, 0, 0, 0),
            (nu - 1, nr - 1, u.points.len() - 1, r.points.len() - 1),
        ] {
            let same = u.segments[ku].origin == r.segments[kr].origin;
            if same
                && (r.points[end] - u.points[eu]).length() > tol
                && seg_len(r, kr) > seg_len(u, ku) + tol
            {
                marks.push(RepairMark {
                    kind: RepairKind::Lengthened,
                    contour: c,
                    segment: kr,
                    point: r.points[end],
                });
            }
        }
    }
    marks
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::detail::{library_detail, SegmentDescriptor};

    fn drawn(points: &[(f64, f64)], classes: &[Orientation], theta_deg: f64) -> Detail {
        Detail {
            name: "test".into(),
            theta_deg,
            contours: vec![Contour {
                name: None,
                points: points.iter().map(|&(x, y)| DVec2::new(x, y)).collect(),
                segments: classes
                    .iter()
                    .map(|&o| SegmentDescriptor::plain(o))
                    .collect(),
            }],
            description: None,
            instances: Vec::new(),
        }
    }

    #[test]
    fn places_parse() {
        assert_eq!(parse_place("contour 2, segment 3"), (Some(2), Some(3)));
        assert_eq!(
            parse_place("contour 0, segments 1 and 2"),
            (Some(0), Some(1))
        );
        assert_eq!(parse_place("contour 1, point 4"), (Some(1), Some(4)));
        assert_eq!(parse_place("contour 0"), (Some(0), None));
        assert_eq!(parse_place("theta_deg"), (None, None));
    }

    #[test]
    fn the_parapet_as_drawn_keeps_its_falls_and_passes() {
        let text = include_str!("../../../../public/library/parapet.detail.json");
        let d = read_detail_drawing(text.as_bytes(), "parapet").unwrap();
        // Drawn, F03 rises 3.11 units in 100 (Table 5.1: A1 = 1.78°); regular, it is flat.
        let p = &d.contours[0].points;
        assert!((p[3].y - p[2].y).abs() > 0.01);
        assert_eq!(rule_failures(&d), vec![]);
        assert_eq!(
            library_detail("parapet").unwrap().contours[0].points[3].y,
            library_detail("parapet").unwrap().contours[0].points[2].y
        );
    }

    #[test]
    fn every_failure_is_reported_at_its_place() {
        use Orientation::*;
        // Contour crossing the bisector twice and ending in a '<' segment.
        let d = drawn(
            &[
                (1.0, 0.2),
                (-0.3, 0.2),
                (-0.3, -0.5),
                (0.6, -0.5),
                (0.6, -1.0),
                (0.8, -1.2),
            ],
            &[
                ParallelAxis1,
                ParallelAxis2,
                ParallelAxis1,
                ParallelAxis2,
                Angled,
            ],
            90.0,
        );
        let f = rule_failures(&d);
        let rules: Vec<Rule> = f.iter().map(|x| x.rule).collect();
        assert_eq!(rules, vec![Rule::FreeEnd, Rule::Bisector], "{f:?}");
        assert_eq!(f[0].segment, Some(4));
        assert_eq!(f[0].point, Some(DVec2::new(0.7, -1.1)));
        assert!(f[1].message.contains("3 time(s)"), "{}", f[1].message);
        // Two '=' on different lines: the vertex between them.
        let d = drawn(
            &[(1.0, 0.2), (0.5, 0.3), (-0.2, 0.3), (-0.2, -1.0)],
            &[ParallelAxis1, ParallelAxis1, ParallelAxis2],
            90.0,
        );
        let f = rule_failures(&d);
        assert_eq!(
            (f[0].rule, f[0].segment, f[0].point),
            (Rule::Classes, Some(1), Some(DVec2::new(0.5, 0.3))),
            "{f:?}"
        );
        // A repeated point.
        let d = drawn(
            &[(1.0, 0.2), (1.0, 0.2), (-0.2, -1.0)],
            &[ParallelAxis1, ParallelAxis2],
            90.0,
        );
        assert_eq!(rule_failures(&d)[0].rule, Rule::Shape);
    }

    #[test]
    fn failures_empty_exactly_when_the_reader_accepts() {
        use Orientation::*;
        let ok = drawn(
            &[(1.0, 0.2), (-0.2, 0.2), (-0.2, -1.0)],
            &[ParallelAxis1, ParallelAxis2],
            90.0,
        );
        assert!(rule_failures(&ok).is_empty());
        assert!(crate::detail::finish_detail(ok, "t").is_ok());
        // Envelope on the inner half of the bisector: refused by both.
        let inner = drawn(
            &[(1.0, -0.2), (0.2, -0.2), (0.2, -1.0)],
            &[ParallelAxis1, ParallelAxis2],
            90.0,
        );
        assert_eq!(rule_failures(&inner)[0].rule, Rule::Bisector);
        assert!(crate::detail::finish_detail(inner, "t").is_err());
    }

    #[test]
    fn a_chamfer_and_a_lengthened_end_are_marked() {
        use Orientation::*;
        // The uniform layer at 30°: the wall turns so that the corner angle is 30° < α = 40°.
        let d = crate::detail::finish_detail(
            drawn(
                &[(1.0, 0.2), (-0.2, 0.2), (-0.2, -1.0)],
                &[ParallelAxis1, ParallelAxis2],
                90.0,
            ),
            "t",
        )
        .unwrap();
        let b = Buildability {
            t: 0.05,
            alpha_deg: 40.0,
        };
        let m = instance_with_repairs(&d, 30.0, &b).unwrap();
        let chamfers: Vec<&RepairMark> = m
            .repairs
            .iter()
            .filter(|r| r.kind == RepairKind::Chamfered)
            .collect();
        assert_eq!(chamfers.len(), 1, "{:?}", m.repairs);
        assert_eq!(
            m.instance.contours[0].segments.len(),
            m.unrepaired.contours[0].segments.len() + 1
        );
        // No repair at 90° with the defaults.
        let m = instance_with_repairs(&d, 90.0, &Buildability::default()).unwrap();
        assert!(m.repairs.is_empty());
        // A free end shorter than T is lengthened to T.
        let short = crate::detail::finish_detail(
            drawn(
                &[(-0.195, 0.2), (-0.2, 0.2), (-0.2, -1.0)],
                &[ParallelAxis1, ParallelAxis2],
                90.0,
            ),
            "t",
        )
        .unwrap();
        let m = instance_with_repairs(
            &short,
            90.0,
            &Buildability {
                t: 0.01,
                alpha_deg: 20.0,
            },
        )
        .unwrap();
        assert_eq!(
            m.repairs.iter().map(|r| r.kind).collect::<Vec<_>>(),
            vec![RepairKind::Lengthened]
        );
        assert!((seg_len(&m.instance.contours[0], 0) - 0.01).abs() < 1e-12);
    }

    #[test]
    fn an_eliminated_segment_is_marked_with_its_origin() {
        use Orientation::*;
        // A 2 cm step between two '<' segments, eliminated once T = 5 cm.
        let d = crate::detail::finish_detail(
            drawn(
                &[
                    (1.0, 0.2),
                    (0.3, 0.2),
                    (0.0, 0.5),
                    (-0.02, 0.5),
                    (-0.3, 0.2),
                    (-0.3, -1.0),
                ],
                &[ParallelAxis1, Angled, ParallelAxis1, Angled, ParallelAxis2],
                90.0,
            ),
            "t",
        )
        .unwrap();
        let m = instance_with_repairs(
            &d,
            90.0,
            &Buildability {
                t: 0.05,
                alpha_deg: 20.0,
            },
        )
        .unwrap();
        let e: Vec<&RepairMark> = m
            .repairs
            .iter()
            .filter(|r| r.kind == RepairKind::Eliminated)
            .collect();
        assert_eq!(e.len(), 1, "{:?}", m.repairs);
        assert_eq!(e[0].segment, 2);
        assert!((e[0].point - DVec2::new(-0.01, 0.5)).length() < 1e-9);
    }
}
