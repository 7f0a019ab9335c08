//! A bare detail from Wavefront OBJ `l` polylines: one `o`/`g` per contour, in the xy
//! plane (z absent or 0), drawn at θ = 90°. Descriptors are inferred (`classify`); a
//! polyline drawn from the axis-2 end is reversed so contours run from the axis-1 free end.

use glam::DVec2;

use super::model::{Contour, Detail, Orientation};
use super::{classify, DetailError};

fn invalid(file: &str, line: usize, message: impl Into<String>) -> DetailError {
    DetailError::Invalid {
        file: file.to_string(),
        place: format!("line {line}"),
        message: message.into(),
    }
}

fn coordinate(token: Option<&str>, file: &str, line: usize) -> Result<f64, DetailError> {
    let t = token.ok_or_else(|| invalid(file, line, "a vertex needs x and y coordinates"))?;
    let x: f64 = t
        .parse()
        .map_err(|_| invalid(file, line, format!("\"{t}\" is not a number")))?;
    if !x.is_finite() {
        return Err(invalid(
            file,
            line,
            format!("coordinate \"{t}\" is not a finite number"),
        ));
    }
    Ok(x)
}

struct Polyline {
    name: Option<String>,
    indices: Vec<usize>,
    line: usize,
}

/// Orient a bare contour from its axis-1 end and attach inferred descriptors.
pub(super) fn bare_contour(name: Option<String>, mut points: Vec<DVec2>, theta: f64) -> Contour {
    let classes = classify::infer_descriptors(&points, theta);
    let starts_at_axis2 = classes
        .first()
        .is_some_and(|s| s.orientation == Orientation::ParallelAxis2)
        || classes
            .last()
            .is_some_and(|s| s.orientation == Orientation::ParallelAxis1);
    if starts_at_axis2 {
        points.reverse();
    }
    let segments = classify::infer_descriptors(&points, theta);
    Contour {
        name,
        points,
        segments,
    }
}

/// Read a detail from OBJ text; `file` names it in errors (and the detail).
pub fn parse_detail_obj(bytes: &[u8], file: &str) -> Result<Detail, DetailError> {
    super::check_detail_bytes(bytes, file)?;
    let text =
        std::str::from_utf8(bytes).map_err(|e| invalid(file, 1, format!("not UTF-8 text: {e}")))?;
    let mut vertices: Vec<DVec2> = Vec::new();
    let mut polylines: Vec<Polyline> = Vec::new();
    let mut current: Option<String> = None;
    let mut open = false;
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let content = raw.split('#').next().unwrap_or("").trim();
        let mut tokens = content.split_whitespace();
        match tokens.next() {
            None => {}
            Some("v") => {
                let x = coordinate(tokens.next(), file, line)?;
                let y = coordinate(tokens.next(), file, line)?;
                if let Some(z) = tokens.next() {
                    let z = coordinate(Some(z), file, line)?;
                    if z.abs() > 1e-9 {
                        return Err(invalid(
                            file,
                            line,
                            format!("a detail is drawn in the xy plane; found z = {z}"),
                        ));
                    }
                }
                vertices.push(DVec2::new(x, y));
            }
            Some("o") | Some("g") => {
                current = Some(tokens.collect::<Vec<_>>().join(" ")).filter(|s| !s.is_empty());
                open = false;
            }
            Some("l") => {
                let mut indices = Vec::new();
                for t in tokens {
                    let first = t.split('/').next().unwrap_or(t);
                    let k: i64 = first.parse().map_err(|_| {
                        invalid(file, line, format!("\"{t}\" is not a vertex index"))
                    })?;
                    let n = vertices.len() as i64;
                    let index = if k > 0 { k - 1 } else { n + k };
                    if k == 0 || index < 0 || index >= n {
                        return Err(invalid(
                            file,
                            line,
                            format!("vertex index {k} out of range (1..={n} defined so far)"),
                        ));
                    }
                    indices.push(index as usize);
                }
                if indices.len() < 2 {
                    return Err(invalid(
                        file,
                        line,
                        "an `l` polyline needs at least 2 vertices",
                    ));
                }
                match polylines.last_mut() {
                    // A second `l` in the same object continues the contour when it connects.
                    Some(p) if open && p.indices.last() == indices.first() => p.indices.extend_from_slice(&indices[1..]),
                    Some(p) if open => {
                        return Err(invalid(
                            file,
                            line,
                            format!("object {:?} already has a polyline (line {}) that this one does not continue; use one `o`/`g` per contour", p.name, p.line),
                        ))
                    }
                    _ => {
                        polylines.push(Polyline { name: current.clone(), indices, line });
                        open = true;
                    }
                }
            }
            Some("f") => {
                return Err(invalid(
                    file,
                    line,
                    "faces are not contours: draw each contour as an `l` polyline",
                ))
            }
            Some("vn") | Some("vt") | Some("s") | Some("usemtl") | Some("mtllib")
            | Some("cstype") => {}
            Some(other) => {
                return Err(invalid(
                    file,
                    line,
                    format!("unknown OBJ statement \"{other}\""),
                ))
            }
        }
    }
    if polylines.is_empty() {
        return Err(DetailError::Invalid {
            file: file.into(),
            place: "document".into(),
            message: "no `l` polyline found".into(),
        });
    }
    let theta = 90f64.to_radians();
    let contours = polylines
        .into_iter()
        .map(|p| {
            bare_contour(
                p.name,
                p.indices.iter().map(|&k| vertices[k]).collect(),
                theta,
            )
        })
        .collect();
    let name = file
        .rsplit('/')
        .next()
        .unwrap_or(file)
        .trim_end_matches(".obj")
        .to_string();
    super::finish_detail(
        Detail {
            name,
            theta_deg: 90.0,
            contours,
            description: None,
            instances: Vec::new(),
        },
        file,
    )
}
