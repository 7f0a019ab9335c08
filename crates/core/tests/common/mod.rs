#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Shared helpers of the contraction tests: hand-made collections built from a skeleton
//! (first vertex on the left joint line, last on the right one) and the invariant checks
//! every step log must pass.
#![allow(dead_code)]

use cornerfold::{
    CornerSkeleton, Descriptor, Feature, FeatureCollection, FeatureOrientation, Params, PieceKind,
    Procedure, StepLog,
};
use glam::{DVec2, DVec3};

pub fn cube() -> CornerSkeleton {
    CornerSkeleton {
        top: DVec3::ZERO,
        edges: vec![-DVec3::X, -DVec3::Y, -DVec3::Z],
        scales: Vec::new(),
    }
}

/// Point on face `face`'s left (`right = false`) or right joint line at height `y`.
pub fn on_joint(k: &CornerSkeleton, face: usize, s: f64, right: bool, y: f64) -> DVec2 {
    let n = k.n();
    let h = k.face_frame(face).half_base(s);
    if right {
        let d = k.joint_direction(face, (face + 1) % n);
        DVec2::new(h, 0.0) + d * (y / d.y)
    } else {
        let d = k.joint_direction(face, face);
        DVec2::new(-h, 0.0) + d * (y / d.y)
    }
}

/// A collection of face `face` at `s`: `inner` are the inner vertices; the first vertex is on
/// the left joint at height `y_left`, the last on the right joint at `y_right`. Ids start at
/// `first_id`; owners: left half edge `face`, right half edge `face+1`.
pub fn collection(
    k: &CornerSkeleton,
    face: usize,
    s: f64,
    y_left: f64,
    inner: &[(f64, f64)],
    y_right: f64,
    first_id: u32,
) -> FeatureCollection {
    let n = k.n();
    let mut vertices = vec![on_joint(k, face, s, false, y_left)];
    vertices.extend(inner.iter().map(|&(x, y)| DVec2::new(x, y)));
    vertices.push(on_joint(k, face, s, true, y_right));
    let m = vertices.len() - 1;
    let features = (0..m)
        .map(|i| {
            let d = vertices[i + 1] - vertices[i];
            let orientation = if d.y.abs() < 1e-12 {
                FeatureOrientation::Horizontal
            } else if d.x.abs() < 1e-12 {
                FeatureOrientation::Vertical
            } else {
                FeatureOrientation::Slanted
            };
            Feature {
                id: first_id + i as u32,
                descriptor: Descriptor {
                    orientation,
                    joint_continuity: i == 0 || i + 1 == m,
                    fixed_shape: None,
                    parent: None,
                    child: None,
                    generated: false,
                    active: false,
                },
                owner_edge: if 2 * i < m {
                    face as u32
                } else {
                    ((face + 1) % n) as u32
                },
                source: None,
            }
        })
        .collect();
    FeatureCollection {
        face: face as u32,
        s,
        left_joint: k.joint_direction(face, face),
        right_joint: k.joint_direction(face, (face + 1) % n),
        vertices,
        features,
    }
}

/// The SPEC's worked example: a uniform layer t on every edge of the cube corner.
pub fn cube_layer(d: f64, t: f64) -> (CornerSkeleton, Vec<FeatureCollection>) {
    let k = cube();
    let cs = (0..3)
        .map(|i| collection(&k, i, d, t, &[], t, 10 * i as u32))
        .collect();
    (k, cs)
}

fn angle(a: DVec2, b: DVec2) -> f64 {
    (a.x * b.y - a.y * b.x).abs().atan2(a.dot(b))
}

