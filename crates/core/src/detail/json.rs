//! The `cornerfold-detail/1` JSON format (docs/formats.md, docs/schema/detail.schema.json).
//!
//! Read by hand from a `serde_json::Value` rather than derived, so that every error names
//! the place (`contours[0].points[3]`) and descriptors may be partial: a missing
//! `orientation` is inferred from the geometry (`classify`), the rest defaults.

use glam::DVec2;
use serde_json::{json, Map, Value};

use super::model::{Contour, Detail, Orientation, SegmentDescriptor, StoredInstance};
use super::{classify, DetailError};

pub const DETAIL_FORMAT: &str = "cornerfold-detail/1";

fn invalid(file: &str, place: &str, message: impl Into<String>) -> DetailError {
    DetailError::Invalid {
        file: file.to_string(),
        place: place.to_string(),
        message: message.into(),
    }
}

fn check_keys(
    obj: &Map<String, Value>,
    allowed: &[&str],
    file: &str,
    place: &str,
) -> Result<(), DetailError> {
    for key in obj.keys() {
        if !allowed.contains(&key.as_str()) {
            return Err(invalid(
                file,
                place,
                format!("unknown key \"{key}\" (allowed: {})", allowed.join(", ")),
            ));
        }
    }
    Ok(())
}

fn number(v: &Value, file: &str, place: &str) -> Result<f64, DetailError> {
    let x = v
        .as_f64()
        .ok_or_else(|| invalid(file, place, format!("expected a number, found {v}")))?;
    if !x.is_finite() {
        return Err(invalid(file, place, "not a finite number"));
    }
    Ok(x)
}

fn opt_u32(
    obj: &Map<String, Value>,
    key: &str,
    file: &str,
    place: &str,
) -> Result<Option<u32>, DetailError> {
    match obj.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(v) => v
            .as_u64()
            .and_then(|x| u32::try_from(x).ok())
            .map(Some)
            .ok_or_else(|| {
                invalid(
                    file,
                    &format!("{place}.{key}"),
                    format!("expected a non-negative integer id, found {v}"),
                )
            }),
    }
}

fn points(v: &Value, scale: f64, file: &str, place: &str) -> Result<Vec<DVec2>, DetailError> {
    let arr = v
        .as_array()
        .ok_or_else(|| invalid(file, place, "expected an array of [x, y] points"))?;
    arr.iter()
        .enumerate()
        .map(|(k, p)| {
            let here = format!("{place}[{k}]");
            match p.as_array().map(Vec::as_slice) {
                Some([x, y]) => {
                    Ok(DVec2::new(number(x, file, &here)?, number(y, file, &here)?) * scale)
                }
                _ => Err(invalid(
                    file,
                    &here,
                    format!("expected a point [x, y], found {p}"),
                )),
            }
        })
        .collect()
}

fn descriptor(
    v: &Value,
    p: DVec2,
    q: DVec2,
    theta: f64,
    file: &str,
    place: &str,
) -> Result<SegmentDescriptor, DetailError> {
    let inferred = SegmentDescriptor::plain(classify::infer_orientation(p, q, theta));
    let obj = match v {
        Value::Null => return Ok(inferred),
        Value::Object(obj) => obj,
        _ => return Err(invalid(file, place, "expected a segment descriptor object")),
    };
    check_keys(
        obj,
        &[
            "orientation",
            "fixed_shape",
            "fixed_axis",
            "parent",
            "child",
            "significant",
            "origin",
            "generated",
        ],
        file,
        place,
    )?;
    let orientation = match obj.get("orientation") {
        None | Some(Value::Null) => inferred.orientation,
        Some(Value::String(s)) if s == "=" => Orientation::ParallelAxis1,
        Some(Value::String(s)) if s == "|" => Orientation::ParallelAxis2,
        Some(Value::String(s)) if s == "<" => Orientation::Angled,
        Some(other) => {
            return Err(invalid(
                file,
                &format!("{place}.orientation"),
                format!("expected \"=\", \"|\" or \"<\", found {other}"),
            ))
        }
    };
    let flag = |key: &str| -> Result<bool, DetailError> {
        match obj.get(key) {
            None | Some(Value::Null) => Ok(false),
            Some(Value::Bool(b)) => Ok(*b),
            Some(other) => Err(invalid(
                file,
                &format!("{place}.{key}"),
                format!("expected true or false, found {other}"),
            )),
        }
    };
    let fixed_axis = opt_u32(obj, "fixed_axis", file, place)?.map(|a| a.min(255) as u8);
    Ok(SegmentDescriptor {
        orientation,
        fixed_shape: opt_u32(obj, "fixed_shape", file, place)?,
        fixed_axis,
        parent: opt_u32(obj, "parent", file, place)?,
        child: opt_u32(obj, "child", file, place)?,
        significant: flag("significant")?,
        origin: opt_u32(obj, "origin", file, place)?,
        generated: flag("generated")?,
    })
}

