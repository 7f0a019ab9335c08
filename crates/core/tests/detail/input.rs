//! Reading details: JSON, OBJ and DXF, and the typed errors for bad input (file + place).

use cornerfold::{
    contour_attributes, finish_detail, instance, library_detail, library_names, parse_detail_dxf,
    parse_detail_json, parse_detail_obj, write_detail_json, Buildability, Contour, Detail,
    DetailError, ErrorKind, Orientation, SegmentDescriptor,
};
use glam::DVec2;

fn invalid_place(e: &DetailError) -> (String, String) {
    match e {
        DetailError::Invalid { file, place, .. } => (file.clone(), place.clone()),
        other => panic!("expected Invalid, got {other:?}"),
    }
}

const LAYER: &str = r#"{"format":"cornerfold-detail/1","name":"layer","contours":[{"points":[[1.0,0.2],[-0.2,0.2],[-0.2,-1.0]]}]}"#;

#[test]
fn bare_json_contour_gets_inferred_classes() {
    let d = parse_detail_json(LAYER.as_bytes(), "layer.json").unwrap();
    assert_eq!(d.theta_deg, 90.0);
    let s = &d.contours[0].segments;
    assert_eq!(
        (s[0].orientation, s[1].orientation),
        (Orientation::ParallelAxis1, Orientation::ParallelAxis2)
    );
}

#[test]
fn json_round_trip_is_exact() {
    for name in library_names() {
        let d = library_detail(name).unwrap();
        let text = write_detail_json(&d);
        assert!(
            text.starts_with("{\n  \"format\": \"cornerfold-detail/1\",\n  \"name\""),
            "{name}"
        );
        let back = parse_detail_json(text.as_bytes(), "back.json").unwrap();
        // Regularising again moves points by rounding only (cos 90° is 6e-17 in f64).
        assert_eq!(back.contours.len(), d.contours.len());
        for (a, b) in back.contours.iter().zip(&d.contours) {
            assert_eq!(a.segments, b.segments, "{name}");
            assert_eq!(a.name, b.name);
            for (p, q) in a.points.iter().zip(&b.points) {
                assert!((*p - *q).length() < 1e-12, "{name}");
            }
        }
        assert_eq!(
            (back.name, back.theta_deg, back.description),
            (d.name, d.theta_deg, d.description)
        );
    }
}

#[test]
fn units_are_scaled_to_metres() {
    let mm = LAYER
        .replace("\"name\"", "\"units\":\"mm\",\"name\"")
        .replace("1.0", "1000")
        .replace("0.2", "200");
    let d = parse_detail_json(mm.as_bytes(), "mm.json").unwrap();
    assert_eq!(d.contours[0].points[0], DVec2::new(1.0, 0.2));
}

#[test]
fn override_wins_over_geometry() {
    // Segment 1 rises by 1.4°, so it is `=` by default, and two consecutive `=` on
    // different lines cannot be made exact: the bare contour is refused with its place.
    let bare = r#"{"format":"cornerfold-detail/1","contours":[{"points":[[1.0,0.2],[0.0,0.2],[-0.2,0.205],[-0.2,-1.0]]}]}"#;
    let e = parse_detail_json(bare.as_bytes(), "o.json").unwrap_err();
    assert_eq!(invalid_place(&e).1, "contour 0, segments 0 and 1");
    // The file says `<` (user intent takes precedence, §5.2): accepted as drawn.
    let with = bare.replace(
        "]]}]}",
        r#"]],"segments":[{},{"orientation":"<","significant":true},null]}]}"#,
    );
    let d = parse_detail_json(with.as_bytes(), "o.json").unwrap();
    let s = &d.contours[0].segments;
    assert_eq!(
        (s[1].orientation, s[1].significant),
        (Orientation::Angled, true)
    );
    assert_eq!(s[2].orientation, Orientation::ParallelAxis2);
    assert!((d.contours[0].points[2] - DVec2::new(-0.2, 0.205)).length() < 1e-12);
    assert_eq!(d.name, "o.json");
}

