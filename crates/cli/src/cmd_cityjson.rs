//! `cornerfold building FILE.city.json|FILE.city.jsonl|- [--object ID] [--lod L]
//! [--detail NAME] [--threads N] [--repeat N] [--obj|--glb|--ifc OUT] [--cityjson OUT]`: every Building
//! and BuildingPart of a city model built like an OBJ model (soup → skeleton extraction →
//! building), one JSON report `{"file", "objects": [...], "summary": {...}}`.
//!
//! Buildings are independent: they are built on every core (`std::thread::scope`), the
//! report keeps the file's order. A CityJSONSeq (`.jsonl`, or `-` whose first line is a
//! whole CityJSON object) is read and written as a stream, a batch of features at a time,
//! so memory stays that of a few buildings however long the city is.

use std::io::{BufRead, Write};

use cornerfold::{
    object_skeleton, solve_building, uniform_assignment, BuildingConfig, BuildingSolved,
    CityObjectSoup, DetailSource, DetailedSurface, ExtractOptions, Frame, ModelRef, ReadOptions,
    SeqHeader,
};

const USAGE: &str = "usage: cornerfold building FILE.city.json|FILE.city.jsonl|- [--object ID] [--lod L] [--detail NAME] [--threads N] [--repeat N] [--obj OUT.obj] [--glb OUT.glb] [--ifc OUT.ifc] [--cityjson OUT|-]";

/// Features read and built together in a CityJSONSeq, per thread.
const BATCH_PER_THREAD: usize = 4;

/// One line of `input` into `line` (cleared first), at most the reader's byte limit: a
/// longer line is an error before it fills memory. Returns the bytes read (0 at the end).
fn read_line_capped(
    input: &mut dyn BufRead,
    line: &mut Vec<u8>,
    file: &str,
    line_no: usize,
) -> Result<usize, String> {
    line.clear();
    let limit = cornerfold::MAX_CITYJSON_BYTES;
    let n = std::io::Read::take(&mut *input, limit as u64 + 1)
        .read_until(b'\n', line)
        .map_err(|e| format!("{file}: {e}"))?;
    if line.len() > limit {
        return Err(format!("{file}: line {line_no}: longer than the limit of {limit} bytes (docs/formats.md \"Limits\")"));
    }
    Ok(n)
}

/// A path the `building` command reads as CityJSON rather than OBJ.
pub fn is_cityjson_path(p: &str) -> bool {
    p == "-" || p.ends_with(".json") || p.ends_with(".jsonl")
}

struct Options {
    path: String,
    read: ReadOptions,
    detail: Option<String>,
    threads: usize,
    /// Build every object this many times and report its median time (the benchmark).
    repeat: usize,
    obj: Option<String>,
    glb: Option<String>,
    ifc: Option<String>,
    cityjson: Option<String>,
}

fn parse_args(args: &[String]) -> Result<Options, String> {
    let mut path = None;
    let (mut object, mut lod, mut detail, mut threads, mut obj, mut glb, mut ifc, mut city) =
        (None, None, None, None, None, None, None, None);
    let mut repeat = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let slot = match a.as_str() {
            "--object" => &mut object,
            "--lod" => &mut lod,
            "--detail" => &mut detail,
            "--threads" => &mut threads,
            "--repeat" => &mut repeat,
            "--obj" => &mut obj,
            "--glb" => &mut glb,
            "--ifc" => &mut ifc,
            "--cityjson" => &mut city,
            s if s.starts_with("--") => {
                return Err(format!("unknown option {s} for a CityJSON model\n{USAGE}"))
            }
            _ if path.is_none() => {
                path = Some(a.clone());
                continue;
            }
            _ => return Err(USAGE.into()),
        };
        *slot = Some(it.next().ok_or(USAGE)?.clone());
    }
    let threads = match threads {
        Some(t) => t
            .parse()
            .ok()
            .filter(|&n: &usize| n >= 1)
            .ok_or(format!("--threads: \"{t}\" is not a count ≥ 1"))?,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let repeat = match repeat {
        Some(r) => r
            .parse()
            .ok()
            .filter(|&n: &usize| n >= 1)
            .ok_or(format!("--repeat: \"{r}\" is not a count ≥ 1"))?,
        None => 1,
    };
    Ok(Options {
        path: path.ok_or(USAGE)?,
        read: ReadOptions {
            lod,
            object,
            detailed: false,
        },
        detail,
        threads,
        repeat,
        obj,
        glb,
        ifc,
        cityjson: city,
    })
}

