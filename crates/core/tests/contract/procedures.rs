#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! The named cases of `tests/cases/contract/`: for each procedure the step log must show it
//! happening. Every expected number is a hand calculation written next to it (cube corner:
//! λ = 90°, so Δs = δa/√2; joint lines at height y lie at x = ∓(a/2 + √2·y)).

use crate::common;

use common::{face_steps, run_case};
use cornerfold::{PieceKind, Procedure, StepLog};

const SQRT2: f64 = std::f64::consts::SQRT_2;

/// The length a potential is limited to at a cube corner: the one whose contraction moves
/// its end vertices by Δs = T along the edges (δa = 2 sin(λ/2)·Δs = √2·T), so that no
/// track of the surface is shorter than T (docs/ALGORITHM.md, "Potentials read in 3d").
fn swept(t: f64) -> f64 {
    SQRT2 * t
}

fn close_to(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

fn first(log: &StepLog) -> &cornerfold::Step {
    &log.steps[0]
}

fn ids(c: &cornerfold::FeatureCollection) -> Vec<u32> {
    c.features.iter().map(|f| f.id).collect()
}

fn len(c: &cornerfold::FeatureCollection, id: u32) -> f64 {
    let k = c.features.iter().position(|f| f.id == id).unwrap();
    (c.vertices[k + 1] - c.vertices[k]).length()
}

// ---- full contraction of a horizontal feature (§8.1, Fig. 8.1) ----

#[test]
fn horizontal_dip() {
    let log = run_case("horizontal_dip");
    let s0 = first(&log);
    assert_eq!(
        (s0.face, s0.procedure, s0.chosen.clone()),
        (0, Procedure::FullHorizontal, vec![2])
    );
    assert!(close_to(s0.delta_a, 0.8));
    // s = 2/sin 45° = 2√2, Δs = 0.8/√2
    assert!(close_to(s0.s_after, 2.0 * SQRT2 - 0.8 / SQRT2));
    // the verticals (1, 3) cancel, the plateaus (0, 4) merge: one feature 4 + 2√2 − 0.8 long
    let m = &log.steps[1];
    assert_eq!(
        (m.procedure, m.chosen.clone()),
        (Procedure::Merge, vec![1, 3, 4])
    );
    assert_eq!(ids(&m.after), vec![0]);
    assert!(close_to(len(&m.after, 0), 4.0 + 2.0 * SQRT2 - 0.8));
}

#[test]
fn horizontal_trough() {
    let log = run_case("horizontal_trough");
    let s0 = first(&log);
    assert_eq!(
        (s0.face, s0.procedure, s0.chosen.clone()),
        (0, Procedure::FullHorizontal, vec![2])
    );
    assert!(close_to(s0.delta_a, 0.6));
    assert_eq!(ids(&s0.after), vec![0, 1, 3, 4]);
    // the walls meet on the medial axis at the bottom's height
    assert!(close_to(s0.after.vertices[2].x, 0.0) && close_to(s0.after.vertices[2].y, 0.4));
    assert_ne!(log.steps[1].procedure, Procedure::Merge);
}

#[test]
fn horizontal_terrace() {
    let log = run_case("horizontal_terrace");
    let s0 = first(&log);
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::FullHorizontal, vec![2])
    );
    assert!(close_to(s0.delta_a, 0.7));
    // the short vertical (0.3) cancels against the tall one (0.7), which keeps 0.4
    let m = &log.steps[1];
    assert_eq!((m.procedure, m.chosen.clone()), (Procedure::Merge, vec![3]));
    assert_eq!(ids(&m.after), vec![0, 1, 4]);
    assert!(close_to(len(&m.after, 1), 0.4));
}

// ---- full contraction of a slanted feature (§8.1, Fig. 8.2) ----

