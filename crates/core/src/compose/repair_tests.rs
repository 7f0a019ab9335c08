#![allow(clippy::disallowed_methods)] // test inputs only; the repair itself uses geom::DetMath
//! Hand-built polylines for the §5.3 repair of a segment composition.

use glam::DVec2;

use super::repair;
use crate::compose::polyline::{Polyline, SegmentInfo};
use crate::feature::FeatureSource;

const T: f64 = 0.01;
const ALPHA: f64 = 20.0;

fn info(owner: u32, segment: u32) -> SegmentInfo {
    SegmentInfo {
        owner,
        source: Some(FeatureSource {
            contour: 0,
            segment,
        }),
        fixed_shape: None,
        parent: None,
        child: None,
        significant: false,
        exact: None,
        detail_class: None,
    }
}

fn polyline(vertices: &[(f64, f64)]) -> Polyline {
    let vertices: Vec<DVec2> = vertices.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
    let segments = (0..vertices.len() - 1)
        .map(|k| info(k as u32 % 2, k as u32))
        .collect();
    Polyline { vertices, segments }
}

fn angle_deg(p: &Polyline, k: usize) -> f64 {
    crate::geom::angle_between2(
        p.vertices[k - 1] - p.vertices[k],
        p.vertices[k + 1] - p.vertices[k],
    )
    .to_degrees()
}

/// A horizontal run that turns back by φ = 10° into a joint-adjacent segment of length 0.1.
fn sharp(last: f64) -> Polyline {
    let phi = 10f64.to_radians();
    polyline(&[
        (-1.0, 0.2),
        (1.0, 0.2),
        (1.0 - last * phi.cos(), 0.2 - last * phi.sin()),
    ])
}

#[test]
fn a_sharp_angle_is_chamfered_by_t_with_equal_angles_and_fixed_joints() {
    let p = sharp(0.1);
    let q = repair(p.clone(), T, ALPHA).unwrap();
    assert_eq!(q.vertices.len(), 4);
    // joint points untouched
    assert_eq!(q.vertices[0], p.vertices[0]);
    assert_eq!(q.vertices[3], p.vertices[2]);
    // Fig. 5.6 right: the cut along each neighbour is T / (2 sin(φ/2)), φ = 10°
    let cut = T / (2.0 * 5f64.to_radians().sin());
    assert!(
        (q.vertices[1] - DVec2::new(1.0 - cut, 0.2)).length() < 1e-12,
        "{:?}",
        q.vertices
    );
    assert!(((q.vertices[3] - q.vertices[2]).length() - (0.1 - cut)).abs() < 1e-12);
    assert!(((q.vertices[2] - q.vertices[1]).length() - T).abs() < 1e-12);
    // both new angles are 90° + φ/2 = 95°
    assert!((angle_deg(&q, 1) - 95.0).abs() < 1e-9);
    assert!((angle_deg(&q, 2) - 95.0).abs() < 1e-9);
    // the chamfer is a new segment with no detail source; the neighbours keep theirs
    assert_eq!(q.segments[1].source, None);
    assert_eq!(q.segments[0].source, p.segments[0].source);
    assert_eq!(q.segments[2].source, p.segments[1].source);
    // owner of the longer neighbour (the horizontal run, owner 0)
    assert_eq!(q.segments[1].owner, 0);
}

#[test]
fn a_joint_adjacent_neighbour_too_short_for_the_cut_is_cut_off_from_its_joint() {
    // cut + T = 0.0574 + 0.01 > 0.06: rule 2's cut would leave the joint-adjacent segment
    // shorter than T, so it is cut off whole, by a chamfer from the joint point to the
    // point of the other neighbour 0.06 from the vertex: 2 · 0.06 · sin 5° = 0.01046 ≥ T
    let p = sharp(0.06);
    let q = repair(p.clone(), T, ALPHA).unwrap();
    assert_eq!(q.vertices.len(), 3);
    assert_eq!(q.vertices[0], p.vertices[0]);
    assert_eq!(q.vertices[2], p.vertices[2], "the joint point stays");
    assert!((q.vertices[1] - DVec2::new(1.0 - 0.06, 0.2)).length() < 1e-12);
    let chamfer = (q.vertices[2] - q.vertices[1]).length();
    assert!((chamfer - 0.12 * 5f64.to_radians().sin()).abs() < 1e-12 && chamfer >= T);
    // 90° + φ/2 with the other neighbour, as rule 2's chamfer
    assert!((angle_deg(&q, 1) - 95.0).abs() < 1e-9);
    // no detail segment: it no longer continues the neighbour face's part of one
    assert_eq!(q.segments[1].source, None);
    assert_eq!(q.segments[1].owner, p.segments[1].owner);
}

