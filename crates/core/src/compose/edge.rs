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
///
/// The crossing is the joint point the two faces share, and each part's segment at it is
/// a joint-adjacent feature that can never be contracted: a part shorter than T there is
/// an arris shorter than T on the corner's surface (beside whatever closes the corner).
/// So when the crossing splits a chamfer or bevel into a part shorter than T (`t`), that
/// segment is cut deeper, parallel to itself, until both parts are T (`snap_crossing`).
pub(crate) fn split_envelope(
    detail: &Detail,
    theta: f64,
    t: f64,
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
    // `source[j]`: the detail segment that segment j of `pts` comes from (`None`: a chamfer
    // cut at the crossing)
    let mut pts = pts.clone();
    let mut source: Vec<Option<usize>> = (0..pts.len() - 1).map(Some).collect();
    let (mut k, mut x) = (k, x);
    if let Some(snap) = snap_crossing(&pts, contour, b, k, x, t) {
        (pts[k], pts[k + 1], x) = (snap.from, snap.to, snap.crossing);
    } else if let Some(cut) = chamfer_corner(&pts, b, k, x, t) {
        (pts, source, k, x) = cut;
    } else if let Some((moved, crossing)) =
        shift_corner(&pts, contour, b, k, x, t).filter(|_| theta < std::f64::consts::PI)
    {
        (pts, x) = (moved, crossing);
    }
    // a chamfer cut into a fixed shape belongs to it (as the §5.3 repair's chamfer does)
    let group = |j: Option<usize>| j.and_then(|j| contour.segments[j].fixed_shape);
    let chamfer_group = source.iter().position(Option::is_none).and_then(|c| {
        let (l, r) = (
            group(source[c - 1]),
            group(source.get(c + 1).copied().flatten()),
        );
        (l == r).then_some(l).flatten()
    });
    let info = |j: usize| match source[j] {
        Some(j) => SegmentInfo {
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
        },
        None => SegmentInfo {
            detail_class: Some(Orientation::Angled),
            ..SegmentInfo::made(owner, chamfer_group)
        },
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

/// A split segment moved parallel to itself: its ends slid along their neighbours' lines.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Snap {
    /// New `pts[k]`, `pts[k + 1]`, and the crossing with the bisector ray between them.
    from: DVec2,
    to: DVec2,
    crossing: DVec2,
}

/// The ends of segment k (0: pts[k], 1: pts[k + 1]) whose part up to the crossing `x` is
/// shorter than T but more than a point, the shorter first.
fn short_ends(pts: &[DVec2], k: usize, x: DVec2, short: f64, point: f64) -> Vec<usize> {
    let parts = [(x - pts[k]).length(), (pts[k + 1] - x).length()];
    let mut order: Vec<usize> = (0..2)
        .filter(|&e| parts[e] > point && parts[e] < short)
        .collect();
    order.sort_by(|&a, &c| parts[a].total_cmp(&parts[c]));
    order
}

/// A segment moved from `old` to `new` keeps its direction and does not become newly
/// shorter than T (`short`).
fn keeps_segment(old: DVec2, new: DVec2, short: f64) -> bool {
    old.dot(new) > 0.0 && (new.length() >= short || new.length() >= old.length())
}

/// Where the bisector crosses the segment `k` = A→B (drawn at an angle, `<`: a chamfer or
/// a bevel) at `x` and a part is shorter than T (`t`), the segment is
/// moved parallel to itself, its ends sliding along their neighbours' lines, until both
/// parts are T: the least move that does it. Its angle with both neighbours, and their
/// lines, stay; only how deep it cuts changes. Taken only when both neighbours keep their
/// direction and do not become newly shorter than T, the crossing stays on the outward
/// ray and the only one, and the envelope stays simple; otherwise `None` and the part is
/// left as it is (docs/ALGORITHM.md, "Composition"). A fixed shape's segments move too, as
/// the §5.3 repairs' do: buildability before pose.
fn snap_crossing(
    pts: &[DVec2],
    contour: &crate::detail::Contour,
    b: DVec2,
    k: usize,
    x: DVec2,
    t: f64,
) -> Option<Snap> {
    let short = crate::tolerance::short_below(t);
    let size = crate::tolerance::size_of(pts.iter().map(|p| p.length()));
    let point = crate::tolerance::weld_tolerance(size);
    let n = pts.len();
    if short_ends(pts, k, x, short, point).is_empty() || k == 0 || k + 2 >= n {
        return None;
    }
    if contour.segments[k].orientation != Orientation::Angled {
        return None;
    }
    let (a, bb) = (pts[k], pts[k + 1]);
    let u = (bb - a).normalize();
    // the lines of S moved by h: the points Y with cross2(u, Y − A) = h
    let (da, db) = (a - pts[k - 1], bb - pts[k + 2]);
    let (ca, cb, cr) = (cross2(u, da), cross2(u, db), cross2(u, b));
    let tiny = crate::tolerance::NEAR_ZERO;
    if ca.abs() <= tiny * da.length() || cb.abs() <= tiny * db.length() || cr.abs() <= tiny {
        return None;
    }
    let moved = |h: f64| {
        let from = a + da * (h / ca);
        let to = bb + db * (h / cb);
        let crossing = b * ((h + cross2(u, a)) / cr);
        (from, to, crossing)
    };
    // both parts are affine in h: part(h) = part(0) + rate·h
    let part = |h: f64| {
        let (from, to, crossing) = moved(h);
        [(crossing - from).dot(u), (to - crossing).dot(u)]
    };
    let (p0, p1) = (part(0.0), part(1.0));
    let mut h = 0.0f64;
    for e in 0..2 {
        let rate = p1[e] - p0[e];
        if p0[e] >= t {
            continue;
        }
        if rate.abs() <= tiny {
            return None;
        }
        let need = (t - p0[e]) / rate;
        if h != 0.0 && need.signum() != h.signum() {
            return None;
        }
        h = if need.abs() > h.abs() { need } else { h };
    }
    let (from, to, crossing) = moved(h);
    let now = part(h);
    if now.iter().any(|&l| l < short) || crossing.dot(b) <= 0.0 {
        return None;
    }
    let mut q = pts.to_vec();
    q[k] = from;
    q[k + 1] = to;
    // the neighbours keep their direction and do not become newly short
    let keeps = [(k - 1, k), (k + 1, k + 2)].iter().all(|&(i, j)| {
        let (old, new) = (pts[j] - pts[i], q[j] - q[i]);
        keeps_segment(old, new, short)
    });
    // the bisector ray still crosses the envelope once, in S
    let side: Vec<f64> = q.iter().map(|p| cross2(b, *p)).collect();
    let once = (0..n - 1)
        .filter(|&j| j != k && (side[j] >= 0.0) != (side[j + 1] >= 0.0))
        .all(|j| {
            let r = side[j] / (side[j] - side[j + 1]);
            (q[j] + (q[j + 1] - q[j]) * r).dot(b) <= 0.0
        });
    (keeps && once && simple(&q, point)).then_some(Snap { from, to, crossing })
}

/// Where the bisector crosses segment `k` at `x` within T (`t`) of its end vertex P — a
/// corner of the envelope that bulges out along the bisector (P further out than `x`) —
/// the corner is cut off by a chamfer normal to the
/// bisector, its ends on P's two segments, as deep as makes each face's part of it T: the
/// corner's mitre runs through the detail within T of its corner, and without the chamfer
/// one face would get a part shorter than T there. Taken only when both segments keep their
/// direction and do not become newly shorter than T and the envelope stays simple.
/// The chamfer belongs to the fixed shape both its neighbours belong to, if any. Returns the
/// new points, each segment's source (`None`: the chamfer), the chamfer's index and the
/// crossing on it.
#[allow(clippy::type_complexity)]
fn chamfer_corner(
    pts: &[DVec2],
    b: DVec2,
    k: usize,
    x: DVec2,
    t: f64,
) -> Option<(Vec<DVec2>, Vec<Option<usize>>, usize, DVec2)> {
    let short = crate::tolerance::short_below(t);
    let size = crate::tolerance::size_of(pts.iter().map(|p| p.length()));
    let point = crate::tolerance::weld_tolerance(size);
    let n = pts.len();
    // e: the short part's end (0: P = pts[k], 1: P = pts[k + 1]); the shorter first
    let order = short_ends(pts, k, x, short, point);
    for e in order {
        // P, its far end F along the split segment, its other neighbour O
        let (p, f, o) = if e == 0 {
            (k, k + 1, k.checked_sub(1)?)
        } else {
            (k + 1, k, k + 2)
        };
        if o >= n || pts[p].dot(b) <= x.dot(b) {
            continue;
        }
        let (pp, ds, dobj) = (pts[p], pts[f] - pts[p], pts[o] - pts[p]);
        let (sb, ob) = (ds.dot(b), dobj.dot(b));
        if sb >= 0.0 || ob >= 0.0 {
            continue; // both segments must run inward from the corner
        }
        // the chamfer line {Y · b = h}: its ends on the two segments, the crossing at h·b;
        // each end's distance from the bisector is affine in h
        let ends = |h: f64| {
            let a = pp + ds * ((h - pp.dot(b)) / sb);
            let c = pp + dobj * ((h - pp.dot(b)) / ob);
            (a, c)
        };
        let side = |q: DVec2| cross2(b, q);
        let (sf, sp) = (side(pts[f]).signum(), side(pp).signum());
        let h0 = pp.dot(b);
        let (a0, c0) = ends(h0);
        let (a1, c1) = ends(h0 - 1.0);
        // sf·side(a(h)) ≥ T and sp·side(c(h)) ≥ T, h below h0
        let need = |v0: f64, v1: f64| {
            let rate = v1 - v0; // per unit of depth
            if v0 >= t {
                Some(0.0)
            } else {
                (rate > crate::tolerance::NEAR_ZERO).then(|| (t - v0) / rate)
            }
        };
        let (Some(da), Some(dc)) = (
            need(sf * side(a0), sf * side(a1)),
            need(sp * side(c0), sp * side(c1)),
        ) else {
            continue;
        };
        let depth = da.max(dc);
        if depth <= 0.0 {
            continue;
        }
        let h = h0 - depth;
        let (a, c) = ends(h);
        let crossing = b * h;
        if crossing.dot(b) <= 0.0
            || sf * side(a) < short
            || sp * side(c) < short
            || (a - pp).dot(ds) <= 0.0
            || (c - pp).dot(dobj) <= 0.0
        {
            continue;
        }
        // the two segments keep their direction and do not become newly short
        let keeps = [(a, pts[f]), (c, pts[o])].iter().all(|&(from, to)| {
            let (old, new) = (to - pp, to - from);
            keeps_segment(old, new, short)
        });
        if !keeps {
            continue;
        }
        // P becomes the chamfer's two ends, in the envelope's order
        let mut q = pts.to_vec();
        let mut source: Vec<Option<usize>> = (0..n - 1).map(Some).collect();
        let chamfer = if e == 0 {
            q.splice(p..=p, [c, a]);
            source.insert(p, None);
            p
        } else {
            q.splice(p..=p, [a, c]);
            source.insert(p, None);
            p
        };
        if !simple(&q, point) {
            continue;
        }
        return Some((q, source, chamfer, crossing));
    }
    None
}

/// Where the bisector crosses segment `k` at `x` within T (`t`) of its end vertex P and
/// neither the move of a chamfer (`snap_crossing`) nor a chamfer of the corner
/// (`chamfer_corner`) gives both faces T — a segment drawn parallel to an axis (a layer's
/// top) whose corner P is cut off by the bisector by millimetres, next to a segment that
/// runs almost normal to the bisector (so that a chamfer normal to it would eat that
/// segment) — P's *other* segment O, when it is drawn at an angle (`<`: a bevel, a
/// fascia; one drawn parallel to an axis is a layer's face and stays), is moved parallel to itself until P lies on the
/// crossing: P slides along the split segment's line to `x`, O's far end Q along the line of
/// its own other neighbour (a free end moves with P). The split segment then goes whole to
/// one face, O keeps its direction and its angles, and no face gets a part shorter than T
/// there: such a part is the first feature of its face, joint-adjacent and never contracted,
/// whose continuation across the joint the other face's join may have merged into another
/// edge's feature (random corners 960, 1989: an arris of millimetres no rule allows). Taken
/// only when the segments that change keep their direction and do not become newly shorter
/// than T, the two segments at P lie on the two sides of the bisector, no other segment
/// crosses the outward ray and the envelope stays simple. Returns the new points and the
/// crossing (= the moved P). Asked at convex edges only (the caller): at re-entrant ones
/// the move made two random corners' joins take a deeper step that left an angle below α
/// or a cap through a strip (192, 1696), and none of the corners it repairs was re-entrant.
fn shift_corner(
    pts: &[DVec2],
    contour: &crate::detail::Contour,
    b: DVec2,
    k: usize,
    x: DVec2,
    t: f64,
) -> Option<(Vec<DVec2>, DVec2)> {
    let short = crate::tolerance::short_below(t);
    let size = crate::tolerance::size_of(pts.iter().map(|p| p.length()));
    let point = crate::tolerance::weld_tolerance(size);
    let n = pts.len();
    let order = short_ends(pts, k, x, short, point);
    let side = |q: DVec2| cross2(b, q);
    for e in order {
        // P, the split segment's far end F, O's far end Q and Q's other neighbour R
        let (p, f) = if e == 0 { (k, k + 1) } else { (k + 1, k) };
        let (o, r) = if e == 0 {
            let Some(o) = k.checked_sub(1) else { continue };
            (o, o.checked_sub(1))
        } else {
            if k + 2 >= n {
                continue;
            }
            (k + 2, (k + 3 < n).then_some(k + 3))
        };
        // O drawn parallel to an axis is a layer's face: moving it would change the layer
        if contour.segments[p.min(o)].orientation != Orientation::Angled {
            continue;
        }
        let (pp, q0) = (pts[p], pts[o]);
        let dq = q0 - pp;
        let q1 = match r {
            Some(r) => crate::geom::line_intersection(x, dq, pts[r], q0 - pts[r])?,
            None => q0 + (x - pp),
        };
        let mut q = pts.to_vec();
        q[p] = x;
        q[o] = q1;
        // the changed segments keep their direction and do not become newly short
        let mut changed = vec![(p.min(f), p.max(f)), (p.min(o), p.max(o))];
        if let Some(r) = r {
            changed.push((o.min(r), o.max(r)));
        }
        let keeps = changed.iter().all(|&(i, j)| {
            let (old, new) = (pts[j] - pts[i], q[j] - q[i]);
            keeps_segment(old, new, short)
        });
        // the two segments at P run to the two sides of the bisector, no other one crosses
        // the outward ray
        let apart =
            side(q[f]) * side(q[o]) < 0.0 && side(q[f]).abs() > point && side(q[o]).abs() > point;
        let s: Vec<f64> = q.iter().map(|v| side(*v)).collect();
        let once = (0..n - 1)
            .filter(|&j| j != p.min(f) && j != p.min(o))
            .all(|j| {
                (s[j] >= 0.0) == (s[j + 1] >= 0.0) || {
                    let w = s[j] / (s[j] - s[j + 1]);
                    (q[j] + (q[j + 1] - q[j]) * w).dot(b) <= 0.0
                }
            });
        if keeps && apart && once && simple(&q, point) {
            return Some((q, x));
        }
    }
    None
}

/// True when no two non-neighbouring segments of the open polyline `v` meet and no two
/// neighbours fold back onto each other.
fn simple(v: &[DVec2], eps: f64) -> bool {
    let m = v.len().saturating_sub(1);
    (0..m).all(|a| {
        let (a0, a1) = (v[a], v[a + 1]);
        let fold = a + 1 < m && {
            let (d1, d2) = (a1 - a0, v[a + 2] - a1);
            cross2(d1, d2).abs() <= eps * d1.length() * d2.length() && d1.dot(d2) < 0.0
        };
        !fold && (a + 2..m).all(|c| !super::polyline::segments_meet(a0, a1, v[c], v[c + 1], eps))
    })
}
