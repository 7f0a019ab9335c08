//! The step log as the 2d view reads it (SPEC "The app", Fig. 9.25): every collection of
//! the log carries, per feature, its contraction length and preservation score, and the
//! potentials with their vectors. Additive JSON fields: the log's own types stay as they are.

use serde_json::{json, Value};

use super::StepLog;
use crate::config::ScoreField;
use crate::feature::{analyse, FeatureCollection};
use crate::skeleton::CornerSkeleton;

/// JSON of one collection with its analysis merged in (`preservation_score`,
/// `contraction_length` per feature, `null` = infinite; `potentials` on the collection).
pub fn annotate_collection(
    skeleton: &CornerSkeleton,
    c: &FeatureCollection,
    field: ScoreField,
) -> Value {
    let analysis = analyse(skeleton, c, field);
    let mut value = serde_json::to_value(c).unwrap_or(Value::Null);
    if let Some(features) = value.get_mut("features").and_then(Value::as_array_mut) {
        for (feature, info) in features.iter_mut().zip(&analysis.features) {
            if let Some(obj) = feature.as_object_mut() {
                let score = if info.score.is_finite() {
                    json!(info.score)
                } else {
                    Value::Null
                };
                obj.insert("preservation_score".into(), score);
                obj.insert("contraction_length".into(), json!(info.contraction_length));
                obj.insert("reach".into(), json!(info.reach));
            }
        }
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
    if let Some(obj) = value.as_object_mut() {
        obj.insert("potentials".into(), Value::Array(potentials));
    }
    value
}

/// The whole step log as JSON with every collection annotated.
pub fn annotate_log(skeleton: &CornerSkeleton, log: &StepLog, field: ScoreField) -> Value {
    let mut value = serde_json::to_value(log).unwrap_or(Value::Null);
    let annotate_all = |cs: &[FeatureCollection]| -> Value {
        Value::Array(
            cs.iter()
                .map(|c| annotate_collection(skeleton, c, field))
                .collect(),
        )
    };
    if let Some(obj) = value.as_object_mut() {
        obj.insert("initial".into(), annotate_all(&log.initial));
        obj.insert("last".into(), annotate_all(&log.last));
    }
    if let Some(steps) = value.get_mut("steps").and_then(Value::as_array_mut) {
        for (step, s) in steps.iter_mut().zip(&log.steps) {
            if let Some(obj) = step.as_object_mut() {
                obj.insert(
                    "after".into(),
                    annotate_collection(skeleton, &s.after, field),
                );
            }
        }
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::{parse_corner_config, ScoreField};

    #[test]
    fn every_feature_of_the_default_corner_gets_a_score() {
        let bytes = include_bytes!("../../../../public/default.corner.json");
        let config = parse_corner_config(bytes, "default.corner.json").unwrap();
        let solved = crate::solve_config(&config, "default.corner.json").unwrap();
        let v = annotate_log(
            &solved.composition.skeleton,
            &solved.log,
            ScoreField::XPlusYSquared,
        );
        let initial = v["initial"].as_array().unwrap();
        assert_eq!(initial.len(), 3);
        let mut finite = 0;
        for (c, original) in initial.iter().zip(&solved.log.initial) {
            assert!(c["potentials"].is_array());
            let features = c["features"].as_array().unwrap();
            assert_eq!(features.len(), original.features.len());
            for f in features {
                // a finite score, or null for an infinite contraction length (§7.1.2)
                let s = &f["preservation_score"];
                assert!(s.is_null() || s.as_f64().is_some_and(|x| x >= 0.0), "{f}");
                finite += usize::from(!s.is_null());
            }
        }
        // the roof's build-up between the parapets is contractible: some scores are finite
        assert!(finite > 0);
        assert_eq!(v["steps"].as_array().unwrap().len(), solved.log.steps.len());
    }
}
