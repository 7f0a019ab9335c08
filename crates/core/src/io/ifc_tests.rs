//! The writer's structure on a hand-built cube: entity counts, every reference resolving,
//! index lists inside their point lists, deterministic ids, STEP literals.

use std::collections::{BTreeMap, BTreeSet};

use glam::DVec3;

use super::*;
use crate::solution::MeshPiece;
use crate::steplog::PieceKind;

/// The unit cube: 8 vertices, 6 square pieces of 2 triangles each, outward.
fn cube() -> Mesh {
    let mut m = Mesh::default();
    for k in 0..8 {
        m.positions.push(DVec3::new(
            (k & 1) as f64,
            ((k >> 1) & 1) as f64,
            ((k >> 2) & 1) as f64,
        ));
    }
    // each square counter-clockwise seen from outside
    let squares: [([u32; 4], DVec3, f64); 6] = [
        ([0, 2, 3, 1], -DVec3::Z, 0.0),
        ([4, 5, 7, 6], DVec3::Z, 1.0),
        ([0, 1, 5, 4], -DVec3::Y, 0.0),
        ([2, 6, 7, 3], DVec3::Y, 1.0),
        ([0, 4, 6, 2], -DVec3::X, 0.0),
        ([1, 3, 7, 5], DVec3::X, 1.0),
    ];
    for (p, (q, normal, offset)) in squares.into_iter().enumerate() {
        m.pieces.push(MeshPiece {
            kind: PieceKind::FeatureSweep,
            owner_edge: Some(p as u32),
            face: None,
            step: 0,
            feature: None,
            normal,
            offset,
        });
        m.triangles.extend([[q[0], q[1], q[2]], [q[0], q[2], q[3]]]);
        m.triangle_piece.extend([p as u32, p as u32]);
    }
    m
}

fn element(name: &str) -> IfcElement {
    IfcElement {
        name: name.into(),
        object_type: "layer".into(),
        description: String::new(),
    }
}

/// Entities of a STEP DATA section: id → (type, arguments).
fn entities(text: &str) -> BTreeMap<u32, (String, String)> {
    let data = text
        .split_once("DATA;\n")
        .unwrap()
        .1
        .split_once("ENDSEC;")
        .unwrap()
        .0;
    let mut out = BTreeMap::new();
    for line in data.lines() {
        let (id, rest) = line.split_once('=').unwrap();
        let (kind, args) = rest.split_once('(').unwrap();
        let id: u32 = id.trim_start_matches('#').parse().unwrap();
        assert!(
            out.insert(
                id,
                (kind.to_string(), args.trim_end_matches(';').to_string())
            )
            .is_none(),
            "#{id} twice"
        );
    }
    out
}

fn references(args: &str) -> Vec<u32> {
    let mut out = Vec::new();
    let mut rest = args;
    while let Some(k) = rest.find('#') {
        rest = &rest[k + 1..];
        let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
        out.push(digits.parse().unwrap());
    }
    out
}

fn count(e: &BTreeMap<u32, (String, String)>, kind: &str) -> usize {
    e.values().filter(|(k, _)| k == kind).count()
}

#[test]
fn cube_in_two_elements_has_the_expected_entities() {
    let m = cube();
    // bottom + top in one element, the four sides in the other
    let table = ElementTable {
        elements: vec![element("caps"), element("sides")],
        piece_element: vec![0, 0, 1, 1, 1, 1],
    };
    let (text, summary) = write_ifc(&m, &table, "cube", "cube.ifc").unwrap();
    assert!(
        text.starts_with("ISO-10303-21;\nHEADER;\n")
            && text.ends_with("ENDSEC;\nEND-ISO-10303-21;\n")
    );
    assert!(text.contains("FILE_SCHEMA(('IFC4'));"));
    let e = entities(&text);
    for (kind, n) in [
        ("IFCPROJECT", 1),
        ("IFCSITE", 1),
        ("IFCBUILDING", 1),
        ("IFCBUILDINGSTOREY", 1),
        ("IFCRELAGGREGATES", 3),
        ("IFCRELCONTAINEDINSPATIALSTRUCTURE", 1),
        ("IFCBUILDINGELEMENTPROXY", 2),
        ("IFCPOLYGONALFACESET", 2),
        ("IFCCARTESIANPOINTLIST3D", 2),
        // every square is one planar face (its two triangles joined): 2 + 4
        ("IFCINDEXEDPOLYGONALFACE", 6),
        ("IFCINDEXEDPOLYGONALFACEWITHVOIDS", 0),
        ("IFCSIUNIT", 4),
    ] {
        assert_eq!(count(&e, kind), n, "{kind}");
    }
    // each element uses all 8 corners of the cube
    assert_eq!(
        summary,
        IfcSummary {
            elements: 2,
            faces: 6,
            faces_with_voids: 0,
            points: 16
        }
    );
    // no dangling reference
    for (id, (kind, args)) in &e {
        for r in references(args) {
            assert!(
                e.contains_key(&r),
                "#{id} {kind} refers to #{r}, which does not exist"
            );
        }
    }
    // every face's indices lie in its face set's point list; every face is a quad
    for (kind, args) in e.values().filter(|(k, _)| k == "IFCPOLYGONALFACESET") {
        assert_eq!(kind, "IFCPOLYGONALFACESET");
        let r = references(args);
        let points = &e[&r[0]].1;
        let n = points.matches("),(").count() + 1;
        assert_eq!(n, 8);
        for f in &r[1..] {
            let idx: Vec<usize> = e[f]
                .1
                .trim_matches(|c| c == '(' || c == ')')
                .split(',')
                .map(|s| s.parse().unwrap())
                .collect();
            assert_eq!(idx.len(), 4);
            assert!(idx.iter().all(|&i| (1..=n).contains(&i)), "{idx:?}");
        }
        // neither part alone is closed
        assert!(args.contains(",.F.,"));
    }
    // GlobalIds: 22 characters of the IFC alphabet, all distinct
    let rooted: BTreeSet<&str> = e
        .values()
        .filter(|(k, _)| {
            [
                "IFCPROJECT",
                "IFCSITE",
                "IFCBUILDING",
                "IFCBUILDINGSTOREY",
                "IFCRELAGGREGATES",
                "IFCRELCONTAINEDINSPATIALSTRUCTURE",
                "IFCBUILDINGELEMENTPROXY",
            ]
            .contains(&k.as_str())
        })
        .map(|(_, a)| &a[1..23])
        .collect();
    assert_eq!(rooted.len(), 10, "distinct GlobalIds");
    assert!(rooted
        .iter()
        .all(|g| g.len() == 22 && g.bytes().all(|b| ALPHABET.contains(&b))));
}

