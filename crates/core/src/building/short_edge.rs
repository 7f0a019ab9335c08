//! An edge too short for its own detail in the default assignment (docs/ALGORITHM.md §13,
//! "An edge too short for its own detail"): a detail whose points stand outside a face
//! reaches along its own edge beyond d at both corners; where an edge cannot hold that at
//! one d and no per-edge d plans its corners, the default gives it the plain layer, thinned
//! to what the edge holds where even that does not fit, one thickness per part. The
//! across-the-face rule beside it is `narrow`'s; both name their edges as narrow parts.

use super::config::EdgeAssign;
use super::narrow::{NARROW_PART, PLAIN};
use crate::config::DetailSource;
use crate::detail::library_detail;
use crate::geom::DetMath;
use crate::skeleton::extract::BuildingSkeleton;

/// The plain layer of thickness `t` as a detail document: the library's `uniform-layer`
/// is this at its drawn 0.2 m (a test keeps the two the same shape), thinned for an edge
/// too short for it (`plain_where_short`).
fn thin_layer(t: f64) -> serde_json::Value {
    serde_json::json!({
        "format": "cornerfold-detail/1",
        "name": format!("{PLAIN}-{t:.2}m"),
        "description": format!(
            "The library's plain layer ({PLAIN}, 0.2 m) thinned to {t:.2} m for an edge too short for it (docs/ALGORITHM.md §13, \"An edge too short for its own detail\")."
        ),
        "units": "m",
        "theta_deg": 90,
        "contours": [{
            "name": "layer",
            "points": [[1.0, t], [-t, t], [-t, -1.0]],
            "segments": [{ "orientation": "=" }, { "orientation": "|" }]
        }]
    })
}

/// How far beyond d the pieces of edge `e`'s own detail reach along it at corner `c`
/// (`corners::reach_beyond_d`, the part of a corner's ask that no one d can shrink), with the
/// corner's face angles on the two sides of `e`.
fn own_reach(
    b: &BuildingSkeleton,
    detail: &crate::detail::Detail,
    theta: f64,
    c: u32,
    e: u32,
) -> Option<f64> {
    let corner = b.corners.get(c as usize)?;
    let n = corner.edges.len();
    let i = corner.edges.iter().position(|&x| x == e)?;
    let sk = &corner.skeleton;
    let lambda = [sk.face_angle(i), sk.face_angle(i + n - 1)];
    Some(super::corners::reach_beyond_d(detail, theta, lambda))
}

/// The edges whose own detail, at one d on every edge, reaches along them beyond d by more
/// than they hold with d ≥ T at each end (`corners::reach_beyond_d` at both corners), with
/// that reach of the plain layer there: the candidates of `plain_where_short`. A detail
/// whose points stand outside a face (a parapet's upstand, a coping's overhang, a layer
/// outside the wall) meets the face's segment plane beyond d; only a per-edge d (a larger
/// d on the neighbours tilts the plane) can take that back.
fn too_long_at_one_d(
    b: &BuildingSkeleton,
    assign: &[EdgeAssign],
    user: &std::collections::BTreeSet<u32>,
    t_min: f64,
) -> Vec<(u32, f64)> {
    let plain = library_detail(PLAIN).ok();
    let mut out = Vec::new();
    for (ei, e) in b.edges.iter().enumerate() {
        let ([Some(ca), Some(cb)], true) = (e.corners, e.pieces.len() <= 1) else {
            continue;
        };
        if user.contains(&(ei as u32)) {
            continue;
        }
        let Some(DetailSource::Library(name)) = assign.get(ei).and_then(|a| a.detail.as_ref())
        else {
            continue;
        };
        let theta = e.dihedral_deg.to_radians();
        let ends = |d: &crate::detail::Detail| -> Option<f64> {
            Some(own_reach(b, d, theta, ca, ei as u32)? + own_reach(b, d, theta, cb, ei as u32)?)
        };
        let (Some(own), Some(plain_reach)) = (
            library_detail(name).ok().as_ref().and_then(ends),
            plain.as_ref().and_then(ends),
        ) else {
            continue;
        };
        if own > e.length - 2.0 * t_min {
            out.push((ei as u32, plain_reach));
        }
    }
    out
}

