//! Every sample model as one building mesh: what is built passes
//! the validator as one closed 2-manifold (χ = 2); what is not built yet is listed here
//! explicitly, so that a regression fails and progress shows as a list to shorten.

use cornerfold::{
    default_assignment, extract, read_obj, solve_building, BuildingConfig, BuildingSkeleton,
    BuildingSolved, DetailSource, ExtractOptions, ModelRef, Unit,
};

fn model(name: &str) -> BuildingSkeleton {
    let path = format!("{}/../../public/models/{name}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    let soup = read_obj(&bytes, &path, Unit::M).unwrap();
    extract(&soup, &ExtractOptions::default()).unwrap()
}

fn solve(name: &str, replace: &[(&str, &str)]) -> (BuildingSkeleton, BuildingSolved) {
    let b = model(name);
    let mut c = BuildingConfig::new(ModelRef {
        model: name.into(),
        scale: None,
        tolerance: None,
    });
    c.assign = default_assignment(&b);
    for a in c.assign.iter_mut() {
        for (from, to) in replace {
            if matches!(&a.detail, Some(DetailSource::Library(n)) if n == &format!("library:{from}"))
            {
                a.detail = Some(DetailSource::Library(format!("library:{to}")));
            }
        }
    }
    let s = solve_building(&b, &c, name).unwrap();
    (b, s)
}

fn assert_closed(name: &str, s: &BuildingSolved) {
    assert!(
        s.corners.iter().all(|o| o.solved),
        "{name}: {:?}",
        s.corners.iter().filter(|o| !o.solved).collect::<Vec<_>>()
    );
    assert!(s.messages.is_empty(), "{name}: {:?}", s.messages);
    assert!(
        s.verdict.failures.is_empty(),
        "{name}: {:?}",
        s.verdict.failures
    );
    // χ = 2 per connected part (the street: ten detached houses).
    assert_eq!(
        (s.verdict.euler_characteristic, s.verdict.boundary_edges),
        (2 * s.verdict.components as i64, 0),
        "{name}"
    );
    assert_eq!(
        s.verdict.components,
        if name == "street.obj" { 10 } else { 1 },
        "{name}"
    );
    assert!(
        s.verdict.closed_manifold && s.verdict.ok,
        "{name}: {:?}",
        s.verdict
    );
    // Outward orientation: the enclosed volume is positive and exceeds the conceptual
    // model's (every layer lies outside the structure).
    let volume: f64 = s
        .mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| s.mesh.positions[i as usize]);
            a.dot(b.cross(c)) / 6.0
        })
        .sum();
    assert!(volume > 0.0, "{name}: volume {volume}");
}

/// With the default details (plinth, insulated and inner wall corner, parapet or eave,
/// ridge) the box, the L (its inner corners' reflex floor and roof split by virtual
/// edges), the pentagon tower, the hipped-roof house, the hall and the 100-corner street
/// are each one closed 2-manifold. Their wall faces meet details of different layer thickness (plinth 0.12 m,
/// wall corner 0.18 m, parapet 0.25 m): the joins' steps make bands and step strips.
#[test]
fn every_sample_model_is_closed_with_the_default_details() {
    for name in [
        "box.obj",
        "l-shape.obj",
        "pentagon.obj",
        "hipped.obj",
        "hall.obj",
        "street.obj",
    ] {
        let (_, s) = solve(name, &[]);
        assert_closed(name, &s);
    }
}

/// The pentagon tower's façades are 4.70 m long: with the default details every corner
/// fits (d is what the details need without their free ends, as far as the edges allow:
/// `corners::corner_d`), within 0.45 of every edge.
#[test]
fn the_pentagon_corners_fit_their_edges() {
    let (b, s) = solve("pentagon.obj", &[]);
    for o in &s.corners {
        let d = o.d.unwrap();
        for &e in &b.corners[o.corner as usize].edges {
            assert!(
                d < 0.45 * b.edges[e as usize].length,
                "corner {} d {d} edge {e}",
                o.corner
            );
        }
    }
    assert!(s.verdict.ok);
}

#[test]
fn with_a_ground_layer_instead_of_the_plinth_box_pentagon_and_hipped_are_closed() {
    for name in ["box.obj", "pentagon.obj", "hipped.obj", "hall.obj"] {
        let (_, s) = solve(name, &[("plinth", "uniform-layer")]);
        assert_closed(name, &s);
    }
}

