//! Selection (§8 intro, §8.1, §9.3.1): the candidates of one face with their scores,
//! contraction lengths and the procedure that would apply.

use super::check::{judge, Refusal};
use super::close::{chord_replace, close, close_at, hole_close};
use super::{ContractError, PieceKind, Procedure, SweptPiece};
use crate::config::Params;
use crate::feature::analysis::{
    close_vertices_at, contraction, eps, joints_intersection, length, length_rate, reach, Cut,
};
use crate::feature::{
    potentials, preservation_scores, FeatureCollection, FieldFrame, Potential, PotentialEnd,
    PotentialKind,
};
use crate::geom::DetMath;
use crate::skeleton::FaceFrame;

/// A candidate that was skipped: its score and why, in words (§9.3.1).
pub type Skipped = (f64, String);

/// What one face offers: its candidates, the ones skipped, and the *stalled* contractions —
/// features whose full contraction fails α where no hole closing applies, offered as a
/// partial contraction to T (§8.1) only when no face has any other candidate left, so that
/// §9.3.1's skip holds while there is a next one and the feature is not skipped for good.
pub struct Offer {
    pub plans: Vec<Plan>,
    pub skipped: Vec<Skipped>,
    pub stalled: Vec<Plan>,
}

/// One possible step.
#[derive(Debug, Clone)]
pub struct Plan {
    pub face: u32,
    pub chosen: Vec<u32>,
    pub cut: Cut,
    pub delta_a: f64,
    pub procedure: Procedure,
    pub score: f64,
    pub contraction_length: f64,
    pub limit: Option<f64>,
    pub reason: String,
    pub allowances: Vec<String>,
    /// Distance to the base line (or to the joints' intersection once a ≤ 0): tie breaker.
    pub tie_distance: f64,
    /// Feature index in its collection (the last tie breaker, deterministic).
    pub index: usize,
    /// After the closing: convert this neighbour's contraction chord into a `g` feature
    /// (the hole closing procedure, §8.1).
    pub hole_close_with: Option<u32>,
    /// Collection the cut applies to, when not the face's current one.
    pub start: Option<FeatureCollection>,
    pub extra_pieces: Vec<SweptPiece>,
    /// After the closing: turn this potential vector (its vertex index and the feature it
    /// ends on) into a generated feature (HBP contraction, ILP shape extraction, §8.2).
    pub chord: Option<(usize, u32, PotentialKind)>,
    /// A second cut closed at the same time (the parent–child procedure, §8.2).
    pub second_cut: Option<(Cut, f64)>,
    /// Score of the HBP that limits this contraction: HBPs are chosen first (§8 intro).
    pub hbp_score: Option<f64>,
}

impl Plan {
    /// Lower score first; equal scores: nearer the base line; then by face and position.
    pub fn better_than(&self, other: &Plan) -> bool {
        // §8 intro: the HBP with the lowest score first, else the lowest-scored feature
        match (self.hbp_score, other.hbp_score) {
            (Some(a), Some(b))
                if (a - b).abs()
                    > crate::tolerance::TIE_RELATIVE * a.abs().max(b.abs()).max(1.0) =>
            {
                return a < b
            }
            (Some(_), None) => return true,
            (None, Some(_)) => return false,
            _ => {}
        }
        let tol = crate::tolerance::TIE_RELATIVE * self.score.abs().max(other.score.abs()).max(1.0);
        if (self.score - other.score).abs() > tol {
            return self.score < other.score;
        }
        let dt = crate::tolerance::TIE_RELATIVE
            * self
                .tie_distance
                .abs()
                .max(other.tie_distance.abs())
                .max(1.0);
        if (self.tie_distance - other.tie_distance).abs() > dt {
            return self.tie_distance < other.tie_distance;
        }
        (self.face, self.index) < (other.face, other.index)
    }
}

fn tie_distance(c: &FeatureCollection, half_angle: f64, k: usize) -> f64 {
    let mid = (c.vertices[k] + c.vertices[k + 1]) * 0.5;
    if c.s > 0.0 {
        mid.y
    } else {
        joints_intersection(c, half_angle).map_or(mid.y, |j| (mid - j).length())
    }
}

