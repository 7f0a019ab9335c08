//! Solve every corner of a building with its edges' details (the building's second step): one
//! `CornerConfig` per corner, d chosen per corner, `pipeline::solve_config`.

use serde::Serialize;

use crate::geom::DetMath;

use super::config::{BuildingConfig, EdgeAssign};
use crate::config::{
    AssignRef, CornerConfig, DetailKey, ExplicitSkeleton, MirroredAssign, SkeletonSpec,
    CORNER_FORMAT,
};
use crate::skeleton::extract::BuildingSkeleton;
use crate::skeleton::CornerSkeleton;
use crate::Solved;

/// A solved corner, in the normalised skeleton order, with the building's names for its
/// edges and faces.
#[derive(Debug, Clone)]
pub struct SolvedCorner {
    pub corner: u32,
    pub solved: Solved,
    /// Per normalised skeleton edge: the building edge.
    pub edges: Vec<u32>,
    /// Per normalised skeleton face: the building face, when known.
    pub faces: Vec<Option<u32>>,
}

/// What happened at one corner (the summary lists every corner).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CornerOutcome {
    pub corner: u32,
    pub solved: bool,
    pub d: Option<f64>,
    pub vertices: usize,
    pub triangles: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub kind: Option<crate::ErrorKind>,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub message: Option<String>,
}

fn failed(corner: u32, d: Option<f64>, kind: crate::ErrorKind, message: String) -> CornerOutcome {
    CornerOutcome {
        corner,
        solved: false,
        d,
        vertices: 0,
        triangles: 0,
        kind: Some(kind),
        message: Some(message),
    }
}

/// The assignment of every building edge: `config.assign` (or `defaults` where it has no
/// entry), then `config.overrides` in order.
pub fn effective_assignment(config: &BuildingConfig, defaults: &[EdgeAssign]) -> Vec<EdgeAssign> {
    let mut out: Vec<EdgeAssign> = defaults.to_vec();
    for a in config.assign.iter().chain(config.overrides.iter()) {
        if let Some(slot) = out.get_mut(a.edge as usize) {
            *slot = a.clone();
        }
    }
    out
}

/// The part of a detail that the contraction works on: every contour point except the
/// outer points of its two free ends. The free ends continue the faces' layers (§6.3 joins
/// them, extended or clipped, with the neighbouring edge's); how long they are drawn says
/// nothing about the space the corner needs.
fn proper_points(detail: &crate::detail::Detail) -> impl Iterator<Item = glam::DVec2> + '_ {
    detail.contours.iter().flat_map(|c| {
        let n = c.points.len();
        c.points
            .iter()
            .enumerate()
            .filter(move |(k, _)| *k > 0 && *k + 1 < n)
            .map(|(_, p)| *p)
    })
}

/// How far a detail's proper points (`proper_points`: without its free ends) take up
/// the face on each side of its edge, `[axis 1's face, axis 2's face]`: the largest
/// in-face coordinate w = (along the axis) + (depth inside the building below that face),
/// both counted where positive, each point in the face of its side of the outward
/// bisector of the axes (as `reach_beyond_d`). The depth term stands for the joint of
/// the face's other edge, which runs into the building at 45° in a face of 90° (exact
/// there, an over-estimate for wider wedges).
pub fn in_face_extent(detail: &crate::detail::Detail, theta: f64) -> [f64; 2] {
    let (half_sin, half_cos) = (0.5 * theta).dsin_cos();
    let (sin, cos) = theta.dsin_cos();
    let a2 = glam::DVec2::new(cos, -sin);
    // Inward normal of axis 2's face (axis 2 turned towards the building's wedge).
    let n2 = glam::DVec2::new(sin, cos);
    let mut w = [0.0f64; 2];
    for p in proper_points(detail) {
        if half_cos * p.y + half_sin * p.x >= 0.0 {
            w[0] = w[0].max(p.x.max(0.0) + (-p.y).max(0.0));
        } else {
            w[1] = w[1].max(p.dot(a2).max(0.0) + p.dot(n2).max(0.0));
        }
    }
    w
}