/// One object built (or not), and what the report says of it.
struct Built {
    entry: serde_json::Value,
    solved: Option<BuildingSolved>,
    corners: usize,
    corners_solved: usize,
    closed: bool,
}

fn semantics_count(o: &CityObjectSoup) -> serde_json::Value {
    let mut m = serde_json::Map::new();
    for (name, n, _) in o.semantic_areas() {
        m.insert(name, serde_json::json!(n));
    }
    serde_json::Value::Object(m)
}

/// Build one object: extract its skeleton from its soup (local frame) and solve it.
/// The detailed surface of every built object, in file order (what the writer adds).
fn detailed_surfaces(objects: &[CityObjectSoup], built: &[Built]) -> Vec<DetailedSurface> {
    objects
        .iter()
        .zip(built)
        .filter_map(|(obj, b)| {
            b.solved
                .as_ref()
                .map(|s| cornerfold::detailed_surface(obj, s))
        })
        .collect()
}

fn build_object(
    o: &CityObjectSoup,
    frame: &Frame,
    file: &str,
    detail: Option<&str>,
    repeat: usize,
) -> Built {
    let started = std::time::Instant::now();
    let mut entry = serde_json::json!({
        "id": o.id,
        "kind": o.kind,
        "parent": o.parent,
        "lod": o.lod,
        "geometry": o.geometry_type,
        "surfaces": o.face_semantics.len(),
        "semantics": semantics_count(o),
        "origin": o.to_world(frame, glam::DVec3::ZERO).to_array(),
        "notes": o.notes,
    });
    let mut built = Built {
        entry: serde_json::Value::Null,
        solved: None,
        corners: 0,
        corners_solved: 0,
        closed: false,
    };
    let fail = |mut entry: serde_json::Value, kind: cornerfold::ErrorKind, message: String| {
        entry["built"] = serde_json::json!(false);
        entry["error"] = serde_json::json!({"kind": kind, "message": message});
        entry
    };
    if o.soup.triangles.is_empty() {
        // nothing of its own to build (a Building whose parts carry the geometry, or no
        // geometry at the LOD asked for): not an error, the notes say why
        entry["built"] = serde_json::json!(false);
        entry["skipped"] =
            serde_json::json!(format!("no surface to build: {}", o.notes.join("; ")));
        built.entry = entry;
        return built;
    }
    let skeleton = match object_skeleton(o, &ExtractOptions::default()) {
        Ok(s) => s,
        Err(e) => {
            built.entry = fail(entry, e.kind(), format!("{file}: object \"{}\": {e}", o.id));
            return built;
        }
    };
    let name = format!("{file}#{}", o.id);
    let mut config = BuildingConfig::new(ModelRef {
        model: name.clone(),
        scale: None,
        tolerance: None,
    });
    if let Some(d) = detail {
        let source = DetailSource::Library(if d.starts_with("library:") {
            d.to_string()
        } else {
            format!("library:{d}")
        });
        config.assign = uniform_assignment(&skeleton, &source);
    }
    built.corners = skeleton.corners.len();
    let first = solve_building(&skeleton, &config, &name);
    if repeat > 1 {
        entry["timing"] = timing(started.elapsed(), repeat, || {
            let skeleton = object_skeleton(o, &ExtractOptions::default()).ok()?;
            solve_building(&skeleton, &config, &name)
                .ok()
                .map(|s| s.mesh.hash())
        });
        // every run gave the first run's mesh: a build that is not deterministic is a bug
        let hash = first.as_ref().ok().map(|s| s.mesh.hash());
        let same = entry["timing"]["hashes"] == serde_json::json!([hash]);
        entry["timing"]["deterministic"] = serde_json::json!(same);
        if let Some(t) = entry["timing"].as_object_mut() {
            t.remove("hashes");
        }
    }
    match first {
        Ok(solved) => {
            let report = crate::cmd_building::report(&skeleton, &solved);
            if let (Some(e), Some(r)) = (entry.as_object_mut(), report.as_object()) {
                e.extend(r.clone());
            }
            let has_mesh = !solved.mesh.triangles.is_empty();
            entry["built"] = serde_json::json!(has_mesh);
            built.corners_solved = solved.corners.iter().filter(|c| c.solved).count();
            built.closed = has_mesh && solved.verdict.closed_manifold;
            built.entry = entry;
            // only a mesh is written back (an empty one is said in the report)
            built.solved = has_mesh.then_some(solved);
        }
        Err(e) => {
            entry["corners"] = serde_json::json!(skeleton.corners.len());
            built.entry = fail(entry, cornerfold::ErrorKind::Unsolvable, e.to_string());
        }
    }
    built
}

