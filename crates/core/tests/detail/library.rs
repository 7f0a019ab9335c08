#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! The built-in library (Fig. 5.7): every detail reads, is regular, and meets the rules
//! the later stages rely on; the parapet reproduces Tables 5.1 and 5.2.

use cornerfold::{
    axis2_direction, bisector_crossings, contour_attributes, instance, library_detail,
    library_names, Buildability, Orientation,
};
use glam::DVec2;

#[test]
fn every_library_detail_reads_and_is_usable_at_its_angle() {
    assert!(library_names().len() >= 6);
    for name in library_names() {
        let d = library_detail(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(d.name, name);
        // Drawn at 90°, except the details of re-entrant edges (270°).
        let drawn = if name == "inner-wall-corner" || name == "roof-valley" {
            270.0
        } else {
            90.0
        };
        assert_eq!(d.theta_deg, drawn);
        let axis2 = axis2_direction(drawn.to_radians());
        for (c, contour) in d.contours.iter().enumerate() {
            let n = contour.segments.len();
            assert_eq!(
                contour.segments[0].orientation,
                Orientation::ParallelAxis1,
                "{name} contour {c}"
            );
            assert_eq!(
                contour.segments[n - 1].orientation,
                Orientation::ParallelAxis2,
                "{name} contour {c}"
            );
            let crossings = bisector_crossings(&contour.points, drawn.to_radians());
            assert_eq!(crossings.len(), 1, "{name} contour {c}");
            if c == 0 {
                assert!(
                    crossings[0].outward,
                    "{name}: the envelope crosses the outward bisector"
                );
            }
            for (k, w) in contour.points.windows(2).enumerate() {
                assert!(
                    (w[1] - w[0]).length() >= 0.02,
                    "{name} contour {c} segment {k} shorter than 0.02 m"
                );
            }
            for k in 1..n {
                let a = contour.points[k - 1] - contour.points[k];
                let b = contour.points[k + 1] - contour.points[k];
                let angle = (a.perp_dot(b).abs()).atan2(a.dot(b)).to_degrees();
                assert!(
                    angle >= 20.0,
                    "{name} contour {c}: angle {angle}° at point {k}"
                );
            }
            // Regular: `=` exactly parallel to axis 1, `|` exactly to axis 2 (vertical at 90° and 270°).
            for (k, s) in contour.segments.iter().enumerate() {
                let (p, q) = (contour.points[k], contour.points[k + 1]);
                match s.orientation {
                    Orientation::ParallelAxis1 => assert_eq!(p.y, q.y, "{name} {c}/{k}"),
                    Orientation::ParallelAxis2 => {
                        assert!((p.x - q.x).abs() < 1e-15, "{name} {c}/{k}")
                    }
                    Orientation::Angled => {}
                }
            }
            // Free ends reach well past the features (0.6–1.2 m from v0).
            assert!(
                contour.points[0].x >= 0.6 && contour.points[n].dot(axis2) >= 0.6,
                "{name} contour {c}"
            );
        }
        let env = &d.contours[0];
        // (The inside angles, wall corner and roof valley, meet in a plain angle: no
        // fixed-shape segment.)
        if name != "uniform-layer" && name != "inner-wall-corner" && name != "roof-valley" {
            assert!(
                env.segments.iter().any(|s| s.fixed_shape.is_some()),
                "{name} has a fixed shape"
            );
        }
        assert!(
            env.segments
                .iter()
                .any(|s| s.orientation != Orientation::Angled && s.fixed_shape.is_none()),
            "{name} has a parallel set"
        );
        // The instance at its own angle is the detail itself (no rotation, nothing to repair).
        let i = instance(&d, drawn, &Buildability::default()).unwrap();
        for (a, b) in i.contours.iter().zip(&d.contours) {
            // (bit-exact at 90°; at 270° cos θ is not exactly 0 and a free end moves by 1 ulp)
            let tol = if drawn == 90.0 { 0.0 } else { 1e-12 };
            assert!(
                a.points
                    .iter()
                    .zip(&b.points)
                    .all(|(p, q)| (*p - *q).length() <= tol),
                "{name}: {:?} vs {:?}",
                a.points,
                b.points
            );
        }
    }
}

#[test]
fn library_prefix_and_unknown_names() {
    assert_eq!(library_detail("library:eave").unwrap().name, "eave");
    let e = library_detail("gutter").unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("library:gutter") && text.contains("parapet") && text.contains("ridge"),
        "{text}"
    );
    assert_eq!(e.kind(), cornerfold::ErrorKind::BadInput);
}

