//! Models without corners get a clear "no corner" error, never a fake corner; bad
//! options are named.

use cornerfold::{extract, read_obj, ErrorKind, ExtractOptions, PolygonSoup, SkeletonError, Unit};

fn load(name: &str) -> PolygonSoup {
    let path = format!(
        "{}/../../public/models/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    let bytes = std::fs::read(&path)
        .unwrap_or_else(|e| panic!("{path}: {e} (run node scripts/gen-models.mjs)"));
    read_obj(&bytes, &path, Unit::M).unwrap()
}

fn no_corner(name: &str) -> String {
    match extract(&load(name), &ExtractOptions::default()) {
        Err(e @ SkeletonError::NoCorner(_)) => {
            assert_eq!(e.kind(), ErrorKind::BadInput);
            e.to_string()
        }
        other => panic!("{name}: expected a no-corner error, got {other:?}"),
    }
}

#[test]
fn sphere_has_no_corner() {
    let m = no_corner("sphere");
    assert!(
        m.starts_with("no corner") && m.contains("0 sharp mesh edges"),
        "{m}"
    );
}

#[test]
fn flat_plane_has_no_corner() {
    let m = no_corner("plane");
    assert!(m.contains("0 sharp mesh edges"), "{m}");
}

#[test]
fn a_point_with_two_sharp_edges_is_not_a_corner() {
    // A floor with two walls that touch only at the origin: two sharp edges meet there.
    let m = no_corner("two-edges");
    assert!(m.contains("2 sharp mesh edges"), "{m}");
}

#[test]
fn an_open_box_has_only_its_closed_corners() {
    // A box without its roof: the top ring has two sharp edges per vertex (wall-wall and
    // the open rim is no sharp edge), so only the four floor corners remain.
    let text = "v 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nv 0 0 2\nv 4 0 2\nv 4 3 2\nv 0 3 2\n\
                f 4 3 2 1\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
    let soup = read_obj(text.as_bytes(), "open.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(b.corners.len(), 4);
    assert!(b
        .corners
        .iter()
        .all(|c| c.skeleton.top.z == 0.0 && c.skeleton.edges.len() == 3));
}

#[test]
fn bad_options_are_named() {
    let soup = load("box");
    let e = extract(
        &soup,
        &ExtractOptions {
            tolerance: Some(-1.0),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("tolerance:"), "{e}");
    let e = extract(
        &soup,
        &ExtractOptions {
            sharp_angle_deg: f64::NAN,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().starts_with("sharp_angle_deg:"), "{e}");
}
