//! The ground corner of a box (corpus/mix-box-bottom-*.corner.json and the box
//! model's corners 0, 2, 4, 6): the insulated wall corner on the vertical edge meets the
//! plinth on both ground edges. Beyond base line length zero the wall faces' end features
//! used to run past the joints' intersection point and overlap each other in the bottom
//! plane. Every expected value below comes from the library details by hand:
//! - the under-slab insulation is 0.12 thick: the bottom plane is z = −0.12;
//! - the wall corner's envelope near the corner is x = 0.21 and y = 0.21 with a bevel from
//!   (0.21, 0.18) to (0.18, 0.21): the plane x + y = 0.39;
//! - the corner skeleton is the cube corner at the origin with edges +z, −y, −x: the faces
//!   are the walls x = 0 (face 0) and y = 0 (face 2) and the underside z = 0 (face 1); the
//!   bisector planes of the edges are x = y (edge 0), x + z = 0 (edge 1), y + z = 0 (edge 2).

use cornerfold::{parse_corner_config, solve_config, PieceKind};
use glam::DVec3;

fn box_bottom() -> cornerfold::Solved {
    let path = format!(
        "{}/../../tests/cases/corpus/mix-box-bottom-eave.corner.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let bytes = std::fs::read(&path).unwrap();
    let config = parse_corner_config(&bytes, &path).unwrap();
    solve_config(&config, &path).unwrap()
}

#[test]
fn box_bottom_corner_passes_the_validator() {
    let solved = box_bottom();
    assert!(solved.report.ok(), "{:#?}", solved.report.failures);
}

#[test]
fn every_face_stays_between_its_bisector_planes() {
    // §7.3, Figs. 7.9–7.12: a face's collection lives between its joints, so its swept
    // pieces lie on its side of both edges' bisector planes (the old fold: face 0's bottom
    // strip reached (0.12, 0.18, −0.12), across x = y into face 2's half)
    let solved = box_bottom();
    let m = &solved.mesh;
    let sides: [&dyn Fn(DVec3) -> f64; 3] = [
        &|p| (p.x - p.y).min(p.x + p.z),
        &|p| (-p.x - p.z).min(-p.y - p.z),
        &|p| (p.y - p.x).min(p.y + p.z),
    ];
    for (t, tri) in m.triangles.iter().enumerate() {
        let piece = &m.pieces[m.triangle_piece[t] as usize];
        let (PieceKind::FeatureSweep, Some(face)) = (piece.kind, piece.face) else {
            continue;
        };
        for &i in tri {
            let p = m.positions[i as usize];
            assert!(
                sides[face as usize](p) >= -1e-9,
                "triangle {t} of face {face} has {p} outside the face"
            );
        }
    }
}

#[test]
fn wall_corner_reaches_the_bottom_plane_and_the_cap_extends_the_features() {
    let solved = box_bottom();
    let m = &solved.mesh;
    // nothing below the under-slab insulation, nothing outside the corner's envelope
    for p in &m.positions {
        assert!(
            p.z >= -0.12 - 1e-9
                && p.x <= 0.21 + 1e-9
                && p.y <= 0.21 + 1e-9
                && p.x + p.y <= 0.39 + 1e-9,
            "{p}"
        );
    }
    // the column's faces x = 0.21 and y = 0.21 are contracted fully: they reach the bottom
    // plane where the bevel starts; there the walls' last sections (y = 0.18 in face 0,
    // x = 0.18 in face 2) end, and their bottom strips meet on edge 0's bisector plane x = y
    for q in [
        DVec3::new(0.21, 0.18, -0.12),
        DVec3::new(0.18, 0.21, -0.12),
        DVec3::new(0.18, 0.18, -0.12),
    ] {
        assert!(
            m.positions.iter().any(|p| (*p - q).length() < 1e-9),
            "missing {q}"
        );
    }
    // Fig. 9.28: the cap is the features extended: the bevel down to the bottom plane and
    // the bottom plane under the bevel — each cap triangle lies in one of the two planes
    let mut caps = 0;
    for (t, tri) in m.triangles.iter().enumerate() {
        if m.pieces[m.triangle_piece[t] as usize].kind != PieceKind::Cap {
            continue;
        }
        caps += 1;
        let pts = tri.map(|i| m.positions[i as usize]);
        let in_bottom = pts.iter().all(|p| (p.z + 0.12).abs() < 1e-6);
        let in_bevel = pts.iter().all(|p| (p.x + p.y - 0.39).abs() < 1e-6);
        assert!(
            in_bottom || in_bevel,
            "cap triangle {t} {pts:?} in neither plane"
        );
    }
    assert!(caps > 0);
    assert!(
        solved.report.faithfulness.cap_area_share < 1e-3,
        "{}",
        solved.report.faithfulness.cap_area_share
    );
}