fn contour(
    v: &Value,
    c: usize,
    scale: f64,
    theta: f64,
    file: &str,
) -> Result<Contour, DetailError> {
    let place = format!("contours[{c}]");
    let obj = v
        .as_object()
        .ok_or_else(|| invalid(file, &place, "expected a contour object"))?;
    check_keys(obj, &["name", "points", "segments"], file, &place)?;
    let name = match obj.get("name") {
        None | Some(Value::Null) => None,
        Some(Value::String(s)) => Some(s.clone()),
        Some(other) => {
            return Err(invalid(
                file,
                &format!("{place}.name"),
                format!("expected a string, found {other}"),
            ))
        }
    };
    let pts = points(
        obj.get("points").unwrap_or(&Value::Null),
        scale,
        file,
        &format!("{place}.points"),
    )?;
    if pts.len() < 2 {
        return Err(invalid(
            file,
            &format!("{place}.points"),
            format!("a contour needs at least 2 points, found {}", pts.len()),
        ));
    }
    let segments = match obj.get("segments") {
        None | Some(Value::Null) => classify::infer_descriptors(&pts, theta),
        Some(Value::Array(arr)) => {
            if arr.len() + 1 != pts.len() {
                return Err(invalid(
                    file,
                    &format!("{place}.segments"),
                    format!(
                        "{} points need {} segment descriptors, found {}",
                        pts.len(),
                        pts.len() - 1,
                        arr.len()
                    ),
                ));
            }
            arr.iter()
                .enumerate()
                .map(|(k, s)| {
                    descriptor(
                        s,
                        pts[k],
                        pts[k + 1],
                        theta,
                        file,
                        &format!("{place}.segments[{k}]"),
                    )
                })
                .collect::<Result<_, _>>()?
        }
        Some(_) => {
            return Err(invalid(
                file,
                &format!("{place}.segments"),
                "expected an array of segment descriptors",
            ))
        }
    };
    Ok(Contour {
        name,
        points: pts,
        segments,
    })
}

/// Metres per unit of the `units` key.
fn unit_scale(v: Option<&Value>, file: &str) -> Result<f64, DetailError> {
    match v {
        None | Some(Value::Null) => Ok(1.0),
        Some(Value::String(s)) => match s.as_str() {
            "m" => Ok(1.0),
            "cm" => Ok(0.01),
            "mm" => Ok(0.001),
            other => Err(invalid(
                file,
                "units",
                format!("expected \"m\", \"cm\" or \"mm\", found \"{other}\""),
            )),
        },
        Some(other) => Err(invalid(
            file,
            "units",
            format!("expected a string, found {other}"),
        )),
    }
}

/// Read the raw detail (not yet regularised or checked beyond syntax).
pub fn read_raw(value: &Value, file: &str) -> Result<Detail, DetailError> {
    let obj = value
        .as_object()
        .ok_or_else(|| invalid(file, "document", "expected a JSON object"))?;
    match obj.get("format") {
        Some(Value::String(f)) if f == DETAIL_FORMAT => {}
        Some(other) => {
            return Err(invalid(
                file,
                "format",
                format!("expected \"{DETAIL_FORMAT}\", found {other}"),
            ))
        }
        None => {
            return Err(invalid(
                file,
                "format",
                format!("missing key \"format\" (expected \"{DETAIL_FORMAT}\")"),
            ))
        }
    }
    check_keys(
        obj,
        &[
            "format",
            "name",
            "description",
            "units",
            "theta_deg",
            "contours",
            "instances",
        ],
        file,
        "document",
    )?;
    let scale = unit_scale(obj.get("units"), file)?;
    let name = match obj.get("name") {
        Some(Value::String(s)) => s.clone(),
        None | Some(Value::Null) => file.to_string(),
        Some(other) => {
            return Err(invalid(
                file,
                "name",
                format!("expected a string, found {other}"),
            ))
        }
    };
    let description = obj
        .get("description")
        .and_then(Value::as_str)
        .map(str::to_string);
    let theta_deg = match obj.get("theta_deg") {
        None | Some(Value::Null) => 90.0,
        Some(v) => number(v, file, "theta_deg")?,
    };
    super::check::check_theta(theta_deg, file, "theta_deg")?;
    let theta = theta_deg.to_radians();
    let arr = obj
        .get("contours")
        .and_then(Value::as_array)
        .ok_or_else(|| invalid(file, "contours", "expected an array of contours"))?;
    let contours = arr
        .iter()
        .enumerate()
        .map(|(c, v)| contour(v, c, scale, theta, file))
        .collect::<Result<Vec<_>, _>>()?;
    let mut instances = Vec::new();
    if let Some(v) = obj.get("instances") {
        let arr = v
            .as_array()
            .ok_or_else(|| invalid(file, "instances", "expected an array of stored instances"))?;
        for (i, inst) in arr.iter().enumerate() {
            let place = format!("instances[{i}]");
            let io = inst
                .as_object()
                .ok_or_else(|| invalid(file, &place, "expected an instance object"))?;
            check_keys(io, &["theta_deg", "contours"], file, &place)?;
            let t = number(
                io.get("theta_deg").unwrap_or(&Value::Null),
                file,
                &format!("{place}.theta_deg"),
            )?;
            super::check::check_theta(t, file, &format!("{place}.theta_deg"))?;
            let cs = io
                .get("contours")
                .and_then(Value::as_array)
                .ok_or_else(|| {
                    invalid(
                        file,
                        &format!("{place}.contours"),
                        "expected an array of point lists",
                    )
                })?;
            let cs = cs
                .iter()
                .enumerate()
                .map(|(c, p)| points(p, scale, file, &format!("{place}.contours[{c}]")))
                .collect::<Result<Vec<_>, _>>()?;
            instances.push(StoredInstance {
                theta_deg: t,
                contours: cs,
            });
        }
    }
    Ok(Detail {
        name,
        theta_deg,
        contours,
        description,
        instances,
    })
}