/// Every admissible step of face `c`: full contractions, reach-limited partial contractions
/// with hole closing; when there are none, the final partial contractions of the
/// joint-adjacent features to T (§8.1 end).
#[allow(clippy::needless_range_loop)] // k indexes vertices, features and scores alike
/// `floor`: the smallest `s` the face may reach (partial overlapping, `overlap::seam_floor`).
pub fn candidates(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    floor: Option<super::overlap::Floor>,
) -> Result<Offer, ContractError> {
    let m = c.features.len();
    let mut skipped = Vec::new();
    let mut stalled = Vec::new();
    if m == 0 {
        return Ok(Offer {
            plans: Vec::new(),
            skipped,
            stalled,
        });
    }
    let alpha = params.alpha_deg.to_radians();
    let t = params.t;
    let e = eps(c);
    let scores = preservation_scores(c, frame.half_angle, params.score_field);
    let mut plans = Vec::new();
    let mut finals = Vec::new();
    // §6.3: a parent–child pair is activated together; a single contraction whose reach
    // holds a member of a complete pair is replaced by the pair's (`parent_child`)
    let paired: Vec<usize> = (0..m)
        .filter(|&i| {
            let d = &c.features[i].descriptor;
            let partner = |f: &dyn Fn(&crate::feature::Descriptor) -> Option<u32>,
                           id: Option<u32>| {
                id.is_some() && c.features.iter().any(|x| f(&x.descriptor) == id)
            };
            partner(&|x| x.parent, d.child) || partner(&|x| x.child, d.parent)
        })
        .collect();
    for k in 0..m {
        let Some(con) = contraction(c, k) else {
            continue;
        };
        let id = c.features[k].id;
        if reach(con.cut).iter().any(|x| paired.contains(x)) && !(m > 1 && (k == 0 || k + 1 == m)) {
            continue;
        }
        let joint_adjacent = m > 1 && (k == 0 || k + 1 == m);
        let base = Plan {
            face: c.face,
            chosen: vec![id],
            cut: con.cut,
            delta_a: con.length,
            procedure: if matches!(con.cut, Cut::Inside(_)) {
                Procedure::FullHorizontal
            } else {
                Procedure::FullSlanted
            },
            score: scores[k],
            contraction_length: con.length,
            limit: None,
            reason: String::new(),
            allowances: Vec::new(),
            tie_distance: tie_distance(c, frame.half_angle, k),
            index: k,
            hole_close_with: None,
            start: None,
            extra_pieces: Vec::new(),
            chord: None,
            second_cut: None,
            hbp_score: None,
        };
        if joint_adjacent {
            // §8.1 end: a joint-adjacent feature is only brought down to T.
            let l = length(c, k);
            if l > t + e {
                let d = (l - t) / -con.rate;
                // judged after the potentials' limits (`limit_by_potentials`)
                finals.push(Plan {
                    delta_a: d,
                    procedure: Procedure::FinalPartial,
                    reason: format!("final partial contraction of joint-adjacent feature {id} to T (score {:.4}, contraction length {:.4})", scores[k], con.length),
                    ..base.clone()
                });
            }
            continue;
        }
        // the other feature in the reach of a vertex cut: does it reach T first (§9.3.1)?
        if let Cut::Vertex(j) = con.cut {
            let other = if j == k { j - 1 } else { j };
            if let Some(rate) = length_rate(c, other, con.cut) {
                let lo = length(c, other);
                let at_end = lo + rate * con.length;
                // vanishing together with the chosen one is a side effect, not a limit
                if rate < 0.0 && at_end < t - e && at_end.abs() > e {
                    let d = (lo - t) / -rate;
                    let oid = c.features[other].id;
                    if d > e && partial_then_hole_close(c, frame, con.cut, d, oid, params).is_ok() {
                        plans.push(Plan {
                            delta_a: d,
                            procedure: Procedure::ReachLimited,
                            limit: Some(d),
                            hole_close_with: Some(oid),
                            reason: format!(
                                "feature {id} (score {:.4}, contraction length {:.4}) has feature {oid} in its reach, which reaches T first: partial contraction by {d:.4}, then hole closing",
                                scores[k], con.length
                            ),
                            ..base.clone()
                        });
                    } else {
                        // a reach that cannot be closed: skipped (§9.3.1)
                        skipped.push((scores[k], format!("face {} feature {id}: feature {oid} in its reach reaches T first and its hole cannot be closed", c.face)));
                    }
                    continue;
                }
            }
        }
        let Some(cl) = close(c, frame, con.cut, con.length) else {
            continue;
        };
        let mut after = cl.after.clone();
        while !super::close::merge_neighbours(&mut after).is_empty() {}
        match judge(c, &after, frame.half_angle, t, alpha) {
            Ok(()) => {
                let side = cl.eliminated.iter().any(|x| *x != id);
                plans.push(Plan {
                    procedure: if side {
                        Procedure::SideEffect
                    } else {
                        base.procedure
                    },
                    reason: format!(
                        "feature {id}: score {:.4}, contraction length {:.4}: full contraction",
                        scores[k], con.length
                    ),
                    ..base.clone()
                });
            }
            // §8.1, Fig. 8.3: an angle below α between the new neighbours: contract to T and
            // close the hole with the neighbour whose chord reaches across; when that is not
            // possible the feature is skipped for the next (§9.3.1, test 21C).
            Err(Refusal::Angle {
                at_features,
                degrees,
            }) => {
                let d = (length(c, k) - t) / -con.rate;
                let why = format!("face {} feature {id}: full contraction leaves {degrees:.2}° < α between {} and {}", c.face, at_features.0, at_features.1);
                if d <= e {
                    skipped.push((scores[k], format!("{why}, and it is already at T")));
                    continue;
                }
                let before = plans.len();
                let mut nbrs: Vec<usize> = [k.wrapping_sub(1), k + 1]
                    .into_iter()
                    .filter(|&i| i < m)
                    .collect();
                // §8.1: "we take the neighbor with finite contraction length" — first; between
                // two such (the thesis is silent), the one with the lower upper end: its
                // chord reaches the other side
                nbrs.sort_by(|&x, &y| {
                    let infinite =
                        |i: usize| contraction(c, i).is_none_or(|h| !h.length.is_finite());
                    let top = |i: usize| c.vertices[i].y.max(c.vertices[i + 1].y);
                    infinite(x)
                        .cmp(&infinite(y))
                        .then(top(x).total_cmp(&top(y)))
                });
                for nb in nbrs {
                    let oid = c.features[nb].id;
                    if partial_then_hole_close(c, frame, con.cut, d, oid, params).is_ok() {
                        plans.push(Plan {
                            delta_a: d,
                            procedure: Procedure::PartialToT,
                            limit: Some(d),
                            hole_close_with: Some(oid),
                            reason: format!(
                                "feature {id} (score {:.4}, contraction length {:.4}): full contraction would leave {degrees:.2}° < α between {} and {}: partial contraction to T, then hole closing with feature {oid}",
                                scores[k], con.length, at_features.0, at_features.1
                            ),
                            ..base.clone()
                        });
                        break;
                    }
                }
                if plans.len() == before {
                    skipped.push((scores[k], format!("{why}, and no hole closing applies")));
                    stalled.push(Plan {
                        delta_a: d,
                        procedure: Procedure::PartialToT,
                        limit: Some(d),
                        reason: format!(
                            "feature {id} (score {:.4}, contraction length {:.4}): full contraction would leave {degrees:.2}° < α between {} and {} and no hole closing applies: partial contraction to T (§8.1), taken because no other contraction is left",
                            scores[k], con.length, at_features.0, at_features.1
                        ),
                        ..base.clone()
                    });
                }
            }
            // crossing itself or a joint: a potential may limit it (judged there)
            Err(_) => plans.push(Plan {
                procedure: base.procedure,
                reason: format!(
                    "feature {id}: score {:.4}, contraction length {:.4}",
                    scores[k], con.length
                ),
                ..base.clone()
            }),
        }
    }
    let mut limited = Vec::new();
    plans.extend(parent_child(c, frame, params, &scores));
    for p in plans {
        limit_by_potentials(c, frame, params, p, &mut limited, &mut skipped);
    }
    let mut kept = Vec::new();
    for p in limited {
        limit_by_overlap(c, frame, params, floor, p, &mut kept, &mut skipped);
    }
    if kept.is_empty() {
        let mut limited = Vec::new();
        for p in finals {
            limit_by_potentials(c, frame, params, p, &mut limited, &mut skipped);
        }
        for p in limited {
            limit_by_overlap(c, frame, params, floor, p, &mut kept, &mut skipped);
        }
    }
    let kept = without_short_tracks(c, frame, params, kept, &mut skipped);
    let mut stalled_kept = Vec::new();
    if kept.is_empty() {
        let mut limited = Vec::new();
        let mut ignored = Vec::new();
        for p in stalled {
            limit_by_potentials(c, frame, params, p, &mut limited, &mut ignored);
        }
        for p in limited {
            limit_by_overlap(c, frame, params, floor, p, &mut stalled_kept, &mut ignored);
        }
    }
    Ok(Offer {
        plans: kept,
        skipped,
        stalled: stalled_kept,
    })
}

