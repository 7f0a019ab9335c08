//! `cornerfold compose CONFIG.json`: the composition of a corner configuration (skeleton,
//! d, θ per edge, edge composition, one feature collection per face) as JSON on stdout.

pub fn run(args: &[String]) -> Result<(), String> {
    let path = args
        .first()
        .ok_or("usage: cornerfold compose CONFIG.json")?;
    let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
    let config = cornerfold::parse_corner_config(&bytes, path).map_err(|e| e.to_string())?;
    let config = crate::cmd_skeleton::resolve_config(config, path)?;
    let composition = cornerfold::compose_config(&config, path).map_err(|e| e.to_string())?;
    let json = serde_json::to_string_pretty(&composition)
        .map_err(|e| format!("internal error writing JSON: {e}"))?;
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    writeln!(out, "{json}").map_err(|e| format!("writing the composition: {e}"))
}
