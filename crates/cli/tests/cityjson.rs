//! `cornerfold building` on CityJSON: the real files of ../shared/realdata give one report
//! entry per building object, the same file as CityJSONSeq the same report, hostile files
//! a message and a non-zero exit (never a panic or a hang), and what is written validates
//! with cjval (the official validator's crate) and reads back with the same surfaces.

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use cornerfold::{extract, solve_building, BuildingConfig, ExtractOptions, ModelRef, ReadOptions};
use serde_json::{json, Value};

fn realdata(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/realdata")
        .join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cornerfold-cityjson-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

/// The CLI with `args` (and `stdin`), killed after 120 s: a hang fails the test.
fn cli(args: &[&str], stdin: Option<&[u8]>) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cornerfold"))
        .args(args)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the cornerfold binary starts");
    if let Some(bytes) = stdin {
        let mut pipe = child.stdin.take().expect("stdin");
        let bytes = bytes.to_vec();
        std::thread::spawn(move || pipe.write_all(&bytes));
    }
    let out_thread = {
        let mut o = child.stdout.take().expect("stdout");
        std::thread::spawn(move || {
            let mut s = String::new();
            std::io::Read::read_to_string(&mut o, &mut s).map(|_| s)
        })
    };
    let err_thread = {
        let mut e = child.stderr.take().expect("stderr");
        std::thread::spawn(move || {
            let mut s = String::new();
            std::io::Read::read_to_string(&mut e, &mut s).map(|_| s)
        })
    };
    let started = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("wait") {
            break s;
        }
        if started.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("cornerfold {args:?} did not finish in 120 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Run {
        code: status.code(),
        stdout: out_thread.join().unwrap().unwrap_or_default(),
        stderr: err_thread.join().unwrap().unwrap_or_default(),
    }
}

/// A CityJSON file as CityJSONSeq: the metadata line, then one feature per top-level
/// object with its children, vertices renumbered per feature (texture and material
/// references dropped, as a feature carries no appearance here).
fn to_seq(bytes: &[u8]) -> String {
    let doc: Value = serde_json::from_slice(bytes).expect("JSON");
    let header = json!({"type": "CityJSON", "version": doc["version"], "transform": doc["transform"], "CityObjects": {}, "vertices": []});
    let mut lines = vec![header.to_string()];
    let objects = doc["CityObjects"].as_object().expect("CityObjects");
    fn renumber(v: &Value, map: &mut Vec<(u64, u64)>) -> Value {
        match v {
            Value::Array(a) => Value::Array(a.iter().map(|x| renumber(x, map)).collect()),
            Value::Number(n) => {
                let old = n.as_u64().expect("index");
                let new = match map.iter().find(|(o, _)| *o == old) {
                    Some((_, n)) => *n,
                    None => {
                        map.push((old, map.len() as u64));
                        map.len() as u64 - 1
                    }
                };
                json!(new)
            }
            other => other.clone(),
        }
    }
    for (id, o) in objects {
        if o.get("parents").is_some() {
            continue;
        }
        let mut ids = vec![id.clone()];
        if let Some(children) = o["children"].as_array() {
            ids.extend(children.iter().filter_map(|c| c.as_str().map(String::from)));
        }
        let mut map = Vec::new();
        let mut city_objects = serde_json::Map::new();
        for k in &ids {
            let mut obj = objects[k].clone();
            if let Some(gs) = obj.get_mut("geometry").and_then(Value::as_array_mut) {
                for g in gs {
                    let b = renumber(&g["boundaries"], &mut map);
                    g["boundaries"] = b;
                    if let Some(m) = g.as_object_mut() {
                        m.remove("texture");
                        m.remove("material");
                    }
                }
            }
            city_objects.insert(k.clone(), obj);
        }
        let vertices: Vec<Value> = map
            .iter()
            .map(|(old, _)| doc["vertices"][*old as usize].clone())
            .collect();
        lines.push(json!({"type": "CityJSONFeature", "id": id, "CityObjects": city_objects, "vertices": vertices}).to_string());
    }
    lines.join("\n") + "\n"
}

fn report(run: &Run) -> Value {
    assert_eq!(run.code, Some(0), "stderr: {}", run.stderr);
    serde_json::from_str(&run.stdout)
        .unwrap_or_else(|e| panic!("report is JSON: {e}\n{}", run.stdout))
}