#[test]
fn the_same_mesh_gives_the_same_file_and_another_mesh_other_ids() {
    let m = cube();
    let table = ElementTable {
        elements: vec![element("all")],
        piece_element: vec![0; 6],
    };
    let a = write_ifc(&m, &table, "cube", "cube.ifc").unwrap();
    assert_eq!(a, write_ifc(&m, &table, "cube", "cube.ifc").unwrap());
    // the whole cube in one element is closed
    assert!(a.0.contains("IFCPOLYGONALFACESET(#") && a.0.contains(",.T.,"));
    let mut moved = m.clone();
    moved.positions[7].z = 2.0;
    let b = write_ifc(&moved, &table, "cube", "cube.ifc").unwrap();
    let project_id = |t: &str| t.split_once("IFCPROJECT('").unwrap().1[..22].to_string();
    assert_ne!(project_id(&a.0), project_id(&b.0));
}

#[test]
fn bad_tables_are_internal_errors() {
    let m = cube();
    let short = ElementTable {
        elements: vec![element("all")],
        piece_element: vec![0; 5],
    };
    assert!(matches!(
        write_ifc(&m, &short, "p", "f"),
        Err(IfcError::Table(_))
    ));
    let out_of_range = ElementTable {
        elements: vec![element("all")],
        piece_element: vec![0, 0, 0, 0, 0, 1],
    };
    assert!(matches!(
        write_ifc(&m, &out_of_range, "p", "f"),
        Err(IfcError::Table(_))
    ));
    let mut nan = m.clone();
    nan.positions[3].y = f64::NAN;
    let table = ElementTable {
        elements: vec![element("all")],
        piece_element: vec![0; 6],
    };
    assert_eq!(
        write_ifc(&nan, &table, "p", "f").unwrap_err(),
        IfcError::NonFinite { vertex: 3 }
    );
    assert_eq!(
        IfcError::NonFinite { vertex: 3 }.kind(),
        crate::ErrorKind::Internal
    );
}

#[test]
fn step_literals() {
    for (x, s) in [
        (1.0, "1.0"),
        (-0.25, "-0.25"),
        (1e-7, "1.E-7"),
        (0.1, "0.1"),
        (1e17, "1.E17"),
        (2.5e-8, "2.5E-8"),
        (-0.0, "-0.0"),
    ] {
        assert_eq!(step_real(x), s);
        // reads back as the same f64 (STEP "1.E-7" is Rust "1.e-7")
        assert_eq!(
            s.replace('E', "e").parse::<f64>().unwrap().to_bits(),
            x.to_bits()
        );
    }
    assert_eq!(step_string("it's a\\b"), "'it''s a\\\\b'");
    assert_eq!(
        step_string("Traufe ü €"),
        "'Traufe \\X2\\00FC\\X0\\ \\X2\\20AC\\X0\\'"
    );
    assert_eq!(step_string("𝄞"), "'\\X2\\D834DD1E\\X0\\'");
    let g = global_id("x");
    assert_eq!(g.len(), 22);
    assert!(
        b"0123".contains(&g.as_bytes()[0]),
        "the first character carries 2 bits"
    );
    assert_ne!(global_id("x"), global_id("y"));
}