/// The thinned edges `thin` (edge, thickness) and with them every edge of the plain layer
/// joined to one of them through corners (edges of the plain layer meeting at a corner,
/// and so on), each at the least thickness of its part, with the thinned edge it takes
/// it from (None for the thinned edges themselves): a layer that changes thickness at
/// a corner makes a step there that no one drew. Edges the user assigned are not joined;
/// `before` gains each joined edge's assignment.
fn one_thickness_per_part(
    b: &BuildingSkeleton,
    assign: &[EdgeAssign],
    user: &std::collections::BTreeSet<u32>,
    thin: Vec<(u32, f64)>,
    before: &mut Vec<(u32, EdgeAssign)>,
) -> Vec<(u32, f64, Option<u32>)> {
    let plain = Some(DetailSource::Library(format!("library:{PLAIN}")));
    let thinned: std::collections::BTreeMap<u32, f64> = thin.iter().copied().collect();
    let joins = |e: u32| {
        thinned.contains_key(&e)
            || (!user.contains(&e) && assign.get(e as usize).map(|a| &a.detail) == Some(&plain))
    };
    let mut part_of: std::collections::BTreeMap<u32, usize> = Default::default();
    let mut parts: Vec<Vec<u32>> = Vec::new();
    for &(start, _) in &thin {
        if part_of.contains_key(&start) {
            continue;
        }
        let k = parts.len();
        let mut part = vec![start];
        part_of.insert(start, k);
        let mut next = 0;
        while let Some(&e) = part.get(next) {
            next += 1;
            for c in b.edges[e as usize].corners.iter().flatten() {
                for &n in &b.corners[*c as usize].edges {
                    if !part_of.contains_key(&n) && joins(n) {
                        part_of.insert(n, k);
                        part.push(n);
                    }
                }
            }
        }
        parts.push(part);
    }
    let mut out = Vec::new();
    for part in parts {
        let Some((from, t)) = part
            .iter()
            .filter_map(|e| thinned.get(e).map(|t| (*e, *t)))
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
        else {
            continue;
        };
        for e in part {
            if thinned.contains_key(&e) {
                out.push((e, t, None));
            } else {
                before.push((e, assign[e as usize].clone()));
                out.push((e, t, Some(from)));
            }
        }
    }
    out
}

