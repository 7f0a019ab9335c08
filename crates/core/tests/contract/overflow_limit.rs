#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Limits at the joints (docs/ALGORITHM.md §8). A contraction that would carry an inner
//! vertex across a joint, where no OFP stands
//! (the vertex is no external nose, Def. 7.5), is limited like one: the vertex stops T from
//! the joint (§8.2 "potential ≥ T"), instead of the whole contraction being skipped.
//! corpus/lib-eave-tri-th030: at the 30° eave edge face 2's joint lines are
//! nearly flat (tan φ = tan 15°·cos(λ/2), eq. 6.4), its final partial contraction was
//! refused, the face stopped before the top and the cap over the gap crossed the strips.

use cornerfold::{parse_corner_config, solve_config, Procedure};

#[test]
fn acute_eave_corner_solves_and_the_limited_vertex_stops_t_from_its_joint() {
    let path = format!(
        "{}/../../tests/cases/corpus/lib-eave-tri-th030.corner.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let bytes = std::fs::read(&path).unwrap();
    let config = parse_corner_config(&bytes, &path).unwrap();
    let solved = solve_config(&config, &path).unwrap();
    assert!(solved.report.ok(), "{:#?}", solved.report.failures);
    let t = config.params.t;
    let k = &solved.composition.skeleton;
    let limited: Vec<_> = solved
        .log
        .steps
        .iter()
        .filter(|s| s.reason.contains("would cross a joint (overflow, no OFP"))
        .collect();
    assert!(!limited.is_empty(), "no overflow-limited step");
    for step in limited {
        assert!(
            matches!(
                step.procedure,
                Procedure::FinalPartial | Procedure::OfpLimited
            ),
            "{:?}",
            step.procedure
        );
        // the horizontal distance of every inner vertex from both joint lines (through
        // (∓s·sin(λ/2), 0) along the joint directions) is at least T, and one is T exactly
        let c = &step.after;
        let h = c.s * (k.face_angle(c.face as usize) / 2.0).sin();
        let mut nearest = f64::INFINITY;
        for v in &c.vertices[1..c.vertices.len() - 1] {
            let xl = -h + c.left_joint.x * v.y / c.left_joint.y;
            let xr = h + c.right_joint.x * v.y / c.right_joint.y;
            nearest = nearest.min(v.x - xl).min(xr - v.x);
        }
        assert!(
            (nearest - t).abs() < 1e-9,
            "step {}: nearest inner vertex {nearest} from a joint, T = {t}",
            step.index
        );
    }
}

#[test]
fn an_end_feature_clipped_by_the_other_joint_stops_at_t_on_that_joint() {
    // corpus/mix-rand-cube-00: beyond zero face 0's last vertex would pass the joints'
    // intersection point; its end feature is clipped by the left joint and the final
    // partial contraction stops where that feature is T long (docs/ALGORITHM.md §8,
    // "Joints beyond zero")
    let path = format!(
        "{}/../../tests/cases/corpus/mix-rand-cube-00.corner.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let bytes = std::fs::read(&path).unwrap();
    let config = parse_corner_config(&bytes, &path).unwrap();
    let solved = solve_config(&config, &path).unwrap();
    let t = config.params.t;
    let k = &solved.composition.skeleton;
    let steps: Vec<_> = solved
        .log
        .steps
        .iter()
        .filter(|s| s.reason.contains("limited by the joints beyond zero"))
        .collect();
    assert!(!steps.is_empty());
    for step in steps {
        let c = &step.after;
        assert!(c.s < 0.0);
        let m = c.features.len();
        let h = c.s * (k.face_angle(c.face as usize) / 2.0).sin();
        // signed sides as in feature::analysis (left: negative inside, right: positive inside)
        let cross = |a: glam::DVec2, b: glam::DVec2| a.x * b.y - a.y * b.x;
        let (first, last) = (c.vertices[0], c.vertices[m]);
        let last_on_left = cross(c.left_joint, last - glam::DVec2::new(-h, 0.0)).abs() < 1e-9;
        let first_on_right = cross(c.right_joint, first - glam::DVec2::new(h, 0.0)).abs() < 1e-9;
        assert!(
            last_on_left || first_on_right,
            "step {}: no end vertex on the other joint",
            step.index
        );
        let len = |i: usize| (c.vertices[i + 1] - c.vertices[i]).length();
        let clipped = if last_on_left { len(m - 1) } else { len(0) };
        assert!(
            (clipped - t).abs() < 1e-9,
            "step {}: clipped end feature {clipped}, T = {t}",
            step.index
        );
    }
}