/// Every entry by id, without what names the input's form.
fn entries(r: &Value) -> std::collections::BTreeMap<String, Value> {
    r["objects"]
        .as_array()
        .expect("objects")
        .iter()
        .map(|o| (o["id"].as_str().expect("id").to_string(), o.clone()))
        .collect()
}

#[test]
fn each_real_file_gives_one_entry_per_building_object_and_its_sequence_the_same() {
    for (name, objects) in [("den-haag.city.json", 12), ("rotterdam.city.json", 16)] {
        let path = realdata(name);
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let r = report(&cli(&["building", path.to_str().unwrap()], None));
        let doc: Value = serde_json::from_slice(&bytes).unwrap();
        let buildings = doc["CityObjects"]
            .as_object()
            .unwrap()
            .values()
            .filter(|o| o["type"] == "Building" || o["type"] == "BuildingPart")
            .count();
        assert_eq!(buildings, objects);
        assert_eq!(r["objects"].as_array().unwrap().len(), objects, "{name}");
        assert_eq!(r["summary"]["objects"], json!(objects));
        // the summary adds up what the entries say
        let sum = |key: &str| {
            r["objects"]
                .as_array()
                .unwrap()
                .iter()
                .map(|o| o[key].as_u64().unwrap_or(0))
                .sum::<u64>()
        };
        assert_eq!(r["summary"]["corners"].as_u64(), Some(sum("corners")));
        assert_eq!(
            r["summary"]["corners_solved"].as_u64(),
            Some(sum("corners_solved"))
        );
        let built = r["objects"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|o| o["built"] == json!(true))
            .count() as u64;
        assert_eq!(r["summary"]["built"].as_u64(), Some(built));
        for o in r["objects"].as_array().unwrap() {
            // an object not built says why
            assert!(
                o["built"] == json!(true)
                    || o["error"]["message"].is_string()
                    || o["skipped"].is_string()
                    || o["corners_failed"]
                        .as_array()
                        .is_some_and(|f| !f.is_empty()),
                "{o}"
            );
        }
        // the same model as CityJSONSeq, from a file and from stdin
        let seq = to_seq(&bytes);
        let seq_path = scratch(&name.replace(".json", ".jsonl"));
        std::fs::write(&seq_path, &seq).unwrap();
        let from_file = report(&cli(&["building", seq_path.to_str().unwrap()], None));
        let from_stdin = report(&cli(&["building", "-"], Some(seq.as_bytes())));
        // the entries without what names the input: its path (in messages) and the notes
        let strip = |m: std::collections::BTreeMap<String, Value>,
                     file: &str|
         -> std::collections::BTreeMap<String, Value> {
            m.into_iter()
                .map(|(k, mut v)| {
                    v.as_object_mut().unwrap().remove("notes");
                    let text = v
                        .to_string()
                        .replace(&format!("{file}:"), "FILE:")
                        .replace(&format!("{file}#"), "FILE#");
                    (k, serde_json::from_str(&text).unwrap())
                })
                .collect()
        };
        let (p, s) = (path.to_str().unwrap(), seq_path.to_str().unwrap());
        assert_eq!(
            strip(entries(&from_file), s),
            strip(entries(&r), p),
            "{name} as CityJSONSeq"
        );
        assert_eq!(
            strip(entries(&from_stdin), "-"),
            strip(entries(&r), p),
            "{name} as CityJSONSeq on stdin"
        );
        assert_eq!(from_file["summary"], r["summary"]);
        // one thread gives the same report as all of them
        let one = report(&cli(
            &["building", path.to_str().unwrap(), "--threads", "1"],
            None,
        ));
        assert_eq!(one["objects"], r["objects"]);
    }
}

#[test]
fn one_object_by_id_and_a_missing_one() {
    let path = realdata("rotterdam.city.json");
    let id = "{DE77E78F-B110-43D2-A55C-8B61911192DE}";
    let r = report(&cli(
        &["building", path.to_str().unwrap(), "--object", id],
        None,
    ));
    assert_eq!(r["objects"].as_array().unwrap().len(), 1);
    assert_eq!(r["objects"][0]["id"], json!(id));
    let run = cli(
        &["building", path.to_str().unwrap(), "--object", "nope"],
        None,
    );
    assert_eq!(run.code, Some(2));
    assert!(run.stderr.contains("object \"nope\""), "{}", run.stderr);
}

