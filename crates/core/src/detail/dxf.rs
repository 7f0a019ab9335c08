//! A bare detail from ASCII DXF: every LWPOLYLINE and every POLYLINE (with its VERTEX
//! entities up to SEQEND) in the ENTITIES section is one contour, named by its layer
//! (group code 8), vertices from group codes 10/20, flags from 70. Drawn at θ = 90° in
//! drawing units taken as metres; descriptors inferred as for OBJ.

use glam::DVec2;

use super::model::Detail;
use super::DetailError;

fn invalid(file: &str, line: usize, message: impl Into<String>) -> DetailError {
    DetailError::Invalid {
        file: file.to_string(),
        place: format!("line {line}"),
        message: message.into(),
    }
}

/// One (group code, value) pair with the line number of its code.
struct Pair<'a> {
    code: i32,
    value: &'a str,
    line: usize,
}

fn pairs<'a>(text: &'a str, file: &str) -> Result<Vec<Pair<'a>>, DetailError> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::with_capacity(lines.len() / 2);
    let mut i = 0;
    while i < lines.len() {
        let code_text = lines[i].trim();
        if code_text.is_empty() && i + 1 == lines.len() {
            break;
        }
        let code: i32 = code_text.parse().map_err(|_| {
            invalid(
                file,
                i + 1,
                format!("expected a DXF group code, found \"{code_text}\""),
            )
        })?;
        let value = lines
            .get(i + 1)
            .ok_or_else(|| invalid(file, i + 1, format!("group code {code} has no value line")))?;
        out.push(Pair {
            code,
            value: value.trim(),
            line: i + 1,
        });
        i += 2;
    }
    Ok(out)
}

fn number(p: &Pair, file: &str) -> Result<f64, DetailError> {
    let x: f64 = p
        .value
        .parse()
        .map_err(|_| invalid(file, p.line + 1, format!("\"{}\" is not a number", p.value)))?;
    if !x.is_finite() {
        return Err(invalid(
            file,
            p.line + 1,
            format!("coordinate \"{}\" is not a finite number", p.value),
        ));
    }
    Ok(x)
}

fn flags(p: &Pair, file: &str) -> Result<i64, DetailError> {
    p.value.parse().map_err(|_| {
        invalid(
            file,
            p.line + 1,
            format!("flags \"{}\" are not an integer", p.value),
        )
    })
}

struct Building {
    layer: Option<String>,
    points: Vec<DVec2>,
    pending_x: Option<(f64, usize)>,
    line: usize,
}

impl Building {
    fn new(line: usize) -> Self {
        Building {
            layer: None,
            points: Vec::new(),
            pending_x: None,
            line,
        }
    }
}

/// Read a detail from ASCII DXF text; `file` names it in errors.
pub fn parse_detail_dxf(bytes: &[u8], file: &str) -> Result<Detail, DetailError> {
    super::check_detail_bytes(bytes, file)?;
    let text = std::str::from_utf8(bytes)
        .map_err(|e| invalid(file, 1, format!("not ASCII DXF text: {e}")))?;
    let pairs = pairs(text, file)?;
    let mut polylines: Vec<Building> = Vec::new();
    // What the current entity is: an LWPOLYLINE, a POLYLINE header, or one of its VERTEXes.
    #[derive(PartialEq)]
    enum In {
        Nothing,
        Lw,
        Poly,
        Vertex,
    }
    let mut state = In::Nothing;
    let mut in_poly_sequence = false;
    for p in &pairs {
        if p.code == 0 {
            if let Some(b) = polylines.last() {
                if let Some((_, line)) = b.pending_x {
                    return Err(invalid(
                        file,
                        line,
                        "x coordinate (code 10) without its y (code 20)",
                    ));
                }
            }
            state = match p.value {
                "LWPOLYLINE" => {
                    polylines.push(Building::new(p.line));
                    in_poly_sequence = false;
                    In::Lw
                }
                "POLYLINE" => {
                    polylines.push(Building::new(p.line));
                    in_poly_sequence = true;
                    In::Poly
                }
                "VERTEX" if in_poly_sequence => In::Vertex,
                "VERTEX" => return Err(invalid(file, p.line, "VERTEX outside a POLYLINE")),
                "SEQEND" => {
                    in_poly_sequence = false;
                    In::Nothing
                }
                _ => In::Nothing,
            };
            continue;
        }
        let Some(b) = polylines.last_mut() else {
            continue;
        };
        match (&state, p.code) {
            (In::Lw | In::Poly, 8) => b.layer = Some(p.value.to_string()),
            (In::Lw | In::Poly, 70) => {
                let f = flags(p, file)?;
                if f & 1 != 0 {
                    return Err(invalid(
                        file,
                        p.line,
                        "closed polyline: a detail contour is open, from one free end to the other",
                    ));
                }
                if f & (16 | 64) != 0 {
                    return Err(invalid(file, p.line, "polygon meshes are not contours"));
                }
            }
            (In::Lw | In::Vertex, 10) => b.pending_x = Some((number(p, file)?, p.line)),
            (In::Lw | In::Vertex, 20) => {
                let (x, _) = b.pending_x.take().ok_or_else(|| {
                    invalid(
                        file,
                        p.line,
                        "y coordinate (code 20) without its x (code 10)",
                    )
                })?;
                b.points.push(DVec2::new(x, number(p, file)?));
            }
            (In::Lw | In::Vertex, 42) if number(p, file)?.abs() > 1e-12 => {
                return Err(invalid(
                    file,
                    p.line,
                    "arc segments (bulge, code 42) are not supported: use straight segments",
                ));
            }
            _ => {}
        }
    }
    if let Some(b) = polylines.last() {
        if let Some((_, line)) = b.pending_x {
            return Err(invalid(
                file,
                line,
                "x coordinate (code 10) without its y (code 20)",
            ));
        }
    }
    if polylines.is_empty() {
        return Err(DetailError::Invalid {
            file: file.into(),
            place: "document".into(),
            message: "no LWPOLYLINE or POLYLINE entity found".into(),
        });
    }
    let theta = 90f64.to_radians();
    let mut contours = Vec::with_capacity(polylines.len());
    for b in polylines {
        if b.points.len() < 2 {
            return Err(invalid(
                file,
                b.line,
                format!(
                    "polyline has {} vertices, a contour needs at least 2",
                    b.points.len()
                ),
            ));
        }
        contours.push(super::obj::bare_contour(b.layer, b.points, theta));
    }
    let name = file
        .rsplit('/')
        .next()
        .unwrap_or(file)
        .trim_end_matches(".dxf")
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
