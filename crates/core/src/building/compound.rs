//! Compound corners (docs/ALGORITHM.md, "Real buildings", "Compound corners"): two
//! corners joined by an edge shorter than both ask are one construction problem. Solved
//! by a *per-edge d* (§7.3's segment planes through T + d_i·e_i, `CornerSkeleton::scales`)
//! where the corner's composition then keeps every section whole (`per_edge_d`); the
//! reading of each face of the short edge (§7.1's joints as the straight skeleton of the
//! face polygon, `classify`) names the class of those that are still refused.

use crate::geom::DetMath;
use crate::skeleton::extract::BuildingSkeleton;

/// How one face of the short edge e (from corner A to corner B) reads near e, by its
/// interior angles α_A, α_B at the two corners: moving every edge of the face inwards by
/// h, e changes length by −h·(cot(α_A/2) + cot(α_B/2)) (§7.1's joints: the face polygon's
/// straight skeleton).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FaceReading {
    /// Both corners turn the same way and e shortens: its arcs meet at the *edge event*
    /// `depth` = |e| / (cot(α_A/2) + cot(α_B/2)) (a low wall, a narrow building part: e
    /// between two edges at 90° meets at |e|/2; the face's two neighbouring edges then
    /// share one joint, or run side by side as a band when they are parallel).
    Event { depth: f64 },
    /// One corner convex and one re-entrant in the face (cot(α_A/2) + cot(α_B/2) ≤ 0 with
    /// α_A < 180° < α_B or the other way): a step, e's collection never vanishes (a reflex
    /// event where its neighbours are not parallel).
    Step,
    /// Both corners re-entrant in the face: e grows inwards, no event.
    Widens,
    /// The face's angle at one of the corners is not known (no such face there).
    Open,
}

/// The class of the compound corner of corners A and B along edge e: the reading of each
/// of e's two faces.
#[derive(Debug, Clone, PartialEq)]
pub struct CompoundClass {
    pub edge: u32,
    pub faces: Vec<(u32, FaceReading)>,
}

impl CompoundClass {
    /// The class in words, face by face.
    pub fn describe(&self) -> String {
        let e = self.edge;
        self.faces
            .iter()
            .map(|(f, r)| match r {
                FaceReading::Event { depth } => format!(
                    "in face {f} edge {e} vanishes at the edge event {depth:.4} m deep (both corners turn the same way)"
                ),
                FaceReading::Step => format!(
                    "in face {f} edge {e} is a step (one corner convex, one re-entrant in the face)"
                ),
                FaceReading::Widens => {
                    format!("in face {f} edge {e} widens (both corners re-entrant in the face)")
                }
                FaceReading::Open => format!("face {f}: its angle at one of the corners is not known"),
            })
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// The interior angle of building face `f` at corner `c`, in [0, 2π): counter-clockwise
/// about the face's outward normal from the corner's written edge k to edge k + 1, face k
/// being `f` (as `skeleton::corner::reflex_faces_of` reads it).
fn interior_angle(b: &BuildingSkeleton, c: u32, f: u32) -> Option<f64> {
    let corner = b.corners.get(c as usize)?;
    let n = b.faces.get(f as usize)?.normal;
    let edges = &corner.skeleton.edges;
    let k = corner.faces.iter().position(|&x| x == Some(f))?;
    let (a, bb) = (*edges.get(k)?, *edges.get((k + 1) % edges.len())?);
    let angle = n.dot(a.cross(bb)).datan2(a.dot(bb));
    Some(if angle < 0.0 {
        angle + std::f64::consts::TAU
    } else {
        angle
    })
}

/// Read each face of edge `e` between corners `a` and `o` (docs/ALGORITHM.md, "Compound
/// corners").
pub fn classify(b: &BuildingSkeleton, e: u32, a: u32, o: u32) -> CompoundClass {
    let mut faces = Vec::new();
    let Some(edge) = b.edges.get(e as usize) else {
        return CompoundClass { edge: e, faces };
    };
    for &f in &edge.faces {
        let reading = match (interior_angle(b, a, f), interior_angle(b, o, f)) {
            (Some(alpha_a), Some(alpha_b)) => {
                let cot_half = |x: f64| {
                    let (sin, cos) = (0.5 * x).dsin_cos();
                    cos / sin
                };
                let rate = cot_half(alpha_a) + cot_half(alpha_b);
                let pi = std::f64::consts::PI;
                if alpha_a > pi && alpha_b > pi {
                    FaceReading::Widens
                } else if rate > crate::tolerance::NEAR_ZERO && alpha_a < pi && alpha_b < pi {
                    FaceReading::Event {
                        depth: edge.length / rate,
                    }
                } else {
                    FaceReading::Step
                }
            }
            _ => FaceReading::Open,
        };
        faces.push((f, reading));
    }
    CompoundClass { edge: e, faces }
}

/// Rounds of the per-edge d: each measures the pieces' reach on the composition at the
/// current d's and takes back each edge's d that overran its share.
const REACH_ROUNDS: usize = 16;

/// The share of an edge a settling round aims at (what the reach's small growth between
/// rounds may take up).
const SETTLE: f64 = 0.98;

/// What limits a compound corner's d on one of its edges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Limit {
    /// The corner's share of the edge (d + the pieces' reach beyond it stay within it).
    Share(f64),
    /// A short edge split by need (docs/ALGORITHM.md, "The split by need"): the corner's
    /// share and its least d there, below which its composition cuts a section, so d on
    /// the edge is never taken back below it.
    ByNeed { share: f64, least: f64 },
    /// An edge ending open, shorter than the corner asks: d is the corner's need there
    /// (its segment plane past the open end, docs/ALGORITHM.md "Corners past the open end").
    Pinned(f64),
    /// A virtual flat edge: no limit of its own.
    Free,
}

/// A corner's d and, for a compound corner (an edge to another corner shorter than both
/// ask), its per-edge factors of d in normalised order (empty: one d on every edge).
#[derive(Debug, Clone)]
pub struct CornerD {
    pub d: f64,
    pub scales: Vec<f64>,
}

/// An edge from the corner to another corner, shorter than both ask at one d each.
#[derive(Debug, Clone)]
pub(super) struct Short {
    /// Its normalised index at the corner.
    pub(super) index: usize,
    /// The building edge and the corner at its other end.
    pub(super) edge: u32,
    pub(super) other: u32,
    pub(super) length: f64,
    /// The refusal that stands if no per-edge d fits.
    pub(super) refusal: String,
}

/// The corner a per-edge d is sought for, as `per_edge_d` reads it: per normalised edge
/// its building edge, whether it is virtual and what limits d on it; `short` names each
/// short edge; `most` is the corner tool's generous d; `fit` composes the corner at per-edge
/// factors and d and gives the reach of its pieces beyond each edge's d when every
/// section stays whole.
pub(super) struct Compound<'a, F: Fn(&[f64], f64) -> Option<Vec<f64>>> {
    pub(super) edges: &'a [u32],
    pub(super) virtual_edge: &'a [bool],
    pub(super) limits: &'a [Limit],
    pub(super) short: &'a [Short],
    pub(super) most: f64,
    pub(super) t: f64,
    pub(super) fit: F,
}

