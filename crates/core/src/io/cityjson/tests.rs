//! The reader on small hand-written documents; the real files and the CLI are tested in
//! crates/core/tests/io_cityjson.rs and crates/cli/tests/.

use super::*;

fn read(text: &str) -> Result<CityModel, CityJsonError> {
    read_cityjson(text.as_bytes(), "t.city.json", &ReadOptions::default())
}

/// A unit cube as a Solid (outward faces), grid units of 1 mm, far from the origin.
pub(super) fn cube(version: &str) -> String {
    format!(
        r#"{{"type":"CityJSON","version":"{version}","transform":{{"scale":[0.001,0.001,0.001],"translate":[85000.0,446000.0,0.0]}},
"CityObjects":{{"b1":{{"type":"Building","geometry":[{{"type":"Solid","lod":"2","boundaries":[[
[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]],
"semantics":{{"surfaces":[{{"type":"GroundSurface"}},{{"type":"RoofSurface"}},{{"type":"WallSurface"}}],"values":[[0,1,2,2,2,null]]}}}}]}}}},
"vertices":[[0,0,0],[1000,0,0],[1000,1000,0],[0,1000,0],[0,0,1000],[1000,0,1000],[1000,1000,1000],[0,1000,1000]]}}"#
    )
}

#[test]
fn a_cube_solid_reads_in_a_local_frame_with_semantics() {
    let m = read(&cube("2.0")).unwrap();
    assert_eq!(m.version, "2.0");
    let [o] = m.objects.as_slice() else {
        panic!("{:?}", m.objects)
    };
    assert_eq!(
        (o.id.as_str(), o.kind, o.lod.as_deref()),
        ("b1", ObjectKind::Building, Some("2"))
    );
    assert_eq!(o.soup.triangles.len(), 12);
    assert_eq!(o.face_semantics.len(), 6);
    assert_eq!(o.face_semantics[0], Some(SurfaceSemantic::Ground));
    assert_eq!(o.face_semantics[1], Some(SurfaceSemantic::Roof));
    assert_eq!(o.face_semantics[5], None);
    // origin: the grid point at the box centre; local coordinates ±0.5 m, exact
    assert_eq!(o.origin_grid, glam::DVec3::splat(500.0));
    assert!(o
        .soup
        .positions
        .iter()
        .all(|p| p.abs() == glam::DVec3::splat(0.5)));
    assert_eq!(
        o.to_world(&m.frame, o.soup.positions[6]),
        glam::DVec3::new(85001.0, 446001.0, 1.0)
    );
    let areas = o.semantic_areas();
    assert_eq!(
        areas
            .iter()
            .map(|a| (a.0.as_str(), a.1))
            .collect::<Vec<_>>(),
        vec![
            ("GroundSurface", 1),
            ("RoofSurface", 1),
            ("WallSurface", 3),
            ("none", 1)
        ]
    );
    assert!((areas[2].2 - 3.0).abs() < 1e-12);
}

#[test]
fn a_surface_with_a_hole_keeps_the_hole() {
    let text = r#"{"type":"CityJSON","version":"1.1","CityObjects":{"w":{"type":"BuildingPart","parents":["b"],"geometry":[
{"type":"MultiSurface","lod":1,"boundaries":[[[0,1,2,3],[4,7,6,5]]]}]}},
"vertices":[[0,0,0],[4,0,0],[4,4,0],[0,4,0],[1,1,0],[3,1,0],[3,3,0],[1,3,0]]}"#;
    let m = read(text).unwrap();
    let o = &m.objects[0];
    assert_eq!(
        (o.kind, o.parent.as_deref(), o.lod.as_deref()),
        (ObjectKind::BuildingPart, Some("b"), Some("1"))
    );
    assert_eq!(o.face_holes, vec![1]);
    assert!(
        (o.semantic_areas()[0].2 - 12.0).abs() < 1e-12,
        "{:?}",
        o.semantic_areas()
    );
    assert!(
        o.notes.iter().any(|n| n.contains("inner rings")),
        "{:?}",
        o.notes
    );
}

