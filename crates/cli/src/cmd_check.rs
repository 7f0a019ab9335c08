//! `cornerfold check FILE`: validate a corner configuration (solved first) or an OBJ
//! mesh, print the validator's report as JSON, fail when an invariant fails.
//! An OBJ mesh has no step log: boundary, buildability and sweep-plane checks are left
//! out (the report says `null` / `checked: false`).

use cornerfold::Mesh;

const USAGE: &str = "usage: cornerfold check FILE [--log LOG.json] [--obj OUT.obj] (FILE: a corner configuration .json or a mesh .obj; --log/--obj write what a configuration gave, also when it fails, for diagnosis)";

pub fn run(args: &[String]) -> Result<(), String> {
    let path = args.first().ok_or(USAGE)?;
    let option = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|k| args.get(k + 1))
    };
    let (log_out, obj_out) = (option("--log"), option("--obj"));
    let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    let is_obj = path.to_ascii_lowercase().ends_with(".obj")
        || bytes.iter().find(|b| !b.is_ascii_whitespace()) != Some(&b'{');
    let report = if is_obj {
        let soup =
            cornerfold::read_obj(&bytes, path, cornerfold::Unit::M).map_err(|e| e.to_string())?;
        let mesh = Mesh {
            positions: soup.positions,
            triangles: soup.triangles,
            ..Mesh::default()
        };
        cornerfold::validate(&mesh, None, None, &cornerfold::Params::default())
    } else {
        let config = cornerfold::parse_corner_config(&bytes, path).map_err(|e| e.to_string())?;
        let config = crate::cmd_skeleton::resolve_config(config, path)?;
        let solved = cornerfold::solve_config_unchecked(&config, path)
            .map_err(|e| format!("{path}: {e}"))?;
        if let Some(out) = log_out {
            let text =
                serde_json::to_string_pretty(&solved.log).map_err(|e| format!("JSON: {e}"))?;
            std::fs::write(out, text).map_err(|e| format!("{out}: {e}"))?;
        }
        if let Some(out) = obj_out {
            std::fs::write(out, cornerfold::write_obj(&solved.mesh))
                .map_err(|e| format!("{out}: {e}"))?;
        }
        solved.report
    };
    println!(
        "{}",
        serde_json::to_string_pretty(&report).map_err(|e| format!("JSON: {e}"))?
    );
    if report.ok() {
        Ok(())
    } else {
        let names: Vec<&str> = report.failures.iter().map(|f| f.check()).collect();
        Err(format!("{path}: invariants fail: {}", names.join(", ")))
    }
}
