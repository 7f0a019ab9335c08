//! Progress guard on real buildings: the two public city models of `../shared/realdata/`
//! (cjio's test data, The Hague's LOD2 solids and Rotterdam's LOD2 houses), every city
//! object with geometry read by the CityJSON reader, its skeleton extracted and built with
//! the default details. The figures asserted are the ones reached (docs/ALGORITHM.md,
//! "The building", "Real buildings"): the test fails when they regress. The targets (The
//! Hague 9 of 9 closed, Rotterdam ≥ 14 of 16 built, ≥ 98 % of the corners solved) are
//! asserted once they are met; until then they are printed next to the figures.

use cornerfold::{
    object_skeleton, read_cityjson, solve_building, BuildingConfig, ExtractOptions, Failure,
    ModelRef, ReadOptions,
};

struct Figures {
    objects: usize,
    built: usize,
    closed: usize,
    corners: usize,
    solved: usize,
    /// Edges and faces not built (the building's messages), over every object solved.
    unbuilt: usize,
    /// Objects the validator refuses by something other than self-intersection (edges
    /// used thrice, misoriented edges, non-manifold vertices, degenerate or duplicate
    /// triangles: the mesh's own topology, where the open boundary's cuts tore it).
    torn: usize,
    /// Objects the validator refuses (any failure).
    refused: usize,
    /// Face interiors built faceted, as the model warps them.
    faceted: usize,
}

fn measure(name: &str) -> Figures {
    let dir = std::env::var("CORNERFOLD_REALDATA")
        .unwrap_or_else(|_| format!("{}/../../../shared/realdata", env!("CARGO_MANIFEST_DIR")));
    let path = format!("{dir}/{name}");
    let bytes = std::fs::read(&path).unwrap_or_else(|e| {
        panic!("{path}: {e} (set CORNERFOLD_REALDATA to the folder of the real city models)")
    });
    let model = read_cityjson(&bytes, &path, &ReadOptions::default()).unwrap();
    let mut f = Figures {
        objects: 0,
        built: 0,
        closed: 0,
        corners: 0,
        solved: 0,
        unbuilt: 0,
        torn: 0,
        refused: 0,
        faceted: 0,
    };
    for o in model
        .objects
        .iter()
        .filter(|o| !o.soup.triangles.is_empty())
    {
        f.objects += 1;
        let place = format!("{name}#{}", o.id);
        let Ok(b) = object_skeleton(o, &ExtractOptions::default()) else {
            continue;
        };
        let config = BuildingConfig::new(ModelRef {
            model: place.clone(),
            scale: None,
            tolerance: None,
        });
        let Ok(s) = solve_building(&b, &config, &place) else {
            continue;
        };
        // A refused corner's message names its place once (the pipeline's errors carry
        // it already; the building adds it only to its own).
        for c in s.corners.iter().filter(|c| !c.solved) {
            let m = c.message.as_deref().unwrap_or("");
            assert_eq!(m.matches(place.as_str()).count(), 1, "{m}");
        }
        f.corners += s.corners.len();
        f.solved += s.corners.iter().filter(|c| c.solved).count();
        f.unbuilt += s.messages.len();
        // A faceted face follows the model's own warp, never more (ALGORITHM.md §13, "A
        // warped face"); the face is the model's planar one.
        for w in &s.faceted {
            let face = &b.faces[w.face as usize];
            assert!(
                face.planar && w.unevenness == face.unevenness,
                "{place}: {w:?}"
            );
            // the builder's bound: the warp and ten weld tolerances of the building
            let slack = 10.0 * cornerfold::weld_tolerance(b.size);
            assert!(
                w.unevenness > slack && w.off_plane <= w.unevenness + slack,
                "{place}: {w:?}"
            );
        }
        f.faceted += s.faceted.len();
        // Built: every corner, edge and face built and the validator content with the
        // mesh (closed, or a 2-manifold with the input's own boundary: no failure).
        let built = s.corners.iter().all(|c| c.solved)
            && s.messages.is_empty()
            && s.verdict.failures.is_empty();
        f.built += built as usize;
        f.refused += !s.verdict.failures.is_empty() as usize;
        f.torn += s
            .verdict
            .failures
            .iter()
            .any(|x| !matches!(x, Failure::SelfIntersection { .. })) as usize;
        f.closed += (built && s.verdict.closed_manifold) as usize;
    }
    eprintln!(
        "{name}: {} objects, {} built, {} closed, corners {} of {}, {} edges and faces not built, {} refused by the validator ({} by more than self-intersection), {} faces faceted",
        f.objects, f.built, f.closed, f.solved, f.corners, f.unbuilt, f.refused, f.torn, f.faceted
    );
    f
}

