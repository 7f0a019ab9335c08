//! Where the short arrises of the corner solutions come from: solves every corpus case
//! under a folder (`cargo run --release --example arris_census -- tests/cases`) and sorts
//! each arris shorter than T by what the validator's surface check names on its two
//! sides (docs/ALGORITHM.md, "Surface buildability"). A diagnostic, not a test.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use cornerfold::PieceKind;
use cornerfold::ShortArris;

fn cases(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    let mut v: Vec<PathBuf> = rd.filter_map(|e| e.ok().map(|e| e.path())).collect();
    v.sort();
    for p in v {
        if p.is_dir() {
            cases(&p, out);
        } else if p.to_string_lossy().ends_with(".corner.json") {
            out.push(p);
        }
    }
}

/// The class of one short arris from its sides' pieces.
fn class(a: &ShortArris, solved: &cornerfold::Solved) -> String {
    let kinds: Vec<PieceKind> = a.sides.iter().flatten().map(|r| r.kind).collect();
    let dir = (a.to - a.from).normalize_or_zero();
    let along = solved
        .composition
        .skeleton
        .edges
        .iter()
        .any(|e| e.normalize().dot(dir).abs() > 1.0 - 1e-6);
    if kinds.contains(&PieceKind::Cap) {
        let both = a
            .sides
            .iter()
            .all(|s| s.iter().any(|r| r.kind == PieceKind::Cap));
        let what = if both { "cap|cap" } else { "cap|strip" };
        // the two faces' last joint points on each seam: is this arris their gap?
        let sk = &solved.composition.skeleton;
        let n = sk.n();
        let last = &solved.log.last;
        let near = |p: glam::DVec3, q: glam::DVec3| (p - q).length() < 1e-6;
        let seam_gap = (0..n).any(|i| {
            let prev = (i + n - 1) % n;
            let (Some(f), Some(l)) = (last[i].vertices.first(), last[prev].vertices.last()) else {
                return false;
            };
            let p = sk.face_frame(i).point(last[i].s, *f);
            let q = sk.face_frame(prev).point(last[prev].s, *l);
            (near(p, a.from) && near(q, a.to)) || (near(p, a.to) && near(q, a.from))
        });
        return format!(
            "{what} {}{}",
            if along { "along edge" } else { "oblique" },
            if seam_gap {
                " (the seam gap between two faces' stops)"
            } else {
                ""
            }
        );
    }
    if kinds
        .iter()
        .any(|k| matches!(k, PieceKind::HoleClosing | PieceKind::Capping))
    {
        return "hole_closing/capping".into();
    }
    let faces = |s: &Vec<cornerfold::PieceRef>| -> Vec<u32> {
        let mut f: Vec<u32> = s.iter().filter_map(|r| r.face).collect();
        f.dedup();
        f
    };
    let (f0, f1) = (faces(&a.sides[0]), faces(&a.sides[1]));
    let dir = (a.to - a.from).normalize_or_zero();
    let sk = &solved.composition.skeleton;
    let along_edge = sk
        .edges
        .iter()
        .any(|e| e.normalize().dot(dir).abs() > 1.0 - 1e-6);
    let steps: Vec<u32> = a.sides.iter().flatten().map(|r| r.step).collect();
    let procs: Vec<String> = steps
        .iter()
        .filter_map(|&s| solved.log.steps.get(s as usize))
        .map(|s| format!("{:?}", s.procedure))
        .collect();
    let mut procs = procs;
    procs.sort();
    procs.dedup();
    let seam = f0.iter().any(|f| !f1.contains(f));
    format!(
        "{} {} [{}]",
        if seam { "across faces" } else { "one face" },
        if along_edge { "along edge" } else { "oblique" },
        procs.join(",")
    )
}

fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "tests/cases".into());
    let verbose = std::env::args().any(|a| a == "-v");
    let mut list = Vec::new();
    cases(Path::new(&dir), &mut list);
    let mut by_class: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    let (mut solved_n, mut with_short) = (0, 0);
    for p in &list {
        let name = p.to_string_lossy().to_string();
        let Ok(bytes) = std::fs::read(p) else {
            continue;
        };
        let Ok(config) = cornerfold::parse_corner_config(&bytes, &name) else {
            continue;
        };
        let Ok(solved) = cornerfold::solve_config_unchecked(&config, &name) else {
            continue;
        };
        solved_n += 1;
        // the cap's extent: largest distance between two of its vertices
        let mesh = &solved.mesh;
        let mut capv: Vec<glam::DVec3> = Vec::new();
        for (t, tri) in mesh.triangles.iter().enumerate() {
            let k = mesh.triangle_piece[t] as usize;
            if mesh.pieces[k].kind == PieceKind::Cap {
                capv.extend(tri.iter().map(|&v| mesh.positions[v as usize]));
            }
        }
        let diam = capv
            .iter()
            .flat_map(|a| capv.iter().map(move |b| (*a - *b).length()))
            .fold(0.0, f64::max);
        let tiny = !capv.is_empty() && diam < 2.0 * config.params.t;
        let sr = &solved.report.surface;
        with_short += usize::from(!sr.short_arrises.is_empty());
        let mut seen = std::collections::BTreeSet::new();
        for a in &sr.short_arrises {
            let mut c = class(a, &solved);
            if tiny && c.starts_with("cap") {
                c = format!("{c} [cap extent < 2T]");
            }
            let e = by_class.entry(c.clone()).or_default();
            e.0 += 1;
            if seen.insert(c.clone()) {
                e.1 += 1;
            }
            if verbose {
                let sides: Vec<String> = a
                    .sides
                    .iter()
                    .map(|s| {
                        s.iter()
                            .map(|r| {
                                format!("{:?}@{}/f{:?}/#{:?}", r.kind, r.step, r.face, r.feature)
                            })
                            .collect::<Vec<_>>()
                            .join(" ")
                    })
                    .collect();
                println!(
                    "{name}  {:.5}  {c}  | {} | {}",
                    a.length, sides[0], sides[1]
                );
            }
        }
    }
    println!("{with_short} of {solved_n} solved corners with an arris < T");
    println!("{:>6} {:>6}  class", "arris", "cases");
    for (c, (n, k)) in &by_class {
        println!("{n:>6} {k:>6}  {c}");
    }
}