#[test]
fn slanted_v_left() {
    let log = run_case("slanted_v_left");
    let s0 = first(&log);
    assert_eq!(
        (s0.face, s0.procedure, s0.chosen.clone()),
        (0, Procedure::FullSlanted, vec![1])
    );
    // chord from (−0.5, 1) to the right side's line y = 0.5 + x at y = 1: x = 0.5
    assert!(close_to(s0.contraction_length, 1.0) && close_to(s0.delta_a, 1.0));
    // the right side is clipped: from (0, 1) to (0.2, 1.2)
    assert_eq!(ids(&s0.after), vec![0, 2, 3]);
    assert!(close_to(len(&s0.after, 2), 0.2 * SQRT2));
    // the clipped side's piece is a quad, the eliminated side's a triangle
    let tri = s0.pieces.iter().find(|p| p.feature == Some(1)).unwrap();
    assert_eq!(tri.polygon.len(), 3);
}

#[test]
fn slanted_v_right() {
    let log = run_case("slanted_v_right");
    let s0 = first(&log);
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::FullSlanted, vec![2])
    );
    assert!(close_to(s0.delta_a, 1.0));
    assert_eq!(ids(&s0.after), vec![0, 1, 3]);
    assert!(close_to(len(&s0.after, 1), 0.2 * SQRT2));
}

#[test]
fn slanted_v_steep() {
    let log = run_case("slanted_v_steep");
    let s0 = first(&log);
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::FullSlanted, vec![1])
    );
    // chord from (−0.4, 1) to y = 0.6 + x at y = 1: x = 0.4
    assert!(close_to(s0.delta_a, 0.8));
    assert!(close_to(len(&s0.after, 2), 0.5 * SQRT2));
}

// ---- side effect: a neighbour (vertical or slanted) eliminated with the chosen one ----

#[test]
fn side_effect_symmetric_v() {
    let log = run_case("side_effect_symmetric_v");
    let s0 = first(&log);
    // equal scores and heights: the left side by position
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::SideEffect, vec![1])
    );
    assert!(close_to(s0.delta_a, 1.0));
    assert!(s0.reason.contains("eliminated [1, 2]"), "{}", s0.reason);
    assert_eq!(log.steps[1].procedure, Procedure::Merge);
    assert_eq!(ids(&log.steps[1].after), vec![0]);
}

#[test]
fn side_effect_vertical_right() {
    let log = run_case("side_effect_vertical_right");
    let s0 = first(&log);
    // the vertical (x̂ = 0) scores lower: ∫ŷ² = 0.5·(0.25 + 0.5 + 1)/3 ≈ 0.29 < 0.50
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::SideEffect, vec![2])
    );
    // chord from the vertical's top (0, 1) to the slanted side's line at y = 1: x = −0.5
    assert!(close_to(s0.delta_a, 0.5));
    assert!(
        s0.reason.contains("eliminated [1, 2]") || s0.reason.contains("eliminated [2, 1]"),
        "{}",
        s0.reason
    );
}

#[test]
fn side_effect_vertical_left() {
    let log = run_case("side_effect_vertical_left");
    let s0 = first(&log);
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::SideEffect, vec![1])
    );
    assert!(close_to(s0.delta_a, 0.5));
}

// ---- partial contraction and hole closing (§8.1, Fig. 8.3, §9.3.1) ----

/// hole_reach by hand: F = (−0.1, 0.9)→(0.1, 0.3), N = (0.1, 0.3)→(0.9, 0.7). N's chord at
/// y = 0.7 to F's line (x = −0.1 + (0.9 − y)/3) is 0.9 + 1/30 = 14/15 < F's 1.4, so N reaches
/// T first: δa = (√0.8 − T)·(14/15)/√0.8; the chord left is T·(14/15)/√0.8 = the g feature.
fn check_hole_reach(log: &StepLog, f: u32, n: u32, t: f64) {
    let st = face_steps(log, 0);
    assert_eq!(
        (st[0].procedure, st[0].chosen.clone()),
        (Procedure::ReachLimited, vec![f])
    );
    let chord = 14.0 / 15.0;
    let l = 0.8_f64.sqrt();
    assert!(
        close_to(st[0].delta_a, (l - t) * chord / l),
        "{}",
        st[0].delta_a
    );
    assert!(close_to(len(&st[0].after, n), t));
    assert_eq!(
        (st[1].procedure, st[1].chosen.clone()),
        (Procedure::HoleClosing, vec![n])
    );
    assert_eq!(st[1].pieces.len(), 1);
    assert_eq!(st[1].pieces[0].kind, PieceKind::HoleClosing);
    assert_eq!(st[1].pieces[0].polygon.len(), 3);
    let g = st[1]
        .after
        .features
        .iter()
        .find(|x| x.descriptor.generated)
        .unwrap()
        .id;
    // the generated feature (score 0) is contracted in the very next step, fully
    let next = &log.steps[log
        .steps
        .iter()
        .position(|s| std::ptr::eq(s, st[1]))
        .unwrap()
        + 1];
    assert_eq!(
        (next.face, next.procedure, next.chosen.clone()),
        (0, Procedure::FullHorizontal, vec![g])
    );
    assert!(close_to(next.delta_a, t * chord / l), "{}", next.delta_a);
    assert_eq!(next.score, 0.0);
    // then only the joint-adjacent features are brought down to T
    assert!(
        st[3..]
            .iter()
            .all(|s| matches!(s.procedure, Procedure::FinalPartial | Procedure::OfpLimited)),
        "{:?}",
        st.iter().map(|s| s.procedure).collect::<Vec<_>>()
    );
}

