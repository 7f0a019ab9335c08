#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Corners whose edges are all re-entrant (docs/ALGORITHM.md §13, "Corners whose edges are
//! all re-entrant"): a lower roof meeting two walls of a taller part. The air fills the
//! cone of the edges; the corner is solved in the material's frame (the written order
//! kept, θ = 270° at every edge), and checked against the offset by hand, against its
//! convex twin (the same surface with the material on the other side, solved by the
//! thesis' convex corner: the same triangles, reversed), and in a building whose uniform
//! layer is the model's offset exactly.

use cornerfold::{
    default_assignment, extract, parse_corner_config, read_obj, solve_building, solve_config,
    uniform_assignment, BuildingConfig, BuildingSkeleton, DetailSource, Mesh, ModelRef, Unit,
};
use glam::{DMat3, DVec3};

const T: f64 = 0.3;
const D: f64 = 2.0;

fn layer(t: f64) -> serde_json::Value {
    serde_json::json!({"format": "cornerfold-detail/1", "name": "layer", "theta_deg": 90,
        "contours": [{"points": [[1.0, t], [-t, t], [-t, -1.0]]}]})
}

/// A corner with a uniform layer t on every edge, its top and edges rotated by `r`.
fn corner(r: DMat3, top: DVec3, edges: &[DVec3], keep_order: bool, d: f64) -> Mesh {
    let edges: Vec<[f64; 3]> = edges.iter().map(|e| (r * *e).to_array()).collect();
    let json = serde_json::json!({"format": "cornerfold-corner/1",
        "skeleton": {"top": (r * top).to_array(), "edges": edges, "keep_order": keep_order},
        "details": [layer(T)], "assign": [0, 0, 0], "params": {"d": d}});
    let config = parse_corner_config(json.to_string().as_bytes(), "c.json").unwrap();
    let solved = solve_config(&config, "c.json").unwrap();
    assert!(solved.report.ok(), "{:#?}", solved.report.failures);
    let back = r.transpose();
    Mesh {
        positions: solved.mesh.positions.iter().map(|p| back * *p).collect(),
        ..solved.mesh
    }
}

/// The triangles as position triples from their lowest vertex on (rounded to 10⁻⁹ m), in
/// their winding, sorted: two meshes of the same triangles compare equal.
fn triangles(m: &Mesh, reverse: bool) -> Vec<[[i64; 3]; 3]> {
    let key = |p: DVec3| (p * 1e9).round().to_array().map(|c| c as i64);
    let mut out: Vec<[[i64; 3]; 3]> = m
        .triangles
        .iter()
        .map(|t| {
            let mut v = t.map(|i| key(m.positions[i as usize]));
            if reverse {
                v.swap(1, 2);
            }
            let k = (0..3).min_by_key(|&k| v[k]).unwrap();
            v.rotate_left(k);
            v
        })
        .collect();
    out.sort();
    out
}

fn rotation() -> DMat3 {
    DMat3::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7)
}

#[test]
fn an_all_reentrant_corner_is_the_offset_and_its_convex_twin_reversed() {
    // The lower roof z = 0 (x, y > 0) meets the walls x = 0 and y = 0 of a taller part:
    // the material is everything but the octant x, y, z > 0. Edges +x, +y (roof–wall, θ =
    // 270°) and +z (the taller part's inner wall corner, θ = 270°), written in the
    // outside's counter-clockwise order: e_0 × e_1 = +z is the roof's outward normal.
    let edges = [DVec3::X, DVec3::Y, DVec3::Z];
    for r in [DMat3::IDENTITY, rotation()] {
        let m = corner(r, DVec3::ZERO, &edges, true, D);
        // By hand: the segment plane of the roof at s = d is x + y = d; the layer z = t
        // meets the joint lines (bisector planes y = z and x = z) at (d−t, t, t) and
        // (t, d−t, t); as s falls the joint lines lean inwards (φ > 90°) and the layer
        // vanishes at s = 2t, in the point where the three offset planes meet.
        let hand = [
            DVec3::splat(T),
            DVec3::new(D - T, T, T),
            DVec3::new(T, D - T, T),
            DVec3::new(T, T, D - T),
        ];
        assert_eq!(m.positions.len(), hand.len(), "{:?}", m.positions);
        for h in &hand {
            assert!(
                m.positions.iter().any(|p| (*p - *h).length() < 1e-9),
                "missing {h}: {:?}",
                m.positions
            );
        }
        // each triangle in one offset plane, facing the air (the octant), area (d−2t)²/2
        let mut area = [0.0; 3];
        for tri in &m.triangles {
            let v = tri.map(|i| m.positions[i as usize]);
            let j = (0..3)
                .find(|&j| v.iter().all(|p| (p[j] - T).abs() < 1e-9))
                .unwrap_or_else(|| panic!("{v:?} off the offset planes"));
            let cross = (v[1] - v[0]).cross(v[2] - v[0]);
            assert!(
                cross.normalize()[j] > 1.0 - 1e-9,
                "{v:?} faces the material"
            );
            area[j] += 0.5 * cross.length();
        }
        for a in area {
            assert!((a - 0.5 * (D - 2.0 * T).powi(2)).abs() < 1e-9, "{area:?}");
        }
        // Its convex twin: the same surface seen with the material on the other side,
        // the octant x, y, z > 2t, a convex corner at (2t, 2t, 2t) with a uniform layer t
        // outside it (the thesis' corner, the cyclic order normalised); its segment
        // planes coincide with the corner's at d′ = d − 4t, and its layer contracts
        // beyond the top to the same point. Same triangles, wound the other way.
        let twin = corner(r, DVec3::splat(2.0 * T), &edges, false, D - 4.0 * T);
        assert_eq!(triangles(&twin, true), triangles(&m, false));
        // Without the kept order the written edges are read as that convex corner at the
        // top itself (the air's side taken for the material): its layer lies at −t.
        let air = corner(r, DVec3::ZERO, &edges, false, D);
        assert!(
            air.positions
                .iter()
                .any(|p| (*p + DVec3::splat(T)).length() < 1e-9),
            "{:?}",
            air.positions
        );
    }
}

