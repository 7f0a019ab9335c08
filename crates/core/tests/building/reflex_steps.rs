//! A reflex face (the L's floor at its inner corner, split by a virtual flat edge) whose
//! two edges there carry details ending at different heights: one half has the step, and
//! the halves meet at one height across the virtual edge (docs/ALGORITHM.md, "The
//! building", step 3 "Reflex faces", and §13 "A face between several heights").

use cornerfold::Unit;
use cornerfold::{extract, read_obj, solve_building, BuildingConfig, ExtractOptions, ModelRef};

use crate::support::{floor_of, override_detail};

#[test]
fn a_reflex_face_whose_edges_end_at_different_heights_is_built_with_its_step() {
    let path = format!(
        "{}/../../public/models/l-shape.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    let soup = read_obj(&std::fs::read(&path).unwrap(), &path, Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let floor = floor_of(&b);
    // One of the floor's two edges at the inner corner (5, 5, 0) — to (12, 5, 0) or to
    // (5, 10, 0): the face's walk meets the step leaving the corner or arriving at it —
    // with the uniform layer (0.2 m) instead of the plinth (0.12 m) of the others.
    let on = |p: glam::DVec3, q: glam::DVec3| (p - q).length() < 1e-6;
    let x = glam::DVec3::new(5.0, 5.0, 0.0);
    for y in [
        glam::DVec3::new(12.0, 5.0, 0.0),
        glam::DVec3::new(5.0, 10.0, 0.0),
    ] {
        let edge = b
            .edges
            .iter()
            .position(|e| (on(e.start, x) && on(e.end, y)) || (on(e.start, y) && on(e.end, x)))
            .expect("the floor's edge at the inner corner") as u32;
        let mut c = BuildingConfig::new(ModelRef {
            model: "l-shape.obj".into(),
            scale: None,
            tolerance: None,
        });
        override_detail(&mut c, &b, edge, "uniform-layer");
        let s = solve_building(&b, &c, "l-shape.obj").unwrap();
        assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
        assert!(s.messages.is_empty(), "edge to {y}: {:?}", s.messages);
        let v = &s.verdict;
        assert!(v.failures.is_empty(), "edge to {y}: {:?}", v.failures);
        assert!(v.closed_manifold && v.ok, "{v:?}");
        assert!(s
            .roles
            .contains(&cornerfold::PieceRole::FaceInterior { face: floor }));
    }
}
