#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Property tests over random corners (3–6 edges, face angles 20°–160°, fixed seed):
//! eq. 6.3 and 6.4 against direct constructions, the §6.2 scaling, and the composition
//! projected back onto the edge normal planes against the edge composition.

use crate::compose_common;

use compose_common::{bumped_layer, cross2, random_corner, Rng};
use cornerfold::{
    compose, compose_outward_bisector, project_point, Composition, Convexity, CornerSkeleton,
    Params,
};
use glam::{DVec2, DVec3};

const CASES: usize = 200;

#[test]
fn theta_by_eq_6_3_agrees_with_the_direct_construction() {
    let mut rng = Rng::new(0x6_3);
    for case in 0..CASES {
        let k = random_corner(&mut rng, false);
        for i in 0..k.n() {
            let raw = k.theta_eq63(i);
            let expect = match k.convexity(i) {
                Convexity::Reentrant => std::f64::consts::TAU - raw,
                _ => raw,
            };
            assert!(
                (k.theta(i) - expect).abs() < 1e-9,
                "case {case} edge {i}: {} vs {}",
                k.theta(i),
                expect
            );
            // a third way: π minus the angle between the outward face normals
            if k.convexity(i) == Convexity::Convex {
                let n = k.n();
                let by_normals = std::f64::consts::PI
                    - k.face_frame((i + n - 1) % n)
                        .normal
                        .angle_between(k.face_frame(i).normal);
                assert!(
                    (k.theta(i) - by_normals).abs() < 1e-9,
                    "case {case} edge {i}"
                );
            }
        }
    }
}

#[test]
fn axis_2_lands_on_u2_in_the_face_before_the_edge() {
    let mut rng = Rng::new(0xA2);
    for case in 0..CASES {
        let k = random_corner(&mut rng, true);
        let n = k.n();
        let d = rng.range(0.5, 3.0);
        for i in 0..n {
            // axis 2 at the θ of eq. 6.3, placed by the edge composition
            let a2 = cornerfold::axis2_direction(k.theta_eq63(i));
            let v = cornerfold::place(&k, i, d, a2) - (k.top + k.edges[i] * d);
            // …is the unit vector in face i−1 normal to e_i, pointing into the face
            let before = k.edges[(i + n - 1) % n];
            let u2 = (before - k.edges[i] * before.dot(k.edges[i])).normalize();
            assert!(
                (v - u2).length() < 1e-9,
                "case {case} edge {i}: {v} vs {u2}"
            );
        }
    }
}

#[test]
fn phi_by_eq_6_4_agrees_with_the_projected_bisector() {
    let mut rng = Rng::new(0x6_4);
    for case in 0..CASES {
        let k = random_corner(&mut rng, true);
        let n = k.n();
        let d = rng.range(0.5, 3.0);
        for i in 0..n {
            // A point on the outward bisector of edge i's axes, projected into both faces,
            // lies on their joint lines at the angle φ from the base line.
            let b = compose_outward_bisector(k.theta(i)) * rng.range(0.05, 0.5);
            for (face, left_end) in [(i, true), ((i + n - 1) % n, false)] {
                let p = project_point(&k, i, face, d, b);
                let half = k.face_frame(face).half_base(d);
                let outward = if left_end { -(p.x + half) } else { p.x - half };
                let phi = p.y.atan2(outward);
                assert!(
                    (phi - k.phi_eq64(face, i)).abs() < 1e-9,
                    "case {case} edge {i} face {face}: {phi} vs {}",
                    k.phi_eq64(face, i)
                );
                let dir = k.joint_direction(face, i);
                let base_end = DVec2::new(if left_end { -half } else { half }, 0.0);
                assert!(
                    cross2(p - base_end, dir).abs() < 1e-9,
                    "case {case}: not on the joint line"
                );
            }
        }
    }
}

