//! The corner corpus through the library API (docs/corpus.md): every case under
//! `tests/cases/` is solved, validated and checked against its expectation and its golden
//! entry — the same `corpus::run_case` that `cornerfold corpus` and the browser run.
//!
//! Ratchet while the method was being completed: a case that failed was listed, with
//! its reason, in `tests/cases/known-failures.txt` (written by `cornerfold corpus
//! tests/cases --update-golden`, reviewed like the golden diff). Since every case passes,
//! the list must be empty and any failing case fails this test.

use std::path::{Path, PathBuf};

use cornerfold::{parse_expectation, parse_golden, run_case, Golden, Status, SurfaceTally};

/// The validator's surface check over the corpus (docs/ALGORITHM.md "Surface
/// buildability"), a progress guard: the figures reached so far may not get worse. The
/// targets are 2 % of the corners with an arris below T (4 of 231), no cap above 2 % of a
/// corner's area; these ceilings come down as the contraction meets them.
/// 36 before a feature failing α with no hole closing was brought to T instead of being
/// skipped for good; that step let lib-parapet-tri-th060 and lib-plinth-tri-th060 run on
/// and leave one more short arris beside the cap (while the cap's share fell from 0.624
/// to 0.260 at most).
/// The hand-made library-like cases in tests/cases/details/ add two (the recessed gutter's
/// lip on the cube and on the θ = 120° corner): 39.
/// 9 since seam stops (neighbouring faces' joint points stopping within T of each other on
/// their seam become one point) and potentials read in 3d (a potential limited to the
/// length whose later contraction sweeps tracks of T): 104 short arrises → 15. The same
/// change left 5 more cases with a face corner below α (99 → 104; 784 such corners → 772):
/// where a face cannot stop exactly at its neighbour's stop (a feature would be < T there)
/// it stops where the feature is T, and the small cap left between the nearly meeting
/// faces has sharp corners (mix-hip-end-*, lib-ridge-tri-th120, ul-jit4-keuw); and the
/// largest cap share rose from 0.260 to 0.263 (lib-eave-tri-th120, one face stopping at its
/// neighbour's stop). 105 since the parent–child cases (tests/cases/details/twin-drip-*):
/// at the 5-edge pyramid (face angle λ = 34°) the grooves' flanks close onto the plateau
/// between the pair's cuts, which moves between the face's two edges (λ/2 = 17° from
/// each), so the flanks' swept triangles have that angle: the pyramid's own, halved, below
/// α = 20° (the other three shapes have λ/2 ≥ 45°); no case that existed changed.
/// 12 and 108 since the reach-triggered hole closing cases (tests/cases/details/
/// weathered-throat-*): the partial contraction stops where the throat's floor is T and
/// the hole closing's chord then leaves arrises of 0.3–6 mm and sharp corners beside it
/// (the class the 3d check exists to show; the cases are new, no case that existed changed).
/// 8 and 104 since a face stopped short of its neighbour's stop (where a feature is T)
/// stops at least T short of it on the seam (docs/ALGORITHM.md, "Seam stops"): the gap of
/// 0.2–3 mm it left to the cap was the arris (ul-jit4/5/6, mix-rand-n6-v2ek; 12 golden
/// meshes changed, among them the sharp-cornered small caps of mix-hip-end-*,
/// lib-ridge-tri-th120 and ul-jit4-keuw). 7 since a contraction limited by an OFP is not
/// taken where it would move a vertex by less than T (param-roof-T0.05-a20: two 5 mm
/// tracks at T = 5 cm).
const MAX_CORNERS_WITH_SHORT_ARRIS: usize = 7;
const MAX_CORNERS_WITH_SHARP_CORNER: usize = 104;
/// 26 since the parameter cases vary corners where the parameter acts (`differs_from`):
/// the fan cap on three corners that leave a cap (5–24 %), α = 10° on the 5-edge parapet
/// pyramid (3 %) and α = 30°/45° on the 4-edge one (1.9 % → 2.1 %: a feature refused for α
/// is taken to T and the cap closes the rest); the flat-roof cases they replace had
/// nothing to cap or decide.
const MAX_CORNERS_WITH_CAP_ABOVE_2PCT: usize = 26;
const MAX_CAP_SHARE: f64 = 0.263;

fn cases_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/cases")
}

fn find_cases(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("tests/cases is readable")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            find_cases(&p, out);
        } else if p.to_string_lossy().ends_with(".corner.json") {
            out.push(p);
        }
    }
}

fn golden(root: &Path) -> Golden {
    let path = root.join("golden.json");
    match std::fs::read(&path) {
        Ok(bytes) => parse_golden(&bytes, "tests/cases/golden.json").expect("golden.json parses"),
        Err(_) => Golden::empty(),
    }
}

/// Case paths listed in known-failures.txt (first column).
fn known_failures(root: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(root.join("known-failures.txt")).unwrap_or_default();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .filter_map(|l| l.split('\t').next().map(str::to_string))
        .collect()
}

