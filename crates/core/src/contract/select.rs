//! Selection (§8 intro, §8.1, §9.3.1): the candidates of one face with their scores,
//! contraction lengths and the procedure that would apply.

use super::check::{judge, Refusal};
use super::close::close;
use super::{ContractError, Procedure, SweptPiece};
use crate::config::Params;
use crate::feature::analysis::{contraction, eps, joints_intersection, length, length_rate, Cut};
use crate::feature::{preservation_scores, FeatureCollection};
use crate::skeleton::FaceFrame;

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
}

impl Plan {
    /// Lower score first; equal scores: nearer the base line; then by face and position.
    pub fn better_than(&self, other: &Plan) -> bool {
        let tol = 1e-9 * self.score.abs().max(other.score.abs()).max(1.0);
        if (self.score - other.score).abs() > tol {
            return self.score < other.score;
        }
        let dt = 1e-9 * self.tie_distance.abs().max(other.tie_distance.abs()).max(1.0);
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
pub fn candidates(c: &FeatureCollection, frame: &FaceFrame, params: &Params, _next_id: &mut u32) -> Result<Vec<Plan>, ContractError> {
    let m = c.features.len();
    if m == 0 {
        return Ok(Vec::new());
    }
    let alpha = params.alpha_deg.to_radians();
    let t = params.t;
    let e = eps(c);
    let scores = preservation_scores(c, frame.half_angle, params.score_field);
    let mut plans = Vec::new();
    let mut finals = Vec::new();
    for k in 0..m {
        let Some(con) = contraction(c, k) else { continue };
        let id = c.features[k].id;
        let joint_adjacent = m > 1 && (k == 0 || k + 1 == m);
        let base = Plan {
            face: c.face,
            chosen: vec![id],
            cut: con.cut,
            delta_a: con.length,
            procedure: if matches!(con.cut, Cut::Inside(_)) { Procedure::FullHorizontal } else { Procedure::FullSlanted },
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
        };
        if joint_adjacent {
            // §8.1 end: a joint-adjacent feature is only brought down to T.
            let l = length(c, k);
            if l > t + e {
                let d = (l - t) / -con.rate;
                if let Some(cl) = close(c, frame, con.cut, d) {
                    if judge(c, &cl.after, frame.half_angle, t, alpha).is_ok() {
                        finals.push(Plan {
                            delta_a: d,
                            procedure: Procedure::FinalPartial,
                            reason: format!("final partial contraction of joint-adjacent feature {id} to T (score {:.4}, contraction length {:.4})", scores[k], con.length),
                            ..base.clone()
                        });
                    }
                }
            }
            continue;
        }
        // the other feature in the reach of a vertex cut: does it reach T first (§9.3.1)?
        if let Cut::Vertex(j) = con.cut {
            let other = if j == k { j - 1 } else { j };
            if let Some(rate) = length_rate(c, other, con.cut) {
                let lo = length(c, other);
                let at_end = lo + rate * con.length;
                if at_end < t - e && rate < 0.0 {
                    let d = (lo - t) / -rate;
                    if d > e {
                        let oid = c.features[other].id;
                        plans.push(Plan {
                            delta_a: d,
                            procedure: Procedure::PartialToT,
                            limit: Some(d),
                            hole_close_with: Some(oid),
                            reason: format!(
                                "feature {id} (score {:.4}, contraction length {:.4}) has feature {oid} in its reach, which reaches T first: partial contraction by {d:.4}, then hole closing",
                                scores[k], con.length
                            ),
                            ..base.clone()
                        });
                        continue;
                    }
                }
            }
        }
        let Some(cl) = close(c, frame, con.cut, con.length) else { continue };
        let mut after = cl.after.clone();
        while !super::close::merge_neighbours(&mut after).is_empty() {}
        match judge(c, &after, frame.half_angle, t, alpha) {
            Ok(()) => {
                let side = cl.eliminated.iter().any(|x| *x != id);
                plans.push(Plan {
                    procedure: if side { Procedure::SideEffect } else { base.procedure },
                    reason: format!("feature {id}: lowest score {:.4}, contraction length {:.4}: full contraction", scores[k], con.length),
                    ..base.clone()
                });
            }
            // §9.3.1 (test 21C): skipped for the next feature; the refusal is logged there.
            Err(Refusal::Angle { .. }) | Err(Refusal::Short { .. }) => {}
            Err(_) => {}
        }
    }
    if plans.is_empty() {
        Ok(finals)
    } else {
        Ok(plans)
    }
}
