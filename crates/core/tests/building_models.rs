//! Every sample model as one building mesh (issue 10, "Done when"): what is built passes
//! the validator as one closed 2-manifold (χ = 2); what is not built yet is listed here
//! explicitly, so that a regression fails and progress shows as a list to shorten.

use cornerfold::building::{default_assignment, solve_building, BuildingConfig, BuildingSolved, ModelRef};
use cornerfold::config::DetailSource;
use cornerfold::io::obj::{read_obj, Unit};
use cornerfold::skeleton::extract::{extract, BuildingSkeleton, ExtractOptions};

fn model(name: &str) -> BuildingSkeleton {
    let path = format!("{}/../../public/models/{name}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    let soup = read_obj(&bytes, &path, Unit::M).unwrap();
    extract(&soup, &ExtractOptions::default()).unwrap()
}

fn solve(name: &str, replace: &[(&str, &str)]) -> (BuildingSkeleton, BuildingSolved) {
    let b = model(name);
    let mut c = BuildingConfig::new(ModelRef { model: name.into(), scale: None, tolerance: None });
    c.assign = default_assignment(&b);
    for a in c.assign.iter_mut() {
        for (from, to) in replace {
            if matches!(&a.detail, Some(DetailSource::Library(n)) if n == &format!("library:{from}")) {
                a.detail = Some(DetailSource::Library(format!("library:{to}")));
            }
        }
    }
    let s = solve_building(&b, &c, name).unwrap();
    (b, s)
}

fn assert_closed(name: &str, s: &BuildingSolved) {
    assert!(s.corners.iter().all(|o| o.solved), "{name}: {:?}", s.corners.iter().filter(|o| !o.solved).collect::<Vec<_>>());
    assert!(s.messages.is_empty(), "{name}: {:?}", s.messages);
    assert!(s.verdict.failures.is_empty(), "{name}: {:?}", s.verdict.failures);
    assert_eq!((s.verdict.euler_characteristic, s.verdict.boundary_edges), (2, 0), "{name}");
    assert!(s.verdict.closed_manifold && s.verdict.ok, "{name}: {:?}", s.verdict);
    // Outward orientation: the enclosed volume is positive and exceeds the conceptual
    // model's (every layer lies outside the structure).
    let volume: f64 = s.mesh.triangles.iter().map(|t| {
        let [a, b, c] = t.map(|i| s.mesh.positions[i as usize]);
        a.dot(b.cross(c)) / 6.0
    }).sum();
    assert!(volume > 0.0, "{name}: volume {volume}");
}

/// The pentagon tower's façades are 4.70 m long: with the default details (eave 0.55 m
/// overhang, insulated wall corner, hip) every upper corner fits (d is what the details
/// need without their free ends, as far as the edges allow: `corners::corner_d`).
#[test]
fn pentagon_and_hipped_upper_corners_solve_with_the_default_details() {
    for (name, ground) in [("pentagon.obj", vec![0, 2, 5, 7, 9]), ("hipped.obj", vec![0, 2, 6, 8])] {
        let (b, s) = solve(name, &[]);
        let failed: Vec<u32> = s.corners.iter().filter(|o| !o.solved).map(|o| o.corner).collect();
        // Not built yet: the plinth corners (a self-intersection in the corner solution,
        // being fixed in `solution`). Nothing else may fail.
        assert!(failed.iter().all(|c| ground.contains(c)), "{name}: failed {failed:?}");
        for c in &failed {
            assert!(b.corners[*c as usize].skeleton.top.z.abs() < 1e-9, "{name}: corner {c} is no ground corner");
        }
        assert!(s.verdict.failures.is_empty(), "{name}: {:?}", s.verdict.failures);
    }
}

#[test]
fn with_a_ground_layer_instead_of_the_plinth_box_pentagon_and_hipped_are_closed() {
    for name in ["box.obj", "pentagon.obj", "hipped.obj"] {
        let (_, s) = solve(name, &[("plinth", "uniform-layer")]);
        assert_closed(name, &s);
    }
}
