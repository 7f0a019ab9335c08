#![allow(clippy::disallowed_methods)] // test inputs only
//! One plane per building face, shared by its corners (docs/ALGORITHM.md §9.1, "Decisions"):
//! on the noisy and cracked variants every corner of a planar-faced model lies on all its
//! faces' planes, its edge directions lie in both neighbouring faces' planes, and both
//! corners of a straight edge lie on that edge's line — properties of the idealised
//! building checked against the planes, not copied from the output. The clean models keep
//! their measured skeleton bit for bit (no corner is re-derived from planes).

use cornerfold::{extract, read_obj, BuildingSkeleton, ExtractOptions, Unit};
use glam::DVec3;

fn model(name: &str) -> BuildingSkeleton {
    let path = format!(
        "{}/../../public/models/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    extract(
        &read_obj(&bytes, &path, Unit::M).unwrap(),
        &ExtractOptions::default(),
    )
    .unwrap()
}

fn off_plane(b: &BuildingSkeleton, f: u32, p: DVec3) -> f64 {
    let face = &b.faces[f as usize];
    (face.normal.dot(p) - face.offset).abs()
}

#[test]
fn noisy_and_cracked_corners_lie_on_their_faces_shared_planes() {
    for base in ["box", "l-shape", "pentagon", "hipped"] {
        for variant in ["-noise", "-cracks"] {
            let name = format!("{base}{variant}");
            let b = model(&name);
            let eps = 1e-9 * b.size;
            for (ci, c) in b.corners.iter().enumerate() {
                assert!(c.from_face_planes, "{name}: corner {ci} not idealised");
                let n = c.skeleton.edges.len();
                for (i, f) in c.faces.iter().enumerate() {
                    let f = f.unwrap();
                    assert!(
                        off_plane(&b, f, c.skeleton.top) <= eps,
                        "{name}: corner {ci} off face {f}'s plane by {}",
                        off_plane(&b, f, c.skeleton.top)
                    );
                    // face i lies between e_i and e_{i+1}: both directions in its plane
                    for e in [c.skeleton.edges[i], c.skeleton.edges[(i + 1) % n]] {
                        assert!(
                            b.faces[f as usize].normal.dot(e).abs() <= 1e-12,
                            "{name}: corner {ci} edge not in face {f}"
                        );
                    }
                }
            }
            for (ei, e) in b.edges.iter().enumerate() {
                let [Some(a), Some(z)] = e.corners else {
                    continue;
                };
                if e.pieces.len() != 1 {
                    continue;
                }
                let line = e.pieces[0].axis;
                let (pa, pz) = (
                    b.corners[a as usize].skeleton.top,
                    b.corners[z as usize].skeleton.top,
                );
                let across = (pz - pa) - line * line.dot(pz - pa);
                assert!(
                    across.length() <= 2.0 * eps,
                    "{name}: edge {ei}'s corners {} apart across its line",
                    across.length()
                );
                for f in e.faces {
                    assert!(
                        b.faces[f as usize].normal.dot(line).abs() <= 1e-12,
                        "{name}: edge {ei} not in face {f}"
                    );
                }
            }
        }
    }
}

#[test]
fn clean_models_keep_their_measured_corners() {
    for name in [
        "box",
        "l-shape",
        "pentagon",
        "hipped",
        "hall",
        "street",
        "pentagon-tjunctions",
        "box-split",
    ] {
        let b = model(name);
        assert!(b.corners.iter().all(|c| !c.from_face_planes), "{name}");
    }
}