#[test]
fn projection_keeps_heights_and_scales_distances_by_one_over_cos_half_lambda() {
    let mut rng = Rng::new(0x6_2);
    for case in 0..CASES {
        let k = random_corner(&mut rng, true);
        let n = k.n();
        let d = rng.range(0.5, 3.0);
        for i in 0..n {
            let th = k.theta(i);
            let (x, y) = (rng.range(0.0, 1.0), rng.range(0.0, 1.0));
            // axis-1 side: distance x along axis 1, height y above it, into face i
            let p = project_point(&k, i, i, d, DVec2::new(x, y));
            let lambda = k.face_angle(i);
            let expect = DVec2::new(-k.face_frame(i).half_base(d) + x / (0.5 * lambda).cos(), y);
            assert!(
                (p - expect).length() < 1e-9,
                "case {case} edge {i}: {p} vs {expect}"
            );
            // axis-2 side: distance x along axis 2, y outside it, into face i−1
            let a2 = DVec2::new(th.cos(), -th.sin());
            let n2 = DVec2::new(-th.sin(), -th.cos());
            let f = (i + n - 1) % n;
            let q = project_point(&k, i, f, d, a2 * x + n2 * y);
            let mu = k.face_angle(f);
            let expect = DVec2::new(k.face_frame(f).half_base(d) - x / (0.5 * mu).cos(), y);
            assert!(
                (q - expect).length() < 1e-9,
                "case {case} edge {i}: {q} vs {expect}"
            );
        }
    }
}

/// Distance of `p` from the line through `a` and `b`.
fn line_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    (p - a).cross((b - a).normalize()).length()
}

fn check_back_projection(k: &CornerSkeleton, c: &Composition, case: usize) {
    let n = k.n();
    for col in &c.collections {
        let f = col.face as usize;
        let frame = k.face_frame(f);
        // first and last vertex on their joint lines
        let half = frame.half_base(c.d);
        let first = col.vertices[0] - DVec2::new(-half, 0.0);
        let last = col.vertices[col.vertices.len() - 1] - DVec2::new(half, 0.0);
        assert!(
            cross2(first, col.left_joint).abs() < 1e-9
                && cross2(last, col.right_joint).abs() < 1e-9,
            "case {case} face {f}"
        );
        for (j, feat) in col.features.iter().enumerate() {
            let owner = feat.owner_edge as usize;
            assert!(
                owner == f || owner == (f + 1) % n,
                "case {case} face {f}: owner {owner}"
            );
            let Some(src) = feat.source else { continue };
            let poly = &c.edge_composition[owner][src.contour as usize];
            let (sa, sb) = (poly[src.segment as usize], poly[src.segment as usize + 1]);
            let e = k.edges[owner];
            for v in [col.vertices[j], col.vertices[j + 1]] {
                // back along the owner edge onto its normal plane at distance d
                let q = frame.point(c.d, v);
                let back = q - e * ((q - k.top).dot(e) - c.d);
                assert!(
                    line_distance(back, sa, sb) < 1e-9,
                    "case {case} face {f} feature {j}: {} off its source line",
                    line_distance(back, sa, sb)
                );
            }
        }
    }
}

#[test]
fn composed_collections_project_back_onto_the_edge_composition() {
    let mut rng = Rng::new(0xC0_4E);
    let mut composed = 0;
    for case in 0..CASES {
        let k = random_corner(&mut rng, true);
        let n = k.n();
        let thickness = [0.1, 0.2, 0.3];
        let details: Vec<_> = (0..n)
            .map(|i| {
                bumped_layer(
                    &format!("d{i}"),
                    k.theta(i).to_degrees(),
                    thickness[rng.pick(3)],
                    0.05,
                    0.4,
                )
            })
            .collect();
        let params = Params {
            d: Some(4.0),
            ..Params::default()
        };
        let c = compose(&k, &details, &params).unwrap_or_else(|e| panic!("case {case}: {e}"));
        check_back_projection(&k, &c, case);
        composed += 1;
    }
    assert_eq!(composed, CASES);
}

#[test]
fn the_random_corners_cover_reentrant_edges_and_all_sizes() {
    let mut rng = Rng::new(0x6_3);
    let (mut reentrant, mut sizes) = (0, [0; 7]);
    for _ in 0..CASES {
        let k = random_corner(&mut rng, false);
        sizes[k.n()] += 1;
        reentrant += (0..k.n())
            .filter(|&i| k.convexity(i) == Convexity::Reentrant)
            .count();
    }
    assert!(
        reentrant > 0 && sizes[3..].iter().all(|&s| s > 0),
        "{reentrant} {sizes:?}"
    );
}
