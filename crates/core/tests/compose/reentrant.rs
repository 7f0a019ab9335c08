#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Re-entrant edges (docs/ALGORITHM.md, "Re-entrant edges"), checked against the uniform
//! offset: the inner top corner of an L-shaped building (two convex roof edges, one
//! re-entrant vertical edge, the roof's angle at the top 270°) with a uniform layer of
//! thickness t on every edge is the L's surface offset by t. Its three offset planes meet
//! in one point, (5+t, 5+t, 7+t); every other vertex follows from the segment planes at
//! s = d (Def. 7.1) by hand, below.

use cornerfold::{parse_corner_config, solve_config, CornerConfig, ErrorKind};
use glam::{DMat3, DVec3};

const T: f64 = 0.3;
const D: f64 = 2.0;

fn layer(t: f64) -> serde_json::Value {
    serde_json::json!({"format": "cornerfold-detail/1", "name": "layer", "theta_deg": 90,
        "contours": [{"points": [[1.0, t], [-t, t], [-t, -1.0]]}]})
}

/// The L's inner top corner at (5, 5, 7), rotated by `r` about the origin: the building
/// is {x < 5 or y < 5, z < 7}; edges −z (re-entrant), +y and +x (roof edges); written
/// face 1 (the roof, between +y and +x) is reflex.
fn l_corner(r: DMat3, details: serde_json::Value) -> CornerConfig {
    let top = r * DVec3::new(5.0, 5.0, 7.0);
    let edges: Vec<[f64; 3]> = [-DVec3::Z, DVec3::Y, DVec3::X]
        .iter()
        .map(|e| (r * *e).to_array())
        .collect();
    let json = serde_json::json!({"format": "cornerfold-corner/1",
        "skeleton": {"top": top.to_array(), "edges": edges, "reflex_faces": [1]},
        "details": details, "assign": [0, 0, 0], "params": {"d": D}});
    parse_corner_config(json.to_string().as_bytes(), "l.json").unwrap()
}

/// By hand, in the unrotated frame (r2 = √2):
/// - apex: the three offset planes x = 5+t, y = 5+t, z = 7+t;
/// - the wall x = 5 (face between −z and +y, λ = 90°): its segment plane at s = d passes
///   through (5, 5, 7−d) and (5, 5+d, 7) normal to the wall, y − z = d − 2; it meets the
///   re-entrant seam (x = y = 5+t) at z = 7+t−d and the roof seam (x = 5+t, z = 7+t) at
///   y = 5+d+t. The wall y = 5 likewise;
/// - the roof is split by the virtual edge v = (−1, −1, 0)/r2 into two faces of 135°;
///   the half between +y and v has its segment plane through (5, 5+d) and
///   (5−d/r2, 5−d/r2), slope 1+r2 in the plan: it meets the roof seam x = 5+t at
///   y = 5+d+t(1+r2), and the virtual edge's joint line (vertical above v) at
///   (5−d/r2, 5−d/r2, 7+t).
fn hand_vertices() -> Vec<DVec3> {
    let r2 = 2f64.sqrt();
    let (a, top, roof) = (5.0 + T, 7.0 + T - D, 7.0 + T);
    vec![
        DVec3::new(a, a, roof),
        DVec3::new(a, a, top),
        DVec3::new(a, 5.0 + D + T, roof),
        DVec3::new(5.0 + D + T, a, roof),
        DVec3::new(a, 5.0 + D + T * (1.0 + r2), roof),
        DVec3::new(5.0 + D + T * (1.0 + r2), a, roof),
        DVec3::new(5.0 - D / r2, 5.0 - D / r2, roof),
    ]
}

/// Area of a plane polygon given in order (shoelace on two coordinates).
fn shoelace(p: &[(f64, f64)]) -> f64 {
    let n = p.len();
    0.5 * (0..n)
        .map(|i| p[i].0 * p[(i + 1) % n].1 - p[(i + 1) % n].0 * p[i].1)
        .sum::<f64>()
        .abs()
}

fn rotation() -> DMat3 {
    DMat3::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize(), 0.7)
}

