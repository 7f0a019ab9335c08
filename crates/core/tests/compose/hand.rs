#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Hand-checked corners: the cube (SPEC's worked example), the regular pentagon pyramid
//! of Fig. 5.8 (the icosahedron's vertex), and one irregular 4-edge corner.

use crate::compose_common;

use compose_common::{bumped_layer, layer};
use cornerfold::{compose, CornerSkeleton, ExplicitSkeleton, FeatureOrientation, Params};
use glam::{DVec2, DVec3};

fn skeleton(edges: &[[f64; 3]]) -> CornerSkeleton {
    CornerSkeleton::from_spec(&ExplicitSkeleton {
        top: [0.0; 3],
        edges: edges.to_vec(),
        reflex_faces: Vec::new(),
        scales: Vec::new(),
        keep_order: false,
        reflex_along_edges: false,
    })
    .unwrap()
    .skeleton
}

fn cube() -> CornerSkeleton {
    skeleton(&[[-1., 0., 0.], [0., -1., 0.], [0., 0., -1.]])
}

#[test]
fn cube_theta_segment_planes_and_phi() {
    let k = cube();
    let d = 1.7;
    for i in 0..3 {
        assert!((k.theta(i).to_degrees() - 90.0).abs() < 1e-12);
        assert!((k.theta_eq63(i).to_degrees() - 90.0).abs() < 1e-12);
        // tan φ = tan 45° cos 45° = 1/√2 (eq. 6.4), φ = 35.2644°
        assert!((k.phi_eq64(i, i).to_degrees() - 35.264389682754654).abs() < 1e-9);
    }
    // segment planes at s = d: F1: x + y = −d, F2: y + z = −d, F3: x + z = −d
    let planes = [
        DVec3::new(1., 1., 0.),
        DVec3::new(0., 1., 1.),
        DVec3::new(1., 0., 1.),
    ];
    for (f, plane) in planes.iter().enumerate() {
        let frame = k.face_frame(f);
        for p in [DVec2::new(0.3, 0.2), DVec2::new(-2.0, 5.0), DVec2::ZERO] {
            assert!(
                (frame.point(d, p).dot(*plane) + d).abs() < 1e-12,
                "face {f}"
            );
        }
    }
}

#[test]
fn spec_worked_example_uniform_layer() {
    let (d, t) = (1.5, 0.2);
    let k = cube();
    let details: Vec<_> = (0..3).map(|_| layer("layer", 90.0, t, 0.4)).collect();
    let c = compose(
        &k,
        &details,
        &Params {
            d: Some(d),
            ..Params::default()
        },
    )
    .unwrap();
    let joint = [
        DVec3::new(-d - t, t, t),
        DVec3::new(t, -d - t, t),
        DVec3::new(t, t, -d - t),
    ];
    for (f, col) in c.collections.iter().enumerate() {
        assert_eq!(col.features.len(), 1);
        let feat = &col.features[0];
        assert_eq!(feat.descriptor.orientation, FeatureOrientation::Horizontal);
        assert!(feat.descriptor.joint_continuity);
        let frame = k.face_frame(f);
        let (a, b) = (
            frame.point(d, col.vertices[0]),
            frame.point(d, col.vertices[1]),
        );
        assert!(
            (a - joint[f]).length() < 1e-12 && (b - joint[(f + 1) % 3]).length() < 1e-12,
            "face {f}: {a} {b}"
        );
        assert!(((b - a).length() - 2f64.sqrt() * (d + 2.0 * t)).abs() < 1e-12);
    }
}

#[test]
fn regular_pentagon_pyramid_has_theta_138_19() {
    // The pyramid whose apex face angles are 60° (the icosahedron's vertex, Fig. 5.8):
    // edges at the half-cone angle β with cos 60° = cos²β + sin²β cos 72°, so
    // sin²β = 0.5 / (1 − cos 72°). Eq. 6.3 gives cos θ = (cos φ − 1/4)/(3/4) with
    // cos φ = 1 − sin²β (1 − cos 144°), i.e. θ = acos(−√5/3) = 138.1897°.
    let sin2 = 0.5 / (1.0 - 72f64.to_radians().cos());
    let beta = sin2.sqrt().asin();
    let edges: Vec<[f64; 3]> = (0..5)
        .map(|k| {
            let a = (72.0 * k as f64).to_radians();
            [beta.sin() * a.cos(), beta.sin() * a.sin(), -beta.cos()]
        })
        .collect();
    let k = skeleton(&edges);
    let expect = (-(5f64.sqrt()) / 3.0).acos();
    for i in 0..5 {
        assert!((k.face_angle(i).to_degrees() - 60.0).abs() < 1e-9);
        assert!((k.theta(i) - expect).abs() < 1e-9);
        assert!((k.theta_eq63(i) - expect).abs() < 1e-9);
        assert!((k.theta(i).to_degrees() - 138.19).abs() < 0.005);
    }
    // and it composes: one detail per edge at 138.19°
    let details: Vec<_> = (0..5)
        .map(|i| bumped_layer("b", k.theta(i).to_degrees(), 0.2, 0.05, 0.4))
        .collect();
    let c = compose(&k, &details, &Params::default()).unwrap();
    assert_eq!(c.collections.len(), 5);
    // default d: the farthest point of the detail is its corner at t / sin(θ/2)
    // from v0, or a free end at √(0.4² + 0.2²)
    let far = (0.2 / (0.5 * expect).sin()).max((0.4f64 * 0.4 + 0.2 * 0.2).sqrt());
    assert!((c.d - 2.0 * far).abs() < 1e-9, "{} vs {}", c.d, 2.0 * far);
}