/// `--repeat N` (the benchmark's per-building time): every object with a skeleton is timed
/// over N runs that all gave the first run's mesh, and the report is otherwise the same.
#[test]
fn repeat_times_every_object_and_changes_nothing_else() {
    let path = realdata("den-haag.city.json");
    let p = path.to_str().unwrap();
    let once = report(&cli(&["building", p, "--threads", "1"], None));
    let mut timed = report(&cli(
        &["building", p, "--threads", "1", "--repeat", "3"],
        None,
    ));
    let mut n = 0;
    for o in timed["objects"].as_array_mut().unwrap() {
        if o.get("corners").is_some() {
            let t = o["timing"].clone();
            assert_eq!(t["runs"], json!(3), "{t}");
            assert_eq!(t["deterministic"], json!(true), "{t}");
            let (lo, mid, hi) = (
                t["min_ms"].as_f64().unwrap(),
                t["median_ms"].as_f64().unwrap(),
                t["max_ms"].as_f64().unwrap(),
            );
            assert!(0.0 < lo && lo <= mid && mid <= hi, "{t}");
            n += 1;
        }
        o.as_object_mut().unwrap().remove("timing");
    }
    assert!(n > 0);
    assert_eq!(timed["objects"], once["objects"]);
    let bad = cli(&["building", p, "--repeat", "0"], None);
    assert_eq!(bad.code, Some(2));
    assert!(bad.stderr.contains("--repeat"), "{}", bad.stderr);
}

/// A small valid CityJSON 2.0 cube to spoil.
fn cube() -> String {
    r#"{"type":"CityJSON","version":"2.0","transform":{"scale":[0.001,0.001,0.001],"translate":[85000.0,446000.0,0.0]},
"CityObjects":{"b1":{"type":"Building","geometry":[{"type":"Solid","lod":"2","boundaries":[[
[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]]}]}},
"vertices":[[0,0,0],[10000,0,0],[10000,10000,0],[0,10000,0],[0,0,10000],[10000,0,10000],[10000,10000,10000],[0,10000,10000]]}"#
        .to_string()
}

#[test]
fn hostile_files_end_with_a_message_and_a_non_zero_exit() {
    let deep = format!(
        r#"{{"type":"CityJSON","version":"2.0","CityObjects":{{"b":{{"type":"Building","geometry":{}"#,
        "[".repeat(100_000)
    );
    let cases: Vec<(&str, String, &str)> = vec![
        ("another version", cube().replace("\"2.0\"", "\"3.0\""), "CityJSON \"3.0\" is not read"),
        ("vertex index out of range", cube().replace("[[0,3,2,1]]", "[[0,3,2,9999]]"), "object \"b1\", geometry 0, boundary [0][0][0]: vertex index 9999 out of range (8 vertices)"),
        ("scale of 1e308", cube().replace("[0.001,0.001,0.001]", "[1e308,1e308,1e308]"), "transform.scale[0]: 1e308 is not a scale"),
        ("translate of 1e308", cube().replace("[85000.0,446000.0,0.0]", "[1e308,1e308,1e308]"), "transform.translate[0]"),
        ("truncated", cube()[..200].to_string(), "the JSON ends early"),
        ("100,000 nested brackets", deep, "nested deeper than 128 levels"),
        ("not JSON", "v 0 0 0\n".into(), ": line 1, column 1"),
    ];
    for (what, text, expected) in &cases {
        let path = scratch("h.city.json");
        std::fs::write(&path, text).unwrap();
        for run in [
            cli(&["building", path.to_str().unwrap()], None),
            cli(&["building", "-"], Some(text.as_bytes())),
        ] {
            assert_eq!(
                run.code,
                Some(2),
                "{what}: stdout {} stderr {}",
                run.stdout,
                run.stderr
            );
            assert!(run.stderr.contains(expected), "{what}: {}", run.stderr);
            assert!(!run.stderr.contains("panicked"), "{what}: {}", run.stderr);
        }
    }
    // over the size limit: a sparse file, refused before it is read
    let path = scratch("big.city.json");
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(cornerfold::MAX_CITYJSON_BYTES as u64 + 1)
        .unwrap();
    drop(f);
    let run = cli(&["building", path.to_str().unwrap()], None);
    assert_eq!(run.code, Some(2), "{}", run.stderr);
    assert!(
        run.stderr.contains("exceed the limit of 268435456 bytes"),
        "{}",
        run.stderr
    );
    let _ = std::fs::remove_file(&path);
    // a hostile line in a sequence names its line
    let seq = format!(
        "{}\n{}\n",
        r#"{"type":"CityJSON","version":"2.0","CityObjects":{},"vertices":[]}"#,
        r#"{"type":"CityJSONFeature","id":"b","CityObjects":{"b":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"2","boundaries":[[[0,1,5]]]}]}},"vertices":[[0,0,0],[1,0,0]]}"#
    );
    let run = cli(&["building", "-"], Some(seq.as_bytes()));
    assert_eq!(run.code, Some(2));
    assert!(run.stderr.contains("-: line 2: object \"b\", geometry 0, boundary [0][0]: vertex index 5 out of range (2 vertices)"), "{}", run.stderr);
}

