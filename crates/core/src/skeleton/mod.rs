//! The corner skeleton (§6.1): a top and n ≥ 3 unit edge directions in cyclic order.
//!
//! Convention: face `i` lies between edge `i` (its *left* joint) and edge `i+1 mod n`
//! (its *right* joint); its outward normal is `normalize(e_i × e_{i+1})` for a convex
//! face. Edge `i` is shared by face `i−1` (where its detail's axis 2 lies) and face `i`
//! (axis 1). See docs/ALGORITHM.md, "Frames".

pub mod extract;

use crate::geom::DetMath;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use crate::error::ErrorKind;

mod angles;
mod corner;
pub(crate) use corner::nearest_real;

pub use angles::{Convexity, EdgeFrame, FLAT_SIN};
pub use corner::NormalisedSkeleton;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CornerSkeleton {
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub top: DVec3,
    /// Unit directions from the top along each edge, in cyclic order.
    #[cfg_attr(feature = "ts", ts(as = "Vec<[f64; 3]>"))]
    pub edges: Vec<DVec3>,
    /// Per edge, the factor k_i ∈ (0, 1] of the segment planes' distance along it: the
    /// segment plane of face i at s passes through `top + s·k_i·e_i` and
    /// `top + s·k_{i+1}·e_{i+1}`, so the corner's d on edge i is k_i·d (a *per-edge d*,
    /// docs/ALGORITHM.md, "Compound corners"). Empty: 1 on every edge (the thesis' one d).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub scales: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SkeletonError {
    #[error("{place}: {message}")]
    Invalid { place: String, message: String },
    #[error("{0}")]
    NoCorner(String),
    #[error("internal error in skeleton (please file an issue): {0}")]
    Internal(String),
}

impl SkeletonError {
    pub fn kind(&self) -> ErrorKind {
        match self {
            SkeletonError::Invalid { .. } | SkeletonError::NoCorner(_) => ErrorKind::BadInput,
            SkeletonError::Internal(_) => ErrorKind::Internal,
        }
    }
}

/// The frame of one face's segment planes (Def. 7.1): a point with 2d coordinates
/// `(x, y)` in the segment plane at parameter `s` (the plane normal to the face through
/// `top + s·e_left` and `top + s·e_right`) is
/// `top + s·(e_left + e_right)/2 + x·x_axis + y·normal`.
/// x runs along the base line from the left joint to the right joint, y is outward.
/// `s < 0` continues the same family of planes beyond the top (Fig. 7.9).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FaceFrame {
    pub top: DVec3,
    pub left: DVec3,
    pub right: DVec3,
    pub x_axis: DVec3,
    pub normal: DVec3,
    /// λ/2, half the face angle at the top. With per-edge scales (`CornerSkeleton::scales`)
    /// the angle whose sine is half the base line per unit s, |right − left|/2, so that
    /// every 2d rule (half base s·sin, Δs = δa / 2·sin) holds as written.
    pub half_angle: f64,
    /// Whether `left` and `right` are scaled edge directions (per-edge d): the segment
    /// planes are then normal to the base line, not to the face's bisector.
    #[serde(default)]
    pub skewed: bool,
}

impl FaceFrame {
    pub fn new(top: DVec3, left: DVec3, right: DVec3) -> Self {
        let x_axis = (right - left).normalize();
        let normal = left.cross(right).normalize();
        let half_angle = 0.5 * crate::geom::angle_between(left, right);
        FaceFrame {
            top,
            left,
            right,
            x_axis,
            normal,
            half_angle,
            skewed: false,
        }
    }