/// `--repeat N`: the object built N times in all (extraction and building, the first run's
/// `first` included); the median, minimum and maximum in milliseconds, and the distinct mesh
/// hashes the runs gave (one, unless the build is not deterministic).
fn timing(
    first: std::time::Duration,
    repeat: usize,
    mut again: impl FnMut() -> Option<String>,
) -> serde_json::Value {
    let mut ms = vec![first.as_secs_f64() * 1e3];
    let mut hashes: Vec<Option<String>> = Vec::new();
    for _ in 1..repeat {
        let t = std::time::Instant::now();
        let h = again();
        ms.push(t.elapsed().as_secs_f64() * 1e3);
        if !hashes.contains(&h) {
            hashes.push(h);
        }
    }
    ms.sort_by(f64::total_cmp);
    serde_json::json!({"runs": ms.len(), "median_ms": ms[ms.len() / 2], "min_ms": ms[0], "max_ms": ms[ms.len() - 1], "hashes": hashes})
}

/// `f` over `items` on `threads` threads, results in the items' order.
fn par_map<T: Sync, R: Send>(items: &[T], threads: usize, f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let threads = threads.min(items.len()).max(1);
    let mut out: Vec<(usize, R)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(item) = items.get(i) else { break };
                        mine.push((i, f(item)));
                    }
                    mine
                })
            })
            .collect();
        // a panicking worker is a bug of ours: its objects are missing from the report,
        // and the count check below says so
        handles
            .into_iter()
            .filter_map(|h| h.join().ok())
            .flatten()
            .collect()
    });
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, r)| r).collect()
}

/// The report, written as the objects are built: `{"file", "objects": [...], "notes",
/// "summary"}`, one entry at a time, so a CityJSONSeq of a whole city keeps no list of
/// entries in memory (the summary is counted on the way).
struct Summary {
    out: Box<dyn Write>,
    objects: usize,
    built: usize,
    closed: usize,
    corners: usize,
    corners_solved: usize,
}

fn report_err(e: impl std::fmt::Display) -> String {
    format!("the report: {e}")
}

impl Summary {
    /// Start the report on stdout, or on stderr when stdout carries the written CityJSON.
    fn start(file: &str, to_stderr: bool) -> Result<Summary, String> {
        let mut out: Box<dyn Write> = if to_stderr {
            Box::new(std::io::stderr())
        } else {
            Box::new(std::io::BufWriter::new(std::io::stdout()))
        };
        let name = serde_json::to_string(file).map_err(report_err)?;
        write!(out, "{{\n  \"file\": {name},\n  \"objects\": [").map_err(report_err)?;
        Ok(Summary {
            out,
            objects: 0,
            built: 0,
            closed: 0,
            corners: 0,
            corners_solved: 0,
        })
    }