/// The smallest d a corner's details need (§4, "enough space for all details to be
/// intersected"; docs/ALGORITHM.md, "The building", step 2): in face i of angle λ, at
/// distance d, the base line is 2·d·sin(λ/2) long and a point at in-face distance w from
/// its edge lands w / cos(λ/2) along it from the edge's end, so the two details of the
/// face keep their proper parts apart iff w_i + w_{i+1} ≤ d·sin λ. Need = the largest
/// (w_i + w_{i+1}) / sin λ_i over the corner's faces, plus T. (The old bound, twice the
/// largest distance of any proper point from v0, is this for a box corner whose details
/// reach as far into both faces as they reach from v0.)
pub fn needed_d_by_face(
    skeleton: &CornerSkeleton,
    virtual_edge: &[bool],
    mirrors: &[bool],
    details: &[crate::detail::Detail],
    t: f64,
) -> f64 {
    let n = virtual_edge.len();
    let ext: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            if virtual_edge[i] {
                [0.0; 2]
            } else {
                in_face_extent(&details[i], skeleton.theta(i))
            }
        })
        .collect();
    // Face i lies after edge i (axis 1's face unless mirrored) and before edge i+1 (axis
    // 2's face unless mirrored).
    let after = |i: usize| if mirrors[i] { ext[i][1] } else { ext[i][0] };
    let before = |i: usize| if mirrors[i] { ext[i][0] } else { ext[i][1] };
    let mut need = 0.0f64;
    for i in 0..n {
        let j = (i + 1) % n;
        let w = after(i) + before(j);
        if w <= 0.0 {
            continue;
        }
        let sin = skeleton.face_angle(i).dsin().abs();
        if sin <= crate::tolerance::EPS_ANGLE {
            return f64::INFINITY; // a flat or folded face: its base line has no room
        }
        need = need.max(w / sin);
    }
    need + t
}

/// How far beyond d a corner's pieces reach along edge `i`: a detail point at in-face
/// distance x from the edge (x < 0: outside the face, e.g. a coping's overhang) lands on
/// the face's segment plane at d − x·tan(λ/2) along the edge ("Frames": the segment
/// plane is (q − T)·b = s·cos(λ/2), b the face's bisector). Each point counts in the face
/// of its side of the outward bisector of the axes (§6.2, the split), x measured along
/// that side's axis; the larger face angle of the two is taken (mirror-independent).
pub fn reach_beyond_d(detail: &crate::detail::Detail, theta: f64, lambda: [f64; 2]) -> f64 {
    let (half_sin, half_cos) = (0.5 * theta).dsin_cos();
    let a2 = glam::DVec2::new(theta.dcos(), -theta.dsin());
    let out = detail
        .contours
        .iter()
        .flat_map(|c| c.points.iter())
        .map(|p| {
            if half_cos * p.y + half_sin * p.x >= 0.0 {
                -p.x
            } else {
                -p.dot(a2)
            }
        })
        .fold(0.0, f64::max);
    out * (0.5 * lambda[0].max(lambda[1])).dtan()
}

/// What a corner asks of its edges: `need` (the smallest d it needs, the same d on every
/// edge: `Demand::of` bounds it per face, `measured_demand` measures it on the
/// composition) and per normalised skeleton edge how far its pieces reach beyond d (0 on a
/// virtual flat edge).
#[derive(Debug, Clone)]
pub struct Demand {
    pub need: f64,
    pub reach: Vec<f64>,
}

impl Demand {
    fn of(
        skeleton: &CornerSkeleton,
        virtual_edge: &[bool],
        mirrors: &[bool],
        details: &[crate::detail::Detail],
        t: f64,
    ) -> Demand {
        let n = virtual_edge.len();
        let reach = (0..n)
            .map(|i| {
                if virtual_edge[i] {
                    return 0.0;
                }
                let lambda = [skeleton.face_angle(i), skeleton.face_angle(i + n - 1)];
                reach_beyond_d(&details[i], skeleton.theta(i), lambda)
            })
            .collect();
        Demand {
            need: needed_d_by_face(skeleton, virtual_edge, mirrors, details, t),
            reach,
        }
    }
}

/// The composition of `config` at `d` when every face's join keeps both details' sections
/// whole (`pipeline::compose_config_fit`: no face cut a detail before its free end) and
/// no edge's section lies inside another edge's sweep (`sections::sections_clear`: at an
/// inner corner, each wall's section beyond the other edge's overhang into the notch).
fn fit_at(config: &CornerConfig, d: f64) -> Option<crate::compose::Composition> {
    let mut c = config.clone();
    c.params.d = Some(d);
    match crate::pipeline::compose_config_fit(&c, "") {
        // A crossing shallower than T is not counted: the corner's pieces inside it are
        // only approximated (`sections_clear`), and T is the shortest feature the
        // contraction builds (§7.3).
        Ok((composition, cut)) if cut.is_empty() => {
            super::sections::sections_clear(&composition, c.params.t).then_some(composition)
        }
        _ => None,
    }
}

/// Does the corner fit at `d` (`fit_at`: every section whole and clear of the other
/// edges' sweeps)? What the measured need is the least of (`corner_demand`).
pub fn corner_fits(config: &CornerConfig, d: f64) -> bool {
    fit_at(config, d).is_some()
}

