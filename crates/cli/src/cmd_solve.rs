//! `cornerfold solve CONFIG.json [--obj OUT.obj] [--glb OUT.glb] [--ifc OUT.ifc] [--log LOG.json]
//! [--report REPORT.json]`: solve and validate a corner, write what was asked for and
//! print a JSON summary (vertices, triangles, steps, mesh hash, cap share).

const USAGE: &str = "usage: cornerfold solve CONFIG.json [--obj OUT.obj] [--glb OUT.glb] [--ifc OUT.ifc] [--log LOG.json] [--report REPORT.json]";

pub fn run(args: &[String]) -> Result<(), String> {
    let mut config_path = None;
    let (mut obj, mut glb, mut ifc, mut log, mut report) = (None, None, None, None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let slot = match a.as_str() {
            "--obj" => &mut obj,
            "--glb" => &mut glb,
            "--ifc" => &mut ifc,
            "--log" => &mut log,
            "--report" => &mut report,
            s if s.starts_with("--") => return Err(format!("unknown option {s}\n{USAGE}")),
            _ if config_path.is_none() => {
                config_path = Some(a.clone());
                continue;
            }
            _ => return Err(USAGE.into()),
        };
        *slot = Some(it.next().ok_or(USAGE)?.clone());
    }
    let path = config_path.ok_or(USAGE)?;
    let bytes = std::fs::read(&path).map_err(|e| format!("{path}: {e}"))?;
    let config = cornerfold::parse_corner_config(&bytes, &path).map_err(|e| e.to_string())?;
    let config = crate::cmd_skeleton::resolve_config(config, &path)?;
    let solved = cornerfold::solve_config(&config, &path).map_err(|e| format!("{path}: {e}"))?;
    let write = |out: &Option<String>, bytes: &[u8]| -> Result<(), String> {
        match out {
            Some(p) => std::fs::write(p, bytes).map_err(|e| format!("{p}: {e}")),
            None => Ok(()),
        }
    };
    write(&obj, cornerfold::write_obj(&solved.mesh).as_bytes())?;
    write(&glb, &cornerfold::write_glb(&solved.mesh))?;
    if let Some(out) = &ifc {
        let (text, _) = cornerfold::corner_ifc(&config, &solved, &path, &out_name(out))
            .map_err(|e| format!("{path}: {e}"))?;
        write(&ifc, text.as_bytes())?;
    }
    let pretty = |r: serde_json::Result<String>| r.map_err(|e| format!("JSON: {e}"));
    write(
        &log,
        pretty(serde_json::to_string_pretty(&solved.log))?.as_bytes(),
    )?;
    write(
        &report,
        pretty(serde_json::to_string_pretty(&solved.report))?.as_bytes(),
    )?;
    let summary = serde_json::json!({
        "file": path,
        "vertices": solved.mesh.positions.len(),
        "triangles": solved.mesh.triangles.len(),
        "steps": solved.log.steps.len(),
        "hash": solved.mesh.hash(),
        "ok": solved.report.ok(),
        "cap_area_share": solved.report.faithfulness.cap_area_share,
    });
    println!("{summary}");
    Ok(())
}

/// The file name of an output path (the IFC header's FILE_NAME: no directories).
pub fn out_name(path: &str) -> String {
    std::path::Path::new(path)
        .file_name()
        .map_or(path.into(), |n| n.to_string_lossy().into_owned())
}
