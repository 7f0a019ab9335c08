//! The corner solution through the real pipeline (compose → contract → solution →
//! validate) on configurations with library details.

use cornerfold::{parse_corner_config, solve_config, solve_config_unchecked};
use glam::DVec3;

fn config(edges: &str, detail: &str, n: usize) -> cornerfold::CornerConfig {
    let assign = vec!["0"; n].join(",");
    let text = format!(
        r#"{{"format":"cornerfold-corner/1","skeleton":{{"top":[0,0,0],"edges":{edges}}},"details":["library:{detail}"],"assign":[{assign}]}}"#
    );
    parse_corner_config(text.as_bytes(), "test.json").unwrap()
}

const CUBE: &str = "[[-1,0,0],[0,-1,0],[0,0,-1]]";
const SKEWED: &str = "[[-1,0,-0.3],[0.2,-1,0],[0,0.3,-1]]";

#[test]
fn spec_worked_example_through_the_pipeline_is_the_offset_cube_corner() {
    // library:uniform-layer is a layer of thickness 0.2 on both faces (its file says so)
    let t = 0.2;
    let solved = solve_config(&config(CUBE, "uniform-layer", 3), "test.json").unwrap();
    let d = solved.composition.d;
    let mesh = &solved.mesh;
    assert_eq!((mesh.positions.len(), mesh.triangles.len()), (4, 3));
    for e in [
        DVec3::new(-d - t, t, t),
        DVec3::new(t, -d - t, t),
        DVec3::new(t, t, -d - t),
        DVec3::splat(t),
    ] {
        assert!(
            mesh.positions.iter().any(|p| (*p - e).length() < 1e-9),
            "missing {e}: {:?}",
            mesh.positions
        );
    }
    let r = &solved.report;
    assert!(r.ok());
    assert_eq!(
        (r.disc.euler_characteristic, r.disc.boundary_loops, r.edges),
        (1, 1, 6)
    );
    assert_eq!(r.boundary.as_ref().unwrap().expected_points, 3);
    assert_eq!(r.faithfulness.cap_area_share, 0.0);
}

#[test]
fn library_corners_are_discs_bounded_by_the_segment_composition() {
    // geometry and topology must hold whatever the contraction chose; buildability is
    // the contraction's part and is reported, not asserted here
    let geometric = [
        "edge_incidence",
        "orientation",
        "duplicate_triangles",
        "non_manifold_vertex",
        "euler_characteristic",
        "boundary_loops",
        "boundary_mismatch",
        "self_intersection",
        "degenerate_triangles",
        "off_plane",
        "sweep_plane",
    ];
    for skeleton in [CUBE, SKEWED] {
        for detail in [
            "uniform-layer",
            "parapet",
            "plinth",
            "eave",
            "ridge",
            "insulated-wall-corner",
        ] {
            let solved = match solve_config_unchecked(&config(skeleton, detail, 3), "test.json") {
                Ok(s) => s,
                Err(e) => panic!("{detail} on {skeleton}: {e}"),
            };
            let failed: Vec<&str> = solved
                .report
                .failures
                .iter()
                .map(|f| f.check())
                .filter(|c| geometric.contains(c))
                .collect();
            assert!(failed.is_empty(), "{detail} on {skeleton}: {failed:?}");
            // determinism: the same configuration, the same bits
            let again = solve_config_unchecked(&config(skeleton, detail, 3), "test.json").unwrap();
            assert_eq!(solved.mesh.hash(), again.mesh.hash());
        }
    }
}
