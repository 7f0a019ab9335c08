//! `cornerfold check FILE`: validate a corner configuration (solved first) or an OBJ
//! mesh, print the validator's report as JSON, fail when an invariant fails.
//! An OBJ mesh has no step log: boundary, buildability and sweep-plane checks are left
//! out (the report says `null` / `checked: false`).

use cornerfold::solution::Mesh;
use glam::DVec3;

const USAGE: &str = "usage: cornerfold check FILE (a corner configuration .json or a mesh .obj)";

pub fn run(args: &[String]) -> Result<(), String> {
    let path = args.first().ok_or(USAGE)?;
    let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    let is_obj = path.to_ascii_lowercase().ends_with(".obj") || bytes.iter().find(|b| !b.is_ascii_whitespace()) != Some(&b'{');
    let report = if is_obj {
        let text = String::from_utf8(bytes).map_err(|e| format!("{path}: not UTF-8 text: {e}"))?;
        let mesh = read_obj_mesh(&text, path)?;
        cornerfold::validate::validate(&mesh, None, None, &cornerfold::config::Params::default())
    } else {
        let config = cornerfold::config::parse_corner_config(&bytes, path).map_err(|e| e.to_string())?;
        cornerfold::solve_config_unchecked(&config, path).map_err(|e| format!("{path}: {e}"))?.report
    };
    println!("{}", serde_json::to_string_pretty(&report).map_err(|e| format!("JSON: {e}"))?);
    if report.ok() {
        Ok(())
    } else {
        let names: Vec<&str> = report.failures.iter().map(|f| f.check()).collect();
        Err(format!("{path}: invariants fail: {}", names.join(", ")))
    }
}

/// Vertices and faces of an OBJ (polygons fanned into triangles); other statements are
/// ignored. Errors name the file and the line.
fn read_obj_mesh(text: &str, path: &str) -> Result<Mesh, String> {
    let mut mesh = Mesh::default();
    for (n, line) in text.lines().enumerate() {
        let at = |m: &str| format!("{path}: line {}: {m}", n + 1);
        let mut it = line.split_whitespace();
        match it.next() {
            Some("v") => {
                let c: Vec<f64> = it.take(3).map(|x| x.parse::<f64>()).collect::<Result<_, _>>().map_err(|e| at(&format!("bad coordinate: {e}")))?;
                if c.len() < 3 || c.iter().any(|x| !x.is_finite()) {
                    return Err(at("a vertex needs three finite coordinates"));
                }
                mesh.positions.push(DVec3::new(c[0], c[1], c[2]));
            }
            Some("f") => {
                let mut face = Vec::new();
                for item in it {
                    let first = item.split('/').next().unwrap_or("");
                    let i: i64 = first.parse().map_err(|_| at(&format!("bad vertex reference {item:?}")))?;
                    let count = mesh.positions.len() as i64;
                    let index = if i < 0 { count + i } else { i - 1 };
                    if index < 0 || index >= count {
                        return Err(at(&format!("vertex {i} does not exist ({count} so far)")));
                    }
                    face.push(index as u32);
                }
                if face.len() < 3 {
                    return Err(at("a face needs at least three vertices"));
                }
                for k in 1..face.len() - 1 {
                    mesh.triangles.push([face[0], face[k], face[k + 1]]);
                }
            }
            _ => {}
        }
    }
    Ok(mesh)
}
