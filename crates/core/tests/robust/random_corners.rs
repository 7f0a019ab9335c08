#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Robustness property test (docs/ROBUSTNESS.md): random corner skeletons (3–8 edges, face angles
//! 5°–175°, convex and with re-entrant edges) × random library assignments (random
//! mirror) × random T, α and score field through `solve_config`. Every case must end in
//! either a mesh whose validator report passes (finite coordinates, valid indices) or a
//! typed error — never a panic, never a hang, never an invalid mesh returned as Ok.
//!
//! Fixed seed, a small PRNG written here (no new crate). `CORNERFOLD_SOAK=N` runs N cases
//! instead of the default (`npm run soak` runs 100,000). `CORNERFOLD_ROBUST_REPORT=path`
//! writes the typed-error share and reasons as Markdown (docs/ROBUSTNESS.md quotes it).
//! `CORNERFOLD_ROBUST_DUMP=dir` writes each solved corner with an arris below T there as
//! `case-N.corner.json` (for `cargo run --example arris_census -- dir`), and each corner
//! ending in an Internal error as `internal-N.corner.json` (for `--example internal_probe`).

use std::collections::BTreeMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

use cornerfold::{
    solve_config, AssignRef, CapStyle, CornerConfig, DetailKey, DetailSource, ErrorKind,
    ExplicitSkeleton, MirroredAssign, Params, ScoreField, SkeletonSpec, CORNER_FORMAT,
    LIBRARY_NAMES,
};