    /// The frame of a face whose segment planes pass through `top + s·left` and
    /// `top + s·right` for scaled edge directions (|left|, |right| ≤ 1: per-edge d). A
    /// left-group point moved by −Δs·left lands in the plane at s − Δs shifted by
    /// +Δs·|right − left|/2 along the base line (its height kept), a right-group point
    /// by the opposite: the 2d dynamics of §7.3 with sin(λ/2) replaced by |right − left|/2.
    pub fn scaled(top: DVec3, left: DVec3, right: DVec3) -> Self {
        let h = (0.5 * (right - left).length()).min(1.0);
        FaceFrame {
            half_angle: h.datan2((1.0 - h * h).max(0.0).sqrt()),
            skewed: true,
            ..FaceFrame::new(top, left, right)
        }
    }

    /// How far the segment plane advances along its normal per unit of s (cos(λ/2) for
    /// the thesis' one d).
    pub fn advance(&self) -> f64 {
        if self.skewed {
            (0.5 * (self.left + self.right)).dot(self.plane_normal())
        } else {
            self.half_angle.dcos()
        }
    }

    /// 3d position of the 2d point `p` in the segment plane at `s`.
    pub fn point(&self, s: f64, p: DVec2) -> DVec3 {
        self.top + (self.left + self.right) * (0.5 * s) + self.x_axis * p.x + self.normal * p.y
    }

    /// Unit normal of the segment planes: the in-face direction of the face's bisector.
    pub fn plane_normal(&self) -> DVec3 {
        if self.skewed {
            // in the face, normal to the base line, towards the base line from the top
            let c = self.normal.cross(self.x_axis).normalize();
            if c.dot(self.left + self.right) < 0.0 {
                -c
            } else {
                c
            }
        } else {
            (self.left + self.right).normalize()
        }
    }

    /// 2d coordinates of a 3d point `q` of the segment plane at `s` (inverse of `point`).
    pub fn coords(&self, s: f64, q: DVec3) -> DVec2 {
        let r = q - self.top - (self.left + self.right) * (0.5 * s);
        DVec2::new(r.dot(self.x_axis), r.dot(self.normal))
    }

    /// Half the base line length at `s` (negative beyond the top).
    pub fn half_base(&self, s: f64) -> f64 {
        s * self.half_angle.dsin()
    }

    /// Change of `s` when the base line shortens by `delta_a` (§7.3: ∂h = h/a·∂a).
    pub fn delta_s(&self, delta_a: f64) -> f64 {
        delta_a / (2.0 * self.half_angle.dsin())
    }
}

impl CornerSkeleton {
    pub fn n(&self) -> usize {
        self.edges.len()
    }

    /// Frame of face `i` (between edge i and edge i+1).
    pub fn face_frame(&self, i: usize) -> FaceFrame {
        let n = self.n();
        if self.scales.is_empty() {
            FaceFrame::new(self.top, self.edges[i % n], self.edges[(i + 1) % n])
        } else {
            FaceFrame::scaled(
                self.top,
                self.edges[i % n] * self.scale(i),
                self.edges[(i + 1) % n] * self.scale(i + 1),
            )
        }
    }

    /// The factor of the segment planes' distance along edge `i` (`scales`; 1 without).
    pub fn scale(&self, i: usize) -> f64 {
        if self.scales.is_empty() {
            1.0
        } else {
            self.scales[i % self.scales.len()]
        }
    }

    /// Unit normal of the bisector plane of edge `i` (the plane through the edge that
    /// halves the dihedral angle between face i−1 and face i; it contains the joint).
    /// At a flat edge (θ = 180°, the virtual edge of a reflex face) the two normals agree
    /// and the bisector plane is the plane through the edge and that normal: its normal is
    /// the in-face direction u1 (the joint line is then normal to the base line, φ = 90°
    /// of eq. 6.4).
    pub fn bisector_normal(&self, i: usize) -> DVec3 {
        let n = self.n();
        let before = self.face_frame((i + n - 1) % n).normal;
        let after = self.face_frame(i).normal;
        let m = after - before;
        if m.length() < FLAT_SIN {
            return self.edge_frame(i).u1;
        }
        m.normalize()
    }

