//! The IFC4 export of a building, read back by a small STEP reader of this test's own
//! (the independent read-back is web-ifc's, web/src/io/ifc.test.ts): the box with a
//! uniform 0.2 m layer, whose buildable model is the offset box (building_box.rs) made
//! of SPEC's first worked example at every corner — 3 planar triangles per corner, one
//! per face, cutting the corners off each face's rectangle, the plain octagon between.

use std::collections::BTreeMap;

use cornerfold::{
    building_ifc, extract, read_obj, solve_building, uniform_assignment, BuildingConfig,
    DetailSource, ExtractOptions, ModelRef, PieceRole, Unit,
};
use glam::DVec3;

/// id → (entity type, arguments) of the DATA section.
fn entities(text: &str) -> BTreeMap<u32, (String, String)> {
    let data = text
        .split_once("DATA;\n")
        .unwrap()
        .1
        .split_once("ENDSEC;")
        .unwrap()
        .0;
    data.lines()
        .map(|line| {
            let (id, rest) = line.split_once('=').unwrap();
            let (kind, args) = rest.split_once('(').unwrap();
            (
                id[1..].parse().unwrap(),
                (
                    kind.to_string(),
                    args.strip_suffix(");").unwrap().to_string(),
                ),
            )
        })
        .collect()
}

/// The numbers of a nested list literal, each innermost `(...)` as one list.
fn lists<T: std::str::FromStr>(text: &str) -> Vec<Vec<T>> {
    let mut out = Vec::new();
    for part in text.split('(').filter(|p| p.contains(')')) {
        let inner = part.split(')').next().unwrap();
        if !inner.is_empty() {
            out.push(
                inner
                    .split(',')
                    .map(|s| s.trim().replace("E", "e").parse().ok().unwrap())
                    .collect(),
            );
        }
    }
    out
}

fn refs(args: &str) -> Vec<u32> {
    args.split('#')
        .skip(1)
        .map(|r| {
            r.chars()
                .take_while(char::is_ascii_digit)
                .collect::<String>()
                .parse()
                .unwrap()
        })
        .collect()
}

#[test]
fn offset_box_reads_back_as_its_edges_faces_and_corner_triangles() {
    let path = format!("{}/../../public/models/box.obj", env!("CARGO_MANIFEST_DIR"));
    let soup = read_obj(&std::fs::read(&path).unwrap(), &path, Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let mut c = BuildingConfig::new(ModelRef {
        model: "box.obj".into(),
        scale: None,
        tolerance: None,
    });
    c.assign = uniform_assignment(&b, &DetailSource::Library("library:uniform-layer".into()));
    let s = solve_building(&b, &c, "box.obj").unwrap();
    assert!(s.verdict.ok, "{:?}", s.verdict);
    // a corner piece's owner edge is the building's: one of its corner's edges
    for (p, role) in s.roles.iter().enumerate() {
        if let (PieceRole::Corner { corner }, Some(e)) = (role, s.mesh.pieces[p].owner_edge) {
            assert!(
                b.corners[*corner as usize].edges.contains(&e),
                "piece {p} of corner {corner} names edge {e}"
            );
        }
    }
    let (text, _) = building_ifc(&s, "box.obj", "box.ifc").unwrap();
    assert_eq!(
        text,
        building_ifc(&s, "box.obj", "box.ifc").unwrap().0,
        "deterministic"
    );
    let e = entities(&text);
    for (id, (_, args)) in &e {
        assert!(
            refs(args).iter().all(|r| e.contains_key(r)),
            "#{id} has a dangling reference"
        );
    }
    let proxies: Vec<&(String, String)> = e
        .values()
        .filter(|(k, _)| k == "IFCBUILDINGELEMENTPROXY")
        .collect();
    // 12 box edges (each its two corners' triangles of the layer) and 6 face interiors;
    // the uniform layer's corner has no cap (SPEC: three swept triangles)
    assert_eq!(proxies.len(), 12 + 6);
    assert_eq!(
        proxies
            .iter()
            .filter(|(_, a)| a.contains("'uniform-layer'"))
            .count(),
        12
    );
    assert_eq!(
        proxies
            .iter()
            .filter(|(_, a)| a.contains("'face interior'"))
            .count(),
        6
    );
    let contained = e
        .values()
        .find(|(k, _)| k == "IFCRELCONTAINEDINSPATIALSTRUCTURE")
        .unwrap();
    assert_eq!(
        refs(&contained.1).len(),
        18 + 1,
        "every element in the storey"
    );

    let t = 0.2;
    let (lo, hi) = (DVec3::splat(-t), DVec3::new(10.0 + t, 8.0 + t, 6.0 + t));
    let (mut area, mut points, mut sizes) = (0.0, 0, BTreeMap::<usize, usize>::new());
    for (kind, args) in e.values() {
        if kind != "IFCPOLYGONALFACESET" {
            continue;
        }
        let r = refs(args);
        let coords: Vec<DVec3> = lists::<f64>(&e[&r[0]].1)
            .iter()
            .map(|p| DVec3::new(p[0], p[1], p[2]))
            .collect();
        points += coords.len();
        for f in &r[1..] {
            let (fk, fa) = &e[f];
            assert_eq!(fk, "IFCINDEXEDPOLYGONALFACE", "no holes on the offset box");
            let idx = &lists::<usize>(fa)[0];
            *sizes.entry(idx.len()).or_default() += 1;
            let poly: Vec<DVec3> = idx.iter().map(|&i| coords[i - 1]).collect();
            let mut n = DVec3::ZERO;
            for k in 0..poly.len() {
                n += poly[k].cross(poly[(k + 1) % poly.len()]);
            }
            area += 0.5 * n.length();
            // the polygon lies in one plane of the offset box, its normal outward
            let axis = (0..3)
                .find(|&a| {
                    poly.iter().all(|p| (p[a] - lo[a]).abs() < 1e-9)
                        || poly.iter().all(|p| (p[a] - hi[a]).abs() < 1e-9)
                })
                .unwrap();
            let outward = if (poly[0][axis] - hi[axis]).abs() < 1e-9 {
                1.0
            } else {
                -1.0
            };
            assert!(n[axis] * outward > 0.0, "face {f} faces inward");
        }
    }
    // 8 corners × 3 triangles, 6 octagons (each face's rectangle with its corners cut off)
    assert_eq!(sizes, BTreeMap::from([(3, 24), (8, 6)]));
    // an edge element: two disjoint triangles (6 points); a face interior: 8
    assert_eq!(points, 12 * 6 + 6 * 8);
    let d = hi - lo;
    assert!(
        (area - 2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)).abs() < 1e-6,
        "area {area}"
    );
}