#[test]
fn wrong_or_missing_format_version() {
    let wrong = LAYER.replace("cornerfold-detail/1", "cornerfold-detail/2");
    let e = parse_detail_json(wrong.as_bytes(), "v2.json").unwrap_err();
    assert_eq!(invalid_place(&e), ("v2.json".into(), "format".into()));
    assert!(e.to_string().contains("cornerfold-detail/1"));
    let missing = LAYER.replace(r#""format":"cornerfold-detail/1","#, "");
    let e = parse_detail_json(missing.as_bytes(), "none.json").unwrap_err();
    assert_eq!(invalid_place(&e).1, "format");
    assert_eq!(e.kind(), ErrorKind::BadInput);
}

#[test]
fn syntax_error_names_line_and_column() {
    let e = parse_detail_json(
        b"{\n  \"format\": \"cornerfold-detail/1\",\n  \"contours\": [,]\n}",
        "bad.json",
    )
    .unwrap_err();
    assert_eq!(
        invalid_place(&e),
        ("bad.json".into(), "line 3, column 16".into())
    );
}

#[test]
fn non_finite_coordinates_name_the_point() {
    // JSON has no NaN; an overflowing number is the JSON way to an infinity.
    let inf = LAYER.replace("[-0.2,-1.0]", "[-0.2,-1e999]");
    let e = parse_detail_json(inf.as_bytes(), "inf.json").unwrap_err();
    assert!(invalid_place(&e).1.starts_with("line 1"), "{e}");
    // A configuration built in code can hold a NaN: the point is named.
    let nan = Detail {
        name: "n".into(),
        theta_deg: 90.0,
        contours: vec![Contour {
            name: None,
            points: vec![
                DVec2::new(1.0, 0.2),
                DVec2::new(f64::NAN, 0.2),
                DVec2::new(-0.2, -1.0),
            ],
            segments: vec![
                SegmentDescriptor::plain(Orientation::ParallelAxis1),
                SegmentDescriptor::plain(Orientation::ParallelAxis2),
            ],
        }],
        description: None,
        instances: vec![],
    };
    let e = finish_detail(nan, "nan.json").unwrap_err();
    assert_eq!(
        invalid_place(&e),
        ("nan.json".into(), "contour 0, point 1".into())
    );
    // OBJ: "nan" parses as a float in Rust; it is still rejected with its line.
    let e =
        parse_detail_obj(b"v 1 0.2 0\nv nan 0.2 0\nv -0.2 -1 0\nl 1 2 3\n", "nan.obj").unwrap_err();
    assert_eq!(invalid_place(&e), ("nan.obj".into(), "line 2".into()));
}

#[test]
fn contour_with_fewer_than_two_points() {
    let one = r#"{"format":"cornerfold-detail/1","contours":[{"points":[[1.0,0.2]]}]}"#;
    let e = parse_detail_json(one.as_bytes(), "one.json").unwrap_err();
    assert_eq!(
        invalid_place(&e),
        ("one.json".into(), "contours[0].points".into())
    );
    let none = r#"{"format":"cornerfold-detail/1","contours":[]}"#;
    assert_eq!(
        invalid_place(&parse_detail_json(none.as_bytes(), "none.json").unwrap_err()).1,
        "contours"
    );
}

#[test]
fn descriptor_count_and_bad_class_are_named() {
    let json = r#"{"format":"cornerfold-detail/1","contours":[{"points":[[1.0,0.2],[-0.2,0.2],[-0.2,-1.0]],"segments":[{"orientation":"="},{"orientation":"/"}]}]}"#;
    let e = parse_detail_json(json.as_bytes(), "c.json").unwrap_err();
    assert_eq!(invalid_place(&e).1, "contours[0].segments[1].orientation");
    let json = r#"{"format":"cornerfold-detail/1","contours":[{"points":[[1.0,0.2],[-0.2,0.2],[-0.2,-1.0]],"segments":[{}]}]}"#;
    assert_eq!(
        invalid_place(&parse_detail_json(json.as_bytes(), "c.json").unwrap_err()).1,
        "contours[0].segments"
    );
    let json = LAYER.replace("\"name\"", "\"colour\":1,\"name\"");
    assert!(parse_detail_json(json.as_bytes(), "k.json")
        .unwrap_err()
        .to_string()
        .contains("unknown key \"colour\""));
}

#[test]
fn axes_that_do_not_cross_the_contour() {
    // A layer entirely on the roof side: it never crosses the bisector of the axes.
    let json = r#"{"format":"cornerfold-detail/1","contours":[{"points":[[1.0,0.2],[0.3,0.2],[0.3,-1.0]]}]}"#;
    let e = parse_detail_json(json.as_bytes(), "far.json").unwrap_err();
    assert_eq!(invalid_place(&e), ("far.json".into(), "contour 0".into()));
    assert!(e.to_string().contains("bisector"), "{e}");
    // An envelope that crosses only the inward half (drawn inside the building).
    let inside = r#"{"format":"cornerfold-detail/1","contours":[{"points":[[1.0,-0.2],[0.2,-0.2],[0.2,-1.0]]}]}"#;
    assert_eq!(
        invalid_place(&parse_detail_json(inside.as_bytes(), "in.json").unwrap_err()).1,
        "contour 0"
    );
}

#[test]
fn free_ends_must_be_parallel_to_their_axes() {
    let json = r#"{"format":"cornerfold-detail/1","contours":[{"points":[[1.0,0.6],[-0.2,0.2],[-0.2,-1.0]]}]}"#;
    let e = parse_detail_json(json.as_bytes(), "slope.json").unwrap_err();
    assert_eq!(invalid_place(&e).1, "contour 0, segment 0");
}

#[test]
fn theta_out_of_range() {
    let d = library_detail("eave").unwrap();
    for theta in [0.0, 180.0, -10.0, 360.0, 400.0, f64::NAN] {
        let e = instance(&d, theta, &Buildability::default()).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::BadInput, "{theta}");
        assert!(e.to_string().contains("θ"), "{e}");
    }
    let bad = LAYER.replace("\"name\"", "\"theta_deg\":180,\"name\"");
    assert_eq!(
        invalid_place(&parse_detail_json(bad.as_bytes(), "t.json").unwrap_err()).1,
        "theta_deg"
    );
}

