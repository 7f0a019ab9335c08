//! Geometry of one feature collection: directions, angles between neighbours, the
//! segment polygon's side tests, and the contraction length of each feature (§7.1.1)
//! read through the step model of docs/ALGORITHM.md ("How a step moves the geometry").
//!
//! Tolerance policy: `geom::EPS_LEN` scaled by the collection's size decides "same point"
//! and "horizontal"; T and α never enter here.

use crate::geom::DetMath;
use glam::DVec2;

use super::FeatureCollection;
use crate::geom::{cross2, line_intersection, EPS_LEN};

/// Where the polyline is cut for a contraction step (docs/ALGORITHM.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cut {
    /// Inside horizontal feature `k`: vertices `0..=k` go left, `k+1..` go right.
    Inside(usize),
    /// At vertex `j` (never a joint vertex): vertices `0..j` go left, `j+1..` go right and
    /// `v_j` slides to the intersection of its two features' shifted lines.
    Vertex(usize),
}

/// Length scale of a collection (for relative tolerances).
pub fn scale(c: &FeatureCollection) -> f64 {
    let mut m: f64 = 1.0;
    for v in &c.vertices {
        m = m.max(v.x.abs()).max(v.y.abs());
    }
    m
}

/// Two points closer than this are one point in this collection.
pub fn eps(c: &FeatureCollection) -> f64 {
    EPS_LEN * scale(c) * 10.0
}

pub fn direction(c: &FeatureCollection, k: usize) -> DVec2 {
    c.vertices[k + 1] - c.vertices[k]
}

pub fn length(c: &FeatureCollection, k: usize) -> f64 {
    direction(c, k).length()
}

/// A feature is horizontal (`=`) when its end points have the same height.
pub fn is_horizontal(c: &FeatureCollection, k: usize) -> bool {
    direction(c, k).y.abs() <= eps(c)
}

/// Angle at vertex `j` between feature `j−1` and feature `j`, in [0, π] (π: straight).
pub fn vertex_angle(c: &FeatureCollection, j: usize) -> f64 {
    let a = c.vertices[j - 1] - c.vertices[j];
    let b = c.vertices[j + 1] - c.vertices[j];
    crate::geom::angle_between2(a, b)
}

/// Half the base line length (negative beyond the top).
pub fn half_base(c: &FeatureCollection, half_angle: f64) -> f64 {
    c.s * half_angle.dsin()
}

/// The joints' intersection point in 2d (`None` when the joints are parallel).
pub fn joints_intersection(c: &FeatureCollection, half_angle: f64) -> Option<DVec2> {
    let h = half_base(c, half_angle);
    line_intersection(
        DVec2::new(-h, 0.0),
        c.left_joint,
        DVec2::new(h, 0.0),
        c.right_joint,
    )
}

/// Signed side of `p` against the left joint line: negative inside the face.
pub fn left_joint_side(c: &FeatureCollection, half_angle: f64, p: DVec2) -> f64 {
    cross2(c.left_joint, p - DVec2::new(-half_base(c, half_angle), 0.0))
}

/// Signed side of `p` against the right joint line: positive inside the face.
pub fn right_joint_side(c: &FeatureCollection, half_angle: f64, p: DVec2) -> f64 {
    cross2(c.right_joint, p - DVec2::new(half_base(c, half_angle), 0.0))
}

/// The vertices after closing the polyline at `cut` by `delta_a` (docs/ALGORITHM.md):
/// the left group shifts by +δa/2, the right group by −δa/2, a sliding vertex goes to the
/// intersection of its two features' shifted lines. `None` when those lines are parallel.
pub fn close_vertices(c: &FeatureCollection, cut: Cut, delta_a: f64) -> Option<Vec<DVec2>> {
    close_vertices_at(c, &[(cut, delta_a)])
}

fn cut_position(cut: Cut) -> f64 {
    match cut {
        Cut::Inside(k) => k as f64 + 0.5,
        Cut::Vertex(j) => j as f64,
    }
}

/// Several cuts at once (the parent–child procedure, §8.2): the base line shortens by the
/// sum; a vertex shifts by half the sum minus every δa of the cuts on its left, so each group
/// between two cuts translates rigidly (planar sweeps).
pub fn close_vertices_at(c: &FeatureCollection, cuts: &[(Cut, f64)]) -> Option<Vec<DVec2>> {
    let total: f64 = cuts.iter().map(|x| x.1).sum();
    let shift = |i: usize| {
        let left: f64 = cuts
            .iter()
            .filter(|(cut, _)| cut_position(*cut) < i as f64)
            .map(|x| x.1)
            .sum();
        DVec2::new(0.5 * total - left, 0.0)
    };
    let mut out: Vec<DVec2> = c
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| *v + shift(i))
        .collect();
    for (cut, _) in cuts {
        if let Cut::Vertex(j) = *cut {
            if j == 0 || j + 1 >= c.vertices.len() {
                return None;
            }
            let da = direction(c, j - 1);
            let db = direction(c, j);
            out[j] = line_intersection(
                c.vertices[j - 1] + shift(j - 1),
                da,
                c.vertices[j + 1] + shift(j + 1),
                db,
            )?;
        }
    }
    Some(out)
}

/// Signed length of feature `k` (along its direction before the step) after closing.
fn signed_length_after(c: &FeatureCollection, k: usize, cut: Cut, delta_a: f64) -> Option<f64> {
    let v = close_vertices(c, cut, delta_a)?;
    let d = direction(c, k);
    Some((v[k + 1] - v[k]).dot(d) / d.length())
}

