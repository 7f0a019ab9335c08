#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Partial overlapping beyond base line length zero (§7.3): corners with
//! n ≥ 4 edges whose offset face planes do not meet in one point.
//!
//! A uniform layer of thickness t on every edge has a closed-form envelope: the mitred
//! offset solid `{x : N_j·(x − T) ≤ t for every face j}`. Before the seam floor
//! (`contract::overlap`) a face whose joints met beyond its neighbours' closing points swept
//! a triangle out of that solid (2 cm in ul-jit5-068b) or through a neighbour's strip (an
//! edge used three times in ul-jit4-keuw). Independent check: every vertex of every swept
//! strip lies in the solid (the normals come from the configuration's edges here, not from
//! the core's frames). The cap is the designer's (Fig. 9.28) and is only validated.

use cornerfold::{parse_corner_config, solve_config, PieceKind, Procedure};
use glam::DVec3;

fn solve(json: &str, name: &str) -> cornerfold::Solved {
    let config = parse_corner_config(json.as_bytes(), name).expect("the case parses");
    match solve_config(&config, name) {
        Ok(s) => s,
        Err(e) => panic!("{name}: {e}"),
    }
}

/// Largest `N_j·(v − T) − t` over the vertices of the swept strips (≤ 0: inside the
/// mitred offset solid).
fn strips_outside_offset_solid(json: &str, name: &str, t: f64) -> f64 {
    let v: serde_json::Value = serde_json::from_str(json).expect("JSON");
    let vec3 = |a: &serde_json::Value| {
        DVec3::new(
            a[0].as_f64().unwrap(),
            a[1].as_f64().unwrap(),
            a[2].as_f64().unwrap(),
        )
    };
    let top = vec3(&v["skeleton"]["top"]);
    let edges: Vec<DVec3> = v["skeleton"]["edges"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| vec3(e).normalize())
        .collect();
    let n = edges.len();
    let normals: Vec<DVec3> = (0..n)
        .map(|i| edges[i].cross(edges[(i + 1) % n]).normalize())
        .collect();
    let solved = solve(json, name);
    let mesh = &solved.mesh;
    let mut worst = f64::NEG_INFINITY;
    for (k, tri) in mesh.triangles.iter().enumerate() {
        if mesh.pieces[mesh.triangle_piece[k] as usize].kind != PieceKind::FeatureSweep {
            continue;
        }
        for &i in tri {
            let p = mesh.positions[i as usize] - top;
            let out = normals
                .iter()
                .map(|nj| nj.dot(p) - t)
                .fold(f64::NEG_INFINITY, f64::max);
            worst = worst.max(out);
        }
    }
    worst
}

macro_rules! uniform_case {
    ($test:ident, $file:literal) => {
        #[test]
        fn $test() {
            let json = include_str!(concat!("../../../../tests/cases/corpus/", $file));
            let out = strips_outside_offset_solid(json, $file, 0.15);
            assert!(
                out < 1e-9,
                "{}: a strip leaves the offset solid by {out:.3e} m",
                $file
            );
        }
    };
}

// four corpus cases whose strips met at an edge or crossed before the overlap floor
uniform_case!(
    ul_jit4_keuw_strips_stay_in_the_offset_solid,
    "ul-jit4-keuw.corner.json"
);
uniform_case!(
    ul_jit4_qzqo_strips_stay_in_the_offset_solid,
    "ul-jit4-qzqo.corner.json"
);
uniform_case!(
    ul_jit6_qh76_strips_stay_in_the_offset_solid,
    "ul-jit6-qh76.corner.json"
);
uniform_case!(
    ul_jit6_zoqs_strips_stay_in_the_offset_solid,
    "ul-jit6-zoqs.corner.json"
);
// valid before, but a face's triangle stood 2 cm proud of the layer
uniform_case!(
    ul_jit5_068b_strips_stay_in_the_offset_solid,
    "ul-jit5-068b.corner.json"
);
uniform_case!(
    ul_jit5_vq9p_strips_stay_in_the_offset_solid,
    "ul-jit5-vq9p.corner.json"
);

#[test]
fn ul_jit4_keuw_limits_two_faces_at_the_seam_floor() {
    // faces 0 and 2 close at valid vertices of the offset solid (their joints' meeting
    // point lies inside the other faces' half-spaces); faces 1 and 3 would close outside
    // it and stop where a joint point meets the neighbour's closing point
    let json = include_str!("../../../../tests/cases/corpus/ul-jit4-keuw.corner.json");
    let log = solve(json, "ul-jit4-keuw").log;
    let limited: Vec<u32> = log
        .steps
        .iter()
        .filter(|s| s.procedure == Procedure::OverlapLimited)
        .map(|s| s.face)
        .collect();
    let mut sorted = limited.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, vec![1, 3], "{limited:?}");
}

/// Three corpus cases whose strips of two faces are coplanar across a seam (the plinth's
/// layer continued past the joint): the validator's near-coplanar pairs.
#[test]
fn mixed_random_corners_with_coplanar_seams_validate() {
    for (name, json) in [
        (
            "mix-rand-n4-ormn",
            include_str!("../../../../tests/cases/corpus/mix-rand-n4-ormn.corner.json"),
        ),
        (
            "mix-rand-n5-daz2",
            include_str!("../../../../tests/cases/corpus/mix-rand-n5-daz2.corner.json"),
        ),
        (
            "mix-rand-n6-v2ek",
            include_str!("../../../../tests/cases/corpus/mix-rand-n6-v2ek.corner.json"),
        ),
    ] {
        let solved = solve(json, name);
        assert!(solved.report.ok(), "{name}");
    }
}
