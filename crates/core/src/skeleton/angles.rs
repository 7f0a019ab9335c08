//! Angles of the corner skeleton (§6.2): face angles λ, the structural axes angle θ per
//! edge (eq. 6.3 and a direct construction), the joint angle φ (eq. 6.4), convexity.

use crate::geom::DetMath;
use glam::DVec3;
use serde::{Deserialize, Serialize};

use super::CornerSkeleton;
use crate::geom::angle_between;

/// Whether the building's material angle at an edge is below, at or above 180°.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Convexity {
    /// θ < 180°: an ordinary outside edge (roof edge, wall corner).
    Convex,
    /// θ = 180° (to `FLAT_SIN`): the two faces are one plane.
    Flat,
    /// θ > 180°: a re-entrant (inside) edge, e.g. a valley.
    Reentrant,
}

/// |sin| of the out-of-plane angle below which an edge counts as flat.
pub use crate::tolerance::EPS_ANGLE as FLAT_SIN;

/// The frame of the plane normal to edge `i` (§9.2, Fig. 9.11): the detail of edge `i`
/// is placed here with `x → u1`, `y → normal`, axis 2 → `u2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeFrame {
    /// Unit edge direction (away from the top).
    pub edge: DVec3,
    /// Unit vector in face `i` normal to the edge, pointing into the face (axis 1).
    pub u1: DVec3,
    /// Unit vector in face `i−1` normal to the edge, pointing into the face (axis 2).
    pub u2: DVec3,
    /// Outward normal of face `i` (the detail's +y).
    pub normal: DVec3,
}

impl CornerSkeleton {
    /// Face angle λ_i at the top between edge `i` and edge `i+1` (radians).
    pub fn face_angle(&self, i: usize) -> f64 {
        let n = self.n();
        angle_between(self.edges[i % n], self.edges[(i + 1) % n])
    }

    /// The frame of the plane normal to edge `i`.
    pub fn edge_frame(&self, i: usize) -> EdgeFrame {
        let n = self.n();
        let e = self.edges[i % n];
        let after = self.edges[(i + 1) % n];
        let before = self.edges[(i + n - 1) % n];
        let u1 = (after - e * after.dot(e)).normalize();
        let u2 = (before - e * before.dot(e)).normalize();
        EdgeFrame {
            edge: e,
            u1,
            u2,
            normal: self.face_frame(i).normal,
        }
    }

    /// Convexity of edge `i`: the side of face `i` on which face `i−1` lies.
    pub fn convexity(&self, i: usize) -> Convexity {
        let f = self.edge_frame(i);
        let out_of_plane = f.u2.dot(f.normal);
        if out_of_plane.abs() < FLAT_SIN && f.u1.dot(f.u2) < 0.0 {
            Convexity::Flat
        } else if out_of_plane < 0.0 {
            Convexity::Convex
        } else {
            Convexity::Reentrant
        }
    }

    /// θ of edge `i` by direct construction (radians): the two face planes intersected
    /// with the edge's normal plane give `u1` and `u2`; θ is the angle between them
    /// measured through the building (so > π at a re-entrant edge).
    pub fn theta(&self, i: usize) -> f64 {
        let f = self.edge_frame(i);
        let inner = angle_between(f.u1, f.u2);
        match self.convexity(i) {
            Convexity::Reentrant => std::f64::consts::TAU - inner,
            Convexity::Flat => std::f64::consts::PI,
            Convexity::Convex => inner,
        }
    }

    /// θ of edge `i` by eq. 6.3: cos θ = (cos φ − cos λ cos μ)/(sin λ sin μ), with λ, μ
    /// the face angles on both sides of the edge and φ the angle between its two
    /// neighbouring edges (the spherical law of cosines). Always in [0, π]: at a
    /// re-entrant edge the material angle is 2π minus this value.
    pub fn theta_eq63(&self, i: usize) -> f64 {
        let n = self.n();
        let lambda = self.face_angle(i);
        let mu = self.face_angle(i + n - 1);
        let phi = angle_between(self.edges[(i + n - 1) % n], self.edges[(i + 1) % n]);
        let c = (phi.dcos() - lambda.dcos() * mu.dcos()) / (lambda.dsin() * mu.dsin());
        c.clamp(-1.0, 1.0).dacos()
    }

    /// φ of eq. 6.4 (radians): the angle in face `face`'s segment plane between its base
    /// line and the joint line on edge `edge` (one of the face's two edges), for a
    /// convex edge: tan φ = tan(θ/2) cos(λ/2), λ the angle of face `face`.
    pub fn phi_eq64(&self, face: usize, edge: usize) -> f64 {
        let theta = self.theta(edge);
        ((0.5 * theta).dtan() * (0.5 * self.face_angle(face)).dcos()).datan()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_angles_by_hand() {
        let k = CornerSkeleton {
            top: DVec3::ZERO,
            edges: vec![-DVec3::X, -DVec3::Y, -DVec3::Z],
            scales: Vec::new(),
        };
        let right = std::f64::consts::FRAC_PI_2;
        for i in 0..3 {
            assert!((k.face_angle(i) - right).abs() < 1e-15);
            assert!((k.theta(i) - right).abs() < 1e-15);
            assert!((k.theta_eq63(i) - right).abs() < 1e-15);
            assert_eq!(k.convexity(i), Convexity::Convex);
            // tan φ = tan 45° · cos 45° = 1/√2
            assert!((k.phi_eq64(i, i).dtan() - 0.5f64.sqrt()).abs() < 1e-15);
        }
        // edge 0 (−x): axis 1 along −y in the roof z = 0, axis 2 along −z in the wall y = 0.
        let f = k.edge_frame(0);
        assert!((f.u1 + DVec3::Y).length() < 1e-15 && (f.u2 + DVec3::Z).length() < 1e-15);
    }

    #[test]
    fn notched_pyramid_has_one_reentrant_edge() {
        // A pyramid (apex up) whose edge 1 lies below the plane through edges 0 and 2
        // (normal (1, 1, 1), and e1·(1, 1, 1) = 2·0.2 − 1 < 0): the surface folds inward.
        let e = [
            DVec3::new(1., 0., -1.),
            DVec3::new(0.2, 0.2, -1.),
            DVec3::new(0., 1., -1.),
            DVec3::new(-1., -1., -1.),
        ];
        let k = CornerSkeleton {
            top: DVec3::ZERO,
            edges: e.iter().map(|v| v.normalize()).collect(),
            scales: Vec::new(),
        };
        assert_eq!(k.convexity(1), Convexity::Reentrant);
        assert_eq!(k.convexity(3), Convexity::Convex);
        let raw = k.theta_eq63(1);
        assert!((k.theta(1) - (std::f64::consts::TAU - raw)).abs() < 1e-12);
        assert!(k.theta(1) > std::f64::consts::PI);
    }
}