/// A square block [−a, b]² of height `high` whose quadrant [0, b]² is only `low` high: the
/// taller part an L, the lower roof meeting two of its walls at (0, 0, low), whose three
/// edges are all re-entrant.
fn stepped_block(a: f64, b: f64, high: f64, low: f64) -> String {
    type P = (f64, f64, f64);
    let mut tris: Vec<[P; 3]> = Vec::new();
    let fan = |ps: &[P], tris: &mut Vec<[P; 3]>| {
        for i in 1..ps.len() - 1 {
            tris.push([ps[0], ps[i], ps[i + 1]]);
        }
    };
    let (h, l) = (high, low);
    fan(
        &[(-a, -a, 0.), (-a, b, 0.), (b, b, 0.), (b, -a, 0.)],
        &mut tris,
    );
    // the taller roof, an L (a fan from its convex corner (−a, −a))
    fan(
        &[
            (-a, -a, h),
            (b, -a, h),
            (b, 0., h),
            (0., 0., h),
            (0., b, h),
            (-a, b, h),
        ],
        &mut tris,
    );
    fan(&[(0., 0., l), (b, 0., l), (b, b, l), (0., b, l)], &mut tris);
    fan(
        &[(-a, -a, 0.), (b, -a, 0.), (b, -a, h), (-a, -a, h)],
        &mut tris,
    );
    fan(
        &[(-a, b, 0.), (-a, -a, 0.), (-a, -a, h), (-a, b, h)],
        &mut tris,
    );
    // the walls x = b and y = b, each an L (reflex at the lower roof's corner)
    let p = [
        (b, -a, 0.),
        (b, b, 0.),
        (b, b, l),
        (b, 0., l),
        (b, 0., h),
        (b, -a, h),
    ];
    let xb: Vec<[P; 3]> = (1..5).map(|i| [p[0], p[i], p[i + 1]]).collect();
    let swap = |q: P| (q.1, q.0, q.2);
    tris.extend(xb.iter().map(|t| [swap(t[0]), swap(t[2]), swap(t[1])]));
    tris.extend(xb);
    // the taller part's walls above the lower roof
    fan(
        &[(0., 0., l), (0., 0., h), (b, 0., h), (b, 0., l)],
        &mut tris,
    );
    fan(
        &[(0., 0., l), (0., b, l), (0., b, h), (0., 0., h)],
        &mut tris,
    );
    let mut vertices: Vec<P> = Vec::new();
    let mut faces = String::new();
    for t in &tris {
        faces.push('f');
        for q in t {
            let k = vertices.iter().position(|v| v == q).unwrap_or_else(|| {
                vertices.push(*q);
                vertices.len() - 1
            });
            faces.push_str(&format!(" {}", k + 1));
        }
        faces.push('\n');
    }
    let mut obj: String = vertices
        .iter()
        .map(|v| format!("v {} {} {}\n", v.0, v.1, v.2))
        .collect();
    obj.push_str(&faces);
    obj
}

fn config() -> BuildingConfig {
    BuildingConfig::new(ModelRef {
        model: "stepped.obj".into(),
        scale: None,
        tolerance: None,
    })
}