    fn add(&mut self, b: &Built) -> Result<(), String> {
        let text = serde_json::to_string_pretty(&b.entry).map_err(report_err)?;
        let indented = text.replace('\n', "\n    ");
        write!(
            self.out,
            "{}\n    {indented}",
            if self.objects == 0 { "" } else { "," }
        )
        .map_err(report_err)?;
        self.objects += 1;
        self.built += usize::from(b.entry["built"] == serde_json::json!(true));
        self.closed += usize::from(b.closed);
        self.corners += b.corners;
        self.corners_solved += b.corners_solved;
        Ok(())
    }

    fn finish(mut self, notes: &[String]) -> Result<(), String> {
        let notes = serde_json::to_string(notes).map_err(report_err)?;
        let summary = serde_json::json!({"objects": self.objects, "built": self.built, "closed": self.closed, "corners": self.corners, "corners_solved": self.corners_solved});
        let close = if self.objects == 0 { "]" } else { "\n  ]" };
        writeln!(
            self.out,
            "{close},\n  \"notes\": {notes},\n  \"summary\": {summary}\n}}"
        )
        .map_err(report_err)?;
        self.out.flush().map_err(report_err)
    }
}

pub fn run(args: &[String]) -> Result<(), String> {
    let o = parse_args(args)?;
    if o.path == "-" {
        let stdin = std::io::stdin();
        let mut input = stdin.lock();
        let mut first = Vec::new();
        // the first non-blank line decides: a whole JSON object is a CityJSONSeq header
        let mut skipped = 0;
        loop {
            let end = read_line_capped(&mut input, &mut first, "-", skipped + 1)? == 0;
            if end || first.iter().any(|b| !b.is_ascii_whitespace()) {
                break;
            }
            skipped += 1;
        }
        if cornerfold::is_cityjson_seq(&first) {
            return run_seq(&o, "-", first, skipped, &mut input);
        }
        let mut all = first;
        let limit = cornerfold::MAX_CITYJSON_BYTES as u64;
        std::io::Read::read_to_end(&mut std::io::Read::take(&mut input, limit + 1), &mut all)
            .map_err(|e| format!("-: {e}"))?;
        if all.len() as u64 > limit {
            return Err(format!("-: file: more than the limit of {limit} bytes (docs/formats.md \"Limits\"; stream a city as CityJSONSeq)"));
        }
        return run_file(&o, "-", &all);
    }
    if o.path.ends_with(".jsonl") {
        let f = std::fs::File::open(&o.path).map_err(|e| format!("{}: {e}", o.path))?;
        let mut input = std::io::BufReader::new(f);
        let mut first = Vec::new();
        read_line_capped(&mut input, &mut first, &o.path, 1)?;
        return run_seq(&o, &o.path.clone(), first, 0, &mut input);
    }
    // the size first: a file over the limit is refused before it is read
    let size = std::fs::metadata(&o.path)
        .map_err(|e| format!("{}: {e}", o.path))?
        .len();
    if size > cornerfold::MAX_CITYJSON_BYTES as u64 {
        return Err(format!("{}: file: {size} bytes exceed the limit of {} bytes (docs/formats.md \"Limits\"; stream a city as CityJSONSeq)", o.path, cornerfold::MAX_CITYJSON_BYTES));
    }
    let bytes = std::fs::read(&o.path).map_err(|e| format!("{}: {e}", o.path))?;
    run_file(&o, &o.path.clone(), &bytes)
}

