//! Bad input to `compose_config`: every error is typed and names the file and the place.

use cornerfold::{compose_config, parse_corner_config, ErrorKind};

const CUBE: &str = r#"[[-1,0,0],[0,-1,0],[0,0,-1]]"#;

fn config(edges: &str, details: &str, assign: &str) -> String {
    format!(
        r#"{{"format":"cornerfold-corner/1","skeleton":{{"top":[0,0,0],"edges":{edges}}},"details":{details},"assign":{assign}}}"#
    )
}

/// The error of parsing and composing `json` as the file `c.json`.
fn error(json: &str) -> (ErrorKind, String) {
    match parse_corner_config(json.as_bytes(), "c.json") {
        Err(e) => (e.kind(), e.to_string()),
        Ok(c) => match compose_config(&c, "c.json") {
            Err(e) => (e.kind(), e.to_string()),
            Ok(_) => panic!("expected an error for {json}"),
        },
    }
}

fn assert_error(json: &str, place: &str, words: &str) {
    let (kind, message) = error(json);
    assert_eq!(kind, ErrorKind::BadInput, "{message}");
    assert!(
        message.starts_with("c.json: ") && message.contains(place) && message.contains(words),
        "expected {place:?} and {words:?} in: {message}"
    );
}

#[test]
fn the_default_corner_composes() {
    let json = include_str!("../../../../public/default.corner.json");
    let c = parse_corner_config(json.as_bytes(), "default.corner.json").unwrap();
    let comp = compose_config(&c, "default.corner.json").unwrap();
    assert_eq!(comp.collections.len(), 3);
    assert_eq!(comp.theta_deg, vec![90.0; 3]);
}