/// The hall (20 × 10 m, walls 4 m, a half-cylinder vault of radius 5 m in 24 facets): its
/// gable edges rise 4 m as wall corners and turn over the vault in 24 pieces (26 pieces
/// in all); each is swept piece by piece, its section mitred at the 25 vertices between.
/// The wall-and-vault face is built as 26 planar facets (2 walls, 24 vault facets); the
/// gables, with only two corners each, are built from the walk round their corners.
#[test]
fn the_hall_is_swept_along_its_curved_edges_and_built_facet_by_facet() {
    let (b, s) = solve("hall.obj", &[("plinth", "uniform-layer")]);
    assert_closed("hall.obj", &s);
    let curved: Vec<usize> = (0..b.edges.len())
        .filter(|&e| b.edges[e].pieces.len() > 1)
        .collect();
    assert_eq!(curved.len(), 2);
    for &e in &curved {
        assert_eq!(b.edges[e].pieces.len(), 26);
        assert!(
            matches!(&s.assign[e].detail, Some(DetailSource::Library(n)) if n == "library:insulated-wall-corner"),
            "{:?}",
            s.assign[e]
        );
        // Strips: (section units − 1) per piece, the same count on every piece.
        let strips = s
            .roles
            .iter()
            .filter(|r| **r == cornerfold::PieceRole::EdgeSweep { edge: e as u32 })
            .count();
        assert!(strips > 0 && strips % 26 == 0, "edge {e}: {strips} strips");
    }
    let vault = (0..b.faces.len()).find(|&f| !b.faces[f].planar).unwrap();
    // 24 vault facets and 2 walls; the two ground edges carry the ground layer (0.2 m)
    // while the curved edges carry the wall corner's 0.18 m: a band and a step strip along
    // each ground edge.
    let facets = s
        .roles
        .iter()
        .filter(|r| **r == cornerfold::PieceRole::FaceInterior { face: vault as u32 })
        .count();
    assert_eq!(facets, 26 + 2 * 2);
    for f in (0..b.faces.len()).filter(|&f| b.faces[f].corners.is_none()) {
        assert!(
            s.roles
                .contains(&cornerfold::PieceRole::FaceInterior { face: f as u32 }),
            "gable {f} not built"
        );
    }
    // Every vertex lies outside the conceptual hall (on or outside the offset layers).
    for p in &s.mesh.positions {
        let inside_walls =
            p.x > 1e-9 && p.x < 20.0 - 1e-9 && p.y > 1e-9 && p.y < 10.0 - 1e-9 && p.z > 1e-9;
        let inside_vault =
            p.z <= 4.0 || (p.y - 5.0) * (p.y - 5.0) + (p.z - 4.0) * (p.z - 4.0) < 4.9 * 4.9;
        assert!(
            !(inside_walls && inside_vault),
            "vertex {p} inside the hall"
        );
    }
}

/// The 100-corner benchmark building (scripts/gen-models.mjs `street`): ten detached
/// hipped-roof houses, 10 corners each — ten closed parts, χ = 2 each.
#[test]
fn the_street_of_ten_houses_is_ten_closed_parts() {
    let (b, s) = solve("street.obj", &[("plinth", "uniform-layer")]);
    assert_eq!(b.corners.len(), 100);
    assert_eq!(s.verdict.components, 10);
    assert_eq!(s.verdict.euler_characteristic, 20);
    assert!(
        s.corners.iter().all(|o| o.solved),
        "{:?}",
        s.corners.iter().filter(|o| !o.solved).collect::<Vec<_>>()
    );
    assert!(
        s.messages.is_empty() && s.verdict.failures.is_empty(),
        "{:?} {:?}",
        s.messages,
        s.verdict.failures
    );
    assert!(s.verdict.closed_manifold && s.verdict.ok);
}

/// The L with the uniform layer on every edge (also the re-entrant one): its inner
/// corners, where the floor and the roof have a face angle of 270°, are read with their
/// reflex faces split; whatever is not built is named, and the validator finds no fault.
#[test]
fn the_l_shape_builds_all_but_its_inner_corners() {
    let b = model("l-shape.obj");
    let mut c = BuildingConfig::new(ModelRef {
        model: "l-shape.obj".into(),
        scale: None,
        tolerance: None,
    });
    c.assign =
        cornerfold::uniform_assignment(&b, &DetailSource::Library("library:uniform-layer".into()));
    let s = solve_building(&b, &c, "l-shape.obj").unwrap();
    let failed: Vec<u32> = s
        .corners
        .iter()
        .filter(|o| !o.solved)
        .map(|o| o.corner)
        .collect();
    let inner: Vec<u32> = (0..b.corners.len() as u32)
        .filter(|&k| b.corners[k as usize].re_entrant)
        .collect();
    assert_eq!(inner.len(), 2);
    assert!(
        failed.iter().all(|k| inner.contains(k)),
        "failed {failed:?}, inner {inner:?}"
    );
    for o in s.corners.iter().filter(|o| !o.solved) {
        assert!(
            o.message.as_deref().is_some_and(
                |m| m.contains("re-entrant") && m.contains(&format!("corner {}", o.corner))
            ),
            "{o:?}"
        );
    }
    assert!(s.verdict.failures.is_empty(), "{:?}", s.verdict.failures);
}

/// The defect variants of the sample models (scripts/gen-models.mjs): one object per
/// polygon, duplicated and flipped faces, T-junctions give the same closed building. The
/// -noise and -cracks variants: the next test.
#[test]
fn the_defect_variants_with_clean_geometry_are_closed() {
    for base in ["box", "l-shape", "pentagon", "hipped", "hall"] {
        for variant in ["split", "duplicates", "flipped", "tjunctions"] {
            let name = format!("{base}-{variant}.obj");
            let (_, s) = solve(&name, &[]);
            assert_closed(&name, &s);
        }
    }
}

/// The noisy variants: with one plane per building face shared by its corners
/// (walls plumb and floors level within the snap angle; docs/ALGORITHM.md §9.1) the noisy
/// box, L and pentagon tower close, and so do the cracked box, L and pentagon, every corner
/// idealised. Not closed yet (known wrong; docs, "The building"): hipped-noise,
/// hall-noise, hipped-cracks, hall-cracks.
#[test]
fn the_noisy_box_l_and_pentagon_close_from_shared_face_planes() {
    for name in [
        "box-noise.obj",
        "l-shape-noise.obj",
        "pentagon-noise.obj",
        "box-cracks.obj",
        "l-shape-cracks.obj",
        "pentagon-cracks.obj",
    ] {
        let (b, s) = solve(name, &[]);
        assert!(b.corners.iter().all(|c| c.from_face_planes), "{name}");
        assert_closed(name, &s);
    }
}