/// Rate of change of feature `k`'s length per unit δa at `cut` (every length is linear
/// in δa under the step model).
pub fn length_rate(c: &FeatureCollection, k: usize, cut: Cut) -> Option<f64> {
    let l0 = signed_length_after(c, k, cut, 0.0)?;
    let l1 = signed_length_after(c, k, cut, 1.0)?;
    Some(l1 - l0)
}

/// The contraction of one feature: where to cut and how far it can close.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contraction {
    pub cut: Cut,
    /// δa that reduces the feature to a point (§7.1.1).
    pub length: f64,
    /// d(length)/d(δa), negative.
    pub rate: f64,
}

/// Contraction length of feature `k` (§7.1.1, our reading of the cut-off Def. 7.3 — see
/// docs/ALGORITHM.md §7.1.1): a horizontal feature running left to right closes inside
/// itself by its own length; any other feature is cut at its lower end point, which slides
/// along the neighbour on that side; its contraction length is the horizontal chord from its
/// upper end point to that neighbour's line, i.e. the δa at which it shrinks to a point.
/// `None` = infinite: the lower end is a joint vertex, or the feature does not shrink
/// (a step between two heights, a vertical face beside a horizontal one).
pub fn contraction(c: &FeatureCollection, k: usize) -> Option<Contraction> {
    let d = direction(c, k);
    let m = c.features.len();
    if is_horizontal(c, k) {
        if d.x > 0.0 {
            return Some(Contraction {
                cut: Cut::Inside(k),
                length: d.x,
                rate: -1.0,
            });
        }
        return None;
    }
    let lower = if c.vertices[k].y < c.vertices[k + 1].y {
        k
    } else {
        k + 1
    };
    if lower == 0 || lower == m {
        return None;
    }
    let cut = Cut::Vertex(lower);
    let rate = length_rate(c, k, cut)?;
    if rate >= -1e-12 {
        return None;
    }
    let length = d.length() / -rate;
    Some(Contraction { cut, length, rate })
}

/// The features whose length changes when the polyline is closed at `cut` (the reach of
/// a feature contraction, §9.3.1).
pub fn reach(cut: Cut) -> Vec<usize> {
    match cut {
        Cut::Inside(k) => vec![k],
        Cut::Vertex(j) => vec![j - 1, j],
    }
}

/// True when two segments that share no end point intersect (or touch).
pub fn segments_touch(p1: DVec2, p2: DVec2, q1: DVec2, q2: DVec2, eps: f64) -> bool {
    let d1 = cross2(p2 - p1, q1 - p1);
    let d2 = cross2(p2 - p1, q2 - p1);
    let d3 = cross2(q2 - q1, p1 - q1);
    let d4 = cross2(q2 - q1, p2 - q1);
    let lp = (p2 - p1).length().max(eps);
    let lq = (q2 - q1).length().max(eps);
    if ((d1 > eps * lp && d2 < -eps * lp) || (d1 < -eps * lp && d2 > eps * lp))
        && ((d3 > eps * lq && d4 < -eps * lq) || (d3 < -eps * lq && d4 > eps * lq))
    {
        return true;
    }
    let on = |a: DVec2, b: DVec2, p: DVec2, l: f64| {
        cross2(b - a, p - a).abs() <= eps * l
            && (p - a).dot(b - a) >= -eps * l
            && (p - b).dot(a - b) >= -eps * l
    };
    on(p1, p2, q1, lp) || on(p1, p2, q2, lp) || on(q1, q2, p1, lq) || on(q1, q2, p2, lq)
}

/// First pair of non-adjacent features that intersect (the polyline must stay simple).
pub fn self_intersection(c: &FeatureCollection) -> Option<(usize, usize)> {
    let e = eps(c);
    let m = c.features.len();
    for i in 0..m {
        for j in (i + 2)..m {
            let (p1, p2) = (c.vertices[i], c.vertices[i + 1]);
            let (q1, q2) = (c.vertices[j], c.vertices[j + 1]);
            if segments_touch(p1, p2, q1, q2, e) {
                return Some((i, j));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::feature::test_support::collection;

    #[test]
    fn horizontal_feature_contracts_by_its_length() {
        let c = collection(1.0, &[(-1.0, 0.2), (-0.3, 0.2), (-0.3, 0.5), (1.0, 0.5)]);
        let k = contraction(&c, 0).unwrap();
        assert_eq!(k.cut, Cut::Inside(0));
        assert!((k.length - 0.7).abs() < 1e-12);
        // the vertical step has infinite contraction length (it only translates)
        assert!(contraction(&c, 1).is_none());
    }

    #[test]
    fn v_notch_side_contracts_by_chord_from_its_upper_end() {
        // V notch: (−1,1) → (0,0.5) → (0.5,1): the right side's lower end (0,0.5) slides
        // along the left side (slope −1/2); the chord from (0.5,1) to the left side's line
        // y = 0.5 − 0.5x at height 1 is x = −1: length 1.5.
        let c = collection(
            2.0,
            &[(-2.0, 1.0), (-1.0, 1.0), (0.0, 0.5), (0.5, 1.0), (2.0, 1.0)],
        );
        let k = contraction(&c, 2).unwrap();
        assert_eq!(k.cut, Cut::Vertex(2));
        assert!((k.length - 1.5).abs() < 1e-12, "{}", k.length);
        // the left side: chord from (−1,1) to the right side's line y = 0.5 + x at 1: x = 0.5
        let l = contraction(&c, 1).unwrap();
        assert!((l.length - 1.5).abs() < 1e-12, "{}", l.length);
    }
}
