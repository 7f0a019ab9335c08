#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Building skeletons of the sample models (public/models, `node scripts/gen-models.mjs`)
//! and every defect variant. The expected corners and edges are restated here from the
//! models' definitions (dimensions in scripts/gen-models.mjs' header), not taken from the
//! extractor: positions within 1e-6 × model size for clean variants, within the cracks
//! or the noise otherwise; edge directions within 0.5°; outward faces checked against an
//! inside test (winding number) on the clean model.

use std::f64::consts::PI;

use cornerfold::{extract, read_obj, BuildingSkeleton, ExtractOptions, PolygonSoup, Unit};
use glam::DVec3;

const NOISE: f64 = 1e-3; // scripts/gen-models.mjs NOISE, per axis
const VARIANTS: [&str; 7] = [
    "",
    "-split",
    "-cracks",
    "-duplicates",
    "-flipped",
    "-tjunctions",
    "-noise",
];

fn load(name: &str) -> PolygonSoup {
    let path = format!(
        "{}/../../public/models/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    let bytes = std::fs::read(&path)
        .unwrap_or_else(|e| panic!("{path}: {e} (run node scripts/gen-models.mjs)"));
    read_obj(&bytes, &path, Unit::M).unwrap()
}

/// Expected corners: position and the unit directions of its edges.
struct Expected {
    corners: Vec<(DVec3, Vec<DVec3>)>,
    /// Corners with a re-entrant edge, and that edge's direction.
    re_entrant: Vec<(DVec3, DVec3)>,
    edges: usize,
}

fn from_graph(
    points: &[DVec3],
    edges: &[(usize, usize)],
    extra: &[(usize, DVec3)],
) -> Vec<(DVec3, Vec<DVec3>)> {
    points
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            let mut dirs: Vec<DVec3> = edges
                .iter()
                .filter_map(|&(a, b)| match (a == i, b == i) {
                    (true, _) => Some((points[b] - p).normalize()),
                    (_, true) => Some((points[a] - p).normalize()),
                    _ => None,
                })
                .collect();
            dirs.extend(extra.iter().filter(|e| e.0 == i).map(|e| e.1));
            (p, dirs)
        })
        .collect()
}

/// A prism over a counter-clockwise footprint, height h, with or without its roof edges
/// (top ring); returns points (bottom ring then top ring) and edges.
fn prism(footprint: &[(f64, f64)], h: f64) -> (Vec<DVec3>, Vec<(usize, usize)>) {
    let n = footprint.len();
    let mut pts: Vec<DVec3> = footprint
        .iter()
        .map(|&(x, y)| DVec3::new(x, y, 0.0))
        .collect();
    pts.extend(footprint.iter().map(|&(x, y)| DVec3::new(x, y, h)));
    let mut e = Vec::new();
    for i in 0..n {
        e.push((i, (i + 1) % n));
        e.push((n + i, n + (i + 1) % n));
        e.push((i, n + i));
    }
    (pts, e)
}