/// Length of potential `p` after closing `c` at `cuts` (the vector keeps its vertex and the
/// line it ends on; both move with their groups, so the length is linear in δa).
fn potential_length_after(
    c: &FeatureCollection,
    frame: &FaceFrame,
    p: &Potential,
    cut: Cut,
    d: f64,
) -> Option<f64> {
    let v = close_vertices_at(c, &[(cut, d)])?;
    let s = c.s - frame.delta_s(d);
    let at = v[p.vertex];
    let dir = (p.to.x - p.from.x).signum();
    let x_end = match p.end {
        PotentialEnd::Feature(id) => {
            let k = c.features.iter().position(|f| f.id == id)?;
            let (a, b) = (v[k], v[k + 1]);
            if (a.y - b.y).abs() < crate::tolerance::ROUNDING {
                return None;
            }
            a.x + (b.x - a.x) * (at.y - a.y) / (b.y - a.y)
        }
        PotentialEnd::LeftJoint | PotentialEnd::RightJoint => {
            let h = s * frame.half_angle.dsin();
            let (o, jd) = if p.end == PotentialEnd::LeftJoint {
                (-h, c.left_joint)
            } else {
                (h, c.right_joint)
            };
            o + jd.x * at.y / jd.y
        }
    };
    Some((x_end - at.x) * dir)
}

