#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! The cap closes what the contraction leaves open (Fig. 9.28), from hand-made logs.

use crate::solution_support;

use cornerfold::{build, expected_boundary, validate, CapStyle, Params, PieceKind, SolveContext};

fn area(mesh: &cornerfold::Mesh) -> f64 {
    (0..mesh.triangles.len())
        .map(|t| mesh.triangle_cross(t).length() * 0.5)
        .sum()
}

#[test]
fn extend_cap_completes_the_offset_cube_corner() {
    let (d, t) = (2.0, 0.3);
    let s_end = [0.5, 0.8, 1.1];
    let (k, log) = solution_support::partial_cube(d, t, s_end);
    let mesh = build(&k, &log, &Params::default()).unwrap();
    let boundary = expected_boundary(&k, &log);
    let report = validate(
        &mesh,
        Some(&boundary),
        Some(SolveContext {
            skeleton: &k,
            log: &log,
        }),
        &Params::default(),
    );
    assert!(report.ok(), "{:#?}", report.failures);
    // every vertex lies in one of the offset planes x = t, y = t, z = t, and the cap's
    // apex is their meeting point (t, t, t): the features are extended to close it
    for p in &mesh.positions {
        assert!([p.x, p.y, p.z].iter().any(|c| (c - t).abs() < 1e-9), "{p}");
    }
    assert!(mesh
        .positions
        .iter()
        .any(|p| (*p - glam::DVec3::splat(t)).length() < 1e-9));
    // analytic area: three right triangles with legs d + 2t
    let total = 1.5 * (d + 2.0 * t).powi(2);
    assert!(
        (area(&mesh) - total).abs() < 1e-9,
        "{} vs {total}",
        area(&mesh)
    );
    // the cap covers the triangles that were not swept: ½(s_i + 2t)² each
    let capped: f64 = s_end.iter().map(|s| 0.5 * (s + 2.0 * t).powi(2)).sum();
    assert!((report.faithfulness.cap_area_share - capped / total).abs() < 1e-9);
    // seams: the other face's event point is inserted, so the mesh is conforming
    assert!(mesh.pieces.iter().any(|p| p.kind == PieceKind::Cap));
    // the extended cap lies in the strips' planes: exactly the three planar faces of the
    // offset cube corner, each one loop (a triangle's outline with seam points on it)
    let faces = mesh.planar_faces();
    assert_eq!(faces.len(), 3, "{faces:#?}");
    for e in [glam::DVec3::X, glam::DVec3::Y, glam::DVec3::Z] {
        assert!(
            faces.iter().any(|f| (f.normal - e).length() < 1e-9),
            "no face with normal {e}"
        );
    }
    for f in &faces {
        assert!((f.offset - t).abs() < 1e-9);
        assert_eq!(f.loops.len(), 1);
    }
}

#[test]
fn fan_cap_is_valid_with_the_same_boundary() {
    let (k, log) = solution_support::partial_cube(1.0, 0.1, [0.2, 0.5, 0.3]);
    let params = Params {
        cap: CapStyle::Fan,
        ..Params::default()
    };
    let mesh = build(&k, &log, &params).unwrap();
    let boundary = expected_boundary(&k, &log);
    let report = validate(
        &mesh,
        Some(&boundary),
        Some(SolveContext {
            skeleton: &k,
            log: &log,
        }),
        &params,
    );
    assert!(report.ok(), "{:#?}", report.failures);
    assert!(report.faithfulness.cap_area_share > 0.0);
}
