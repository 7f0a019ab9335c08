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
//! An edge too short for its own detail along it is `short_edge`'s rule; both name their
//! edges with the reason prefix `NARROW_PART`.

use super::config::EdgeAssign;
use crate::config::DetailSource;
use crate::detail::{instance, library_detail, Buildability};
use crate::geom::DetMath;
use crate::skeleton::extract::BuildingSkeleton;

/// The library's plain layer, the narrow part's detail.
pub(super) const PLAIN: &str = "uniform-layer";
/// How the reason of an edge given the plain layer for a narrow part begins.
pub(super) const NARROW_PART: &str = "a narrow part: ";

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
pub(super) fn reach(
    source: &DetailSource,
    theta_deg: f64,
    t: f64,
    alpha_deg: f64,
) -> Option<[f64; 2]> {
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
pub(super) fn neighbour_in(b: &BuildingSkeleton, c: u32, e: u32, f: u32) -> Option<(u32, f64)> {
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