#[test]
fn l_inner_corner_with_a_uniform_layer_is_its_offset() {
    for r in [DMat3::IDENTITY, rotation()] {
        let solved = solve_config(&l_corner(r, serde_json::json!([layer(T)])), "l.json").unwrap();
        assert!(solved.report.ok(), "{:#?}", solved.report.failures);
        let mesh = &solved.mesh;
        let back = r.transpose();
        let local: Vec<DVec3> = mesh.positions.iter().map(|p| back * *p).collect();
        let hand = hand_vertices();
        assert_eq!(local.len(), hand.len(), "{local:?}");
        for h in &hand {
            assert!(
                local.iter().any(|p| (*p - *h).length() < 1e-9),
                "missing {h}: {local:?}"
            );
        }
        // every triangle lies in one offset plane and faces out of the building
        let planes = [
            (DVec3::X, 5.0 + T),
            (DVec3::Y, 5.0 + T),
            (DVec3::Z, 7.0 + T),
        ];
        let mut area = [0.0; 3];
        for (k, tri) in mesh.triangles.iter().enumerate() {
            let v: Vec<DVec3> = tri.iter().map(|&i| local[i as usize]).collect();
            let j = planes
                .iter()
                .position(|(n, o)| v.iter().all(|p| (p.dot(*n) - o).abs() < 1e-9))
                .unwrap_or_else(|| panic!("triangle {k} {v:?} off the offset planes"));
            let cross = (v[1] - v[0]).cross(v[2] - v[0]);
            assert!(
                cross.normalize().dot(planes[j].0) > 1.0 - 1e-9,
                "triangle {k} faces inward"
            );
            area[j] += 0.5 * cross.length();
        }
        // walls: right triangles with legs d (seam and top edge); roof: the plan polygon
        // apex → wall top → roof seam → virtual joint → roof seam → wall top
        let [apex, _, wy, wx, sy, sx, v] = hand_vertices()[..] else {
            unreachable!()
        };
        assert!(
            (area[0] - 0.5 * D * D).abs() < 1e-9 && (area[1] - 0.5 * D * D).abs() < 1e-9,
            "{area:?}"
        );
        let roof = shoelace(&[apex, wy, sy, v, sx, wx].map(|p| (p.x, p.y)));
        assert!((area[2] - roof).abs() < 1e-9, "roof {} vs {roof}", area[2]);
        assert_eq!(solved.report.disc.euler_characteristic, 1);
        assert_eq!(solved.report.disc.boundary_loops, 1);
        assert_eq!(solved.report.faithfulness.cap_area_share, 0.0);
        assert_eq!(solved.composition.virtual_edges, vec![2]);
        assert_eq!(mesh.planar_faces().len(), 3);
    }
}

#[test]
fn the_reentrant_edge_has_theta_270_and_its_joints_lean_inward() {
    let c = cornerfold::compose_config(
        &l_corner(DMat3::IDENTITY, serde_json::json!([layer(T)])),
        "l.json",
    )
    .unwrap();
    // split skeleton: −z, +y, v, +x
    let theta: Vec<f64> = c.theta_deg.iter().map(|t| t.round()).collect();
    assert_eq!(theta, vec![270.0, 90.0, 180.0, 90.0]);
    // the wall x = 5 (face 0): its left joint (on the re-entrant edge) lies inside the
    // base line, at x = −a/2 + r2·t (a convex edge's lies outside, at −a/2 − r2·t)
    let f0 = &c.collections[0];
    let a = 2.0 * D * (std::f64::consts::FRAC_PI_4).sin();
    let first = f0.vertices[0];
    assert!(
        (first.x - (-0.5 * a + 2f64.sqrt() * T)).abs() < 1e-12 && (first.y - T).abs() < 1e-12,
        "{first}"
    );
}

#[test]
fn a_reflex_face_needs_its_flag_and_bad_flags_are_named() {
    // Without the flag the same edges are the convex corner of the notch: composed, but
    // with θ = 90° everywhere (a different solid); with a wrong index: a typed error.
    let mut c = l_corner(DMat3::IDENTITY, serde_json::json!([layer(T)]));
    if let cornerfold::SkeletonSpec::Explicit(e) = &mut c.skeleton {
        e.reflex_faces = vec![3];
    }
    let e = solve_config(&c, "l.json").unwrap_err();
    assert_eq!(e.kind(), ErrorKind::BadInput);
    assert!(e.to_string().contains("skeleton.reflex_faces[0]"), "{e}");
}

