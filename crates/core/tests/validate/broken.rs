//! Deliberately broken meshes are caught, each by the check named after its defect.

use crate::solution_support;

use cornerfold::{
    build, edge_uses, expected_boundary, validate, Mesh, Params, Report, SolveContext,
};
use glam::DVec3;

fn solved() -> (
    Mesh,
    Vec<DVec3>,
    cornerfold::CornerSkeleton,
    cornerfold::StepLog,
) {
    let (k, log) = solution_support::partial_cube(2.0, 0.3, [0.5, 0.8, 1.1]);
    let mesh = build(&k, &log, &Params::default()).unwrap();
    let boundary = expected_boundary(&k, &log);
    (mesh, boundary, k, log)
}

fn check(
    mesh: &Mesh,
    boundary: &[DVec3],
    k: &cornerfold::CornerSkeleton,
    log: &cornerfold::StepLog,
) -> Report {
    validate(
        mesh,
        Some(boundary),
        Some(SolveContext { skeleton: k, log }),
        &Params::default(),
    )
}

/// A triangle whose three edges all have a neighbour.
fn interior_triangle(mesh: &Mesh) -> usize {
    let uses = edge_uses(&mesh.triangles);
    (0..mesh.triangles.len())
        .find(|&t| {
            let tri = mesh.triangles[t];
            (0..3).all(|k| {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                uses[&(a.min(b), a.max(b))].len() == 2
            })
        })
        .expect("the capped cube corner has an interior triangle")
}

#[test]
fn the_unbroken_mesh_passes() {
    let (mesh, b, k, log) = solved();
    assert!(check(&mesh, &b, &k, &log).ok());
}

#[test]
fn flipped_triangle_breaks_orientation() {
    let (mut mesh, b, k, log) = solved();
    let t = interior_triangle(&mesh);
    mesh.triangles[t].swap(1, 2);
    let r = check(&mesh, &b, &k, &log);
    assert!(r.failed("orientation"), "{:?}", r.failures);
    assert_eq!(r.manifold.misoriented_edges.len(), 3);
}

#[test]
fn missing_triangle_opens_a_second_boundary_loop() {
    let (mut mesh, b, k, log) = solved();
    let t = interior_triangle(&mesh);
    mesh.triangles.remove(t);
    mesh.triangle_piece.remove(t);
    let r = check(&mesh, &b, &k, &log);
    assert!(r.failed("boundary_loops"), "{:?}", r.failures);
    assert!(r.failed("euler_characteristic"));
    assert_eq!(r.disc.boundary_loops, 2);
    assert_eq!(r.disc.euler_characteristic, 0);
}

#[test]
fn duplicated_triangle_is_named() {
    let (mut mesh, b, k, log) = solved();
    let t = interior_triangle(&mesh);
    mesh.triangles.push(mesh.triangles[t]);
    mesh.triangle_piece.push(mesh.triangle_piece[t]);
    let r = check(&mesh, &b, &k, &log);
    assert!(r.failed("duplicate_triangles"), "{:?}", r.failures);
    assert!(r.failed("edge_incidence"));
}

#[test]
fn crossing_triangles_are_found() {
    // two triangles sharing no vertex, one piercing the other
    let mesh = Mesh {
        positions: vec![
            DVec3::new(0., 0., 0.),
            DVec3::new(2., 0., 0.),
            DVec3::new(0., 2., 0.),
            DVec3::new(0.5, 0.5, -1.),
            DVec3::new(0.5, 0.5, 1.),
            DVec3::new(1.5, -0.5, 0.),
        ],
        triangles: vec![[0, 1, 2], [3, 4, 5]],
        ..Default::default()
    };
    let r = validate(&mesh, None, None, &Params::default());
    assert!(r.failed("self_intersection"), "{:?}", r.failures);
    assert_eq!(r.self_intersection.pairs, vec![[0, 1]]);
    // a piercing triangle added to the corner solution is found among its triangles
    let (mut solved, b, k, log) = solved();
    let c = DVec3::splat(0.3) + DVec3::new(-0.4, -0.4, 0.0); // a point of the z = t piece
    let base = solved.positions.len() as u32;
    solved.positions.extend([
        c + DVec3::new(0.0, 0.0, -0.2),
        c + DVec3::new(0.0, 0.0, 0.2),
        c + DVec3::new(0.1, -0.1, 0.0),
    ]);
    solved.triangles.push([base, base + 1, base + 2]);
    solved.triangle_piece.push(0);
    let r = check(&solved, &b, &k, &log);
    assert!(r.failed("self_intersection"), "{:?}", r.failures);
}

#[test]
fn moved_vertex_leaves_its_plane_and_the_boundary() {
    let (mut mesh, b, k, log) = solved();
    mesh.positions[0].z += 0.05; // a boundary joint point lifted off the segment plane
    let r = check(&mesh, &b, &k, &log);
    assert!(r.failed("off_plane"), "{:?}", r.failures);
    assert!(r.failed("boundary_mismatch"));
}

#[test]
fn a_patch_over_the_boundary_is_a_disc_but_not_faithful() {
    // one planar triangle over the boundary loop: a disc, but no sweep plane contains it
    let (mesh, b, k, log) = solved();
    let mut patch = Mesh {
        positions: b.clone(),
        triangles: vec![[0, 1, 2]],
        triangle_piece: vec![0],
        pieces: vec![mesh.pieces[0].clone()],
    };
    let n = (b[1] - b[0]).cross(b[2] - b[0]).normalize();
    patch.pieces[0].normal = n;
    patch.pieces[0].offset = n.dot(b[0]);
    let r = check(&patch, &b, &k, &log);
    assert!(r.failed("sweep_plane"), "{:?}", r.failures);
    assert!(!r.failed("boundary_loops") && !r.failed("euler_characteristic"));
}