/// An edge too short for its own detail (docs/ALGORITHM.md §13, "An edge too short for its
/// own detail"): where an edge's detail reaches along it beyond d by more than it holds at
/// one d (`too_long_at_one_d`) and a corner of the edge cannot be planned even at a
/// per-edge d (`corners::corner_config`, composition only), the default gives it the plain
/// layer; where its corners still cannot be planned and the plain layer's own reach does
/// not fit either, the plain layer thinned to what the edge holds (to the whole
/// centimetre, never below T). All such edges change together in each of the two rounds,
/// so the result does not depend on the order of the edges, and a change after which
/// neither corner of the edge can be planned is taken back. Edges the user assigned or
/// overrode, curved edges and edges with an open end are never changed.
pub(super) fn plain_where_short(
    b: &BuildingSkeleton,
    config: &super::config::BuildingConfig,
    assign: &mut [EdgeAssign],
) {
    let t_min = config.params.t;
    let user = user_edges(config);
    let candidates = too_long_at_one_d(b, assign, &user, t_min);
    if candidates.is_empty() {
        return;
    }
    // Which corners of edge e can be planned with the assignment as it stands; each corner
    // planned once per round (`known` is cleared whenever the assignment changes): a corner
    // is shared by several edges.
    let known = std::cell::RefCell::new(std::collections::BTreeMap::<u32, bool>::new());
    let planned = |assign: &[EdgeAssign], e: u32| -> Vec<bool> {
        b.edges[e as usize]
            .corners
            .iter()
            .flatten()
            .map(|&c| {
                *known.borrow_mut().entry(c).or_insert_with(|| {
                    super::corners::corner_config(b, config, assign, c, "").is_ok()
                })
            })
            .collect()
    };
    let held = |assign: &[EdgeAssign], e: u32| planned(assign, e).iter().all(|&p| p);
    let why = |e: u32| {
        format!(
            "edge {e} is {:.3} m long, shorter than its detail's pieces reach along it beyond d at its two corners, and no per-edge d holds them (docs/ALGORITHM.md §13)",
            b.edges[e as usize].length
        )
    };
    let failing: Vec<(u32, f64)> = candidates
        .into_iter()
        .filter(|&(e, _)| !held(assign, e))
        .collect();
    let mut before: Vec<(u32, EdgeAssign)> = failing
        .iter()
        .map(|&(e, _)| (e, assign[e as usize].clone()))
        .collect();
    for &(e, _) in &failing {
        let a = &mut assign[e as usize];
        let was = match &a.detail {
            Some(DetailSource::Library(n)) => n.trim_start_matches("library:").to_string(),
            _ => continue,
        };
        if was != PLAIN {
            a.detail = Some(DetailSource::Library(format!("library:{PLAIN}")));
            a.reason = Some(format!("{NARROW_PART}{was} → {PLAIN}: {}", why(e)));
        }
    }
    known.borrow_mut().clear();
    // The plain layer's points scale with its thickness (0.2 m drawn), and so does its
    // reach: the thickest whole centimetre the edge holds at one d.
    let thin: Vec<(u32, f64)> = failing
        .into_iter()
        .filter(|&(e, plain_reach)| {
            plain_reach > b.edges[e as usize].length - 2.0 * t_min && !held(assign, e)
        })
        .filter_map(|(e, plain_reach)| {
            let room = b.edges[e as usize].length - 2.0 * t_min;
            let t = (0.2 * room / plain_reach * 100.0).floor() / 100.0;
            (t >= t_min).then_some((e, t))
        })
        .collect();
    let thin = one_thickness_per_part(b, assign, &user, thin, &mut before);
    let joined: Vec<(u32, u32)> = thin
        .iter()
        .filter_map(|&(e, _, from)| Some((e, from?)))
        .collect();
    for (e, t, from) in thin {
        let a = &mut assign[e as usize];
        match from {
            Some(from) => join_edge(a, t, from),
            None => thin_edge(a, t, &why(e)),
        }
    }
    known.borrow_mut().clear();
    // A change after which neither corner of the edge can be planned is not made: they
    // fail for another reason (a detail the user chose beside it), and the edge keeps its
    // detail.
    let plans = |assign: &[EdgeAssign], e: u32| planned(assign, e).iter().any(|&p| p);
    let mut unheld: std::collections::BTreeSet<u32> = before
        .iter()
        .filter(|(e, _)| !plans(assign, *e))
        .map(|(e, _)| *e)
        .collect();
    // An edge joined to a thinned edge that is taken back goes back too: its thickness
    // was that edge's.
    unheld.extend(
        joined
            .iter()
            .filter(|(_, from)| unheld.contains(from))
            .map(|(e, _)| *e)
            .collect::<Vec<_>>(),
    );
    for (e, a) in before.iter().filter(|(e, _)| unheld.contains(e)) {
        assign[*e as usize] = a.clone();
    }
}