/// Random inner corners of an L-like building (a re-entrant near-vertical edge, two
/// roof edges around a notch of 40°–150°, the roof reflex) × random library details,
/// mirror flags, T, α and d: every case a validated mesh or a typed error, never a panic.
#[test]
fn random_reflex_corners_solve_or_fail_typed() {
    let mut state: u64 = 0x2545_F491_4F6C_DD1D;
    let mut unit = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    let names = cornerfold::LIBRARY_NAMES;
    let (mut solved, mut typed) = (0, std::collections::BTreeMap::<String, usize>::new());
    let cases = 150;
    for _ in 0..cases {
        let notch = (40.0 + 110.0 * unit()).to_radians();
        let a0 = std::f64::consts::TAU * unit();
        let slope = |u: f64| -0.3 * u;
        let e1 = DVec3::new((a0 + notch).cos(), (a0 + notch).sin(), slope(unit()));
        let e2 = DVec3::new(a0.cos(), a0.sin(), slope(unit()));
        let tilt = 0.3 * unit();
        let mid = a0 + 0.5 * notch;
        let e0 = DVec3::new(tilt * mid.cos(), tilt * mid.sin(), -1.0);
        let pick = |u: f64| {
            format!(
                "library:{}",
                names[((u * names.len() as f64) as usize).min(names.len() - 1)]
            )
        };
        let details: Vec<String> = (0..3).map(|_| pick(unit())).collect();
        let assign: Vec<serde_json::Value> = (0..3)
            .map(|k| serde_json::json!({"detail": k, "mirror": unit() < 0.5}))
            .collect();
        let json = serde_json::json!({"format": "cornerfold-corner/1",
            "skeleton": {"top": [unit(), unit(), unit()], "edges": [e0.to_array(), e1.to_array(), e2.to_array()], "reflex_faces": [1]},
            "details": details, "assign": assign,
            "params": {"T": 0.002 + 0.03 * unit(), "alpha_deg": 5.0 + 30.0 * unit(), "d": if unit() < 0.5 { serde_json::Value::Null } else { serde_json::json!(0.8 + 2.0 * unit()) }}});
        let config = parse_corner_config(json.to_string().as_bytes(), "r.json").unwrap();
        match std::panic::catch_unwind(|| solve_config(&config, "r.json")) {
            Err(_) => panic!("panic on {json}"),
            Ok(Ok(s)) => {
                assert!(
                    s.report.ok() && s.mesh.positions.iter().all(|p| p.is_finite()),
                    "{json}"
                );
                solved += 1;
            }
            Ok(Err(e)) => *typed.entry(format!("{:?}", e.kind())).or_default() += 1,
        }
    }
    eprintln!(
        "random reflex corners: {solved} of {cases} solved and validated; typed errors {typed:?}"
    );
    assert!(solved > 0, "no random reflex corner solved: {typed:?}");
}

/// The sample L-shaped building: its two inner corners — the roof and the floor
/// reflex there — solve in the building with the default details (the inner wall corner on
/// the re-entrant vertical edge), like every other corner, and the building's validator
/// finds nothing wrong with what is built.
#[test]
fn the_l_shapes_inner_corners_solve_in_the_building() {
    use cornerfold::{default_assignment, solve_building, BuildingConfig, ModelRef};
    let path = format!(
        "{}/../../public/models/l-shape.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    let soup =
        cornerfold::read_obj(&std::fs::read(&path).unwrap(), &path, cornerfold::Unit::M).unwrap();
    let b = cornerfold::extract(&soup, &Default::default()).unwrap();
    let inner: Vec<usize> = (0..b.corners.len())
        .filter(|&k| b.corners[k].re_entrant)
        .collect();
    assert_eq!(inner.len(), 2);
    for &k in &inner {
        assert_eq!(
            b.corners[k].reflex_faces(&b).len(),
            1,
            "corner {k}: one reflex face (roof or floor)"
        );
    }
    let mut c = BuildingConfig::new(ModelRef {
        model: "l-shape.obj".into(),
        scale: None,
        tolerance: None,
    });
    c.assign = default_assignment(&b);
    let reentrant: Vec<_> = c
        .assign
        .iter()
        .filter(|a| !b.edges[a.edge as usize].convex)
        .collect();
    assert!(!reentrant.is_empty() && reentrant.iter().all(|a| matches!(&a.detail, Some(cornerfold::DetailSource::Library(n)) if n == "library:inner-wall-corner")));
    let s = solve_building(&b, &c, "l-shape.obj").unwrap();
    for &k in &inner {
        let o = &s.corners[k];
        assert!(o.solved, "{o:?}");
    }
    assert!(s.verdict.failures.is_empty(), "{:?}", s.verdict.failures);
    // With a ground layer instead of the plinth (as the box, pentagon and hipped house in
    // building_models.rs) the whole L is one closed 2-manifold: χ = 2, no boundary.
    for a in c.assign.iter_mut() {
        if matches!(&a.detail, Some(cornerfold::DetailSource::Library(n)) if n == "library:plinth")
        {
            a.detail = Some(cornerfold::DetailSource::Library(
                "library:uniform-layer".into(),
            ));
        }
    }
    let s = solve_building(&b, &c, "l-shape.obj").unwrap();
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
}