fn expected(model: &str) -> Expected {
    match model {
        "box" => {
            let (p, e) = prism(&[(0.0, 0.0), (10.0, 0.0), (10.0, 8.0), (0.0, 8.0)], 6.0);
            Expected {
                edges: e.len(),
                corners: from_graph(&p, &e, &[]),
                re_entrant: vec![],
            }
        }
        "l-shape" => {
            let (p, e) = prism(
                &[
                    (0.0, 0.0),
                    (12.0, 0.0),
                    (12.0, 5.0),
                    (5.0, 5.0),
                    (5.0, 10.0),
                    (0.0, 10.0),
                ],
                7.0,
            );
            let re = vec![
                (DVec3::new(5.0, 5.0, 0.0), DVec3::Z),
                (DVec3::new(5.0, 5.0, 7.0), -DVec3::Z),
            ];
            Expected {
                edges: e.len(),
                corners: from_graph(&p, &e, &[]),
                re_entrant: re,
            }
        }
        "pentagon" => {
            let fp: Vec<(f64, f64)> = (0..5)
                .map(|k| {
                    (
                        4.0 * (2.0 * PI * k as f64 / 5.0).cos(),
                        4.0 * (2.0 * PI * k as f64 / 5.0).sin(),
                    )
                })
                .collect();
            let (mut p, mut e) = prism(&fp, 9.0);
            p.push(DVec3::new(0.0, 0.0, 14.0));
            e.extend((5..10).map(|k| (k, 10)));
            Expected {
                edges: e.len(),
                corners: from_graph(&p, &e, &[]),
                re_entrant: vec![],
            }
        }
        "hipped" => {
            let (mut p, mut e) = prism(&[(0.0, 0.0), (12.0, 0.0), (12.0, 8.0), (0.0, 8.0)], 5.0);
            p.push(DVec3::new(4.0, 4.0, 8.0)); // 8: ridge end near x = 0
            p.push(DVec3::new(8.0, 4.0, 8.0)); // 9
            e.extend([(4, 8), (7, 8), (5, 9), (6, 9), (8, 9)]);
            Expected {
                edges: e.len(),
                corners: from_graph(&p, &e, &[]),
                re_entrant: vec![],
            }
        }
        "hall" => {
            // Only the four floor corners: the vault is tangent to the walls and its facets
            // turn by 7.5°, so the gable arcs continue the vertical wall edges.
            let p = [
                DVec3::ZERO,
                DVec3::new(20.0, 0.0, 0.0),
                DVec3::new(20.0, 10.0, 0.0),
                DVec3::new(0.0, 10.0, 0.0),
            ];
            let e = [(0, 1), (1, 2), (2, 3), (3, 0)];
            let up: Vec<(usize, DVec3)> = (0..4).map(|i| (i, DVec3::Z)).collect();
            // 4 floor edges + 2 gable chains (wall edge, arc, wall edge) from corner to corner
            Expected {
                edges: 6,
                corners: from_graph(&p, &e, &up),
                re_entrant: vec![],
            }
        }
        _ => unreachable!(),
    }
}

/// |generalised winding number| > ½ on the clean model: inside.
fn inside(soup: &PolygonSoup, q: DVec3) -> bool {
    let mut w = 0.0;
    for t in &soup.triangles {
        let [a, b, c] = t.map(|i| soup.positions[i as usize] - q);
        let (la, lb, lc) = (a.length(), b.length(), c.length());
        let num = a.dot(b.cross(c));
        let den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        w += 2.0 * num.atan2(den);
    }
    (w / (4.0 * PI)).abs() > 0.5
}

