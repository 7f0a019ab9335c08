//! Joining the free ends of a face's two polylines (§6.3, Fig. 6.7, Fig. 9.15).
//!
//! `left` runs from the left joint to edge i's free end A, `right` from edge i+1's free
//! end B to the right joint. The joint points are never moved (they are shared with the
//! neighbour faces). Candidates, tried in this order, the first valid one wins:
//! 1. both ends horizontal and |h_A − h_B| ≤ T (Fig. 6.7 a): a uniform height, the
//!    *higher* one first (so that no construction layer is cut), else the lower one;
//!    the lower (higher) end segment moves to it, its inner vertex sliding along its
//!    neighbour segment, and the two end segments become one feature; an end segment that
//!    starts at its joint cannot slide (the joint point is shared): it tilts instead (only
//!    its free end moves, by at most T) and the other end meets it at its free end's x;
//! 2. the two end segments' lines intersect (Fig. 9.15, Fig. 6.7 c): both are extended or
//!    trimmed to the intersection;
//! 3. a vertical step appended to the higher polyline (Fig. 6.7 b, d), at the higher free
//!    end's x, else at the lower free end's x; the other polyline is extended (its end
//!    segment) or cut at its first crossing with that vertical, counted from its joint
//!    (overlapping details are trimmed as deep as needed); details that overlap across
//!    the whole face get the step midway between the free ends, else at the face's middle.
//!
//! 4. a vertical step in the gap between the two details' proper parts (the vertices
//!    before the free ends): midway between the left's last and the right's first inner
//!    vertex.
//!
//! A candidate is valid when every segment it touched is ≥ T and keeps its direction, the
//! joined vertices lie above the base line (y > 0: Fig. 6.7 c/d's crossing of the base
//! line is not buildable) and the whole polyline is simple. A step that cuts a polyline
//! before its end segment (*deep*: part of the detail's section is lost) is taken only
//! when no valid candidate keeps both sections whole: the free ends' drawn lengths carry
//! no information (§6.3), so a step placed at a free end's tip must not decide that a
//! detail is cut where a step in the gap between the details keeps both.

use glam::DVec2;

use super::polyline::{first_self_intersection, Polyline, SegmentInfo};
use crate::feature::FeatureOrientation;
use crate::geom::{line_intersection, EPS_LEN};

/// |dy|/|d| below which an end segment counts as horizontal when its class does not say.
use crate::tolerance::EPS_ANGLE as HORIZONTAL_SIN;

fn is_horizontal(p: &Polyline, k: usize) -> bool {
    let (a, b) = p.segment(k);
    p.segments[k].exact == Some(FeatureOrientation::Horizontal)
        || (b - a).y.abs() <= HORIZONTAL_SIN * (b - a).length()
}

/// The joined polyline, or the reasons why every candidate failed; and whether it cut
/// either detail before its end segment (`deep`: only when no valid candidate keeps both
/// sections whole).
pub(crate) fn join_reporting(
    left: &Polyline,
    right: &Polyline,
    t: f64,
    keep_sections: bool,
) -> Result<(Polyline, bool), String> {
    let m = left.segments.len();
    let a = left.last();
    let b = right.vertices[0];
    let mut tried: Vec<(Polyline, Vec<usize>, Vec<usize>, bool)> = Vec::new();
    let mut reasons: Vec<String> = Vec::new();
    let both_horizontal = is_horizontal(left, m - 1) && is_horizontal(right, 0);
    if both_horizontal && (a.y - b.y).abs() <= t {
        for h in [a.y.max(b.y), a.y.min(b.y)] {
            match uniform(left, right, h) {
                Ok((p, touched, moved)) => tried.push((p, touched, moved, false)),
                Err(r) => reasons.push(r),
            }
        }
    }
    match intersection(left, right) {
        Ok((p, touched, moved)) => tried.push((p, touched, moved, false)),
        Err(r) => reasons.push(r),
    }
    // the step goes at the higher free end's x first (Fig. 6.7: appended to the higher one);
    // details that overlap across the whole face need it in between
    let ends = if a.y >= b.y { [a.x, b.x] } else { [b.x, a.x] };
    let gap = 0.5 * (left.vertices[m - 1].x + right.vertices[1].x);
    for x in [ends[0], ends[1], 0.5 * (a.x + b.x), 0.0, gap] {
        match step(left, right, x) {
            Ok(c) => tried.push(c),
            Err(r) => reasons.push(r),
        }
    }
    let mut first_deep = None;
    for (candidate, touched, moved, deep) in tried {
        match validate(&candidate, &touched, &moved, t) {
            Ok(()) if !deep || !keep_sections => return Ok((candidate, deep)),
            Ok(()) => {
                if first_deep.is_none() {
                    first_deep = Some(candidate);
                }
            }
            Err(r) => reasons.push(r),
        }
    }
    match first_deep {
        Some(candidate) => Ok((candidate, true)),
        None => Err(reasons.join("; ")),
    }
}