#[test]
fn hole_reach() {
    check_hole_reach(&run_case("hole_reach"), 1, 2, 0.01);
}

#[test]
fn hole_reach_mirror() {
    check_hole_reach(&run_case("hole_reach_mirror"), 2, 1, 0.01);
}

#[test]
fn hole_alpha() {
    let log = run_case("hole_alpha");
    let st = face_steps(&log, 0);
    // the bottom (0.1 long) would leave atan(0.1) + atan(1/12) = 10.47° between the walls
    assert_eq!(
        (st[0].procedure, st[0].chosen.clone()),
        (Procedure::PartialToT, vec![2])
    );
    assert!(close_to(st[0].delta_a, 0.1 - 0.01));
    assert!(st[0].reason.contains("10.47"), "{}", st[0].reason);
    // the lower wall (1, top at y = 1) closes the hole across to the right wall at y = 1
    assert_eq!(
        (st[1].procedure, st[1].chosen.clone()),
        (Procedure::HoleClosing, vec![1])
    );
    assert_eq!(st[1].pieces[0].polygon.len(), 4);
    // the chord ends on the right wall at x = 0.005 + 0.05·0.5/0.6; the wall keeps
    // (0.1 − 0.1·0.5/0.6·... ) i.e. the part from y = 1 to y = 1.1: √(0.1² + (0.05/6)²)
    let g = &st[1].after;
    let right_wall = len(g, 3);
    assert!(
        close_to(right_wall, (0.01_f64 + (0.05_f64 / 6.0).powi(2)).sqrt()),
        "{right_wall}"
    );
    // the generated feature is flush with the plateau but active: not merged, contracted next
    // by its length: from U.x = −0.1 + 0.045 to Q.x = 0.005 + 0.05·0.5/0.6
    assert_eq!(
        (st[2].procedure, st[2].chosen.clone()),
        (Procedure::FullHorizontal, vec![21])
    );
    assert!(
        close_to(st[2].delta_a, 0.055 + 0.005 + 0.05 * 0.5 / 0.6),
        "{}",
        st[2].delta_a
    );
    assert_eq!(ids(&st[2].after), vec![0, 3, 4]);
}

// ---- beyond base line length zero (Figs. 7.9–7.12) and the cap ----

/// The plain layers of faces 1 and 2 (a/2 = 2, y = 1): one feature 4 + 2√2 long collapses to
/// the joints' intersection at s = −2y = −2.
fn check_layers_beyond_zero(log: &StepLog) {
    for face in [1, 2] {
        let st = face_steps(log, face);
        assert_eq!(st.len(), 1);
        assert_eq!(st[0].procedure, Procedure::BeyondZero);
        assert!(st[0].s_after < 0.0);
        assert!(close_to(st[0].delta_a, 4.0 + 2.0 * SQRT2));
        assert!(close_to(st[0].s_after, -2.0));
        assert_eq!(st[0].after.vertices.len(), 1);
    }
    let cap = log.steps.last().unwrap();
    assert_eq!(cap.procedure, Procedure::Cap);
}