#[test]
fn irregular_four_edge_corner() {
    // Edges (1,0,−1), (0,1,−2), (−1,0,−1), (0,−1,−½). Face normals (unnormalised, by hand):
    // N0 = (1,2,1), N1 = (−1,2,1), N2 = (−1,−½,1), N3 = (1,−½,1); θ_i = π − ∠(N_{i−1}, N_i):
    // θ0 = θ2 = π − acos(1/(1.5·√6)), θ1 = π − acos(2/3), θ3 = π − acos(1/9).
    let k = skeleton(&[
        [1., 0., -1.],
        [0., 1., -2.],
        [-1., 0., -1.],
        [0., -1., -0.5],
    ]);
    let pi = std::f64::consts::PI;
    let a = pi - (1.0 / (1.5 * 6f64.sqrt())).acos();
    let expect = [a, pi - (2.0f64 / 3.0).acos(), a, pi - (1.0f64 / 9.0).acos()];
    // face angles: cos λ0 = 2/√10, cos λ2 = ½/√(2·1.25)
    assert!((k.face_angle(0) - (2.0 / 10f64.sqrt()).acos()).abs() < 1e-12);
    assert!((k.face_angle(2) - (0.5 / 2.5f64.sqrt()).acos()).abs() < 1e-12);
    for (i, want) in expect.iter().enumerate() {
        assert!(
            (k.theta(i) - want).abs() < 1e-12,
            "edge {i}: {}",
            k.theta(i).to_degrees()
        );
        assert!((k.theta_eq63(i) - want).abs() < 1e-12, "edge {i}");
    }
    assert!((expect[1].to_degrees() - 131.81031489577862).abs() < 1e-9);
    let details: Vec<_> = (0..4)
        .map(|i| {
            bumped_layer(
                "b",
                k.theta(i).to_degrees(),
                0.1 + 0.1 * (i % 2) as f64,
                0.05,
                0.4,
            )
        })
        .collect();
    let c = compose(
        &k,
        &details,
        &Params {
            d: Some(3.0),
            ..Params::default()
        },
    )
    .unwrap();
    // The seam (docs/ALGORITHM.md): the layer's corner sits on the bisector at r = t/sin(θ/2),
    // i.e. x = −t·cot(θ/2) along each axis; projected along e_f onto the two segment planes it
    // moves by −x·tan(λ/2), so face f's left joint point lies t·cot(θ/2)·(tan(λ_f/2) −
    // tan(λ_{f−1}/2)) further along e_f than face f−1's right joint point.
    for (f, theta) in expect.iter().enumerate() {
        let t = 0.1 + 0.1 * (f % 2) as f64;
        let here = k.face_frame(f).point(3.0, c.collections[f].vertices[0]);
        let prev = &c.collections[(f + 3) % 4];
        let there = k
            .face_frame((f + 3) % 4)
            .point(3.0, prev.vertices[prev.vertices.len() - 1]);
        let shift = t / (0.5 * theta).tan()
            * ((0.5 * k.face_angle(f)).tan() - (0.5 * k.face_angle(f + 3)).tan());
        assert!(
            (here - there - k.edges[f] * shift).length() < 1e-9,
            "edge {f}: {} vs {shift}",
            (here - there).length()
        );
    }
    // heights 0.1 and 0.2 alternate: every face has a step from the higher to the lower
    for col in &c.collections {
        let steps = col.features.iter().filter(|f| f.source.is_none()).count();
        assert_eq!(steps, 1, "face {}", col.face);
        assert_eq!(col.features.first().unwrap().owner_edge, col.face);
        assert_eq!(
            col.features.last().unwrap().owner_edge as usize,
            (col.face as usize + 1) % 4
        );
    }
}

#[test]
fn overlapping_details_are_cut_at_the_step() {
    // d = 0.3 is small for 0.4 m long arms: in face 0 edge 0's arm (at 0.3, bump 0.35)
    // reaches x = d/√2 − … = +0.354 and edge 1's arm (at 0.1) reaches −0.354, across the
    // whole face. A step at edge 0's free end cannot meet edge 1's arm (it starts at its
    // joint there), so the step goes at edge 1's free end x = d/√2 − 0.4·√2; edge 0's arm is
    // cut there, counted from its joint, and edge 1's arm is kept whole.
    let d = 0.3;
    let k = cube();
    let details = vec![
        bumped_layer("t3", 90.0, 0.3, 0.05, 0.4),
        bumped_layer("t1", 90.0, 0.1, 0.05, 0.4),
        bumped_layer("t3", 90.0, 0.3, 0.05, 0.4),
    ];
    let c = compose(
        &k,
        &details,
        &Params {
            d: Some(d),
            ..Params::default()
        },
    )
    .unwrap();
    let col = &c.collections[0];
    let (h, s2) = (d / 2f64.sqrt(), 2f64.sqrt());
    let expect = [
        (-h - 0.3 * s2, 0.3),
        (h - 0.4 * s2, 0.3),
        (h - 0.4 * s2, 0.1),
        (h - 0.28 * s2, 0.1),
        (h - 0.28 * s2, 0.15),
        (h - 0.16 * s2, 0.15),
        (h - 0.16 * s2, 0.1),
        (h + 0.1 * s2, 0.1),
    ];
    assert_eq!(col.vertices.len(), expect.len(), "{:?}", col.vertices);
    for (v, (x, y)) in col.vertices.iter().zip(expect) {
        assert!(
            (*v - DVec2::new(x, y)).length() < 1e-12,
            "{v} vs ({x}, {y})"
        );
    }
    let owners: Vec<u32> = col.features.iter().map(|f| f.owner_edge).collect();
    assert_eq!(owners, vec![0, 0, 1, 1, 1, 1, 1]);
    assert_eq!(
        col.features[1].descriptor.orientation,
        FeatureOrientation::Vertical
    );
    assert!(col.features[1].source.is_none());
}