/// Default number of random corners in `cargo test`.
const DEFAULT_CASES: usize = 2_000;
/// The validator's surface check over the default run, a progress guard (the figures
/// reached may not get worse; targets: ≤ 2 % of the solved corners with an arris below T,
/// no cap above 2 % of a corner's area, 0 internal errors): ceilings for seed 0x7c0a2ee25.
/// 898 before a feature failing α with no hole closing was brought to T instead of being
/// skipped for good: the faces that now run on stop nearer each other beside the cap in
/// 14 more corners (while 31 fewer caps close more than 2 % and 2 internal errors went).
/// 670 since seam stops and potentials read in 3d (docs/ALGORITHM.md, "Surface
/// buildability"): the seam gaps between two faces' stops were the largest class.
/// 674 (and 553 caps above 2 %) since the composition's join keeps a detail's sections
/// whole (a step in the gap between two details, docs/ALGORITHM.md §13): 5 more of the
/// 2,000 corners solve (1,330), the share with a short arris is the same (50.7 %).
/// 692 (and 582 caps above 2 %) since 15 of the 26 internal errors went (the cap's guided
/// triangulation by interval recursion finds a clean one where cutting the best ear first
/// did not, a cap candidate must close its opening, a partial contraction before a hole
/// closing may not cross itself): 39 more corners solve (1,369), the share with a short
/// arris is 50.5 % (50.7 % before), with a cap above 2 % 42.5 % (41.6 %): the corners that
/// now solve are the harder ones, capped beyond zero.
/// 693 (and 584 caps above 2 %) since a section turned over with one end clipped is
/// refused too: 3 more corners solve (1,372; 50.5 % with a short arris). 699 (and 589) since
/// a step may not take a neighbour's jC part below T off its continuation: 6 more solve
/// (1,378; 50.7 %). 700 (and 591) since an opening pinched at a vertex is capped as its two
/// loops: 4 more solve (1,382; 50.7 %).
/// (The composition's rule below was measured on a base without the fixes above.)
/// 568 of 1,350 (42.1 %) since the crossing with the bisector gives each face T of the
/// segment it splits (a chamfer or bevel cut deeper, a corner within T of the crossing
/// chamfered; docs/ALGORITHM.md §5, "A split segment gives each face T"): the two halves
/// of a T chamfer were the largest class. Over the 1,328 corners solved before and after:
/// 673 → 563 with a short arris, 552 → 545 with a cap above 2 %. 22 corners that failed
/// (mostly joining their free ends) now solve, 16 of them with a cap above 2 % (560 in
/// all); one that solved and one that failed to join now end in an Internal error (a cap
/// crossing a strip), one Internal now solves: 27.
/// 535 of 1,354 (39.5 %), 559 caps above 2 %, 25 Internal since a fixed shape's segments
/// at the crossing are moved or cut too (as the §5.3 repairs do): 35 fewer corners with a
/// short arris over the corners solved before and after, 5 more corners solve.
/// Both together: 1,400 of 2,000 solve (70.0 %), 550 with a short arris (39.3 %), 593 with
/// a cap above 2 %, 5 Internal (the fixes above left 3, in the composition; with the
/// composition's rule 2 more, e.g. case 825, where the cap crosses a strip).
/// 600 caps above 2 % and 4 Internal (short arrises 550) since a step whose strips would
/// cross a non-neighbouring face's beyond zero is refused (§7.3, `overlap::crosses_apart`):
/// 1,406 solve (39.1 % with a short arris) — corners with a re-entrant edge that failed
/// inside (NotImplemented) and one Internal now solve, those capped beyond zero with their caps.
/// 542 (and 603 caps above 2 %, 1 Internal) since a corner millimetres off the bisector is
/// moved onto it (`compose::edge::shift_corner`) and a sharp angle next to a short
/// joint-adjacent part is chamfered from its joint point (`compose::repair`): 1,410 solve
/// (960, 1110, 1989 were Internal, 1744 NotImplemented), 8 fewer with a short arris (38.4 %).
/// The cap ceiling rises by 3: two of the corners that now solve close more than 2 % (960:
/// 23 %, 1989: 3.3 %, capped beyond zero), and over the corners solved before and after three
/// caps went above 2 % (75, 1189, 1264: the moved fascia is a joint-adjacent feature, never
/// contracted, so those faces stop earlier) and two below (299, 1083): 600 → 601.
/// 545 (and 612 caps above 2 %, 0 Internal) since the cap's guided triangulation, when its
/// best one folds onto itself, bans one of the two crossing triangles and asks again
/// (`solution::cap_ears`): 1,421 solve, the last Internal (1574: a tongue of the opening
/// beside a strip beyond zero) and 10 corners with a re-entrant edge that failed inside
/// (NotImplemented). Both ceilings rise by the newly solved alone: over the 1,410 corners
/// solved before and after one fewer has a short arris (541) and the caps above 2 % are the
/// same ones; of the 11, 4 have a short arris (1058, 1068, 1574, 1620) and 9 a cap above
/// 2 % (220, 622, 752, 1058, 1068, 1536, 1574, 1620, 1993: 3.7–33 % of their area).
/// 543 since the cap's runs are triangulated by constrained Delaunay (`solution::cap`,
/// "the apex on a crease"): the same 1,421 solve, two fewer keep a sliver-thin arris at a
/// fan's apex; the caps above 2 % are unchanged.
/// 519 (and 609 caps above 2 %) since a face stopped short of its neighbour's stop on the
/// seam stops at least T short of it (docs/ALGORITHM.md, "Seam stops"): the same 1,421
/// solve and validate.
/// 463 (and 610 caps above 2 %) since a contraction limited by an OFP is not taken where
/// it would move a vertex by less than T (`select::short_track`: the strip it sweeps is an
/// arris below T; docs/ALGORITHM.md, "Surface buildability"): the same 1,421 solve; one
/// more cap closes more than 2 % (the face stays where the OFP left it, as the corpus's
/// param-roof-T0.05-a20 shows: 2.22 % → 2.26 %, no arris below T).
/// 458 (1,225 with a face corner below α, one more) since the other limited steps (the
/// joints beyond zero, the overflow limit and seam stops) are read the same way
/// (`select::without_short_tracks`).
const MAX_SHORT_ARRIS: usize = 458;
const MAX_CAP_ABOVE_2PCT: usize = 610;
const MAX_INTERNAL: usize = 0;
/// A single solve slower than this is reported as a (near-)hang.
const SLOW_CASE: Duration = Duration::from_secs(10);

/// xorshift64* — enough for test inputs, deterministic across platforms.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed.max(1))
    }
    fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }
    fn pick(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
}

fn angle_between(a: [f64; 3], b: [f64; 3]) -> f64 {
    let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let la = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let lb = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    (dot / (la * lb)).clamp(-1.0, 1.0).acos()
}