/// Point on the line through `p` with direction `dir` at height `h`.
fn at_height(p: DVec2, dir: DVec2, h: f64) -> Option<DVec2> {
    if dir.y.abs() <= HORIZONTAL_SIN * dir.length() {
        return None;
    }
    Some(p + dir * ((h - p.y) / dir.y))
}

fn uniform(
    left: &Polyline,
    right: &Polyline,
    h: f64,
) -> Result<(Polyline, Vec<usize>, Vec<usize>), String> {
    let m = left.segments.len();
    let mut lv = left.vertices.clone();
    let mut rv = right.vertices.clone();
    // An end segment moves to the height h by sliding its inner vertex along its neighbour
    // segment; one that starts at its joint (or whose neighbour is horizontal) cannot slide:
    // only its free end moves (it *tilts* by at most T over its length).
    let mut tilt_left = false;
    let mut tilt_right = false;
    if (lv[m].y - h).abs() > EPS_LEN {
        let slid = if m >= 2 {
            let (p, q) = left.segment(m - 2);
            at_height(p, q - p, h)
        } else {
            None
        };
        match slid {
            Some(v) => lv[m - 1] = v,
            None => tilt_left = true,
        }
        lv[m].y = h;
    }
    if (rv[0].y - h).abs() > EPS_LEN {
        let slid = if right.segments.len() >= 2 {
            let (p, q) = right.segment(1);
            at_height(p, q - p, h)
        } else {
            None
        };
        match slid {
            Some(v) => rv[1] = v,
            None => tilt_right = true,
        }
        rv[0].y = h;
    }
    if tilt_left || tilt_right {
        // The tilted end keeps its free end's x; the other (horizontal) end meets it there.
        let junction = if tilt_left { lv[m] } else { rv[0] };
        if (junction - lv[m - 1]).dot(left.last() - lv[m - 1]) <= 0.0
            || (rv[1] - junction).dot(rv[1] - right.vertices[0]) <= 0.0
        {
            return Err(format!("height {h:.6}: an end segment would reverse"));
        }
        let mut vertices = lv[..m].to_vec();
        vertices.push(junction);
        vertices.extend_from_slice(&rv[1..]);
        let mut segments = left.segments.clone();
        segments[m - 1].exact = if tilt_left {
            None
        } else {
            segments[m - 1].exact
        };
        segments.extend_from_slice(&right.segments);
        segments[m].exact = if tilt_right { None } else { segments[m].exact };
        let touched = (m.saturating_sub(2)..=m + 1)
            .filter(|&k| k < segments.len())
            .collect();
        return Ok((Polyline { vertices, segments }, touched, vec![m]));
    }
    // Both ends horizontal at h: one feature from the left polyline's last inner vertex to
    // the right's first. It belongs to the edge of the joint it starts or ends at, if any
    // (left first), else to the longer end segment's (ties: the left one).
    let left_len = (lv[m] - lv[m - 1]).length();
    let right_len = (rv[1] - rv[0]).length();
    let take_right = m > 1 && (right.segments.len() == 1 || right_len > left_len);
    let mut merged = if take_right {
        right.segments[0].clone()
    } else {
        left.segments[m - 1].clone()
    };
    merged.exact = Some(FeatureOrientation::Horizontal);
    if (rv[1] - lv[m - 1]).x <= 0.0 {
        return Err(format!(
            "height {h:.6}: the free ends overlap beyond their end segments"
        ));
    }
    let mut vertices = lv[..m].to_vec();
    vertices.extend_from_slice(&rv[1..]);
    let mut segments: Vec<SegmentInfo> = left.segments[..m - 1].to_vec();
    segments.push(merged);
    segments.extend_from_slice(&right.segments[1..]);
    let touched = (m.saturating_sub(2)..=m)
        .filter(|&k| k < segments.len())
        .collect();
    Ok((Polyline { vertices, segments }, touched, vec![m - 1, m]))
}

