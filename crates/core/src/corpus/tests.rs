//! The checker against hand-built corner solutions: the SPEC's worked example (offset
//! cube corner, built here by hand) must satisfy the generator's expectation for it, and
//! perturbed versions must not.

use glam::{DVec2, DVec3};

use super::*;
use crate::feature::FeatureCollection;
use crate::solution::{Mesh, MeshPiece};
use crate::steplog::{PieceKind, Procedure, Step, StepLog};

const EXPECT: &[u8] = include_bytes!("../../../../tests/cases/corpus/ul-cube-t0.2-d1.expect.json");

fn collection(face: u32) -> FeatureCollection {
    FeatureCollection {
        face,
        s: 1.0,
        left_joint: DVec2::Y,
        right_joint: DVec2::Y,
        vertices: vec![],
        features: vec![],
    }
}

fn step(index: u32, face: u32, procedure: Procedure) -> Step {
    Step {
        index,
        face,
        procedure,
        chosen: vec![face],
        reason: String::new(),
        score: 0.0,
        contraction_length: 0.0,
        limit: None,
        delta_a: 0.0,
        delta_h: 0.0,
        s_before: 1.0,
        s_after: -0.4,
        pieces: vec![],
        after: collection(face),
        allowances: vec![],
    }
}

/// SPEC "first worked example": t = 0.2, d = 1; apex (t, t, t), joints (−d−t, t, t)…
struct Solved {
    log: StepLog,
    mesh: Mesh,
}

fn offset_cube(t: f64, d: f64) -> Solved {
    let positions = vec![
        DVec3::splat(t),
        DVec3::new(-d - t, t, t),
        DVec3::new(t, -d - t, t),
        DVec3::new(t, t, -d - t),
    ];
    let normals = [DVec3::Z, DVec3::X, DVec3::Y];
    let pieces = (0..3)
        .map(|f| MeshPiece {
            kind: PieceKind::FeatureSweep,
            owner_edge: Some(f),
            face: Some(f),
            step: f,
            feature: Some(f),
            normal: normals[f as usize],
            offset: t,
        })
        .collect();
    let mesh = Mesh {
        positions,
        triangles: vec![[1, 2, 0], [2, 3, 0], [3, 1, 0]],
        triangle_piece: vec![0, 1, 2],
        pieces,
    };
    let log = StepLog {
        initial: (0..3).map(collection).collect(),
        steps: (0..3)
            .map(|f| step(f, f, Procedure::FullHorizontal))
            .collect(),
        last: (0..3).map(collection).collect(),
    };
    Solved { log, mesh }
}

fn check(solved: &Solved) -> Vec<String> {
    let e = parse_expectation(EXPECT, "ul-cube-t0.2-d1.expect.json").unwrap();
    check_solved(
        &e,
        &solved.log,
        &solved.mesh,
        &summarise(&solved.log, &solved.mesh),
    )
}

#[test]
fn the_worked_example_meets_the_generated_expectation() {
    assert_eq!(check(&offset_cube(0.2, 1.0)), Vec::<String>::new());
}

#[test]
fn a_moved_apex_is_caught() {
    let mut s = offset_cube(0.2, 1.0);
    s.mesh.positions[0] = DVec3::new(0.2, 0.2, 0.25);
    let r = check(&s);
    assert!(r.iter().any(|m| m.starts_with("no vertex at")), "{r:?}");
    assert!(
        r.iter().any(|m| m.contains("off the expected planes")),
        "{r:?}"
    );
    assert!(r.iter().any(|m| m.starts_with("area")), "{r:?}");
}

#[test]
fn a_terminal_cap_marker_without_cap_geometry_is_accepted() {
    let mut s = offset_cube(0.2, 1.0);
    s.log.steps.push(step(3, 0, Procedure::Cap));
    assert_eq!(check(&s), Vec::<String>::new());
}

#[test]
fn wrong_thickness_an_extra_contraction_and_cap_geometry_are_caught() {
    let mut s = offset_cube(0.1, 1.0);
    s.log.steps.push(step(3, 0, Procedure::HoleClosing));
    s.mesh.pieces[2].kind = PieceKind::Cap;
    let r = check(&s);
    assert!(
        r.iter().any(|m| m.starts_with("contraction steps: 4")),
        "{r:?}"
    );
    assert!(
        r.iter()
            .any(|m| m == "procedure hole_closing must not appear"),
        "{r:?}"
    );
    assert!(r.iter().any(|m| m == "cap pieces: 1, at most 0"), "{r:?}");
    assert!(
        r.iter()
            .any(|m| m.starts_with("cap and hole-closing share")),
        "{r:?}"
    );
    assert!(r.iter().any(|m| m.starts_with("no vertex at")), "{r:?}");
}

#[test]
fn a_missing_triangle_changes_the_counts() {
    let mut s = offset_cube(0.2, 1.0);
    s.mesh.triangles.pop();
    s.mesh.triangle_piece.pop();
    let r = check(&s);
    assert!(r.iter().any(|m| m == "triangles: 2, expected 3"), "{r:?}");
    assert!(r.iter().any(|m| m.starts_with("area")), "{r:?}");
}

#[test]
fn the_pipeline_solves_the_worked_example_to_the_analytic_offset_corner() {
    let config = include_bytes!("../../../../tests/cases/corpus/ul-cube-t0.2-d1.corner.json");
    let e = parse_expectation(EXPECT, "x").unwrap();
    let o = run_case("corpus/ul-cube-t0.2-d1.corner.json", config, &e, None);
    assert_eq!(o.status, Status::Pass, "{o:?}");
}
