//! Corners joined by an edge shorter than both ask: refused as a compound corner (not
//! implemented yet) naming how each face of the edge reads (docs/ALGORITHM.md, "Compound
//! corners"), checked against the faces' geometry.

use cornerfold::{
    classify_compound, extract, read_obj, solve_building, BuildingConfig, BuildingSkeleton,
    ErrorKind, ExtractOptions, FaceReading, ModelRef, Unit,
};

fn model(name: &str, unit: Unit) -> BuildingSkeleton {
    let path = format!("{}/../../public/models/{name}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    let soup = read_obj(&bytes, &path, unit).unwrap();
    extract(&soup, &ExtractOptions::default()).unwrap()
}

fn config() -> BuildingConfig {
    BuildingConfig::new(ModelRef {
        model: "m.obj".into(),
        scale: None,
        tolerance: None,
    })
}

#[test]
fn a_box_edge_vanishes_at_half_its_length_in_both_faces() {
    // Every face of a box is a rectangle: moving its edges inwards by h, an edge between
    // two 90° corners shortens by 2h (cot 45° = 1 at each end) and vanishes at h = |e|/2.
    let b = model("box.obj", Unit::Cm);
    for (k, e) in b.edges.iter().enumerate() {
        let [Some(a), Some(o)] = e.corners else {
            panic!("a box edge has two corners")
        };
        let class = classify_compound(&b, k as u32, a, o);
        assert_eq!(class.faces.len(), 2);
        for (_, r) in &class.faces {
            let FaceReading::Event { depth } = r else {
                panic!("edge {k}: {r:?}")
            };
            assert!((depth - 0.5 * e.length).abs() <= 1e-9, "edge {k}: {depth}");
        }
    }
    // and the building names it so, as not implemented
    let s = solve_building(&b, &config(), "box-cm.obj").unwrap();
    for o in &s.corners {
        assert_eq!(o.kind, Some(ErrorKind::NotImplemented), "{:?}", o.message);
        let m = o.message.as_deref().unwrap();
        assert!(
            m.contains("one construction problem, a compound corner (in face")
                && m.contains("m deep (both corners turn the same way)"),
            "{m}"
        );
    }
}

#[test]
fn the_l_shapes_floor_steps_at_its_inner_corner() {
    // The floor of the L (an L-shaped polygon): its edge from the inner (re-entrant)
    // corner to a convex one has one corner of 270° and one of 90° in the floor: a step;
    // in the wall above it both corners are 90°.
    let b = model("l-shape.obj", Unit::Cm);
    let mut steps = 0;
    for (k, e) in b.edges.iter().enumerate() {
        let [Some(a), Some(o)] = e.corners else {
            continue;
        };
        let ends = [&b.corners[a as usize], &b.corners[o as usize]];
        let class = classify_compound(&b, k as u32, a, o);
        let horizontal = (e.end - e.start).normalize().z.abs() < 0.5;
        if horizontal && ends.iter().filter(|c| c.re_entrant).count() == 1 {
            let readings: Vec<_> = class.faces.iter().map(|(_, r)| *r).collect();
            assert!(
                readings.contains(&FaceReading::Step),
                "edge {k}: {readings:?}"
            );
            assert!(
                readings
                    .iter()
                    .any(|r| matches!(r, FaceReading::Event { depth } if (depth - 0.5 * e.length).abs() <= 1e-6)),
                "edge {k}: {readings:?}"
            );
            steps += 1;
        }
    }
    // the inner vertical edge's two corners (floor and roof) have two such edges each
    assert_eq!(steps, 4);
}

#[test]
fn a_corner_whose_edges_are_all_re_entrant_is_named_as_such() {
    // Rotterdam's houses: where a lower roof meets two walls of a taller part, all three
    // edges of the corner are re-entrant (the air fills the cone of the edges).
    use cornerfold::{read_cityjson, ReadOptions};
    let dir = std::env::var("CORNERFOLD_REALDATA")
        .unwrap_or_else(|_| format!("{}/../../../shared/realdata", env!("CARGO_MANIFEST_DIR")));
    let path = format!("{dir}/rotterdam.city.json");
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let model = read_cityjson(&bytes, &path, &ReadOptions::default()).unwrap();
    let (mut named, mut all_reentrant) = (0, 0);
    for o in model
        .objects
        .iter()
        .filter(|o| !o.soup.triangles.is_empty())
    {
        let Ok(b) = extract(&o.soup, &ExtractOptions::default()) else {
            continue;
        };
        let Ok(s) = solve_building(&b, &config(), &o.id) else {
            continue;
        };
        for c in &s.corners {
            let corner = &b.corners[c.corner as usize];
            let every = !corner.convex.is_empty() && corner.convex.iter().all(|&cv| !cv);
            all_reentrant += every as usize;
            let says = c
                .message
                .as_deref()
                .is_some_and(|m| m.contains("every edge of this corner is re-entrant"));
            assert_eq!(
                every, says,
                "{}: corner {}: {:?}",
                o.id, c.corner, c.message
            );
            if says {
                assert_eq!(c.kind, Some(ErrorKind::NotImplemented));
            }
            named += says as usize;
        }
    }
    assert!(
        named >= 1 && named == all_reentrant,
        "{named} of {all_reentrant}"
    );
}
