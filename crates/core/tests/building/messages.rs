//! Clear messages for what a building cannot give: a model without corners, an edge too
//! short for its corners' details; the rest of the building still comes out.

use cornerfold::{
    extract, read_obj, solve_building, uniform_assignment, BuildingConfig, BuildingError,
    BuildingSkeleton, DetailSource, ExtractOptions, ModelRef, Unit,
};

fn model(name: &str, unit: Unit) -> Result<BuildingSkeleton, String> {
    let path = format!("{}/../../public/models/{name}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    let soup = read_obj(&bytes, &path, unit).unwrap();
    extract(&soup, &ExtractOptions::default()).map_err(|e| e.to_string())
}

fn config() -> BuildingConfig {
    BuildingConfig::new(ModelRef {
        model: "m.obj".into(),
        scale: None,
        tolerance: None,
    })
}

#[test]
fn a_model_without_corners_says_so() {
    let e = model("sphere.obj", Unit::M).unwrap_err();
    assert!(e.contains("no corner"), "{e}");
    let mut b = model("box.obj", Unit::M).unwrap();
    b.corners.clear();
    let err = solve_building(&b, &config(), "empty.obj").unwrap_err();
    assert_eq!(
        err,
        BuildingError::NoCorners {
            file: "empty.obj".into()
        }
    );
    assert!(err
        .to_string()
        .contains("empty.obj: the model has no corner"));
}

#[test]
fn an_edge_too_short_names_the_edge_and_the_lengths() {
    // The box in centimetres: 0.10 × 0.08 × 0.06 m. The uniform layer without its free
    // ends is its corner point (−0.2, 0.2), outside both faces: it takes none of a face's
    // base line, so it needs d ≥ T = 0.01 m, but its pieces reach 0.2·tan 45° = 0.2 m
    // beyond d (the layer outside the other face): each corner asks 0.21 m of every edge,
    // and two of them far more than any edge's length.
    let b = model("box.obj", Unit::Cm).unwrap();
    let mut c = config();
    c.assign = uniform_assignment(&b, &DetailSource::Library("library:uniform-layer".into()));
    let s = solve_building(&b, &c, "box-cm.obj").unwrap();
    assert_eq!(s.corners.len(), 8);
    for o in &s.corners {
        assert!(!o.solved);
        let m = o.message.as_deref().unwrap();
        assert!(
            m.contains(&format!("corner {}", o.corner))
                && m.contains("too short")
                && m.contains("asks 0.2100 m of it (d ≥ 0.0100 m")
                && m.contains("reaching 0.2000 m beyond d"),
            "{m}"
        );
        let e = m
            .split("edge ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .and_then(|k| k.parse::<usize>().ok())
            .unwrap();
        assert!(
            m.contains(&format!("length {:.4} m", b.edges[e].length)),
            "{m}"
        );
        // the edge's ends as a person reads them, not as Rust prints an array of options
        let [Some(c0), Some(c1)] = b.edges[e].corners else {
            panic!("a box edge has two corners")
        };
        assert!(
            m.contains(&format!("(corners {c0} and {c1})")) && !m.contains("Some("),
            "{m}"
        );
    }
    assert!(!s.verdict.ok);
    assert_eq!(s.mesh.triangles.len(), 0);
}

#[test]
fn a_re_entrant_edge_is_named_and_the_rest_is_built() {
    let b = model("l-shape.obj", Unit::M).unwrap();
    let mut c = config();
    c.assign = uniform_assignment(&b, &DetailSource::Library("library:uniform-layer".into()));
    for a in c.assign.iter_mut() {
        if !b.edges[a.edge as usize].convex {
            a.detail = None;
            a.reason = Some("re-entrant edge: not supported yet".into());
        }
    }
    let s = solve_building(&b, &c, "l-shape.obj").unwrap();
    let failed: Vec<_> = s.corners.iter().filter(|o| !o.solved).collect();
    assert!(!failed.is_empty());
    for o in &failed {
        assert!(
            o.message
                .as_deref()
                .is_some_and(|m| m.contains("re-entrant")),
            "{o:?}"
        );
    }
    assert!(s.corners.iter().any(|o| o.solved));
    assert!(!s.mesh.triangles.is_empty());
    assert!(!s.verdict.ok);
}

#[test]
fn the_building_configuration_round_trips_and_refuses_another_format() {
    let b = model("box.obj", Unit::M).unwrap();
    let mut c = config();
    c.assign = cornerfold::default_assignment(&b);
    let json = serde_json::to_string(&c).unwrap();
    let back = cornerfold::parse_building_config(json.as_bytes(), "b.json").unwrap();
    assert_eq!(back, c);
    let other = json.replace("cornerfold-building/1", "cornerfold-corner/1");
    let e = cornerfold::parse_building_config(other.as_bytes(), "b.json").unwrap_err();
    assert!(e.to_string().starts_with("b.json: format:"), "{e}");
    let bad = json.replace("\"d_share\":0.45", "\"d_share\":0.7");
    let e = cornerfold::parse_building_config(bad.as_bytes(), "b.json").unwrap_err();
    assert!(e.to_string().contains("d_share"), "{e}");
}

#[test]
fn a_corner_that_cannot_be_solved_is_named_and_the_rest_is_built() {
    // Edge 0 of the box without a detail: its two corners cannot be solved; the other six
    // are, with the edges and faces between them, and what is built passes the validator.
    let b = model("box.obj", Unit::M).unwrap();
    let mut c = config();
    c.assign = uniform_assignment(&b, &DetailSource::Library("library:uniform-layer".into()));
    c.overrides.push(cornerfold::EdgeAssign {
        edge: 0,
        detail: None,
        axis1_face: c.assign[0].axis1_face,
        reason: Some("left open on purpose".into()),
    });
    let s = solve_building(&b, &c, "box.obj").unwrap();
    let ends = b.edges[0].corners.map(|x| x.unwrap());
    for o in &s.corners {
        if ends.contains(&o.corner) {
            let m = o.message.as_deref().unwrap();
            assert!(
                !o.solved
                    && m.contains(&format!("box.obj: corner {}", o.corner))
                    && m.contains("edge 0 has no detail: left open on purpose"),
                "{m}"
            );
        } else {
            assert!(o.solved, "{o:?}");
        }
    }
    assert!(
        s.messages.iter().any(|m| m.starts_with("edge 0 ")),
        "{:?}",
        s.messages
    );
    assert!(s.verdict.failures.is_empty(), "{:?}", s.verdict.failures);
    assert!(!s.verdict.ok && s.verdict.boundary_edges > 0);
    assert!(
        s.mesh.triangles.len() > 6 * 3,
        "the six other corners and the pieces between them"
    );
}
