#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Template instances (§5.3): the rotation algorithm of Fig. 5.5, the buildability repair
//! of Fig. 5.6 and the interpolation of Fig. 5.8, on every library detail.

use cornerfold::{
    axis2_direction, bisector_crossings, distance_to_axis1, distance_to_axis2, instance,
    interpolate_stored, library_detail, library_names, outward_bisector, parse_detail_json, rotate,
    Buildability, Contour, Detail, InterpolationVariable, Orientation, StoredInstance,
};
use glam::DVec2;

const THETAS: [f64; 7] = [30.0, 45.0, 60.0, 90.0, 120.0, 138.19, 150.0];

/// Axis 2 turns clockwise from (0, −1) at 90° to (cos θ, −sin θ): the rotation that moves
/// everything fixed to axis 2, written from that definition.
/// `v` of a detail drawn at θ0 = 90° turned with axis 2 to θ (`with_axis2_from` for any θ0).
fn with_axis2(v: DVec2, theta_deg: f64) -> DVec2 {
    with_axis2_from(v, 90.0, theta_deg)
}

fn with_axis2_from(v: DVec2, theta0_deg: f64, theta_deg: f64) -> DVec2 {
    let d = (theta_deg - theta0_deg).to_radians();
    DVec2::new(
        v.x * d.cos() + v.y * d.sin(),
        -v.x * d.sin() + v.y * d.cos(),
    )
}

fn dist_to_line(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let u = (b - a).normalize();
    (p - a).perp_dot(u).abs()
}

fn angle_deg(a: DVec2, b: DVec2) -> f64 {
    a.perp_dot(b).abs().atan2(a.dot(b)).to_degrees()
}

/// Every property an instance must have; `what` names the case in failures.
fn check_instance(base: &Detail, inst: &Detail, theta: f64, b: &Buildability, what: &str) {
    let t = theta.to_radians();
    assert!((with_axis2(DVec2::new(0.0, -1.0), theta) - axis2_direction(t)).length() < 1e-12);
    for (c, (ic, bc)) in inst.contours.iter().zip(&base.contours).enumerate() {
        let n = ic.segments.len();
        assert_eq!(ic.points.len(), n + 1, "{what} contour {c}");
        // Buildable (Fig. 5.6): no segment < T, no angle < α.
        for (k, w) in ic.points.windows(2).enumerate() {
            let len = (w[1] - w[0]).length();
            assert!(
                len >= b.t * (1.0 - 1e-9),
                "{what} contour {c} segment {k}: length {len} < T"
            );
        }
        for k in 1..n {
            let a = angle_deg(
                ic.points[k - 1] - ic.points[k],
                ic.points[k + 1] - ic.points[k],
            );
            assert!(
                a >= b.alpha_deg - 1e-9,
                "{what} contour {c} point {k}: angle {a}° < α"
            );
        }
        // Free ends parallel to their axes; the contour crosses the bisector once.
        assert_eq!(
            ic.segments[0].orientation,
            Orientation::ParallelAxis1,
            "{what} contour {c}"
        );
        assert_eq!(
            ic.segments[n - 1].orientation,
            Orientation::ParallelAxis2,
            "{what} contour {c}"
        );
        let xs = bisector_crossings(&ic.points, t);
        assert_eq!(xs.len(), 1, "{what} contour {c}: bisector crossings");
        if c == 0 {
            assert!(
                xs[0].outward,
                "{what}: envelope crosses the outward bisector"
            );
        }
        for (j, s) in ic.segments.iter().enumerate() {
            let (p, q) = (ic.points[j], ic.points[j + 1]);
            let Some(k) = s.origin.map(|k| k as usize) else {
                assert!(
                    s.generated,
                    "{what} contour {c} segment {j}: neither from the detail nor generated"
                );
                continue;
            };
            let bs = &bc.segments[k];
            let (p0, q0) = (bc.points[k], bc.points[k + 1]);
            // Fixed shapes keep their pose to their axis and v0 (§5.3).
            if let Some(axis) = bs.fixed_to_axis() {
                let (a, e) = if axis == 1 {
                    (p0, q0)
                } else {
                    (
                        with_axis2_from(p0, base.theta_deg, theta),
                        with_axis2_from(q0, base.theta_deg, theta),
                    )
                };
                assert!(
                    dist_to_line(p, a, e) < 1e-9 && dist_to_line(q, a, e) < 1e-9,
                    "{what} contour {c} segment {j} left its pose"
                );
                assert!(
                    (q - p).dot(e - a) > 0.0,
                    "{what} contour {c} segment {j} turned over"
                );
            }
            // Parallel sets keep their distance to their axis (Table 5.2).
            match (bs.orientation, bs.fixed_to_axis()) {
                (Orientation::ParallelAxis1, None | Some(1)) => {
                    let d0 = distance_to_axis1(p0);
                    assert!(
                        (distance_to_axis1(p) - d0).abs() < 1e-9
                            && (distance_to_axis1(q) - d0).abs() < 1e-9,
                        "{what} {c}/{j}"
                    );
                    assert_eq!(s.orientation, Orientation::ParallelAxis1);
                }
                (Orientation::ParallelAxis2, None | Some(2)) => {
                    let d0 = distance_to_axis2(p0, base.theta_deg.to_radians());
                    assert!(
                        (distance_to_axis2(p, t) - d0).abs() < 1e-9
                            && (distance_to_axis2(q, t) - d0).abs() < 1e-9,
                        "{what} {c}/{j}"
                    );
                    assert_eq!(s.orientation, Orientation::ParallelAxis2);
                }
                _ => {}
            }
        }
        // Consecutive members of one fixed shape keep their common vertex in place.
        for j in 1..n {
            let (a, e) = (&ic.segments[j - 1], &ic.segments[j]);
            if let (Some(ka), Some(ke)) = (a.origin, e.origin) {
                if ke == ka + 1 && a.fixed_shape.is_some() && a.fixed_shape == e.fixed_shape {
                    let v0 = bc.points[ke as usize];
                    let want = if a.fixed_to_axis() == Some(1) {
                        v0
                    } else {
                        with_axis2(v0, theta)
                    };
                    assert!(
                        (ic.points[j] - want).length() < 1e-9,
                        "{what} contour {c}: fixed vertex {j} moved"
                    );
                }
            }
        }
    }
}

