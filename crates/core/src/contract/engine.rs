//! The global loop of procedural shape contraction (§8 intro): update every collection,
//! choose the candidate with the lowest preservation score over all faces (ties: nearest
//! the base line, or the joints' intersection once the base line is zero), apply it, log it,
//! repeat; then the cap.

use super::check::{judge, validate_input};
use super::close::{chord_replace, close_at, hole_close, merge_neighbours};
use super::select::{candidates, Plan};
use super::{ContractError, Procedure, Step, StepLog};
use crate::config::Params;
use crate::feature::analysis::joints_intersection;
use crate::feature::FeatureCollection;
use crate::skeleton::{CornerSkeleton, FaceFrame};

/// Contract every face's collection until the corner can be capped (§8, §9.3).
///
/// Seam stops (`overlap::seam_stops`): where two neighbouring faces end with their joint
/// points on the shared seam closer than T apart, the face that ran further is given a
/// floor at the other's stop and the contraction runs again, so the two are one point. The
/// floors only rise, and a pass that adds none ends it: at most one pass per edge more.
pub fn contract(
    k: &CornerSkeleton,
    collections: &[FeatureCollection],
    params: &Params,
) -> Result<StepLog, ContractError> {
    let frames: Vec<FaceFrame> = (0..k.n()).map(|i| k.face_frame(i)).collect();
    let mut floors: Vec<Option<super::overlap::Floor>> = vec![None; k.n()];
    let mut log = run(k, collections, params, &floors)?;
    for _ in 0..k.n() {
        let mut added = false;
        let snaps = super::overlap::seam_stops(&log.last, &frames, params.t);
        for (face, s) in snaps {
            if floors[face].is_none_or(|f| s > f.s) {
                floors[face] = Some(super::overlap::Floor { s, seam_stop: true });
                added = true;
            }
        }
        if !added {
            break;
        }
        log = run(k, collections, params, &floors)?;
    }
    Ok(log)
}