/// How far beyond d the composition's pieces reach along each edge, measured on its
/// collections at s = d: the largest (p − top)·e_i − d over the vertices of the two faces
/// of edge i (face i and face i−1), where p is the vertex in 3d (`FaceFrame::point`); with
/// a per-edge d (`CornerSkeleton::scales`) beyond that edge's own d, k_i·d.
fn measured_reach(c: &crate::compose::Composition, virtual_edge: &[bool]) -> Vec<f64> {
    let k = &c.skeleton;
    let n = k.n();
    (0..n)
        .map(|i| {
            if virtual_edge[i] {
                return 0.0;
            }
            let e = k.edges[i];
            let d_i = c.d * k.scale(i);
            [i, (i + n - 1) % n]
                .iter()
                .filter_map(|&f| c.collections.get(f))
                .flat_map(|col| {
                    let frame = k.face_frame(col.face as usize);
                    col.vertices
                        .iter()
                        .map(move |&v| (frame.point(col.s, v) - k.top).dot(e) - d_i)
                })
                .fold(0.0, f64::max)
        })
        .collect()
}

/// Bisection steps of the measured need: the bracket (at most `compose::default_d`, about
/// 2 m for the library's details) shrinks to 1/1024 of itself, about 2 mm.
const NEED_STEPS: usize = 10;

/// The demand measured on the composition itself (docs/ALGORITHM.md, "Real buildings"):
/// the smallest d at which the corner composes with every section whole (`fit_at`),
/// found by bisection between T and the first of `analytic.need`, `upper` that fits, and
/// the reach of its pieces beyond d measured on that composition (`measured_reach`). When
/// neither bound fits, the analytic demand (the solve then names the failure).
fn measured_demand(
    config: &CornerConfig,
    virtual_edge: &[bool],
    analytic: &Demand,
    upper: f64,
) -> Demand {
    // A pure function of the corner's configuration (its d unset): remembered, since every
    // corner's d asks for its neighbours' demands too (`corner_d`).
    thread_local! {
        static MEMO: std::cell::RefCell<std::collections::HashMap<String, Demand>> =
            std::cell::RefCell::new(std::collections::HashMap::new());
    }
    let Ok(key) = serde_json::to_string(config) else {
        return measure_demand(config, virtual_edge, analytic, upper);
    };
    if let Some(d) = MEMO.with(|m| m.borrow().get(&key).cloned()) {
        return d;
    }
    let d = measure_demand(config, virtual_edge, analytic, upper);
    MEMO.with(|m| {
        let mut m = m.borrow_mut();
        if m.len() >= MEMO_CORNERS {
            m.clear();
        }
        m.insert(key, d.clone());
    });
    d
}

/// Corners whose measured demand is remembered (a few buildings' worth).
const MEMO_CORNERS: usize = 4096;

fn measure_demand(
    config: &CornerConfig,
    virtual_edge: &[bool],
    analytic: &Demand,
    upper: f64,
) -> Demand {
    let start = [analytic.need, upper]
        .into_iter()
        .filter(|d| d.is_finite() && *d > 0.0)
        .find_map(|d| fit_at(config, d).map(|c| (d, c)));
    let Some((mut hi, mut best)) = start else {
        return analytic.clone();
    };
    let top = hi;
    // Below T the corner's own pieces along its edges (d long at the base line) are
    // shorter than the shortest buildable segment.
    let floor = config.params.t.min(hi);
    if let Some(c) = fit_at(config, floor) {
        return Demand {
            need: floor,
            reach: measured_reach(&c, virtual_edge),
        };
    }
    let mut lo = floor;
    // Fit is monotone in d where the two proper parts of a face are apart along its base
    // line (they move apart by sin(λ/2) per unit of d, the joins only touch the free
    // ends); where it is not, a d between the found one and the bracket's top is checked
    // too, and the bisection is taken again above any that does not fit.
    for _ in 0..3 {
        for _ in 0..NEED_STEPS {
            let mid = 0.5 * (lo + hi);
            match fit_at(config, mid) {
                Some(c) => {
                    hi = mid;
                    best = c;
                }
                None => lo = mid,
            }
        }
        let unfit = (1..4)
            .rev()
            .map(|k| hi + (top - hi) * k as f64 / 4.0)
            .find(|&d| fit_at(config, d).is_none());
        match unfit {
            Some(d) => {
                lo = d;
                hi = top;
                best = match fit_at(config, top) {
                    Some(c) => c,
                    None => return analytic.clone(),
                };
            }
            None => break,
        }
    }
    Demand {
        need: hi,
        reach: measured_reach(&best, virtual_edge),
    }
}

/// What corner `ci` asks of its edges (`Demand`, measured on its composition) and the
/// corner configuration it is measured on (d unset), with its building edge per
/// normalised skeleton edge.
pub fn corner_demand(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    ci: u32,
) -> Result<(Demand, CornerConfig, Vec<u32>), Failed> {
    let p = prepare(b, config, assign, ci, &format!("corner {ci}"))?;
    Ok((p.demand, p.config, p.edges))
}