fn intersection(
    left: &Polyline,
    right: &Polyline,
) -> Result<(Polyline, Vec<usize>, Vec<usize>), String> {
    let m = left.segments.len();
    let (l0, l1) = left.segment(m - 1);
    let (r0, r1) = right.segment(0);
    let p = line_intersection(l0, l1 - l0, r0, r1 - r0)
        .ok_or("intersection: the end segments are parallel")?;
    if (p - l0).dot(l1 - l0) <= 0.0 || (r1 - p).dot(r1 - r0) <= 0.0 {
        return Err("intersection: it lies behind an end segment".into());
    }
    let mut vertices = left.vertices[..m].to_vec();
    vertices.push(p);
    vertices.extend_from_slice(&right.vertices[1..]);
    let mut segments = left.segments.clone();
    segments.extend_from_slice(&right.segments);
    Ok((Polyline { vertices, segments }, vec![m - 1, m], vec![m]))
}

/// The part of `left` (joint first) up to its first crossing with the vertical line at
/// `x`, counted from the joint; past the free end, the end segment extended to it. The
/// flag: cut before the end segment (`deep`).
fn cut_at_x(left: &Polyline, x: f64) -> Option<(Polyline, bool)> {
    let m = left.segments.len();
    let param = |k: usize| {
        let (a, b) = left.segment(k);
        let dx = b.x - a.x;
        if dx.abs() <= HORIZONTAL_SIN * (b - a).length() {
            None
        } else {
            Some(((x - a.x) / dx, a + (b - a) * ((x - a.x) / dx)))
        }
    };
    let keep = |k: usize, point: DVec2| {
        let mut vertices = left.vertices[..=k].to_vec();
        vertices.push(point);
        Polyline {
            vertices,
            segments: left.segments[..=k].to_vec(),
        }
    };
    for k in 0..m {
        if let Some((tau, point)) = param(k) {
            if tau > crate::tolerance::NEAR_ZERO && tau <= 1.0 {
                return Some((keep(k, point), k + 1 < m));
            }
        }
    }
    match param(m - 1) {
        Some((tau, point)) if tau > 1.0 => Some((keep(m - 1, point), false)),
        _ => None,
    }
}

/// A vertical step at `x` (Fig. 6.7 b/d): both polylines cut (or their end segments
/// extended) at x, counted from their joints, and joined by a `|` feature owned by the
/// higher one. Cutting deeper than the end segment is what overlapping details need.
fn step(
    left: &Polyline,
    right: &Polyline,
    x: f64,
) -> Result<(Polyline, Vec<usize>, Vec<usize>, bool), String> {
    let (l, deep_l) = cut_at_x(left, x)
        .ok_or_else(|| format!("step at x = {x:.6}: the left polyline does not reach it"))?;
    let (r, deep_r) = cut_at_x(&right.clone().reversed(), x)
        .ok_or_else(|| format!("step at x = {x:.6}: the right polyline does not reach it"))?;
    let r = r.reversed();
    let deep = deep_l || deep_r;
    let (pl, pr) = (l.last(), r.vertices[0]);
    let ml = l.segments.len();
    let mut vertices = l.vertices.clone();
    let mut segments = l.segments.clone();
    if (pl - pr).length() <= EPS_LEN {
        vertices.extend_from_slice(&r.vertices[1..]);
        segments.extend_from_slice(&r.segments);
        return Ok((
            Polyline { vertices, segments },
            vec![ml - 1, ml],
            vec![ml],
            deep,
        ));
    }
    let higher = if pl.y > pr.y {
        &l.segments[ml - 1]
    } else {
        &r.segments[0]
    };
    segments.push(SegmentInfo {
        exact: Some(FeatureOrientation::Vertical),
        ..SegmentInfo::made(higher.owner, None)
    });
    vertices.extend_from_slice(&r.vertices);
    segments.extend_from_slice(&r.segments);
    Ok((
        Polyline { vertices, segments },
        vec![ml - 1, ml, ml + 1],
        vec![ml, ml + 1],
        deep,
    ))
}

fn validate(p: &Polyline, touched: &[usize], moved: &[usize], t: f64) -> Result<(), String> {
    for &k in touched {
        let (a, b) = p.segment(k);
        if (b - a).length() < t {
            return Err(format!(
                "a joined segment would be {:.6} long, shorter than T = {t}",
                (b - a).length()
            ));
        }
    }
    if moved.iter().any(|&k| p.vertices[k].y <= 0.0) {
        return Err("a joined free end would reach the base line (Fig. 6.7 c/d)".into());
    }
    if let Some((a, b)) = first_self_intersection(p, EPS_LEN) {
        return Err(format!(
            "the joined polyline would cross itself (segments {a} and {b})"
        ));
    }
    Ok(())
}
