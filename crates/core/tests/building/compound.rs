//! Corners joined by an edge shorter than both ask (docs/ALGORITHM.md, "Compound
//! corners"): how each face of the edge reads, checked against the faces' geometry; the
//! compound solved by a per-edge d where its composition fits (a façade step, a narrow
//! part of 1.5 m), and refused by name where the derivation says no per-edge d can fit (a
//! part narrower than its two wall corners' details).

use cornerfold::{
    building_corner_config, classify_compound, corner_demand, default_assignment, extract,
    is_narrow_part, library_detail, plan_building, read_obj, solve_building, BuildingConfig,
    BuildingSkeleton, BuildingSolved, DetailSource, EdgeAssign, ErrorKind, ExtractOptions,
    FaceReading, ModelRef, SkeletonSpec, Unit,
};

fn model(name: &str, unit: Unit) -> BuildingSkeleton {
    let path = format!("{}/../../public/models/{name}", env!("CARGO_MANIFEST_DIR"));
    let bytes = std::fs::read(&path).unwrap();
    let soup = read_obj(&bytes, &path, unit).unwrap();
    extract(&soup, &ExtractOptions::default()).unwrap()
}

fn config() -> BuildingConfig {
    BuildingConfig::new(ModelRef {
        model: "m.obj".into(),
        scale: None,
        tolerance: None,
    })
}

/// The configuration that keeps every edge's detail by edge type (the default before an
/// edge too short for its detail is given the plain layer): each written as the user's.
fn keeping_the_details(b: &BuildingSkeleton) -> BuildingConfig {
    let mut c = config();
    c.overrides = default_assignment(b)
        .into_iter()
        .map(|a| EdgeAssign { reason: None, ..a })
        .collect();
    c
}

#[test]
fn a_box_edge_vanishes_at_half_its_length_in_both_faces() {
    // Every face of a box is a rectangle: moving its edges inwards by h, an edge between
    // two 90° corners shortens by 2h (cot 45° = 1 at each end) and vanishes at h = |e|/2.
    let b = model("box.obj", Unit::Cm);
    for (k, e) in b.edges.iter().enumerate() {
        let [Some(a), Some(o)] = e.corners else {
            panic!("a box edge has two corners")
        };
        let class = classify_compound(&b, k as u32, a, o);
        assert_eq!(class.faces.len(), 2);
        for (_, r) in &class.faces {
            let FaceReading::Event { depth } = r else {
                panic!("edge {k}: {r:?}")
            };
            assert!((depth - 0.5 * e.length).abs() <= 1e-9, "edge {k}: {depth}");
        }
    }
    // By default its edges, too short for their details at any per-edge d, take the plain
    // layer thinned to what they hold, one thickness around (ALGORITHM.md §13, "An edge too
    // short for its own detail"), and the box is built whole.
    let s = solve_building(&b, &config(), "box-cm.obj").unwrap();
    assert!(s.corners.iter().all(|c| c.solved), "{:?}", s.corners);
    assert!(
        s.assign.iter().any(|a| is_narrow_part(a)
            && a.reason
                .as_deref()
                .is_some_and(|r| r.contains(" thinned to "))),
        "{:?}",
        s.assign
    );
    assert_whole(&s);
    // With the library's details kept by the user, the building names each corner as a
    // compound corner, not implemented.
    let s = solve_building(&b, &keeping_the_details(&b), "box-cm.obj").unwrap();
    for o in &s.corners {
        assert_eq!(o.kind, Some(ErrorKind::NotImplemented), "{:?}", o.message);
        let m = o.message.as_deref().unwrap();
        assert!(
            m.contains("one construction problem, a compound corner (in face")
                && m.contains("m deep (both corners turn the same way)"),
            "{m}"
        );
    }
}

