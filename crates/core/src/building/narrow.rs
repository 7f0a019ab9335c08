//! A narrow part in the default assignment (docs/ALGORITHM.md §13, "A narrow part"): where
//! a face is narrower across one of its edges than the details of that edge's two
//! neighbours in the face need side by side, those two neighbours take the plain layer.
//!
//! Why: an edge e of face F between corners A and B, with neighbours n_A and n_B in F whose
//! details' proper parts reach w_A and w_B into F (measured square to the neighbour), holds
//! both only when |e| ≥ w_A / sin λ_A + w_B / sin λ_B + 2T, λ the angle of F at the corner
//! (each corner's d on e at least its need, w / sin λ + T, as `corners::needed_d_by_face`). Below
//! it the two sections overlap along the whole of the neighbours, not only near the
//! corners, and §7–§8 contract only inside a corner's segments: no d, no compound corner,
//! keeps both sections whole (§13 derives it). A designer's detail with a band wider than
//! the part it wraps is not what the designer drew for that part, so the default gives
//! such edges the plain layer of the library (no band, no step) and says why in the
//! edge's reason; an assignment or override the user wrote is never changed.
//!
//! And an edge too short for its own detail (`plain_where_short`): where the detail's points
//! outside its faces reach along the edge beyond d by more than it holds and no per-edge d
//! plans its corners, the plain layer, thinned where even that does not fit.

use super::config::EdgeAssign;
use crate::config::DetailSource;
use crate::detail::{instance, library_detail, Buildability};
use crate::geom::DetMath;
use crate::skeleton::extract::BuildingSkeleton;

/// The library's plain layer, the narrow part's detail.
const PLAIN: &str = "uniform-layer";
/// How the reason of an edge given the plain layer for a narrow part begins.
const NARROW_PART: &str = "a narrow part: ";

/// Whether the default gave this edge the plain layer because a face beside it is too
/// narrow for its detail (module doc): the CLI report and the page name these edges.
pub fn is_narrow_part(a: &EdgeAssign) -> bool {
    a.reason
        .as_deref()
        .is_some_and(|r| r.starts_with(NARROW_PART))
}

/// How far (metres, square to the edge) the proper part of `source` at the edge's θ
/// reaches into its axis-1 face and into the other: the largest coordinate of its proper
/// points (the contour without its two free ends) along each axis, 0 when it stays
/// outside. `None` when the detail is not the library's or has no instance at θ.
fn reach(source: &DetailSource, theta_deg: f64, t: f64, alpha_deg: f64) -> Option<[f64; 2]> {
    let DetailSource::Library(name) = source else {
        return None;
    };
    let detail = library_detail(name).ok()?;
    let inst = instance(&detail, theta_deg, &Buildability { t, alpha_deg }).ok()?;
    let points = &inst.contours.first()?.points;
    let proper = points.get(1..points.len().checked_sub(1)?)?;
    let theta = theta_deg.to_radians();
    // Axis 2 of the detail frame leaves the edge at θ from axis 1, on the side of −y
    // (the outside is +y of axis 1), as `corners::reach_beyond_d` places it.
    let axis2 = glam::DVec2::new(theta.dcos(), -theta.dsin());
    let along = |dir: glam::DVec2| proper.iter().map(|p| p.dot(dir)).fold(0.0, f64::max);
    Some([along(glam::DVec2::X), along(axis2)])
}

/// The other edge of face `f` at corner `c` beside edge `e`, and the sine of the angle
/// between them there (from the corner's skeleton directions).
fn neighbour_in(b: &BuildingSkeleton, c: u32, e: u32, f: u32) -> Option<(u32, f64)> {
    let corner = b.corners.get(c as usize)?;
    let n = corner.edges.len();
    let i = corner.edges.iter().position(|&x| x == e)?;
    // Skeleton face i lies between skeleton edges i and i + 1.
    let j = if corner.faces.get(i).copied().flatten() == Some(f) {
        (i + 1) % n
    } else if corner.faces.get((i + n - 1) % n).copied().flatten() == Some(f) {
        (i + n - 1) % n
    } else {
        return None;
    };
    let dirs = &corner.skeleton.edges;
    let sin = dirs.get(i)?.cross(*dirs.get(j)?).length();
    Some((corner.edges[j], sin))
}

