#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! The built-in library composed on the hand-checked corners through the whole
//! configuration path: the invariants every feature collection must keep.

use cornerfold::{compose_config, parse_corner_config, Composition};
use glam::DVec2;

const LIBRARY: [&str; 5] = [
    "parapet",
    "eave",
    "insulated-wall-corner",
    "plinth",
    "ridge",
];

fn corners() -> Vec<(&'static str, Vec<[f64; 3]>)> {
    let sin2 = 0.5 / (1.0 - 72f64.to_radians().cos());
    let beta = sin2.sqrt().asin();
    let pentagon = (0..5)
        .map(|k| {
            let a = (72.0 * k as f64).to_radians();
            [beta.sin() * a.cos(), beta.sin() * a.sin(), -beta.cos()]
        })
        .collect();
    vec![
        ("cube", vec![[-1., 0., 0.], [0., -1., 0.], [0., 0., -1.]]),
        ("pentagon", pentagon),
        (
            "irregular",
            vec![
                [1., 0., -1.],
                [0., 1., -2.],
                [-1., 0., -1.],
                [0., -1., -0.5],
            ],
        ),
    ]
}

fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Proper or touching intersection of two segments (independent of the core's).
fn meet(a0: DVec2, a1: DVec2, b0: DVec2, b1: DVec2) -> bool {
    let o = |p: DVec2, q: DVec2, r: DVec2| cross2(q - p, r - p);
    let (d1, d2, d3, d4) = (o(b0, b1, a0), o(b0, b1, a1), o(a0, a1, b0), o(a0, a1, b1));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return true;
    }
    let on = |p: DVec2, q: DVec2, r: DVec2| o(p, q, r).abs() < 1e-12 && (r - p).dot(r - q) <= 1e-12;
    on(b0, b1, a0) || on(b0, b1, a1) || on(a0, a1, b0) || on(a0, a1, b1)
}

fn check(c: &Composition, t: f64, what: &str) {
    let k = &c.skeleton;
    let n = k.n();
    let mut ids = Vec::new();
    for col in &c.collections {
        let f = col.face as usize;
        let frame = k.face_frame(f);
        let half = frame.half_base(c.d);
        let v = &col.vertices;
        assert_eq!(col.features.len() + 1, v.len(), "{what} face {f}");
        assert!(
            cross2(v[0] - DVec2::new(-half, 0.0), col.left_joint).abs() < 1e-9,
            "{what} face {f}: first vertex off the left joint"
        );
        assert!(
            cross2(v[v.len() - 1] - DVec2::new(half, 0.0), col.right_joint).abs() < 1e-9,
            "{what} face {f}: last vertex off the right joint"
        );
        // The seam: this face's left joint point and the previous face's right joint point
        // are projections of the same bisector point along e_f onto two segment planes, so
        // they lie on one line parallel to e_f, and coincide when both face angles agree.
        let prev = &c.collections[(f + n - 1) % n];
        let here = frame.point(c.d, v[0]);
        let there = k
            .face_frame((f + n - 1) % n)
            .point(c.d, prev.vertices[prev.vertices.len() - 1]);
        assert!(
            (here - there).cross(k.edges[f]).length() < 1e-9,
            "{what} face {f}: joint points off one seam line"
        );
        if (k.face_angle(f) - k.face_angle(f + n - 1)).abs() < 1e-12 {
            assert!(
                (here - there).length() < 1e-9,
                "{what} face {f}: joint points differ by {}",
                (here - there).length()
            );
        }
        // the joint-adjacent features belong to their joint's edge (one feature from joint
        // to joint belongs to either)
        let (first, last) = (
            col.features[0].owner_edge as usize,
            col.features[col.features.len() - 1].owner_edge as usize,
        );
        if col.features.len() == 1 {
            assert!(first == f || first == (f + 1) % n, "{what} face {f}");
        } else {
            assert_eq!((first, last), (f, (f + 1) % n), "{what} face {f}");
        }
        for (j, feat) in col.features.iter().enumerate() {
            ids.push(feat.id);
            let len = (v[j + 1] - v[j]).length();
            let at_joint = j == 0 || j + 1 == col.features.len();
            assert_eq!(
                feat.descriptor.joint_continuity, at_joint,
                "{what} face {f} feature {j}"
            );
            assert!(len > 1e-9, "{what} face {f} feature {j}: zero length");
            assert!(
                at_joint || len >= t - 1e-12,
                "{what} face {f} feature {j}: {len} < T"
            );
            for b in j + 2..col.features.len() {
                assert!(
                    !meet(v[j], v[j + 1], v[b], v[b + 1]),
                    "{what} face {f}: features {j} and {b} cross"
                );
            }
        }
    }
    let mut sorted = ids.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), ids.len(), "{what}: feature ids repeat");
}