#[test]
fn the_hague_lod2_parts() {
    let f = measure("den-haag.city.json");
    assert_eq!((f.objects, f.corners), (9, 92));
    // Reached (target: 9 of 9 closed, every corner solved).
    // 74: compound corners solved by a per-edge d (ALGORITHM.md §13, "Compound corners").
    // 75 since a strip beyond zero may not run over the standing section of a face that is
    // not its neighbour (ALGORITHM.md §7, "Partial overlapping"): an inner wall corner under
    // parapets (θ ≈ 271°) whose cap crossed a roof half's strip.
    // 76 since a building corner's reflex face wider than 240° is split in three parts
    // along its edges' lines and a corner's d keeps each edge's section clear of the
    // sweep of the edge across the notch (ALGORITHM.md §10 "Three parts", §13 "A notch's
    // overhangs at a per-edge d").
    // 88 since the default gives the plain layer to the edges beside a face narrower than
    // their details side by side (ALGORITHM.md §13, "A narrow part"): one tiny part whole,
    // the other's four corners under its parapets left.
    // 92 once an edge too short for its own detail at any per-edge d takes the plain layer,
    // thinned to what it holds, one thickness per part (ALGORITHM.md §13, "An edge too
    // short for its own detail"): the pier 0.28 × 0.55 m under its parapets.
    assert_eq!(f.solved, 92, "corners solved");
    // 79 before, 48 with the compound corners, 42 with that inner wall corner, 36 with
    // the three parts, 13 with the narrow parts' plain layer, 0 with the thinned layer.
    assert_eq!(f.unbuilt, 0, "edges and faces not built");
    // Every part whose corners all solve is closed (χ = 2, validator content): 5, then 7
    // with the three parts (among them the part whose inner wall corner's cap and copings
    // crossed the parapet edges' sweeps, `notch.rs`); 8 with the narrow parts' plain layer;
    // 9 with the thinned layer.
    assert_eq!((f.built, f.closed), (9, 9), "built, closed");
    // 1 before the three parts (that part's 32 crossing pairs), none since.
    assert_eq!(f.refused, 0, "parts refused by the validator");
}