#[test]
fn every_library_detail_at_every_required_angle() {
    let b = Buildability::default();
    for name in library_names() {
        let d = library_detail(name).unwrap();
        for theta in THETAS {
            let what = format!("{name} at {theta}°");
            let inst = instance(&d, theta, &b).unwrap_or_else(|e| panic!("{what}: {e}"));
            assert_eq!(inst.theta_deg, theta);
            check_instance(&d, &inst, theta, &b, &what);
            // At these angles and thresholds no fixed-shape member is lost (at extreme
            // angles the rotation or the repair may eliminate one: docs/ALGORITHM.md).
            for (c, (ic, bc)) in inst.contours.iter().zip(&d.contours).enumerate() {
                for (k, s) in bc.segments.iter().enumerate() {
                    if s.fixed_shape.is_some() {
                        assert!(
                            ic.segments.iter().any(|x| x.origin == Some(k as u32)),
                            "{what} contour {c}: fixed segment {k} lost"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn sweep_never_panics_and_every_instance_holds() {
    // Every degree from 2° to 178° and stricter thresholds: an instance is either valid or a
    // typed "unbuildable" error, never an internal error.
    let mut unbuildable = 0;
    for b in [
        Buildability::default(),
        Buildability {
            t: 0.03,
            alpha_deg: 35.0,
        },
    ] {
        for name in library_names() {
            let d = library_detail(name).unwrap();
            for step in 2..=178 {
                let theta = step as f64;
                match instance(&d, theta, &b) {
                    Ok(inst) => check_instance(
                        &d,
                        &inst,
                        theta,
                        &b,
                        &format!("{name} at {theta}° with {b:?}"),
                    ),
                    Err(e) => {
                        assert_eq!(
                            e.kind(),
                            cornerfold::ErrorKind::Unsolvable,
                            "{name} at {theta}°: {e}"
                        );
                        unbuildable += 1;
                    }
                }
            }
        }
    }
    assert_eq!(
        unbuildable, 0,
        "every library detail has an instance at every degree"
    );
}

#[test]
fn free_ends_keep_their_projected_length() {
    for name in library_names() {
        let d = library_detail(name).unwrap();
        for theta in THETAS {
            let r = rotate(&d, theta).unwrap();
            let t = theta.to_radians();
            for (rc, bc) in r.contours.iter().zip(&d.contours) {
                let first = |c: &Contour| (c.points[1] - c.points[0]).x.abs();
                assert!((first(rc) - first(bc)).abs() < 1e-12, "{name} {theta}");
                let n = rc.points.len();
                let m = bc.points.len();
                let l_new = (rc.points[n - 1] - rc.points[n - 2])
                    .dot(axis2_direction(t))
                    .abs();
                let l_old = (bc.points[m - 1] - bc.points[m - 2])
                    .dot(axis2_direction(d.theta_deg.to_radians()))
                    .abs();
                assert!((l_new - l_old).abs() < 1e-12, "{name} {theta}");
            }
        }
    }
}

/// The uniform layer by hand: both segments at 0.2 from their axes, so the corner point
/// lies on the bisector at 0.2 / sin(θ/2) from v0.
#[test]
fn uniform_layer_corner_by_hand() {
    let d = library_detail("uniform-layer").unwrap();
    for theta in THETAS {
        let i = instance(&d, theta, &Buildability::default()).unwrap();
        let t = theta.to_radians();
        let corner = i.contours[0].points[1];
        let want = outward_bisector(t) * (0.2 / (0.5 * t).sin());
        assert!(
            (corner - want).length() < 1e-12,
            "{theta}: {corner} vs {want}"
        );
    }
}

#[test]
fn eave_soffit_vanishes_when_the_wall_leans_out_past_the_fascia() {
    // At θ = 30° the wall line (0.2 outside axis 2) meets the soffit line (y = 0.08) at
    // x = −(0.2 + 0.08 cos 30°)/sin 30° = −0.539 < −0.50, the soffit's other end: the soffit
    // turns over and is eliminated; the bevel meets the wall directly.
    let d = library_detail("eave").unwrap();
    let x = -(0.2 + 0.08 * 30f64.to_radians().cos()) / 30f64.to_radians().sin();
    assert!(x < -0.50);
    let r = rotate(&d, 30.0).unwrap();
    let origins: Vec<Option<u32>> = r.contours[0].segments.iter().map(|s| s.origin).collect();
    assert_eq!(origins, vec![Some(0), Some(1), Some(2), Some(4)]);
    let at_60 = rotate(&d, 60.0).unwrap();
    assert_eq!(at_60.contours[0].segments.len(), 5);
}

#[test]
fn repair_chamfers_a_sharp_angle_and_removes_a_short_segment() {
    // A roof layer that turns back by 170° (a 10° spike, Fig. 5.6 right) and a 7 mm step
    // between the parapet top (`=`) and the wall (`|`), non-parallel neighbours (Fig. 5.6 left).
    let sharp = 10f64.to_radians();
    let tip = DVec2::new(0.3 + 0.5 * sharp.cos(), 0.2 + 0.5 * sharp.sin());
    let json = format!(
        r#"{{"format":"cornerfold-detail/1","name":"spike","contours":[{{"points":[[1.0,0.2],[0.3,0.2],[{},{}],[{},0.4],[-0.2,0.4],[-0.205,0.393],[-0.205,-1.0]],
            "segments":[{{"orientation":"="}},{{"orientation":"<"}},{{"orientation":"|"}},{{"orientation":"="}},{{"orientation":"<"}},{{"orientation":"|"}}]}}]}}"#,
        tip.x, tip.y, tip.x
    );
    let d = parse_detail_json(json.as_bytes(), "spike.json").unwrap();
    let b = Buildability::default();
    let i = instance(&d, 90.0, &b).unwrap();
    let c = &i.contours[0];
    // One chamfer of length exactly T at the spike.
    let chamfers: Vec<usize> = (0..c.segments.len())
        .filter(|&k| c.segments[k].generated)
        .collect();
    assert_eq!(chamfers.len(), 1);
    let k = chamfers[0];
    assert!(((c.points[k + 1] - c.points[k]).length() - b.t).abs() < 1e-12);
    // Its two angles are equal: (180° + 10°)/2 = 95°.
    let a1 = angle_deg(c.points[k - 1] - c.points[k], c.points[k + 1] - c.points[k]);
    let a2 = angle_deg(
        c.points[k] - c.points[k + 1],
        c.points[k + 2] - c.points[k + 1],
    );
    assert!(
        (a1 - 95.0).abs() < 1e-9 && (a2 - 95.0).abs() < 1e-9,
        "{a1} {a2}"
    );
    // The 7 mm step is gone: the top and the wall meet at (−0.205, 0.4).
    assert!(c.segments.iter().all(|s| s.origin != Some(4)));
    assert!(c
        .points
        .iter()
        .any(|p| (*p - DVec2::new(-0.205, 0.4)).length() < 1e-12));
    check_instance(&d, &i, 90.0, &b, "spike");
}

/// Fig. 5.8: stored instances at 30/60/120/150° constructed by the rotation algorithm (as
/// Fig. 5.7's were, "constructed as shown in Figure 5.5"), the instance for the regular
/// pentagon's 138.19° interpolated, compared with the rotation algorithm at 138.19°. For
/// every library detail whose rotation keeps all its segments at the stored angles.
#[test]
fn interpolation_on_the_tangent_beats_interpolation_on_the_angle_at_138_19() {
    for name in ["parapet", "plinth", "uniform-layer"] {
        let d = library_detail(name).unwrap();
        let mut stored = d.clone();
        for theta in [30.0, 60.0, 120.0, 150.0] {
            let r = rotate(&d, theta).unwrap();
            stored.instances.push(StoredInstance {
                theta_deg: theta,
                contours: r.contours.iter().map(|c| c.points.clone()).collect(),
            });
        }
        let theta = 138.19;
        let truth = rotate(&d, theta).unwrap();
        let error = |v: InterpolationVariable| -> f64 {
            let i = interpolate_stored(&stored, theta, v).unwrap();
            let mut e: f64 = 0.0;
            for (a, b) in i.contours.iter().zip(&truth.contours) {
                assert_eq!(a.points.len(), b.points.len());
                for (p, q) in a.points.iter().zip(&b.points) {
                    e = e.max((*p - *q).length());
                }
            }
            e
        };
        let by_angle = error(InterpolationVariable::Angle);
        let by_tangent = error(InterpolationVariable::Tangent);
        assert!(
            by_tangent < by_angle,
            "{name}: tangent {by_tangent} vs angle {by_angle}"
        );
        // The stored angles themselves are reproduced.
        let at_120 = interpolate_stored(&stored, 120.0, InterpolationVariable::Tangent).unwrap();
        let r120 = rotate(&d, 120.0).unwrap();
        for (a, b) in at_120.contours.iter().zip(&r120.contours) {
            for (p, q) in a.points.iter().zip(&b.points) {
                assert!((*p - *q).length() < 1e-9, "{name}");
            }
        }
        // `instance` uses the stored instances when they cover θ, and still repairs.
        let via_instance = instance(&stored, theta, &Buildability::default()).unwrap();
        check_instance(
            &d,
            &via_instance,
            theta,
            &Buildability::default(),
            &format!("{name} interpolated"),
        );
    }
}

/// The `<` chamfer on the bisector (ridge, insulated wall corner) is symmetric to the
/// bisector at 90°; it must stay so at every θ: its ends swap their distances to the axes.
#[test]
fn chamfer_on_the_bisector_stays_symmetric() {
    for name in ["ridge", "insulated-wall-corner"] {
        let d = library_detail(name).unwrap();
        for theta in THETAS {
            let t = theta.to_radians();
            let i = instance(&d, theta, &Buildability::default()).unwrap();
            let c = &i.contours[0];
            let k = c
                .segments
                .iter()
                .position(|s| s.origin == Some(3))
                .unwrap_or_else(|| panic!("{name} at {theta}°: chamfer lost"));
            let (p, q) = (c.points[k], c.points[k + 1]);
            assert!(
                (distance_to_axis1(p) - distance_to_axis2(q, t)).abs() < 1e-12,
                "{name} {theta}"
            );
            assert!(
                (distance_to_axis2(p, t) - distance_to_axis1(q)).abs() < 1e-12,
                "{name} {theta}"
            );
        }
    }
}