/// The bands beside a short edge (docs/ALGORITHM.md §13, "Bands beside a short edge"): a
/// step's edge e between two corners, each of whose corners needs of e what its neighbours' bands
/// in a face of e take (w / sin λ) and what e's own detail reaches beyond d — a façade step
/// 0.5–1 m deep, whose two vertical corners' bands (the insulated wall corner's 0.30 m, the
/// inner corner's 0.18 m) stand in the step's wall under the parapet's corners — may hold
/// neither corner at any per-edge d (their least shares exceed the edge) though each band
/// fits the wall alone. Where a corner of such an edge cannot be planned, the default gives
/// those neighbours the plain layer, as across a narrow part (`narrow`); a change after
/// which a corner of the edge still cannot be planned is taken back (the neighbours keep
/// their details and the corners their refusal). Edges the user assigned or overrode are
/// never changed, and a neighbour another held edge needs stays changed.
pub(super) fn plain_beside_short(
    b: &BuildingSkeleton,
    config: &super::config::BuildingConfig,
    assign: &mut [EdgeAssign],
) {
    let params = &config.params;
    let user = user_edges(config);
    let plain = DetailSource::Library(format!("library:{PLAIN}"));
    let min_sin = params.alpha_deg.to_radians().dsin();
    // Per short edge, the neighbours with a band in one of its faces, and the room the
    // edge would need for its two corners beside them.
    let mut short: Vec<(u32, Vec<u32>)> = Vec::new();
    for (ei, e) in b.edges.iter().enumerate() {
        let ([Some(ca), Some(cb)], true) = (e.corners, e.pieces.len() <= 1) else {
            continue;
        };
        let Some(DetailSource::Library(name)) = assign.get(ei).and_then(|a| a.detail.as_ref())
        else {
            continue;
        };
        let Ok(own) = library_detail(name) else {
            continue;
        };
        let theta = e.dihedral_deg.to_radians();
        let (Some(ra), Some(rb)) = (
            own_reach(b, &own, theta, ca, ei as u32),
            own_reach(b, &own, theta, cb, ei as u32),
        ) else {
            continue;
        };
        // Only a step (one corner convex, one re-entrant in a face of e): there the two
        // corners' joint lines are parallel and their pieces never meet across that face
        // (ALGORITHM.md §13, "What the method says of the two classes left"), and the bands
        // are those in e's other face, the step's own wall, where both corners turn the
        // same way. Where both faces are such (a narrow tooth's end) the two corners'
        // pieces meet across the part, and their refusal stands.
        use super::compound::FaceReading;
        let class = super::compound::classify(b, ei as u32, ca, cb);
        if !class
            .faces
            .iter()
            .any(|(_, r)| matches!(r, FaceReading::Step))
        {
            continue;
        }
        let mut bands = Vec::new();
        let mut need = ra + rb + 2.0 * params.t;
        for &(f, reading) in &class.faces {
            if !matches!(reading, FaceReading::Event { .. }) {
                continue;
            }
            let mut beside = 0.0f64;
            for c in [ca, cb] {
                let Some((n, sin)) = super::narrow::neighbour_in(b, c, ei as u32, f) else {
                    continue;
                };
                let Some(a) = assign.get(n as usize) else {
                    continue;
                };
                let Some(source @ DetailSource::Library(name)) = a.detail.as_ref() else {
                    continue;
                };
                if sin < min_sin
                    || user.contains(&n)
                    || name.trim_start_matches("library:") == PLAIN
                {
                    continue;
                }
                let Some(r) = super::narrow::reach(
                    source,
                    b.edges[n as usize].dihedral_deg,
                    params.t,
                    params.alpha_deg,
                ) else {
                    continue;
                };
                let w = if a.axis1_face == f { r[0] } else { r[1] };
                if w > 0.0 {
                    beside += w / sin;
                    bands.push(n);
                }
            }
            need = need.max(ra + rb + 2.0 * params.t + beside);
        }
        if !bands.is_empty() && e.length < need {
            bands.sort_unstable();
            bands.dedup();
            short.push((ei as u32, bands));
        }
    }
    if short.is_empty() {
        return;
    }
    let known = std::cell::RefCell::new(std::collections::BTreeMap::<u32, bool>::new());
    let held = |assign: &[EdgeAssign], e: u32| {
        b.edges[e as usize].corners.iter().flatten().all(|&c| {
            *known
                .borrow_mut()
                .entry(c)
                .or_insert_with(|| super::corners::corner_config(b, config, assign, c, "").is_ok())
        })
    };
    let failing: Vec<(u32, Vec<u32>)> = short
        .into_iter()
        .filter(|(e, _)| !held(assign, *e))
        .collect();
    if failing.is_empty() {
        return;
    }
    let mut before: std::collections::BTreeMap<u32, EdgeAssign> = Default::default();
    for (e, bands) in &failing {
        for &n in bands {
            let a = &mut assign[n as usize];
            let Some(DetailSource::Library(name)) = a.detail.clone() else {
                continue;
            };
            if before.contains_key(&n) {
                continue; // beside two short edges (the step's plinth and parapet)
            }
            before.insert(n, a.clone());
            let was = name.trim_start_matches("library:").to_string();
            a.detail = Some(plain.clone());
            a.reason = Some(format!(
                "{NARROW_PART}{was} → {PLAIN}: edge {e} ({:.3} m) cannot hold its two corners beside this edge's band and its own detail's reach at any per-edge d (docs/ALGORITHM.md §13, \"Bands beside a short edge\")",
                b.edges[*e as usize].length
            ));
        }
    }
    known.borrow_mut().clear();
    // Kept where the change holds the edge's corners; a neighbour no held edge needs goes
    // back.
    let needed: std::collections::BTreeSet<u32> = failing
        .iter()
        .filter(|(e, _)| held(assign, *e))
        .flat_map(|(_, bands)| bands.iter().copied())
        .collect();
    for (n, a) in before {
        if !needed.contains(&n) {
            assign[n as usize] = a;
        }
    }
}