/// Give the plain layer to every pair of edges whose details cannot stand side by side in
/// a face across a short edge between them (module doc). Measured on the details as the
/// default assigned them, so the result does not depend on the order of the edges.
pub(super) fn plain_where_narrow(b: &BuildingSkeleton, assign: &mut [EdgeAssign]) {
    let params = crate::config::Params::default();
    let reach_into = |n: u32, f: u32| -> Option<f64> {
        let a = assign.get(n as usize)?;
        let e = b.edges.get(n as usize)?;
        let r = reach(
            a.detail.as_ref()?,
            e.dihedral_deg,
            params.t,
            params.alpha_deg,
        )?;
        Some(if a.axis1_face == f { r[0] } else { r[1] })
    };
    let min_sin = params.alpha_deg.to_radians().dsin();
    let mut narrow: Vec<(u32, String)> = Vec::new();
    for (ei, e) in b.edges.iter().enumerate() {
        let [Some(ca), Some(cb)] = e.corners else {
            continue;
        };
        for &f in &e.faces {
            let (Some((na, sa)), Some((nb, sb))) = (
                neighbour_in(b, ca, ei as u32, f),
                neighbour_in(b, cb, ei as u32, f),
            ) else {
                continue;
            };
            // A neighbour within α of the edge is a sliver of the model at the corner, not
            // a narrow part: its band would cover the edge for w / sin λ, without bound.
            if na == nb || sa < min_sin || sb < min_sin {
                continue;
            }
            let (Some(wa), Some(wb)) = (reach_into(na, f), reach_into(nb, f)) else {
                continue;
            };
            // Each corner's d on e is at least its need there, w / sin λ + T
            // (`corners::needed_d_by_face`): the two needs side by side.
            let need = wa / sa + wb / sb + 2.0 * params.t;
            if e.length < need {
                for (n, w) in [(na, wa), (nb, wb)] {
                    narrow.push((
                        n,
                        format!(
                            "face {f} is {:.3} m across edge {ei}, narrower than its edges {na} and {nb} need side by side ({need:.3} m; this edge's detail reaches {w:.3} m into it; docs/ALGORITHM.md §13)",
                            e.length
                        ),
                    ));
                }
            }
        }
    }
    for (n, why) in narrow {
        let Some(a) = assign.get_mut(n as usize) else {
            continue;
        };
        if a.detail == Some(DetailSource::Library(format!("library:{PLAIN}"))) {
            continue;
        }
        let was = match &a.detail {
            Some(DetailSource::Library(name)) => name.trim_start_matches("library:").to_string(),
            _ => "its detail".to_string(),
        };
        a.detail = Some(DetailSource::Library(format!("library:{PLAIN}")));
        a.reason = Some(format!("{NARROW_PART}{was} → {PLAIN}: {why}"));
    }
}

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
/// (`corners::reach_beyond_d`, the part of a corner's ask that no d can shrink), with the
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
    let user: std::collections::BTreeSet<u32> = config
        .assign
        .iter()
        .chain(config.overrides.iter())
        .map(|a| a.edge)
        .collect();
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
    let before: Vec<(u32, EdgeAssign)> = failing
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
    let mut before = before;
    let thin = one_thickness_per_part(b, assign, &user, thin, &mut before);
    let joined: Vec<(u32, u32)> = thin
        .iter()
        .filter_map(|&(e, _, from)| Some((e, from?)))
        .collect();
    for (e, t, from) in thin {
        let a = &mut assign[e as usize];
        if let Some(from) = from {
            let was = if a.detail == Some(DetailSource::Library(format!("library:{PLAIN}"))) {
                PLAIN.to_string()
            } else {
                "its detail".to_string()
            };
            let keep = a
                .reason
                .as_deref()
                .and_then(|r| r.strip_prefix(NARROW_PART))
                .map(|r| format!("; {r}"))
                .unwrap_or_default();
            a.detail = Some(DetailSource::Embedded(thin_layer(t)));
            a.reason = Some(format!(
                "{NARROW_PART}{was} thinned to {t:.2} m: the plain layer of one part is one thickness, that of edge {from} (docs/ALGORITHM.md §13){keep}"
            ));
            continue;
        }
        let was = a
            .reason
            .as_deref()
            .and_then(|r| r.strip_prefix(NARROW_PART))
            .and_then(|r| r.split(" → ").next())
            .unwrap_or(PLAIN)
            .to_string();
        a.detail = Some(DetailSource::Embedded(thin_layer(t)));
        a.reason = Some(format!(
            "{NARROW_PART}{was} → {PLAIN} thinned to {t:.2} m: {}",
            why(e)
        ));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn lib(name: &str) -> DetailSource {
        DetailSource::Library(format!("library:{name}"))
    }

    /// The reaches at the drawn θ (90°), read off the library's drawings: the insulated
    /// wall corner's band is 0.30 m wide on both walls (its description), the parapet
    /// reaches nothing into the roof (its coping and upstand stand outside it) and 0.125 m
    /// down the wall (the coping's front meets the insulation there), the plain layer
    /// stays outside both faces.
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

    #[test]
    fn reach_is_the_proper_part_along_each_axis() {
        let at = |name: &str| reach(&lib(name), 90.0, 0.01, 5.0).unwrap();
        let close =
            |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9;
        assert!(
            close(at("insulated-wall-corner"), [0.30, 0.30]),
            "{:?}",
            at("insulated-wall-corner")
        );
        assert!(close(at("parapet"), [0.0, 0.125]), "{:?}", at("parapet"));
        assert!(close(at(PLAIN), [0.0, 0.0]), "{:?}", at(PLAIN));
        // an embedded (the designer's own) detail is not read: never narrowed
        assert!(reach(
            &DetailSource::Embedded(serde_json::json!({})),
            90.0,
            0.01,
            5.0
        )
        .is_none());
    }
}