#[test]
fn the_l_shapes_floor_steps_at_its_inner_corner() {
    // The floor of the L (an L-shaped polygon): its edge from the inner (re-entrant)
    // corner to a convex one has one corner of 270° and one of 90° in the floor: a step;
    // in the wall above it both corners are 90°.
    let b = model("l-shape.obj", Unit::Cm);
    let mut steps = 0;
    for (k, e) in b.edges.iter().enumerate() {
        let [Some(a), Some(o)] = e.corners else {
            continue;
        };
        let ends = [&b.corners[a as usize], &b.corners[o as usize]];
        let class = classify_compound(&b, k as u32, a, o);
        let horizontal = (e.end - e.start).normalize().z.abs() < 0.5;
        if horizontal && ends.iter().filter(|c| c.re_entrant).count() == 1 {
            let readings: Vec<_> = class.faces.iter().map(|(_, r)| *r).collect();
            assert!(
                readings.contains(&FaceReading::Step),
                "edge {k}: {readings:?}"
            );
            assert!(
                readings
                    .iter()
                    .any(|r| matches!(r, FaceReading::Event { depth } if (depth - 0.5 * e.length).abs() <= 1e-6)),
                "edge {k}: {readings:?}"
            );
            steps += 1;
        }
    }
    // the inner vertical edge's two corners (floor and roof) have two such edges each
    assert_eq!(steps, 4);
}

/// A prism of height `h` over a footprint polygon (counter-clockwise seen from above), as
/// OBJ text: floor, roof, one wall per footprint edge.
fn prism(footprint: &[(f64, f64)], h: f64) -> String {
    let n = footprint.len();
    let mut s = String::new();
    for z in [0.0, h] {
        for (x, y) in footprint {
            s.push_str(&format!("v {x} {y} {z}\n"));
        }
    }
    // the floor seen from below (clockwise from above), the roof counter-clockwise
    s.push('f');
    for k in (0..n).rev() {
        s.push_str(&format!(" {}", k + 1));
    }
    s.push_str("\nf");
    for k in 0..n {
        s.push_str(&format!(" {}", n + k + 1));
    }
    s.push('\n');
    for k in 0..n {
        let j = (k + 1) % n;
        s.push_str(&format!(
            "f {} {} {} {}\n",
            k + 1,
            j + 1,
            n + j + 1,
            n + k + 1
        ));
    }
    s
}