/// The per-edge d of a compound corner (docs/ALGORITHM.md, "Compound corners"): on every
/// edge as much as its share allows (at most `most`), the share less the reach of the
/// pieces beyond it, measured on the composition at those d and taken back until every
/// edge's pieces stay within its share. Solved when that composition keeps every section
/// whole (the check of the measured need); else the compound's refusal with the per-edge
/// d tried and why it does not fit. Larger d on the other edges only help: in a face, the
/// proper parts of its two details stay apart iff w_i/d_j + w_j/d_i ≤ sin λ.
pub(super) fn per_edge_d<F: Fn(&[f64], f64) -> Option<Vec<f64>>>(
    c: &Compound<'_, F>,
) -> Result<CornerD, String> {
    let n = c.edges.len();
    let refusal = c
        .short
        .iter()
        .map(|s| s.refusal.as_str())
        .collect::<Vec<_>>()
        .join("; ");
    let refuse = |d_i: &[f64], why: &str| {
        let tried = (0..n)
            .filter(|&i| !c.virtual_edge[i])
            .map(|i| format!("{:.4} m on edge {}", d_i[i], c.edges[i]))
            .collect::<Vec<_>>()
            .join(", ");
        format!("{refusal}; a per-edge d ({tried}) {why}: not solved (not implemented yet)")
    };
    settle(c, first_guess(c), None)
        .map(|(plan, _)| plan)
        .map_err(|(d_i, why)| refuse(&d_i, &why))
}

/// The rounds of `per_edge_d` from the per-edge d `d_i`: compose, measure the pieces'
/// reach and take back each edge's d that overran its share (`held`, whose share is being
/// measured, is not taken back). The plan and the reach beyond each edge's d; else the d
/// last tried and why they do not fit.
fn settle<F: Fn(&[f64], f64) -> Option<Vec<f64>>>(
    c: &Compound<'_, F>,
    mut d_i: Vec<f64>,
    held: Option<usize>,
) -> Result<(CornerD, Vec<f64>), (Vec<f64>, String)> {
    let n = c.edges.len();
    for _ in 0..REACH_ROUNDS {
        if let Some(i) = (0..n).find(|&i| !crate::tolerance::long_enough(d_i[i], c.t)) {
            let why = format!(
                "leaves less than T on edge {} once its pieces' reach is taken",
                c.edges[i]
            );
            return Err((d_i, why));
        }
        let d = d_i.iter().copied().fold(0.0, f64::max);
        let scales: Vec<f64> = d_i.iter().map(|x| x / d).collect();
        let Some(reach) = (c.fit)(&scales, d) else {
            let why = "does not compose with every detail's section whole (the details' proper parts overlap in a face of the short edge)".to_string();
            return Err((d_i, why));
        };
        let mut settled = true;
        for i in (0..n).filter(|&i| Some(i) != held) {
            let (share, least) = match c.limits[i] {
                Limit::Share(share) => (share, 0.0),
                Limit::ByNeed { share, least } => (share, least),
                Limit::Pinned(_) | Limit::Free => continue,
            };
            if d_i[i] + reach[i] > share + crate::tolerance::weld_tolerance(share.max(d)) {
                if d_i[i] <= least {
                    let why = format!(
                        "reaches past its share of edge {} at its least d there",
                        c.edges[i]
                    );
                    return Err((d_i, why));
                }
                // The reach grows about as the edge's d does: take d back so that
                // d + reach would fill the share at the measured ratio.
                d_i[i] = (d_i[i] * share / (d_i[i] + reach[i]) * SETTLE).max(least);
                settled = false;
            }
        }
        if settled {
            return Ok((CornerD { d, scales }, reach));
        }
    }
    let why = "does not settle: its pieces' reach keeps moving past an edge's share".to_string();
    Err((d_i, why))
}