#[test]
fn a_joint_adjacent_neighbour_too_short_for_either_chamfer_is_left_alone() {
    // 2 · 0.05 · sin 5° = 0.0087 < T: the chamfer from the joint would be short itself
    let p = sharp(0.05);
    assert_eq!(repair(p.clone(), T, ALPHA).unwrap(), p);
}

#[test]
fn an_inner_segment_shorter_than_t_is_eliminated_by_its_neighbours() {
    // a 45° piece of length 0.007 between a horizontal and a vertical: Fig. 5.6 left
    let p = polyline(&[
        (-1.0, 0.1),
        (0.0, 0.1),
        (0.005, 0.105),
        (0.005, 0.5),
        (1.0, 0.5),
    ]);
    let q = repair(p.clone(), T, ALPHA).unwrap();
    let expected = [
        DVec2::new(-1.0, 0.1),
        DVec2::new(0.005, 0.1),
        DVec2::new(0.005, 0.5),
        DVec2::new(1.0, 0.5),
    ];
    assert_eq!(q.vertices.len(), 4);
    for (a, b) in q.vertices.iter().zip(expected) {
        assert!((*a - b).length() < 1e-12, "{:?}", q.vertices);
    }
    assert_eq!(q.segments[1].source, p.segments[2].source);
}

#[test]
fn a_short_segment_between_parallel_neighbours_has_no_rule() {
    // a vertical step of 0.005 between two horizontals (thesis: deferred to Chapter 11)
    let p = polyline(&[(-1.0, 0.1), (0.0, 0.1), (0.0, 0.105), (1.0, 0.105)]);
    assert_eq!(repair(p.clone(), T, ALPHA).unwrap(), p);
}

#[test]
fn thresholds_are_exactly_t_and_alpha() {
    let phi = ALPHA.to_radians();
    let at_alpha = polyline(&[
        (-1.0, 0.2),
        (1.0, 0.2),
        (1.0 - 0.1 * phi.cos(), 0.2 - 0.1 * phi.sin()),
    ]);
    assert_eq!(repair(at_alpha.clone(), T, ALPHA).unwrap(), at_alpha);
    let at_t = polyline(&[
        (-1.0, 0.1),
        (0.0, 0.1),
        (0.0, 0.1 + T),
        (1.0, 0.1 + T),
        (1.0, 0.5),
    ]);
    assert_eq!(repair(at_t.clone(), T, ALPHA).unwrap(), at_t);
}

#[test]
fn a_chamfer_whose_inner_neighbour_is_too_short_eliminates_it_first() {
    // a horizontal, an inner 45° piece of 0.03·√2 = 0.042 (≥ T), then a turn of 10° back
    // into a joint-adjacent segment at 55° below the horizontal: the cut T / (2 sin 5°)
    // = 0.057 does not fit into the 45° piece, so it is eliminated: the horizontal and the
    // last segment meet at x = 1 − 0.03·cot 55°, at an angle of 55° ≥ α
    let down = 55f64.to_radians();
    let p = polyline(&[
        (-1.0, 0.2),
        (0.97, 0.2),
        (1.0, 0.23),
        (1.0 - 0.2 * down.cos(), 0.23 - 0.2 * down.sin()),
    ]);
    assert!((angle_deg(&p, 2) - 10.0).abs() < 1e-9);
    let q = repair(p.clone(), T, ALPHA).unwrap();
    assert_eq!(q.vertices.len(), 3, "{:?}", q.vertices);
    assert_eq!(q.vertices[0], p.vertices[0]);
    assert_eq!(q.vertices[2], p.vertices[3]);
    assert!(
        (q.vertices[1] - DVec2::new(1.0 - 0.03 / down.tan(), 0.2)).length() < 1e-12,
        "{:?}",
        q.vertices
    );
    assert!((angle_deg(&q, 1) - 55.0).abs() < 1e-9);
}