#[test]
fn beyond_zero_and_cap_in_three_cases() {
    for name in [
        "horizontal_dip",
        "slanted_v_left",
        "side_effect_symmetric_v",
    ] {
        check_layers_beyond_zero(&run_case(name));
    }
}

#[test]
fn final_partial_brings_joint_adjacent_features_to_t() {
    for name in ["slanted_v_left", "slanted_v_right", "slanted_v_steep"] {
        let log = run_case(name);
        let st = face_steps(&log, 0);
        let finals: Vec<_> = st
            .iter()
            .filter(|s| s.procedure == Procedure::FinalPartial)
            .collect();
        assert!(!finals.is_empty(), "{name}");
        for f in &finals {
            let c = &f.after;
            let id = f.chosen[0];
            let k = c.features.iter().position(|x| x.id == id).unwrap();
            assert!(
                k == 0 || k + 1 == c.features.len(),
                "{name}: joint-adjacent"
            );
            assert!(close_to(len(c, id), 0.01), "{name}");
        }
    }
    // slanted_v_left by hand: after the first step a/2 = 2 − 1/2, so the left plateau runs
    // from x = −(1.5 + √2) to 0 at y = 1: it is brought to T by δa = 1.5 + √2 − T. The right
    // plateau (y = 1.2) cannot reach T: the vertex at y = 1 looks right under it to the right
    // joint (an OFP); the plateau is contracted until that OFP is T: then the right joint at
    // y = 1, x = a/2 + √2 (a/2 = s·sin 45°), is T to the right of the vertex.
    let log = run_case("slanted_v_left");
    let st = face_steps(&log, 0);
    assert_eq!(
        (st[1].procedure, st[1].chosen.clone()),
        (Procedure::FinalPartial, vec![0])
    );
    assert!(close_to(st[1].delta_a, 1.5 + SQRT2 - 0.01));
    assert_eq!(
        (st[2].procedure, st[2].chosen.clone()),
        (Procedure::OfpLimited, vec![3])
    );
    let a = &st[2].after;
    let joint_x = a.s * std::f64::consts::FRAC_1_SQRT_2 + SQRT2 * 1.0;
    assert!(
        close_to(joint_x - a.vertices[1].x, swept(0.01)),
        "{}",
        joint_x - a.vertices[1].x
    );
    assert_eq!(st.len(), 3);
}

// ---- like test 21C (§9.3.1) ----

#[test]
fn like_21c() {
    let log = run_case("like_21c");
    let t = 0.05;
    // the slot bottom of face 1 (id 12, 0.05 = T long, walls 5.7° apart) scores lowest but is
    // blocked by α and cannot be partially contracted: skipped for face 0's feature 1
    let s0 = first(&log);
    assert_eq!(s0.face, 0);
    assert!(
        s0.reason
            .contains("skipped lower scores: face 1 feature 12"),
        "{}",
        s0.reason
    );
    check_hole_reach(&log, 1, 2, t);
    // face 0's base line (a/2 = 0.5) goes past zero during the final partial contractions
    assert!(face_steps(&log, 0)
        .iter()
        .any(|s| s.procedure == Procedure::FinalPartial && s.s_after < 0.0 && s.s_before > 0.0));
    // face 1: its slot stays; only its joint-adjacent features move, as far as the OFPs from
    // the slot's bottom corners allow
    assert!(face_steps(&log, 1)
        .iter()
        .all(|s| s.procedure == Procedure::OfpLimited));
    assert_eq!(log.steps.last().unwrap().procedure, Procedure::Cap);
}

// ---- OFP-limited contraction (§8.2) ----

