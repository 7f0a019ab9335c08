//! The d a corner needs, measured on its composition (docs/ALGORITHM.md, "Real
//! buildings", "d per corner"): at the measured need every face's join keeps both
//! details' sections whole and no edge's section lies in another's sweep, and a little
//! below it one of the two fails; at the box's ground corner it is what the plinth and
//! the wall corner take of the wall.

use cornerfold::{
    compose_config_fit, corner_demand, corner_fits, default_assignment, extract, read_obj,
    BuildingConfig, BuildingSkeleton, CornerConfig, ExtractOptions, JoinRule, ModelRef, Unit,
};

fn model(name: &str) -> BuildingSkeleton {
    let path = format!("{}/../../public/models/{name}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    let soup = read_obj(&bytes, &path, Unit::M).unwrap();
    extract(&soup, &ExtractOptions::default()).unwrap()
}

/// The faces whose join cut a detail at d (None: the composition itself fails).
fn cut_at(config: &CornerConfig, d: f64) -> Option<Vec<u32>> {
    let mut c = config.clone();
    c.params.d = Some(d);
    compose_config_fit(&c, "c.json").ok().map(|(_, cut)| cut)
}

#[test]
fn the_measured_need_is_the_smallest_d_whose_sections_stay_whole() {
    for name in ["box.obj", "hipped.obj", "l-shape.obj"] {
        let b = model(name);
        let config = BuildingConfig::new(ModelRef {
            model: name.into(),
            scale: None,
            tolerance: None,
        });
        let assign = default_assignment(&b);
        let mut checked = 0;
        for ci in 0..b.corners.len() as u32 {
            let Ok((demand, corner, _)) = corner_demand(&b, &config, &assign, ci) else {
                continue;
            };
            let t = corner.params.t;
            assert_eq!(corner.params.join, JoinRule::WholeSections);
            assert_eq!(
                cut_at(&corner, demand.need),
                Some(vec![]),
                "{name} corner {ci}"
            );
            if demand.need > t {
                // 1 % below (the bisection's step is 1/1024 of the bracket, ≤ 2 mm here)
                let below = demand.need * 0.99 - 0.002;
                assert!(
                    !corner_fits(&corner, below),
                    "{name} corner {ci}: d = {below} fits already"
                );
                // At the need the corner fits; below it either a section is cut or (the
                // L's inner corners, whose parapets overhang the notch) a section lies in
                // the other edge's sweep.
                assert!(corner_fits(&corner, demand.need), "{name} corner {ci}");
            }
            checked += 1;
        }
        assert!(checked >= 4, "{name}: {checked} corners checked");
    }
}

#[test]
fn the_box_ground_corner_needs_what_its_plinth_and_wall_corner_take_of_the_wall() {
    // In each wall face (λ = 90°) at the ground corner, the plinth's proper part reaches
    // 0.52 m up the wall from the ground edge, the wall corner's 0.30 m along the wall from
    // the vertical edge; projected onto the segment plane they take 0.52/cos 45° and
    // 0.30/cos 45° of the base line 2·d·sin 45° from its two ends, and the step between
    // their free ends (heights 0.12 and 0.18 m) needs T of free end on either side:
    // d·√2 ≥ 0.82·√2 + 2T, d ≥ 0.82 + √2·T. (The per-face bound counted the wall
    // corner's inner contour, 0.51 m, and asked 1.04 m.)
    let b = model("box.obj");
    let config = BuildingConfig::new(ModelRef {
        model: "box.obj".into(),
        scale: None,
        tolerance: None,
    });
    let assign = default_assignment(&b);
    let low = b
        .corners
        .iter()
        .map(|c| c.skeleton.top.z)
        .fold(f64::INFINITY, f64::min);
    let mut seen = 0;
    for ci in 0..b.corners.len() as u32 {
        if b.corners[ci as usize].skeleton.top.z > low + 1e-9 {
            continue;
        }
        let (demand, corner, _) = corner_demand(&b, &config, &assign, ci).unwrap();
        let expected = 0.82 + std::f64::consts::SQRT_2 * corner.params.t;
        assert!(
            (demand.need - expected).abs() <= 0.003,
            "corner {ci}: need {} m, expected {expected} m",
            demand.need
        );
        // Fig. 6.7's plain order puts the step at the wall corner's free end's tip, 1 m
        // along the wall, and cuts the plinth there at this d
        let mut plain = corner.clone();
        plain.params.join = JoinRule::FirstValid;
        assert!(
            cut_at(&plain, demand.need).is_some_and(|cut| !cut.is_empty()),
            "corner {ci}"
        );
        seen += 1;
    }
    assert_eq!(seen, 4);
}

#[test]
fn the_measured_reach_is_how_far_the_solved_pieces_reach_along_each_edge() {
    // The reach is measured on the collections at s = d; the corner solution, contracted
    // inwards from there, must reach exactly as far along each edge and never farther.
    for name in ["box.obj", "hipped.obj"] {
        let b = model(name);
        let config = BuildingConfig::new(ModelRef {
            model: name.into(),
            scale: None,
            tolerance: None,
        });
        let assign = default_assignment(&b);
        let mut checked = 0;
        for ci in 0..b.corners.len() as u32 {
            let Ok((demand, corner, _)) = corner_demand(&b, &config, &assign, ci) else {
                continue;
            };
            let Ok((solve, _, _, d)) = cornerfold::corner_config(&b, &config, &assign, ci, "c")
            else {
                continue;
            };
            assert_eq!(solve.params.join, corner.params.join);
            let Ok(solved) = cornerfold::solve_config(&solve, "c.json") else {
                continue;
            };
            let k = &solved.composition.skeleton;
            for (i, &reach) in demand.reach.iter().enumerate() {
                let e = k.edges[i].normalize();
                let far = solved
                    .mesh
                    .positions
                    .iter()
                    .map(|p| (*p - k.top).dot(e) - d)
                    .fold(0.0, f64::max);
                assert!(
                    (far - reach).abs() <= 1e-6,
                    "{name} corner {ci} edge {i}: the pieces reach {far} beyond d, measured {reach}"
                );
            }
            checked += 1;
        }
        assert!(checked >= 4, "{name}: {checked}");
    }
}
