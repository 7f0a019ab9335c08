//! Hand-checked compositions on the cube corner (SPEC's worked example and Fig. 6.7).

use crate::geom::DetMath;
use glam::{DVec2, DVec3};

use super::*;
use crate::feature::FeatureOrientation;

/// A uniform layer of thickness `t` outside both axes for the axes angle θ: the line
/// y = t and the line parallel to axis 2 at distance t outside it, with free ends `len`
/// along each axis. Built through serde so that added descriptor fields keep defaults.
pub(crate) fn layer(name: &str, theta_deg: f64, t: f64, len: f64) -> Detail {
    let th = theta_deg.to_radians();
    let corner = DVec2::new(-t * (1.0 + th.dcos()) / th.dsin(), t);
    let end2 = corner + DVec2::new(th.dcos(), -th.dsin()) * len;
    serde_json::from_value(serde_json::json!({
        "name": name,
        "theta_deg": theta_deg,
        "contours": [{
            "points": [[len, t], [corner.x, corner.y], [end2.x, end2.y]],
            "segments": [{"orientation": "="}, {"orientation": "|"}]
        }]
    }))
    .expect("test detail")
}

pub(crate) fn cube() -> CornerSkeleton {
    CornerSkeleton {
        top: DVec3::ZERO,
        edges: vec![-DVec3::X, -DVec3::Y, -DVec3::Z],
        scales: Vec::new(),
    }
}

fn params(d: f64) -> Params {
    Params {
        d: Some(d),
        ..Params::default()
    }
}

#[test]
fn cube_with_uniform_layer_is_one_jc_feature_per_face() {
    // SPEC worked example: joint points (−d−t, t, t) etc., length √2·(d + 2t).
    let (d, t) = (2.0, 0.3);
    let details: Vec<_> = (0..3).map(|_| layer("layer", 90.0, t, 0.5)).collect();
    let c = compose(&cube(), &details, &params(d)).unwrap();
    assert_eq!(c.collections.len(), 3);
    let joints = [
        DVec3::new(-d - t, t, t),
        DVec3::new(t, -d - t, t),
        DVec3::new(t, t, -d - t),
    ];
    for (f, col) in c.collections.iter().enumerate() {
        assert_eq!(col.features.len(), 1, "face {f}: {:?}", col.vertices);
        let feat = &col.features[0];
        assert_eq!(feat.descriptor.orientation, FeatureOrientation::Horizontal);
        assert!(feat.descriptor.joint_continuity);
        let (a, b) = (col.vertices[0], col.vertices[1]);
        assert!((a.y - t).abs() < 1e-12 && (b.y - t).abs() < 1e-12);
        assert!(((b - a).length() - 2f64.sqrt() * (d + 2.0 * t)).abs() < 1e-12);
        let frame = c.skeleton.face_frame(f);
        assert!(
            (frame.point(d, a) - joints[f]).length() < 1e-12,
            "face {f} left joint {}",
            frame.point(d, a)
        );
        assert!(
            (frame.point(d, b) - joints[(f + 1) % 3]).length() < 1e-12,
            "face {f} right joint {}",
            frame.point(d, b)
        );
    }
    let ids: Vec<u32> = c
        .collections
        .iter()
        .flat_map(|c| c.features.iter().map(|f| f.id))
        .collect();
    assert_eq!(ids, vec![0, 1, 2]);
    assert_eq!(c.theta_deg, vec![90.0; 3]);
}

#[test]
fn default_d_is_the_enclosing_diameter() {
    let details: Vec<_> = (0..3).map(|_| layer("layer", 90.0, 0.3, 0.4)).collect();
    // farthest point: (0.4, 0.3) → radius 0.5
    let c = compose(&cube(), &details, &Params::default()).unwrap();
    assert!((c.d - 1.0).abs() < 1e-12);
}

#[test]
fn edge_composition_places_axis_2_on_u2() {
    let k = cube();
    let d = 2.0;
    // axis 2 of edge 0 at θ = 90° is (0, −1): it must run along −z in face 2 (y = 0).
    let p = place(&k, 0, d, DVec2::new(0.0, -1.0));
    assert!((p - DVec3::new(-d, 0.0, -1.0)).length() < 1e-12, "{p}");
    let q = place(&k, 0, d, DVec2::new(1.0, 0.5));
    assert!((q - DVec3::new(-d, -1.0, 0.5)).length() < 1e-12, "{q}");
}