/// One run of the global loop with the given seam-stop floors per face.
fn run(
    k: &CornerSkeleton,
    collections: &[FeatureCollection],
    params: &Params,
    stops: &[Option<super::overlap::Floor>],
) -> Result<StepLog, ContractError> {
    if !(params.t.is_finite() && params.t > 0.0) {
        return Err(ContractError::Unsolvable {
            face: 0,
            feature: None,
            rule: "parameters".into(),
            message: format!("T = {} must be positive", params.t),
        });
    }
    if !(params.alpha_deg.is_finite() && params.alpha_deg > 0.0 && params.alpha_deg < 180.0) {
        return Err(ContractError::Unsolvable {
            face: 0,
            feature: None,
            rule: "parameters".into(),
            message: format!("α = {}° must lie in (0°, 180°)", params.alpha_deg),
        });
    }
    validate_input(k, collections)?;
    let frames: Vec<FaceFrame> = (0..k.n()).map(|i| k.face_frame(i)).collect();
    let mut faces: Vec<FeatureCollection> = collections.to_vec();
    let mut steps: Vec<Step> = Vec::new();
    let mut next_id = faces
        .iter()
        .flat_map(|c| c.features.iter().map(|f| f.id))
        .max()
        .map_or(0, |m| m + 1);
    // Termination (docs/ALGORITHM.md): every step removes a feature or brings a
    // joint-adjacent feature down to T, so the number of steps is bounded by this.
    let total: usize = faces.iter().map(|c| c.features.len()).sum();
    let cap = 8 * total + 8 * k.n() + 16;
    let convex = (0..k.n()).all(|i| k.convexity(i) != crate::skeleton::Convexity::Reentrant);
    loop {
        if steps.len() > cap {
            return Err(ContractError::StepCap(cap));
        }
        let mut best: Vec<Plan> = Vec::new();
        let mut stalled: Vec<Plan> = Vec::new();
        let mut skipped: Vec<(f64, String)> = Vec::new();
        for (i, c) in faces.iter().enumerate() {
            let floor = super::overlap::higher(
                super::overlap::seam_floor(&faces, &frames, i).map(|s| super::overlap::Floor {
                    s,
                    seam_stop: false,
                }),
                stops.get(i).copied().flatten(),
            );
            let mut offer = candidates(c, &frames[i], params, floor)?;
            skipped.extend(offer.skipped);
            // jC (§6.3): a neighbour's part shorter than T relies on its continuation here
            if !super::check::relying_neighbours(k, &faces, i, params.t).is_empty() {
                let keeps = |p: &Plan, skipped: &mut Vec<(f64, String)>| {
                    let Ok(after) = super::select::simulate(c, &frames[i], params, p) else {
                        return true;
                    };
                    match super::check::keeps_joint_continuations(k, &faces, i, &after, params.t) {
                        Ok(()) => true,
                        Err(why) => {
                            skipped.push((
                                p.score,
                                format!("face {i} feature {}: {why}", p.chosen[0]),
                            ));
                            false
                        }
                    }
                };
                offer.plans.retain(|p| keeps(p, &mut skipped));
                offer.stalled.retain(|p| keeps(p, &mut skipped));
            }
            best.extend(offer.plans);
            stalled.extend(offer.stalled);
        }
        // a feature skipped for α with no hole closing is not skipped for good: when nothing
        // else is left it is brought to T (§8.1) before the cap closes the corner. Not at a
        // corner with a re-entrant edge (our extension, docs/ALGORITHM.md "Re-entrant
        // edges"): there the faces running on made caps that cross the strips.
        let order = |a: &Plan, b: &Plan| {
            if a.better_than(b) {
                std::cmp::Ordering::Less
            } else if b.better_than(a) {
                std::cmp::Ordering::Greater
            } else {
                std::cmp::Ordering::Equal
            }
        };
        best.sort_by(order);
        stalled.sort_by(order);
        if !convex {
            stalled.clear();
        }
        let mut applied = false;
        for mut plan in best.into_iter().chain(stalled) {
            // §9.3.1: name the lower-scored features that were skipped for this one
            let lower: Vec<&String> = skipped
                .iter()
                .filter(|(sc, _)| *sc < plan.score)
                .map(|(_, w)| w)
                .collect();
            if !lower.is_empty() {
                plan.reason.push_str(&format!(
                    "; skipped lower scores: {}",
                    lower
                        .iter()
                        .map(|w| w.as_str())
                        .collect::<Vec<_>>()
                        .join("; ")
                ));
            }
            let (face, score) = (plan.face as usize, plan.score);
            let (base, kept_faces, kept_id) = (steps.len(), faces[face].clone(), next_id);
            apply(&mut faces, &frames, plan, params, &mut steps, &mut next_id)?;
            // §7.3 for faces that are not neighbours: no seam floor guards them
            if let Some(why) = super::overlap::crosses_apart(k.n(), &frames, &faces, &steps, base) {
                steps.truncate(base);
                faces[face] = kept_faces;
                next_id = kept_id;
                skipped.push((score, why));
                continue;
            }
            applied = true;
            break;
        }
        if !applied {
            break;
        }
    }
    let last = faces.clone();
    let index = steps.len() as u32;
    let face0 = last
        .first()
        .cloned()
        .ok_or_else(|| ContractError::Internal("no faces".into()))?;
    let reason = format!(
        "every face has reached its contraction limits: cap the corner ({:?} style, Fig. 9.28)",
        params.cap
    );
    let s = face0.s;
    steps.push(Step {
        index,
        ..Step::still(0, Procedure::Cap, Vec::new(), reason, s, face0)
    });
    Ok(StepLog {
        initial: collections.to_vec(),
        steps,
        last,
    })
}