/// The demand of corner `ci` on building edge `e` (need + reach there), when the corner
/// can be planned at all (else it builds nothing on the edge and asks for nothing).
fn demand_on(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    ci: u32,
    e: u32,
) -> f64 {
    match prepare(b, config, assign, ci, &format!("corner {ci}")) {
        Ok(p) => p
            .edges
            .iter()
            .position(|&x| x == e)
            .map_or(0.0, |i| p.demand.need + p.demand.reach[i]),
        Err(_) => 0.0,
    }
}

/// d of a corner (docs/ALGORITHM.md, "The building", step 2): as generous as its edges
/// allow — the enclosing diameter of its details (`compose::default_d`, the corner tool's
/// default) — but within its share of every edge, and never less than its need (`needed_d_by_face`).
/// *Share by need*: the two corners of a straight edge of length L ask `q_a = need_a +
/// reach_a` and `q_b`; when `q_a + q_b ≤ 2·d_share·L` each gets `2·d_share·L · q/(q_a + q_b)`
/// (two equal corners: `d_share·L` each, and the corners leave `(1 − 2·d_share)·L` between
/// them); when the edge is shorter than that but not than `q_a + q_b`, each gets exactly
/// what it asks (they meet, but never overlap). For a curved edge: 2·d_share × the straight
/// piece at the corner (no other corner shares it). Err names the edge and the lengths.
fn corner_d(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    corner: u32,
    p: &Prepared,
) -> Result<super::compound::CornerD, (crate::ErrorKind, String)> {
    let own = corner_limits(b, config, assign, corner, p)?;
    if own.short.is_empty() {
        return Ok(super::compound::CornerD {
            d: own.d,
            scales: Vec::new(),
        });
    }
    // The split by the asks (the edge shared by the asks at one d each, `corner_limits`).
    // Where either corner of a short edge does not fit at that split, what each needs of
    // the edge at a per-edge d is measured (`compound::least_share`, the same figures from
    // both corners); where the two least shares fit, the edge is split by need (each its
    // least share and the rest by the asks: the same split point from both corners), else
    // the refusal says which limit of docs/ALGORITHM.md "Compound corners" it meets: no
    // fit even on the whole edge (a face of the edge narrower than its edges' details) or
    // two least shares beyond its length.
    let t = config.params.t;
    let c = compound_of(p, &own, t);
    let by_asks = super::compound::per_edge_d(&c);
    let mut by_need = own.limits.clone();
    let mut split_by_need = false;
    let mut why = Vec::new();
    for s in &own.short {
        let other = prepare(b, config, assign, s.other, &format!("corner {}", s.other))
            .ok()
            .and_then(|po| {
                let lo = corner_limits(b, config, assign, s.other, &po).ok()?;
                let j = po.edges.iter().position(|&x| x == s.edge)?;
                Some((po, lo, j))
            });
        // The partner is composed at the asks' split only when this corner fits there
        // (otherwise the edge is split by need whatever the partner does).
        let both_at_asks = by_asks.is_ok()
            && other.as_ref().is_some_and(|(po, lo, _)| {
                super::compound::per_edge_d(&compound_of(po, lo, t)).is_ok()
            });
        if both_at_asks {
            continue;
        }
        let mine = super::compound::least_share(&c, s.index, s.length);
        let theirs = other.as_ref().and_then(|(po, lo, j)| {
            super::compound::least_share(&compound_of(po, lo, t), *j, s.length)
        });
        match super::compound::least_shares_say(s, mine, theirs) {
            Some(limit) => why.push(limit),
            None => {
                let (Some((least, m_mine)), Some((_, m_theirs)), Some((po, _, j))) =
                    (mine, theirs, other.as_ref())
                else {
                    continue;
                };
                let q_mine = p.demand.need + p.demand.reach[s.index];
                let q_theirs = po.demand.need + po.demand.reach[*j];
                let rest = s.length - m_mine - m_theirs;
                by_need[s.index] = super::compound::Limit::ByNeed {
                    share: m_mine + rest * q_mine / (q_mine + q_theirs).max(f64::MIN_POSITIVE),
                    least,
                };
                split_by_need = true;
            }
        }
    }
    let plan = if split_by_need {
        let limits = CornerLimits {
            d: own.d,
            limits: by_need,
            short: own.short.clone(),
        };
        let c = compound_of(p, &limits, t);
        super::compound::per_edge_d(&c)
    } else {
        by_asks
    };
    plan.map_err(|refused| {
        let refused = if why.is_empty() {
            refused
        } else {
            format!("{refused}; {}", why.join("; "))
        };
        (crate::ErrorKind::NotImplemented, refused)
    })
}