/// The length a potential is limited to (§8.2: "potential ≥ T"), read in 3d. The feature
/// the potential leaves behind — the remaining gap, or the generated feature that replaces
/// the vector — is contracted later, and its contraction of δa moves its end vertices by
/// Δs = δa / (2 sin(λ/2)) along the face's edges: those tracks are arrises of the surface.
/// Left at T it would sweep tracks shorter than T wherever λ > 60° (7.07 mm for T = 1 cm
/// at a right-angled face). So the limit is the length whose contraction sweeps T,
/// T·max(1, 2 sin(λ/2)), where the potential still has that much (or is there already);
/// otherwise T (§8.2).
fn swept_t(frame: &FaceFrame, t: f64, length_now: f64, e: f64) -> f64 {
    let sweeps_t = t * (2.0 * frame.half_angle.dsin()).max(1.0);
    if length_now > sweeps_t - e {
        sweeps_t
    } else {
        t
    }
}

/// §8.2: no feature in the reach of a potential may be contracted so far that the potential
/// drops below T. The plan is kept, limited (OFP: partial contraction; HBP: partial, then the
/// vector becomes `g` closing the hole; ILP: partial, then shape extraction), or skipped.
fn limit_by_potentials(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    plan: Plan,
    out: &mut Vec<Plan>,
    skipped: &mut Vec<Skipped>,
) {
    let t = params.t;
    let e = eps(c);
    if plan.second_cut.is_some() {
        // parent–child: judged as a whole (the potentials' limits are not applied to two
        // simultaneous cuts; the checks still refuse any crossing)
        if simulate(c, frame, params, &plan).is_ok() {
            out.push(plan);
        }
        return;
    }
    let Some(plan) = limit_by_joints(c, frame, params, plan, skipped) else {
        return;
    };
    let field = FieldFrame::new(c, frame.half_angle, params.score_field);
    let mut best: Option<(f64, Potential)> = None;
    for p in potentials(c, frame.half_angle, &field) {
        let (Some(l0), Some(l1)) = (
            potential_length_after(c, frame, &p, plan.cut, 0.0),
            potential_length_after(c, frame, &p, plan.cut, 1.0),
        ) else {
            continue;
        };
        let rate = l1 - l0;
        if rate >= -crate::tolerance::NEAR_ZERO {
            continue;
        }
        let d = ((l0 - swept_t(frame, t, l0, e)) / -rate).max(0.0);
        if d < plan.delta_a - e
            && best
                .as_ref()
                .is_none_or(|b| d < b.0 - e || ((d - b.0).abs() <= e && p.score < b.1.score))
        {
            best = Some((d, p));
        }
    }
    let Some((d, p)) = best else {
        match simulate(c, frame, params, &plan) {
            Ok(_) => out.push(plan),
            Err(w) => match limit_by_overflow(c, frame, params, &plan) {
                Some(lim) => out.push(lim),
                None => skipped.push((
                    plan.score,
                    format!("face {} feature {}: {w}", c.face, plan.chosen[0]),
                )),
            },
        }
        return;
    };
    let id = plan.chosen[0];
    let name = match p.kind {
        PotentialKind::Hbp => "HBP",
        PotentialKind::Ofp => "OFP",
        PotentialKind::Ilp => "ILP",
    };
    let what = format!(
        "{name} from ({:.3}, {:.3}) of length {:.4}",
        p.from.x, p.from.y, p.length
    );
    let mut lim = Plan {
        delta_a: d,
        limit: Some(d),
        hole_close_with: None,
        ..plan.clone()
    };
    match (p.kind, p.end) {
        (PotentialKind::Ofp, _) => {
            if d <= e {
                skipped.push((
                    plan.score,
                    format!(
                        "face {} feature {id}: in the reach of the {what}, already at T",
                        c.face
                    ),
                ));
                return;
            }
            if let Some(track) = short_track(c, frame, params, &lim) {
                skipped.push((
                    plan.score,
                    format!(
                        "face {} feature {id}: in the reach of the {what}, within a track of T of it (a vertex would move {track:.4}, an arris below T)",
                        c.face
                    ),
                ));
                return;
            }
            lim.procedure = Procedure::OfpLimited;
            lim.reason = format!(
                "{}; limited by the {what}: contracted by {d:.4} until it is T",
                plan.reason
            );
        }
        (kind, PotentialEnd::Feature(sid)) => {
            lim.procedure = if kind == PotentialKind::Hbp {
                Procedure::HbpContraction
            } else {
                Procedure::IlpShapeExtraction
            };
            lim.chord = Some((p.vertex, sid, kind));
            if kind == PotentialKind::Hbp {
                lim.hbp_score = Some(p.score);
            }
            lim.reason = format!("{}; limited by the {what}: contracted by {d:.4} until it is T, then the vector becomes a generated feature", plan.reason);
        }
        _ => return,
    }
    match simulate(c, frame, params, &lim) {
        Ok(_) => out.push(lim),
        Err(w) => skipped.push((
            plan.score,
            format!(
                "face {} feature {id}: limited by the {what}, and then: {w}",
                c.face
            ),
        )),
    }
}