fn point_json(p: DVec2) -> Value {
    json!([p.x, p.y])
}

/// The `cornerfold-detail/1` object of a detail (lengths in metres).
pub fn detail_to_json_value(detail: &Detail) -> Value {
    let contours: Vec<Value> = detail
        .contours
        .iter()
        .map(|c| {
            let mut o = Map::new();
            if let Some(n) = &c.name {
                o.insert("name".into(), json!(n));
            }
            o.insert(
                "points".into(),
                Value::Array(c.points.iter().copied().map(point_json).collect()),
            );
            o.insert(
                "segments".into(),
                serde_json::to_value(&c.segments).unwrap_or(Value::Null),
            );
            Value::Object(o)
        })
        .collect();
    let mut o = Map::new();
    o.insert("format".into(), json!(DETAIL_FORMAT));
    o.insert("name".into(), json!(detail.name));
    if let Some(d) = &detail.description {
        o.insert("description".into(), json!(d));
    }
    o.insert("units".into(), json!("m"));
    o.insert("theta_deg".into(), json!(detail.theta_deg));
    o.insert("contours".into(), Value::Array(contours));
    if !detail.instances.is_empty() {
        let inst: Vec<Value> = detail
            .instances
            .iter()
            .map(|i| {
                let cs: Vec<Value> = i
                    .contours
                    .iter()
                    .map(|c| Value::Array(c.iter().copied().map(point_json).collect()))
                    .collect();
                json!({ "theta_deg": i.theta_deg, "contours": cs })
            })
            .collect();
        o.insert("instances".into(), Value::Array(inst));
    }
    Value::Object(o)
}

/// Pretty-printed `cornerfold-detail/1` text: `format` first, points `[x, y]` on one line.
pub fn write_detail_json(detail: &Detail) -> String {
    let mut out = String::new();
    write_value(&detail_to_json_value(detail), 0, &mut out);
    out.push('\n');
    out
}

fn write_value(v: &Value, indent: usize, out: &mut String) {
    let pad = |n: usize| "  ".repeat(n);
    match v {
        Value::Array(items) if items.iter().all(|x| x.is_number()) => {
            let parts: Vec<String> = items.iter().map(Value::to_string).collect();
            out.push('[');
            out.push_str(&parts.join(", "));
            out.push(']');
        }
        Value::Array(items) if items.is_empty() => out.push_str("[]"),
        Value::Array(items) => {
            out.push_str("[\n");
            for (k, x) in items.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                write_value(x, indent + 1, out);
                out.push_str(if k + 1 < items.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push(']');
        }
        Value::Object(map) if map.is_empty() => out.push_str("{}"),
        Value::Object(map) => {
            // `format` leads so a reader sees the version first; the rest in key order.
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort_by_key(|k| (k.as_str() != "format", k.as_str() != "name", *k));
            out.push_str("{\n");
            for (k, key) in keys.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                out.push_str(&Value::String((*key).clone()).to_string());
                out.push_str(": ");
                write_value(&map[key.as_str()], indent + 1, out);
                out.push_str(if k + 1 < keys.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push('}');
        }
        other => out.push_str(&other.to_string()),
    }
}