#[test]
fn different_heights_get_a_step_on_the_higher_polyline() {
    // Face 0 gets edge 0's layer at 0.3 and edge 1's at 0.1: |Δh| > T, so a vertical
    // step at the higher (left) free end x = −a/2 + 0.5·√2 (Fig. 6.7 b).
    let d = 2.0;
    let details = vec![
        layer("thick", 90.0, 0.3, 0.5),
        layer("thin", 90.0, 0.1, 0.5),
        layer("thick", 90.0, 0.3, 0.5),
    ];
    let c = compose(&cube(), &details, &params(d)).unwrap();
    let col = &c.collections[0];
    let half_a = d * std::f64::consts::FRAC_1_SQRT_2;
    let s2 = 2f64.sqrt();
    // joint lines lean outward: x grows by √2 per unit height (tan φ = 1/√2)
    let expect = [
        DVec2::new(-half_a - 0.3 * s2, 0.3),
        DVec2::new(-half_a + 0.5 * s2, 0.3),
        DVec2::new(-half_a + 0.5 * s2, 0.1),
        DVec2::new(half_a + 0.1 * s2, 0.1),
    ];
    assert_eq!(col.vertices.len(), 4, "{:?}", col.vertices);
    for (v, e) in col.vertices.iter().zip(expect) {
        assert!((*v - e).length() < 1e-12, "{v} vs {e}");
    }
    let o: Vec<_> = col
        .features
        .iter()
        .map(|f| f.descriptor.orientation)
        .collect();
    assert_eq!(
        o,
        vec![
            FeatureOrientation::Horizontal,
            FeatureOrientation::Vertical,
            FeatureOrientation::Horizontal
        ]
    );
    let owners: Vec<_> = col.features.iter().map(|f| f.owner_edge).collect();
    assert_eq!(owners, vec![0, 0, 1]);
    assert!(
        col.features[0].descriptor.joint_continuity && col.features[2].descriptor.joint_continuity
    );
    assert!(!col.features[1].descriptor.joint_continuity);
}

#[test]
fn heights_within_t_adopt_the_higher_one() {
    // 0.300 and 0.305 differ by less than T = 0.01: the free ends adopt 0.305 (the higher).
    // Edge 0's end segment starts at its joint, so it cannot slide: its free end tilts up
    // to 0.305 and edge 1's horizontal meets it at x = −a/2 + 0.5·√2.
    let d = 2.0;
    let details = vec![
        layer("a", 90.0, 0.3, 0.5),
        layer("b", 90.0, 0.305, 0.5),
        layer("a", 90.0, 0.3, 0.5),
    ];
    let c = compose(&cube(), &details, &params(d)).unwrap();
    let col = &c.collections[0];
    let half_a = d * std::f64::consts::FRAC_1_SQRT_2;
    let s2 = 2f64.sqrt();
    let expect = [
        DVec2::new(-half_a - 0.3 * s2, 0.3),
        DVec2::new(-half_a + 0.5 * s2, 0.305),
        DVec2::new(half_a + 0.305 * s2, 0.305),
    ];
    assert_eq!(col.vertices.len(), 3, "{:?}", col.vertices);
    for (v, e) in col.vertices.iter().zip(expect) {
        assert!((*v - e).length() < 1e-12, "{v} vs {e}");
    }
    let o: Vec<_> = col
        .features
        .iter()
        .map(|f| f.descriptor.orientation)
        .collect();
    assert_eq!(
        o,
        vec![FeatureOrientation::Slanted, FeatureOrientation::Horizontal]
    );
    // 0.300 and 0.315 differ by more than T: a step instead
    let details = vec![
        layer("a", 90.0, 0.3, 0.5),
        layer("b", 90.0, 0.315, 0.5),
        layer("a", 90.0, 0.3, 0.5),
    ];
    let c = compose(&cube(), &details, &params(d)).unwrap();
    assert_eq!(
        c.collections[0].features[1].descriptor.orientation,
        FeatureOrientation::Vertical
    );
}

#[test]
fn mirroring_swaps_the_axes() {
    let det = layer("l", 90.0, 0.3, 0.5);
    let m = mirror_detail(&det);
    // The reflection across the bisector (1, −1)/√2 maps (x, y) to (−y, −x): the axis-1
    // free end (0.5, 0.3) becomes (−0.3, −0.5) and goes last; the axis-2 free end
    // (−0.3, −0.2) becomes (0.2, 0.3) and goes first.
    let pts = &m.contours[0].points;
    assert!(
        (pts[2] - DVec2::new(-0.3, -0.5)).length() < 1e-12,
        "{pts:?}"
    );
    assert!((pts[0] - DVec2::new(0.2, 0.3)).length() < 1e-12, "{pts:?}");
    assert_eq!(
        m.contours[0].segments[0].orientation,
        crate::detail::Orientation::ParallelAxis1
    );
    assert_eq!(
        m.contours[0].segments[1].orientation,
        crate::detail::Orientation::ParallelAxis2
    );
    let back = mirror_detail(&m);
    for (p, q) in back.contours[0].points.iter().zip(&det.contours[0].points) {
        assert!((*p - *q).length() < 1e-12);
    }
}