/// Table 5.1 (L per segment, drawing units) against the drawn points of the parapet
/// file, 1 unit = 5 mm (docs/formats.md). F01–F06 are the envelope, F10–F07 the interior.
#[test]
fn parapet_reproduces_table_5_1_lengths() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../public/library/parapet.detail.json"
    ))
    .unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let pts = |c: usize| -> Vec<DVec2> {
        v["contours"][c]["points"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| DVec2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect()
    };
    let unit = 0.005;
    let lengths = |p: Vec<DVec2>| -> Vec<f64> {
        p.windows(2)
            .map(|w| (w[1] - w[0]).length() / unit)
            .collect()
    };
    let envelope = [125.01, 22.82, 100.05, 51.56, 70.71, 100.00];
    let interior = [65.00, 50.00, 50.00, 65.00]; // F10, F09, F08, F07
    for (got, want) in lengths(pts(0)).iter().zip(envelope) {
        assert!((got - want).abs() < 0.006, "{got} vs {want}");
    }
    for (got, want) in lengths(pts(1)).iter().zip(interior) {
        assert!((got - want).abs() < 0.006, "{got} vs {want}");
    }
    // Table 5.1 L2 of F03 (3.11) and L2 of F01 (1.25): the drawn falls.
    let e = pts(0);
    assert!(((e[3].y - e[2].y) / unit - 3.11).abs() < 0.006);
    assert!(((e[1].y - e[0].y) / unit - 1.25).abs() < 0.006);
}

/// Table 5.2: parallel-set distances once the expert's classes are made exact.
#[test]
fn parapet_reproduces_table_5_2_distances() {
    let d = library_detail("parapet").unwrap();
    let unit = 0.005;
    let dist = |c: usize| -> Vec<Option<f64>> {
        contour_attributes(&d.contours[c], 90.0)
            .iter()
            .map(|a| a.parallel_set_distance.map(|x| x / unit))
            .collect()
    };
    let env = dist(0);
    // F01: set 1 at 50; F03: set 1 at 75; F06: set 2 at 50. F02, F04 are fixed `|`.
    assert!((env[0].unwrap() - 50.0).abs() < 1e-9);
    assert!((env[2].unwrap() - 75.0).abs() < 1e-9);
    assert!((env[5].unwrap() - 50.0).abs() < 1e-9);
    assert_eq!(env[4], None);
    let int = dist(1);
    // F10 at −10 (set 1), F09 at 60 in the table but inside the wall (−60, see docs),
    // F08 at −60 (set 1), F07 at −10 (set 2).
    assert!((int[0].unwrap() + 10.0).abs() < 1e-9);
    assert!((int[1].unwrap() + 60.0).abs() < 1e-9);
    assert!((int[2].unwrap() + 60.0).abs() < 1e-9);
    assert!((int[3].unwrap() + 10.0).abs() < 1e-9);
    // Fixed shape F02–F05 (Table 5.2 "pos. to Axis"): F02 ⊥ ending at d = 50, F03 ∥ at
    // d = 75, F04 ⊥ ending at d = 25, F05 ∠ ending at d = −25 (distances to axis 1).
    let p = &d.contours[0].points;
    assert!(
        (p[1].y / unit - 50.0).abs() < 1e-9
            && (p[4].y / unit - 25.0).abs() < 1e-9
            && (p[5].y / unit + 25.0).abs() < 1e-9
    );
    for k in 1..=4 {
        assert_eq!(d.contours[0].segments[k].fixed_shape, Some(1));
    }
}
