//! `cornerfold detail SOURCE [--theta DEG] [--T METRES] [--alpha DEG] [--attributes]`: read
//! a detail (a `.detail.json`, an OBJ with `l` polylines, an ASCII DXF, or `library:NAME`),
//! make its θ-instance (§5.3: rotation or interpolation, then buildability repair) and print
//! it as `cornerfold-detail/1` JSON; `--attributes` prints Table 5.1 per segment instead.
//! `cornerfold detail --list` prints the library's names.

use cornerfold::Buildability;

const USAGE: &str = "usage: cornerfold detail SOURCE [--theta DEG] [--T METRES] [--alpha DEG] [--attributes] | detail --list (SOURCE: FILE.json, FILE.obj, FILE.dxf or library:NAME)";

fn number(args: &[String], name: &str) -> Result<Option<f64>, String> {
    match args.iter().position(|a| a == name) {
        None => Ok(None),
        Some(k) => {
            let text = args.get(k + 1).ok_or(USAGE)?;
            text.parse()
                .map(Some)
                .map_err(|_| format!("{name}: \"{text}\" is not a number"))
        }
    }
}

pub fn run(args: &[String]) -> Result<(), String> {
    let source = args.first().ok_or(USAGE)?;
    if source == "--list" {
        println!("{}", cornerfold::library_names().join("\n"));
        return Ok(());
    }
    let d = if source.starts_with("library:") {
        cornerfold::library_detail(source)
    } else {
        let bytes = std::fs::read(source).map_err(|e| format!("{source}: {e}"))?;
        let lower = source.to_ascii_lowercase();
        if lower.ends_with(".obj") {
            cornerfold::parse_detail_obj(&bytes, source)
        } else if lower.ends_with(".dxf") {
            cornerfold::parse_detail_dxf(&bytes, source)
        } else {
            cornerfold::parse_detail_json(&bytes, source)
        }
    }
    .map_err(|e| e.to_string())?;
    let defaults = Buildability::default();
    let b = Buildability {
        t: number(args, "--T")?.unwrap_or(defaults.t),
        alpha_deg: number(args, "--alpha")?.unwrap_or(defaults.alpha_deg),
    };
    let theta = number(args, "--theta")?.unwrap_or(d.theta_deg);
    let inst = cornerfold::instance(&d, theta, &b).map_err(|e| e.to_string())?;
    if args.iter().any(|a| a == "--attributes") {
        let table: Vec<_> = inst
            .contours
            .iter()
            .map(|c| cornerfold::contour_attributes(c, theta))
            .collect();
        println!(
            "{}",
            serde_json::to_string_pretty(&table).map_err(|e| format!("JSON: {e}"))?
        );
    } else {
        println!("{}", cornerfold::write_detail_json(&inst));
    }
    Ok(())
}
