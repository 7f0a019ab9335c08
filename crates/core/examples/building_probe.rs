//! Which stage of a building makes its crossing triangles: solves one city object (the
//! default details, as `cornerfold building` does) and prints the validator's failures,
//! for each crossing pair of triangles the two pieces (their role: a corner's piece, an
//! edge's sweep or a face's interior; the piece's kind, face and step), the pairs counted
//! by role, and each corner's d and outcome. With a third argument, a folder, every
//! corner's own configuration is written there as `corner<i>.json`, to be replayed with
//! `cornerfold solve` or the `internal_probe` example. `PROBE_XYZ=1` adds each crossing
//! triangle's vertices (in the building's local frame).
//! `cargo run -p cornerfold --example building_probe -- FILE.city.json OBJECT_ID [DIR]`
//! (or `MODEL.obj -` for an OBJ model).
//! A diagnostic, not a test.

mod common;

use std::collections::BTreeMap;

use cornerfold::{building_corner_config, plan_building, solve_building, BuildingConfig, ModelRef};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [path, id, rest @ ..] = args.as_slice() else {
        eprintln!("usage: building_probe FILE.city.json OBJECT_ID [DIR]");
        std::process::exit(2);
    };
    let b = common::skeleton(path, id);
    let config = BuildingConfig::new(ModelRef {
        model: path.clone(),
        scale: None,
        tolerance: None,
    });
    let s = solve_building(&b, &config, path).expect("solve");
    println!("failures {:?}", s.verdict.failures);
    let m = &s.mesh;
    let b_origin = b.local_origin();
    let piece = |t: u32| {
        let k = m.triangle_piece[t as usize] as usize;
        let p = &m.pieces[k];
        (
            format!("{:?}", s.roles[k]),
            format!(
                "{:?} piece {k} {:?} face {:?} step {}",
                s.roles[k], p.kind, p.face, p.step
            ),
        )
    };
    // The other failures' first triangles, by piece.
    for f in &s.verdict.failures {
        let firsts: Vec<u32> = match f {
            // An edge (two vertices): the triangles that use it.
            cornerfold::Failure::EdgeIncidence { first, .. } => (0..m.triangles.len() as u32)
                .filter(|&t| {
                    let tri = m.triangles[t as usize];
                    tri.contains(&first[0]) && tri.contains(&first[1])
                })
                .collect(),
            cornerfold::Failure::DuplicateTriangles { first, .. } => vec![*first],
            _ => Vec::new(),
        };
        for t in firsts {
            if (t as usize) < m.triangles.len() {
                let tri = m.triangles[t as usize];
                println!(
                    "{f:?}: T{t} {} {:?}",
                    piece(t).1,
                    tri.map(|i| m.positions[i as usize] - b_origin)
                );
            }
        }
    }
    let mut by_role: BTreeMap<(String, String), usize> = BTreeMap::new();
    for pair in &s.report.self_intersection.pairs {
        let (a, b) = (piece(pair[0]), piece(pair[1]));
        println!("{pair:?}: {} || {}", a.1, b.1);
        if std::env::var("PROBE_XYZ").is_ok() {
            for &t in pair {
                let tri = m.triangles[t as usize];
                println!(
                    "   T{t} {:?}",
                    tri.map(|i| m.positions[i as usize] - b_origin)
                );
            }
        }
        *by_role.entry((a.0, b.0)).or_insert(0) += 1;
    }
    for ((a, b), count) in by_role {
        println!("{count} pairs: {a} x {b}");
    }
    for c in &s.corners {
        println!(
            "corner {} solved {} d {:?} {}",
            c.corner,
            c.solved,
            c.d,
            c.message.as_deref().unwrap_or("")
        );
    }
    if let Some(dir) = rest.first() {
        let plan = plan_building(&b, &config, path).expect("plan");
        for ci in 0..b.corners.len() as u32 {
            if let Ok(cc) = building_corner_config(&b, &config, &plan, ci) {
                let json = serde_json::to_string_pretty(&cc).expect("serialise");
                std::fs::write(format!("{dir}/corner{ci}.json"), json).expect("write");
            }
        }
    }
}
