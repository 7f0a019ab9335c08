//! The step log as the 2d view reads it (SPEC "The app", Fig. 9.25): every collection of
//! the log carries, per feature, its contraction length, preservation score and reach, and
//! the potentials with their vectors. Typed copies of the log's own types with the
//! analysis added (the log's types stay as they are), so the page's TypeScript declaration
//! of the annotated log is generated from these structs like every other.

use serde::Serialize;

use super::{CapRecord, Procedure, Step, StepLog, SweptPiece};
use crate::config::ScoreField;
use crate::feature::{analyse, Feature, FeatureCollection, PotentialKind};
use crate::skeleton::CornerSkeleton;

/// A feature with its analysis (§7.1, §9.3.1): what the Fig. 9.25 label shows.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AnnotatedFeature {
    #[serde(flatten)]
    pub feature: Feature,
    /// Preservation score (§7.1.2); `None` where it is infinite (an infinite contraction
    /// length).
    pub preservation_score: Option<f64>,
    /// Contraction length (§7.1.1); `None` = infinite.
    pub contraction_length: Option<f64>,
    /// Ids of the features whose length changes when this one is contracted (§9.3.1).
    pub reach: Vec<u32>,
}

/// A potential (Def. 7.6) as the 2d view draws it: its vector from `segment[0]` to
/// `segment[1]` in face coordinates.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AnnotatedPotential {
    pub kind: PotentialKind,
    pub segment: [[f64; 2]; 2],
    pub length: f64,
    /// `None` where the score is infinite.
    pub score: Option<f64>,
}

/// A `FeatureCollection` (same fields) whose features carry their analysis, with the
/// collection's potentials.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AnnotatedCollection {
    pub face: u32,
    pub s: f64,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 2]"))]
    pub left_joint: glam::DVec2,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 2]"))]
    pub right_joint: glam::DVec2,
    #[cfg_attr(feature = "ts", ts(as = "Vec<[f64; 2]>"))]
    pub vertices: Vec<glam::DVec2>,
    pub features: Vec<AnnotatedFeature>,
    pub potentials: Vec<AnnotatedPotential>,
}

/// A `Step` (same fields) whose `after` collection is annotated.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AnnotatedStep {
    pub index: u32,
    pub face: u32,
    pub procedure: Procedure,
    pub chosen: Vec<u32>,
    pub reason: String,
    pub score: f64,
    pub contraction_length: f64,
    pub limit: Option<f64>,
    pub delta_a: f64,
    pub delta_h: f64,
    pub s_before: f64,
    pub s_after: f64,
    pub pieces: Vec<SweptPiece>,
    pub after: AnnotatedCollection,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub allowances: Vec<String>,
    /// For `beyond_zero`: the contraction it was before the base line passed zero.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub beyond_zero_of: Option<Procedure>,
    /// For `cap`: what the cap closed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub cap: Option<CapRecord>,
}

/// A `StepLog` (same fields) with every collection annotated.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct AnnotatedLog {
    pub initial: Vec<AnnotatedCollection>,
    pub steps: Vec<AnnotatedStep>,
    pub last: Vec<AnnotatedCollection>,
}

/// A score as JSON can carry it: infinite (or NaN) becomes `None`.
fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// One collection with its analysis merged in.
pub fn annotate_collection(
    skeleton: &CornerSkeleton,
    c: &FeatureCollection,
    field: ScoreField,
) -> AnnotatedCollection {
    let analysis = analyse(skeleton, c, field);
    // `analyse` gives one entry per feature, in order (feature::analyse).
    let features = c
        .features
        .iter()
        .zip(&analysis.features)
        .map(|(f, info)| AnnotatedFeature {
            feature: f.clone(),
            preservation_score: finite(info.score),
            contraction_length: info.contraction_length,
            reach: info.reach.clone(),
        })
        .collect();
    let potentials = analysis
        .potentials
        .iter()
        .map(|p| AnnotatedPotential {
            kind: p.kind,
            segment: [[p.from.x, p.from.y], [p.to.x, p.to.y]],
            length: p.length,
            score: finite(p.score),
        })
        .collect();
    AnnotatedCollection {
        face: c.face,
        s: c.s,
        left_joint: c.left_joint,
        right_joint: c.right_joint,
        vertices: c.vertices.clone(),
        features,
        potentials,
    }
}

fn annotate_step(skeleton: &CornerSkeleton, s: &Step, field: ScoreField) -> AnnotatedStep {
    AnnotatedStep {
        index: s.index,
        face: s.face,
        procedure: s.procedure,
        chosen: s.chosen.clone(),
        reason: s.reason.clone(),
        score: s.score,
        contraction_length: s.contraction_length,
        limit: s.limit,
        delta_a: s.delta_a,
        delta_h: s.delta_h,
        s_before: s.s_before,
        s_after: s.s_after,
        pieces: s.pieces.clone(),
        after: annotate_collection(skeleton, &s.after, field),
        allowances: s.allowances.clone(),
        beyond_zero_of: s.beyond_zero_of,
        cap: s.cap.clone(),
    }
}

