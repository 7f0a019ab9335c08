//! Why a corner ends in an Internal error: solves each configuration given without the
//! final check and prints the validator's failures, for each crossing triangle pair the two
//! pieces (kind, face, step, feature, procedure), the edges used more than twice, the
//! buildability violations no rule allows and the step log (the contraction's alone when the
//! solution fails). `PROBE_FACE=i` adds face i's collections, `PROBE_SVG=dir` writes the mesh
//! seen along the corner's mean edge, zoomed on the crossing (or the cap) triangles.
//! `cargo run -p cornerfold --example internal_probe -- FILE.corner.json …` (the soak writes
//! its internal cases with `CORNERFOLD_ROBUST_DUMP=dir`). A diagnostic, not a test.

fn main() {
    for path in std::env::args().skip(1) {
        let bytes = std::fs::read(&path).expect("read");
        let config = cornerfold::parse_corner_config(&bytes, &path).expect("parse");
        println!("== {path}");
        let solved = match cornerfold::solve_config_unchecked(&config, &path) {
            Ok(s) => s,
            Err(e) => {
                println!("   error: {e}");
                let composition = cornerfold::compose_config(&config, &path).expect("composes");
                let log = cornerfold::contract(
                    &composition.skeleton,
                    &composition.collections,
                    &config.params,
                )
                .expect("contracts");
                for s in &log.steps {
                    println!(
                        "   step {} face {} {:?} chosen {:?} s {:.4}->{:.4} {}",
                        s.index,
                        s.face,
                        s.procedure,
                        s.chosen,
                        s.s_before,
                        s.s_after,
                        s.reason.chars().take(300).collect::<String>()
                    );
                    if std::env::var("PROBE_FACE")
                        .ok()
                        .and_then(|f| f.parse::<u32>().ok())
                        == Some(s.face)
                    {
                        for p in &s.pieces {
                            let pts: Vec<String> = p
                                .polygon
                                .iter()
                                .map(|q| format!("s{:.4}({:.4},{:.4})", q.s, q.p.x, q.p.y))
                                .collect();
                            println!("      piece f{:?}: {}", p.feature, pts.join(" "));
                        }
                        let c = &s.after;
                        for (k, f) in c.features.iter().enumerate() {
                            let (a, b) = (c.vertices[k], c.vertices[k + 1]);
                            println!(
                                "      f{} ({:.4},{:.4})->({:.4},{:.4}) len {:.4}",
                                f.id,
                                a.x,
                                a.y,
                                b.x,
                                b.y,
                                (b - a).length()
                            );
                        }
                    }
                }
                continue;
            }
        };
        let mesh = &solved.mesh;
        let piece = |t: u32| {
            let p = &mesh.pieces[mesh.triangle_piece[t as usize] as usize];
            let proc = solved
                .log
                .steps
                .get(p.step as usize)
                .map(|s| format!("{:?}", s.procedure))
                .unwrap_or_default();
            format!(
                "{:?} face {:?} step {} ({proc}) feature {:?}",
                p.kind, p.face, p.step, p.feature
            )
        };
        for f in &solved.report.failures {
            println!("   failure: {f}");
        }
        let is_cap = |t: u32| {
            mesh.pieces[mesh.triangle_piece[t as usize] as usize].kind == cornerfold::PieceKind::Cap
        };
        let pairs = &solved.report.self_intersection.pairs;
        let strip_strip = pairs
            .iter()
            .filter(|[a, b]| !is_cap(*a) && !is_cap(*b))
            .count();
        println!(
            "   crossing pairs {} (strip-strip {strip_strip}), cap style {:?}",
            pairs.len(),
            config.params.cap
        );
        let uses = cornerfold::edge_uses(&mesh.triangles);
        for (key, list) in &uses {
            if list.len() > 2 || (list.len() == 2 && list[0].0 == list[1].0) {
                let who: Vec<String> = list
                    .iter()
                    .map(|&(a, b, t)| format!("{a}->{b} t{t}: {}", piece(t)))
                    .collect();
                println!("   edge {key:?} used {}: {}", list.len(), who.join(" | "));
            }
        }
        for [a, b] in pairs.iter().take(8) {
            println!("   cross {a}: {}  x  {b}: {}", piece(*a), piece(*b));
        }
        if let Some(b) = &solved.report.buildability {
            for v in b.violations.iter().filter(|v| v.allowed_by.is_empty()) {
                println!("   violation {v:?}");
            }
        }
        if let Ok(dir) = std::env::var("PROBE_SVG") {
            svg(
                &solved,
                &format!(
                    "{dir}/{}.svg",
                    std::path::Path::new(&path)
                        .file_stem()
                        .unwrap()
                        .to_string_lossy()
                ),
            );
        }
        if let Ok(face) = std::env::var("PROBE_FACE") {
            let c = &solved.log.initial[face.parse::<usize>().unwrap()];
            for (k, f) in c.features.iter().enumerate() {
                let (a, b) = (c.vertices[k], c.vertices[k + 1]);
                println!(
                    "   init f{} ({:.4},{:.4})->({:.4},{:.4}) len {:.4} owner {}",
                    f.id,
                    a.x,
                    a.y,
                    b.x,
                    b.y,
                    (b - a).length(),
                    f.owner_edge
                );
            }
        }
        for s in &solved.log.steps {
            println!(
                "   step {} face {} {:?} chosen {:?} s {:.4}->{:.4} {}",
                s.index, s.face, s.procedure, s.chosen, s.s_before, s.s_after, s.reason
            );
            if std::env::var("PROBE_FACE")
                .ok()
                .and_then(|f| f.parse::<u32>().ok())
                == Some(s.face)
            {
                let c = &s.after;
                for (k, f) in c.features.iter().enumerate() {
                    let (a, b) = (c.vertices[k], c.vertices[k + 1]);
                    println!(
                        "      f{} ({:.4},{:.4})->({:.4},{:.4}) len {:.4} owner {} jc {} {:?}",
                        f.id,
                        a.x,
                        a.y,
                        b.x,
                        b.y,
                        (b - a).length(),
                        f.owner_edge,
                        f.descriptor.joint_continuity,
                        f.descriptor.orientation
                    );
                }
                if !s.allowances.is_empty() {
                    println!("      allowances {:?}", s.allowances);
                }
            }
        }
    }
}