/// Beyond base line length zero an end feature is clipped by the other joint once the
/// joints' intersection point has passed its joint vertex (`close::clip_to_joints`), and it
/// shortens from then on. Like a potential (§8.2: "potential ≥ T"), this limits the
/// contraction to the δa at which the clipped end feature is T long (or to where the
/// vertex meets the joints' intersection point, when it is shorter than T already); the
/// overflow across the joint is what an OFP guards against, but no OFP stands here, hence
/// `JointLimited` (a final partial contraction stays `FinalPartial`). `None`: the plan is
/// skipped (already there).
fn limit_by_joints(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    plan: Plan,
    skipped: &mut Vec<Skipped>,
) -> Option<Plan> {
    let m = c.features.len();
    if m < 2 {
        return Some(plan);
    }
    let t = params.t;
    let e = eps(c);
    let s_full = c.s - frame.delta_s(plan.delta_a);
    if s_full >= 0.0 {
        return Some(plan);
    }
    let end_length = |d: f64, id: u32| -> Option<f64> {
        let cl = close(c, frame, plan.cut, d)?;
        let k = cl.after.features.iter().position(|f| f.id == id)?;
        Some(length(&cl.after, k))
    };
    let mut best: Option<(f64, u32)> = None;
    for (k, v) in [(0usize, 0usize), (m - 1, m)] {
        let id = c.features[k].id;
        let Some((s_meet, _)) = super::close::joints_meet_at_height(c, frame, c.vertices[v].y)
        else {
            continue;
        };
        if !(s_meet < c.s && s_meet > s_full) {
            continue;
        }
        let Some(l1) = end_length(plan.delta_a, id) else {
            continue;
        };
        if l1 >= t - e {
            continue;
        }
        // from the meeting on, both ends of the clipped feature move linearly in δa
        let d_meet = (c.s - s_meet) * 2.0 * frame.half_angle.dsin();
        let Some(l0) = end_length(d_meet, id) else {
            continue;
        };
        let d = if l0 <= t + e || l0 - l1 <= e {
            d_meet
        } else {
            d_meet + (l0 - t) / (l0 - l1) * (plan.delta_a - d_meet)
        };
        if best.is_none_or(|b| d < b.0) {
            best = Some((d, id));
        }
    }
    let Some((d, id)) = best else {
        return Some(plan);
    };
    let chosen = plan.chosen[0];
    if d <= e {
        skipped.push((plan.score, format!("face {} feature {chosen}: end feature {id} is clipped by the other joint beyond zero and already at T", c.face)));
        return None;
    }
    let procedure = if plan.procedure == Procedure::FinalPartial {
        Procedure::FinalPartial
    } else {
        Procedure::JointLimited
    };
    let reason = format!("{}; limited by the joints beyond zero: end feature {id} is clipped by the other joint, contracted by {d:.4} until it is T", plan.reason);
    Some(Plan {
        delta_a: d,
        limit: Some(d),
        procedure,
        reason,
        ..plan
    })
}

/// The shortest track (3d) of a vertex that a partial contraction `plan` moves, when it is
/// shorter than T: the step would sweep a strip narrower than T along that vertex's path,
/// an arris below T (docs/ALGORITHM.md, "Surface buildability"). None when no vertex moves
/// by less than T (or the plan does not keep the vertices, or cannot be simulated).
fn short_track(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    plan: &Plan,
) -> Option<f64> {
    let after = simulate(c, frame, params, plan).ok()?;
    if after.vertices.len() != c.vertices.len() {
        return None;
    }
    let size = crate::tolerance::size_of([c.s.abs(), crate::feature::analysis::scale(c)]);
    let still = crate::tolerance::weld_tolerance(size);
    c.vertices
        .iter()
        .zip(&after.vertices)
        .map(|(&v, &w)| (frame.point(after.s, w) - frame.point(c.s, v)).length())
        .filter(|&l| l > still)
        .fold(None, |m: Option<f64>, l| Some(m.map_or(l, |m| m.min(l))))
        .filter(|&l| crate::tolerance::is_short(l, params.t))
}