/// The compound corner `per_edge_d` solves for corner `p` with limits `l`.
fn compound_of<'a>(
    p: &'a Prepared,
    l: &'a CornerLimits,
    t: f64,
) -> super::compound::Compound<'a, impl Fn(&[f64], f64) -> Option<Vec<f64>> + 'a> {
    super::compound::Compound {
        edges: &p.edges,
        virtual_edge: &p.virtual_edge,
        limits: &l.limits,
        short: &l.short,
        most: crate::compose::default_d(&p.details).max(p.demand.need),
        t,
        fit: move |scales: &[f64], d: f64| {
            fit_at(&with_scales(p, scales), d).map(|c| measured_reach(&c, &p.virtual_edge))
        },
    }
}

/// What limits a corner's d on each of its edges (`corner_d`'s first step): `d` the one d
/// when no edge is short; per normalised edge its limit; the short edges to other corners.
struct CornerLimits {
    d: f64,
    limits: Vec<super::compound::Limit>,
    short: Vec<super::compound::Short>,
}

fn corner_limits(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    corner: u32,
    p: &Prepared,
) -> Result<CornerLimits, (crate::ErrorKind, String)> {
    let need = p.demand.need;
    let mut d = crate::compose::default_d(&p.details).max(need);
    let d_share = config.d_share;
    // Edges shorter than both their corners ask (compound): (normalised index, the
    // corner's share of it, the refusal that stands if the per-edge d does not fit).
    let mut short: Vec<super::compound::Short> = Vec::new();
    // Per normalised edge, what limits the corner's d on it.
    let mut limits = vec![super::compound::Limit::Free; p.edges.len()];
    for (i, &e) in p.edges.iter().enumerate() {
        if p.virtual_edge[i] {
            continue; // a virtual flat edge carries the face's plain section only
        }
        let edge = &b.edges[e as usize];
        let reach = p.demand.reach[i];
        let ask = need + reach;
        // A curved edge: the corner is built on its straight piece at this end, which it
        // shares with no other corner (the sweep mitres the section at the piece's end).
        let curved = edge.pieces.len() > 1;
        let piece = if edge.corners[0] == Some(corner) {
            edge.pieces.first()
        } else {
            edge.pieces.last()
        };
        let (length, share) = match piece {
            Some(piece) if curved => (piece.length, 2.0 * d_share * piece.length),
            _ => {
                let other = edge
                    .corners
                    .iter()
                    .flatten()
                    .copied()
                    .find(|&c| c != corner);
                let theirs = match other {
                    Some(o) => demand_on(b, config, assign, o, e),
                    None => 0.0,
                };
                // An edge ending at the open boundary and shorter than the corner asks:
                // nothing competes for it. The corner is solved on its edges as lines from
                // its top, so it takes the d it needs (its segment plane may lie past the
                // open end) and the assembly cuts its pieces by the boundary's plane
                // (docs/ALGORITHM.md, "Open boundaries", "Corners past the open end").
                if other.is_none() && super::builder::open_end(edge).is_some() && ask > edge.length
                {
                    d = d.min(need);
                    limits[i] = super::compound::Limit::Pinned(need);
                    continue;
                }
                let room = 2.0 * d_share * edge.length;
                let total = ask + theirs;
                let share = if total <= room {
                    room * ask / total
                } else {
                    ask
                };
                if total > edge.length {
                    let message = format!(
                        "edge {e} ({}) is too short for its corners' details: length {:.4} m; corner {corner} asks {ask:.4} m of it (d ≥ {need:.4} m, its pieces reaching {reach:.4} m beyond d){}",
                        edge.ends_label(),
                        edge.length,
                        other.map_or(String::new(), |o| format!(", corner {o} asks {theirs:.4} m"))
                    );
                    match other {
                        // Two corners joined by an edge shorter than both ask: one
                        // construction problem (docs/ALGORITHM.md, "Compound corners"),
                        // solved by a per-edge d when its composition fits: the edge is
                        // shared by the asks (`room · ask / total`, the same split point
                        // seen from both corners) and this corner's d on it is its share
                        // less its reach.
                        Some(o) => {
                            let refusal = format!(
                                "{message}; corners {corner} and {o} are one construction problem, a compound corner ({})",
                                super::compound::classify(b, e, corner, o).describe()
                            );
                            // The whole edge, shared by the asks: the same split point
                            // seen from both corners.
                            limits[i] = super::compound::Limit::Share(edge.length * ask / total);
                            short.push(super::compound::Short {
                                index: i,
                                edge: e,
                                other: o,
                                length: edge.length,
                                refusal,
                            });
                            continue;
                        }
                        None => return Err((crate::ErrorKind::BadInput, message)),
                    }
                }
                (edge.length, share)
            }
        };
        limits[i] = super::compound::Limit::Share(share);
        // Compared on the ask itself: where the share is exactly the ask (an edge shorter
        // than the d_share split but not than the two asks), (need + reach) − reach may
        // round to below need.
        if share < ask {
            return Err((crate::ErrorKind::BadInput, format!(
                "edge {e} ({}) is too short for its corners' details: its straight piece at this corner {length:.4} m; corner {corner} needs d ≥ {need:.4} m and its pieces reach {reach:.4} m beyond d, \
                 which must stay within {:.4} m (the corner's share of the piece)",
                edge.ends_label(),
                share
            )));
        }
        d = d.min((share - reach).max(need));
    }
    Ok(CornerLimits { d, limits, short })
}

