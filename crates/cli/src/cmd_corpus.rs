//! `cornerfold corpus DIR [--update-golden] [--repeat N] [--json OUT]`: solve and check
//! every case `*.corner.json` under DIR (docs/corpus.md). One line per case, then
//! `N passed, N failed` alone on a line; exit 1 when any case failed (a case whose stage
//! answers "not implemented" counts as failed here).
//!
//! `--update-golden` rewrites the nearest `golden.json` (in DIR or above) from this run,
//! prints the diff, and lists the failing cases in `known-failures.txt` beside it. `--repeat N` also times `solve_config` N times per case (median,
//! for `npm run bench`); `--json OUT` writes every outcome with its timing.

use std::path::{Path, PathBuf};
use std::time::Instant;

use cornerfold::{
    golden_diff, parse_expectation, parse_golden, run_case, CaseOutcome, Golden, Status,
    SurfaceTally,
};

pub const USAGE: &str = "corpus DIR [--update-golden] [--repeat N] [--json OUT]";

struct Options {
    dir: PathBuf,
    update_golden: bool,
    repeat: usize,
    json: Option<PathBuf>,
}

fn options(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        dir: PathBuf::new(),
        update_golden: false,
        repeat: 0,
        json: None,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--update-golden" => o.update_golden = true,
            "--repeat" => {
                let n = it.next().ok_or("--repeat needs a number")?;
                o.repeat = n
                    .parse()
                    .map_err(|_| format!("--repeat: not a number: {n}"))?;
            }
            "--json" => o.json = Some(PathBuf::from(it.next().ok_or("--json needs a file")?)),
            _ if a.starts_with("--") => {
                return Err(format!("unknown option {a}; usage: cornerfold {USAGE}"))
            }
            _ if o.dir.as_os_str().is_empty() => o.dir = PathBuf::from(a),
            _ => return Err(format!("usage: cornerfold {USAGE}")),
        }
    }
    if o.dir.as_os_str().is_empty() {
        return Err(format!("usage: cornerfold {USAGE}"));
    }
    Ok(o)
}

/// Every `*.corner.json` under `dir`, sorted (deterministic order).
fn find_cases(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), String> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            find_cases(&p, out)?;
        } else if p.to_string_lossy().ends_with(".corner.json") {
            out.push(p);
        }
    }
    Ok(())
}

/// The nearest `golden.json` in `dir` or an ancestor; its folder is the corpus root.
fn find_golden(dir: &Path) -> Option<PathBuf> {
    let mut d = std::fs::canonicalize(dir).ok()?;
    loop {
        let g = d.join("golden.json");
        if g.is_file() {
            return Some(g);
        }
        if !d.pop() {
            return None;
        }
    }
}

fn relative(path: &Path, root: &Path) -> String {
    let abs = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    abs.strip_prefix(root)
        .unwrap_or(&abs)
        .to_string_lossy()
        .replace('\\', "/")
}

fn median_ms(mut samples: Vec<f64>) -> Option<f64> {
    if samples.is_empty() {
        return None;
    }
    samples.sort_by(f64::total_cmp);
    Some(samples[samples.len() / 2])
}

/// Time `solve_config_unchecked` `repeat` times (milliseconds each, the validator not
/// included); also returns what the baseline of `npm run bench` needs from the last solve.
fn time_solve(bytes: &[u8], case: &str, repeat: usize) -> (Vec<f64>, Option<serde_json::Value>) {
    let Ok(config) = cornerfold::parse_corner_config(bytes, case) else {
        return (vec![], None);
    };
    let mut samples = Vec::with_capacity(repeat);
    let mut last = None;
    for _ in 0..repeat {
        let start = Instant::now();
        let solved = cornerfold::solve_config_unchecked(&config, case);
        samples.push(start.elapsed().as_secs_f64() * 1e3);
        match solved {
            Ok(s) => last = Some(s),
            Err(_) => return (vec![], None),
        }
    }
    let bench = last.map(|s| {
        serde_json::json!({
            "skeleton": s.composition.skeleton,
            "d": s.composition.d,
            "edge_composition": s.composition.edge_composition,
            "T": config.params.t,
            "alpha_deg": config.params.alpha_deg,
            "positions": s.mesh.positions,
            "triangles": s.mesh.triangles,
        })
    });
    (samples, bench)
}

const KNOWN_FAILURES_HEADER: &str =
    "# Corpus cases that fail today, with their first reason. Written by\n\
# `cornerfold corpus tests/cases --update-golden`; cargo test fails on any failing case that is\n\
# not listed here. Fix the cause, rerun the command, and its line goes.\n";

fn known_failures_text(outcomes: &[CaseOutcome]) -> String {
    let mut text = KNOWN_FAILURES_HEADER.to_string();
    for o in outcomes {
        let reason = match &o.status {
            Status::Pass => continue,
            Status::Fail(r) => r.first().cloned().unwrap_or_default(),
            Status::Pending(m) => format!("pending: {m}"),
        };
        let reason: String = reason
            .replace(['\t', '\n'], " ")
            .chars()
            .take(240)
            .collect();
        text.push_str(&format!("{}\t{reason}\n", o.case));
    }
    text
}