#[test]
fn the_corpus_solves_validates_and_matches_its_golden_hashes() {
    let root = cases_root();
    let mut cases = Vec::new();
    find_cases(&root, &mut cases);
    assert!(
        cases.len() >= 170,
        "the corpus has {} cases, the issue asks for 170 or more",
        cases.len()
    );
    let golden = golden(&root);
    let known = known_failures(&root);
    // 0 failed: the ratchet that carried the method's gaps is empty now and
    // must stay so (a case that regresses fails here, listed or not).
    assert!(
        known.is_empty(),
        "tests/cases/known-failures.txt lists {} cases: {known:?}",
        known.len()
    );
    let (mut passed, mut tolerated, mut failures, mut fixed) = (0, 0, Vec::new(), Vec::new());
    let mut surface = SurfaceTally::default();
    // (case, other, must differ): checked on the golden hashes, which every case's mesh
    // matches (below), so a parameter case shows its parameter's effect or fails
    let mut comparisons: Vec<(String, String, bool)> = Vec::new();
    for path in &cases {
        let case = path
            .strip_prefix(&root)
            .unwrap_or(path)
            .to_string_lossy()
            .replace('\\', "/");
        let expect_path = PathBuf::from(
            path.to_string_lossy()
                .replace(".corner.json", ".expect.json"),
        );
        let expect_bytes =
            std::fs::read(&expect_path).unwrap_or_else(|_| panic!("{case}: no expectation file"));
        let expect = parse_expectation(&expect_bytes, &case).unwrap_or_else(|e| panic!("{e}"));
        let config = std::fs::read(path).unwrap_or_else(|e| panic!("{case}: {e}"));
        let entry = golden.cases.get(&case);
        for (others, must_differ) in [(&expect.differs_from, true), (&expect.same_as, false)] {
            for other in others {
                comparisons.push((case.clone(), other.clone(), must_differ));
            }
        }
        let outcome = run_case(&case, &config, &expect, entry);
        let listed = known.iter().any(|k| k == &case);
        if let Some(s) = &outcome.summary {
            surface.add(&case, s);
        }
        match outcome.status {
            Status::Pass => {
                passed += 1;
                if listed {
                    fixed.push(case);
                }
            }
            _ if listed => tolerated += 1,
            Status::Pending(message) => {
                failures.push(format!("{case}: not implemented: {message}"))
            }
            Status::Fail(reasons) => failures.push(format!("{case}: {}", reasons.join("; "))),
        }
    }
    println!(
        "corpus: {passed} passed, {tolerated} known failures (tests/cases/known-failures.txt), {} new failures",
        failures.len()
    );
    if !fixed.is_empty() {
        println!("  now passing, remove from known-failures.txt (cornerfold corpus tests/cases --update-golden): {fixed:?}");
    }
    assert!(
        failures.is_empty(),
        "{} corpus cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    for (case, other, must_differ) in &comparisons {
        let hash = |c: &str| golden.cases.get(c).and_then(|g| g.hash.clone());
        let (a, b) = (hash(case), hash(other));
        assert!(
            a.is_some() && b.is_some(),
            "{case}: it and {other} must both be pinned in golden.json"
        );
        assert_eq!(
            a != b,
            *must_differ,
            "{case}: its mesh must {} that of {other} (hash {a:?})",
            if *must_differ { "differ from" } else { "equal" }
        );
    }
    println!("{}", surface.procedures_line());
    println!("{}", surface.line());
    // §8's procedures each shown by at least 3 cases through the real pipeline
    for p in [
        "parent_child",
        "full_horizontal",
        "full_slanted",
        "side_effect",
        "partial_to_t",
        "reach_limited",
        "hole_closing",
        "hbp_contraction",
        "ilp_shape_extraction",
        "ofp_limited",
        "beyond_zero",
    ] {
        let n = surface.procedure_cases.get(p).copied().unwrap_or(0);
        assert!(
            n >= 3,
            "procedure {p} is shown by {n} corpus cases, at least 3 expected"
        );
    }
    let line = surface.line();
    assert!(
        surface.with_short_arris <= MAX_CORNERS_WITH_SHORT_ARRIS,
        "regressed: {line}"
    );
    assert!(
        surface.with_sharp_corner <= MAX_CORNERS_WITH_SHARP_CORNER,
        "regressed: {line}"
    );
    assert!(
        surface.cap_above_2pct <= MAX_CORNERS_WITH_CAP_ABOVE_2PCT,
        "regressed: {line}"
    );
    assert!(surface.cap_share_max <= MAX_CAP_SHARE, "regressed: {line}");
    // Every pinned case must be in the corpus (a deleted case is a golden change too).
    for case in golden.cases.keys() {
        assert!(
            root.join(case).is_file(),
            "golden.json pins {case}, which is not in tests/cases"
        );
    }
}