/// How a message names corner `ci` of `b` (in its local frame): by its point in the
/// input's coordinates (`origin` added back).
pub fn place(b: &BuildingSkeleton, file: &str, ci: u32, origin: glam::DVec3) -> String {
    match b.corners.get(ci as usize) {
        Some(c) => {
            let p = c.skeleton.top + origin;
            format!(
                "{file}: corner {ci} at ({:.3}, {:.3}, {:.3})",
                p.x, p.y, p.z
            )
        }
        None => format!("{file}: corner {ci}"),
    }
}

/// Solve every corner of `b` (in its local frame, `origin` only names places); a corner
/// that cannot be solved gives a message, the others go on.
pub fn solve_corners(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    file: &str,
    origin: glam::DVec3,
) -> (Vec<SolvedCorner>, Vec<CornerOutcome>) {
    let mut solved = Vec::new();
    let mut outcomes = Vec::new();
    for ci in 0..b.corners.len() as u32 {
        let place = place(b, file, ci, origin);
        match solve_one(b, config, assign, ci, &place) {
            Ok((s, d)) => {
                outcomes.push(CornerOutcome {
                    corner: ci,
                    solved: true,
                    d: Some(d),
                    vertices: s.solved.mesh.positions.len(),
                    triangles: s.solved.mesh.triangles.len(),
                    kind: None,
                    message: None,
                });
                solved.push(s);
            }
            Err((kind, d, message)) => {
                // The pipeline's own errors already begin with the place they were given.
                let message = if message.starts_with(&place) {
                    message
                } else {
                    format!("{place}: {message}")
                };
                outcomes.push(failed(ci, d, kind, message))
            }
        }
    }
    (solved, outcomes)
}

pub type Failed = (crate::ErrorKind, Option<f64>, String);

/// Solve corner `ci` (`corner_config`, then `pipeline::solve_config`).
pub fn solve_one(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    ci: u32,
    place: &str,
) -> Result<(SolvedCorner, f64), Failed> {
    let (corner_config, edges, faces, d) = corner_config(b, config, assign, ci, place)?;
    // The corner solution is taken as it is at its d: a refusal (of the validator or of a
    // rule) is the corner's error, never retried at another d (docs/ALGORITHM.md, "The
    // building", step 3).
    let solved = crate::solve_config(&corner_config, place)
        .map_err(|e| (e.kind(), Some(d), e.to_string()))?;
    let p = prepare(b, config, assign, ci, place)?;
    if let Some(m) = beyond_region(&solved, d, &p, config.params.t) {
        return Err((crate::ErrorKind::NotImplemented, Some(d), m));
    }
    Ok((
        SolvedCorner {
            corner: ci,
            solved,
            edges,
            faces,
        },
        d,
    ))
}

/// Where a corner's solution leaves the corner's region (docs/ALGORITHM.md §13, "A corner
/// stays in its region"): its composition lies within d + r of the top along its edges (r
/// its pieces' measured reach beyond d, `Demand::reach`) and within ρ of them (ρ the
/// farthest proper point of its details from their edge), and contraction moves the
/// features from there towards the top, past it by what beyond-zero steps take (T-sized).
/// A point farther than d + r + ρ + T from the top belongs to no part of the building this
/// corner was given: it would run through its neighbours' pieces. Seen where a face of the
/// model is a sliver at the corner (two edges a few degrees apart) and the details' layers
/// meet metres away; such a corner is refused, naming how far its solution reached.
fn beyond_region(solved: &Solved, d: f64, p: &Prepared, t: f64) -> Option<String> {
    let top = solved.composition.skeleton.top;
    let rho = p
        .details
        .iter()
        .flat_map(proper_points)
        .map(|p| p.length())
        .fold(0.0, f64::max);
    // With a per-edge d the pieces' reach is the one measured on this composition.
    let beyond = if solved.composition.skeleton.scales.is_empty() {
        p.demand.reach.clone()
    } else {
        measured_reach(&solved.composition, &p.virtual_edge)
    };
    let r = beyond.iter().copied().fold(0.0, f64::max);
    let region = d + r + rho + t;
    let reach = solved
        .mesh
        .positions
        .iter()
        .map(|p| p.distance(top))
        .fold(0.0, f64::max);
    (reach > region).then(|| {
        format!(
            "its solution reaches {reach:.3} m from its top, beyond its region of {region:.3} m (d {d:.3} m, its pieces {r:.3} m beyond d, its details {rho:.3} m from their edges, T): not built (not implemented yet: a sliver face of the model at the corner)"
        )
    })
}