#[test]
fn a_detail_that_misses_the_bisector_is_named() {
    let mut det = layer("short", 90.0, 0.3, 0.5);
    // keep only the axis-1 layer, far from the corner: the bisector ray never meets it
    det.contours[0].points = vec![DVec2::new(0.5, 0.3), DVec2::new(0.2, 0.3)];
    det.contours[0].segments.truncate(1);
    let details = vec![det, layer("a", 90.0, 0.3, 0.5), layer("a", 90.0, 0.3, 0.5)];
    let e = compose(&cube(), &details, &params(2.0)).unwrap_err();
    let s = e.to_string();
    assert!(
        s.contains("edge 0 (detail \"short\"): contours[0]") && s.contains("0 times"),
        "{s}"
    );
}

#[test]
fn a_detail_for_another_theta_is_refused() {
    let details = vec![
        layer("a", 60.0, 0.3, 0.5),
        layer("a", 90.0, 0.3, 0.5),
        layer("a", 90.0, 0.3, 0.5),
    ];
    let e = compose(&cube(), &details, &params(2.0)).unwrap_err();
    assert!(e.to_string().contains("edge 0"), "{e}");
}

#[test]
fn a_free_end_below_the_base_line_cannot_be_joined() {
    // Fig. 6.7 c/d: edge 0's roof part ends in a segment that dives below the base line
    // (free end at y = −0.05). Its line meets edge 1's layer (y = 0.3) only behind it, and
    // every step would keep a vertex below the base line: a typed error naming face 0.
    let mut det = layer("diving", 90.0, 0.3, 0.5);
    det.contours[0].points = vec![
        DVec2::new(0.5, -0.05),
        DVec2::new(0.2, 0.3),
        DVec2::new(-0.3, 0.3),
        DVec2::new(-0.3, -0.5),
    ];
    let mut angled = det.contours[0].segments[0].clone();
    angled.orientation = crate::detail::Orientation::Angled;
    det.contours[0].segments.insert(0, angled);
    let details = vec![det, layer("a", 90.0, 0.3, 0.5), layer("a", 90.0, 0.3, 0.5)];
    let e = compose(&cube(), &details, &params(2.0)).unwrap_err();
    let s = e.to_string();
    assert!(
        s.starts_with("face 0 (between edge 0 (detail \"diving\")") && s.contains("base line"),
        "{s}"
    );
    assert_eq!(e.kind(), ErrorKind::BadInput);
}

/// A uniform layer at θ = 90° whose corner (on the bisector) is chamfered by a segment of
/// exactly T (what the §5.3 repair of a sharp instance cuts): the bisector would split the
/// chamfer into two halves of T/2, two joint-adjacent features shorter than T whose last
/// sections border the cap. The split cuts the chamfer deeper, parallel to itself, until
/// each face gets T of it; the layer's faces keep their lines.
#[test]
fn a_chamfer_the_bisector_splits_is_cut_deep_enough_for_t_in_each_face() {
    let (t_layer, len, tt) = (0.3, 2.0, 0.05);
    let c = tt / 2f64.sqrt();
    let detail: Detail = serde_json::from_value(serde_json::json!({
        "name": "chamfered",
        "theta_deg": 90.0,
        "contours": [{
            "points": [[len, t_layer], [-t_layer + c, t_layer], [-t_layer, t_layer - c], [-t_layer, -len]],
            "segments": [{"orientation": "="}, {"orientation": "<"}, {"orientation": "|"}]
        }]
    }))
    .expect("test detail");
    let theta = 90f64.to_radians();
    let (a1, a2) = edge::split_envelope(&detail, theta, tt, 0, "edge 0").unwrap();
    let crossing = a1.last();
    assert_eq!(crossing, a2.vertices[0]);
    // on the outward bisector ray
    let b = outward_bisector(theta);
    assert!(crate::geom::cross2(b, crossing).abs() < 1e-12 && crossing.dot(b) > 0.0);
    // each part of the chamfer is T, the chamfer keeps its direction (45°)
    let first = a1.vertices[a1.vertices.len() - 2];
    let second = a2.vertices[1];
    for part in [crossing - first, second - crossing] {
        assert!((part.length() - tt).abs() < 1e-12, "{part:?}");
        assert!((part.x - part.y).abs() < 1e-12, "45° chamfer: {part:?}");
    }
    // the neighbours keep their lines: the top at y = t, the side at x = −t
    assert!((first.y - t_layer).abs() < 1e-12);
    assert!((second.x + t_layer).abs() < 1e-12);
    // with T below half the chamfer nothing moves
    let (b1, _) = edge::split_envelope(&detail, theta, 0.4 * tt, 0, "edge 0").unwrap();
    assert!(
        (b1.vertices[b1.vertices.len() - 2] - DVec2::new(-t_layer + c, t_layer)).length() < 1e-15
    );
}

