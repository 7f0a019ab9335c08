//! Hand-made step logs for the solution and validator tests (independent of the
//! contraction engine): the SPEC's first worked example, built from the frames alone.
#![allow(dead_code)]

use cornerfold::{
    CornerSkeleton, Descriptor, FacePoint, Feature, FeatureCollection, FeatureOrientation,
    PieceKind, Procedure, Step, StepLog, SweptPiece,
};
use glam::{DVec2, DVec3};

pub fn cube() -> CornerSkeleton {
    CornerSkeleton {
        top: DVec3::ZERO,
        edges: vec![-DVec3::X, -DVec3::Y, -DVec3::Z],
        scales: Vec::new(),
    }
}

/// The point at height `y` on face `face`'s left (or right) joint line at `s`.
pub fn joint_point(k: &CornerSkeleton, face: usize, right: bool, s: f64, y: f64) -> DVec2 {
    let n = k.n();
    let a = k.face_frame(face).half_base(s);
    let edge = if right { (face + 1) % n } else { face };
    let dir = k.joint_direction(face, edge);
    let base = DVec2::new(if right { a } else { -a }, 0.0);
    base + dir * (y / dir.y)
}

fn horizontal(id: u32, owner: u32) -> Feature {
    Feature {
        id,
        descriptor: Descriptor {
            orientation: FeatureOrientation::Horizontal,
            joint_continuity: true,
            fixed_shape: None,
            parent: None,
            child: None,
            generated: false,
            active: false,
        },
        owner_edge: owner,
        source: None,
    }
}

/// SPEC "The first worked example": cube corner, uniform layer `t` on every edge,
/// collections at s = d, one full contraction per face to the apex at s = −2t.
pub fn worked_example(d: f64, t: f64) -> (CornerSkeleton, StepLog) {
    let k = cube();
    let mut initial = Vec::new();
    let mut steps = Vec::new();
    for face in 0..3usize {
        let (l, r) = (
            joint_point(&k, face, false, d, t),
            joint_point(&k, face, true, d, t),
        );
        let feature = horizontal(face as u32, face as u32);
        let c = FeatureCollection {
            face: face as u32,
            s: d,
            left_joint: k.joint_direction(face, face),
            right_joint: k.joint_direction(face, (face + 1) % 3),
            vertices: vec![l, r],
            features: vec![feature],
        };
        let s_end = -2.0 * t;
        let apex = joint_point(&k, face, false, s_end, t);
        let after = FeatureCollection {
            s: s_end,
            vertices: vec![apex],
            features: vec![],
            ..c.clone()
        };
        let delta_a = (r - l).length();
        steps.push(Step {
            index: face as u32,
            face: face as u32,
            procedure: Procedure::BeyondZero,
            chosen: vec![face as u32],
            reason: "hand-made: full contraction beyond base line length zero".into(),
            score: 0.0,
            contraction_length: delta_a,
            limit: None,
            delta_a,
            delta_h: 0.0,
            s_before: d,
            s_after: s_end,
            pieces: vec![SweptPiece {
                kind: PieceKind::FeatureSweep,
                face: face as u32,
                feature: Some(face as u32),
                owner_edge: Some(face as u32),
                polygon: vec![
                    FacePoint { s: d, p: l },
                    FacePoint { s: d, p: r },
                    FacePoint { s: s_end, p: apex },
                ],
            }],
            after: after.clone(),
            allowances: vec![],
            beyond_zero_of: Some(Procedure::FullHorizontal),
            cap: None,
        });
        initial.push(c);
    }
    let last = steps.iter().map(|s| s.after.clone()).collect();
    (
        k,
        StepLog {
            initial,
            steps,
            last,
        },
    )
}

/// The worked example stopped early: face `i` contracts only from s = d to `s_end[i]`
/// (a trapezoid each, different per face so the seams get T-junctions), then a `Cap`
/// step without pieces: the solution must close the opening itself.
pub fn partial_cube(d: f64, t: f64, s_end: [f64; 3]) -> (CornerSkeleton, StepLog) {
    let (k, mut log) = worked_example(d, t);
    for (face, &s1) in s_end.iter().enumerate() {
        let (l0, r0) = (
            joint_point(&k, face, false, d, t),
            joint_point(&k, face, true, d, t),
        );
        let (l1, r1) = (
            joint_point(&k, face, false, s1, t),
            joint_point(&k, face, true, s1, t),
        );
        let step = &mut log.steps[face];
        step.procedure = Procedure::FullHorizontal;
        step.s_after = s1;
        step.pieces[0].polygon = vec![
            FacePoint { s: d, p: l0 },
            FacePoint { s: d, p: r0 },
            FacePoint { s: s1, p: r1 },
            FacePoint { s: s1, p: l1 },
        ];
        step.after = FeatureCollection {
            s: s1,
            vertices: vec![l1, r1],
            features: log.initial[face].features.clone(),
            ..log.initial[face].clone()
        };
    }
    log.last = log.steps.iter().map(|s| s.after.clone()).collect();
    let mut cap = log.steps[2].clone();
    cap.index = 3;
    cap.procedure = Procedure::Cap;
    cap.pieces.clear();
    log.steps.push(cap);
    (k, log)
}
