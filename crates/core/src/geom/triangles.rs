//! Do two triangles cross? A careful f64 plane/interval test (Möller 1997) with a
//! tolerance: two triangles cross when their common part is longer than `tol` — touching
//! is not crossing. The validator's self-intersection check (`validate::intersect`) and the
//! cap's ear clipping (`solution::cap`, `solution::cap_ears`) both ask it.

use glam::{DVec2, DVec3};

/// Signed distances of `t`'s vertices to the plane of `p` (unit normal); `None` when `p`
/// has no plane.
fn distances(p: &[DVec3; 3], t: &[DVec3; 3]) -> Option<(DVec3, [f64; 3])> {
    let n = (p[1] - p[0]).cross(p[2] - p[0]);
    if n.length() == 0.0 {
        return None;
    }
    let n = n.normalize();
    Some((n, t.map(|q| n.dot(q - p[0]))))
}

/// The interval that triangle `t` (distances `d` to the other plane) covers on the line
/// with direction `dir`.
fn interval(t: &[DVec3; 3], d: [f64; 3], dir: DVec3, tol: f64) -> Option<(f64, f64)> {
    let mut ts: Vec<f64> = Vec::with_capacity(3);
    for k in 0..3 {
        if d[k].abs() <= tol {
            ts.push(dir.dot(t[k]));
        }
        let (i, j) = (k, (k + 1) % 3);
        if (d[i] > tol && d[j] < -tol) || (d[i] < -tol && d[j] > tol) {
            let r = d[i] / (d[i] - d[j]);
            ts.push(dir.dot(t[i] + (t[j] - t[i]) * r));
        }
    }
    let lo = ts.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

/// Do the triangles cross over more than `tol`?
pub fn triangles_intersect(a: &[DVec3; 3], b: &[DVec3; 3], tol: f64) -> bool {
    let (Some((na, db)), Some((nb, da))) = (distances(a, b), distances(b, a)) else {
        return false;
    };
    let side = |d: [f64; 3]| d.iter().all(|&x| x > tol) || d.iter().all(|&x| x < -tol);
    if side(db) || side(da) {
        return false;
    }
    // Coplanar within the tolerance: every vertex of one lies within `tol` of the other's
    // plane. The planes' intersection line is then ill-defined (two strips of one plane
    // meeting at a seam differ by ~1e-8 rad after rounding) and the interval test along it
    // would report the whole projections as overlapping; test the overlap in the plane.
    if db.iter().all(|x| x.abs() <= tol) {
        return coplanar_overlap(a, b, na, tol);
    }
    if da.iter().all(|x| x.abs() <= tol) {
        return coplanar_overlap(b, a, nb, tol);
    }
    let dir = na.cross(nb);
    if dir.length() <= crate::tolerance::NEAR_ZERO {
        return false; // parallel planes farther apart than tol
    }
    let dir = dir.normalize();
    let (Some(ia), Some(ib)) = (interval(a, da, dir, tol), interval(b, db, dir, tol)) else {
        return false;
    };
    ia.1.min(ib.1) - ia.0.max(ib.0) > tol
}

/// Does the segment `a`–`b` cross triangle `t` over more than `tol`? Through its plane at a
/// point inside it by more than `tol` (an end on the plane is touching), or lying in its
/// plane with a part longer than `tol` inside it by more than `tol` (along an edge is
/// touching). The contraction asks it of a face's standing section against another face's
/// new strip (`contract::overlap::crosses_apart`).
pub fn segment_crosses_triangle(a: DVec3, b: DVec3, t: &[DVec3; 3], tol: f64) -> bool {
    let n = (t[1] - t[0]).cross(t[2] - t[0]);
    if n.length() == 0.0 {
        return false;
    }
    let n = n.normalize();
    let (da, db) = (n.dot(a - t[0]), n.dot(b - t[0]));
    let u = n.any_orthonormal_vector();
    let v = n.cross(u);
    let flat = |p: DVec3| DVec2::new(p.dot(u), p.dot(v));
    let tri = t.map(flat);
    // inward edge normals (the triangle's winding either way) and their offsets, shrunk by tol
    let ccw = crate::geom::cross2(tri[1] - tri[0], tri[2] - tri[0]) > 0.0;
    let halves: Vec<(DVec2, f64)> = (0..3)
        .filter_map(|k| {
            let e = tri[(k + 1) % 3] - tri[k];
            let m = if ccw {
                DVec2::new(-e.y, e.x)
            } else {
                DVec2::new(e.y, -e.x)
            };
            (m.length() > 0.0).then(|| {
                let m = m.normalize();
                (m, m.dot(tri[k]) + tol)
            })
        })
        .collect();
    if (da > tol && db < -tol) || (da < -tol && db > tol) {
        let q = flat(a + (b - a) * (da / (da - db)));
        return halves.iter().all(|(m, o)| m.dot(q) > *o);
    }
    if da.abs() > tol || db.abs() > tol {
        return false;
    }
    // in the plane: clip the segment by the shrunk half-planes
    let (p, d) = (flat(a), flat(b) - flat(a));
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for (m, o) in &halves {
        let (at, rate) = (m.dot(p) - o, m.dot(d));
        if rate == 0.0 {
            if at <= 0.0 {
                return false;
            }
            continue;
        }
        let r = -at / rate;
        if rate > 0.0 {
            lo = lo.max(r);
        } else {
            hi = hi.min(r);
        }
    }
    (hi - lo) * d.length() > tol
}

/// Coplanar triangles overlap with more than `tol` (separating axis test in the plane).
fn coplanar_overlap(a: &[DVec3; 3], b: &[DVec3; 3], n: DVec3, tol: f64) -> bool {
    let u = n.any_orthonormal_vector();
    let v = n.cross(u);
    let flat = |t: &[DVec3; 3]| t.map(|p| DVec2::new(p.dot(u), p.dot(v)));
    let (pa, pb) = (flat(a), flat(b));
    for tri in [&pa, &pb] {
        for k in 0..3 {
            let e = tri[(k + 1) % 3] - tri[k];
            let axis = DVec2::new(-e.y, e.x);
            if axis.length() == 0.0 {
                continue;
            }
            let axis = axis.normalize();
            let span = |t: &[DVec2; 3]| {
                let s = t.map(|p| p.dot(axis));
                (s[0].min(s[1]).min(s[2]), s[0].max(s[1]).max(s[2]))
            };
            let (x, y) = (span(&pa), span(&pb));
            if x.1.min(y.1) - x.0.max(y.0) <= tol {
                return false;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri(p: [(f64, f64, f64); 3]) -> [DVec3; 3] {
        p.map(|(x, y, z)| DVec3::new(x, y, z))
    }

    #[test]
    fn nearly_coplanar_triangles_are_judged_in_their_plane() {
        // two triangles of (almost) one plane, tilted by 2e-8 rad about the x axis, on
        // either side of the line y = 0 (a seam between two coplanar strips: found in
        // corpus/mix-rand-n4-ormn); far apart along the plane's intersection line, but
        // sharing nothing in the plane
        let k = 2e-8;
        let a = tri([(0., 0.001, 0.), (1., 0.001, 0.), (1., 0.02, 0.)]);
        let b = tri([
            (-0.01, -0.001, 0.),
            (1.2, -0.03, -1.2 * k),
            (0.0, -0.001, 0.),
        ]);
        let tol = 1e-7; // every vertex lies within tol of the other's plane
        assert!(!triangles_intersect(&a, &b, tol));
        assert!(!triangles_intersect(&b, &a, tol));
        // the same, overlapping in the plane: a crossing
        let c = tri([(0.5, -0.01, 0.), (1.2, 0.03, 1.2 * k), (0.5, 0.01, 0.)]);
        assert!(triangles_intersect(&a, &c, tol));
    }

    #[test]
    fn piercing_triangles_cross_and_separate_ones_do_not() {
        let a = tri([(0., 0., 0.), (2., 0., 0.), (0., 2., 0.)]);
        let b = tri([(0.5, 0.5, -1.), (0.5, 0.5, 1.), (1.5, -0.5, 0.)]);
        assert!(triangles_intersect(&a, &b, 1e-9));
        let c = tri([(0., 0., 1.), (2., 0., 1.), (0., 2., 1.)]);
        assert!(!triangles_intersect(&a, &c, 1e-9));
        // touching at one point only: not a crossing
        let d = tri([(0.5, 0.5, 0.), (0.5, 0.5, 1.), (1.0, 0.0, 1.)]);
        assert!(!triangles_intersect(&a, &d, 1e-9));
    }

    #[test]
    fn a_segment_crosses_a_triangle_through_it_or_along_its_inside() {
        let a = tri([(0., 0., 0.), (2., 0., 0.), (0., 2., 0.)]);
        let p = |x, y, z| DVec3::new(x, y, z);
        // through the inside, and beside it
        assert!(segment_crosses_triangle(
            p(0.5, 0.5, -1.),
            p(0.5, 0.5, 1.),
            &a,
            1e-9
        ));
        assert!(!segment_crosses_triangle(
            p(1.5, 1.5, -1.),
            p(1.5, 1.5, 1.),
            &a,
            1e-9
        ));
        // ending on the plane inside: touching
        assert!(!segment_crosses_triangle(
            p(0.5, 0.5, 0.),
            p(0.5, 0.5, 1.),
            &a,
            1e-9
        ));
        // in the plane: across the inside crosses, along an edge or outside does not
        assert!(segment_crosses_triangle(
            p(-1., 0.5, 0.),
            p(3., 0.5, 0.),
            &a,
            1e-9
        ));
        assert!(!segment_crosses_triangle(
            p(-1., 0., 0.),
            p(3., 0., 0.),
            &a,
            1e-9
        ));
        assert!(!segment_crosses_triangle(
            p(-1., -0.5, 0.),
            p(3., -0.5, 0.),
            &a,
            1e-9
        ));
        // the same with the triangle wound the other way
        let b = tri([(0., 0., 0.), (0., 2., 0.), (2., 0., 0.)]);
        assert!(segment_crosses_triangle(
            p(-1., 0.5, 0.),
            p(3., 0.5, 0.),
            &b,
            1e-9
        ));
        assert!(!segment_crosses_triangle(
            p(-1., 0., 0.),
            p(3., 0., 0.),
            &b,
            1e-9
        ));
    }

    #[test]
    fn coplanar_overlap_counts() {
        let a = tri([(0., 0., 0.), (2., 0., 0.), (0., 2., 0.)]);
        let b = tri([(0.5, 0.5, 0.), (3., 0.5, 0.), (0.5, 3., 0.)]);
        assert!(triangles_intersect(&a, &b, 1e-9));
        let c = tri([(2., 2., 0.), (3., 2., 0.), (2., 3., 0.)]);
        assert!(!triangles_intersect(&a, &c, 1e-9));
    }
}