/// A slot of width T: the plateaus are final-partial candidates, limited by the OFPs from the
/// slot's bottom corners to the joints: at height b the left joint is at x = −(a/2 + √2·b),
/// so the left OFP from x_l is x_l + a/2 + √2·b long and may shrink to √2·T (`swept`).
fn check_ofp_slot(name: &str, half: f64, b: f64, x_l: f64, x_r: f64) {
    let log = run_case(name);
    let t = 0.05;
    let st = face_steps(&log, 0);
    let ofp: Vec<_> = st
        .iter()
        .filter(|s| s.procedure == Procedure::OfpLimited)
        .collect();
    assert_eq!(
        ofp.len(),
        2,
        "{name}: {:?}",
        st.iter().map(|s| s.procedure).collect::<Vec<_>>()
    );
    let left = ofp.iter().find(|s| s.chosen == vec![0]).unwrap();
    let right = ofp.iter().find(|s| s.chosen == vec![4]).unwrap();
    assert!(
        close_to(left.delta_a, x_l + half + SQRT2 * b - swept(t)),
        "{name}: {}",
        left.delta_a
    );
    assert!(
        close_to(right.delta_a, half + SQRT2 * b - x_r - swept(t)),
        "{name}: {}",
        right.delta_a
    );
    assert!(left.reason.contains("OFP") && right.reason.contains("OFP"));
    // the slot itself (bottom id 2, already T) is never contracted
    assert!(st.iter().all(|s| !s.chosen.contains(&2)));
}

#[test]
fn ofp_slot() {
    check_ofp_slot("ofp_slot", 2.0, 0.5, -0.04, 0.01);
}

#[test]
fn ofp_slot_deep() {
    check_ofp_slot("ofp_slot_deep", 1.5, 0.2, -0.04, 0.01);
}

#[test]
fn ofp_slot_off_axis() {
    check_ofp_slot("ofp_slot_off_axis", 2.0, 0.6, 0.32, 0.37);
}

// ---- HBP contraction (§8.2, Fig. 8.4) ----

/// An upstand of thickness w: its top (id 2) is the only contractible feature; the HBP through
/// the body (length w) limits it to δa = w − √2·T (`swept`); the vector becomes g (the section of the thin
/// fin is the hole-closing polygon, 4 corners), g is contracted next by T. The chord step
/// is the second half of the HBP contraction (Fig. 8.4), logged as such — not as §8.1's
/// hole closing, although its piece is a hole-closing polygon.
fn check_hbp(name: &str, w: f64, inner_face: u32) {
    let log = run_case(name);
    let st = face_steps(&log, 0);
    assert_eq!(
        (st[0].procedure, st[0].chosen.clone()),
        (Procedure::HbpContraction, vec![2]),
        "{name}"
    );
    assert!(
        close_to(st[0].delta_a, w - swept(0.01)),
        "{name}: {}",
        st[0].delta_a
    );
    assert_eq!(
        (st[1].procedure, st[1].chosen.clone()),
        (Procedure::HbpContraction, vec![inner_face]),
        "{name}"
    );
    assert_eq!(st[1].pieces[0].kind, PieceKind::HoleClosing);
    assert_eq!(st[1].pieces[0].polygon.len(), 4);
    assert_eq!(
        (st[2].procedure, st[2].chosen.clone()),
        (Procedure::FullHorizontal, vec![21]),
        "{name}"
    );
    assert!(close_to(st[2].delta_a, swept(0.01)));
}

#[test]
fn hbp_upstand() {
    check_hbp("hbp_upstand", 0.3, 1);
}

#[test]
fn hbp_upstand_thick() {
    check_hbp("hbp_upstand_thick", 0.5, 1);
}

#[test]
fn hbp_upstand_mirror() {
    check_hbp("hbp_upstand_mirror", 0.3, 3);
}

// ---- ILP contraction with shape extraction (§8.2, Fig. 8.5) ----

/// A pocket under an overhang: the bottom is the only contractible feature; the ILP from the
/// overhang's tip across the pocket's mouth (width w) limits it to δa = w − √2·T; the vector
/// becomes g and the pocket is capped (5 corners); g is contracted next.
fn check_ilp(name: &str, w: f64, bottom: u32, wall: u32) {
    let log = run_case(name);
    let st = face_steps(&log, 0);
    assert_eq!(
        (st[0].procedure, st[0].chosen.clone()),
        (Procedure::IlpShapeExtraction, vec![bottom]),
        "{name}"
    );
    assert!(
        close_to(st[0].delta_a, w - swept(0.01)),
        "{name}: {}",
        st[0].delta_a
    );
    assert_eq!(
        (st[1].procedure, st[1].chosen.clone()),
        (Procedure::IlpShapeExtraction, vec![wall]),
        "{name}"
    );
    assert_eq!(st[1].pieces[0].kind, PieceKind::Capping);
    assert_eq!(st[1].pieces[0].polygon.len(), 5);
    assert_eq!(
        (st[2].procedure, st[2].chosen.clone()),
        (Procedure::FullHorizontal, vec![21]),
        "{name}"
    );
    assert!(close_to(st[2].delta_a, swept(0.01)));
}

