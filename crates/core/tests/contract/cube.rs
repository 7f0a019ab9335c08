//! The SPEC's first worked example, end to end through the contraction: cube corner, a
//! uniform layer of thickness t on every edge. Expected values by hand (SPEC): each face's
//! feature has length √2·(s + 2t); one full contraction per face sweeps a triangle to the
//! apex (t, t, t) at s = −2t.

use crate::common;

use cornerfold::{contract, Params, PieceKind, Procedure};
use glam::DVec3;

#[test]
fn cube_layer_contracts_each_face_once_to_the_apex() {
    let (d, t) = (2.0, 0.3);
    let (k, cs) = common::cube_layer(d, t);
    let p = Params::default();
    let log = contract(&k, &cs, &p).unwrap();
    common::check_log(&k, &log, &p);
    let procs: Vec<_> = log.steps.iter().map(|s| s.procedure).collect();
    assert_eq!(
        procs,
        vec![
            Procedure::BeyondZero,
            Procedure::BeyondZero,
            Procedure::BeyondZero,
            Procedure::Cap
        ]
    );
    let apex = DVec3::new(t, t, t);
    let sqrt2 = 2.0_f64.sqrt();
    for (i, st) in log.steps.iter().take(3).enumerate() {
        // exact ties (the three faces are congruent) go in face order
        assert_eq!(st.face as usize, i);
        assert!(
            (st.delta_a - sqrt2 * (d + 2.0 * t)).abs() < 1e-12,
            "{}",
            st.delta_a
        );
        assert!((st.s_after + 2.0 * t).abs() < 1e-12, "{}", st.s_after);
        // ∂h: d·cos 45° to the top, then the joints' intersection runs from the top to the apex
        assert!(
            (st.delta_h - (d / sqrt2 + 3.0_f64.sqrt() * t)).abs() < 1e-12,
            "{}",
            st.delta_h
        );
        assert_eq!(st.pieces.len(), 1);
        let pc = &st.pieces[0];
        assert_eq!(pc.kind, PieceKind::FeatureSweep);
        assert_eq!(pc.polygon.len(), 3, "the feature collapses: a triangle");
        let f = k.face_frame(i);
        let pts: Vec<DVec3> = pc.polygon.iter().map(|q| f.point(q.s, q.p)).collect();
        assert!((pts[2] - apex).length() < 1e-12, "{}", pts[2]);
        assert_eq!(st.after.vertices.len(), 1);
        assert!(st.after.features.is_empty());
    }
    // face 0 (z = 0, normal +z): the triangle from (−d−t, t, t) and (t, −d−t, t) to the apex
    let f0 = k.face_frame(0);
    let pts: Vec<DVec3> = log.steps[0].pieces[0]
        .polygon
        .iter()
        .map(|q| f0.point(q.s, q.p))
        .collect();
    assert!((pts[0] - DVec3::new(-d - t, t, t)).length() < 1e-12);
    assert!((pts[1] - DVec3::new(t, -d - t, t)).length() < 1e-12);
    // counter-clockwise seen from outside (+z)
    assert!((pts[1] - pts[0]).cross(pts[2] - pts[0]).z > 0.0);
}

#[test]
fn bad_collections_are_named() {
    let (k, mut cs) = common::cube_layer(2.0, 0.3);
    cs[1].vertices[0].x += 0.5;
    let e = contract(&k, &cs, &Params::default()).unwrap_err();
    assert!(e.to_string().contains("face 1"), "{e}");
    let (k, mut cs) = common::cube_layer(2.0, 0.3);
    cs[2].vertices[1].y = f64::NAN;
    assert!(contract(&k, &cs, &Params::default()).is_err());
    let (k, cs) = common::cube_layer(2.0, 0.3);
    assert!(contract(&k, &cs[..2], &Params::default()).is_err());
}

#[test]
fn unsolvable_errors_name_face_feature_and_rule() {
    use cornerfold::ContractError;
    let (k, mut cs) = common::cube_layer(2.0, 0.3);
    cs[1].vertices[0].x += 0.5;
    match contract(&k, &cs, &Params::default()) {
        Err(ContractError::Unsolvable {
            face,
            feature,
            rule,
            message,
        }) => {
            assert_eq!((face, feature), (1, Some(10)));
            assert!(rule.contains("§7"), "{rule}");
            assert!(message.contains("left joint"), "{message}");
        }
        other => panic!("{other:?}"),
    }
    // joint directions that are not the skeleton's
    let (k, mut cs) = common::cube_layer(2.0, 0.3);
    cs[2].right_joint = glam::DVec2::Y;
    assert!(matches!(
        contract(&k, &cs, &Params::default()),
        Err(ContractError::Unsolvable { face: 2, .. })
    ));
    // thresholds out of range
    let (k, cs) = common::cube_layer(2.0, 0.3);
    let p = Params {
        t: 0.0,
        ..Params::default()
    };
    assert!(
        matches!(contract(&k, &cs, &p), Err(ContractError::Unsolvable { ref rule, .. }) if rule == "parameters")
    );
    let p = Params {
        alpha_deg: f64::NAN,
        ..Params::default()
    };
    assert!(contract(&k, &cs, &p).is_err());
}

#[test]
fn step_log_round_trips_through_json() {
    let (k, cs) = common::cube_layer(2.0, 0.3);
    let log = contract(&k, &cs, &Params::default()).unwrap();
    let text = serde_json::to_string(&log).unwrap();
    let back: cornerfold::StepLog = serde_json::from_str(&text).unwrap();
    assert_eq!(back, log);
}

#[test]
fn analysis_of_the_cube_layer() {
    // one feature from joint to joint: contraction length √2·(d + 2t), its own reach, no potential
    let (d, t) = (2.0, 0.3);
    let (k, cs) = common::cube_layer(d, t);
    let a = cornerfold::analyse(&k, &cs[0], cornerfold::ScoreField::XPlusYSquared);
    assert_eq!(a.features.len(), 1);
    let l = a.features[0].contraction_length.unwrap();
    assert!((l - 2.0_f64.sqrt() * (d + 2.0 * t)).abs() < 1e-12);
    assert_eq!(a.features[0].reach, vec![0]);
    assert!(a.potentials.is_empty());
}