fn solve_prism(footprint: &[(f64, f64)], h: f64, name: &str) -> (BuildingSkeleton, BuildingSolved) {
    let soup = read_obj(prism(footprint, h).as_bytes(), name, Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let s = solve_building(&b, &config(), name).unwrap();
    (b, s)
}

/// The edges the default gave the plain layer as a narrow part, in edge order.
fn narrow_parts(s: &BuildingSolved) -> Vec<u32> {
    s.assign
        .iter()
        .filter(|a| is_narrow_part(a))
        .map(|a| a.edge)
        .collect()
}

/// The edges whose two corners ask more of them than their length (need + reach each,
/// measured on the corners' compositions): where one d per corner cannot serve.
fn compound_edges(b: &BuildingSkeleton) -> Vec<u32> {
    let c = config();
    let assign = default_assignment(b);
    let ask = |ci: u32, e: u32| {
        let (demand, _, edges) = corner_demand(b, &c, &assign, ci).unwrap();
        let i = edges.iter().position(|&x| x == e).unwrap();
        demand.need + demand.reach[i]
    };
    (0..b.edges.len() as u32)
        .filter(|&e| {
            let edge = &b.edges[e as usize];
            let [Some(a), Some(o)] = edge.corners else {
                return false;
            };
            ask(a, e) + ask(o, e) > edge.length
        })
        .collect()
}

/// Every corner solved, every edge swept and face built, one closed 2-manifold the
/// validator accepts.
fn assert_whole(s: &BuildingSolved) {
    assert!(
        s.corners.iter().all(|c| c.solved),
        "{:?}",
        s.corners
            .iter()
            .filter_map(|c| c.message.clone())
            .collect::<Vec<_>>()
    );
    assert!(s.messages.is_empty(), "{:?}", s.messages);
    assert!(s.verdict.failures.is_empty(), "{:?}", s.verdict.failures);
    assert!(s.verdict.closed_manifold && s.verdict.ok);
    assert_eq!(
        (s.verdict.euler_characteristic, s.verdict.components),
        (2, 1)
    );
}

/// Every vertex of the mesh lies within `rho` of the model's box (the details' proper
/// parts reach no farther from their edges; the free ends are joined or clipped).
fn within_box(s: &BuildingSolved, lo: [f64; 3], hi: [f64; 3], rho: f64) {
    for p in &s.mesh.positions {
        for k in 0..3 {
            assert!(
                p[k] >= lo[k] - rho && p[k] <= hi[k] + rho,
                "vertex {p:?} beyond the box by more than {rho}"
            );
        }
    }
}

/// The farthest proper point (every contour point but the free ends' outer points) of the
/// library details the default assignment gives these prisms.
fn rho() -> f64 {
    [
        "plinth",
        "parapet",
        "insulated-wall-corner",
        "inner-wall-corner",
    ]
    .iter()
    .flat_map(|name| library_detail(name).unwrap().contours)
    .flat_map(|c| {
        let n = c.points.len();
        c.points[1..n - 1].to_vec()
    })
    .map(|p| p.length())
    .fold(0.0, f64::max)
}

/// Per compound corner on edge `e`: d on `e` (d × its factor in the corner configuration).
fn d_on(b: &BuildingSkeleton, ci: u32, e: u32) -> f64 {
    let plan = plan_building(b, &config(), "m.obj").unwrap();
    let cfg = building_corner_config(b, &config(), &plan, ci).unwrap();
    let SkeletonSpec::Explicit(x) = &cfg.skeleton else {
        panic!("explicit skeleton")
    };
    let k = b.corners[ci as usize]
        .edges
        .iter()
        .position(|&w| w == e)
        .unwrap();
    assert_eq!(x.scales.len(), x.edges.len(), "corner {ci}: per-edge d");
    cfg.params.d.unwrap() * x.scales[k]
}

/// Each corner of each short edge takes its own d on it, and together they stay within it.
fn shared_within(b: &BuildingSkeleton, short: &[u32]) {
    for &e in short {
        let edge = &b.edges[e as usize];
        let [Some(a), Some(o)] = edge.corners else {
            unreachable!()
        };
        let (da, db) = (d_on(b, a, e), d_on(b, o, e));
        assert!(
            da > 0.0 && db > 0.0 && da + db <= edge.length,
            "edge {e}: {da} + {db}"
        );
    }
}

#[test]
fn a_facade_step_is_solved_by_a_per_edge_d_and_closes() {
    // Rotterdam's commonest compound: the façade steps back by 1.5 m at x = 4 (an inner
    // wall corner at (4, 0), an outer one at (4, −1.5)). Its plinth and parapet edges along
    // the step are shorter than their two corners ask at one d each (the plinth's 0.52 m up
    // the wall and the wall corner's 0.3 m into it need d ≈ 0.83 m on every edge of a
    // ground corner); in the step's wall both corners are 90° (an event at 0.75 m), in the
    // ground and the roof one is 90° and one 270° (a step).
    let footprint = [
        (0.0, 6.0),
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, -1.5),
        (8.0, -1.5),
        (8.0, 6.0),
    ];
    let (b, s) = solve_prism(&footprint, 3.0, "step.obj");
    let short = compound_edges(&b);
    assert_eq!(
        short.len(),
        2,
        "the step's plinth and parapet edges: {short:?}"
    );
    for &e in &short {
        let edge = &b.edges[e as usize];
        assert!((edge.length - 1.5).abs() < 1e-9);
        let class = classify_compound(&b, e, edge.corners[0].unwrap(), edge.corners[1].unwrap());
        let readings: Vec<_> = class.faces.iter().map(|(_, r)| *r).collect();
        assert!(readings.contains(&FaceReading::Step), "{readings:?}");
        assert!(
            readings
                .iter()
                .any(|r| matches!(r, FaceReading::Event { depth } if (depth - 0.75).abs() < 1e-9)),
            "{readings:?}"
        );
    }
    // each corner takes its own d on the short edge; together they stay within it
    shared_within(&b, &short);
    assert_whole(&s);
    within_box(&s, [0.0, -1.5, 0.0], [8.0, 6.0, 3.0], rho());
}