/// Random edge directions around a top, in cyclic order; face angles (between
/// consecutive edges) in 5°–175°. A share of the corners get an edge pulled inward or
/// upward so that re-entrant edges occur.
fn random_edges(rng: &mut Rng) -> Vec<[f64; 3]> {
    loop {
        let n = 3 + rng.pick(6);
        let mut steps: Vec<f64> = (0..n).map(|_| rng.range(0.2, 1.0)).collect();
        let sum: f64 = steps.iter().sum();
        steps
            .iter_mut()
            .for_each(|s| *s *= std::f64::consts::TAU / sum);
        let reentrant = rng.chance(0.35);
        let mut azimuth = rng.range(0.0, std::f64::consts::TAU);
        let mut edges = Vec::with_capacity(n);
        for s in &steps {
            let mut elevation = rng.range(0.05, 1.5);
            let mut radial = 1.0;
            if reentrant && rng.chance(0.3) {
                // an edge nearer the vertical axis or pointing up bends its faces inward
                elevation = rng.range(-0.6, 1.5);
                radial = rng.range(0.2, 1.0);
            }
            let (c, sn) = (elevation.cos() * radial, -elevation.sin());
            edges.push([azimuth.cos() * c, azimuth.sin() * c, sn]);
            azimuth += s;
        }
        let ok = (0..n).all(|i| {
            let a = angle_between(edges[i], edges[(i + 1) % n]).to_degrees();
            (5.0..=175.0).contains(&a)
        });
        if ok {
            return edges;
        }
    }
}

fn random_config(rng: &mut Rng) -> CornerConfig {
    let edges = random_edges(rng);
    let top = [
        rng.range(-10.0, 10.0),
        rng.range(-10.0, 10.0),
        rng.range(-10.0, 10.0),
    ];
    let n = edges.len();
    // 1–3 library details, each edge picks one by index or by name, maybe mirrored
    let k = 1 + rng.pick(3);
    let details: Vec<DetailSource> = (0..k)
        .map(|_| {
            DetailSource::Library(format!(
                "library:{}",
                LIBRARY_NAMES[rng.pick(LIBRARY_NAMES.len())]
            ))
        })
        .collect();
    let assign = (0..n)
        .map(|_| {
            let d = rng.pick(k);
            match rng.pick(3) {
                0 => AssignRef::Index(d as u32),
                1 => match &details[d] {
                    DetailSource::Library(name) => AssignRef::Name(name.clone()),
                    DetailSource::Embedded(_) => AssignRef::Index(d as u32),
                },
                _ => AssignRef::Mirrored(MirroredAssign {
                    detail: DetailKey::Index(d as u32),
                    mirror: rng.chance(0.5),
                }),
            }
        })
        .collect();
    let score_field = [
        ScoreField::SumOfSquares,
        ScoreField::XTimesYSquared,
        ScoreField::XPlusYSquared,
        ScoreField::X,
    ][rng.pick(4)];
    let params = Params {
        t: rng.range(0.001, 0.1),
        alpha_deg: rng.range(1.0, 60.0),
        score_field,
        d: if rng.chance(0.2) {
            Some(rng.range(0.2, 3.0))
        } else {
            None
        },
        cap: if rng.chance(0.5) {
            CapStyle::Extend
        } else {
            CapStyle::Fan
        },
        join: cornerfold::JoinRule::FirstValid,
    };
    CornerConfig {
        format: CORNER_FORMAT.into(),
        skeleton: SkeletonSpec::Explicit(ExplicitSkeleton {
            top,
            edges,
            reflex_faces: Vec::new(),
            scales: Vec::new(),
            keep_order: false,
            reflex_along_edges: false,
        }),
        details,
        assign,
        params,
        step: None,
    }
}

/// A reason with its numbers blanked, so that errors of one kind group together.
fn reason(message: &str) -> String {
    let mut out = String::new();
    let mut in_number = false;
    for c in message.chars() {
        if c.is_ascii_digit() || (in_number && (c == '.' || c == '-' || c == 'e')) {
            if !in_number {
                out.push('#');
            }
            in_number = true;
        } else {
            in_number = false;
            out.push(c);
        }
    }
    // the place before the first ": " is the file name (always "random.json" here)
    let body = out.strip_prefix("random.json: ").unwrap_or(&out);
    let trimmed: String = body.chars().take(110).collect();
    trimmed.replace('|', "/")
}