/// The edges the user assigned or overrode: the default never changes them.
fn user_edges(config: &super::config::BuildingConfig) -> std::collections::BTreeSet<u32> {
    config
        .assign
        .iter()
        .chain(config.overrides.iter())
        .map(|a| a.edge)
        .collect()
}

/// Edge assignment `a` as the plain layer thinned to `t`, its reason naming the detail it
/// replaces (the one the plain round named, else the plain layer) and `why`.
fn thin_edge(a: &mut EdgeAssign, t: f64, why: &str) {
    let was = a
        .reason
        .as_deref()
        .and_then(|r| r.strip_prefix(NARROW_PART))
        .and_then(|r| r.split(" → ").next())
        .unwrap_or(PLAIN)
        .to_string();
    a.detail = Some(DetailSource::Embedded(thin_layer(t)));
    a.reason = Some(format!(
        "{NARROW_PART}{was} → {PLAIN} thinned to {t:.2} m: {why}"
    ));
}

/// Edge assignment `a`, of the plain layer, thinned to `t` to be one thickness with the
/// thinned edge `from` of its part; the narrow-part reason it had, if any, kept after.
fn join_edge(a: &mut EdgeAssign, t: f64, from: u32) {
    let keep = a
        .reason
        .as_deref()
        .and_then(|r| r.strip_prefix(NARROW_PART))
        .map(|r| format!("; {r}"))
        .unwrap_or_default();
    a.detail = Some(DetailSource::Embedded(thin_layer(t)));
    a.reason = Some(format!(
        "{NARROW_PART}{PLAIN} thinned to {t:.2} m: the plain layer of one part is one thickness, that of edge {from} (docs/ALGORITHM.md §13){keep}"
    ));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The thinned layer is the library's plain layer at another thickness: at 0.2 m the
    /// two are one shape (points, segments, θ), so thinning changes nothing else.
    #[test]
    fn the_thinned_layer_at_the_drawn_thickness_is_the_plain_layer() {
        let plain = library_detail(PLAIN).unwrap();
        let thin = crate::detail::detail_from_json_value(&thin_layer(0.2), "thin").unwrap();
        assert_eq!(plain.theta_deg, thin.theta_deg);
        assert_eq!(plain.contours.len(), thin.contours.len());
        for (a, b) in plain.contours.iter().zip(&thin.contours) {
            assert_eq!(a.points, b.points);
            assert_eq!(a.segments, b.segments);
        }
        let half = crate::detail::detail_from_json_value(&thin_layer(0.1), "thin").unwrap();
        let corner = half.contours[0].points[1];
        assert!(
            corner.distance(glam::DVec2::new(-0.1, 0.1)) < 1e-12,
            "{corner}"
        );
    }
}