/// The corner configuration of corner `ci` (explicit skeleton, its edges' details and
/// mirror flags, `params.d` = its d), with the building edge per normalised skeleton edge,
/// the building face per normalised face, and d. The page opens a corner's own view on it.
pub type CornerPlan = (CornerConfig, Vec<u32>, Vec<Option<u32>>, f64);

/// A corner made ready to solve: its configuration without d, its normalised skeleton's
/// building edges, faces and virtual edges, its details in normalised order, its demand.
struct Prepared {
    config: CornerConfig,
    edges: Vec<u32>,
    faces: Vec<Option<u32>>,
    /// Per normalised edge, its written index (for a virtual edge, its reflex face's).
    order: Vec<usize>,
    virtual_edge: Vec<bool>,
    details: Vec<crate::detail::Detail>,
    demand: Demand,
}

/// The corner's configuration with per-edge factors of d (`scales`, normalised order)
/// written in the explicit skeleton's edge order.
fn with_scales(p: &Prepared, scales: &[f64]) -> CornerConfig {
    let mut config = p.config.clone();
    if let SkeletonSpec::Explicit(explicit) = &mut config.skeleton {
        let mut written = vec![1.0; explicit.edges.len()];
        for (i, &k) in scales.iter().enumerate() {
            if !p.virtual_edge[i] {
                written[p.order[i]] = k;
            }
        }
        explicit.scales = written;
    }
    config
}

pub fn corner_config(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    ci: u32,
    place: &str,
) -> Result<CornerPlan, Failed> {
    let mut p = prepare(b, config, assign, ci, place)?;
    let d = match config.params.d {
        Some(d) => d,
        None => {
            let plan = corner_d(b, config, assign, ci, &p).map_err(|(kind, m)| (kind, None, m))?;
            if !plan.scales.is_empty() {
                p.config = with_scales(&p, &plan.scales);
            }
            plan.d
        }
    };
    p.config.params.d = Some(d);
    Ok((p.config, p.edges, p.faces, d))
}