#[test]
fn a_narrow_part_solves_where_its_face_holds_both_wall_corners_and_takes_the_plain_layer_where_not()
{
    // A part 1.5 m wide: its plinth and parapet edges across the narrow walls are shorter
    // than their corners ask (about 0.95 m each), but a narrow wall holds both wall
    // corners' details (0.3 m each into it) with room: per face, the proper parts of its
    // two details stay apart iff w_i/d_j + w_j/d_i ≤ sin λ, so the short edge's d need only
    // exceed w_wall-corner / (1 − w_plinth / d_wall).
    let (b, s) = solve_prism(
        &[(0.0, 0.0), (1.5, 0.0), (1.5, 6.0), (0.0, 6.0)],
        3.0,
        "n15.obj",
    );
    assert_eq!(compound_edges(&b).len(), 4);
    // wide enough for both wall corners' boards: the default keeps them
    assert!(!s.assign.iter().any(is_narrow_part), "{:?}", s.assign);
    assert_whole(&s);
    within_box(&s, [0.0, 0.0, 0.0], [1.5, 6.0, 3.0], rho());

    // 0.5 m wide (the Hague's tiny building parts): the condition asks d > w / sin λ on the
    // short edge at both its ends, w the wall corner's reach into the narrow wall (its
    // board, 0.3 m), so 2·w > |e| leaves no per-edge d: the two corners' boards overlap
    // across the whole wall — a face narrower than its edges' details.
    let wall = library_detail("insulated-wall-corner").unwrap();
    let n = wall.contours[0].points.len();
    let w = wall.contours[0].points[1..n - 1]
        .iter()
        .map(|p| p.x)
        .fold(0.0, f64::max);
    assert!(2.0 * w > 0.5, "the board is {w} m");
    let narrow = [(0.0, 0.0), (0.5, 0.0), (0.5, 6.0), (0.0, 6.0)];
    // The default gives the four vertical edges the plain layer, each named as a narrow
    // part (docs/ALGORITHM.md §13, "A narrow part"), and the part is built whole.
    let (b, s) = solve_prism(&narrow, 3.0, "n05.obj");
    let vertical: Vec<u32> = (0..b.edges.len() as u32)
        .filter(|&e| {
            let edge = &b.edges[e as usize];
            (edge.end - edge.start).normalize().z.abs() > 0.99
        })
        .collect();
    assert_eq!(vertical.len(), 4);
    assert_eq!(narrow_parts(&s), vertical, "{:?}", s.assign);
    for &e in &vertical {
        let a = &s.assign[e as usize];
        assert_eq!(
            a.detail,
            Some(DetailSource::Library("library:uniform-layer".into()))
        );
        let why = a.reason.as_deref().unwrap();
        assert!(
            why.contains("insulated-wall-corner → uniform-layer")
                && why.contains("0.500 m across edge"),
            "{why}"
        );
    }
    assert_whole(&s);
    within_box(&s, [0.0, 0.0, 0.0], [0.5, 6.0, 3.0], rho());

    // The designer's own choice stands: with the insulated wall corner kept on those
    // edges by overrides, every corner is refused by name, as the derivation says.
    let mut keep = config();
    keep.overrides = vertical
        .iter()
        .map(|&e| EdgeAssign {
            edge: e,
            detail: Some(DetailSource::Library(
                "library:insulated-wall-corner".into(),
            )),
            axis1_face: s.assign[e as usize].axis1_face,
            reason: None,
        })
        .collect();
    let s = solve_building(&b, &keep, "n05.obj").unwrap();
    assert!(!s.assign.iter().any(is_narrow_part));
    for c in &s.corners {
        assert_eq!(c.kind, Some(ErrorKind::NotImplemented), "{:?}", c.message);
        let m = c.message.as_deref().unwrap();
        assert!(
            m.contains("a compound corner (in face")
                && m.contains("a per-edge d (")
                && m.contains("does not compose with every detail's section whole"),
            "{m}"
        );
        // and says which limit it meets: the wall too narrow for its details even with
        // the whole edge, or the two corners' least shares beyond it
        assert!(
            m.contains("even with the whole of edge") || least_shares(m).is_some(),
            "{m}"
        );
    }
}

#[test]
fn a_part_as_wide_as_its_two_wall_corner_bands_is_narrow_by_their_corners_t() {
    // 0.61 m wide: the two wall corners' bands (0.30 m each into the narrow wall) fit side
    // by side, but not with each corner's d at least its need, band + T: the narrow part's
    // test counts the 2T, the vertical edges take the plain layer and the part closes.
    let (b, s) = solve_prism(
        &[(0.0, 0.0), (0.61, 0.0), (0.61, 6.0), (0.0, 6.0)],
        3.0,
        "n061.obj",
    );
    let narrowed = narrow_parts(&s);
    assert_eq!(narrowed.len(), 4, "{:?}", s.assign);
    for &e in &narrowed {
        let edge = &b.edges[e as usize];
        assert!(
            (edge.end - edge.start).normalize().z.abs() > 0.99,
            "edge {e}"
        );
        let why = s.assign[e as usize].reason.as_deref().unwrap();
        assert!(why.contains("(0.620 m;"), "{why}");
    }
    assert_whole(&s);
    within_box(&s, [0.0, 0.0, 0.0], [0.61, 6.0, 3.0], rho());
}