fn run_file(o: &Options, file: &str, bytes: &[u8]) -> Result<(), String> {
    let model = cornerfold::read_cityjson(bytes, file, &o.read).map_err(|e| e.to_string())?;
    let built = par_map(&model.objects, o.threads, |obj| {
        build_object(obj, &model.frame, file, o.detail.as_deref(), o.repeat)
    });
    if built.len() != model.objects.len() {
        return Err("internal error: a worker thread panicked (please file an issue)".into());
    }
    write_single(o, &model.objects, &built, &model.frame, file)?;
    if let Some(out) = &o.cityjson {
        let surfaces = detailed_surfaces(&model.objects, &built);
        let text = cornerfold::write_cityjson(bytes, file, &surfaces).map_err(|e| e.to_string())?;
        write_out(out, text.as_bytes())?;
    }
    let mut summary = Summary::start(file, o.cityjson.as_deref() == Some("-"))?;
    for b in &built {
        summary.add(b)?;
    }
    summary.finish(&model.notes)
}

/// `--obj`, `--glb`, `--ifc`: the one object built, in the input's coordinates (the GLB,
/// whose positions are 32-bit floats, in the object's local frame, its origin reported).
fn write_single(
    o: &Options,
    objects: &[CityObjectSoup],
    built: &[Built],
    frame: &Frame,
    file: &str,
) -> Result<(), String> {
    if o.obj.is_none() && o.glb.is_none() && o.ifc.is_none() {
        return Ok(());
    }
    let solved: Vec<(&CityObjectSoup, &BuildingSolved)> = objects
        .iter()
        .zip(built)
        .filter_map(|(obj, b)| b.solved.as_ref().map(|s| (obj, s)))
        .collect();
    let [(obj, solved)] = solved.as_slice() else {
        return Err(format!("--obj/--glb/--ifc write one building, and {} were built: choose one with --object ID (--cityjson writes them all)", solved.len()));
    };
    if let Some(out) = &o.glb {
        write_out(out, &cornerfold::write_glb(&solved.mesh))?;
        eprintln!("cornerfold: {out}: in the local frame of object \"{}\", whose origin is {:?} in {file}'s coordinates", obj.id, obj.to_world(frame, glam::DVec3::ZERO).to_array());
    }
    let mut world = (*solved).clone();
    for p in &mut world.mesh.positions {
        *p = obj.to_world(frame, *p);
    }
    if let Some(out) = &o.obj {
        write_out(out, cornerfold::write_obj(&world.mesh).as_bytes())?;
    }
    if let Some(out) = &o.ifc {
        let (text, _) = cornerfold::building_ifc(
            &world,
            &format!("{file}#{}", obj.id),
            &crate::cmd_solve::out_name(out),
        )
        .map_err(|e| e.to_string())?;
        write_out(out, text.as_bytes())?;
    }
    Ok(())
}

fn write_out(out: &str, bytes: &[u8]) -> Result<(), String> {
    if out == "-" {
        let mut stdout = std::io::stdout().lock();
        return stdout
            .write_all(bytes)
            .and_then(|_| stdout.flush())
            .map_err(|e| format!("stdout: {e}"));
    }
    std::fs::write(out, bytes).map_err(|e| format!("{out}: {e}"))
}

/// One feature line: its objects built, and its line of the written CityJSONSeq.
struct FeatureDone {
    built: Vec<Built>,
    notes: Vec<String>,
    written: Option<String>,
}