/// The first guess of the per-edge d: each share filled. The reach measured at one d does
/// not hold here (a smaller d on a short edge shrinks it: a point outside the face lands
/// about |x|·d_i/d_j beyond d_i, not |x|·tan(λ/2) beyond d), so it is measured at these d
/// and each d taken back by it (`per_edge_d`).
fn first_guess<F: Fn(&[f64], f64) -> Option<Vec<f64>>>(c: &Compound<'_, F>) -> Vec<f64> {
    (0..c.edges.len())
        .map(|i| match c.limits[i] {
            Limit::Share(share) | Limit::ByNeed { share, .. } => c.most.min(SETTLE * share),
            Limit::Pinned(need) => need,
            Limit::Free => c.most,
        })
        .collect()
}

/// Bisection steps of the least share: the short edge's length shrinks to 1/1024 of itself.
const LEAST_STEPS: usize = 10;

/// What the corner needs of its short edge `i` (of length `length`) at a per-edge d, its
/// other edges at their first guess (docs/ALGORITHM.md, "Compound corners", "The split by
/// need"): the least d_i at which the composition keeps every section whole, found by
/// bisection between T and the whole edge (fit is monotone in d_i: in each face of the
/// edge the details' proper parts stay apart iff w_i/d_j + w_j/d_i ≤ sin λ, and a larger
/// d_i only widens that gap), and d_i + the pieces' reach beyond it there, the share of the
/// edge it takes. None when even the whole edge does not fit.
pub(super) fn least_share<F: Fn(&[f64], f64) -> Option<Vec<f64>>>(
    c: &Compound<'_, F>,
    i: usize,
    length: f64,
) -> Option<(f64, f64)> {
    let guess = first_guess(c);
    // The corner settled with d_i = x on the short edge: its other edges taken back as far
    // as their pieces' reach asks, as `per_edge_d` will.
    let at = |x: f64| {
        let mut d_i = guess.clone();
        d_i[i] = x;
        settle(c, d_i, Some(i)).ok().map(|(_, reach)| reach[i])
    };
    let (mut lo, mut hi) = (c.t, c.most.min(SETTLE * length));
    if lo >= hi || hi.is_nan() {
        return None;
    }
    let mut reach = at(hi)?;
    if let Some(r) = at(lo) {
        return Some((lo, lo + r));
    }
    for _ in 0..LEAST_STEPS {
        let mid = 0.5 * (lo + hi);
        match at(mid) {
            Some(r) => {
                hi = mid;
                reach = r;
            }
            None => lo = mid,
        }
    }
    Some((hi, hi + reach))
}

/// What the least shares of short edge `s` (`least_share` of this corner and of the other:
/// (least d, least share)) say of why no per-edge d fits (docs/ALGORITHM.md, "Compound
/// corners", "The split by need"): a corner that does not compose with every section
/// whole even with the whole edge (where the edge is narrower than its neighbours' details
/// reach into its faces: a face narrower than its edges' details), or two least shares
/// that exceed the edge's length together; None when they would fit.
pub(super) fn least_shares_say(
    s: &Short,
    mine: Option<(f64, f64)>,
    theirs: Option<(f64, f64)>,
) -> Option<String> {
    let whole = |who: String| {
        format!(
            "{who} does not compose with every section whole even with the whole of edge {} ({:.4} m; its other edges as the asks share them)",
            s.edge, s.length
        )
    };
    match (mine, theirs) {
        (Some((_, a)), Some((_, b))) if a + b <= s.length => None,
        (Some((_, a)), Some((_, b))) => Some(format!(
            "at a per-edge d this corner takes at least {a:.4} m of edge {} and corner {} at least {b:.4} m, together more than its {:.4} m",
            s.edge, s.other, s.length
        )),
        (None, _) => Some(whole("this corner".to_string())),
        (_, None) => Some(whole(format!("corner {}", s.other))),
    }
}