fn prepare(
    b: &BuildingSkeleton,
    config: &BuildingConfig,
    assign: &[EdgeAssign],
    ci: u32,
    place: &str,
) -> Result<Prepared, Failed> {
    use crate::ErrorKind::*;
    let c = &b.corners[ci as usize];
    // A face with an angle above 180° at the corner (the L's roof and floor at its inner
    // corners) is named, so the skeleton keeps the model's order and splits that face by a
    // virtual flat edge (docs/ALGORITHM.md "Re-entrant edges"). A virtual edge maps to the
    // building edge before it, and both halves to the reflex face.
    // Only where the plain reading contradicts the model's convexity: a curved face's mean
    // normal says little about its angle at one corner.
    let mut explicit = ExplicitSkeleton {
        top: c.skeleton.top.to_array(),
        edges: c.skeleton.edges.iter().map(|e| e.to_array()).collect(),
        reflex_faces: Vec::new(),
        scales: Vec::new(),
        // Every edge re-entrant: the air fills the cone of the edges, the written order
        // (the outside's counter-clockwise order) is kept and each edge read at θ > 180°
        // in the material's frame (docs/ALGORITHM.md §13, "Corners whose edges are all
        // re-entrant").
        keep_order: c.all_reentrant(),
        // A building corner's reflex face wider than 240° is split in three parts along
        // its edges' lines: its edges' overhangs then reach about their offset beyond d,
        // not 2.4 times it, within their shares of short edges (docs/ALGORITHM.md,
        // "Re-entrant edges", "Three parts").
        reflex_along_edges: true,
    };
    let reads_model = |k: &crate::skeleton::NormalisedSkeleton| {
        k.order.iter().enumerate().all(|(i, &w)| {
            k.virtual_edges[i]
                || c.convex.get(w).is_none_or(|&cv| {
                    cv == (k.skeleton.convexity(i) == crate::skeleton::Convexity::Convex)
                })
        })
    };
    let mut normalised = CornerSkeleton::from_spec(&explicit).map_err(|e| {
        let sliver = c.twin_edges(b).map(|(p, q, f)| {
            format!(" (edges {p} and {q} both join the same two corners: the face between them{} is a sliver of the model)", f.map(|f| format!(", face {f},")).unwrap_or_default())
        });
        (e.kind(), None, format!("{e}{}", sliver.unwrap_or_default()))
    })?;
    if !reads_model(&normalised) {
        let reflex_faces = c.reflex_faces(b);
        if !reflex_faces.is_empty() {
            let split = ExplicitSkeleton {
                reflex_faces,
                ..explicit.clone()
            };
            if let Ok(k) = CornerSkeleton::from_spec(&split) {
                if reads_model(&k) {
                    explicit = split;
                    normalised = k;
                }
            }
        }
    }
    let order = &normalised.order;
    let virtual_edge = &normalised.virtual_edges;
    let n = order.len();
    let written = c.edges.len();
    // The corner skeleton knows only its edge directions: it reads the outside as
    // −Σ e_k. Where the model says otherwise (a re-entrant edge read as convex: a face
    // angle above 180° at the corner, the inner corner of an L), solving it would build
    // the other side's corner.
    for (i, &w) in order.iter().enumerate() {
        if virtual_edge[i] {
            continue;
        }
        let reads_convex = normalised.skeleton.convexity(i) == crate::skeleton::Convexity::Convex;
        if let Some(&convex) = c.convex.get(w) {
            if reads_convex != convex {
                return Err((
                    NotImplemented,
                    None,
                    format!("edge {} is {} in the model, but the corner's skeleton reads it as {} (a face angle above 180° at this corner): not solved (not implemented yet)", c.edges[w], if convex { "convex" } else { "re-entrant" }, if reads_convex { "convex" } else { "not convex" }),
                ));
            }
        }
    }
    let written_face = |j: usize| -> Option<u32> {
        // Normalised face j lies between written edges order[j] and order[j+1]; a split
        // corner keeps the written order, each half in the written face order[j].
        let (p, q) = (order[j], order[(j + 1) % n]);
        let w = if normalised.has_virtual_edges() || (p + 1) % written == q {
            p
        } else {
            q
        };
        c.faces.get(w).copied().flatten()
    };
    let edges: Vec<u32> = order.iter().map(|&w| c.edges[w]).collect();
    let faces: Vec<Option<u32>> = (0..n).map(written_face).collect();
    let mut sources = Vec::new();
    let mut mirrors = vec![false; n];
    let mut refs = Vec::new();
    for (i, &e) in edges.iter().enumerate() {
        if virtual_edge[i] {
            continue;
        }
        let a = assign.get(e as usize).ok_or((
            Internal,
            None,
            format!("no assignment for edge {e}"),
        ))?;
        let Some(source) = &a.detail else {
            return Err((
                NotImplemented,
                None,
                format!(
                    "edge {e} has no detail: {}",
                    a.reason.as_deref().unwrap_or("none assigned")
                ),
            ));
        };
        let after = faces[i];
        let mirror = after.is_some_and(|f| f != a.axis1_face);
        mirrors[i] = mirror;
        sources.push(source.clone());
        refs.push((
            i,
            sources.len() - 1,
            AssignRef::Mirrored(MirroredAssign {
                detail: DetailKey::Index(i as u32),
                mirror,
            }),
        ));
    }
    // The CornerConfig lists assignments in written edge order.
    let mut assign_written = vec![AssignRef::Index(0); written];
    let mut details_written = vec![sources[0].clone(); written];
    for (i, k, r) in refs {
        assign_written[order[i]] = match r {
            AssignRef::Mirrored(m) => AssignRef::Mirrored(MirroredAssign {
                detail: DetailKey::Index(order[i] as u32),
                mirror: m.mirror,
            }),
            other => other,
        };
        details_written[order[i]] = sources[k].clone();
    }
    // An edge's sweep joins the same section at both corners: no join may cut a detail
    // where another keeps it whole (docs/ALGORITHM.md, "Real buildings").
    let params = crate::config::Params {
        join: crate::config::JoinRule::WholeSections,
        ..config.params.clone()
    };
    let corner_config = CornerConfig {
        format: CORNER_FORMAT.into(),
        skeleton: SkeletonSpec::Explicit(explicit),
        details: details_written,
        assign: assign_written,
        params,
        step: None,
    };
    let resolved = crate::config::resolve_details(&corner_config, place)
        .map_err(|e| (e.kind(), None, e.to_string()))?;
    let details: Vec<crate::detail::Detail> = order.iter().map(|&w| resolved[w].clone()).collect();
    let analytic = Demand::of(
        &normalised.skeleton,
        virtual_edge,
        &mirrors,
        &details,
        config.params.t,
    );
    let demand = measured_demand(
        &corner_config,
        virtual_edge,
        &analytic,
        crate::compose::default_d(&details),
    );
    Ok(Prepared {
        config: corner_config,
        edges,
        faces,
        order: order.clone(),
        virtual_edge: virtual_edge.clone(),
        details,
        demand,
    })
}