/// The façade of `solve_prism`'s step footprint, stepping back by `depth` at x = 4.
fn step_footprint(depth: f64) -> [(f64, f64); 6] {
    [
        (0.0, 6.0),
        (0.0, 0.0),
        (4.0, 0.0),
        (4.0, -depth),
        (8.0, -depth),
        (8.0, 6.0),
    ]
}

/// The corners at the ends of the edges along the step (the plinth's and the parapet's
/// edges between the step's two vertical corners).
fn step_corners(b: &BuildingSkeleton, short: &[u32]) -> Vec<u32> {
    let mut corners: Vec<u32> = short
        .iter()
        .flat_map(|&e| b.edges[e as usize].corners.iter().flatten().copied())
        .collect();
    corners.sort_unstable();
    corners.dedup();
    corners
}

#[test]
fn a_step_a_few_centimetres_deep_takes_thin_layers_and_closes_and_with_the_designers_details_is_refused(
) {
    // The façade steps back by 5 cm. The step's own wall W is a strip 5 cm wide between two
    // parallel vertical corners, for the whole height of the wall; the outer corner's band
    // reaches w = 0.30 m into W (read from the library detail), the inner corner's offset
    // vertex 0.18 m. The two verticals' sections cross along their whole length, which no
    // corner construction changes (§7–§8 contract inside a corner's segments only): with
    // the library's details kept by the user, the corners at the ends of the step's plinth
    // and parapet edges are refused by name, as a face narrower than its edges' details;
    // every other corner solves. By default the step's edges take the plain layer thinned
    // to what 5 cm hold (ALGORITHM.md §13, "An edge too short for its own detail") and every
    // corner solves; the walls beside the step then meet the layers' free ends at four
    // heights (the thinned layer, the plinth, the wall corner, the parapet) with a step at
    // every corner, and are built as a field with a chain of bands stepping between those
    // heights (ALGORITHM.md §13, "A chain through several heights"): the building closes.
    let depth = 0.05;
    let wall = library_detail("insulated-wall-corner").unwrap();
    let n = wall.contours[0].points.len();
    let band = wall.contours[0].points[1..n - 1]
        .iter()
        .map(|p| p.x)
        .fold(0.0, f64::max);
    assert!(band > depth, "the band is {band} m");
    let (b, s) = solve_prism(&step_footprint(depth), 3.0, "step5cm.obj");
    assert_whole(&s);
    within_box(&s, [0.0, -depth, 0.0], [8.0, 6.0, 3.0], rho());
    let s = solve_building(&b, &keeping_the_details(&b), "step5cm.obj").unwrap();
    let short = compound_edges(&b);
    assert_eq!(
        short.len(),
        2,
        "the step's plinth and parapet edges: {short:?}"
    );
    let at_step = step_corners(&b, &short);
    assert_eq!(at_step.len(), 4);
    for c in &s.corners {
        if !at_step.contains(&c.corner) {
            assert!(c.solved, "corner {}: {:?}", c.corner, c.message);
            continue;
        }
        assert_eq!(c.kind, Some(ErrorKind::NotImplemented), "{:?}", c.message);
        let m = c.message.as_deref().unwrap();
        assert!(
            m.contains("is a step (one corner convex, one re-entrant in the face)")
                && m.contains("vanishes at the edge event 0.0250 m deep")
                && m.contains(
                    "does not compose with every section whole even with the whole of edge"
                ),
            "corner {}: {m}",
            c.corner
        );
    }
}

/// The least shares a refusal names: (this corner's, the other's, the edge's length).
fn least_shares(m: &str) -> Option<(f64, f64, f64)> {
    let (_, rest) = m.split_once("at a per-edge d this corner takes at least ")?;
    let num = |s: &str| s.split(' ').next()?.parse::<f64>().ok();
    let a = num(rest)?;
    let (_, rest) = rest.split_once(" at least ")?;
    let b = num(rest)?;
    let (_, rest) = rest.split_once("together more than its ")?;
    Some((a, b, num(rest)?))
}