#[test]
fn obj_polylines_one_contour_per_object() {
    let obj = b"# a layer and an interior face\no envelope\nv 1 0.2 0\nv -0.2 0.2 0\nv -0.2 -1 0\nl 1 2 3\n\
                g interior\nv 0.25 -1 0\nv 0.25 -0.25 0\nv 1 -0.25 0\nl 4 5\nl 5 6\n";
    let d = parse_detail_obj(obj, "two.obj").unwrap();
    assert_eq!(d.name, "two");
    assert_eq!(d.contours.len(), 2);
    assert_eq!(d.contours[0].name.as_deref(), Some("envelope"));
    // The interior was drawn from its axis-2 end: it is reversed.
    assert_eq!(d.contours[1].points[0], DVec2::new(1.0, -0.25));
    assert_eq!(
        d.contours[1].segments[0].orientation,
        Orientation::ParallelAxis1
    );
}

#[test]
fn obj_errors_name_the_line() {
    let cases: [(&[u8], &str); 5] = [
        (b"v 1 0.2\nv x 0\n", "line 2"),
        (b"v 1 0.2\nv -0.2 0.2\nl 1 7\n", "line 3"),
        (b"v 1 0.2\nv -0.2 0.2\nv 0 0\nf 1 2 3\n", "line 4"),
        (b"v 1 0.2 0.5\n", "line 1"),
        (b"v 1 0\nv 0 0\nv 0 1\nv 2 2\no a\nl 1 2\nl 3 4\n", "line 7"),
    ];
    for (text, place) in cases {
        let e = parse_detail_obj(text, "bad.obj").unwrap_err();
        assert_eq!(
            invalid_place(&e),
            ("bad.obj".into(), place.into()),
            "{}",
            String::from_utf8_lossy(text)
        );
    }
}