/// The invariants of every step log: pieces planar in 3d and one per feature before the
/// step; every feature ≥ T or eliminated and every angle ≥ α unless the step names a rule
/// (compared against the step's own collection before it); the log ends with one cap.
pub fn check_log(k: &CornerSkeleton, log: &StepLog, p: &Params) {
    let mut current = log.initial.clone();
    let alpha = p.alpha_deg.to_radians();
    for st in &log.steps {
        if st.procedure == Procedure::Cap {
            assert_eq!(
                st.index as usize,
                log.steps.len() - 1,
                "the cap is the last step"
            );
            assert!(st.pieces.is_empty());
            continue;
        }
        let f = st.face as usize;
        let frame = k.face_frame(f);
        let before = &current[f];
        let sweeps: Vec<_> = st
            .pieces
            .iter()
            .filter(|p| p.kind == PieceKind::FeatureSweep)
            .collect();
        if st.delta_a > 0.0 {
            assert_eq!(
                sweeps.len(),
                before.features.len(),
                "step {}: one piece per feature",
                st.index
            );
        }
        for piece in &st.pieces {
            let pts: Vec<DVec3> = piece
                .polygon
                .iter()
                .map(|q| frame.point(q.s, q.p))
                .collect();
            if pts.len() > 3 {
                let nrm = (pts[1] - pts[0]).cross(pts[2] - pts[0]);
                let nrm = if nrm.length() > 1e-12 {
                    nrm.normalize()
                } else {
                    (pts[2] - pts[0]).cross(pts[3] - pts[0]).normalize()
                };
                for q in &pts {
                    assert!(
                        nrm.dot(*q - pts[0]).abs() < 1e-9,
                        "step {}: piece of feature {:?} not planar",
                        st.index,
                        piece.feature
                    );
                }
            }
        }
        let a = &st.after;
        if st.allowances.is_empty() {
            for i in 0..a.features.len() {
                let l = (a.vertices[i + 1] - a.vertices[i]).length();
                let was = before
                    .features
                    .iter()
                    .position(|x| x.id == a.features[i].id)
                    .map(|j| (before.vertices[j + 1] - before.vertices[j]).length());
                if was.is_none_or(|w| (w - l).abs() > 1e-9) {
                    assert!(
                        l >= p.t - 1e-9,
                        "step {}: feature {} is {l} < T",
                        st.index,
                        a.features[i].id
                    );
                }
            }
            for j in 1..a.vertices.len().saturating_sub(1) {
                let ang = angle(
                    a.vertices[j - 1] - a.vertices[j],
                    a.vertices[j + 1] - a.vertices[j],
                );
                let pair = (a.features[j - 1].id, a.features[j].id);
                let old = (1..before.vertices.len().saturating_sub(1))
                    .any(|i| (before.features[i - 1].id, before.features[i].id) == pair);
                if !old && st.procedure != Procedure::Merge {
                    assert!(
                        ang >= alpha - 1e-9,
                        "step {}: angle {} < α at {pair:?}",
                        st.index,
                        ang.to_degrees()
                    );
                }
            }
        }
        current[f] = a.clone();
    }
    assert_eq!(log.steps.last().map(|s| s.procedure), Some(Procedure::Cap));
    assert_eq!(current, log.last);
}

/// A named contraction case (`tests/cases/contract/*.json`, format
/// `cornerfold-contract-case/1`): a bare skeleton and one compact collection per face —
/// `half_base` (a/2 at the start), `left_height`, `inner` vertices, `right_height`, optional
/// `marks` (per feature index: `generated`, `fixed_shape`, `parent`, `child`). Ids are
/// `10·face + index`.
pub struct Case {
    pub name: String,
    pub skeleton: CornerSkeleton,
    pub params: Params,
    pub collections: Vec<FeatureCollection>,
}

pub fn load_case(name: &str) -> Case {
    let path = format!(
        "{}/../../tests/cases/contract/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let v: serde_json::Value =
        serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    assert_eq!(v["format"], "cornerfold-contract-case/1", "{path}");
    let vec3 = |a: &serde_json::Value| {
        DVec3::new(
            a[0].as_f64().unwrap(),
            a[1].as_f64().unwrap(),
            a[2].as_f64().unwrap(),
        )
    };
    let skeleton = CornerSkeleton {
        top: vec3(&v["skeleton"]["top"]),
        edges: v["skeleton"]["edges"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| vec3(e).normalize())
            .collect(),
        scales: Vec::new(),
    };
    let params: Params = serde_json::from_value(v["params"].clone()).unwrap();
    let collections = v["faces"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let h = f["half_base"].as_f64().unwrap();
            let s = h / skeleton.face_frame(i).half_angle.sin();
            let inner: Vec<(f64, f64)> = f["inner"].as_array().map_or(vec![], |a| {
                a.iter()
                    .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                    .collect()
            });
            let mut c = collection(
                &skeleton,
                i,
                s,
                f["left_height"].as_f64().unwrap(),
                &inner,
                f["right_height"].as_f64().unwrap(),
                10 * i as u32,
            );
            if let Some(marks) = f["marks"].as_object() {
                for (k, m) in marks {
                    let d = &mut c.features[k.parse::<usize>().unwrap()].descriptor;
                    d.generated = m["generated"].as_bool().unwrap_or(false);
                    d.fixed_shape = m["fixed_shape"].as_u64().map(|x| x as u32);
                    d.parent = m["parent"].as_u64().map(|x| x as u32);
                    d.child = m["child"].as_u64().map(|x| x as u32);
                }
            }
            c
        })
        .collect();
    Case {
        name: name.to_string(),
        skeleton,
        params,
        collections,
    }
}

/// Run a case, check the invariants, return the log.
pub fn run_case(name: &str) -> StepLog {
    let c = load_case(name);
    let log = cornerfold::contract(&c.skeleton, &c.collections, &c.params)
        .unwrap_or_else(|e| panic!("{}: {e}", c.name));
    check_log(&c.skeleton, &log, &c.params);
    log
}

/// The steps of one face.
pub fn face_steps(log: &StepLog, face: u32) -> Vec<&cornerfold::Step> {
    log.steps
        .iter()
        .filter(|s| s.face == face && s.procedure != Procedure::Cap)
        .collect()
}
