//! SPEC "The first worked example" from a hand-made step log: the offset cube corner.

use crate::solution_support;

use cornerfold::{build, expected_boundary, validate, Params, SolveContext};
use glam::DVec3;

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < 1e-12
}

#[test]
fn offset_cube_corner_is_three_triangles_meeting_at_t_t_t() {
    let (d, t) = (2.0, 0.3);
    let (k, log) = solution_support::worked_example(d, t);
    let mesh = build(&k, &log, &Params::default()).unwrap();
    assert_eq!(mesh.positions.len(), 4);
    assert_eq!(mesh.triangles.len(), 3);
    // analytic: the three joint points and the offset apex (hand calculation, SPEC)
    let expected = [
        DVec3::new(-d - t, t, t),
        DVec3::new(t, -d - t, t),
        DVec3::new(t, t, -d - t),
        DVec3::splat(t),
    ];
    for e in expected {
        assert!(
            mesh.positions.iter().any(|&p| close(p, e)),
            "missing {e}: {:?}",
            mesh.positions
        );
    }
    // each triangle lies in its face's offset plane (z = t, x = t, y = t) and faces outward
    let normals = [DVec3::Z, DVec3::X, DVec3::Y];
    for (tri, n) in (0..3).zip(normals) {
        let face = mesh.pieces[mesh.triangle_piece[tri] as usize].face.unwrap() as usize;
        assert_eq!(face, tri);
        for &i in &mesh.triangles[tri] {
            assert!((mesh.positions[i as usize].dot(n) - t).abs() < 1e-12);
        }
        assert!(mesh.triangle_cross(tri).normalize().dot(n) > 1.0 - 1e-12);
    }
    let boundary = expected_boundary(&k, &log);
    assert_eq!(boundary.len(), 3);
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
    assert_eq!(report.disc.euler_characteristic, 1);
    assert_eq!(report.disc.boundary_loops, 1);
    assert_eq!(report.edges, 6);
    assert_eq!(report.faithfulness.cap_area_share, 0.0);
    assert!(report.faithfulness.checked);
    let faces = mesh.planar_faces();
    assert_eq!(faces.len(), 3);
    assert!(faces
        .iter()
        .all(|f| f.loops.len() == 1 && f.loops[0].len() == 3));
}

#[test]
fn same_log_gives_the_same_hash() {
    let (k, log) = solution_support::worked_example(1.5, 0.1);
    let a = build(&k, &log, &Params::default()).unwrap();
    let b = build(&k, &log, &Params::default()).unwrap();
    assert_eq!(a.hash(), b.hash());
    let (k2, log2) = solution_support::worked_example(1.5, 0.2);
    assert_ne!(
        a.hash(),
        build(&k2, &log2, &Params::default()).unwrap().hash()
    );
}