/// The limited partial steps `without_short_tracks` reads: those that stop a contraction
/// short of its full length at a limit of their own. The OFP limit reads its own plan,
/// before partial overlapping may limit it further (read after, a plan limited twice
/// leaves the face far short: param-roof-T0.05-a20's cap grew to 38 %). Partial
/// overlapping's limit is not read: read too, one corner of a real Rotterdam house was
/// refused (docs/ALGORITHM.md, "A limited step within a track of T"; not traced).
const TRACKED: &[Procedure] = &[
    Procedure::JointLimited,
    Procedure::OverflowLimited,
    Procedure::SeamStopLimited,
];

/// The plans without the limited steps (`TRACKED`) that would move a vertex by less than T
/// (`short_track`), each named in `skipped`: the face is at that limit, as §8.2 has a
/// potential at T.
fn without_short_tracks(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    plans: Vec<Plan>,
    skipped: &mut Vec<Skipped>,
) -> Vec<Plan> {
    plans
        .into_iter()
        .filter(|p| {
            if !TRACKED.contains(&p.procedure) {
                return true;
            }
            match short_track(c, frame, params, p) {
                Some(track) => {
                    skipped.push((p.score, format!("face {} feature {}: limited within a track of T (a vertex would move {track:.4}, an arris below T)", c.face, p.chosen[0])));
                    false
                }
                None => true,
            }
        })
        .collect()
}

/// Partial overlapping (§7.3, `overlap`): no contraction may carry the face's joint points
/// below its seam floor. A plain contraction that would is limited to the floor
/// (`OverlapLimited`); one with a hole closing, a chord or a second cut is skipped (its
/// follow-up was planned for the full δa).
fn limit_by_overlap(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    floor: Option<super::overlap::Floor>,
    plan: Plan,
    out: &mut Vec<Plan>,
    skipped: &mut Vec<Skipped>,
) {
    let Some(super::overlap::Floor {
        s: floor,
        seam_stop,
    }) = floor
    else {
        out.push(plan);
        return;
    };
    let e = eps(c);
    let max_da = (c.s - floor) / frame.delta_s(1.0);
    if plan.delta_a <= max_da + e {
        out.push(plan);
        return;
    }
    let id = plan.chosen[0];
    let (why, limited) = if seam_stop {
        (
            format!("face {} feature {id}: its joint point would run past the neighbour's stop on the seam by less than T (one point, not a gap shorter than T)", c.face),
            "limited at the neighbour's stop on the seam",
        )
    } else {
        (
            format!("face {} feature {id}: its joint point would run past the neighbour's closing point on the seam (partial overlapping, §7.3)", c.face),
            "limited by partial overlapping (§7.3)",
        )
    };
    if max_da <= e
        || plan.hole_close_with.is_some()
        || plan.chord.is_some()
        || plan.second_cut.is_some()
        || plan.start.is_some()
    {
        skipped.push((plan.score, why));
        return;
    }
    let lim = Plan {
        delta_a: max_da,
        limit: Some(plan.limit.map_or(max_da, |l| l.min(max_da))),
        procedure: if seam_stop {
            Procedure::SeamStopLimited
        } else {
            Procedure::OverlapLimited
        },
        reason: format!("{}; {limited}: contracted by {max_da:.4} until its joint point meets the neighbour's point on the seam", plan.reason),
        ..plan.clone()
    };
    if simulate(c, frame, params, &lim).is_ok() {
        out.push(lim);
        return;
    }
    // at the floor a feature would be shorter than T: stop where the first one is T (§8.1)
    let Some(moved) = close_vertices_at(c, &[(plan.cut, max_da)]) else {
        return;
    };
    let t = params.t;
    let to_t = (0..c.features.len())
        .filter_map(|k| {
            let (l0, l1) = (length(c, k), (moved[k + 1] - moved[k]).length());
            (l1 < t - e && l1 < l0 && l0 > t).then(|| max_da * (l0 - t) / (l0 - l1))
        })
        .fold(f64::INFINITY, f64::min);
    // Stopping short of the neighbour's stop, the joint point leaves the seam between the
    // two stops to the cap: an arris of that length. Two stops on a seam are one point or
    // at least T apart (docs/ALGORITHM.md, "Seam stops"), so a gap below T is widened to T:
    // the joint point moves along the seam by at least min(|left|, |right|) per unit s
    // (edge directions, scaled at a per-edge d).
    let per_s = frame.left.length().min(frame.right.length());
    let to_t = if seam_stop && to_t.is_finite() && per_s > 0.0 {
        let gap = (max_da - to_t) * frame.delta_s(1.0) * per_s;
        if gap < t - e {
            max_da - t / per_s / frame.delta_s(1.0)
        } else {
            to_t
        }
    } else {
        to_t
    };
    if to_t.is_finite() && to_t > e {
        let lim = Plan {
            delta_a: to_t,
            limit: Some(to_t),
            reason: format!(
                "{}; {limited} to {max_da:.4}, and to {to_t:.4} where a feature is T",
                plan.reason
            ),
            ..lim
        };
        if simulate(c, frame, params, &lim).is_ok() {
            out.push(lim);
            return;
        }
    }
    skipped.push((
        plan.score,
        format!("{why}, and no contraction up to it passes the checks"),
    ));
}