/// The whole step log with every collection annotated.
pub fn annotate_log(skeleton: &CornerSkeleton, log: &StepLog, field: ScoreField) -> AnnotatedLog {
    let all = |cs: &[FeatureCollection]| -> Vec<AnnotatedCollection> {
        cs.iter()
            .map(|c| annotate_collection(skeleton, c, field))
            .collect()
    };
    AnnotatedLog {
        initial: all(&log.initial),
        steps: log
            .steps
            .iter()
            .map(|s| annotate_step(skeleton, s, field))
            .collect(),
        last: all(&log.last),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{parse_corner_config, ScoreField};
    use serde_json::{json, Value};

    fn solved(bytes: &[u8], file: &str) -> crate::Solved {
        let config = parse_corner_config(bytes, file).unwrap();
        crate::solve_config(&config, file).unwrap()
    }

    /// The annotation as it was written before it was typed: the log's own JSON with the
    /// analysis patched in. The typed log must serialise to exactly this JSON.
    fn patched_collection(
        skeleton: &CornerSkeleton,
        c: &FeatureCollection,
        field: ScoreField,
    ) -> Value {
        let analysis = analyse(skeleton, c, field);
        let mut value = serde_json::to_value(c).unwrap();
        let features = value["features"].as_array_mut().unwrap();
        for (feature, info) in features.iter_mut().zip(&analysis.features) {
            let obj = feature.as_object_mut().unwrap();
            let score = if info.score.is_finite() {
                json!(info.score)
            } else {
                Value::Null
            };
            obj.insert("preservation_score".into(), score);
            obj.insert("contraction_length".into(), json!(info.contraction_length));
            obj.insert("reach".into(), json!(info.reach));
        }
        let potentials: Vec<Value> = analysis
            .potentials
            .iter()
            .map(|p| {
                json!({
                    "kind": p.kind,
                    "segment": [[p.from.x, p.from.y], [p.to.x, p.to.y]],
                    "length": p.length,
                    "score": if p.score.is_finite() { json!(p.score) } else { Value::Null },
                })
            })
            .collect();
        value["potentials"] = Value::Array(potentials);
        value
    }

    fn patched_log(skeleton: &CornerSkeleton, log: &StepLog, field: ScoreField) -> Value {
        let mut value = serde_json::to_value(log).unwrap();
        let all = |cs: &[FeatureCollection]| -> Value {
            cs.iter()
                .map(|c| patched_collection(skeleton, c, field))
                .collect()
        };
        value["initial"] = all(&log.initial);
        value["last"] = all(&log.last);
        let steps = value["steps"].as_array_mut().unwrap();
        for (step, s) in steps.iter_mut().zip(&log.steps) {
            step["after"] = patched_collection(skeleton, &s.after, field);
        }
        value
    }

    /// The path of the first place where two JSON values differ.
    fn first_difference(a: &Value, b: &Value, at: &str) -> Option<String> {
        match (a, b) {
            (Value::Object(x), Value::Object(y)) => {
                let keys: std::collections::BTreeSet<_> = x.keys().chain(y.keys()).collect();
                keys.into_iter().find_map(|k| match (x.get(k), y.get(k)) {
                    (Some(u), Some(v)) => first_difference(u, v, &format!("{at}.{k}")),
                    _ => Some(format!("{at}.{k}: only on one side")),
                })
            }
            (Value::Array(x), Value::Array(y)) if x.len() == y.len() => x
                .iter()
                .zip(y)
                .enumerate()
                .find_map(|(i, (u, v))| first_difference(u, v, &format!("{at}[{i}]"))),
            _ => (a != b).then(|| format!("{at}: {a} != {b}")),
        }
    }

    #[test]
    fn the_typed_log_serialises_to_the_patched_json() {
        let cases: [(&[u8], &str); 2] = [
            (
                include_bytes!("../../../../public/default.corner.json"),
                "default.corner.json",
            ),
            (
                include_bytes!("../../../../tests/cases/corpus/lib-eave-pyr5.corner.json"),
                "lib-eave-pyr5.corner.json",
            ),
        ];
        for (bytes, file) in cases {
            let s = solved(bytes, file);
            for field in [ScoreField::XPlusYSquared, ScoreField::X] {
                let typed =
                    serde_json::to_value(annotate_log(&s.composition.skeleton, &s.log, field))
                        .unwrap();
                let patched = patched_log(&s.composition.skeleton, &s.log, field);
                assert_eq!(first_difference(&typed, &patched, "$"), None, "{file}");
                // and the text the page parses is that JSON's text (compared as text:
                // serde_json's float parsing does not round-trip every last bit)
                let text =
                    serde_json::to_string(&annotate_log(&s.composition.skeleton, &s.log, field))
                        .unwrap();
                let reparsed: Value = serde_json::from_str(&text).unwrap();
                let expected: Value = serde_json::from_str(&patched.to_string()).unwrap();
                assert_eq!(reparsed.to_string(), expected.to_string(), "{file}");
            }
        }
    }

    #[test]
    fn every_feature_of_the_default_corner_gets_a_score() {
        let s = solved(
            include_bytes!("../../../../public/default.corner.json"),
            "default.corner.json",
        );
        let log = annotate_log(&s.composition.skeleton, &s.log, ScoreField::XPlusYSquared);
        assert_eq!(log.initial.len(), 3);
        let mut finite = 0;
        for (c, original) in log.initial.iter().zip(&s.log.initial) {
            assert_eq!(c.features.len(), original.features.len());
            for f in &c.features {
                // a finite score, or none for an infinite contraction length (§7.1.2)
                assert!(f.preservation_score.is_none_or(|x| x >= 0.0), "{f:?}");
                finite += usize::from(f.preservation_score.is_some());
            }
        }
        // the roof's build-up between the parapets is contractible: some scores are finite
        assert!(finite > 0);
        assert_eq!(log.steps.len(), s.log.steps.len());
    }
}
