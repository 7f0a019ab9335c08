//! `cornerfold building MODEL.obj [--config OUT.json] [--use CONFIG.json] [--detail NAME]
//! [--obj OUT.obj] [--glb OUT.glb] [--ifc OUT.ifc]`: solve a whole building (every corner, the edge
//! sweeps, the face interiors) and print a JSON summary: corners solved / failed with
//! reasons, edges and faces not built, vertices, triangles, χ, the validator's verdict.

use cornerfold::{
    is_narrow_part, parse_building_config, solve_building, uniform_assignment, BuildingConfig,
    BuildingSkeleton, BuildingSolved, DetailSource, ExtractOptions, ModelRef, Unit,
};

const USAGE: &str = "usage: cornerfold building MODEL.obj|FILE.city.json|FILE.city.jsonl|- [--scale m|cm|mm] [--use CONFIG.json] [--detail NAME] [--config OUT.json] [--obj OUT.obj] [--glb OUT.glb] [--ifc OUT.ifc]";

/// The report of one solved building: what `building MODEL.obj` prints and what each
/// entry of a CityJSON model's report holds.
pub fn report(skeleton: &BuildingSkeleton, solved: &BuildingSolved) -> serde_json::Value {
    serde_json::json!({
        "corners": skeleton.corners.len(),
        "corners_solved": solved.corners.iter().filter(|o| o.solved).count(),
        "corners_failed": solved.corners.iter().filter(|o| !o.solved).map(|o| serde_json::json!({"corner": o.corner, "kind": o.kind, "message": o.message})).collect::<Vec<_>>(),
        "not_built": solved.messages,
        // Edges the default gave the plain layer because a face beside them is narrower
        // than their details side by side (docs/ALGORITHM.md §13, "A narrow part").
        "narrow_parts": solved.assign.iter().filter(|a| is_narrow_part(a)).map(|a| serde_json::json!({"edge": a.edge, "reason": a.reason})).collect::<Vec<_>>(),
        // Face interiors built as the model warps them, one planar triangle each
        // (docs/ALGORITHM.md, "A warped face").
        "faceted_faces": solved.faceted,
        "vertices": solved.verdict.vertices,
        "triangles": solved.verdict.triangles,
        "euler_characteristic": solved.verdict.euler_characteristic,
        "boundary_edges": solved.verdict.boundary_edges,
        "closed_manifold": solved.verdict.closed_manifold,
        "ok": solved.verdict.ok,
        "failures": solved.verdict.failures,
        "hash": solved.mesh.hash(),
        "components": solved.verdict.components,
        "corner_d": solved.corners.iter().map(|o| o.d).collect::<Vec<_>>(),
    })
}

pub fn run(args: &[String]) -> Result<(), String> {
    // a CityJSON model (or `-`): every building of it (cmd_cityjson)
    if args
        .first()
        .is_some_and(|a| crate::cmd_cityjson::is_cityjson_path(a))
    {
        return crate::cmd_cityjson::run(args);
    }
    let mut model = None;
    let (mut config_out, mut use_config, mut detail, mut obj, mut glb, mut scale) =
        (None, None, None, None, None, None);
    let mut repeat = None;
    let mut ifc = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let slot = match a.as_str() {
            "--config" => &mut config_out,
            "--use" => &mut use_config,
            "--detail" => &mut detail,
            "--obj" => &mut obj,
            "--glb" => &mut glb,
            "--ifc" => &mut ifc,
            "--scale" => &mut scale,
            "--repeat" => &mut repeat,
            s if s.starts_with("--") => return Err(format!("unknown option {s}\n{USAGE}")),
            _ if model.is_none() => {
                model = Some(a.clone());
                continue;
            }
            _ => return Err(USAGE.into()),
        };
        *slot = Some(it.next().ok_or(USAGE)?.clone());
    }
    let path: String = model.ok_or(USAGE)?;
    let mut config = match &use_config {
        Some(p) => {
            let bytes = std::fs::read(p).map_err(|e| format!("{p}: {e}"))?;
            parse_building_config(&bytes, p).map_err(|e| e.to_string())?
        }
        None => BuildingConfig::new(ModelRef {
            model: path.clone(),
            scale: scale.clone(),
            tolerance: None,
        }),
    };
    let unit_text = config
        .skeleton
        .scale
        .clone()
        .or(scale)
        .unwrap_or_else(|| "m".into());
    let unit =
        Unit::parse(&unit_text).ok_or(format!("--scale: \"{unit_text}\" is not m, cm or mm"))?;
    let options = ExtractOptions {
        tolerance: config.skeleton.tolerance,
        ..ExtractOptions::default()
    };
    let skeleton = crate::cmd_skeleton::load(&path, unit, &options, false)?;
    if let Some(name) = &detail {
        let source = DetailSource::Library(if name.starts_with("library:") {
            name.clone()
        } else {
            format!("library:{name}")
        });
        config.assign = uniform_assignment(&skeleton, &source);
    }
    let started = std::time::Instant::now();
    let solved = solve_building(&skeleton, &config, &path).map_err(|e| e.to_string())?;
    let mut runs_ms = vec![started.elapsed().as_secs_f64() * 1e3];
    // --repeat N: solve N times in all and report the median (the benchmark, scripts/bench.mjs).
    let n: usize = match &repeat {
        Some(r) => r
            .parse()
            .ok()
            .filter(|&n| n >= 1)
            .ok_or(format!("--repeat: \"{r}\" is not a count ≥ 1"))?,
        None => 1,
    };
    for _ in 1..n {
        let t = std::time::Instant::now();
        let again = solve_building(&skeleton, &config, &path).map_err(|e| e.to_string())?;
        runs_ms.push(t.elapsed().as_secs_f64() * 1e3);
        if again.mesh.hash() != solved.mesh.hash() {
            return Err(
                "the building solved twice gave different meshes (non-deterministic)".into(),
            );
        }
    }
    runs_ms.sort_by(f64::total_cmp);
    let write = |out: &Option<String>, bytes: &[u8]| -> Result<(), String> {
        match out {
            Some(p) => std::fs::write(p, bytes).map_err(|e| format!("{p}: {e}")),
            None => Ok(()),
        }
    };
    let mut written = config.clone();
    written.assign = solved.assign.clone();
    written.overrides.clear();
    let json = |v: serde_json::Result<String>| v.map_err(|e| format!("JSON: {e}"));
    write(
        &config_out,
        json(serde_json::to_string_pretty(&written))?.as_bytes(),
    )?;
    write(&obj, cornerfold::write_obj(&solved.mesh).as_bytes())?;
    write(&glb, &cornerfold::write_glb(&solved.mesh))?;
    if let Some(out) = &ifc {
        let (text, _) = cornerfold::building_ifc(&solved, &path, &crate::cmd_solve::out_name(out))
            .map_err(|e| e.to_string())?;
        write(&ifc, text.as_bytes())?;
    }
    let mut summary = report(&skeleton, &solved);
    summary["file"] = serde_json::json!(path);
    summary["timing"] = serde_json::json!(repeat.as_ref().map(|_| serde_json::json!({"runs": runs_ms.len(), "median_ms": runs_ms[runs_ms.len() / 2], "min_ms": runs_ms[0], "max_ms": runs_ms[runs_ms.len() - 1]})));
    println!("{}", json(serde_json::to_string_pretty(&summary))?);
    Ok(())
}
