//! Exact orientation predicates: which side of a line or a plane a point lies on, decided
//! exactly for the f64 coordinates given (Shewchuk's adaptive-precision determinants, the
//! `robust` crate that spade's triangulation uses too). A plain f64 cross product can
//! get the sign of a nearly-zero determinant wrong, and two tests of one configuration
//! (the same vertex seen from its two segments, a ray against both edges at a vertex) can
//! then disagree, which breaks a count or a classification. They are for the places where
//! such a sign decides topology and the method asks for no tolerance: the parity of a point
//! against the feature polyline (`feature::potential::crossings_above`), a corner's reflex
//! faces (`skeleton::corner::reflex_faces_of`) and a mesh edge's convexity
//! (`skeleton::extract::neighbours`). Where the method measures "within a tolerance" (ear
//! clipping, segment contact, the triangle crossing test) the test stays a distance compared
//! with `tolerance`'s model. The outward bisector's crossing of a contour
//! (`detail::check::bisector_crossings`, `compose::edge`) keeps its f64 half-open rule: the
//! templates put a vertex on the bisector by construction, where the f64 cross product
//! rounds to zero and the rule counts the vertex once, on the left, as meant; the exact sign
//! of the rounded coordinates would move it to one side or the other (mostly the right),
//! splitting another segment (corpus ul-cube-t0.1-d1 then changes its mesh).
//!
//! Only plus, minus and times on f64: the same answer natively and in WASM.

use std::cmp::Ordering;

use glam::{DVec2, DVec3};
use robust::{Coord, Coord3D};

fn c2(p: DVec2) -> Coord<f64> {
    Coord { x: p.x, y: p.y }
}

fn c3(p: DVec3) -> Coord3D<f64> {
    Coord3D {
        x: p.x,
        y: p.y,
        z: p.z,
    }
}

fn sign(x: f64) -> Ordering {
    x.partial_cmp(&0.0).unwrap_or(Ordering::Equal)
}

/// The exact sign of `cross2(b − a, c − a)`: `Greater` when `c` lies left of the directed
/// line a → b, `Less` right of it, `Equal` on it.
pub fn orient2d(a: DVec2, b: DVec2, c: DVec2) -> Ordering {
    sign(robust::orient2d(c2(a), c2(b), c2(c)))
}

/// The exact sign of the triple product `u · (v × w)`.
pub fn triple_sign(u: DVec3, v: DVec3, w: DVec3) -> Ordering {
    // robust's orient3d is det(a − d, b − d, c − d); with d the origin the differences
    // are exact, so it is det(u, v, w) = u · (v × w).
    sign(robust::orient3d(c3(u), c3(v), c3(w), c3(DVec3::ZERO)))
}

/// The exact side of `d` against the plane of the triangle (a, b, c): `Greater` on the side
/// its normal `(b − a) × (c − a)` points to, `Less` on the other, `Equal` in the plane (or
/// when the triangle has no plane).
pub fn plane_side(a: DVec3, b: DVec3, c: DVec3, d: DVec3) -> Ordering {
    // robust's orient3d(a, b, c, d) = det(a − d, b − d, c − d) = −(d − a)·((b − a) × (c − a))
    sign(robust::orient3d(c3(a), c3(b), c3(c), c3(d))).reverse()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_signs_follow_the_cross_products() {
        let (a, b) = (DVec2::ZERO, DVec2::X);
        assert_eq!(orient2d(a, b, DVec2::Y), Ordering::Greater);
        assert_eq!(orient2d(a, b, -DVec2::Y), Ordering::Less);
        assert_eq!(orient2d(a, b, DVec2::new(3.0, 0.0)), Ordering::Equal);
        assert_eq!(triple_sign(DVec3::X, DVec3::Y, DVec3::Z), Ordering::Greater);
        assert_eq!(triple_sign(DVec3::Y, DVec3::X, DVec3::Z), Ordering::Less);
        let (p, q, r) = (DVec3::ZERO, DVec3::X, DVec3::Y); // normal +z
        assert_eq!(
            plane_side(p, q, r, DVec3::new(0.3, 0.2, 1.0)),
            Ordering::Greater
        );
        assert_eq!(
            plane_side(p, q, r, DVec3::new(0.3, 0.2, -1.0)),
            Ordering::Less
        );
        assert_eq!(
            plane_side(p, q, r, DVec3::new(5.0, -2.0, 0.0)),
            Ordering::Equal
        );
        assert_eq!(plane_side(p, q, q, DVec3::Z), Ordering::Equal, "no plane");
    }

    /// The exact sign of `cross2(b − a, c − a)` for coordinates in [1/16, 16): scaled by
    /// 2^56 they are integers below 2^60, so the determinant is exact in i128.
    fn reference(a: DVec2, b: DVec2, c: DVec2) -> Ordering {
        let q = |x: f64| {
            assert!((0.0625..16.0).contains(&x));
            (x * (1u64 << 56) as f64) as i128
        };
        let (ax, ay, bx, by, cx, cy) = (q(a.x), q(a.y), q(b.x), q(b.y), q(c.x), q(c.y));
        ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)).cmp(&0)
    }

    #[test]
    fn nearly_collinear_points_get_the_exact_sign() {
        // points on the segment a–b up to rounding: the f64 cross product is as often
        // wrong in sign (or zero) as right; the predicate agrees with exact arithmetic
        let (a, b) = (DVec2::new(0.1, 0.3), DVec2::new(12.7, 9.1));
        let mut fast_wrong = 0;
        for k in 1..2000u32 {
            let c = a + (b - a) * (f64::from(k) / 2000.0 * 0.731);
            let exact = reference(a, b, c);
            assert_eq!(orient2d(a, b, c), exact, "point {k}");
            if sign(crate::geom::cross2(b - a, c - a)) != exact {
                fast_wrong += 1;
            }
        }
        // the sample does exercise the case the predicate is for
        assert!(fast_wrong > 100, "{fast_wrong}");
    }
}
