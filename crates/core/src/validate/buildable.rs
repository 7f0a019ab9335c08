//! Buildability (SPEC invariants, §8): in every collection of the step log (the initial
//! ones and each step's result) every feature is at least T long or eliminated, and every
//! angle between consecutive features is at least α — unless a §8 rule recorded in the
//! step's `allowances` knowingly allows it; such exceptions are listed, not failed.

use serde::Serialize;

use super::Failure;
use crate::config::Params;
use crate::feature::FeatureCollection;
use crate::skeleton::CornerSkeleton;
use crate::steplog::StepLog;

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Violation {
    /// `None` for the initial collections (the segment composition at s = d).
    pub step: Option<u32>,
    pub face: u32,
    pub feature: u32,
    /// `"length"` (metres) or `"angle"` (degrees, at the feature's start vertex).
    pub what: &'static str,
    pub value: f64,
    /// The §8 rules that allowed it (empty: a failure).
    pub allowed_by: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildabilityReport {
    /// Shortest feature over every collection (`None`: no feature at all).
    pub min_feature_length: Option<f64>,
    /// Smallest angle between consecutive features, degrees.
    pub min_angle_deg: Option<f64>,
    pub violations: Vec<Violation>,
    pub t: f64,
    pub alpha_deg: f64,
}

pub(super) fn check_buildability(
    skeleton: &CornerSkeleton,
    log: &StepLog,
    params: &Params,
    failures: &mut Vec<Failure>,
) -> BuildabilityReport {
    let mut report = BuildabilityReport {
        min_feature_length: None,
        min_angle_deg: None,
        violations: Vec::new(),
        t: params.t,
        alpha_deg: params.alpha_deg,
    };
    // every face's collection as it stands after each step (a step changes one face)
    let mut state: Vec<FeatureCollection> = log.initial.clone();
    for c in &log.initial {
        check_collection(c, None, &[], params, &mut report);
    }
    allow_joint_continuations(skeleton, &state, None, params, &mut report);
    for step in &log.steps {
        check_collection(
            &step.after,
            Some(step.index),
            &step.allowances,
            params,
            &mut report,
        );
        if let Some(slot) = state.get_mut(step.face as usize) {
            *slot = step.after.clone();
        }
        allow_joint_continuations(skeleton, &state, Some(step.index), params, &mut report);
    }
    let unallowed = report
        .violations
        .iter()
        .filter(|v| v.allowed_by.is_empty())
        .count();
    if unallowed > 0 {
        failures.push(Failure::Buildability { count: unallowed });
    }
    report
}

/// jC (§6.3): a joint-adjacent part shorter than T is allowed (named) when, with its
/// continuation in the neighbour face, the detail segment is ≥ T wide across the edge
/// (`feature::joint`).
fn allow_joint_continuations(
    skeleton: &CornerSkeleton,
    faces: &[FeatureCollection],
    step: Option<u32>,
    params: &Params,
    report: &mut BuildabilityReport,
) {
    let n = faces.len();
    if n != skeleton.n() {
        return;
    }
    for v in report
        .violations
        .iter_mut()
        .filter(|v| v.step == step && v.what == "length" && v.allowed_by.is_empty())
    {
        let i = v.face as usize;
        let Some(c) = faces.get(i) else { continue };
        let Some(k) = c.features.iter().position(|f| f.id == v.feature) else {
            continue;
        };
        let face_of = |j: usize| faces.get(j);
        let continuations = crate::feature::joint::joint_continuations(skeleton, i, c, k, &face_of);
        for cont in continuations {
            let width = cont.own + cont.other;
            if crate::tolerance::long_enough(width, params.t) {
                v.allowed_by.push(format!(
                    "jC (§6.3): continues across edge {} as feature {} of face {}; the detail segment is {width:.4} ≥ T wide across the edge",
                    cont.edge, faces[cont.face].features[cont.feature].id, cont.face
                ));
                break;
            }
        }
    }
}

fn check_collection(
    c: &FeatureCollection,
    step: Option<u32>,
    allowances: &[String],
    params: &Params,
    report: &mut BuildabilityReport,
) {
    let size = crate::tolerance::size_of(c.vertices.iter().map(|v| v.length()));
    let eliminated = crate::tolerance::weld_tolerance(size);
    let alpha = params.alpha_deg.to_radians();
    let mut previous: Option<glam::DVec2> = None;
    for (k, feature) in c.features.iter().enumerate() {
        let (Some(&a), Some(&b)) = (c.vertices.get(k), c.vertices.get(k + 1)) else {
            break;
        };
        let length = (b - a).length();
        if length <= eliminated {
            continue; // eliminated: a point
        }
        report.min_feature_length =
            Some(report.min_feature_length.map_or(length, |m| m.min(length)));
        let mut violation = |what: &'static str, value: f64| {
            report.violations.push(Violation {
                step,
                face: c.face,
                feature: feature.id,
                what,
                value,
                allowed_by: allowances.to_vec(),
            });
        };
        if crate::tolerance::is_short(length, params.t) {
            violation("length", length);
        }
        if let Some(before) = previous {
            let angle = crate::geom::angle_between2(-before, b - a);
            if crate::tolerance::is_sharp(angle, alpha) {
                violation("angle", angle.to_degrees());
            }
            let deg = angle.to_degrees();
            report.min_angle_deg = Some(report.min_angle_deg.map_or(deg, |m| m.min(deg)));
        }
        previous = Some(b - a);
    }
}
