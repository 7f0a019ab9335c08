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
    // faces 1 and 3 would close outside the offset solid: they stop where a joint point
    // meets the neighbour's point on the seam — the neighbour's closing point (partial
    // overlapping) or, higher, the neighbour's stop (seam stops: the four faces of this
    // near-regular corner stop within T of each other on their seams)
    let json = include_str!("../../../../tests/cases/corpus/ul-jit4-keuw.corner.json");
    let log = solve(json, "ul-jit4-keuw").log;
    let limited: Vec<u32> = log
        .steps
        .iter()
        .filter(|s| {
            matches!(
                s.procedure,
                Procedure::OverlapLimited | Procedure::SeamStopLimited
            )
        })
        .map(|s| s.face)
        .collect();
    assert!(limited.contains(&1) && limited.contains(&3), "{limited:?}");
    let out = strips_outside_offset_solid(json, "ul-jit4-keuw.corner.json", 0.15);
    assert!(out < 1e-9, "a strip leaves the offset solid by {out:.3e} m");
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

/// Seam stops: in these corpus cases two neighbouring faces stopped with their joint points
/// on the shared seam closer than T apart (a short arris between the cap and the strip that
/// ran on); the face that ran further is now limited at the other's stop, so no seam is left
/// with two stops closer than T (and not one point).
#[test]
fn seam_stops_make_nearly_coincident_stops_one_point() {
    let cases = [
        (
            "lib-plinth-tri-th060",
            include_str!("../../../../tests/cases/corpus/lib-plinth-tri-th060.corner.json"),
        ),
        (
            "mix-rand-n4-4lyr",
            include_str!("../../../../tests/cases/corpus/mix-rand-n4-4lyr.corner.json"),
        ),
    ];
    for (name, json) in cases {
        let solved = solve(json, name);
        let sk = &solved.composition.skeleton;
        let frames: Vec<_> = (0..sk.n()).map(|i| sk.face_frame(i)).collect();
        let t = cornerfold::parse_corner_config(json.as_bytes(), name)
            .unwrap()
            .params
            .t;
        assert!(
            solved
                .log
                .steps
                .iter()
                .any(|s| s.procedure == Procedure::SeamStopLimited),
            "{name}: no seam stop"
        );
        let left = cornerfold::seam_stops(&solved.log.last, &frames, t);
        assert!(
            left.is_empty(),
            "{name}: seam gaps shorter than T: {left:?}"
        );
        assert!(
            solved.report.surface.short_arrises.is_empty(),
            "{name}: {:?}",
            solved.report.surface.short_arrises
        );
    }
}

/// An inner wall corner under a parapet (θ ≈ 271° re-entrant vertical edge, the roof reflex,
/// parapets on both roof edges, per-edge d as the building gives it). The roof halves'
/// parapet tops contract beyond zero across the notch; before the standing sections of the
/// faces that are not their neighbours were guarded, one swept over the wall's section at
/// s = d (its parapet top, in the same plane), and the cap that meets that section crossed
/// the strip. Each corner must solve and pass the validator (`solve_config`). Edge values are
/// set in Rust, not through JSON: the first one is exactly a corner that crossed, whose
/// crossing showed only at its last bits (its JSON reading, a bit off, solved by luck); the
/// wall turned by 0.1° and 0.3° towards the notch (#3, #4: θ = 270.90°, 270.70°) crossed as
/// well before the guard.
#[test]
fn inner_wall_corner_under_parapets_beyond_zero_stays_clear_of_the_walls_section() {
    let json = r#"{
      "format": "cornerfold-corner/1",
      "skeleton": {"top": [-0.244, -0.361, 2.799], "edges": [[0,0,-1],[0,-1,0],[-1,0,0]],
                   "reflex_faces": [1], "scales": [0.7428015358575949, 0.10622285295372562, 0.1721439988031056]},
      "details": ["library:inner-wall-corner", "library:parapet", "library:parapet"],
      "assign": [{"detail": 0, "mirror": false}, {"detail": 1, "mirror": false}, {"detail": 2, "mirror": true}],
      "params": {"T": 0.01, "alpha_deg": 20.0, "score_field": "x+y2", "d": 2.064000968992021, "cap": "extend", "join": "whole-sections"}
    }"#;
    let base = parse_corner_config(json.as_bytes(), "inner271.json").expect("the case parses");
    // the crossing corner's edges, then the same wall turned by a few tenths of a degree
    let mut cases = vec![(
        [-0.21658816292684, -0.9762630627448613, 0.0],
        [-0.9799042674466779, 0.19946835999674123, -0.0],
    )];
    for k in [-3.0, -1.0, 1.0, 3.0] {
        let turn = glam::DMat3::from_rotation_z(k * 0.1f64.to_radians());
        let (a, b) = cases[0];
        cases.push((
            (turn * DVec3::from_array(a)).to_array(),
            DVec3::from_array(b).to_array(),
        ));
    }
    for (i, (e1, e2)) in cases.into_iter().enumerate() {
        let mut config = base.clone();
        if let cornerfold::SkeletonSpec::Explicit(x) = &mut config.skeleton {
            x.top = [-0.244, -0.36099999999999993, 2.798999999999999];
            x.edges = vec![[0.0, 0.0, -1.0], e1, e2];
        }
        let name = format!("inner-wall-corner-271 #{i}");
        if let Err(e) = solve_config(&config, &name) {
            panic!("{name}: {e}");
        }
    }
}