#[test]
fn a_lower_roof_meeting_two_walls_of_a_taller_part_solves_in_the_building() {
    let (a, b, high, low) = (6.0, 6.0, 8.0, 4.0);
    let obj = stepped_block(a, b, high, low);
    let soup = read_obj(obj.as_bytes(), "stepped.obj", Unit::M).unwrap();
    let sk: BuildingSkeleton = extract(&soup, &Default::default()).unwrap();
    assert_eq!(sk.corners.len(), 14);
    let inner = DVec3::new(0.0, 0.0, low);
    let all: Vec<usize> = (0..sk.corners.len())
        .filter(|&k| sk.corners[k].all_reentrant())
        .collect();
    assert_eq!(all.len(), 1, "one corner with every edge re-entrant");
    assert!((sk.corners[all[0]].skeleton.top - inner).length() < 1e-9);
    // With the default details (roof valleys, the inner wall corner) every corner solves
    // and the validator finds nothing wrong with what is built.
    let mut c = config();
    c.assign = default_assignment(&sk);
    let s = solve_building(&sk, &c, "stepped.obj").unwrap();
    assert!(s.corners.iter().all(|o| o.solved), "{:?}", s.corners);
    assert!(s.verdict.failures.is_empty(), "{:?}", s.verdict.failures);
    // With the library's uniform layer on every edge the whole block is one closed
    // 2-manifold, and it is the block's offset: for an orthogonal solid the offset by t
    // (every face plane moved out by t) is its Minkowski sum with the cube [−t, t]³, the
    // union of its boxes grown by t, so every vertex lies at L∞ distance t from the block
    // and the mesh encloses the grown union's volume.
    c.assign = uniform_assignment(&sk, &DetailSource::Library("library:uniform-layer".into()));
    let s = solve_building(&sk, &c, "stepped.obj").unwrap();
    assert!(
        s.corners.iter().all(|o| o.solved) && s.messages.is_empty(),
        "{:?} {:?}",
        s.corners,
        s.messages
    );
    assert!(
        s.verdict.closed_manifold && s.verdict.ok && s.verdict.euler_characteristic == 2,
        "{:?}",
        s.verdict
    );
    let t = 0.2; // library:uniform-layer
    let boxes = [
        ([-a, -a, 0.0], [b, 0.0, high]),
        ([-a, 0.0, 0.0], [0.0, b, high]),
        ([0.0, 0.0, 0.0], [b, b, low]),
    ];
    let linf = |p: DVec3| {
        boxes
            .iter()
            .map(|(lo, hi)| {
                (0..3)
                    .map(|k| (lo[k] - p[k]).max(p[k] - hi[k]).max(0.0))
                    .fold(0.0, f64::max)
            })
            .fold(f64::INFINITY, f64::min)
    };
    for p in &s.mesh.positions {
        assert!(
            (linf(*p) - t).abs() < 1e-9,
            "{p} at {} from the block",
            linf(*p)
        );
    }
    let apex = inner + DVec3::splat(t);
    assert!(s.mesh.positions.iter().any(|p| (*p - apex).length() < 1e-9));
    let volume: f64 = s
        .mesh
        .triangles
        .iter()
        .map(|tri| {
            let v = tri.map(|i| s.mesh.positions[i as usize]);
            v[0].dot(v[1].cross(v[2])) / 6.0
        })
        .sum();
    let grown = (a + b + 2.0 * t).powi(2) * (high + 2.0 * t) - b * b * (high - low);
    assert!((volume - grown).abs() < 1e-6, "volume {volume} vs {grown}");
}

#[test]
fn rotterdams_all_reentrant_corners_solve() {
    // Rotterdam's houses: where a lower roof meets two walls of a taller part, all three
    // edges of the corner are re-entrant. Refused by name before; each now solves.
    use cornerfold::{read_cityjson, ReadOptions};
    let dir = std::env::var("CORNERFOLD_REALDATA")
        .unwrap_or_else(|_| format!("{}/../../../shared/realdata", env!("CARGO_MANIFEST_DIR")));
    let path = format!("{dir}/rotterdam.city.json");
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let model = read_cityjson(&bytes, &path, &ReadOptions::default()).unwrap();
    let (mut all, mut slivers) = (0, 0);
    for o in model
        .objects
        .iter()
        .filter(|o| !o.soup.triangles.is_empty())
    {
        let Ok(b) = extract(&o.soup, &Default::default()) else {
            continue;
        };
        let Ok(s) = solve_building(&b, &config(), &o.id) else {
            continue;
        };
        for c in &s.corners {
            if b.corners[c.corner as usize].all_reentrant() {
                all += 1;
                assert!(c.solved, "{}: corner {}: {:?}", o.id, c.corner, c.message);
            }
            // A corner refused for its order with two edges joining the same two corners
            // is named a sliver (ALGORITHM.md §13, the two "saddles").
            let m = c.message.as_deref().unwrap_or("");
            if m.contains("not in cyclic order") {
                let twin = b.corners[c.corner as usize].twin_edges(&b);
                assert_eq!(
                    twin.is_some(),
                    m.contains("both join the same two corners"),
                    "{m}"
                );
                slivers += twin.is_some() as usize;
            }
        }
    }
    assert_eq!(all, 11);
    // The one sliver refused so was a cap 0.26 mm high, within the weld tolerance: the
    // repair takes it away now (its apex a T-junction), with its two corners.
    assert_eq!(slivers, 0);
}