/// Apply one plan to its face: the closing step (with its hole-closing piece when there is
/// one), then a `Merge` step if neighbours became collinear or cancel.
fn apply(
    faces: &mut [FeatureCollection],
    frames: &[FaceFrame],
    plan: Plan,
    params: &Params,
    steps: &mut Vec<Step>,
    next_id: &mut u32,
) -> Result<(), ContractError> {
    let i = plan.face as usize;
    let frame = &frames[i];
    let before = plan.start.clone().unwrap_or_else(|| faces[i].clone());
    let mut cuts = vec![(plan.cut, plan.delta_a)];
    cuts.extend(plan.second_cut);
    let closed = close_at(&before, frame, &cuts).ok_or_else(|| {
        ContractError::Internal(format!(
            "face {i}: planned cut {:?} has parallel lines",
            plan.cut
        ))
    })?;
    let delta_a: f64 = cuts.iter().map(|x| x.1).sum();
    let mut after = closed.after;
    let mut pieces = plan.extra_pieces.clone();
    pieces.extend(closed.pieces);
    if plan.hole_close_with.is_none() && plan.chord.is_none() {
        let mut probe = after.clone();
        while !merge_neighbours(&mut probe).is_empty() {}
        if let Err(r) = judge(
            &before,
            &probe,
            frame.half_angle,
            params.t,
            params.alpha_deg.to_radians(),
        ) {
            return Err(ContractError::Internal(format!(
                "face {i}: a planned step was refused: {}",
                r.describe()
            )));
        }
    }
    let mut allowances = plan.allowances.clone();
    if plan.hole_close_with.is_none() && plan.chord.is_none() {
        if let Err(r @ super::check::Refusal::Angle { .. }) = judge(
            &before,
            &after,
            frame.half_angle,
            params.t,
            params.alpha_deg.to_radians(),
        ) {
            allowances.push(format!(
                "cancelling neighbours: {}; removed by the Merge step that follows",
                r.describe()
            ));
        }
    }
    let s_before = faces[i].s;
    let s_after = after.s;
    let mut procedure = plan.procedure;
    let mut beyond_zero_of = None;
    let mut reason = plan.reason.clone();
    if matches!(
        procedure,
        Procedure::FullHorizontal | Procedure::FullSlanted | Procedure::SideEffect
    ) && s_after < 0.0
    {
        beyond_zero_of = Some(procedure);
        let what = match procedure {
            Procedure::FullHorizontal => "full horizontal contraction",
            Procedure::FullSlanted => "full slanted contraction",
            _ => "contraction with a side effect",
        };
        reason = format!(
            "{what} beyond base line length zero (s {s_before:.4} → {s_after:.4}): {reason}"
        );
        procedure = Procedure::BeyondZero;
    }
    if !closed.eliminated.is_empty() {
        reason.push_str(&format!("; eliminated {:?}", closed.eliminated));
    }
    let closing_step = steps.len();
    let intermediate = after.clone();
    steps.push(Step {
        index: steps.len() as u32,
        face: plan.face,
        procedure,
        chosen: plan.chosen.clone(),
        reason,
        score: plan.score,
        contraction_length: plan.contraction_length,
        limit: plan.limit,
        delta_a,
        delta_h: delta_h(frame, &faces[i], s_before, s_after),
        s_before,
        s_after,
        pieces,
        after: after.clone(),
        allowances,
        beyond_zero_of,
        cap: None,
    });
    if let Some(nid) = plan.hole_close_with {
        let g_id = *next_id;
        *next_id += 1;
        let (closed_hole, piece) =
            hole_close(&after, frame, nid, g_id).map_err(|message| ContractError::Unsolvable {
                face: plan.face,
                feature: Some(nid),
                rule: "§8.1 hole closing".into(),
                message,
            })?;
        after = closed_hole;
        let reason = format!("hole closing: the contraction chord of feature {nid} becomes generated feature {g_id} (score 0)");
        let still = Step::still(
            plan.face,
            Procedure::HoleClosing,
            vec![nid],
            reason,
            s_after,
            after.clone(),
        );
        steps.push(Step {
            index: steps.len() as u32,
            pieces: vec![piece],
            ..still
        });
    }
    if let Some((j, sid, kind)) = plan.chord {
        let g_id = *next_id;
        *next_id += 1;
        // the chord step of an HBP contraction is part of it (Fig. 8.4), not a §8.1 hole
        // closing, although its piece is a hole-closing polygon
        let (pk, procedure, rule) = if kind == crate::feature::PotentialKind::Hbp {
            (
                super::PieceKind::HoleClosing,
                Procedure::HbpContraction,
                "§8.2 HBP contraction",
            )
        } else {
            (
                super::PieceKind::Capping,
                Procedure::IlpShapeExtraction,
                "§8.2 ILP shape extraction",
            )
        };
        let (replaced, piece) =
            chord_replace(&after, frame, j, sid, g_id, pk).map_err(|message| {
                ContractError::Unsolvable {
                    face: plan.face,
                    feature: Some(sid),
                    rule: rule.into(),
                    message,
                }
            })?;
        after = replaced;
        let reason = format!("{rule}: the potential vector at T becomes generated feature {g_id} (score 0), ending on feature {sid}");
        let still = Step::still(
            plan.face,
            procedure,
            vec![sid],
            reason,
            s_after,
            after.clone(),
        );
        steps.push(Step {
            index: steps.len() as u32,
            pieces: vec![piece],
            ..still
        });
    }
    let mut merged = Vec::new();
    loop {
        let r = merge_neighbours(&mut after);
        if r.is_empty() {
            break;
        }
        merged.extend(r);
    }
    let rule = if plan.hole_close_with.is_some() {
        Some("§8.1 partial contraction, then hole closing (Fig. 8.3)")
    } else if plan.chord.is_some() && plan.procedure == Procedure::HbpContraction {
        Some("§8.2 HBP contraction (Fig. 8.4)")
    } else if plan.chord.is_some() {
        Some("§8.2 ILP shape extraction (Fig. 8.5)")
    } else if !merged.is_empty() {
        Some("collinear neighbours: merged by the Merge step that follows")
    } else {
        None
    };
    if let Some(rule) = rule {
        if let Some(note) = resolved_short_features(&before, &intermediate, &after, params, rule) {
            steps[closing_step].allowances.push(note);
        }
    }
    if !merged.is_empty() {
        let reason = format!(
            "neighbours became collinear or antiparallel and overlapping: removed {merged:?}"
        );
        let still = Step::still(
            plan.face,
            Procedure::Merge,
            merged.clone(),
            reason,
            s_after,
            after.clone(),
        );
        steps.push(Step {
            index: steps.len() as u32,
            ..still
        });
    }
    faces[i] = after;
    Ok(())
}