const DXF_LW: &str = "0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n8\nenvelope\n90\n3\n70\n0\n10\n1.0\n20\n0.2\n10\n-0.2\n20\n0.2\n10\n-0.2\n20\n-1.0\n0\nENDSEC\n0\nEOF\n";

#[test]
fn dxf_lwpolyline_and_polyline() {
    let d = parse_detail_dxf(DXF_LW.as_bytes(), "layer.dxf").unwrap();
    assert_eq!(d.contours[0].name.as_deref(), Some("envelope"));
    let want = [
        DVec2::new(1.0, 0.2),
        DVec2::new(-0.2, 0.2),
        DVec2::new(-0.2, -1.0),
    ];
    assert_eq!(d.contours[0].points.len(), 3);
    for (p, q) in d.contours[0].points.iter().zip(want) {
        assert!((*p - q).length() < 1e-12, "{p} vs {q}");
    }
    let poly = "0\nSECTION\n2\nENTITIES\n0\nPOLYLINE\n8\nlayer\n66\n1\n70\n0\n0\nVERTEX\n10\n-0.2\n20\n-1.0\n0\nVERTEX\n10\n-0.2\n20\n0.2\n0\nVERTEX\n10\n1.0\n20\n0.2\n0\nSEQEND\n0\nENDSEC\n0\nEOF\n";
    let d = parse_detail_dxf(poly.as_bytes(), "poly.dxf").unwrap();
    assert_eq!(
        d.contours[0].points[0],
        DVec2::new(1.0, 0.2),
        "reversed to start at axis 1"
    );
}

#[test]
fn dxf_errors_name_the_line() {
    let closed = DXF_LW.replace("70\n0\n", "70\n1\n");
    assert_eq!(
        invalid_place(&parse_detail_dxf(closed.as_bytes(), "c.dxf").unwrap_err()).1,
        "line 11"
    );
    let bad_number = DXF_LW.replace("20\n0.2\n10\n-0.2", "20\nzero\n10\n-0.2");
    assert_eq!(
        invalid_place(&parse_detail_dxf(bad_number.as_bytes(), "n.dxf").unwrap_err()).1,
        "line 16"
    );
    let bad_code = DXF_LW.replace("90\n3\n", "x9\n3\n");
    assert_eq!(
        invalid_place(&parse_detail_dxf(bad_code.as_bytes(), "g.dxf").unwrap_err()).1,
        "line 9"
    );
    let bulge = DXF_LW.replace("10\n-0.2\n20\n0.2\n", "10\n-0.2\n20\n0.2\n42\n0.5\n");
    assert_eq!(
        invalid_place(&parse_detail_dxf(bulge.as_bytes(), "b.dxf").unwrap_err()).1,
        "line 21"
    );
    let inf = DXF_LW.replace("10\n1.0\n", "10\ninf\n");
    assert_eq!(
        invalid_place(&parse_detail_dxf(inf.as_bytes(), "i.dxf").unwrap_err()).1,
        "line 14"
    );
}

#[test]
fn table_5_1_attributes_of_a_regular_instance() {
    // The eave at 120°: the wall (`|`) is at 0.2 from axis 2 and makes 60° with axis 1.
    let d = library_detail("eave").unwrap();
    let i = instance(&d, 120.0, &Buildability::default()).unwrap();
    let a = contour_attributes(&i.contours[0], 120.0);
    let wall = a.last().unwrap();
    assert!((wall.parallel_set_distance.unwrap() - 0.2).abs() < 1e-12);
    assert!((wall.angle_axis1_deg - 60.0).abs() < 1e-9 && wall.angle_axis2_deg.abs() < 1e-9);
    assert!((wall.projected_axis2 - wall.length).abs() < 1e-12);
    assert!((wall.projected_axis1 - 0.5 * wall.length).abs() < 1e-12);
}
