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

/// Corner `ci`'s top lies on face `f`'s plane (to 10⁻⁹ × the model's size), and so do its
/// two edges beside it (face i lies between e_i and e_{i+1}).
fn on_face(b: &BuildingSkeleton, name: &str, ci: usize, i: usize, f: u32) {
    let c = &b.corners[ci];
    let off = off_plane(b, f, c.skeleton.top);
    assert!(
        off <= 1e-9 * b.size,
        "{name}: corner {ci} off face {f}'s plane by {off}"
    );
    let n = c.skeleton.edges.len();
    for e in [c.skeleton.edges[i], c.skeleton.edges[(i + 1) % n]] {
        assert!(
            b.faces[f as usize].normal.dot(e).abs() <= 1e-12,
            "{name}: corner {ci}'s edge not in face {f}"
        );
    }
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
                for (i, f) in c.faces.iter().enumerate() {
                    on_face(&b, &name, ci, i, f.unwrap());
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

/// A box whose roof eave has a vertex `kink` metres out of line halfway, toward the outside.
fn kinked_eave_box(kink: f64) -> cornerfold::BuildingSkeleton {
    let obj = format!(
        "\
v 0 0 0\nv 10 0 0\nv 10 6 0\nv 0 6 0\n\
v 0 0 4\nv 10 0 4\nv 10 6 4\nv 0 6 4\n\
v 5 {} 4\n\
f 1 2 9\nf 2 6 9\nf 1 9 5\n\
f 5 9 8\nf 9 6 7\nf 9 7 8\n\
f 3 4 8\nf 3 8 7\n\
f 4 1 5\nf 4 5 8\n\
f 2 3 7\nf 2 7 6\n\
f 1 4 3\nf 1 3 2\n",
        -kink
    );
    let b = extract(
        &read_obj(obj.as_bytes(), "kinked-eave.obj", Unit::M).unwrap(),
        &ExtractOptions::default(),
    )
    .unwrap();
    assert_eq!(b.corners.len(), 8);
    b
}

/// The eave of `kinked_eave_box(kink)`: the edge between two planar faces whose measured
/// line passes near the kinked vertex.
fn kinked_eave(b: &cornerfold::BuildingSkeleton, kink: f64) -> usize {
    let at = DVec3::new(5.0, -kink, 4.0);
    b.edges
        .iter()
        .position(|e| {
            e.faces.iter().all(|&f| b.faces[f as usize].planar) && {
                let (s, t) = (e.start, e.end);
                let d = (t - s).normalize();
                let r = at - s;
                (r - d * d.dot(r)).length() < 2.0 * kink + 0.01
            }
        })
        .expect("the eave")
}

/// The kink 8 mm out of line: beyond the extraction's collinearity (three weld tolerances,
/// 3.7 mm on this box), so the eave is read as two pieces, but within ten weld tolerances
/// of the planes' line. Its wall and roof are still planar faces, and two planes meet in
/// one line, so the eave is one straight piece of the idealised building, on both faces'
/// planes (docs/ALGORITHM.md §11).
#[test]
fn a_kinked_edge_between_two_planar_faces_is_their_planes_line() {
    let b = kinked_eave_box(0.008);
    assert!(
        3.0 * b.tolerance < 0.008 && 0.008 < 10.0 * b.tolerance,
        "{}",
        b.tolerance
    );
    let ei = kinked_eave(&b, 0.008);
    let e = &b.edges[ei];
    assert_eq!(e.pieces.len(), 1, "edge {ei}: {:?}", e.pieces);
    let p = &e.pieces[0];
    for f in e.faces {
        let face = &b.faces[f as usize];
        assert!(
            face.normal.dot(p.axis).abs() <= 1e-12,
            "edge {ei} not in face {f}"
        );
        assert!(
            off_plane(&b, f, p.pivot) <= 1e-9 * b.size,
            "edge {ei}'s pivot off face {f}'s plane by {}",
            off_plane(&b, f, p.pivot)
        );
    }
}

/// The kink 5 cm out of line, farther from the planes' line than ten weld tolerances: the
/// bend is the model's, not noise, and the eave keeps its measured pieces.
#[test]
fn a_kink_beyond_ten_weld_tolerances_stays_in_the_edge() {
    let b = kinked_eave_box(0.05);
    assert!(0.05 > 10.0 * b.tolerance, "{}", b.tolerance);
    let ei = kinked_eave(&b, 0.05);
    assert_eq!(
        b.edges[ei].pieces.len(),
        2,
        "edge {ei}: {:?}",
        b.edges[ei].pieces
    );
}

/// A U-shaped block 10 × 8 × 4 m whose two arms' front walls lie on y = 0, the right arm's
/// front moved to y = `at_7` at x = 7 and `at_10` at x = 10 (noise when a few 10⁻⁴ m, a
/// façade step when centimetres): two faces of the model that the recess between the arms
/// keeps apart.
fn u_block(at_7: f64, at_10: f64) -> BuildingSkeleton {
    let plan = [
        (0.0, 0.0),
        (3.0, 0.0),
        (3.0, 4.0),
        (7.0, 4.0),
        (7.0, at_7),
        (10.0, at_10),
        (10.0, 8.0),
        (0.0, 8.0),
    ];
    let mut obj = String::new();
    for z in [0.0, 4.0] {
        for (x, y) in plan {
            obj += &format!("v {x} {y} {z}\n");
        }
    }
    // Walls (counter-clockwise plan, outward), ground and roof as the three rectangles
    // of the U (the back one fanned from its far corner through the recess's vertices).
    for i in 0..8 {
        let j = (i + 1) % 8;
        obj += &format!("f {} {} {} {}\n", i + 1, j + 1, j + 9, i + 9);
    }
    for (base, flip) in [(0, true), (8, false)] {
        for t in [
            [0, 1, 2],
            [0, 2, 7],
            [4, 5, 6],
            [4, 6, 3],
            [7, 2, 3],
            [7, 3, 6],
        ] {
            let [a, b, c] = t.map(|k| k + base + 1);
            obj += &if flip {
                format!("f {a} {c} {b}\n")
            } else {
                format!("f {a} {b} {c}\n")
            };
        }
    }
    extract(
        &read_obj(obj.as_bytes(), "u-block.obj", Unit::M).unwrap(),
        &ExtractOptions::default(),
    )
    .unwrap()
}

/// The planes of the two arms' front walls (normal −y, near y = 0).
fn arm_fronts(b: &BuildingSkeleton) -> Vec<(DVec3, f64)> {
    let fronts: Vec<(DVec3, f64)> = b
        .faces
        .iter()
        .filter(|f| f.normal.y < -0.99 && f.offset.abs() < 0.5)
        .map(|f| (f.normal, f.offset))
        .collect();
    assert_eq!(fronts.len(), 2, "{:?}", b.faces);
    fronts
}

/// Two faces of the model a few 10⁻⁴ m and 10⁻⁴ rad apart — the arms' fronts measured
/// separately, as two strips of one Rotterdam party wall were — lie in one plane to the
/// input's precision (the weld tolerance): they are one plane of the idealised building,
/// fitted over both (docs/ALGORITHM.md §11, "Faces of one plane").
#[test]
fn two_faces_of_one_plane_to_the_inputs_precision_share_it() {
    let b = u_block(4e-4, 7e-4);
    assert!(7e-4 < b.tolerance, "{}", b.tolerance);
    let [(na, da), (nb, db)] = arm_fronts(&b)[..] else {
        unreachable!()
    };
    assert!(na.distance(nb) <= 1e-12, "{na} {nb}");
    assert!((da - db).abs() <= 1e-12 * b.size, "{da} {db}");
    // The shared plane passes between the two walls as measured.
    assert!(da.abs() < 7e-4 && na.y < -0.999_999, "{na} {da}");
}

/// A façade step of 2 cm (far above the weld tolerance) is the model's: the two fronts
/// keep their own planes.
#[test]
fn two_parallel_faces_a_step_apart_keep_their_planes() {
    let b = u_block(0.02, 0.02);
    assert!(0.02 > 10.0 * b.tolerance, "{}", b.tolerance);
    let [(_, da), (_, db)] = arm_fronts(&b)[..] else {
        unreachable!()
    };
    assert!((da - db).abs() > 0.019, "{da} {db}");
}

/// A corner with a curved face (the hall's vault) has no point of planes, but its planar
/// faces (the gables, the walls, the floor) are planes of the building all the same: on the
/// noisy and cracked halls its top lies on each of them and each edge beside one lies in
/// it, so the sweeps along the vault's springings run in the walls' planes
/// (docs/ALGORITHM.md §11, "A corner beside a curved face").
#[test]
fn a_corner_beside_a_curved_face_lies_on_its_planar_faces() {
    for name in ["hall-noise", "hall-cracks"] {
        let b = model(name);
        let mut beside = 0;
        for (ci, c) in b.corners.iter().enumerate() {
            let faces: Vec<u32> = c.faces.iter().map(|f| f.unwrap()).collect();
            if faces.iter().all(|&f| b.faces[f as usize].planar) {
                continue;
            }
            beside += 1;
            assert!(c.from_face_planes, "{name}: corner {ci} not idealised");
            for (i, &f) in faces.iter().enumerate() {
                if b.faces[f as usize].planar {
                    on_face(&b, name, ci, i, f);
                }
            }
        }
        assert!(beside >= 4, "{name}: {beside} corners beside the vault");
    }
}

/// A straight edge between a planar face and a curved one (the hall's wall foot, where the
/// vault-and-walls face meets the floor) is one line for both its corners: each reads the
/// curved face as its facet along that edge (the plane of its triangles with a side on
/// it), so on the noisy and cracked halls the two corners' directions along the edge are
/// opposite to rounding (each read the face from its own fitted directions before, 10⁻⁴
/// rad apart) and the edge's strip between their sections is planar
/// (docs/ALGORITHM.md §11, "A corner beside a curved face").
#[test]
fn both_corners_of_a_straight_edge_beside_a_curved_face_see_one_line() {
    for name in ["hall-noise", "hall-cracks"] {
        let b = model(name);
        let mut checked = 0;
        for (ei, e) in b.edges.iter().enumerate() {
            let [Some(a), Some(z)] = e.corners else {
                continue;
            };
            let planar = e.faces.map(|f| b.faces[f as usize].planar);
            if e.pieces.len() != 1 || planar[0] == planar[1] {
                continue;
            }
            let dir = |c: u32| {
                let c = &b.corners[c as usize];
                let k = c.edges.iter().position(|&x| x == ei as u32).unwrap();
                c.skeleton.edges[k]
            };
            let (da, dz) = (dir(a), dir(z));
            assert!(
                (da + dz).length() <= 1e-12,
                "{name}: edge {ei}: {da} and {dz} are not one line"
            );
            checked += 1;
        }
        assert_eq!(checked, 2, "{name}: the two wall feet");
    }
}