/// A contraction that would carry an inner vertex across a joint (`check::judge`,
/// Overflow) and that no OFP limits (the vertex is no external nose, Def. 7.5) is limited
/// like one: to the δa at which the vertex is T from that joint, measured horizontally
/// (§8.2 "potential ≥ T"; the distance is linear in δa for a vertex that does not slide).
/// Tried only for a plan that no potential limits and that the checks refuse; `None` when
/// no vertex overflows, it is at T already, or the limited plan is refused too.
fn limit_by_overflow(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    plan: &Plan,
) -> Option<Plan> {
    let m = c.features.len();
    if m < 2
        || plan.second_cut.is_some()
        || plan.hole_close_with.is_some()
        || plan.chord.is_some()
        || plan.start.is_some()
    {
        return None;
    }
    let t = params.t;
    let e = eps(c);
    let ha = frame.half_angle;
    // horizontal distances of the inner vertices from the two joints after closing by d
    let distances = |d: f64| -> Option<Vec<[f64; 2]>> {
        let v = close_vertices_at(c, &[(plan.cut, d)])?;
        let s = c.s - frame.delta_s(d);
        let h = s * ha.dsin();
        Some(
            (1..m)
                .map(|j| {
                    let p = v[j];
                    let xl = -h + c.left_joint.x * p.y / c.left_joint.y;
                    let xr = h + c.right_joint.x * p.y / c.right_joint.y;
                    [p.x - xl, xr - p.x]
                })
                .collect(),
        )
    };
    if c.left_joint.y.abs() < crate::tolerance::NEAR_ZERO
        || c.right_joint.y.abs() < crate::tolerance::NEAR_ZERO
    {
        return None;
    }
    let (d0, d1) = (distances(0.0)?, distances(plan.delta_a)?);
    let mut best: Option<(f64, usize)> = None;
    for (j, (a, b)) in d0.iter().zip(&d1).enumerate() {
        for side in 0..2 {
            let (l0, l1) = (a[side], b[side]);
            if l1 >= -e || l0 <= l1 + e {
                continue; // stays inside, or does not approach the joint
            }
            let d = ((l0 - t).max(0.0) / (l0 - l1)) * plan.delta_a;
            if best.is_none_or(|x| d < x.0) {
                best = Some((d, j + 1));
            }
        }
    }
    let (d, j) = best?;
    if d >= plan.delta_a - e || d <= e {
        return None;
    }
    let lim = Plan {
        delta_a: d,
        limit: Some(plan.limit.map_or(d, |l| l.min(d))),
        procedure: if plan.procedure == Procedure::FinalPartial { Procedure::FinalPartial } else { Procedure::OverflowLimited },
        reason: format!("{}; vertex {j} would cross a joint (overflow, no OFP at it): contracted by {d:.4} until it is T from the joint", plan.reason),
        ..plan.clone()
    };
    simulate(c, frame, params, &lim).is_ok().then_some(lim)
}

