//! The whole building on the sample box (10 × 8 × 6 m): with a uniform 0.2 m layer on
//! every edge the buildable model is the box offset by 0.2 m (SPEC's first worked
//! example at every corner, plain faces between) — checked against that offset box
//! constructed independently (its planes, corners, area and volume).

use cornerfold::{
    extract, read_obj, solve_building, uniform_assignment, BuildingConfig, BuildingSkeleton,
    DetailSource, ExtractOptions, ModelRef, Unit,
};
use glam::DVec3;

fn model(name: &str) -> BuildingSkeleton {
    let path = format!("{}/../../public/models/{name}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    let soup = read_obj(&bytes, &path, Unit::M).unwrap();
    extract(&soup, &ExtractOptions::default()).unwrap()
}

fn config(name: &str) -> BuildingConfig {
    BuildingConfig::new(ModelRef {
        model: name.into(),
        scale: None,
        tolerance: None,
    })
}

#[test]
fn box_with_uniform_layer_is_the_offset_box() {
    let b = model("box.obj");
    let mut c = config("box.obj");
    c.assign = uniform_assignment(&b, &DetailSource::Library("library:uniform-layer".into()));
    let s = solve_building(&b, &c, "box.obj").unwrap();
    assert!(s.corners.iter().all(|o| o.solved), "{:?}", s.corners);
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    assert!(s.verdict.ok, "{:?}", s.verdict);
    assert_eq!(s.verdict.euler_characteristic, 2);
    assert_eq!(s.verdict.boundary_edges, 0);
    // The offset box: [−t, 10+t] × [−t, 8+t] × [−t, 6+t], t = 0.2 (the layer's thickness).
    let t = 0.2;
    let (lo, hi) = (DVec3::splat(-t), DVec3::new(10.0 + t, 8.0 + t, 6.0 + t));
    for p in &s.mesh.positions {
        // On the offset box's surface: inside it and on one of its six planes.
        let inside = (p.cmpge(lo - 1e-9) & p.cmple(hi + 1e-9)).all();
        let on_plane = (0..3).any(|i| (p[i] - lo[i]).abs() < 1e-9 || (p[i] - hi[i]).abs() < 1e-9);
        assert!(inside && on_plane, "vertex {p} is not on the offset box");
    }
    for k in 0..8 {
        let q = DVec3::new(
            if k & 1 == 0 { lo.x } else { hi.x },
            if k & 2 == 0 { lo.y } else { hi.y },
            if k & 4 == 0 { lo.z } else { hi.z },
        );
        assert!(
            s.mesh.positions.iter().any(|p| (*p - q).length() < 1e-9),
            "offset corner {q} missing"
        );
    }
    let (mut area, mut volume) = (0.0, 0.0);
    for tri in &s.mesh.triangles {
        let [a, b2, c2] = tri.map(|i| s.mesh.positions[i as usize]);
        area += 0.5 * (b2 - a).cross(c2 - a).length();
        volume += a.dot(b2.cross(c2)) / 6.0;
    }
    let e = hi - lo;
    assert!(
        (area - 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)).abs() < 1e-6,
        "area {area}"
    );
    assert!(
        (volume - e.x * e.y * e.z).abs() < 1e-6,
        "volume {volume} (outward orientation gives +)"
    );
}

#[test]
fn box_with_default_details_solves_or_names_each_failure() {
    let b = model("box.obj");
    let s = solve_building(&b, &config("box.obj"), "box.obj").unwrap();
    for o in &s.corners {
        assert!(
            o.solved
                || o.message
                    .as_deref()
                    .is_some_and(|m| m.contains(&format!("corner {}", o.corner))),
            "{o:?}"
        );
    }
    // The box's edges: 4 vertical (wall corner), 4 at the roof (parapet), 4 at the ground (plinth).
    let names: Vec<String> = s.assign.iter().map(|a| format!("{:?}", a.detail)).collect();
    for (name, count) in [("insulated-wall-corner", 4), ("parapet", 4), ("plinth", 4)] {
        assert_eq!(
            names.iter().filter(|n| n.contains(name)).count(),
            count,
            "{names:?}"
        );
    }
    if s.corners.iter().all(|o| o.solved) && s.messages.is_empty() {
        assert!(
            s.verdict.ok && s.verdict.euler_characteristic == 2,
            "{:?}",
            s.verdict
        );
    } else {
        assert!(!s.verdict.ok);
        assert!(
            s.messages.iter().all(|m| m.starts_with("edge ")
                || m.starts_with("face ")
                || m.starts_with("corner ")),
            "{:?}",
            s.messages
        );
    }
}

#[test]
fn every_sample_model_gives_a_valid_partial_building_with_messages() {
    // What is built must pass every check except completeness; what is not is named.
    for name in [
        "box.obj",
        "l-shape.obj",
        "pentagon.obj",
        "hipped.obj",
        "hall.obj",
    ] {
        let b = model(name);
        let s = solve_building(&b, &config(name), name).unwrap();
        assert!(
            s.verdict.failures.is_empty(),
            "{name}: {:?}",
            s.verdict.failures
        );
        for o in &s.corners {
            assert!(
                o.solved
                    || o.message
                        .as_deref()
                        .is_some_and(|m| m.contains(&format!("{name}: corner {}", o.corner))),
                "{name}: {o:?}"
            );
        }
        assert_eq!(
            s.verdict.ok,
            s.corners.iter().all(|o| o.solved)
                && s.messages.is_empty()
                && s.verdict.closed_manifold,
            "{name}"
        );
    }
}

#[test]
fn box_with_parapets_wall_corners_and_a_ground_layer_is_one_closed_manifold() {
    // The default assignment, with the ground edges' plinth replaced by the uniform layer
    // (with the plinth every corner solves, but not every edge sweep and face is built yet,
    // see the test above).
    let b = model("box.obj");
    let mut c = config("box.obj");
    c.assign = cornerfold::default_assignment(&b);
    for a in c.assign.iter_mut() {
        if matches!(&a.detail, Some(DetailSource::Library(n)) if n == "library:plinth") {
            a.detail = Some(DetailSource::Library("library:uniform-layer".into()));
        }
    }
    let s = solve_building(&b, &c, "box.obj").unwrap();
    assert!(s.corners.iter().all(|o| o.solved), "{:?}", s.corners);
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    assert!(s.verdict.ok && s.verdict.closed_manifold, "{:?}", s.verdict);
    assert_eq!(
        (s.verdict.euler_characteristic, s.verdict.boundary_edges),
        (2, 0)
    );
    // Every layer lies outside the structural box, and the closed surface encloses it.
    let (lo, hi) = (DVec3::ZERO, DVec3::new(10.0, 8.0, 6.0));
    for p in &s.mesh.positions {
        let inside = (p.cmpgt(lo + 1e-9) & p.cmplt(hi - 1e-9)).all();
        assert!(!inside, "vertex {p} inside the structural box");
    }
    let volume: f64 = s
        .mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b2, c2] = t.map(|i| s.mesh.positions[i as usize]);
            a.dot(b2.cross(c2)) / 6.0
        })
        .sum();
    assert!(volume > 480.0, "volume {volume}");
}