#[test]
fn fewer_than_three_edges() {
    assert_error(
        &config("[[-1,0,0],[0,-1,0]]", r#"["library:parapet"]"#, "[0,0]"),
        "skeleton.edges",
        "at least 3 edges",
    );
}

#[test]
fn edges_not_in_cyclic_order() {
    let square_crossed = "[[1,0,-1],[-1,0,-1],[0,1,-1],[0,-1,-1]]";
    assert_error(
        &config(square_crossed, r#"["library:parapet"]"#, "[0,0,0,0]"),
        "skeleton.edges",
        "cyclic order",
    );
}

#[test]
fn coplanar_edges() {
    assert_error(
        &config(
            "[[-1,0,0],[0,-1,0],[1,1,0]]",
            r#"["library:parapet"]"#,
            "[0,0,0]",
        ),
        "skeleton.edges",
        "one plane",
    );
}

#[test]
fn zero_and_equal_edges() {
    assert_error(
        &config(
            "[[-1,0,0],[0,0,0],[0,0,-1]]",
            r#"["library:parapet"]"#,
            "[0,0,0]",
        ),
        "skeleton.edges[1]",
        "zero length",
    );
    assert_error(
        &config(
            "[[-1,0,0],[0,-1,0],[-3,0,0]]",
            r#"["library:parapet"]"#,
            "[0,0,0]",
        ),
        "skeleton.edges[2]",
        "same direction",
    );
}

#[test]
fn nan_and_infinity() {
    // JSON has no NaN; an overflowing number is refused at its line and column.
    let (kind, message) = error(&config(
        "[[-1,0,0],[0,-1e999,0],[0,0,-1]]",
        r#"["library:parapet"]"#,
        "[0,0,0]",
    ));
    assert_eq!(kind, ErrorKind::BadInput);
    assert!(message.starts_with("c.json: line 1, column"), "{message}");
    // A configuration built in code (the page's state) is checked at the door too.
    let mut c = parse_corner_config(
        config(CUBE, r#"["library:parapet"]"#, "[0,0,0]").as_bytes(),
        "c.json",
    )
    .unwrap();
    if let cornerfold::SkeletonSpec::Explicit(e) = &mut c.skeleton {
        e.edges[1][2] = f64::NAN;
    }
    let message = compose_config(&c, "c.json").unwrap_err().to_string();
    assert!(
        message.starts_with("c.json: skeleton.edges[1]") && message.contains("finite"),
        "{message}"
    );
    c.params.t = f64::INFINITY;
    let message = compose_config(&c, "c.json").unwrap_err().to_string();
    assert!(message.starts_with("c.json: params.T"), "{message}");
}

#[test]
fn unknown_library_name() {
    assert_error(
        &config(CUBE, r#"["library:no-such-detail"]"#, "[0,0,0]"),
        "details[0]",
        "no-such-detail",
    );
    assert_error(
        &config(CUBE, r#"["library:parapet"]"#, r#"[0,"library:nope",0]"#),
        "assign[1]",
        "nope",
    );
    assert_error(
        &config(CUBE, r#"["parapet"]"#, "[0,0,0]"),
        "details[0]",
        "library:NAME",
    );
}

#[test]
fn wrong_format_version() {
    let json = config(CUBE, r#"["library:parapet"]"#, "[0,0,0]")
        .replace("cornerfold-corner/1", "cornerfold-corner/2");
    assert_error(&json, "format", "cornerfold-corner/1");
    let embedded = r#"[{"format":"cornerfold-detail/7","name":"x","theta_deg":90,"contours":[]}]"#;
    assert_error(
        &config(CUBE, embedded, "[0,0,0]"),
        "details[0]",
        "cornerfold-detail/7",
    );
}

#[test]
fn a_detail_whose_axes_do_not_cross_its_contour() {
    // a layer that turns down inside the building (x = 0.3): it crosses the bisector line
    // of the axes only on its inward half, at (0.3, −0.3)
    let embedded = r#"[{"format":"cornerfold-detail/1","name":"stub","theta_deg":90,
        "contours":[{"points":[[1.0,0.2],[0.3,0.2],[0.3,-1.0]],"segments":[{"orientation":"="},{"orientation":"|"}]}]}]"#;
    assert_error(&config(CUBE, embedded, "[0,0,0]"), "details[0]", "bisector");
}

#[test]
fn assign_count_and_references() {
    assert_error(
        &config(CUBE, r#"["library:parapet"]"#, "[0,0]"),
        "assign",
        "2 assignments for 3 edges",
    );
    assert_error(
        &config(CUBE, r#"["library:parapet"]"#, "[0,5,0]"),
        "assign[1]",
        "out of range",
    );
    assert_error(
        &config(CUBE, r#"["library:parapet"]"#, r#"[0,0,"eave"]"#),
        "assign[2]",
        "no detail is named",
    );
}

#[test]
fn assignments_follow_their_edge_when_the_order_is_reversed() {
    // The cube listed the other way round (e1 = −z, e2 = −y) with the thin layer on −y:
    // the normalised skeleton puts −y second, and its detail goes with it.
    let layer = |t: f64| {
        format!(
            r#"{{"format":"cornerfold-detail/1","name":"t{t}","theta_deg":90,"contours":[{{"points":[[1.0,{t}],[-{t},{t}],[-{t},-1.0]],"segments":[{{"orientation":"="}},{{"orientation":"|"}}]}}]}}"#
        )
    };
    let details = format!("[{},{}]", layer(0.3), layer(0.1));
    let reversed = config("[[-1,0,0],[0,0,-1],[0,-1,0]]", &details, "[0,0,1]");
    let c = parse_corner_config(reversed.as_bytes(), "c.json").unwrap();
    let comp = compose_config(&c, "c.json").unwrap();
    assert!((comp.skeleton.edges[1] + glam::DVec3::Y).length() < 1e-15);
    // face 1 (x = 0, between −y and −z) starts with edge 1's thin layer at 0.1
    assert!(
        (comp.collections[1].vertices[0].y - 0.1).abs() < 1e-9,
        "{:?}",
        comp.collections[1].vertices
    );
    assert!((comp.collections[0].vertices[0].y - 0.3).abs() < 1e-9);
}