/// Apply a plan to a copy and judge the result (merges included).
pub fn simulate(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    plan: &Plan,
) -> Result<FeatureCollection, String> {
    let mut cuts = vec![(plan.cut, plan.delta_a)];
    cuts.extend(plan.second_cut);
    let cl = close_at(c, frame, &cuts).ok_or("parallel lines at the cut")?;
    if plan.hole_close_with.is_some() || plan.chord.is_some() {
        simple_before_follow_up(&cl.after)?;
    }
    let mut after = cl.after;
    if let Some(oid) = plan.hole_close_with {
        after = hole_close(&after, frame, oid, u32::MAX)?.0;
    }
    if let Some((j, sid, kind)) = plan.chord {
        if !cl.eliminated.is_empty() {
            return Err(format!(
                "the partial contraction eliminated {:?}",
                cl.eliminated
            ));
        }
        let pk = if kind == PotentialKind::Hbp {
            PieceKind::HoleClosing
        } else {
            PieceKind::Capping
        };
        after = chord_replace(&after, frame, j, sid, u32::MAX, pk)?.0;
    }
    while !super::close::merge_neighbours(&mut after).is_empty() {}
    judge(
        c,
        &after,
        frame.half_angle,
        params.t,
        params.alpha_deg.to_radians(),
    )
    .map_err(|r| r.describe())?;
    Ok(after)
}

/// The parent–child procedure (§8.2, Fig. 8.6): when nothing else in the face can advance,
/// a child (`k`) with contraction length ≤ its parent's (`p`, same id) is contracted fully and
/// the parent by the same δa, both at once: the features between them keep their place in the
/// face while both joints close in.
#[allow(clippy::needless_range_loop)] // k indexes features and scores alike
fn parent_child(
    c: &FeatureCollection,
    frame: &FaceFrame,
    params: &Params,
    scores: &[f64],
) -> Vec<Plan> {
    let m = c.features.len();
    let mut out = Vec::new();
    for k in 0..m {
        let Some(pair) = c.features[k].descriptor.child else {
            continue;
        };
        let Some(p) = (0..m).find(|&i| c.features[i].descriptor.parent == Some(pair)) else {
            continue;
        };
        let (Some(ck), Some(cp)) = (contraction(c, k), contraction(c, p)) else {
            continue;
        };
        if ck.length > cp.length + eps(c) {
            continue;
        }
        let reach_k = reach(ck.cut);
        if reach(cp.cut).iter().any(|x| reach_k.contains(x)) {
            continue;
        }
        let (kid, pid) = (c.features[k].id, c.features[p].id);
        let plan = Plan {
            face: c.face,
            chosen: vec![kid, pid],
            cut: ck.cut,
            delta_a: ck.length,
            procedure: Procedure::ParentChild,
            score: scores[k],
            contraction_length: ck.length,
            limit: None,
            reason: format!("parent–child pair {pair}: child {kid} contracted fully by {:.4}, parent {pid} by the same (its contraction length {:.4})", ck.length, cp.length),
            allowances: Vec::new(),
            tie_distance: tie_distance(c, frame.half_angle, k),
            index: k,
            hole_close_with: None,
            start: None,
            extra_pieces: Vec::new(),
            chord: None,
            second_cut: Some((cp.cut, ck.length)),
            hbp_score: None,
        };
        if simulate(c, frame, params, &plan).is_ok() {
            out.push(plan);
        }
    }
    out
}

/// The partial contraction before a hole closing or a chord (Figs. 8.3–8.5) is a step of its
/// own: its collection is logged and swept, and the follow-up closes the hole from it. Only
/// its features below T or its angle below α are the follow-up's to resolve; a polyline that
/// crosses itself there (a wall of the closing notch swept past an overhang of the other
/// side, which no potential guards because the ray from the overhang's vertex crosses the
/// open notch) is the "uncontrolled intersection of features" of §8.2: its swept pieces
/// and the hole-closing polygon cut from it overlap in 3d. Refused.
fn simple_before_follow_up(partial: &FeatureCollection) -> Result<(), String> {
    match crate::feature::analysis::self_intersection(partial) {
        Some((i, j)) => Err(Refusal::SelfIntersection {
            features: (partial.features[i].id, partial.features[j].id),
        }
        .describe()
            + " before the follow-up"),
        None => Ok(()),
    }
}

/// Simulate a partial contraction followed by the hole closing procedure with `oid`, and
/// judge the result (merges included). The id of the generated feature does not matter here.
pub fn partial_then_hole_close(
    c: &FeatureCollection,
    frame: &FaceFrame,
    cut: Cut,
    d: f64,
    oid: u32,
    params: &Params,
) -> Result<FeatureCollection, String> {
    let cl = close(c, frame, cut, d).ok_or("parallel lines at the cut")?;
    if !cl.eliminated.is_empty() {
        return Err(format!(
            "partial contraction eliminated {:?}",
            cl.eliminated
        ));
    }
    simple_before_follow_up(&cl.after)?;
    let (mut after, _) = hole_close(&cl.after, frame, oid, u32::MAX)?;
    while !super::close::merge_neighbours(&mut after).is_empty() {}
    judge(
        c,
        &after,
        frame.half_angle,
        params.t,
        params.alpha_deg.to_radians(),
    )
    .map_err(|r| r.describe())?;
    Ok(after)
}