#[test]
fn rotterdam_lod2_houses() {
    let f = measure("rotterdam.city.json");
    // 151 corners: a cap 0.26 mm high on 64A9018E's ground, within the weld tolerance,
    // goes in the repair (its apex a T-junction), and with it the sliver "face" whose two
    // spurious corners were refused as bad input (153 before).
    assert_eq!((f.objects, f.corners), (16, 151));
    // Reached (target: ≥ 14 of 16 built, ≥ 98 % of the corners of both files solved).
    // (Through the reader; written to OBJ first, one house solves two corners fewer.)
    // 88: one corner of 89 solved past its open end has a sliver face (edges 3.4° apart) and a
    // solution 12 m long, refused since corners stay in their region (ALGORITHM.md §13).
    // 89 since the corner solution's internal errors were fixed at their causes (the cap's
    // clean triangulation, pinched openings, the contraction's jC and turned-over checks:
    // docs/ROBUSTNESS.md): one more corner solves.
    // 91 (+2): a chain now ends where the faces beside it change at the open boundary; two
    // corners whose edge ran on past the boundary to another corner (a "curved" edge
    // whose piece at the corner was too short) now end open there and take their need.
    // 111 with the compound corners (the façade steps) solved by a per-edge d (§13).
    // 122 with the 11 corners whose edges are all re-entrant (a lower roof meeting two
    // walls of a taller part) solved in the material's frame (§13).
    // 125 with the three parts of a reflex face and the notch's sections clear; 127 with
    // the narrow parts' plain layer (house DE77E78F, whose step's wall is 0.23 m wide between
    // its two wall corners); 137 with the thinned layer on edges too short for their own
    // detail (§13): façade steps of 0.05–0.75 m in four houses; 139 once a narrow part
    // counts each corner's T too (house CD98680D's 0.604 m wall between two 0.30 m bands);
    // 142 with short edges split by need where the asks' split does not fit (§13, "The
    // split by need"): step edges of 0.75–1.37 m in three houses.
    assert!(f.solved >= 142, "corners solved {} < 142", f.solved);
    // 373 before the open loops were read (ALGORITHM.md §13, "Open boundaries"); 260
    // once edges and faces with no corner, "T" ends, steps to the field, bends and turns
    // of a face's outline at the boundary are built — of which 38 were not: at a "T"
    // whose corner reaches past the stop, the cut took the going face away below it
    // without a word (found by the output's parts: three discs where the input is one
    // surface), now named: 298; 294 with bands ending at a "T"; 287 with curved edges
    // ending open; 286 with the 91st corner; 246 with the compound corners; then with
    // the "T" corners cut on their stopping side (the validator now refuses them by edges
    // used thrice and slivers at the cut in six houses instead of by their uncut pieces:
    // not yet built): 208; 169 with the all-re-entrant corners (their edges and faces
    // now built); 198 with the bands at the open boundary cut along the direction their
    // edge's section was carried (ten pieces off planar by 10⁻⁶–10⁻⁴ m); 159 together;
    // 150 with the three parts of a reflex face and the notch's sections clear; 146 with
    // the open boundary's bends lifted from the face's plane to the field's height, steps
    // along a curved edge ending open and a reflex face with a step (ALGORITHM.md §13);
    // 143 once an edge of several pieces between two planar faces, its pieces within ten
    // weld tolerances of their planes' line, is that line (ALGORITHM.md §11, "One plane
    // per building face"): edges read as curved are swept with their faces; 139 with the
    // narrow parts' plain layer; 137 with the two warped faces of house 23D8CA22 built
    // faceted as the model has them (ALGORITHM.md §13, "A warped face"); 108 with the
    // thinned layer on edges too short for their own detail (§13); 100 with the narrow
    // part's T; 84 with the split by need; 80 with a face's chain of bands stepping
    // between two heights, neither the field's (§13, "A chain through several heights");
    // 79 with a band along several edges to the open boundary (§13). 75 with the curved
    // edges with no corner swept (§13, "A curved edge with no corner"). 64 once a cap
    // within the weld tolerance is a T-junction of the repair (64A9018E's ground). 61 once
    // a corner beside a curved face lies on its planar faces (71B60053's ground, roof and
    // a wall beside its bent wall). 58 once a face interior wholly past the cut at an
    // open end is the cut's (§13, "A face wholly past the cut"). 55 once both corners of a
    // straight edge beside a curved face read that face as its facet along the edge
    // (71B60053's three strips beside its bent wall).
    assert!(
        f.unbuilt <= 55,
        "edges and faces not built {} > 55",
        f.unbuilt
    );
    // Strictly built (every corner, edge and face, the validator content): 0 before; 2
    // (houses 2 and 7) with the two fields meeting at a wall rising from a lower roof and
    // the bands cut along their sections' direction (ALGORITHM.md §13).
    // 3 (house 8 too) once a slid section's corner just inside the field along the
    // boundary is put on the field's outline.
    // 4 (house 14 too) once two faces of one missing wall are cut by one plane.
    // 5 (house 23D8CA22 too) once a face interior within its face's own warp is built
    // faceted (two faces, 2.6·10⁻⁵ and 3.2·10⁻³ m off their planes, warped 2·10⁻⁴ and
    // 4·10⁻² m in the model).
    // 6 (house 87316D28 too) once its 1.37 m parapet step is split by need.
    // 7 (house CD98680D too) once faces of one plane to the input's precision share it
    // and a "T" end's tee point and wedge read the stopping face's own plane.
    // 8 (house 8D716FDE too) once a face interior wholly past the cut at an open end is
    // the cut's, and its curved edge with no corner is swept.
    assert!(f.built >= 8, "houses built {} < 8", f.built);
    // 6 houses refused by edges used thrice, slivers, misoriented edges or non-manifold
    // vertices at the open boundary's cuts besides self-intersection; 2 once a cut point
    // within the weld's distance of another is that vertex and a wedge cut crosses every
    // edge it cuts (ALGORITHM.md §13, "A corner past a T").
    // 9 houses refused by the validator; 6 once two fields meet at a wall rising from a
    // lower roof along an edge with no corner (ALGORITHM.md §13, "Two fields at a
    // re-entrant edge with no corner"): houses 2, 7 and 13 refused no more.
    // 5 with house 8; 4 with house 14; 3 with the three parts of a reflex face and the
    // notch's sections clear. 4 with the narrow parts' plain layer: house 8244B286 (not
    // built before either: four of its corners are not solved) has one crossing pair, a
    // piece of corner 2 with edge 8's sweep, once its step's wall corners take the plain
    // layer (not traced). 6 with the thinned layer: two houses not built before either
    // (C9D4A5CF, DE77E78F: corners and faces unsolved beside their façade steps) now solve
    // those corners and show three crossing pairs each; house 8244B286 adds a non-manifold
    // vertex (not traced). No house built before is refused. 5 with house CD98680D built
    // (faces of one plane share it; the tee point on the stopping face's plane). 6 with the
    // curved edges with no corner swept: house 64A9018E (not built before or after: five
    // corners unsolved) shows three crossing pairs where its lower roof's newly swept
    // eave, ending open 6 mm from its all-re-entrant corner 3, meets that corner's
    // pieces (ALGORITHM.md §13, "A curved edge with no corner").
    assert!(
        f.refused <= 6,
        "houses refused by the validator {} > 6",
        f.refused
    );
    // 1 once two faces of one missing wall are cut by one plane (house 14); 2 with house
    // 8244B286's non-manifold vertex; 3 with the split by need: house C9D4A5CF (not built
    // before either) solves its last corner, and the wall face then built meets the cap of
    // its corner 3, an inner wall corner whose cap closes 49 % of its area and crossed a
    // neighbour's piece before too: an edge used thrice and a duplicate triangle. 2 with
    // house CD98680D built.
    assert!(
        f.torn <= 2,
        "houses refused by more than self-intersection {} > 2",
        f.torn
    );
}
