//! Small geometric helpers shared by every stage.
//!
//! Tolerances live in `tolerance` (re-exported here for the stages that name them
//! through `geom`). User thresholds (T, α) live in `config::Params`, never here.

use glam::{DVec2, DVec3};

mod predicates;
mod triangles;
pub mod triangulate;

pub use crate::tolerance::{EPS_ANGLE, EPS_LEN};
pub use predicates::{orient2d, plane_side, triple_sign};
pub use triangles::{segment_crosses_triangle, triangles_intersect};

/// z-component of the 2d cross product.
#[inline]
pub fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Intersection of the lines `p + t·u` and `q + r·v`; `None` when parallel.
pub fn line_intersection(p: DVec2, u: DVec2, q: DVec2, v: DVec2) -> Option<DVec2> {
    let den = cross2(u, v);
    if den.abs() <= EPS_ANGLE * u.length() * v.length() {
        return None;
    }
    let t = cross2(q - p, v) / den;
    Some(p + u * t)
}

/// Unsigned angle between two vectors in radians, in [0, π].
pub fn angle_between(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().datan2(a.dot(b))
}

/// Unsigned angle between two 2d vectors in radians, in [0, π].
pub fn angle_between2(a: DVec2, b: DVec2) -> f64 {
    cross2(a, b).abs().datan2(a.dot(b))
}

/// Elementary functions that give the same bits natively and in WASM (SPEC invariant
/// "Deterministic"). `f64::sin` and friends call the platform's libm — glibc natively, a
/// port of musl's in wasm32 — whose last bits differ, and those bits reach the mesh hash.
/// Everything in the core goes through this trait; `crates/core/clippy.toml` disallows the
/// std methods so a new call site cannot slip back.
pub trait DetMath: Sized {
    fn dsin(self) -> f64;
    fn dcos(self) -> f64;
    fn dtan(self) -> f64;
    fn dacos(self) -> f64;
    fn datan(self) -> f64;
    fn datan2(self, x: f64) -> f64;
    fn dsin_cos(self) -> (f64, f64);
    /// Integer power by repeated multiplication (no platform `powi`).
    fn dpowi(self, n: i32) -> f64;
}

impl DetMath for f64 {
    fn dsin(self) -> f64 {
        libm::sin(self)
    }
    fn dcos(self) -> f64 {
        libm::cos(self)
    }
    fn dtan(self) -> f64 {
        libm::tan(self)
    }
    fn dacos(self) -> f64 {
        libm::acos(self)
    }
    fn datan(self) -> f64 {
        libm::atan(self)
    }
    fn datan2(self, x: f64) -> f64 {
        libm::atan2(self, x)
    }
    fn dsin_cos(self) -> (f64, f64) {
        (libm::sin(self), libm::cos(self))
    }
    fn dpowi(self, n: i32) -> f64 {
        let mut r = 1.0;
        for _ in 0..n.unsigned_abs() {
            r *= self;
        }
        if n < 0 {
            1.0 / r
        } else {
            r
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn intersection_of_axes() {
        let p = line_intersection(
            DVec2::new(0.0, 1.0),
            DVec2::X,
            DVec2::new(2.0, 0.0),
            DVec2::Y,
        )
        .unwrap();
        assert!((p - DVec2::new(2.0, 1.0)).length() < 1e-12);
        assert!(line_intersection(DVec2::ZERO, DVec2::X, DVec2::Y, DVec2::X).is_none());
    }

    #[test]
    fn angles() {
        assert!((angle_between(DVec3::X, DVec3::Y) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((angle_between2(DVec2::X, -DVec2::X) - std::f64::consts::PI).abs() < 1e-12);
    }
}
