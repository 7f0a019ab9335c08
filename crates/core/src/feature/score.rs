//! Score fields and preservation scores (§7.1.2, §8 intro).
//!
//! While the base line is longer than zero, a point (x, y) of the face gets
//! `x̂ = |x| / (a/2)` (0 on the face's medial axis, 1 on the joints at the base line) and
//! `ŷ = y / y_max` (y_max: the highest vertex of the collection), and the field is one of
//! x̂²+ŷ², x̂·ŷ², x̂+ŷ² (thesis default), x̂. Once the base line is zero or shorter, §8 says
//! the field "is a linear function of the distance of the feature from the intersection point
//! of the joints measured along the (former) base line normal": we use
//! `|y − y_J| / max|y − y_J|` over the vertices (docs/ALGORITHM.md §7.1.2).
//!
//! The preservation score integrates the field along the feature (exactly: Simpson's rule
//! on each piece where x keeps its sign, every field being a polynomial of degree ≤ 3 there);
//! ×2 for `jC`, 0 for `g`, the sum over the group for `f`, infinite for an infinite
//! contraction length.

use crate::geom::DetMath;
use glam::DVec2;

use super::analysis::{contraction, joints_intersection};
use super::FeatureCollection;
use crate::config::ScoreField;

/// The normalisation of one collection's field at its current `s`.
#[derive(Debug, Clone, Copy)]
pub struct FieldFrame {
    pub field: ScoreField,
    /// Half base line length; `None` once the base line is zero or shorter.
    pub half_base: Option<f64>,
    pub y_max: f64,
    /// Height of the joints' intersection (used when `half_base` is `None`).
    pub y_joints: f64,
    pub dist_max: f64,
}

impl FieldFrame {
    pub fn new(c: &FeatureCollection, half_angle: f64, field: ScoreField) -> Self {
        let h = c.s * half_angle.dsin();
        let y_max = c.vertices.iter().fold(0.0_f64, |m, v| m.max(v.y));
        let y_joints = joints_intersection(c, half_angle).map_or(0.0, |p| p.y);
        let dist_max = c
            .vertices
            .iter()
            .fold(0.0_f64, |m, v| m.max((v.y - y_joints).abs()));
        let tiny = 1e-12;
        FieldFrame {
            field,
            half_base: if h > tiny { Some(h) } else { None },
            y_max: if y_max > tiny { y_max } else { 1.0 },
            y_joints,
            dist_max: if dist_max > tiny { dist_max } else { 1.0 },
        }
    }

    /// The field's value at `p`.
    pub fn value(&self, p: DVec2) -> f64 {
        match self.half_base {
            None => (p.y - self.y_joints).abs() / self.dist_max,
            Some(h) => {
                let x = p.x.abs() / h;
                let y = p.y / self.y_max;
                match self.field {
                    ScoreField::SumOfSquares => x * x + y * y,
                    ScoreField::XTimesYSquared => x * y * y,
                    ScoreField::XPlusYSquared => x + y * y,
                    ScoreField::X => x,
                }
            }
        }
    }

    /// ∫ field ds along the segment p→q (exact for the polynomial fields).
    pub fn integrate(&self, p: DVec2, q: DVec2) -> f64 {
        let mut pieces = vec![(p, q)];
        // split where x changes sign: |x| has a kink on the medial axis
        if (p.x < 0.0 && q.x > 0.0) || (p.x > 0.0 && q.x < 0.0) {
            let t = p.x / (p.x - q.x);
            let m = p + (q - p) * t;
            pieces = vec![(p, m), (m, q)];
        }
        pieces
            .into_iter()
            .map(|(a, b)| {
                let len = (b - a).length();
                len / 6.0 * (self.value(a) + 4.0 * self.value((a + b) * 0.5) + self.value(b))
            })
            .sum()
    }
}