#[derive(Default)]
struct Tally {
    cases: usize,
    solved: usize,
    typed: BTreeMap<String, usize>,
    by_kind: BTreeMap<String, usize>,
    failures: Vec<String>,
    internal: Vec<String>,
    slowest: Duration,
    slowest_case: usize,
    /// The validator's surface check over the solved corners (advisory until met):
    /// corners with an arris shorter than T, with a face corner below α, largest cap share.
    short_arris: usize,
    sharp_corner: usize,
    cap_share_max: f64,
    cap_above_2pct: usize,
    /// Short arrises by origin (`validate::arris_origin`): arrises, corners.
    arris_origins: BTreeMap<&'static str, (usize, usize)>,
}

/// One case: what went wrong, if anything (a panic, a hang, an invalid Ok, an Internal).
fn run_case(case: usize, config: &CornerConfig, tally: &mut Tally) {
    let start = Instant::now();
    let outcome = catch_unwind(AssertUnwindSafe(|| solve_config(config, "random.json")));
    let took = start.elapsed();
    if took > tally.slowest {
        tally.slowest = took;
        tally.slowest_case = case;
    }
    tally.cases += 1;
    let json = || serde_json::to_string(config).unwrap_or_default();
    if took > SLOW_CASE {
        tally
            .failures
            .push(format!("case {case}: took {took:?} (hang?): {}", json()));
    }
    match outcome {
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "non-string panic".into());
            tally
                .failures
                .push(format!("case {case}: PANIC {what}: {}", json()));
        }
        Ok(Ok(solved)) => {
            let mesh = &solved.mesh;
            let finite = mesh.positions.iter().all(|p| p.is_finite());
            let indices = mesh
                .triangles
                .iter()
                .flatten()
                .all(|&v| (v as usize) < mesh.positions.len());
            if !solved.report.ok() || !finite || !indices || mesh.triangles.is_empty() {
                tally.failures.push(format!(
                    "case {case}: Ok but invalid (report ok {}, finite {finite}, indices {indices}, {} triangles): {}",
                    solved.report.ok(),
                    mesh.triangles.len(),
                    json()
                ));
            } else {
                tally.solved += 1;
                let surface = &solved.report.surface;
                tally.short_arris += usize::from(!surface.short_arrises.is_empty());
                if let (Ok(dir), false) = (
                    std::env::var("CORNERFOLD_ROBUST_DUMP"),
                    surface.short_arrises.is_empty(),
                ) {
                    // the corners with a short arris, for `examples/arris_census`
                    let _ = std::fs::write(format!("{dir}/case-{case:05}.corner.json"), json());
                }
                let mut seen = std::collections::BTreeSet::new();
                for a in &surface.short_arrises {
                    let origin = cornerfold::arris_origin(a);
                    let e = tally.arris_origins.entry(origin).or_default();
                    e.0 += 1;
                    e.1 += usize::from(seen.insert(origin));
                }
                tally.sharp_corner += usize::from(!surface.sharp_corners.is_empty());
                tally.cap_share_max = tally.cap_share_max.max(surface.cap_share);
                tally.cap_above_2pct += usize::from(surface.cap_share > 0.02);
            }
        }
        Ok(Err(e)) => {
            let kind = e.kind();
            *tally.by_kind.entry(format!("{kind:?}")).or_default() += 1;
            if kind == ErrorKind::Internal {
                // A mesh the validator rejected (`Invalid`) or an internal invariant of
                // the engine: typed, never shown as a result, but a bug of the engine.
                // Counted and listed (`MAX_INTERNAL` is 0; the assertion names them).
                tally.internal.push(format!("case {case}: {e}: {}", json()));
                if let Ok(dir) = std::env::var("CORNERFOLD_ROBUST_DUMP") {
                    let _ = std::fs::write(format!("{dir}/internal-{case:05}.corner.json"), json());
                }
            }
            *tally
                .typed
                .entry(format!("{kind:?}: {}", reason(&e.to_string())))
                .or_default() += 1;
        }
    }
}

