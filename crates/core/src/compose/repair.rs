//! Buildability repair of a face's segment composition (§5.3, Fig. 5.6; ARQ3: "the
//! feature collection assembly rules … guarantee that the result is a buildable
//! 2-manifold with boundary").
//!
//! The detail's θ-instance is already repaired in the detail frame (`detail::repair`),
//! but the segment composition projects it obliquely: a part of edge i's envelope is
//! projected along e_i onto a segment plane that is not normal to e_i, which stretches
//! horizontal distances by 1/cos(λ/2) and makes angles sharper (a 30° corner of the plinth
//! becomes 13.4° in face 2 of `corpus/lib-plinth-tri-th030`). So the joined polyline of
//! each face gets the same §5.3 rules, with the joint points fixed (they are shared with
//! the neighbour face and lie on the joint lines; docs/ALGORITHM.md "Composition"):
//! 1. the shortest *inner* segment below T (not joint-adjacent) is eliminated by
//!    intersecting its two neighbours (Fig. 5.6 left), when both keep their direction, no
//!    neighbour becomes shorter than T that was not already, and the polyline stays simple;
//! 2. the sharpest angle below α is chamfered (Fig. 5.6 right) by a new segment of length
//!    exactly T forming the same angle, 90° + φ/2, with both neighbours; each neighbour
//!    must keep ≥ T after the cut (a joint-adjacent neighbour cannot be lengthened: its
//!    joint end is fixed); an inner neighbour too short for the cut is eliminated first
//!    (rule 1's way), a joint-adjacent one is cut off whole by a chamfer from its joint
//!    point (`chamfer_from_joint`).
//!
//! A violation no rule can repair is left as it is: the validator names it.
//!
//! Thresholds are the validator's (`tolerance::short_below`, `tolerance::sharp_below`,
//! segments up to the weld tolerance count as eliminated points), so the repair fires
//! exactly where the validator would fail the initial collection and nowhere else.
//!
//! Termination: rule 1 removes a segment and rule 2 creates neither a short segment nor
//! a sharp angle (T long, neighbours ≥ T, angles 90° + φ/2 > α since α < 90°), so each
//! round removes a violation; a round limit turns a bug into an `Internal` error.

use super::polyline::{first_self_intersection, Polyline, SegmentInfo};
use crate::geom::{angle_between2, line_intersection, DetMath};

struct Limits {
    t: f64,
    short: f64,
    alpha: f64,
    /// Segments up to this length are eliminated points (`tolerance::weld_tolerance`).
    point: f64,
}

fn len(p: &Polyline, k: usize) -> f64 {
    (p.vertices[k + 1] - p.vertices[k]).length()
}

/// The angle (radians) at inner vertex `k` between segments `k − 1` and `k`.
fn angle_at(p: &Polyline, k: usize) -> f64 {
    angle_between2(
        p.vertices[k - 1] - p.vertices[k],
        p.vertices[k + 1] - p.vertices[k],
    )
}

/// The polyline with inner segment `k` (1 ≤ k ≤ m − 2) eliminated, if rule 1 allows it.
fn eliminate(p: &Polyline, k: usize, lim: &Limits) -> Option<Polyline> {
    let v = &p.vertices;
    let (u, w) = (v[k] - v[k - 1], v[k + 2] - v[k + 1]);
    let x = line_intersection(v[k - 1], u, v[k + 1], w)?;
    let (before, after) = (x - v[k - 1], v[k + 2] - x);
    // both neighbours keep their direction and do not become newly short
    if before.dot(u) <= 0.0 || after.dot(w) <= 0.0 {
        return None;
    }
    for (new, old) in [(before.length(), u.length()), (after.length(), w.length())] {
        if new < lim.short && new < old {
            return None;
        }
    }
    let mut q = p.clone();
    q.vertices[k] = x;
    q.vertices.remove(k + 1);
    q.segments.remove(k);
    simple(q, lim)
}

/// The polyline with the angle at inner vertex `k` chamfered, if rule 2 allows it.
fn chamfer(p: &Polyline, k: usize, lim: &Limits) -> Option<Polyline> {
    let m = p.segments.len();
    let phi = angle_at(p, k);
    let cut = lim.t / (2.0 * (0.5 * phi).dsin());
    for s in [k - 1, k] {
        if len(p, s) - cut < lim.short {
            // an inner neighbour too short to take the cut goes first (rule 1's way); a
            // joint-adjacent one is cut off whole, from its joint point
            return if s != 0 && s != m - 1 {
                eliminate(p, s, lim)
            } else {
                chamfer_from_joint(p, k, s, lim)
            };
        }
    }
    let v = p.vertices[k];
    let a = v + (p.vertices[k - 1] - v).normalize() * cut;
    let b = v + (p.vertices[k + 1] - v).normalize() * cut;
    let (left, right) = (&p.segments[k - 1], &p.segments[k]);
    // the owner of the longer neighbour (ties: the left one), as the join's merged end
    let owner = if len(p, k) > len(p, k - 1) {
        right.owner
    } else {
        left.owner
    };
    let fixed_shape = if left.fixed_shape == right.fixed_shape {
        left.fixed_shape
    } else {
        None
    };
    let chamfer = SegmentInfo::made(owner, fixed_shape);
    let mut q = p.clone();
    q.vertices[k] = a;
    q.vertices.insert(k + 1, b);
    q.segments.insert(k, chamfer);
    simple(q, lim)
}