fn assert_valid(text: &str, what: &str) {
    let v = cjval::CJValidator::from_str(text);
    let summary = v.validate();
    let errors: Vec<String> = summary
        .iter()
        .filter(|(_, s)| s.has_errors() && !s.is_warning())
        .map(|(k, s)| format!("{k}: {s}"))
        .collect();
    assert!(v.is_valid(), "{what} does not validate: {errors:?}");
}

#[test]
fn cjval_accepts_the_den_haag_input() {
    let text = std::fs::read_to_string(realdata("den-haag.city.json")).unwrap();
    assert_valid(&text, "den-haag.city.json");
    // and it tells a broken file apart (the check can fail): a vertex index out of range
    let mut doc: Value = serde_json::from_str(&text).unwrap();
    doc["CityObjects"]["GUID_3D7D60B9-8F3A-4D3B-A3E5-CD9B5565A5B2"]["geometry"][0]["boundaries"]
        [0][0][0][0] = json!(99_918);
    let broken = doc.to_string();
    assert!(!cjval::CJValidator::from_str(&broken).is_valid());
}

#[test]
fn written_cityjson_validates_and_reads_back_with_the_same_surfaces() {
    for name in ["den-haag.city.json", "rotterdam.city.json"] {
        let path = realdata(name);
        let bytes = std::fs::read(&path).unwrap();
        let model = cornerfold::read_cityjson(&bytes, name, &ReadOptions::default()).unwrap();
        let mut written = Vec::new();
        for o in &model.objects {
            let Ok(skeleton) = extract(&o.soup, &ExtractOptions::default()) else {
                continue;
            };
            let config = BuildingConfig::new(ModelRef {
                model: o.id.clone(),
                scale: None,
                tolerance: None,
            });
            let Ok(solved) = solve_building(&skeleton, &config, &o.id) else {
                continue;
            };
            if solved.mesh.triangles.is_empty() {
                continue;
            }
            written.push(cornerfold::detailed_surface(o, &solved));
        }
        assert!(
            !written.is_empty(),
            "{name}: some building is built (else there is nothing to write back)"
        );
        let text = cornerfold::write_cityjson(&bytes, name, &written).unwrap();
        assert_valid(&text, &format!("{name} written"));
        let back = cornerfold::read_cityjson(
            text.as_bytes(),
            "back.city.json",
            &ReadOptions {
                detailed: true,
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(back.version, "2.0");
        for d in &written {
            let o = back
                .objects
                .iter()
                .find(|o| o.id == d.id)
                .unwrap_or_else(|| panic!("{} read back", d.id));
            let (want, got) = (d.semantic_areas(), o.semantic_areas());
            assert_eq!(
                want.iter().map(|w| (&w.0, w.1)).collect::<Vec<_>>(),
                got.iter().map(|g| (&g.0, g.1)).collect::<Vec<_>>(),
                "{name} {}",
                d.id
            );
            for (w, g) in want.iter().zip(&got) {
                // the output grid is 0.1 mm: areas agree to its rounding
                assert!(
                    (w.2 - g.2).abs() <= 1e-3 * w.2.max(1.0),
                    "{name} {} {}: {} vs {}",
                    d.id,
                    w.0,
                    w.2,
                    g.2
                );
            }
            // in the input's coordinates: the same place as the input object
            let input = model.objects.iter().find(|i| i.id == d.id).unwrap();
            let a = input.to_world(&model.frame, glam::DVec3::ZERO);
            let b = o.to_world(&back.frame, glam::DVec3::ZERO);
            assert!((a - b).length() < 50.0, "{}: {a} vs {b}", d.id);
        }
        // the input geometry is still there and still read by default, exactly
        let again =
            cornerfold::read_cityjson(text.as_bytes(), "back.city.json", &ReadOptions::default())
                .unwrap();
        assert_eq!(again.objects.len(), model.objects.len());
        for (a, b) in model.objects.iter().zip(&again.objects) {
            assert_eq!(a.semantic_areas().len(), b.semantic_areas().len());
            for (p, q) in a.soup.positions.iter().zip(&b.soup.positions) {
                let (wp, wq) = (a.to_world(&model.frame, *p), b.to_world(&again.frame, *q));
                assert!((wp - wq).length() < 1e-6, "{}: {wp} vs {wq}", a.id);
            }
        }
    }
}

#[test]
fn the_cli_writes_cityjson_and_cityjsonseq_that_validate() {
    for name in ["den-haag.city.json", "rotterdam.city.json"] {
        let path = realdata(name);
        let out = scratch(&format!("out-{name}"));
        let r = report(&cli(
            &[
                "building",
                path.to_str().unwrap(),
                "--cityjson",
                out.to_str().unwrap(),
            ],
            None,
        ));
        let text = std::fs::read_to_string(&out).unwrap();
        assert_valid(&text, &format!("{name} by the CLI"));
        let doc: Value = serde_json::from_str(&text).unwrap();
        let built = r["summary"]["built"].as_u64().unwrap() as usize;
        let added = doc["CityObjects"]
            .as_object()
            .unwrap()
            .values()
            .filter(|o| o["attributes"][cornerfold::DETAILED_GEOMETRY_ATTRIBUTE].is_u64())
            .count();
        assert_eq!(added, built, "{name}: one added geometry per built object");
        // CityJSONSeq in, CityJSONSeq out (on stdout; the report then goes to stderr)
        let seq = to_seq(&std::fs::read(&path).unwrap());
        let run = cli(&["building", "-", "--cityjson", "-"], Some(seq.as_bytes()));
        assert_eq!(run.code, Some(0), "{}", run.stderr);
        let lines: Vec<&str> = run.stdout.lines().collect();
        assert_eq!(lines.len(), seq.lines().count());
        let header: Value = serde_json::from_str(lines[0]).unwrap();
        assert_eq!(header["version"], json!("2.0"));
        let mut features = 0;
        for line in &lines[1..] {
            let mut v = cjval::CJValidator::from_str(lines[0]);
            v.from_str_cjfeature(line).unwrap();
            assert!(
                v.is_valid(),
                "{name}: a written feature does not validate: {:?}",
                v.validate()
                    .iter()
                    .filter(|(_, s)| s.has_errors())
                    .map(|(k, s)| format!("{k}: {s}"))
                    .collect::<Vec<_>>()
            );
            features += 1;
        }
        assert!(features > 0);
        let report: Value = serde_json::from_str(&run.stderr)
            .unwrap_or_else(|e| panic!("report on stderr: {e}: {}", run.stderr));
        assert_eq!(report["summary"], r["summary"]);
    }
}

#[test]
fn a_one_point_zero_file_without_transform_is_written_as_valid_two_point_zero() {
    let seed = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fuzz/seeds/cityjson/hole-multisurface-1.0.city.json");
    let bytes = std::fs::read(&seed).unwrap();
    let text = cornerfold::write_cityjson(&bytes, "hole.city.json", &[]).unwrap();
    assert_valid(&text, "the 1.0 seed written as 2.0");
    let doc: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(doc["CityObjects"]["p"]["geometry"][0]["lod"], json!("1"));
    assert_eq!(doc["transform"]["scale"], json!([0.0001, 0.0001, 0.0001]));
    // 4 m → 40000 grid units of 0.1 mm
    assert_eq!(doc["vertices"][2], json!([40000, 40000, 0]));
    let back = cornerfold::read_cityjson(text.as_bytes(), "back", &ReadOptions::default()).unwrap();
    let first = cornerfold::read_cityjson(&bytes, "hole", &ReadOptions::default()).unwrap();
    assert_eq!(
        back.objects[0].semantic_areas(),
        first.objects[0].semantic_areas()
    );
}