/// `skipped`: blank lines before the metadata line.
fn run_seq(
    o: &Options,
    file: &str,
    first: Vec<u8>,
    skipped: usize,
    input: &mut dyn BufRead,
) -> Result<(), String> {
    if o.obj.is_some() || o.glb.is_some() || o.ifc.is_some() {
        return Err("--obj/--glb/--ifc write one building: with a CityJSONSeq use --cityjson OUT (or convert the one feature)".into());
    }
    let mut line_no = skipped + 1;
    let header =
        cornerfold::read_seq_header(&first, file, line_no, &o.read).map_err(|e| e.to_string())?;
    let mut out: Option<Box<dyn Write>> = match &o.cityjson {
        None => None,
        Some(p) if p == "-" => Some(Box::new(std::io::BufWriter::new(std::io::stdout()))),
        Some(p) => Some(Box::new(std::io::BufWriter::new(
            std::fs::File::create(p).map_err(|e| format!("{p}: {e}"))?,
        ))),
    };
    let out_name = o.cityjson.clone().unwrap_or_default();
    let io_err = |e: std::io::Error| format!("{out_name}: {e}");
    let mut summary = Summary::start(file, o.cityjson.as_deref() == Some("-"))?;
    let mut notes: Vec<String> = header.objects.notes.clone();
    if let Some(w) = out.as_mut() {
        let line =
            cornerfold::write_seq_header(&first, file, &header).map_err(|e| e.to_string())?;
        writeln!(w, "{line}").map_err(io_err)?;
    }
    // buildings on the metadata line itself (a one-line CityJSON file): a feature of their own
    if !header.objects.objects.is_empty() {
        let built = par_map(&header.objects.objects, o.threads, |obj| {
            build_object(obj, &header.frame, file, o.detail.as_deref(), o.repeat)
        });
        for b in &built {
            summary.add(b)?;
        }
        if let Some(w) = out.as_mut() {
            let surfaces = detailed_surfaces(&header.objects.objects, &built);
            let line = cornerfold::write_seq_feature(&header, &first, file, line_no, &surfaces)
                .map_err(|e| e.to_string())?;
            writeln!(w, "{line}").map_err(io_err)?;
        }
    }
    let batch = o.threads * BATCH_PER_THREAD;
    let mut done = false;
    while !done {
        let mut lines: Vec<(usize, Vec<u8>)> = Vec::with_capacity(batch);
        while lines.len() < batch {
            let mut line = Vec::new();
            line_no += 1;
            if read_line_capped(input, &mut line, file, line_no)? == 0 {
                done = true;
                break;
            }
            if line.iter().any(|b| !b.is_ascii_whitespace()) {
                lines.push((line_no, line));
            }
        }
        let results = par_map(&lines, o.threads, |(n, line)| {
            feature(o, &header, file, *n, line)
        });
        if results.len() != lines.len() {
            return Err("internal error: a worker thread panicked (please file an issue)".into());
        }
        for r in results {
            let r = r?;
            for b in &r.built {
                summary.add(b)?;
            }
            for n in r.notes {
                if !notes.contains(&n) {
                    notes.push(n);
                }
            }
            if let (Some(w), Some(line)) = (out.as_mut(), r.written) {
                writeln!(w, "{line}").map_err(io_err)?;
            }
        }
    }
    if let Some(w) = out.as_mut() {
        w.flush().map_err(io_err)?;
    }
    let found = summary.objects > 0;
    summary.finish(&notes)?;
    match &o.read.object {
        Some(id) if !found => Err(format!(
            "{file}: object \"{id}\": no Building or BuildingPart of this id in the file"
        )),
        _ => Ok(()),
    }
}

fn feature(
    o: &Options,
    header: &SeqHeader,
    file: &str,
    line_no: usize,
    line: &[u8],
) -> Result<FeatureDone, String> {
    let model = cornerfold::read_seq_feature(header, line, file, line_no, &o.read)
        .map_err(|e| e.to_string())?;
    let built: Vec<Built> = model
        .objects
        .iter()
        .map(|obj| build_object(obj, &header.frame, file, o.detail.as_deref(), o.repeat))
        .collect();
    let written = match &o.cityjson {
        None => None,
        Some(_) => {
            let surfaces = detailed_surfaces(&model.objects, &built);
            Some(
                cornerfold::write_seq_feature(header, line, file, line_no, &surfaces)
                    .map_err(|e| e.to_string())?,
            )
        }
    };
    Ok(FeatureDone {
        built,
        notes: model.notes,
        written,
    })
}
