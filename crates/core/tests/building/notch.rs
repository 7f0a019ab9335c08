//! An inner corner whose two edges carry overhangs into the notch (docs/ALGORITHM.md,
//! "Re-entrant edges", "Three parts", and §13 "A notch's overhangs at a per-edge d"): the
//! Hague's LOD2 part with an inner wall corner under two parapets on a 1.55 m edge. Its
//! reflex roof is split in three parts along the walls' lines, so the copings reach about
//! their own offset beyond d, and the corner's d keeps each edge's section and its coping
//! inside the corner clear of the other edge's sweep: the part closes.

use cornerfold::{
    object_skeleton, read_cityjson, solve_building, BuildingConfig, CornerSkeleton,
    ExplicitSkeleton, ExtractOptions, ModelRef, ReadOptions,
};
use glam::DVec3;

#[test]
fn the_hague_part_with_parapets_over_an_inner_wall_corner_closes() {
    let dir = std::env::var("CORNERFOLD_REALDATA")
        .unwrap_or_else(|_| format!("{}/../../../shared/realdata", env!("CARGO_MANIFEST_DIR")));
    let path = format!("{dir}/den-haag.city.json");
    let bytes = std::fs::read(&path).unwrap_or_else(|e| {
        panic!("{path}: {e} (set CORNERFOLD_REALDATA to the folder of the real city models)")
    });
    let model = read_cityjson(&bytes, &path, &ReadOptions::default()).unwrap();
    let id = "GUID_13974D93-CB4F-4B5A-AB1E-577DD9928CF2_2";
    let object = model.objects.iter().find(|o| o.id == id).unwrap();
    let b = object_skeleton(object, &ExtractOptions::default()).unwrap();
    let config = BuildingConfig::new(ModelRef {
        model: path.clone(),
        scale: None,
        tolerance: None,
    });
    let s = solve_building(&b, &config, &path).unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    assert!(
        s.verdict.failures.is_empty() && s.verdict.closed_manifold && s.verdict.ok,
        "{:?}",
        s.verdict
    );
}

/// The L's roof at its inner corner (270°): with `reflex_along_edges` three parts of 90°
/// split by −e_{k+1} and −e_k, without it two halves of 135° at the bisector; a reflex
/// face of 200° keeps its bisector either way (three parts would be 20°, 160°, 20°).
#[test]
fn a_reflex_face_wider_than_240_degrees_splits_along_its_edges_lines() {
    let spec = |edges: Vec<[f64; 3]>, along: bool| ExplicitSkeleton {
        top: [0.0; 3],
        edges,
        reflex_faces: vec![1],
        scales: Vec::new(),
        keep_order: false,
        reflex_along_edges: along,
    };
    let l = vec![[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]];
    let three = CornerSkeleton::from_spec(&spec(l.clone(), true)).unwrap();
    assert_eq!(three.virtual_edges, [false, false, true, true, false]);
    let e = &three.skeleton.edges;
    assert!(
        (e[2] - DVec3::new(-1.0, 0.0, 0.0)).length() < 1e-12,
        "{e:?}"
    );
    assert!(
        (e[3] - DVec3::new(0.0, -1.0, 0.0)).length() < 1e-12,
        "{e:?}"
    );
    for f in 1..4 {
        let lambda = e[f].angle_between(e[f + 1]).to_degrees();
        assert!((lambda - 90.0).abs() < 1e-9, "face {f}: {lambda}°");
    }
    let two = CornerSkeleton::from_spec(&spec(l, false)).unwrap();
    assert_eq!(two.virtual_edges, [false, false, true, false]);
    let half = two.skeleton.edges[1]
        .angle_between(two.skeleton.edges[2])
        .to_degrees();
    assert!((half - 135.0).abs() < 1e-9, "{half}°");
    // 200°: the edges 160° apart the short way round (sin 160°, cos 160°).
    let wide = vec![
        [0.0, 0.0, -1.0],
        [0.0, 1.0, 0.0],
        [0.342_020_143_325_668_7, -0.939_692_620_785_908_4, 0.0],
    ];
    let kept = CornerSkeleton::from_spec(&spec(wide, true)).unwrap();
    assert_eq!(kept.virtual_edges.iter().filter(|v| **v).count(), 1);
}