/// The mesh seen along the skeleton's mean edge direction (from inside the top outward),
/// zoomed on the triangles of the crossing pairs (or the cap): strips coloured by face,
/// cap grey, crossing triangles outlined red.
fn svg(solved: &cornerfold::Solved, out: &str) {
    use glam::DVec3;
    let mesh = &solved.mesh;
    let sk = &solved.composition.skeleton;
    let axis = sk
        .edges
        .iter()
        .map(|e| e.normalize())
        .sum::<DVec3>()
        .normalize();
    let u = axis.any_orthonormal_vector();
    let v = axis.cross(u);
    let proj = |p: DVec3| {
        let q = p - sk.top;
        (q.dot(u), q.dot(v))
    };
    let crossing: std::collections::BTreeSet<u32> = solved
        .report
        .self_intersection
        .pairs
        .iter()
        .flatten()
        .copied()
        .collect();
    let focus: Vec<u32> = if crossing.is_empty() {
        (0..mesh.triangles.len() as u32)
            .filter(|&t| {
                mesh.pieces[mesh.triangle_piece[t as usize] as usize].kind
                    == cornerfold::PieceKind::Cap
            })
            .collect()
    } else {
        crossing.iter().copied().collect()
    };
    let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
    for &t in &focus {
        for &i in &mesh.triangles[t as usize] {
            let (x, y) = proj(mesh.positions[i as usize]);
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
    }
    let span = (hi.0 - lo.0).max(hi.1 - lo.1).max(1e-9) * 1.3;
    let c = ((lo.0 + hi.0) / 2.0, (lo.1 + hi.1) / 2.0);
    let map = |p: DVec3| {
        let (x, y) = proj(p);
        (
            500.0 + (x - c.0) / span * 1000.0,
            500.0 - (y - c.1) / span * 1000.0,
        )
    };
    let colours = [
        "#e41a1c55",
        "#377eb855",
        "#4daf4a55",
        "#984ea355",
        "#ff7f0055",
        "#a6562855",
        "#f781bf55",
        "#99999955",
    ];
    let mut s = String::from("<svg xmlns='http://www.w3.org/2000/svg' width='1000' height='1000'><rect width='1000' height='1000' fill='white'/>");
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let piece = &mesh.pieces[mesh.triangle_piece[t] as usize];
        let fill = match (piece.kind, piece.face) {
            (cornerfold::PieceKind::Cap, _) => "#00000033".to_string(),
            (_, Some(f)) => colours[f as usize % colours.len()].to_string(),
            _ => "#ffff0055".to_string(),
        };
        let stroke = if crossing.contains(&(t as u32)) {
            "red"
        } else {
            "#333"
        };
        let width = if crossing.contains(&(t as u32)) {
            2.5
        } else {
            0.4
        };
        let pts: Vec<String> = tri
            .iter()
            .map(|&i| {
                let (x, y) = map(mesh.positions[i as usize]);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        s += &format!(
            "<polygon points='{}' fill='{fill}' stroke='{stroke}' stroke-width='{width}'/>",
            pts.join(" ")
        );
    }
    for (t, tri) in mesh.triangles.iter().enumerate() {
        if crossing.contains(&(t as u32)) {
            let (x, y) = map(tri
                .iter()
                .map(|&i| mesh.positions[i as usize])
                .sum::<DVec3>()
                / 3.0);
            s += &format!("<text x='{x:.1}' y='{y:.1}' font-size='12' fill='red'>{t}</text>");
        }
    }
    s += "</svg>";
    std::fs::write(out, s).expect("write svg");
}