fn compose(edges: &[[f64; 3]], details: &[String], assign: &str) -> Composition {
    let json = format!(
        r#"{{"format":"cornerfold-corner/1","skeleton":{{"top":[1,2,3],"edges":{}}},"details":{},"assign":{assign}}}"#,
        serde_json::to_string(edges).unwrap(),
        serde_json::to_string(details).unwrap()
    );
    let c = parse_corner_config(json.as_bytes(), "lib.json").unwrap();
    compose_config(&c, "lib.json").unwrap_or_else(|e| panic!("{json}: {e}"))
}

#[test]
fn every_library_detail_on_every_corner() {
    for (name, edges) in corners() {
        for detail in LIBRARY {
            let assign = serde_json::to_string(&vec![0; edges.len()]).unwrap();
            let c = compose(&edges, &[format!("library:{detail}")], &assign);
            check(&c, 0.01, &format!("{name}/{detail}"));
        }
    }
}

#[test]
fn mixed_and_mirrored_details_on_every_corner() {
    let details: Vec<String> = LIBRARY.iter().map(|d| format!("library:{d}")).collect();
    for (name, edges) in corners() {
        for shift in 0..5 {
            let assign: Vec<String> = (0..edges.len())
                .map(|i| {
                    if i % 2 == 1 {
                        format!(r#"{{"detail":{},"mirror":true}}"#, (i + shift) % 5)
                    } else {
                        ((i + shift) % 5).to_string()
                    }
                })
                .collect();
            let c = compose(&edges, &details, &format!("[{}]", assign.join(",")));
            check(&c, 0.01, &format!("{name}/shift {shift}"));
        }
    }
}

use crate::compose_common;

#[test]
fn random_convex_corners_with_library_details() {
    // Every composition keeps the invariants; a corner that cannot be joined answers a typed
    // bad-input error naming the face (Fig. 6.7), never anything else.
    let mut rng = compose_common::Rng::new(0x11B);
    let details: Vec<String> = LIBRARY.iter().map(|d| format!("library:{d}")).collect();
    let mut composed = 0;
    let cases = 100;
    for case in 0..cases {
        let k = compose_common::random_corner(&mut rng, true);
        let edges: Vec<[f64; 3]> = k.edges.iter().map(|e| e.to_array()).collect();
        let assign: Vec<String> = (0..edges.len())
            .map(|_| {
                format!(
                    r#"{{"detail":{},"mirror":{}}}"#,
                    rng.pick(5),
                    rng.pick(2) == 1
                )
            })
            .collect();
        let json = format!(
            r#"{{"format":"cornerfold-corner/1","skeleton":{{"top":[0,0,0],"edges":{}}},"details":{},"assign":[{}]}}"#,
            serde_json::to_string(&edges).unwrap(),
            serde_json::to_string(&details).unwrap(),
            assign.join(",")
        );
        let c = parse_corner_config(json.as_bytes(), "r.json").unwrap();
        match compose_config(&c, "r.json") {
            Ok(comp) => {
                check(&comp, 0.01, &format!("random case {case}"));
                composed += 1;
            }
            Err(e) => {
                let s = e.to_string();
                assert!(
                    e.kind() == cornerfold::ErrorKind::BadInput
                        && s.contains(": face ")
                        && s.contains("Fig. 6.7"),
                    "case {case}: {s}"
                );
            }
        }
    }
    assert!(
        composed >= cases * 9 / 10,
        "only {composed} of {cases} random corners composed"
    );
}