    /// Unit 2d direction, in face `face`'s segment plane, of the joint line on edge
    /// `edge` (which must be the face's left or right edge), pointing outward (y > 0).
    pub fn joint_direction(&self, face: usize, edge: usize) -> DVec2 {
        let frame = self.face_frame(face);
        let m = self.bisector_normal(edge);
        let d = DVec2::new(m.dot(frame.normal), -m.dot(frame.x_axis));
        let d = d.normalize();
        if d.y < 0.0 {
            -d
        } else {
            d
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> CornerSkeleton {
        CornerSkeleton {
            top: DVec3::ZERO,
            edges: vec![-DVec3::X, -DVec3::Y, -DVec3::Z],
            scales: Vec::new(),
        }
    }

    #[test]
    fn a_per_edge_d_keeps_the_2d_rules_of_a_face() {
        // The cube corner with d halved on edge 1 (−y): face 0's segment plane at s runs
        // through (−s, 0, 0) and (0, −s/2, 0), the line −x − 2y = s of the z = 0 face, at
        // s/√5 from the top; its base line is s·√(1 + 1/4) long.
        let k = CornerSkeleton {
            scales: vec![1.0, 0.5, 1.0],
            ..cube()
        };
        let f = k.face_frame(0);
        let s = 0.8;
        assert!((f.half_base(s) - 0.5 * s * 1.25f64.sqrt()).abs() < 1e-15);
        assert!((f.advance() - 1.0 / 5f64.sqrt()).abs() < 1e-15);
        let n = f.plane_normal();
        assert!(n.dot(f.x_axis).abs() < 1e-15 && n.z.abs() < 1e-15);
        assert!((n - DVec3::new(-1.0, -2.0, 0.0) / 5f64.sqrt()).length() < 1e-15);
        // the base line's ends are the plane's points on the two edges
        let ends = [
            f.point(s, DVec2::new(-f.half_base(s), 0.0)),
            f.point(s, DVec2::new(f.half_base(s), 0.0)),
        ];
        assert!((ends[0] - DVec3::new(-s, 0.0, 0.0)).length() < 1e-15);
        assert!((ends[1] - DVec3::new(0.0, -0.5 * s, 0.0)).length() < 1e-15);
        // a left-group point moved by −Δs·(its edge's scaled direction) lies in the plane
        // at s − Δs, shifted by +δa/2 along the base line at the same height (§7.3)
        let p = DVec2::new(-0.1, 0.07);
        let ds = 0.3;
        let moved = f.point(s, p) - f.left * ds;
        let q = f.coords(s - ds, moved);
        let half_da = f.half_base(s) - f.half_base(s - ds);
        assert!((q - DVec2::new(p.x + half_da, p.y)).length() < 1e-15);
        assert!((f.point(s - ds, q) - moved).length() < 1e-15);
        assert!((f.delta_s(2.0 * half_da) - ds).abs() < 1e-15);
        // without scales the frame is the thesis' one
        assert!(!cube().face_frame(0).skewed);
        assert!((cube().face_frame(0).advance() - 0.5f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn cube_face_normals_point_outward() {
        let k = cube();
        assert!((k.face_frame(0).normal - DVec3::Z).length() < 1e-12);
        assert!((k.face_frame(1).normal - DVec3::X).length() < 1e-12);
        assert!((k.face_frame(2).normal - DVec3::Y).length() < 1e-12);
    }

    #[test]
    fn cube_segment_plane_and_joint_match_spec_example() {
        // SPEC worked example: F1's segment plane at s = d is x + y = −d and meets the
        // offset edge of e1 (y = z = t) in (−d−t, t, t).
        let (d, t) = (2.0, 0.3);
        let k = cube();
        let f = k.face_frame(0);
        let a = f.half_base(d);
        let dir = k.joint_direction(0, 0);
        // left joint line: (−a, 0) + r·dir, at height t
        let p = DVec2::new(-a, 0.0) + dir * (t / dir.y);
        let q = f.point(d, p);
        assert!((q - DVec3::new(-d - t, t, t)).length() < 1e-12, "{q}");
    }
}
