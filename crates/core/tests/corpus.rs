//! The corner corpus through the library API (docs/corpus.md): every case under
//! `tests/cases/` is solved, validated and checked against its expectation and its golden
//! entry — the same `corpus::run_case` that `cornerfold corpus` and the browser run.
//!
//! Ratchet while the pipeline lands stage by stage: a case whose stage still answers
//! "not implemented" is *pending*; that is tolerated only for a case that has no golden
//! entry yet. Every other disagreement fails, and a case that was once pinned in
//! golden.json can never fall back to pending. `cornerfold corpus tests/cases` is the
//! strict form (pending counts as failed).

use std::path::{Path, PathBuf};

use cornerfold::corpus::{parse_expectation, parse_golden, run_case, Golden, Status};

fn cases_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/cases")
}

fn find_cases(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> =
        std::fs::read_dir(dir).expect("tests/cases is readable").filter_map(|e| e.ok().map(|e| e.path())).collect();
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

#[test]
fn the_corpus_solves_validates_and_matches_its_golden_hashes() {
    let root = cases_root();
    let mut cases = Vec::new();
    find_cases(&root, &mut cases);
    assert!(cases.len() >= 170, "the corpus has {} cases, the issue asks for 170 or more", cases.len());
    let golden = golden(&root);
    let (mut passed, mut pending, mut failures) = (0, Vec::new(), Vec::new());
    for path in &cases {
        let case = path.strip_prefix(&root).unwrap_or(path).to_string_lossy().replace('\\', "/");
        let expect_path = PathBuf::from(path.to_string_lossy().replace(".corner.json", ".expect.json"));
        let expect_bytes = std::fs::read(&expect_path).unwrap_or_else(|_| panic!("{case}: no expectation file"));
        let expect = parse_expectation(&expect_bytes, &case).unwrap_or_else(|e| panic!("{e}"));
        let config = std::fs::read(path).unwrap_or_else(|e| panic!("{case}: {e}"));
        let entry = golden.cases.get(&case);
        let outcome = run_case(&case, &config, &expect, entry);
        match outcome.status {
            Status::Pass => passed += 1,
            Status::Pending(message) if entry.is_none() => pending.push(format!("{case}: {message}")),
            Status::Pending(message) => failures.push(format!("{case}: pinned in golden.json but now pending: {message}")),
            Status::Fail(reasons) => failures.push(format!("{case}: {}", reasons.join("; "))),
        }
    }
    println!("corpus: {passed} passed, {} pending (not implemented yet), {} failed", pending.len(), failures.len());
    for p in pending.iter().take(5) {
        println!("  pending {p}");
    }
    assert!(failures.is_empty(), "{} corpus cases failed:\n{}", failures.len(), failures.join("\n"));
    // Every pinned case must be in the corpus (a deleted case is a golden change too).
    for case in golden.cases.keys() {
        assert!(root.join(case).is_file(), "golden.json pins {case}, which is not in tests/cases");
    }
}
