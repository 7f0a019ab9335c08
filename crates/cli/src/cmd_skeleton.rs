//! `cornerfold skeleton MODEL.obj [--scale m|cm|mm] [--tolerance X]`: the building
//! skeleton of a conceptual model as JSON (§9.1), and the model form of a configuration's
//! skeleton (`{"model": ..., "corner": k}`) resolved to its explicit form for `solve`.

use cornerfold::{
    extract, read_obj, BuildingSkeleton, ExplicitSkeleton, ExtractOptions, ModelCorner, Unit,
};

pub const USAGE: &str = "skeleton MODEL.obj [--scale m|cm|mm] [--tolerance METRES] [--timing]";

pub fn run(args: &[String]) -> Result<(), String> {
    let mut path: Option<&str> = None;
    let mut unit = Unit::M;
    let mut options = ExtractOptions::default();
    let mut timing = false;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--scale" => {
                let v = args.get(i + 1).ok_or("--scale needs m, cm or mm")?;
                unit =
                    Unit::parse(v).ok_or_else(|| format!("--scale: '{v}' is not m, cm or mm"))?;
                i += 2;
            }
            "--tolerance" => {
                let v = args
                    .get(i + 1)
                    .ok_or("--tolerance needs a length in metres")?;
                let t: f64 = v
                    .parse()
                    .map_err(|_| format!("--tolerance: '{v}' is not a number"))?;
                options.tolerance = Some(t);
                i += 2;
            }
            "--timing" => {
                timing = true;
                i += 1;
            }
            a if a.starts_with("--") => {
                return Err(format!("unknown option {a}; usage: cornerfold {USAGE}"))
            }
            a => {
                if path.replace(a).is_some() {
                    return Err(format!("one model only; usage: cornerfold {USAGE}"));
                }
                i += 1;
            }
        }
    }
    let path = path.ok_or(format!("usage: cornerfold {USAGE}"))?;
    let skeleton = load(path, unit, &options, timing)?;
    let json =
        serde_json::to_string_pretty(&skeleton).map_err(|e| format!("internal error: {e}"))?;
    println!("{json}");
    Ok(())
}

/// Read and extract a model file; errors name the file. `timing` prints the time of
/// reading the OBJ and of the extraction to stderr (benchmarks).
pub fn load(
    path: &str,
    unit: Unit,
    options: &ExtractOptions,
    timing: bool,
) -> Result<BuildingSkeleton, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    let clock = std::time::Instant::now();
    let soup = read_obj(&bytes, path, unit).map_err(|e| e.to_string())?;
    let read = clock.elapsed();
    for w in &soup.warnings {
        eprintln!(
            "cornerfold: {path}: line {}: warning: {}",
            w.line, w.message
        );
    }
    let clock = std::time::Instant::now();
    let result = extract(&soup, options).map_err(|e| format!("{path}: {e}"));
    if timing {
        eprintln!(
            "cornerfold: {path}: {} triangles; read {:.1} ms, extract {:.1} ms",
            soup.triangles.len(),
            read.as_secs_f64() * 1e3,
            clock.elapsed().as_secs_f64() * 1e3
        );
    }
    result
}

/// The explicit skeleton of a configuration's model corner; `base` is the directory the
/// model path is relative to (the configuration's own directory).
pub fn resolve(
    corner: &ModelCorner,
    base: &std::path::Path,
    config_file: &str,
) -> Result<ExplicitSkeleton, String> {
    let unit = match &corner.scale {
        None => Unit::M,
        Some(s) => Unit::parse(s)
            .ok_or_else(|| format!("{config_file}: skeleton.scale: '{s}' is not m, cm or mm"))?,
    };
    let options = ExtractOptions {
        tolerance: corner.tolerance,
        ..ExtractOptions::default()
    };
    let path = base.join(&corner.model);
    let path = path.to_string_lossy();
    let building = load(&path, unit, &options, false)?;
    let found = building
        .corners
        .get(corner.corner as usize)
        .ok_or_else(|| {
            format!(
                "{config_file}: skeleton.corner: {} does not exist ({path} has {} corners)",
                corner.corner,
                building.corners.len()
            )
        })?;
    Ok(ExplicitSkeleton {
        top: found.skeleton.top.to_array(),
        edges: found.skeleton.edges.iter().map(|e| e.to_array()).collect(),
        reflex_faces: found.reflex_faces(&building),
        scales: Vec::new(),
        keep_order: found.all_reentrant(),
        // The corner tool's split of a reflex face (its bisector); the building's corners
        // carry their own (`building_corner_config`).
        reflex_along_edges: false,
    })
}

/// A configuration whose skeleton names a model corner, with that corner made explicit
/// (the model path is relative to the configuration file's directory).
pub fn resolve_config(
    mut config: cornerfold::CornerConfig,
    config_file: &str,
) -> Result<cornerfold::CornerConfig, String> {
    if let cornerfold::SkeletonSpec::Model(corner) = &config.skeleton {
        let base = std::path::Path::new(config_file)
            .parent()
            .unwrap_or(std::path::Path::new("."));
        let explicit = resolve(corner, base, config_file)?;
        config.skeleton = cornerfold::SkeletonSpec::Explicit(explicit);
    }
    Ok(config)
}
