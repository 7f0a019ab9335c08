#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! corpus/lib-plinth-tri-th030: the plinth on a trihedral corner whose edge 0
//! has θ = 30°. The θ-instance's corner between the under-slab insulation (0.12 over
//! axis 1) and the plinth insulation (0.14 outside axis 2) is 30° in the detail frame, but it
//! lies beyond edge 0's bisector, so it is projected along e_0 onto face 2's segment plane
//! (λ_2 ≈ 131°), which stretches horizontal distances by 1/cos(λ_2/2) and makes it
//! sharper than α = 20°. The composition's §5.3 repair (compose/repair.rs) chamfers it.
//!
//! Hand calculation (detail frame, θ = 30°, axis 2 along (cos θ, −sin θ)):
//! - the corner C: y = 0.12 and distance 0.14 from axis 2 → x_C = −(0.14 + 0.12·cos θ)/sin θ;
//! - edge 0's bisector ray (−cos 15°, sin 15°) crosses y = 0.12 at x_X = −0.12/tan 15°;
//! - the piece X→C (length |x_C − x_X| along axis 1) rises from 0.12 to 0.14 over axis 2,
//!   over a run of |x_C − x_X|·cos θ along axis 2; in face 2 that run is stretched by
//!   1/cos(λ_2/2) (the projection along e_0), so the angle at C becomes
//!   φ = atan(0.02·cos(λ_2/2) / (|x_C − x_X|·cos θ)) ≈ 13.43° < α;
//! - the chamfer (Fig. 5.6 right) cuts T/(2 sin(φ/2)) off both neighbours, is T long and
//!   makes 90° + φ/2 with both.

use cornerfold::{compose_config, parse_corner_config, solve_config};
use glam::DVec2;

const CASE: &str = "corpus/lib-plinth-tri-th030.corner.json";
const T: f64 = 0.01; // the case's params are the defaults: T = 0.01 m, α = 20°
const ALPHA: f64 = 20.0;

fn config() -> (cornerfold::CornerConfig, String) {
    let path = format!("{}/../../tests/cases/{CASE}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    (parse_corner_config(&bytes, &path).unwrap(), path)
}

fn angle_deg(a: DVec2, v: DVec2, b: DVec2) -> f64 {
    let (p, q) = (a - v, b - v);
    (p.x * q.y - p.y * q.x).abs().atan2(p.dot(q)).to_degrees()
}

/// φ, the 30° corner's angle in face 2's segment plane, from the detail and the skeleton.
fn hand_phi(lambda2: f64) -> (f64, f64) {
    let theta = 30f64.to_radians();
    let x_c = -(0.14 + 0.12 * theta.cos()) / theta.sin();
    let x_x = -0.12 / 15f64.to_radians().tan();
    let run = (x_c - x_x).abs() * theta.cos() / (lambda2 / 2.0).cos();
    let phi = (0.02f64).atan2(run);
    (phi, (0.02f64).hypot(run))
}

#[test]
fn the_oblique_30_degree_corner_is_chamfered_in_face_2() {
    let (config, path) = config();
    let c = compose_config(&config, &path).unwrap();
    assert!((c.theta_deg[0] - 30.0).abs() < 1e-6, "{:?}", c.theta_deg);
    let e = &c.skeleton.edges;
    let lambda2 = e[2].normalize().dot(e[0].normalize()).acos();
    let (phi, piece) = hand_phi(lambda2);
    assert!(
        (phi.to_degrees() - 13.43).abs() < 0.01,
        "φ = {}°",
        phi.to_degrees()
    );
    // faces 0 and 1 need no repair: four features each (=, the drip <, =, the jC end)
    assert_eq!(c.collections[0].features.len(), 4);
    assert_eq!(c.collections[1].features.len(), 4);
    // face 2: the chamfer is inserted before the jC end feature, which keeps its line
    let f2 = &c.collections[2];
    assert_eq!(f2.features.len(), 5);
    let v = &f2.vertices;
    let m = v.len();
    let (a, b, cc, j) = (v[m - 4], v[m - 3], v[m - 2], v[m - 1]);
    let cut = T / (2.0 * (phi / 2.0).sin());
    assert!(
        ((cc - b).length() - T).abs() < 1e-9,
        "chamfer {}",
        (cc - b).length()
    );
    assert!(
        ((j - cc).length() - (piece - cut)).abs() < 1e-9,
        "jC end {} vs {}",
        (j - cc).length(),
        piece - cut
    );
    let blunt = 90.0 + phi.to_degrees() / 2.0;
    assert!(
        (angle_deg(a, b, cc) - blunt).abs() < 1e-6,
        "{} vs {blunt}",
        angle_deg(a, b, cc)
    );
    assert!(
        (angle_deg(b, cc, j) - blunt).abs() < 1e-6,
        "{} vs {blunt}",
        angle_deg(b, cc, j)
    );
    // the plinth insulation (0.14) and the under-slab piece ending at the joint (0.12)
    assert!(
        (b.y - 0.14).abs() < 1e-9 && (a.y - 0.14).abs() < 1e-9,
        "{a} {b}"
    );
    assert!((j.y - 0.12).abs() < 1e-9, "{j}");
    let (chamfer, end) = (&f2.features[3], &f2.features[4]);
    assert_eq!(chamfer.source, None);
    assert_eq!(chamfer.owner_edge, 0);
    assert!(end.descriptor.joint_continuity && end.owner_edge == 0);
    assert_eq!(
        end.source.map(|s| s.segment),
        Some(0),
        "the under-slab segment continues from face 0"
    );
    // the joint point is the one the bisector crossing gives: on face 2's right joint
    // line, shared with face 0's left joint along the seam (unchanged by the repair)
    let lj0 = c.collections[0].vertices[0];
    assert!(
        (j.y - lj0.y).abs() < 1e-9,
        "both faces' joint points are at the crossing's height 0.12"
    );
}

#[test]
fn the_corner_solution_is_buildable() {
    let (config, path) = config();
    let solved = solve_config(&config, &path).unwrap();
    let b = solved.report.buildability.as_ref().unwrap();
    assert!(b.violations.is_empty(), "{:#?}", b.violations);
    assert!(b.min_angle_deg.unwrap() >= ALPHA, "{:?}", b.min_angle_deg);
    assert!(
        b.min_feature_length.unwrap() >= T * (1.0 - 1e-9),
        "{:?}",
        b.min_feature_length
    );
}