/// The partial contraction before a hole closing or a chord replacement may leave features
/// shorter than T for one step: the generated feature that follows eliminates or clips them
/// (Figs. 8.3–8.5); a feature shortened next to a collinear neighbour is merged with it by the
/// `Merge` step that follows. Names them when every such feature is gone or at least T in
/// `final_` and no angle below α that survives is left (otherwise `None`: the validator then
/// reports them as unallowed). Only features the step changed count: an unchanged one was
/// judged in the collection where it first appeared.
fn resolved_short_features(
    before: &FeatureCollection,
    intermediate: &FeatureCollection,
    final_: &FeatureCollection,
    params: &Params,
    rule: &str,
) -> Option<String> {
    use crate::feature::analysis::{length, vertex_angle};
    let t = params.t;
    let alpha = params.alpha_deg.to_radians();
    let ids = |c: &FeatureCollection, j: usize| (c.features[j - 1].id, c.features[j].id);
    let sharp_survives = (1..intermediate.vertices.len().saturating_sub(1)).any(|j| {
        crate::tolerance::is_sharp(vertex_angle(intermediate, j), alpha)
            && (1..final_.vertices.len().saturating_sub(1))
                .any(|i| ids(final_, i) == ids(intermediate, j))
    });
    if sharp_survives {
        return None;
    }
    let size = crate::tolerance::size_of(intermediate.vertices.iter().map(|v| v.length()));
    let gone = crate::tolerance::weld_tolerance(size);
    let short: Vec<(u32, f64)> = (0..intermediate.features.len())
        .map(|k| (intermediate.features[k].id, length(intermediate, k)))
        .filter(|&(_, l)| l > gone && crate::tolerance::is_short(l, t))
        // a short feature this step did not change was there before (and judged there)
        .filter(|&(id, l)| {
            before
                .features
                .iter()
                .position(|f| f.id == id)
                .is_none_or(|k| (length(before, k) - l).abs() > gone)
        })
        .collect();
    if short.is_empty() {
        return None;
    }
    let resolved =
        short.iter().all(
            |(id, _)| match final_.features.iter().position(|f| f.id == *id) {
                None => true,
                Some(k) => crate::tolerance::long_enough(length(final_, k), t),
            },
        );
    let list: Vec<String> = short
        .iter()
        .map(|(id, l)| format!("feature {id} ({l:.4})"))
        .collect();
    resolved.then(|| format!("{rule}: {} shorter than T only until the generated feature of the next step eliminates or clips it", list.join(", ")))
}

/// ∂h of §7.3 while the base line is positive (Δs·cos(λ/2): the advance along the face's
/// bisector), plus ∂h_v beyond zero: the distance the joints' intersection point travels in
/// 3d along the intersection line of the two bisector planes (Figs. 7.9–7.12).
fn delta_h(frame: &FaceFrame, c: &FeatureCollection, s_before: f64, s_after: f64) -> f64 {
    let positive = s_before.max(0.0) - s_after.max(0.0);
    let mut dh = positive * frame.advance();
    let (nb, na) = (s_before.min(0.0), s_after.min(0.0));
    if nb > na {
        let at = |s: f64| {
            let mut probe = c.clone();
            probe.s = s;
            joints_intersection(&probe, frame.half_angle).map(|p| frame.point(s, p))
        };
        if let (Some(p), Some(q)) = (at(nb), at(na)) {
            dh += (p - q).length();
        }
    }
    dh
}