fn markdown(t: &Tally, seed: u64) -> String {
    let typed: usize = t.typed.values().sum();
    let pct = |x: usize| 100.0 * x as f64 / t.cases.max(1) as f64;
    let mut s = format!(
        "Seed `{seed:#x}`, {} random corners: {} solved and validated ({:.1} %), {} typed errors ({:.1} %), \
         {} failures (panic, hang, NaN or invalid mesh returned as Ok); slowest case {:.2} s (case {}, debug build).\n\n",
        t.cases,
        t.solved,
        pct(t.solved),
        typed,
        pct(typed),
        t.failures.len(),
        t.slowest.as_secs_f64(),
        t.slowest_case
    );
    s += &format!(
        "Surface (validator's surface check, advisory): of the {} solved corners {} have an arris shorter than T ({:.1} %), \
         {} a face corner below α; the cap closes more than 2 % of the area in {} (largest share {:.3}).\n\n",
        t.solved,
        t.short_arris,
        100.0 * t.short_arris as f64 / t.solved.max(1) as f64,
        t.sharp_corner,
        t.cap_above_2pct,
        t.cap_share_max
    );
    let origins: Vec<String> = t
        .arris_origins
        .iter()
        .map(|(o, (n, c))| format!("{o} {n} arrises in {c} corners"))
        .collect();
    s += &format!("Short arrises by origin: {}.\n\n", origins.join(", "));
    s += "| kind | corners | share |\n|---|---:|---:|\n";
    for (k, n) in &t.by_kind {
        s += &format!("| {k} | {n} | {:.1} % |\n", pct(*n));
    }
    s += "\nMost common reasons (numbers blanked as `#`):\n\n| corners | reason |\n|---:|---|\n";
    let mut reasons: Vec<_> = t.typed.iter().collect();
    reasons.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
    for (r, n) in reasons.iter().take(12) {
        s += &format!("| {n} | {r} |\n");
    }
    s
}

fn run_all() -> (Tally, u64, usize) {
    let cases = std::env::var("CORNERFOLD_SOAK")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_CASES);
    let seed = 0x7_C0A2_EE25;
    let mut rng = Rng::new(seed);
    let mut tally = Tally::default();
    // Panics are caught per case; keep their messages off stderr except the summary.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for case in 0..cases {
        let config = random_config(&mut rng);
        run_case(case, &config, &mut tally);
    }
    std::panic::set_hook(hook);
    (tally, seed, cases)
}

#[test]
// the ceilings are compared with `<=` whatever they are (MAX_INTERNAL is 0 now)
#[allow(clippy::absurd_extreme_comparisons)]
fn random_corners_solve_or_fail_typed() {
    let (tally, seed, cases) = run_all();
    let report = markdown(&tally, seed);
    eprintln!("{report}");
    if let Ok(path) = std::env::var("CORNERFOLD_ROBUST_REPORT") {
        std::fs::write(&path, &report).expect("write the robustness report");
    }
    assert_eq!(tally.cases, cases);
    if cases == DEFAULT_CASES {
        assert!(
            tally.short_arris <= MAX_SHORT_ARRIS,
            "regressed: {} solved corners with an arris below T",
            tally.short_arris
        );
        assert!(
            tally.cap_above_2pct <= MAX_CAP_ABOVE_2PCT,
            "regressed: {} corners with a cap above 2 %",
            tally.cap_above_2pct
        );
        assert!(
            tally.internal.len() <= MAX_INTERNAL,
            "regressed: {} internal errors:\n{}",
            tally.internal.len(),
            tally
                .internal
                .iter()
                .take(5)
                .cloned()
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
    assert!(
        tally.failures.is_empty(),
        "{} of {cases} random corners failed:\n{}",
        tally.failures.len(),
        tally
            .failures
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
#[ignore = "the default run's bar is MAX_INTERNAL = 0 already; for CORNERFOLD_SOAK=N runs: run with --ignored to list their Internal errors"]
fn random_corners_have_no_internal_errors() {
    let (tally, _, cases) = run_all();
    assert!(
        tally.internal.is_empty(),
        "{} of {cases} random corners end in an Internal error:\n{}",
        tally.internal.len(),
        tally
            .internal
            .iter()
            .take(20)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}