#[test]
fn highest_lod_by_default_a_chosen_one_on_request() {
    let g = |lod: &str, z: i32| {
        format!(r#"{{"type":"MultiSurface","lod":"{lod}","boundaries":[[[0,1,{z}]]]}}"#)
    };
    let text = format!(
        r#"{{"type":"CityJSON","version":"2.0","CityObjects":{{"b":{{"type":"Building","geometry":[{},{},{{"type":"GeometryInstance","template":0,"boundaries":[0],"transformationMatrix":[]}}]}},"r":{{"type":"Road"}}}},"vertices":[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]}}"#,
        g("1.2", 2),
        g("2.2", 3)
    );
    let m = read(&text).unwrap();
    let o = &m.objects[0];
    assert_eq!((o.lod.as_deref(), o.geometry_index), (Some("2.2"), Some(1)));
    assert!(
        o.notes.iter().any(|n| n.contains("template")),
        "{:?}",
        o.notes
    );
    assert!(
        m.notes.iter().any(|n| n.contains("Road (1)")),
        "{:?}",
        m.notes
    );
    let m = read_cityjson(
        text.as_bytes(),
        "t",
        &ReadOptions {
            lod: Some("1.2".into()),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(m.objects[0].geometry_index, Some(0));
    let m = read_cityjson(
        text.as_bytes(),
        "t",
        &ReadOptions {
            lod: Some("3".into()),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(m.objects[0].soup.triangles.is_empty());
    assert!(
        m.objects[0]
            .notes
            .iter()
            .any(|n| n.contains("no geometry at LOD 3")),
        "{:?}",
        m.objects[0].notes
    );
}

#[test]
fn errors_name_file_object_and_place() {
    let bad = cube("2.0").replace("[[0,3,2,1]]", "[[0,3,2,9999]]");
    let e = read(&bad).unwrap_err();
    assert_eq!(e.to_string(), "t.city.json: object \"b1\", geometry 0, boundary [0][0][0]: vertex index 9999 out of range (8 vertices)");
    assert_eq!(e.kind(), crate::ErrorKind::BadInput);
    let e = read(&cube("3.0")).unwrap_err();
    assert!(
        e.to_string().contains("CityJSON \"3.0\" is not read"),
        "{e}"
    );
    let e = read(&cube("2.0").replace("[0.001,0.001,0.001]", "[1e308,1e308,1e308]")).unwrap_err();
    assert!(e.to_string().contains("transform.scale[0]"), "{e}");
    let e = read(&cube("2.0").replace("[85000.0,446000.0,0.0]", "[1e308,0,0]")).unwrap_err();
    assert!(e.to_string().contains("transform.translate[0]"), "{e}");
    let text = cube("2.0");
    let e = read(&text[..text.len() / 2]).unwrap_err();
    assert!(e.to_string().contains("ends early"), "{e}");
    let deep = "[".repeat(100_000);
    for doc in [
        format!(
            r#"{{"type":"CityJSON","version":"2.0","CityObjects":{{"b":{{"type":"Building","geometry":{deep}"#
        ),
        deep.clone(),
    ] {
        let e = read(&doc).unwrap_err();
        assert!(e.to_string().contains("nested deeper than 128"), "{e}");
    }
    // a member the reader ignores is skipped without recursion (serde_json): deep but
    // balanced brackets there are harmless, unbalanced ones a truncated file
    let balanced = format!("{deep}{}", "]".repeat(100_000));
    assert!(read(&cube("2.0").replacen(
        "{\"type\"",
        &format!("{{\"metadata\":{balanced},\"type\""),
        1
    ))
    .is_ok());
    let e = read(&format!(
        r#"{{"type":"CityJSON","version":"2.0","metadata":{deep}"#
    ))
    .unwrap_err();
    assert!(e.to_string().contains("ends early"), "{e}");
    let e = read(&cube("2.0").replace(
        r#""values":[[0,1,2,2,2,null]]"#,
        r#""values":[[0,1,2,2,7,null]]"#,
    ))
    .unwrap_err();
    assert!(
        e.to_string()
            .contains("semantics.values[0][4]: index 7 out of range (3 semantic surfaces)"),
        "{e}"
    );
    let e = read_cityjson(
        cube("2.0").as_bytes(),
        "t",
        &ReadOptions {
            object: Some("nope".into()),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("object \"nope\""), "{e}");
}

#[test]
fn a_sequence_reads_as_the_file_does() {
    let header = r#"{"type":"CityJSON","version":"2.0","transform":{"scale":[0.001,0.001,0.001],"translate":[85000.0,446000.0,0.0]},"CityObjects":{},"vertices":[]}"#;
    let file: serde_json::Value = serde_json::from_str(&cube("2.0")).unwrap();
    let feature = serde_json::json!({"type":"CityJSONFeature","id":"b1","CityObjects":file["CityObjects"],"vertices":file["vertices"]});
    let text = format!("{header}\n{feature}\n");
    assert!(is_cityjson_seq(text.as_bytes()));
    assert!(!is_cityjson_seq(cube("2.0").as_bytes()));
    let seq = read_cityjson_seq(text.as_bytes(), "t.city.jsonl", &ReadOptions::default()).unwrap();
    let whole = read(&cube("2.0")).unwrap();
    assert_eq!(
        seq.objects[0].soup.positions,
        whole.objects[0].soup.positions
    );
    assert_eq!(
        seq.objects[0].face_semantics,
        whole.objects[0].face_semantics
    );
    let e = read_cityjson_seq(
        format!("{header}\n{{\"type\":\"CityJSONFeature\"").as_bytes(),
        "t.city.jsonl",
        &ReadOptions::default(),
    )
    .unwrap_err();
    assert!(
        e.to_string().starts_with("t.city.jsonl: line 2: column"),
        "{e}"
    );
}