#[test]
fn ilp_pocket() {
    check_ilp("ilp_pocket", 0.5, 2, 1);
}

#[test]
fn ilp_pocket_narrow() {
    check_ilp("ilp_pocket_narrow", 0.3, 2, 1);
}

#[test]
fn ilp_pocket_mirror() {
    check_ilp("ilp_pocket_mirror", 0.5, 4, 5);
}

// ---- the parent–child procedure (§8.2, Fig. 8.6) ----

#[test]
fn pc_two_notches() {
    let log = run_case("pc_two_notches");
    let s0 = first(&log);
    // each notch's chord is 0.4: both cuts close by 0.4, the plateau between stays in place
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::ParentChild, vec![2, 4])
    );
    assert!(close_to(s0.delta_a, 0.8));
    assert!(close_to(s0.s_after, 2.0 * SQRT2 - 0.8 / SQRT2));
    assert_eq!(ids(&s0.after), vec![0, 3, 6]);
    let mid = s0.after.features.iter().position(|f| f.id == 3).unwrap();
    assert!(
        close_to(s0.after.vertices[mid].x, -0.8) && close_to(s0.after.vertices[mid + 1].x, 0.8)
    );
    assert_eq!(log.steps[1].procedure, Procedure::Merge);
}

#[test]
fn pc_smaller_child() {
    let log = run_case("pc_smaller_child");
    let s0 = first(&log);
    // the child's chord is 0.2, the parent's 0.4: the parent's notch closes halfway
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::ParentChild, vec![2, 4])
    );
    assert!(close_to(s0.delta_a, 0.4));
    assert_eq!(ids(&s0.after), vec![0, 3, 4, 5, 6]);
    assert!(close_to(len(&s0.after, 4), 0.2_f64.sqrt() / 2.0));
}

#[test]
fn pc_child_right() {
    let log = run_case("pc_child_right");
    let s0 = first(&log);
    assert_eq!(
        (s0.procedure, s0.chosen.clone()),
        (Procedure::ParentChild, vec![4, 2])
    );
    assert!(close_to(s0.delta_a, 0.8));
}

// ---- like test 31H (§9.3.2) ----

#[test]
fn like_31h() {
    let log = run_case("like_31h");
    let t = 0.05;
    check_hole_reach(&log, 1, 2, t);
    let f1 = face_steps(&log, 1);
    // the ILP (mouth 0.5) limits the pocket's bottom to 0.5 − √2·T, then shape extraction
    assert_eq!(
        (f1[0].procedure, f1[0].chosen.clone()),
        (Procedure::IlpShapeExtraction, vec![12])
    );
    assert!(close_to(f1[0].delta_a, 0.5 - swept(t)));
    assert_eq!(f1[1].procedure, Procedure::IlpShapeExtraction);
    assert_eq!(f1[1].pieces[0].kind, PieceKind::Capping);
    // the OFPs of face 2's slot limit its plateaus
    assert!(face_steps(&log, 2)
        .iter()
        .any(|s| s.procedure == Procedure::OfpLimited));
    assert_eq!(log.steps.last().unwrap().procedure, Procedure::Cap);
}

#[test]
#[ignore]
fn dump() {
    let name = std::env::var("CASE").unwrap();
    let log = run_case(&name);
    for s in &log.steps {
        println!(
            "{} f{} {:?} {:?} δa={:.5} s={:.4}->{:.4} | {}",
            s.index, s.face, s.procedure, s.chosen, s.delta_a, s.s_before, s.s_after, s.reason
        );
        println!(
            "    {:?}",
            s.after
                .vertices
                .iter()
                .map(|v| (format!("{:.3}", v.x), format!("{:.3}", v.y)))
                .collect::<Vec<_>>()
        );
    }
}