fn check(model: &str, variant: &str) {
    let name = format!("{model}{variant}");
    let soup = load(&name);
    let b: BuildingSkeleton =
        extract(&soup, &ExtractOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"));
    let exp = expected(model);
    let clean = load(model);
    let pos_tol = match variant {
        "-cracks" => b.tolerance,              // vertices moved by < tol/4 per axis
        "-noise" => 3.0 * 3f64.sqrt() * NOISE, // a few times the noise
        _ => 1e-6 * b.size,
    };
    assert_eq!(
        b.corners.len(),
        exp.corners.len(),
        "{name}: corners {:?}",
        b.corners.iter().map(|c| c.skeleton.top).collect::<Vec<_>>()
    );
    assert_eq!(b.edges.len(), exp.edges, "{name}: building edges");
    for (p, dirs) in &exp.corners {
        let c = b
            .corners
            .iter()
            .min_by(|x, y| {
                x.skeleton
                    .top
                    .distance(*p)
                    .total_cmp(&y.skeleton.top.distance(*p))
            })
            .unwrap();
        let err = c.skeleton.top.distance(*p);
        assert!(
            err <= pos_tol,
            "{name}: corner {p} found at {} ({err:.3e} > {pos_tol:.1e})",
            c.skeleton.top
        );
        assert_eq!(
            c.skeleton.edges.len(),
            dirs.len(),
            "{name}: corner {p} edges {:?}",
            c.skeleton.edges
        );
        for d in dirs {
            let best = c
                .skeleton
                .edges
                .iter()
                .map(|e| e.angle_between(*d))
                .fold(f64::INFINITY, f64::min);
            assert!(
                best.to_degrees() <= 0.5,
                "{name}: corner {p}: no edge within 0.5° of {d} ({:.3}°)",
                best.to_degrees()
            );
        }
        // Re-entrant marks: exactly the expected edge.
        let re: Vec<DVec3> = exp
            .re_entrant
            .iter()
            .filter(|r| r.0 == *p)
            .map(|r| r.1)
            .collect();
        assert_eq!(
            c.re_entrant,
            !re.is_empty(),
            "{name}: corner {p} re-entrant mark"
        );
        for (e, convex) in c.skeleton.edges.iter().zip(&c.convex) {
            let expect_convex = !re.iter().any(|r| r.angle_between(*e) < 0.01);
            assert_eq!(*convex, expect_convex, "{name}: corner {p} edge {e}");
        }
        // Cyclic convention: face i between e_i and e_{i+1}, normal e_i × e_{i+1} outward.
        let n = c.skeleton.edges.len();
        let mut on_surface = 0;
        for i in 0..n {
            let (ei, ej) = (c.skeleton.edges[i], c.skeleton.edges[(i + 1) % n]);
            let q = *p + (ei + ej).normalize() * 0.05;
            let normal = ei.cross(ej).normalize();
            let (out, inn) = (
                inside(&clean, q + normal * 1e-3),
                inside(&clean, q - normal * 1e-3),
            );
            if out != inn {
                on_surface += 1;
                assert!(
                    inn && !out,
                    "{name}: corner {p}: face {i} normal {normal} points inward"
                );
            }
        }
        if re.is_empty() {
            assert_eq!(
                on_surface, n,
                "{name}: corner {p}: every face sector of a convex corner lies on the model"
            );
        }
    }
    match variant {
        "-split" => assert!(b.repair.vertices_welded > 0),
        "-cracks" => assert!(b.repair.vertices_welded > 0),
        "-duplicates" => assert!(b.repair.duplicate_triangles > 0),
        "-flipped" => assert!(b.repair.triangles_flipped > 0),
        "-tjunctions" => assert!(b.repair.t_junctions > 0, "{name}: {:?}", b.repair),
        _ => {}
    }
}

fn check_all(model: &str) {
    for v in VARIANTS {
        check(model, v);
    }
}

#[test]
fn box_building() {
    check_all("box");
}

#[test]
fn l_shaped_building_with_re_entrant_corners() {
    check_all("l-shape");
}

#[test]
fn pentagon_tower_with_pyramid_roof() {
    check_all("pentagon");
}

#[test]
fn house_with_hipped_roof() {
    check_all("hipped");
}

#[test]
fn barrel_vault_hall_has_no_false_corners() {
    check_all("hall");
}

#[test]
fn box_edges_are_right_angles_and_faces_are_quads() {
    let b = extract(&load("box"), &ExtractOptions::default()).unwrap();
    for e in &b.edges {
        assert!(
            (e.dihedral_deg - 90.0).abs() < 1e-9 && e.convex && e.pieces.len() == 1,
            "{e:?}"
        );
        assert!(e.corners.iter().all(|c| c.is_some()));
    }
    assert_eq!(b.faces.len(), 6);
    for f in &b.faces {
        let c = f.corners.as_ref().expect("box face polygon");
        assert_eq!(c.len(), 4);
        // The face's corners lie in its plane.
        let p0 = b.corners[c[0] as usize].skeleton.top;
        for &k in c {
            assert!(
                (b.corners[k as usize].skeleton.top - p0)
                    .dot(f.normal)
                    .abs()
                    < 1e-9
            );
        }
    }
    // Deterministic order: corners sorted by position.
    let tops: Vec<DVec3> = b.corners.iter().map(|c| c.skeleton.top).collect();
    let mut sorted = tops.clone();
    sorted.sort_by(|a, b| a.to_array().partial_cmp(&b.to_array()).unwrap());
    assert_eq!(tops, sorted);
    // A box corner is a cube corner: the pyramid fit snaps it.
    assert!(b.corners.iter().all(|c| c.fit.regular && c.fit.n == 3));
}

#[test]
fn l_shape_re_entrant_edge_is_270_degrees_and_roof_is_a_hexagon() {
    let b = extract(&load("l-shape"), &ExtractOptions::default()).unwrap();
    let re: Vec<_> = b.edges.iter().filter(|e| !e.convex).collect();
    assert_eq!(re.len(), 1);
    assert!((re[0].dihedral_deg - 270.0).abs() < 1e-9);
    assert!((re[0].start.truncate() - glam::DVec2::new(5.0, 5.0)).length() < 1e-12);
    let hexagons = b
        .faces
        .iter()
        .filter(|f| f.corners.as_ref().is_some_and(|c| c.len() == 6))
        .count();
    assert_eq!(hexagons, 2, "floor and roof");
}

#[test]
fn committed_models_are_what_the_generator_writes() {
    // Golden files: regenerate with `node scripts/gen-models.mjs` and review the diff.
    let root = format!("{}/../..", env!("CARGO_MANIFEST_DIR"));
    let out = std::process::Command::new("node")
        .args(["scripts/gen-models.mjs", "--check"])
        .current_dir(&root)
        .output()
        .expect("node (Node 20) runs the model generator");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
