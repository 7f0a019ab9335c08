//! A model that stops at an open boundary (a wall shared with a neighbour left out): the
//! edges ending there are swept to the boundary's plane and cut by it, the faces touching
//! it are built up to it, and the building is a 2-manifold with that boundary
//! (docs/ALGORITHM.md, "Real buildings", "Open boundaries").

use cornerfold::{extract, ExtractOptions};
use cornerfold::{read_obj, Unit};
use cornerfold::{
    solve_building, BuildingConfig, BuildingSkeleton, BuildingSolved, BuildingVerdict, ModelRef,
};

use crate::support::{floor_of, override_detail};

/// The sample box (10 × 8 × 6 m) without one of its faces (its `o` group's face lines;
/// the vertices stay).
fn box_without(group: &str) -> String {
    model_without("box", group)
}

/// A sample model (public/models/NAME.obj) without one of its faces.
fn model_without(name: &str, group: &str) -> String {
    let path = format!(
        "{}/../../public/models/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap();
    let mut out = String::new();
    let mut skip = false;
    for line in text.lines() {
        if line.starts_with("o ") {
            skip = line == format!("o {group}");
        }
        if !(skip && line.starts_with("f ")) {
            out.push_str(line);
            out.push('\n');
        }
    }
    assert_eq!(
        out.matches("\nf ").count() + 1,
        text.matches("\nf ").count(),
        "{name} without {group}: one face left out"
    );
    out
}

/// The `o` groups of a sample model (public/models/NAME.obj).
fn groups_of(name: &str) -> Vec<String> {
    let path = format!(
        "{}/../../public/models/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path)
        .unwrap()
        .lines()
        .filter_map(|l| l.strip_prefix("o ").map(str::to_string))
        .collect()
}

fn config(name: &str) -> BuildingConfig {
    BuildingConfig::new(ModelRef {
        model: name.into(),
        scale: None,
        tolerance: None,
    })
}

/// The building with the default details, every corner solved, no message.
fn solved_with_defaults(b: &BuildingSkeleton, name: &str) -> BuildingSolved {
    let s = solve_building(b, &config(name), name).unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    s
}

/// The building with the uniform layer on every edge, every corner solved, no message.
fn solved_with_uniform_layer(b: &BuildingSkeleton, name: &str) -> BuildingSolved {
    let mut c = config(name);
    c.assign = cornerfold::uniform_assignment(
        b,
        &cornerfold::DetailSource::Library("library:uniform-layer".into()),
    );
    let s = solve_building(b, &c, name).unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    s
}

/// The validator content and the result's (parts, χ, boundary loops).
fn verdict_is(s: &BuildingSolved, parts_chi_loops: (usize, i64, usize)) -> &BuildingVerdict {
    let v = &s.verdict;
    assert!(v.failures.is_empty(), "{:?}", v.failures);
    assert_eq!(
        (v.components, v.euler_characteristic, v.boundary_loops),
        parts_chi_loops,
        "{v:?}"
    );
    v
}

/// The validator content and the result one disc: one part, χ = 1, one boundary loop.
fn one_disc(s: &BuildingSolved) -> &BuildingVerdict {
    verdict_is(s, (1, 1, 1))
}

#[test]
fn a_missing_ground_is_closed_as_a_repair_and_the_box_is_closed() {
    let soup = read_obj(box_without("floor").as_bytes(), "no-floor.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(b.repair.grounds_closed, 1);
    assert_eq!((b.corners.len(), b.faces.len()), (8, 6));
    let s = solve_building(&b, &config("no-floor.obj"), "no-floor.obj").unwrap();
    assert!(s.corners.iter().all(|c| c.solved));
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    assert!(s.verdict.closed_manifold && s.verdict.ok, "{:?}", s.verdict);
    // The new floor's edges take the plinth, as the sample box's do: the same details.
    let path = format!("{}/../../public/models/box.obj", env!("CARGO_MANIFEST_DIR"));
    let boxed = extract(
        &read_obj(&std::fs::read(&path).unwrap(), &path, Unit::M).unwrap(),
        &ExtractOptions::default(),
    )
    .unwrap();
    let details = |a: &[cornerfold::EdgeAssign]| {
        let mut d: Vec<String> = a.iter().map(|x| format!("{:?}", x.detail)).collect();
        d.sort();
        d
    };
    let sb = solve_building(&boxed, &config("box.obj"), "box.obj").unwrap();
    assert_eq!(details(&s.assign), details(&sb.assign));
    assert_eq!(boxed.repair.grounds_closed, 0);
}

#[test]
fn a_box_without_a_wall_is_built_up_to_its_open_boundary() {
    let soup = read_obj(box_without("wall3").as_bytes(), "open-box.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(b.corners.len(), 4);
    let open = b
        .edges
        .iter()
        .filter(|e| e.corners.iter().filter(|c| c.is_none()).count() == 1)
        .count();
    assert_eq!(open, 4, "the four edges along x end open at x = 0");
    // Not closed as a ground: the open loop is the wall's outline, not at the lowest level.
    assert_eq!(b.repair.grounds_closed, 0);
    let s = solve_building(&b, &config("open-box.obj"), "open-box.obj").unwrap();
    assert!(s.corners.iter().all(|c| c.solved));
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    let v = &s.verdict;
    assert!(v.failures.is_empty(), "{:?}", v.failures);
    assert!(!v.closed_manifold);
    // A box without one face is a disc: χ = 1, one boundary loop, and that loop is the cut
    // of every detail by the missing wall's plane x = 0.
    assert_eq!(
        (v.euler_characteristic, v.boundary_loops, v.components),
        (1, 1, 1)
    );
    let loops = cornerfold::boundary_loops(&s.mesh.triangles);
    assert_eq!(loops.len(), 1);
    for &p in &loops[0] {
        let x = s.mesh.positions[p as usize].x;
        assert!(
            x.abs() <= 1e-9,
            "boundary vertex off the open plane: x = {x}"
        );
    }
    // The details reach the boundary: the cut runs round the whole offset outline (the
    // wall corner's and eave's layers stand out of the walls and roof).
    let ys: Vec<f64> = loops[0]
        .iter()
        .map(|&p| s.mesh.positions[p as usize].y)
        .collect();
    let (lo, hi) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &y| {
            (a.min(y), b.max(y))
        });
    assert!(
        lo < 0.0 && hi > 8.0,
        "the cut spans the offset walls: {lo} … {hi}"
    );
}

/// The box without its wall at x = 0, its other end moved to x = `depth`: every corner a
/// few centimetres from the open boundary, each edge along x far shorter than its corner
/// asks (about 1.2 m with the library's eave, wall corner and plinth).
fn slab(depth: f64) -> String {
    box_without("wall3")
        .lines()
        .map(|l| match l.strip_prefix("v 10 ") {
            Some(rest) => format!("v {depth} {rest}\n"),
            None => format!("{l}\n"),
        })
        .collect()
}

#[test]
fn corners_a_few_centimetres_from_the_open_boundary_are_cut_by_its_plane() {
    let soup = read_obj(slab(0.05).as_bytes(), "slab.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(b.corners.len(), 4);
    let short: Vec<f64> = b
        .edges
        .iter()
        .filter(|e| e.corners.iter().filter(|c| c.is_none()).count() == 1)
        .map(|e| e.length)
        .collect();
    assert_eq!(short.len(), 4);
    assert!(short.iter().all(|&l| (l - 0.05).abs() < 1e-9), "{short:?}");
    let s = solve_building(&b, &config("slab.obj"), "slab.obj").unwrap();
    // Every corner solved at the d it needs, though each runs past the open end.
    for c in &s.corners {
        assert!(c.solved, "{:?}", c.message);
        assert!(c.d.unwrap() > 0.05, "{c:?}");
    }
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    let v = &s.verdict;
    assert!(v.failures.is_empty(), "{:?}", v.failures);
    assert!(!v.closed_manifold);
    assert_eq!(
        (v.euler_characteristic, v.boundary_loops, v.components),
        (1, 1, 1),
        "{v:?}"
    );
    let loops = cornerfold::boundary_loops(&s.mesh.triangles);
    assert_eq!(loops.len(), 1);
    let tol = cornerfold::weld_tolerance(14.0);
    for &p in &loops[0] {
        let x = s.mesh.positions[p as usize].x;
        assert!(
            x.abs() <= tol,
            "boundary vertex off the open plane: x = {x}"
        );
    }
    // Nothing of the building lies past the boundary.
    let used: std::collections::BTreeSet<u32> =
        s.mesh.triangles.iter().flatten().copied().collect();
    for &p in &used {
        let x = s.mesh.positions[p as usize].x;
        assert!(x >= -tol, "a vertex past the open boundary: x = {x}");
    }
}

/// A terraced block between two neighbours: the sample box without its walls at x = 0
/// and x = 10 (floor, roof and the walls at y = 0 and y = 8 run from one missing wall to
/// the other: four edges with no corner at either end, four faces with no corner), and
/// a closed 2 m shed beside it (the building needs a corner).
fn block_and_shed() -> String {
    let block = box_without("wall3");
    let mut out = String::new();
    let mut skip = false;
    for line in block.lines() {
        if line.starts_with("o ") {
            skip = line == "o wall1";
        }
        if !(skip && line.starts_with("f ")) {
            out.push_str(line);
            out.push('\n');
        }
    }
    assert_eq!(out.matches("\nf ").count(), 4);
    out.push_str("o shed\n");
    for (x, y, z) in [
        (20, 0, 0),
        (22, 0, 0),
        (22, 2, 0),
        (20, 2, 0),
        (20, 0, 2),
        (22, 0, 2),
        (22, 2, 2),
        (20, 2, 2),
    ] {
        out.push_str(&format!("v {x} {y} {z}\n"));
    }
    // Vertices 9–16; every face counter-clockwise seen from outside.
    for f in [
        "9 12 11 10",
        "13 14 15 16",
        "9 10 14 13",
        "10 11 15 14",
        "11 12 16 15",
        "12 9 13 16",
    ] {
        out.push_str(&format!("f {f}\n"));
    }
    out
}

#[test]
fn edges_and_faces_with_no_corner_are_swept_and_built_between_the_open_boundaries() {
    let soup = read_obj(block_and_shed().as_bytes(), "block.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let free: Vec<usize> = (0..b.edges.len())
        .filter(|&k| b.edges[k].corners == [None, None])
        .collect();
    assert_eq!(free.len(), 4, "the block's four edges along x");
    assert_eq!(b.corners.len(), 8, "the shed's corners only");
    let s = solved_with_uniform_layer(&b, "block.obj");
    // The shed is closed (χ = 2); the block is a tube open at both ends (χ = 0, two loops).
    verdict_is(&s, (2, 2, 2));
    let tol = 1e-9;
    let loops = cornerfold::boundary_loops(&s.mesh.triangles);
    for l in &loops {
        let xs: Vec<f64> = l.iter().map(|&p| s.mesh.positions[p as usize].x).collect();
        let on = |x0: f64| xs.iter().all(|x| (x - x0).abs() <= tol);
        assert!(
            on(0.0) || on(10.0),
            "a loop off the missing walls' planes: {xs:?}"
        );
    }
    // The block is the offset block: every vertex on the outline of [−t, 8 + t] ×
    // [−t, 6 + t] (t = 0.2, the layer), between the two planes; its area 10 m × that
    // outline's length.
    let t = 0.2;
    let used: std::collections::BTreeSet<u32> =
        s.mesh.triangles.iter().flatten().copied().collect();
    for &k in &used {
        let p = s.mesh.positions[k as usize];
        if p.x > 15.0 {
            continue; // the shed
        }
        let (y_side, z_side) = (
            (p.y + t).abs() <= tol || (p.y - 8.0 - t).abs() <= tol,
            (p.z + t).abs() <= tol || (p.z - 6.0 - t).abs() <= tol,
        );
        assert!(
            (y_side || z_side)
                && (-t - tol..=8.0 + t + tol).contains(&p.y)
                && (-t - tol..=6.0 + t + tol).contains(&p.z)
                && (-tol..=10.0 + tol).contains(&p.x),
            "a vertex off the offset block: {p}"
        );
    }
    let area: f64 = s
        .mesh
        .triangles
        .iter()
        .map(|t| t.map(|v| s.mesh.positions[v as usize]))
        .filter(|p| p[0].x < 15.0)
        .map(|p| 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).length())
        .sum();
    let expected = 10.0 * 2.0 * ((8.0 + 2.0 * t) + (6.0 + 2.0 * t));
    assert!(
        (area - expected).abs() < 1e-6,
        "area {area}, expected {expected}"
    );
    // Every triangle of the block faces out, away from its axis (y = 4, z = 3).
    for tri in &s.mesh.triangles {
        let p = tri.map(|v| s.mesh.positions[v as usize]);
        if p[0].x > 15.0 {
            continue;
        }
        let n = (p[1] - p[0]).cross(p[2] - p[0]);
        let mid = (p[0] + p[1] + p[2]) / 3.0;
        let out = glam::DVec3::new(0.0, mid.y - 4.0, mid.z - 3.0);
        assert!(n.dot(out) > 0.0, "a triangle of the block faces in: {p:?}");
    }
}

/// The sample box whose wall at x = 0 is there only above z = 4 (below, a neighbour's
/// lower house was built against it and the shared part left out): the vertical edges at
/// x = 0 run from the roof corners down to z = 4, where that wall stops while the side
/// walls go on down along the edges' own lines — a "T" in the open boundary.
fn box_with_a_high_party_wall() -> String {
    [
        "v 0 8 0",
        "v 10 8 0",
        "v 10 0 0",
        "v 0 0 0", // 1–4 floor
        "v 0 0 6",
        "v 10 0 6",
        "v 10 8 6",
        "v 0 8 6", // 5–8 roof
        "v 0 0 4",
        "v 0 8 4",      // 9, 10: where the party wall stops
        "f 1 2 3 4",    // floor
        "f 5 6 7 8",    // roof
        "f 4 3 6 5 9",  // wall at y = 0, through (0, 0, 4)
        "f 3 2 7 6",    // wall at x = 10
        "f 2 1 10 8 7", // wall at y = 8, through (0, 8, 4)
        "f 10 9 5 8",   // the party wall's exposed part, z from 4 to 6
    ]
    .iter()
    .map(|l| format!("{l}\n"))
    .collect()
}

#[test]
fn where_one_face_stops_and_the_other_goes_on_the_detail_is_cut_along_the_stop() {
    let soup = read_obj(box_with_a_high_party_wall().as_bytes(), "tee.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(
        b.corners.len(),
        6,
        "the four at x = 10 and the two roof corners at x = 0"
    );
    let s = solved_with_uniform_layer(&b, "tee.obj");
    one_disc(&s);
    // The boundary: the missing wall's outline on x = 0 below z = 4, and along z = 4 the
    // cut of the party wall's layer (x from −0.2 to 0) with the side walls' layers
    // stepping back to x = 0 there.
    let t = 0.2;
    let tol = 1e-9;
    let loops = cornerfold::boundary_loops(&s.mesh.triangles);
    let mut on_stop = 0;
    for &k in &loops[0] {
        let p = s.mesh.positions[k as usize];
        let below = p.x.abs() <= tol && p.z <= 4.0 + tol;
        let stop = (p.z - 4.0).abs() <= tol && (-t - tol..=tol).contains(&p.x);
        assert!(below || stop, "a boundary vertex off the open outline: {p}");
        on_stop += (stop && p.x < -tol) as usize;
    }
    assert!(on_stop >= 2, "the party wall's layer is cut along z = 4");
    // The side walls' layers reach x = −0.2 above the stop (round the party wall's
    // layer) and x = 0 below it (the missing wall's plane).
    let used: std::collections::BTreeSet<u32> =
        s.mesh.triangles.iter().flatten().copied().collect();
    for &k in &used {
        let p = s.mesh.positions[k as usize];
        assert!(
            p.x >= -t - tol && (p.z >= 4.0 - tol || p.x >= -tol),
            "a vertex past the open boundary: {p}"
        );
    }
}

#[test]
fn with_the_default_details_the_blocks_layers_step_to_each_faces_field() {
    // The default details end at different heights: the plinth (0.12 m) along the
    // ground, the parapet (0.25 m) along the roof; with no corner on the block, each wall's
    // field takes one of them and the other's layer steps to it where its section ends.
    let soup = read_obj(block_and_shed().as_bytes(), "block.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let s = solved_with_defaults(&b, "block.obj");
    verdict_is(&s, (2, 2, 2));
    let tol = 1e-9;
    for l in cornerfold::boundary_loops(&s.mesh.triangles) {
        let xs: Vec<f64> = l.iter().map(|&p| s.mesh.positions[p as usize].x).collect();
        let on = |x0: f64| xs.iter().all(|x| (x - x0).abs() <= tol);
        assert!(
            on(0.0) || on(10.0),
            "a loop off the missing walls' planes: {xs:?}"
        );
    }
    // Every face interior of the block lies at the free-end heights of its two edges'
    // details, nothing between: its field at one, the step strip from the other.
    let mut heights: std::collections::BTreeMap<u32, Vec<f64>> = Default::default();
    for (k, &p) in s.mesh.triangle_piece.iter().enumerate() {
        let cornerfold::PieceRole::FaceInterior { face } = s.roles[p as usize] else {
            continue;
        };
        let f = &b.faces[face as usize];
        let (n, off) = (f.normal.normalize(), f.offset / f.normal.length());
        for &q in &s.mesh.triangles[k] {
            let p = s.mesh.positions[q as usize];
            if p.x > 15.0 {
                continue;
            }
            let h = heights.entry(face).or_default();
            let x = p.dot(n) - off;
            if !h.iter().any(|y| (y - x).abs() < 1e-6) {
                h.push(x);
            }
        }
    }
    assert_eq!(heights.len(), 4, "the block's four faces: {heights:?}");
    for (face, h) in &heights {
        let mut h = h.clone();
        h.sort_by(f64::total_cmp);
        let z = b.faces[*face as usize].normal.normalize().z;
        // The floor between two plinths, the roof between two parapets, each wall between
        // a plinth and a parapet.
        let expected: &[f64] = match z {
            z if z < -0.9 => &[0.12],
            z if z > 0.9 => &[0.25],
            _ => &[0.12, 0.25],
        };
        assert!(
            h.len() == expected.len() && h.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-6),
            "face {face}: heights {h:?}, expected {expected:?}"
        );
    }
}

/// A taller block (y from 0 to 4, 8 m high) beside a lower one (y from 4 to 8, 4 m high),
/// both against a neighbour at x = 0 whose house is lower still: the party wall is
/// there only as a strip below the lower roof (z from 2.5 to 4). At (0, 4, 4) the lower
/// roof's outline turns from its edge along the strip to its edge against the taller
/// wall with no corner there (three faces meet and the boundary passes): each of the two
/// edges is cut where the other's section ends in the roof.
fn blocks_against_a_lower_neighbour() -> String {
    [
        "v 0 0 0",
        "v 10 0 0",
        "v 10 8 0",
        "v 0 8 0",
        "v 0 0 8",
        "v 10 0 8",
        "v 10 4 8",
        "v 0 4 8",
        "v 0 4 4",
        "v 10 4 4",
        "v 10 8 4",
        "v 0 8 4",
        "v 0 8 2.5",
        "v 0 4 2.5",
        "f 1 4 3 2",       // ground
        "f 1 2 6 5",       // front wall, y = 0
        "f 5 6 7 8",       // high roof
        "f 9 8 7 10",      // the taller wall rising from the lower roof, y = 4
        "f 9 10 11 12",    // lower roof
        "f 4 13 12 11 3",  // back wall, y = 8, through the strip's foot
        "f 2 3 11 10 7 6", // end wall at x = 10
        "f 14 9 12 13",    // the strip of party wall, x = 0
    ]
    .iter()
    .map(|l| format!("{l}\n"))
    .collect()
}

#[test]
fn where_a_faces_outline_turns_at_the_open_boundary_its_two_edges_are_cut_to_meet() {
    let soup = read_obj(
        blocks_against_a_lower_neighbour().as_bytes(),
        "pinch.obj",
        Unit::M,
    )
    .unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    // The two edges of the lower roof that end at (0, 4, 4), with no corner there.
    let at_pinch: Vec<usize> = (0..b.edges.len())
        .filter(|&k| {
            let e = &b.edges[k];
            let p = glam::DVec3::new(0.0, 4.0, 4.0);
            (e.corners[0].is_none() && e.start.distance(p) < 1e-9)
                || (e.corners[1].is_none() && e.end.distance(p) < 1e-9)
        })
        .collect();
    assert_eq!(at_pinch.len(), 2, "{:?}", b.edges);
    let s = solved_with_uniform_layer(&b, "pinch.obj");
    one_disc(&s);
    // Nothing reaches past the party wall's layer.
    let used: std::collections::BTreeSet<u32> =
        s.mesh.triangles.iter().flatten().copied().collect();
    for &k in &used {
        let p = s.mesh.positions[k as usize];
        assert!(p.x >= -0.2 - 1e-9, "a vertex past the open boundary: {p}");
    }
    // The roof's, the strip's and the taller wall's layers (each 0.2 m) meet at one point
    // of the boundary, the turn (0, 4, 4) moved out by each: the two edges' cut sections
    // end there instead of crossing.
    let meet = glam::DVec3::new(-0.2, 4.2, 4.2);
    let loops = cornerfold::boundary_loops(&s.mesh.triangles);
    assert!(
        loops[0]
            .iter()
            .any(|&k| s.mesh.positions[k as usize].distance(meet) < 1e-9),
        "the layers do not meet at {meet}"
    );
}

/// The box whose party wall stands only 5 cm (z from 5.95 to 6, a strip above the
/// neighbour's roof line): the roof corners at x = 0 reach down their vertical edges past
/// the stop, where the side walls go on.
fn box_with_a_low_party_wall_strip() -> String {
    box_with_a_high_party_wall().replace("v 0 0 4\nv 0 8 4\n", "v 0 0 5.95\nv 0 8 5.95\n")
}

#[test]
fn a_corner_reaching_past_a_stop_is_cut_at_the_stop_on_its_stopping_side_only() {
    let soup = read_obj(
        box_with_a_low_party_wall_strip().as_bytes(),
        "low-tee.obj",
        Unit::M,
    )
    .unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let stop = 5.95;
    let tol = 1e-9;
    // The default details: the parapet's corners need more of the 5 cm edges than they
    // have (the premise), and are cut.
    let s = solve_building(&b, &config("low-tee.obj"), "low-tee.obj").unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    let at_strip: Vec<f64> = s
        .corners
        .iter()
        .filter(|c| c.d.is_some_and(|d| d < 6.0 - stop))
        .map(|c| c.d.unwrap())
        .collect();
    assert!(
        at_strip.is_empty(),
        "every corner's d runs past the strip: {at_strip:?}"
    );
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    // With the uniform layer (0.2 m), the boundary and every vertex are placed exactly.
    let mut c = config("low-tee.obj");
    c.assign = cornerfold::uniform_assignment(
        &b,
        &cornerfold::DetailSource::Library("library:uniform-layer".into()),
    );
    let u = solve_building(&b, &c, "low-tee.obj").unwrap();
    for s in [&s, &u] {
        let v = &s.verdict;
        assert!(v.failures.is_empty(), "{:?}", v.failures);
        assert_eq!(
            (v.components, v.euler_characteristic, v.boundary_loops),
            (1, 1, 1),
            "{v:?}"
        );
        // Nothing where the missing wall was: past the party wall's plane below the stop.
        let used: std::collections::BTreeSet<u32> =
            s.mesh.triangles.iter().flatten().copied().collect();
        for &k in &used {
            let p = s.mesh.positions[k as usize];
            assert!(
                p.z >= stop - tol || p.x >= -tol,
                "a vertex past the open boundary: {p}"
            );
        }
    }
    assert!(u.messages.is_empty(), "{:?}", u.messages);
    assert!(u.corners.iter().all(|c| c.solved), "{:?}", u.corners);
    // The boundary: the missing wall's outline on x = 0 below the stop, and along it the
    // cut of the party wall's layer (x from −0.2 to 0), the side walls' layers turning
    // from x = −0.2 (round the strip's layer) to x = 0 there, at y = −0.2 and 8.2.
    let t = 0.2;
    let loops = cornerfold::boundary_loops(&u.mesh.triangles);
    let mut on_stop = 0;
    let mut tees = 0;
    for &k in &loops[0] {
        let p = u.mesh.positions[k as usize];
        let below = p.x.abs() <= tol && p.z <= stop + tol;
        let cut = (p.z - stop).abs() <= tol && (-t - tol..=tol).contains(&p.x);
        assert!(below || cut, "a boundary vertex off the open outline: {p}");
        on_stop += (cut && p.x < -tol) as usize;
        let tee = |y: f64| p.distance(glam::DVec3::new(0.0, y, stop)) <= tol;
        tees += (tee(-t) || tee(8.0 + t)) as usize;
    }
    assert!(on_stop >= 2, "the party wall's layer is cut along the stop");
    assert_eq!(tees, 2, "the side walls' layers turn at their tee points");
    // Above the stop the side walls' layers still reach round the strip's layer.
    let used: std::collections::BTreeSet<u32> =
        u.mesh.triangles.iter().flatten().copied().collect();
    let round = used
        .iter()
        .map(|&k| u.mesh.positions[k as usize])
        .filter(|p| (p.x + t).abs() <= tol && (p.y + t).abs() <= tol && p.z >= stop - tol)
        .count();
    assert!(round >= 1, "the layers meet at (−0.2, −0.2) above the stop");
}

#[test]
fn a_party_wall_strip_lower_than_its_edges_details_is_all_cut_away() {
    // The box without its back wall (y = 8, a neighbour's) whose party wall at x = 0 stands
    // only 2 or 5 cm above the other neighbour's roof line: that strip has one corner, at
    // the front, and its roof edge ends open at the back. The parapet and wall corner reach
    // farther down the strip than it is high, so its interior at their field height lies
    // wholly past the stop, where the corner's cut takes everything away; its loop, from
    // the boundary down to the details' ends and back, crossed itself and the face was
    // named (ALGORITHM.md §13, "A face wholly past the cut"). Now it is the cut's: every
    // edge and face built, one disc, nothing where the missing walls were.
    for strip in [0.02, 0.05] {
        let stop = 6.0 - strip;
        let obj = box_with_a_high_party_wall()
            .replace(
                "v 0 0 4\nv 0 8 4\n",
                &format!("v 0 0 {stop}\nv 0 8 {stop}\n"),
            )
            .replace("f 2 1 10 8 7\n", "");
        let name = format!("strip-{strip}.obj");
        let soup = read_obj(obj.as_bytes(), &name, Unit::M).unwrap();
        let b = extract(&soup, &ExtractOptions::default()).unwrap();
        let s = solve_building(&b, &config(&name), &name).unwrap();
        assert!(
            s.corners.iter().all(|c| c.solved),
            "{name}: {:?}",
            s.corners
        );
        assert!(s.messages.is_empty(), "{name}: {:?}", s.messages);
        one_disc(&s);
        let used: std::collections::BTreeSet<u32> =
            s.mesh.triangles.iter().flatten().copied().collect();
        for &k in &used {
            let p = s.mesh.positions[k as usize];
            assert!(
                (p.z >= stop - 1e-9 || p.x >= -1e-9) && p.y <= 8.0 + 1e-9,
                "{name}: a vertex past the open boundary: {p}"
            );
        }
    }
}

#[test]
fn a_band_ending_where_its_face_goes_on_is_joined_to_the_field_in_the_cut() {
    // The box whose party wall stands above z = 4, the uniform layer (0.2 m) on every edge
    // but the two vertical ones at x = 0, which take the plinth (0.12 m): in each side wall
    // that edge's layer is a band (the field lies at 0.2 m) from the roof corner down to
    // the stop, where the side wall goes on to the missing wall's plane.
    let soup = read_obj(
        box_with_a_high_party_wall().as_bytes(),
        "band-tee.obj",
        Unit::M,
    )
    .unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let mut c = config("band-tee.obj");
    c.assign = cornerfold::uniform_assignment(
        &b,
        &cornerfold::DetailSource::Library("library:uniform-layer".into()),
    );
    let stopped: Vec<usize> = (0..b.edges.len())
        .filter(|&k| {
            let e = &b.edges[k];
            e.corners.iter().any(|c| c.is_none())
                && (e.start.z - 4.0).abs().min((e.end.z - 4.0).abs()) < 1e-9
        })
        .collect();
    assert_eq!(stopped.len(), 2, "the vertical edges at x = 0");
    for &k in &stopped {
        c.assign[k].detail = Some(cornerfold::DetailSource::Library("library:plinth".into()));
    }
    let s = solve_building(&b, &c, "band-tee.obj").unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    one_disc(&s);
    // Each side wall's field turns at the stop on the missing wall's plane at its own
    // height (0.2 m out), not at the band's.
    let loops = cornerfold::boundary_loops(&s.mesh.triangles);
    let on_loop = |q: glam::DVec3| {
        loops[0]
            .iter()
            .any(|&k| s.mesh.positions[k as usize].distance(q) < 1e-9)
    };
    for y in [-0.2, 8.2] {
        assert!(
            on_loop(glam::DVec3::new(0.0, y, 4.0)),
            "no field corner at (0, {y}, 4)"
        );
    }
}

/// The box without its wall at x = 0 whose front wall bends by 10° at x = 5 (two
/// facets, one face): its top and ground edges are curved (two pieces each) and end open
/// at x = 0.
fn bent_box() -> String {
    [
        "v 0 0 0",
        "v 5 0 0",
        "v 10 0.8816 0",
        "v 10 8 0",
        "v 0 8 0",
        "v 0 0 6",
        "v 5 0 6",
        "v 10 0.8816 6",
        "v 10 8 6",
        "v 0 8 6",
        "f 1 5 4 3 2",
        "f 6 7 8 9 10",
        "f 1 2 7 6",
        "f 2 3 8 7",
        "f 3 4 9 8",
        "f 4 5 10 9",
    ]
    .iter()
    .map(|l| format!("{l}\n"))
    .collect::<String>()
}

#[test]
fn a_curved_edge_ending_open_is_swept_through_its_mitre_to_the_boundary() {
    let soup = read_obj(bent_box().as_bytes(), "bent.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let curved_open: Vec<usize> = (0..b.edges.len())
        .filter(|&k| b.edges[k].pieces.len() == 2 && b.edges[k].corners.contains(&None))
        .collect();
    assert_eq!(curved_open.len(), 2, "{:?}", b.edges);
    let mut c = config("bent.obj");
    c.assign = cornerfold::uniform_assignment(
        &b,
        &cornerfold::DetailSource::Library("library:uniform-layer".into()),
    );
    let s = solve_building(&b, &c, "bent.obj").unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    // Every edge is swept and every planar face built; the bent wall itself is a curved
    // face between two curved edges that both end open, which is not built yet.
    assert_eq!(s.messages.len(), 1, "{:?}", s.messages);
    assert!(s.messages[0].contains("curved face"), "{:?}", s.messages);
    assert!(s.verdict.failures.is_empty(), "{:?}", s.verdict.failures);
    // The uniform layer's section of each curved edge is one point (the offset corner,
    // 0.2 m out of both faces), carried onto the mitre plane at the bend (through x = 5,
    // normal to the bisector of the two pieces, half the bend off x): x = 5 + 0.2·tan(β/2)
    // with tan β = 0.8816 / 5. The roof's and the floor's loops pass through it.
    // tan(β/2) = sin β / (1 + cos β) = 0.8816 / (√(5² + 0.8816²) + 5).
    let x = 5.0 + 0.2 * 0.8816 / ((25.0f64 + 0.8816 * 0.8816).sqrt() + 5.0);
    let used: std::collections::BTreeSet<u32> =
        s.mesh.triangles.iter().flatten().copied().collect();
    for z in [-0.2, 6.2] {
        let mitre = glam::DVec3::new(x, -0.2, z);
        assert!(
            used.iter()
                .any(|&k| s.mesh.positions[k as usize].distance(mitre) < 1e-9),
            "no mitre point at {mitre}"
        );
    }
}

/// A stepped terraced block between two neighbours (its walls at x = 0 and x = 10 left
/// out): a low front part (roof at z = 3, y from 0 to 4) and a taller back part (roof at
/// z = 6, y from 4 to 8), so the upper wall rises from the low roof along x with no corner
/// (a re-entrant edge from one missing wall to the other), and a closed shed beside it
/// (the building needs a corner).
fn stepped_block_and_shed() -> String {
    let profile = [(0, 0), (0, 3), (4, 3), (4, 6), (8, 6), (8, 0)];
    let mut out = String::from("o block\n");
    for x in [0, 10] {
        for (y, z) in profile {
            out.push_str(&format!("v {x} {y} {z}\n"));
        }
    }
    // Vertex of profile point i at x = 0: i + 1, at x = 10: i + 7; each quad faces out
    // (the profile runs clockwise in (y, z)).
    for i in 0..6 {
        let j = (i + 1) % 6;
        out.push_str(&format!("f {} {} {} {}\n", i + 1, i + 7, j + 7, j + 1));
    }
    out.push_str("o shed\n");
    for (x, y, z) in [
        (20, 0, 0),
        (22, 0, 0),
        (22, 2, 0),
        (20, 2, 0),
        (20, 0, 2),
        (22, 0, 2),
        (22, 2, 2),
        (20, 2, 2),
    ] {
        out.push_str(&format!("v {x} {y} {z}\n"));
    }
    for f in [
        "13 16 15 14",
        "17 18 19 20",
        "13 14 18 17",
        "14 15 19 18",
        "15 16 20 19",
        "16 13 17 20",
    ] {
        out.push_str(&format!("f {f}\n"));
    }
    out
}

/// Where a wall rises from a lower roof along an edge with no corner (the roof valley's
/// covering, one point of section: the valley angle 0.16 m out from both faces) and a
/// face's field stands out farther (the upper wall's 0.25 m, from its parapet and wall
/// corners), the field's step to the section's end would lie inside the other face's
/// layer, and the two fields would cross. The two layers' outer surfaces meet instead
/// where the fields' planes do (docs/ALGORITHM.md, "Open boundaries", "Two fields at a
/// re-entrant edge with no corner").
#[test]
fn at_a_wall_rising_from_a_lower_roof_with_no_corner_the_two_fields_meet() {
    let soup = read_obj(stepped_block_and_shed().as_bytes(), "stepped.obj", Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let valley: Vec<usize> = (0..b.edges.len())
        .filter(|&k| b.edges[k].corners == [None, None] && !b.edges[k].convex)
        .collect();
    assert_eq!(valley.len(), 1, "the one re-entrant edge along x");
    let s = solved_with_defaults(&b, "stepped.obj");
    // The shed closed, the block a tube open at x = 0 and x = 10.
    verdict_is(&s, (2, 2, 2));
    // The upper wall's field lies 0.25 m out (y = 3.75) and meets the low roof's field:
    // no vertex of the block is left between it and the wall's plane (y = 4) below the
    // upper roof — the valley point (y = 3.84, z = 3.16) is inside the material.
    let tol = 1e-9;
    let used: std::collections::BTreeSet<u32> =
        s.mesh.triangles.iter().flatten().copied().collect();
    for &k in &used {
        let p = s.mesh.positions[k as usize];
        assert!(
            p.x > 15.0 || p.z > 6.0 || !(3.75 + tol..4.0 - tol).contains(&p.y),
            "a vertex inside the upper wall's layer: {p}"
        );
    }
}

/// The noisy box (every vertex moved by up to a few millimetres) without one of its walls:
/// each corner's fitted edge direction differs from the chord from its top to the open end
/// by the fit's residual. The bands of the faces with steps (the wall corners' layers
/// beside the plinth and the parapet) are cut at the boundary along the direction the
/// edge's section was carried there, so their step strips stay planar beside it (cut along
/// the chord, 8 of them were 10⁻⁵–10⁻⁴ m off planar and not built).
#[test]
fn a_noisy_box_without_a_wall_cuts_its_bands_along_the_sections_direction() {
    for wall in ["wall0", "wall1", "wall2", "wall3"] {
        let name = format!("noisy-box-without-{wall}.obj");
        let soup = read_obj(model_without("box-noise", wall).as_bytes(), &name, Unit::M).unwrap();
        let b = extract(&soup, &ExtractOptions::default()).unwrap();
        let s = solved_with_defaults(&b, &name);
        one_disc(&s);
    }
}

/// The box without its wall at x = 0 whose floor's outline bends inside the floor at the
/// missing side: a notch to (0.6, 4) between (0, 0) and (0, 8), the notch's vertex given
/// `lift` above the floor (a model in millimetres: its vertices off their face's plane by
/// its precision).
fn box_with_a_notched_floor(lift: f64) -> String {
    box_without("wall3").replace("f 1 2 3 4\n", "f 1 2 3 4 9\n") + &format!("v 0.6 4 {lift}\n")
}

/// A model's skeleton (OBJ text, metres) and its floor.
fn skeleton_and_floor(text: &str, name: &str) -> (BuildingSkeleton, u32) {
    let soup = read_obj(text.as_bytes(), name, Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let floor = floor_of(&b);
    (b, floor)
}

/// The pieces of a face's interior in the building mesh.
fn interior_pieces(s: &BuildingSolved, face: u32) -> Vec<usize> {
    s.roles
        .iter()
        .enumerate()
        .filter(|(_, r)| **r == cornerfold::PieceRole::FaceInterior { face })
        .map(|(k, _)| k)
        .collect()
}

/// The floor's edge along x at `y` (both its ends there).
fn floor_edge_at_y(b: &BuildingSkeleton, floor: u32, y: f64) -> u32 {
    b.edges
        .iter()
        .position(|e| {
            e.faces.contains(&floor) && (e.start.y - y).abs() < 1e-9 && (e.end.y - y).abs() < 1e-9
        })
        .expect("the floor's edge along x") as u32
}

#[test]
fn a_bend_of_the_boundary_a_few_millimetres_off_its_face_is_built_in_the_faces_plane() {
    // 3 mm: below the extraction's collinearity (3 × 1.4 mm on this 14 m box), the input's
    // precision. The floor's loop turns at the notch lifted from the floor's plane to its
    // layer's height; lifted from the vertex itself it stood 3 mm off the layer's plane and
    // the floor was refused as not planar.
    let (b, floor) = skeleton_and_floor(&box_with_a_notched_floor(0.003), "notched-box.obj");
    assert!(b.faces[floor as usize].planar);
    let s = solved_with_defaults(&b, "notched-box.obj");
    one_disc(&s);
    // The floor's interior is one piece in the floor's offset plane, through the notch.
    let pieces = interior_pieces(&s, floor);
    let [piece] = pieces[..] else {
        panic!("floor pieces {pieces:?}")
    };
    let vertices: Vec<glam::DVec3> = s
        .mesh
        .triangles
        .iter()
        .zip(&s.mesh.triangle_piece)
        .filter(|(_, &p)| p as usize == piece)
        .flat_map(|(t, _)| t.iter())
        .map(|&v| s.mesh.positions[v as usize])
        .collect();
    assert!(
        vertices
            .iter()
            .any(|p| (p.x - 0.6).abs() < 0.05 && (p.y - 4.0).abs() < 0.05),
        "the floor's loop turns at the notch"
    );
    // Every vertex at one height from the floor's plane (the plinth's free end), the
    // notch's too.
    let f = &b.faces[floor as usize];
    let heights: Vec<f64> = vertices
        .iter()
        .map(|p| f.normal.dot(*p) - f.offset)
        .collect();
    let (lo, hi) = heights
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &h| {
            (a.min(h), b.max(h))
        });
    assert!(hi - lo <= 1e-9, "floor heights {lo} … {hi}");
}

#[test]
fn a_bend_of_the_boundary_beyond_a_band_is_at_the_fields_height() {
    // The notched floor (exactly at z = 0) with the uniform layer (0.2 m) on one of its
    // edges along x (y = 0 or y = 8) and the plinth (0.12 m) on the others: the floor has a
    // band along that edge from its corner at x = 10 to the open boundary, and the field's
    // way along the boundary turns at the notch. The notch is the field's: at the plinth's
    // height, not the band's (whichever way the face's walk meets the band).
    let (b, floor) = skeleton_and_floor(&box_with_a_notched_floor(0.0), "notched-box.obj");
    for y in [0.0, 8.0] {
        let band = floor_edge_at_y(&b, floor, y);
        let mut c = config("notched-box.obj");
        override_detail(&mut c, &b, band, "uniform-layer");
        let s = solve_building(&b, &c, "notched-box.obj").unwrap();
        assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
        assert!(s.messages.is_empty(), "band at y = {y}: {:?}", s.messages);
        one_disc(&s);
        let notch: Vec<glam::DVec3> = s
            .mesh
            .triangles
            .iter()
            .flatten()
            .map(|&v| s.mesh.positions[v as usize])
            .filter(|p| (p.x - 0.6).abs() < 0.05 && (p.y - 4.0).abs() < 0.05)
            .collect();
        assert!(!notch.is_empty(), "the floor's loop turns at the notch");
        for p in notch {
            assert!(
                (p.z + 0.12).abs() <= 1e-9,
                "band at y = {y}: {p:?} not at the plinth's height"
            );
        }
    }
}

#[test]
fn a_face_with_steps_is_built_along_a_curved_edge_ending_open_at_its_fields_height() {
    // The bent box's floor with the uniform layer (0.2 m) on its back edge: its curved
    // front edge and its back edge end at 0.2 m, its edge at x = 10 (the plinth) at 0.12 m.
    // The field is at the curved edge's height and runs along it through its mitre point
    // to the open boundary, and back along the back edge; the plinth is a band between the
    // steps at the two corners. Before, any face with steps along a curved edge ending
    // open was refused.
    let (b, floor) = skeleton_and_floor(&bent_box(), "bent.obj");
    let back = floor_edge_at_y(&b, floor, 8.0);
    let mut c = config("bent.obj");
    override_detail(&mut c, &b, back, "uniform-layer");
    let s = solve_building(&b, &c, "bent.obj").unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    assert!(
        !s.messages
            .iter()
            .any(|m| m.starts_with(&format!("face {floor}:"))),
        "{:?}",
        s.messages
    );
    assert!(s.verdict.failures.is_empty(), "{:?}", s.verdict.failures);
    // The field passes the curved edge's mitre point: a vertex of the floor's interior on
    // the mitre plane (through (5, 0), normal to the bisector of the two pieces'
    // directions), in the layer outside the bent wall, at the field's height.
    let d2 = glam::DVec3::new(5.0, 0.8816, 0.0).normalize();
    let mitre = (glam::DVec3::X + d2).normalize();
    let interior = interior_pieces(&s, floor);
    assert!(
        s.mesh
            .triangles
            .iter()
            .zip(&s.mesh.triangle_piece)
            .filter(|(_, p)| interior.contains(&(**p as usize)))
            .flat_map(|(t, _)| t.iter())
            .any(|&k| {
                let p = s.mesh.positions[k as usize];
                (p - glam::DVec3::new(5.0, 0.0, p.z)).dot(mitre).abs() < 1e-9
                    && (p.y + 0.2).abs() < 1e-9
                    && (p.z + 0.2).abs() < 1e-9
            }),
        "no field point on the mitre plane"
    );
    assert!(s
        .roles
        .contains(&cornerfold::PieceRole::FaceInterior { face: floor }));
}

/// A terraced house with a gable roof (8 × 6 m, walls 3 m, ridge 5 m along x) whose front
/// wall (y = 0) is its neighbour's: that wall is left out, so each gable's front vertical
/// edge, the front eave and the floor's front edge are its open boundary.
fn gable_house_without_its_front_wall() -> String {
    gable_house_without(&[2])
}

/// The gable house of `gable_house_without_its_front_wall` without the faces `left_out`
/// (0 floor, 1 back wall, 2 front wall, 3 and 4 the gables, 5 and 6 the roof slopes).
fn gable_house_without(left_out: &[usize]) -> String {
    let v = [
        (0, 0, 0),
        (8, 0, 0),
        (8, 6, 0),
        (0, 6, 0),
        (0, 0, 3),
        (8, 0, 3),
        (8, 6, 3),
        (0, 6, 3),
        (0, 3, 5),
        (8, 3, 5),
    ];
    let faces: [&[u32]; 7] = [
        &[1, 4, 3, 2],
        &[3, 4, 8, 7],
        &[1, 2, 6, 5],
        &[4, 1, 5, 9, 8],
        &[2, 3, 7, 10, 6],
        &[5, 6, 10, 9],
        &[7, 8, 9, 10],
    ];
    let kept: Vec<&[u32]> = faces
        .iter()
        .enumerate()
        .filter(|(k, _)| !left_out.contains(k))
        .map(|(_, f)| *f)
        .collect();
    obj_text(&v.map(|(x, y, z)| [x as f64, y as f64, z as f64]), &kept)
}

/// An OBJ model of the vertices and the faces (1-based vertex indices) as given.
fn obj_text(vertices: &[[f64; 3]], faces: &[&[u32]]) -> String {
    let mut s = String::new();
    for [x, y, z] in vertices {
        s.push_str(&format!("v {x} {y} {z}\n"));
    }
    for f in faces {
        let ids: Vec<String> = f.iter().map(|i| i.to_string()).collect();
        s.push_str(&format!("f {}\n", ids.join(" ")));
    }
    s
}

#[test]
fn a_gable_wall_takes_its_verges_round_the_ridge_to_the_open_boundary() {
    // Each gable's field is at the wall corner's height (the one height at which no corner
    // steps between two others); its verges (a layer at another height) run from the back
    // eave corner's step round the ridge corner to the missing front wall, one band along
    // two edges cut by the boundary's plane (ALGORITHM.md §13, "A band along several edges
    // to the open boundary"): walked one way on one gable (from a step to the boundary),
    // the other way on the other (from the boundary to a step). Every corner, edge and face
    // is built, and the house is one disc with the front as its boundary.
    let name = "terrace.obj";
    let soup = read_obj(
        gable_house_without_its_front_wall().as_bytes(),
        name,
        Unit::M,
    )
    .unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!(
        b.corners.len(),
        6,
        "two ridge corners, two back eave corners, two back ground corners"
    );
    let s = solved_with_defaults(&b, name);
    one_disc(&s);
}

#[test]
fn the_middle_house_of_a_row_has_no_corner_and_is_built_between_its_open_boundaries() {
    // Both gables are the neighbours' party walls and left out: the floor, the front and
    // back walls and the two roof slopes meet along five edges (two plinths, two eaves,
    // the ridge) that all run from the open boundary to the open boundary, and no point
    // joins three of them. That is still a building (ALGORITHM.md §13, "A building with no
    // corner"): each edge is swept between the boundary's planes at its two ends and each
    // face built between them. The ridge's capping rises 4 cm normal to the roof from its
    // free end before it turns; the roof's field stands higher, and its step now stands on
    // the capping's top instead of doubling that segment's strip (ALGORITHM.md §13, "Open
    // boundaries"). One tube: one part, χ = 0, the two gable openings its boundary.
    let name = "row-middle.obj";
    let soup = read_obj(gable_house_without(&[3, 4]).as_bytes(), name, Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert_eq!((b.corners.len(), b.edges.len()), (0, 5));
    assert!(b.open_without_corners());
    let s = solve_building(&b, &config(name), name).unwrap();
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    verdict_is(&s, (1, 0, 2));
}

#[test]
fn a_box_without_two_opposite_walls_or_three_walls_has_no_corner_and_is_built() {
    // 10 × 8 × 6 m. Without two opposite walls its floor and roof meet the two walls left
    // along four edges, each from the open boundary to the open boundary: a tube (χ = 0,
    // two loops). Without three walls, one wall between the floor and the roof: a U, one
    // disc (ALGORITHM.md §13, "A building with no corner").
    let v = "v 0 0 0\nv 10 0 0\nv 10 8 0\nv 0 8 0\nv 0 0 6\nv 10 0 6\nv 10 8 6\nv 0 8 6\n";
    let floor_roof = "f 1 4 3 2\nf 5 6 7 8\n";
    let walls = ["f 1 2 6 5\n", "f 2 3 7 6\n", "f 3 4 8 7\n", "f 4 1 5 8\n"];
    for (kept, chi_loops) in [(vec![1, 3], (0, 2)), (vec![3], (1, 1))] {
        let mut obj = format!("{v}{floor_roof}");
        for k in &kept {
            obj.push_str(walls[*k]);
        }
        let name = format!("box-walls-{kept:?}.obj");
        let soup = read_obj(obj.as_bytes(), &name, Unit::M).unwrap();
        let b = extract(&soup, &ExtractOptions::default()).unwrap();
        assert!(b.corners.is_empty() && b.open_without_corners(), "{name}");
        let s = solve_building(&b, &config(&name), &name).unwrap();
        assert!(s.messages.is_empty(), "{name}: {:?}", s.messages);
        verdict_is(&s, (1, chi_loops.0, chi_loops.1));
    }
}

#[test]
fn a_row_house_with_a_bent_front_sweeps_its_curved_edges_between_the_open_boundaries() {
    // The box of the test above without its two end walls (the neighbours'), its front
    // wall bent outward by `bow` halfway along (a façade turning 2·atan(bow/5) there):
    // the front's plinth and eave are curved edges of two pieces with no corner at either
    // end. Each is swept from one boundary through the mitre at its bend to the other
    // (ALGORITHM.md §13, "A curved edge with no corner"), the floor and roof take its
    // mitre points, and the front steps from its plinth and eave to its field along both
    // pieces. 0.2 m: the front stays one planar face of the model, warped (its triangles
    // within a tenth of the sharp angle of its mean normal). Every edge and face is built,
    // and the house is a tube (one part, χ = 0, two loops).
    let bow = 0.2;
    let v = format!(
        "v 0 0 0\nv 10 0 0\nv 10 8 0\nv 0 8 0\nv 0 0 6\nv 10 0 6\nv 10 8 6\nv 0 8 6\n\
         v 5 {y} 0\nv 5 {y} 6\n",
        y = -bow
    );
    let faces = "f 1 9 2 3 4\nf 5 8 7 6 10\nf 1 5 10 9\nf 9 10 6 2\nf 3 7 8 4\n";
    let name = "row-bent-front.obj";
    let soup = read_obj(format!("{v}{faces}").as_bytes(), name, Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    assert!(b.corners.is_empty() && b.open_without_corners(), "{name}");
    let curved = b.edges.iter().filter(|e| e.pieces.len() == 2).count();
    assert_eq!(curved, 2, "the front's plinth and eave: {:?}", b.edges);
    let s = solve_building(&b, &config(name), name).unwrap();
    assert!(s.messages.is_empty(), "{name}: {:?}", s.messages);
    verdict_is(&s, (1, 0, 2));
}

#[test]
fn the_box_and_the_l_without_any_one_face_are_built_up_to_the_open_boundary() {
    // Every face of the two sample models in turn left out (a wall shared with a
    // neighbour, the roof or the floor of a part): a missing floor is closed as a repair,
    // any other gives an open boundary, and in each case every corner, edge and face is
    // built and the validator is content (a closed box, or one disc with the missing face
    // as its boundary). The hipped house and the pentagon are not yet (ALGORITHM.md §13,
    // "Known: a hipped roof at a party wall").
    for name in ["box", "l-shape"] {
        for group in groups_of(name) {
            let file = format!("{name}-without-{group}.obj");
            let soup = read_obj(model_without(name, &group).as_bytes(), &file, Unit::M).unwrap();
            let b = extract(&soup, &ExtractOptions::default()).unwrap();
            let s = solved_with_defaults(&b, &file);
            let v = &s.verdict;
            assert!(v.failures.is_empty(), "{file}: {:?}", v.failures);
            let closed = b.repair.grounds_closed == 1;
            let expected = if closed { (1, 2, 0) } else { (1, 1, 1) };
            assert_eq!(
                (v.components, v.euler_characteristic, v.boundary_loops),
                expected,
                "{file}: {v:?}"
            );
        }
    }
}

/// A lower block (6 × 4 × 3 m) with a taller part 2 m wide at its left end (up to 5 m),
/// its right end wall left out (a party wall): the front and back walls are L-shaped, with
/// a reflex corner where the lower roof meets the taller part.
fn block_with_a_taller_end_and_no_end_wall() -> String {
    let v = [
        (0.0, 0.0, 0.0),
        (6.0, 0.0, 0.0),
        (6.0, 4.0, 0.0),
        (0.0, 4.0, 0.0),
        (0.0, 0.0, 3.0),
        (2.0, 0.0, 3.0),
        (6.0, 0.0, 3.0),
        (6.0, 4.0, 3.0),
        (2.0, 4.0, 3.0),
        (0.0, 4.0, 3.0),
        (0.0, 0.0, 5.0),
        (2.0, 0.0, 5.0),
        (2.0, 4.0, 5.0),
        (0.0, 4.0, 5.0),
    ];
    let faces: [&[u32]; 7] = [
        &[4, 3, 2, 1],
        &[1, 2, 7, 6, 12, 11],
        &[3, 4, 14, 13, 9, 8],
        &[4, 1, 11, 14],
        &[7, 8, 9, 6],
        &[6, 9, 13, 12],
        &[11, 12, 13, 14],
    ];
    obj_text(&v.map(|(x, y, z)| [x, y, z]), &faces)
}

#[test]
fn a_band_from_a_step_past_a_reflex_corners_joints_runs_to_the_open_boundary() {
    // The front and back walls' reflex corner (where the lower roof meets the taller
    // part) splits the wall in three parts; the lower roof's parapet leaves its layer on
    // the wall at another height than the field, and the join's step between them lies
    // past the parts' joints. Its band runs from there to the open boundary: the band
    // begins at the joint farthest from the step and the run from the step to it is the
    // top of the step strips, as in a chain between two steps (ALGORITHM.md §13, "A face
    // between several heights", "A reflex face with a step"). Before, the band's inner
    // line ran straight from the step and the wall's interior crossed the corner's parts
    // (44 crossing pairs). Every corner, edge and face built; one disc.
    let name = "taller-end.obj";
    let soup = read_obj(
        block_with_a_taller_end_and_no_end_wall().as_bytes(),
        name,
        Unit::M,
    )
    .unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let s = solved_with_defaults(&b, name);
    one_disc(&s);
}