#[test]
fn a_step_one_metre_deep_with_its_details_kept_is_refused_by_the_least_shares_of_its_corners() {
    // 1 m deep the step's wall holds both vertical corners' sections (0.30 + 0.18 m), but
    // the corners of the step's edges do not fit with the edge shared by their asks. What
    // each needs of the edge at a per-edge d (the least d at which its composition keeps
    // every section whole, and its pieces' reach beyond it) is measured and named: at the
    // top, the parapet corners' least shares together exceed the metre. Each figure is a
    // share of the edge (0 < m ≤ |e|, the bisection runs up to the whole edge) and the two
    // corners of an edge name the same pair. (With the details the default assigns, the
    // step's verticals take the plain layer instead: the next test.)
    let (b, _) = solve_prism(&step_footprint(1.0), 3.0, "step1m.obj");
    let s = solve_building(&b, &keeping_the_details(&b), "step1m.obj").unwrap();
    let short = compound_edges(&b);
    assert_eq!(short.len(), 2);
    let mut named = 0;
    for c in s.corners.iter().filter(|c| !c.solved) {
        let m = c.message.as_deref().unwrap();
        assert_eq!(c.kind, Some(ErrorKind::NotImplemented), "{m}");
        let Some((a, o, length)) = least_shares(m) else {
            continue;
        };
        assert!((length - 1.0).abs() < 1e-4, "{m}");
        assert!(
            a > 0.0 && o > 0.0 && a <= length && o <= length && a + o > length,
            "{m}"
        );
        named += 1;
    }
    assert!(named >= 2, "{:?}", s.corners);
}

#[test]
fn a_step_half_a_metre_to_a_metre_deep_gives_its_verticals_the_plain_layer_and_closes() {
    // 0.5, 0.7 and 1 m deep: the step's wall holds each vertical corner's band alone, but
    // the corners of the step's parapet (or plinth) edge need of it what the two bands take
    // beside them and what the parapet reaches beyond d, and their least shares exceed the
    // edge (the test above). By default the two verticals beside that edge take the plain
    // layer, each named (ALGORITHM.md §13, "Bands beside a short edge"), and every corner
    // solves: the building closes (9, 11 and 10 of 12 corners before).
    for depth in [0.5, 0.7, 1.0] {
        let name = format!("step{depth}.obj");
        let (b, s) = solve_prism(&step_footprint(depth), 3.0, &name);
        assert_whole(&s);
        within_box(&s, [0.0, -depth, 0.0], [8.0, 6.0, 3.0], rho());
        let verticals: Vec<u32> = narrow_parts(&s)
            .into_iter()
            .filter(|&e| {
                let edge = &b.edges[e as usize];
                (edge.end - edge.start).normalize().z.abs() > 0.99
            })
            .collect();
        assert_eq!(verticals.len(), 2, "{name}: {:?}", s.assign);
        for e in verticals {
            let edge = &b.edges[e as usize];
            assert!(
                (edge.start.x - 4.0).abs() < 1e-9,
                "{name}: edge {e} is not at the step"
            );
            let why = s.assign[e as usize].reason.as_deref().unwrap();
            assert!(
                why.contains("wall-corner → uniform-layer")
                    && why.contains("Bands beside a short edge"),
                "{name}: {why}"
            );
        }
    }
}

#[test]
fn a_step_where_the_asks_split_fails_is_split_by_need_and_closes() {
    // 1.2 m deep: the step's parapet edge is shorter than its two corners ask (0.835 m
    // and 0.814 m), and shared by those asks the inner corner's part of it is too little
    // for its composition to keep every section whole. What each needs at a per-edge d
    // (its least share) fits within the edge together, so the edge is split by need: each
    // corner its least share and the rest by the asks (ALGORITHM.md §13, "The split by
    // need"). Every corner solves and the building closes; each short edge's two d stay
    // within it. (Shared by the asks alone, one corner of the step was refused.)
    let (b, s) = solve_prism(&step_footprint(1.2), 3.0, "step1_2m.obj");
    let short = compound_edges(&b);
    assert_eq!(short.len(), 2, "{short:?}");
    assert_whole(&s);
    within_box(&s, [0.0, -1.2, 0.0], [8.0, 6.0, 3.0], rho());
    shared_within(&b, &short);
}