/// Preservation score of every feature of `c` (§7.1.2).
pub fn preservation_scores(c: &FeatureCollection, half_angle: f64, field: ScoreField) -> Vec<f64> {
    let frame = FieldFrame::new(c, half_angle, field);
    let raw: Vec<f64> = (0..c.features.len())
        .map(|k| {
            let d = &c.features[k].descriptor;
            if d.generated {
                0.0
            } else {
                let s = frame.integrate(c.vertices[k], c.vertices[k + 1]);
                if d.joint_continuity {
                    2.0 * s
                } else {
                    s
                }
            }
        })
        .collect();
    (0..c.features.len())
        .map(|k| {
            let d = &c.features[k].descriptor;
            if d.generated {
                return 0.0;
            }
            if contraction(c, k).is_none() {
                return f64::INFINITY;
            }
            match d.fixed_shape {
                Some(g) => (0..c.features.len())
                    .filter(|&i| c.features[i].descriptor.fixed_shape == Some(g))
                    .map(|i| raw[i])
                    .sum(),
                None => raw[k],
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::feature::test_support::collection;

    #[test]
    fn x_plus_y2_integral_by_hand() {
        // half base 1 (s sin(λ/2) = 1), y_max 0.5; the feature from (−1, 0.5) to (1, 0.5):
        // field |x| + 1, integral over [−1, 1] = 1 + 2 = 3.
        let c = collection(1.0, &[(-1.0, 0.5), (1.0, 0.5)]);
        let f = FieldFrame::new(&c, std::f64::consts::FRAC_PI_2, ScoreField::XPlusYSquared);
        assert!((f.integrate(DVec2::new(-1.0, 0.5), DVec2::new(1.0, 0.5)) - 3.0).abs() < 1e-12);
        // x·y² on (0,0)→(1,0.5): y_max 0.5 so ŷ = t, x̂ = t, ∫ t³ · |d| dt = √1.25 / 4
        let g = FieldFrame::new(&c, std::f64::consts::FRAC_PI_2, ScoreField::XTimesYSquared);
        let v = g.integrate(DVec2::ZERO, DVec2::new(1.0, 0.5));
        assert!((v - 1.25_f64.sqrt() / 4.0).abs() < 1e-12, "{v}");
    }

    #[test]
    fn descriptors_change_scores() {
        let mut c = collection(1.0, &[(-1.0, 0.5), (0.0, 0.5), (1.0, 0.5)]);
        c.features[1].descriptor.generated = true;
        let s = preservation_scores(&c, std::f64::consts::FRAC_PI_2, ScoreField::X);
        assert_eq!(s[1], 0.0);
        // feature 0 is jC (joint-adjacent in the helper): 2·∫_{−1}^{0}|x| = 1
        assert!((s[0] - 1.0).abs() < 1e-12, "{}", s[0]);
    }

    #[test]
    fn fixed_shape_scores_are_summed() {
        // a bump (−0.5,0.5)→(0,1)→(0.5,0.5), both sides of fixed shape 7, field x:
        // each side ∫|x| = √0.5 · 0.25, the shape's score is their sum for both
        let mut c = collection(
            1.0,
            &[(-1.0, 0.5), (-0.5, 0.5), (0.0, 1.0), (0.5, 0.5), (1.0, 0.5)],
        );
        c.features[1].descriptor.fixed_shape = Some(7);
        c.features[2].descriptor.fixed_shape = Some(7);
        // make the sides contractible is not needed: a bump's sides have infinite
        // contraction length, so check the raw sum through a V instead
        let mut v = collection(
            1.0,
            &[(-1.0, 1.0), (-0.5, 1.0), (0.0, 0.5), (0.5, 1.0), (1.0, 1.0)],
        );
        v.features[1].descriptor.fixed_shape = Some(7);
        v.features[2].descriptor.fixed_shape = Some(7);
        let s = preservation_scores(&v, std::f64::consts::FRAC_PI_2, ScoreField::X);
        let side = 0.5_f64.sqrt() * 0.25;
        assert!(
            (s[1] - 2.0 * side).abs() < 1e-12 && (s[2] - 2.0 * side).abs() < 1e-12,
            "{s:?}"
        );
        let b = preservation_scores(&c, std::f64::consts::FRAC_PI_2, ScoreField::X);
        assert!(b[1].is_infinite() && b[2].is_infinite());
    }
}