fn print_outcome(o: &CaseOutcome, ms: Option<f64>) {
    let time = ms.map(|m| format!("  {m:.3} ms")).unwrap_or_default();
    match &o.status {
        Status::Pass => match (&o.summary, &o.error) {
            (Some(s), _) => println!(
                "PASS {}  steps {} V {} T {} cap {:.3} hash {}  arris<T {} corner<α {} cap-only {:.3}{time}",
                o.case,
                s.steps,
                s.vertices,
                s.triangles,
                s.cap_share,
                s.hash,
                s.short_arrises,
                s.sharp_corners,
                s.cap_only_share
            ),
            (None, Some((kind, _))) => println!("PASS {}  expected {kind} error{time}", o.case),
            (None, None) => println!("PASS {}", o.case),
        },
        Status::Fail(reasons) => {
            println!("FAIL {}", o.case);
            for r in reasons {
                println!("     {r}");
            }
        }
        Status::Pending(message) => println!("FAIL {}  (pending) {message}", o.case),
    }
}

pub fn run(args: &[String]) -> Result<bool, String> {
    let o = options(args)?;
    let mut cases = Vec::new();
    find_cases(&o.dir, &mut cases)?;
    let golden_path = find_golden(&o.dir);
    let root = match &golden_path {
        Some(g) => g.parent().map(Path::to_path_buf).unwrap_or_default(),
        None => std::fs::canonicalize(&o.dir).map_err(|e| format!("{}: {e}", o.dir.display()))?,
    };
    let golden = match &golden_path {
        Some(g) => parse_golden(
            &std::fs::read(g).map_err(|e| format!("{}: {e}", g.display()))?,
            &g.to_string_lossy(),
        )?,
        None => Golden::empty(),
    };
    let (mut passed, mut failed) = (0usize, 0usize);
    let mut fresh = golden.clone();
    let mut records = Vec::new();
    let mut outcomes = Vec::new();
    let mut surface = SurfaceTally::default();
    for path in &cases {
        let case = relative(path, &root);
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let expect_path = PathBuf::from(
            path.to_string_lossy()
                .replace(".corner.json", ".expect.json"),
        );
        let outcome = match std::fs::read(&expect_path) {
            Err(_) => CaseOutcome {
                case: case.clone(),
                status: Status::Fail(vec![format!("no expectation {}", expect_path.display())]),
                summary: None,
                error: None,
            },
            Ok(eb) => match parse_expectation(&eb, &expect_path.to_string_lossy()) {
                Err(e) => CaseOutcome {
                    case: case.clone(),
                    status: Status::Fail(vec![e]),
                    summary: None,
                    error: None,
                },
                Ok(expect) => {
                    let pinned = if o.update_golden {
                        None
                    } else {
                        golden.cases.get(&case)
                    };
                    run_case(&case, &bytes, &expect, pinned)
                }
            },
        };
        let (samples, bench) = if o.repeat > 0 && outcome.summary.is_some() {
            time_solve(&bytes, &case, o.repeat)
        } else {
            (vec![], None)
        };
        let ms = median_ms(samples.clone());
        print_outcome(&outcome, ms);
        if let Some(s) = &outcome.summary {
            surface.add(&case, s);
        }
        if matches!(outcome.status, Status::Pass) {
            passed += 1;
        } else {
            failed += 1;
        }
        match outcome.golden_entry() {
            Some(entry) => {
                fresh.cases.insert(case.clone(), entry);
            }
            None => {
                fresh.cases.remove(&case);
            }
        }
        records.push(serde_json::json!({ "outcome": outcome, "median_ms": ms, "samples_ms": samples, "bench": bench }));
        outcomes.push(outcome);
    }
    if o.update_golden {
        let path = golden_path.unwrap_or_else(|| root.join("golden.json"));
        // Cases of this run only: entries outside DIR stay as they are.
        let diff = golden_diff(&golden, &fresh);
        let text = serde_json::to_string_pretty(&fresh).map_err(|e| e.to_string())? + "\n";
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("golden {}: {} changes", path.display(), diff.len());
        for line in diff {
            println!("  {line}");
        }
        let known = root.join("known-failures.txt");
        std::fs::write(&known, known_failures_text(&outcomes))
            .map_err(|e| format!("{}: {e}", known.display()))?;
        println!("known failures {}: {failed} cases", known.display());
    }
    if let Some(json) = &o.json {
        let text = serde_json::to_string_pretty(&serde_json::json!({ "cases": records }))
            .map_err(|e| e.to_string())?;
        std::fs::write(json, text).map_err(|e| format!("{}: {e}", json.display()))?;
    }
    println!("{}", surface.procedures_line());
    println!("{}", surface.line());
    println!("{passed} passed, {failed} failed");
    Ok(failed == 0)
}