/// A layer 0.30 thick over axis 1 and 0.32 over axis 2 at θ = 90°: its outer corner lies
/// 0.02 from the bisector's crossing with the top, so the split would give face i−1 a
/// 0.02 part of the top (< T = 0.05). The corner is cut off by a chamfer normal to the
/// bisector whose parts in both faces are at least T; the top and the side keep their lines.
#[test]
fn a_corner_next_to_the_bisector_is_chamfered_for_t_in_each_face() {
    let (top, side, len, tt) = (0.30, 0.32, 2.0, 0.05);
    let detail: Detail = serde_json::from_value(serde_json::json!({
        "name": "unequal",
        "theta_deg": 90.0,
        "contours": [{
            "points": [[len, top], [-side, top], [-side, -len]],
            "segments": [{"orientation": "="}, {"orientation": "|"}]
        }]
    }))
    .expect("test detail");
    let theta = 90f64.to_radians();
    let (a1, a2) = edge::split_envelope(&detail, theta, tt, 0, "edge 0").unwrap();
    let crossing = a1.last();
    let b = outward_bisector(theta);
    assert!(crate::geom::cross2(b, crossing).abs() < 1e-12 && crossing.dot(b) > 0.0);
    // the segments at the crossing are the chamfer's two parts (no source), normal to b
    let (m1, m2) = (a1.segments.len(), a2.segments.len());
    assert!(a1.segments[m1 - 1].source.is_none() && a2.segments[0].source.is_none());
    let (from, to) = (a1.vertices[m1 - 1], a2.vertices[1]);
    for part in [crossing - from, to - crossing] {
        assert!(part.length() >= tt * (1.0 - 1e-9), "{part:?}");
        assert!(
            part.dot(b).abs() < 1e-12,
            "normal to the bisector: {part:?}"
        );
    }
    assert!((from.y - top).abs() < 1e-12, "on the top: {from:?}");
    assert!((to.x + side).abs() < 1e-12, "on the side: {to:?}");
    // the rest of the detail is unchanged
    assert_eq!(a1.vertices[0], DVec2::new(len, top));
    assert_eq!(a2.last(), DVec2::new(-side, -len));
    assert_eq!(m2, 2);
}

/// The eave mirrored at θ = 57.5° (random corner 960): the bisector crosses the roof's
/// line (drawn parallel to axis 2) 3 mm past its corner with the fascia (P), which runs
/// almost normal to the bisector, so no chamfer normal to it keeps the fascia ≥ T. The
/// fascia is moved parallel to itself until P lies on the crossing: face i gets the fascia
/// as its joint-adjacent segment, face i−1 the roof whole; no part shorter than T.
#[test]
fn a_corner_millimetres_off_the_bisector_is_moved_onto_it() {
    let tt = 0.036488483243782184;
    let points = [
        [0.75771, 0.20000],
        [-0.22229, 0.20000],
        [-0.33615, 0.37869],
        [-0.39675, 0.39936],
        [-0.54855, 0.30263],
        [0.23062, -0.92022],
    ];
    let detail: Detail = serde_json::from_value(serde_json::json!({
        "name": "eave-mirrored",
        "theta_deg": 57.49572456217362,
        "contours": [{
            "points": points,
            "segments": [{"orientation": "="}, {"orientation": "<"}, {"orientation": "<"},
                         {"orientation": "<"}, {"orientation": "|"}]
        }]
    }))
    .expect("test detail");
    let theta = 57.49572456217362f64.to_radians();
    let (a1, a2) = edge::split_envelope(&detail, theta, tt, 0, "edge 0").unwrap();
    let crossing = a1.last();
    assert_eq!(crossing, a2.vertices[0]);
    let b = outward_bisector(theta);
    assert!(crate::geom::cross2(b, crossing).abs() < 1e-12 && crossing.dot(b) > 0.0);
    // face i ends with the fascia (segment 3), face i−1 starts with the roof (segment 4)
    let (m1, m2) = (a1.segments.len(), a2.segments.len());
    let source = |s: &polyline::SegmentInfo| s.source.map(|s| s.segment);
    assert_eq!(source(&a1.segments[m1 - 1]), Some(3));
    assert_eq!((m2, source(&a2.segments[0])), (1, Some(4)));
    for part in [crossing - a1.vertices[m1 - 1], a2.vertices[1] - crossing] {
        assert!(part.length() >= tt, "{part:?}");
    }
    // the fascia keeps its direction; the roof its line
    let p = |k: usize| DVec2::new(points[k][0], points[k][1]);
    let fascia = crossing - a1.vertices[m1 - 1];
    assert!(crate::geom::cross2(fascia, p(4) - p(3)).abs() < 1e-9 * fascia.length());
    assert!(crate::geom::cross2(crossing - p(5), p(4) - p(5)).abs() < 1e-9);
    assert!((crossing - p(4)).length() < tt);
}