/// Rule 2 at vertex `k` whose joint-adjacent neighbour `s` (segment 0 or m − 1) is too
/// short for the cut of T: that neighbour is cut off whole, by a chamfer from its joint
/// point (which stays) to the point of the other neighbour as far from the vertex, so the
/// chamfer forms 90° + φ/2 > α with the other neighbour, as rule 2's does. Taken when the
/// chamfer is ≥ T, the other neighbour keeps ≥ T and the polyline stays simple. The
/// chamfer is the face's new joint-adjacent feature, of the joint's edge and no detail
/// segment (it no longer continues the neighbour face's part of one: an arris at the
/// seam). The projection along the edge sharpens the angle at a corner of the envelope
/// that the bisector cut near it (random corner 1110: the plinth's 62.8° corner at 58.1° in
/// the face, α = 59.3°, its joint-adjacent part 0.024 m, T = 0.015).
fn chamfer_from_joint(p: &Polyline, k: usize, s: usize, lim: &Limits) -> Option<Polyline> {
    let other = if s == k - 1 { k } else { k - 1 };
    let phi = angle_at(p, k);
    let cut = len(p, s);
    if 2.0 * cut * (0.5 * phi).dsin() < lim.short || len(p, other) - cut < lim.short {
        return None;
    }
    let v = p.vertices[k];
    let far = if other == k { k + 1 } else { k - 1 };
    let end = v + (p.vertices[far] - v).normalize() * cut;
    let info = &p.segments[s];
    let chamfer = SegmentInfo::made(info.owner, None);
    let mut q = p.clone();
    q.vertices[k] = end;
    q.segments[s] = chamfer;
    simple(q, lim)
}

fn simple(q: Polyline, lim: &Limits) -> Option<Polyline> {
    first_self_intersection(&q, lim.point)
        .is_none()
        .then_some(q)
}

/// Inner segments shorter than T (not eliminated points), shortest first.
fn short_segments(p: &Polyline, lim: &Limits) -> Vec<usize> {
    let m = p.segments.len();
    let mut ks: Vec<usize> = (1..m.saturating_sub(1))
        .filter(|&k| len(p, k) > lim.point && len(p, k) < lim.short)
        .collect();
    ks.sort_by(|&a, &b| len(p, a).total_cmp(&len(p, b)).then(a.cmp(&b)));
    ks
}

/// Inner vertices whose angle is below α, sharpest first (both segments longer than a
/// point: the validator measures no angle at an eliminated segment).
fn sharp_vertices(p: &Polyline, lim: &Limits) -> Vec<usize> {
    let m = p.segments.len();
    let mut ks: Vec<usize> = (1..m)
        .filter(|&k| {
            len(p, k - 1) > lim.point && len(p, k) > lim.point && angle_at(p, k) < lim.alpha
        })
        .collect();
    ks.sort_by(|&a, &b| angle_at(p, a).total_cmp(&angle_at(p, b)).then(a.cmp(&b)));
    ks
}

/// Apply the §5.3 rules to a face's joined polyline until none fires (module doc).
pub(crate) fn repair(p: Polyline, t: f64, alpha_deg: f64) -> Result<Polyline, String> {
    let size = crate::tolerance::size_of(p.vertices.iter().map(|v| v.length()));
    let lim = Limits {
        t,
        short: crate::tolerance::short_below(t),
        alpha: crate::tolerance::sharp_below(alpha_deg.to_radians()),
        point: crate::tolerance::weld_tolerance(size),
    };
    let mut p = p;
    let rounds = 2 * (p.segments.len() + p.vertices.len()) + 8;
    for _ in 0..rounds {
        let next = short_segments(&p, &lim)
            .into_iter()
            .find_map(|k| eliminate(&p, k, &lim))
            .or_else(|| {
                sharp_vertices(&p, &lim)
                    .into_iter()
                    .find_map(|k| chamfer(&p, k, &lim))
            });
        match next {
            Some(q) => p = q,
            None => return Ok(p),
        }
    }
    Err(format!(
        "the buildability repair (§5.3) did not settle after {rounds} rounds"
    ))
}

#[cfg(test)]
#[path = "repair_tests.rs"]
mod tests;
