//! The conceptual-model reader: a Wavefront OBJ polygon soup (§9.1: "imported from an
//! *.obj-File as multi-indexed geometry"; SPEC "File formats").
//!
//! Read: `v x y z [w]` (w and trailing colour values ignored), `f` with `v`, `v/vt`,
//! `v//vn`, `v/vt/vn` references (absolute or negative = relative), polygons of any size,
//! `o` / `g` (the latest name is the face's object), `#` comments, CRLF, blank lines, a
//! missing final newline. Texture coordinates, normals, smoothing groups and materials
//! are skipped silently; any other statement is skipped with a warning.
//! Polygons with more than three corners are triangulated by ear clipping in their
//! best-fit (Newell) plane, keeping their winding; a fan would be wrong for non-convex
//! polygons. Coordinates are scaled to metres by [`Unit`]. NaN and infinities are rejected.

use glam::{DVec2, DVec3};
use serde::Serialize;

use crate::error::ErrorKind;
pub use crate::soup::{ObjWarning, PolygonSoup};

/// Largest accepted file (bytes).
pub const MAX_OBJ_BYTES: usize = 512 * 1024 * 1024;
/// Most vertices (`v` statements) in one file.
pub const MAX_OBJ_VERTICES: usize = 20_000_000;
/// Most faces (`f` statements) in one file.
pub const MAX_OBJ_FACES: usize = 20_000_000;
/// Most corners of one polygon (ear clipping is quadratic in it for ordinary polygons,
/// cubic in the worst case).
pub const MAX_POLYGON_CORNERS: usize = 1024;
/// Warnings kept (the count of all is kept too).
pub const MAX_WARNINGS: usize = 100;

/// Length unit of the file; coordinates are multiplied by `metres()`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Unit {
    #[default]
    M,
    Cm,
    Mm,
}

impl Unit {
    pub fn metres(self) -> f64 {
        match self {
            Unit::M => 1.0,
            Unit::Cm => 0.01,
            Unit::Mm => 0.001,
        }
    }

    /// `"m"`, `"cm"` or `"mm"`.
    pub fn parse(text: &str) -> Option<Unit> {
        match text {
            "m" => Some(Unit::M),
            "cm" => Some(Unit::Cm),
            "mm" => Some(Unit::Mm),
            _ => None,
        }
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ObjError {
    #[error("{file}: line {line}, column {column}: {message}")]
    Syntax {
        file: String,
        line: u32,
        column: u32,
        message: String,
    },
    #[error("{file}: {message}")]
    Limit { file: String, message: String },
    #[error("{file}: {message}")]
    Empty { file: String, message: String },
}

impl ObjError {
    pub fn kind(&self) -> ErrorKind {
        ErrorKind::BadInput
    }
}

struct Face {
    line: u32,
    /// Column of each reference (for errors).
    refs: Vec<(i64, u32)>,
}

/// Parse an OBJ polygon soup; `file` names it in errors and warnings.
pub fn read_obj(bytes: &[u8], file: &str, unit: Unit) -> Result<PolygonSoup, ObjError> {
    if bytes.len() > MAX_OBJ_BYTES {
        return Err(ObjError::Limit {
            file: file.into(),
            message: format!(
                "file of {} bytes exceeds the limit of {MAX_OBJ_BYTES} bytes",
                bytes.len()
            ),
        });
    }
    let syntax = |line: u32, column: u32, message: String| ObjError::Syntax {
        file: file.into(),
        line,
        column,
        message,
    };
    let mut soup = PolygonSoup::default();
    let mut faces: Vec<Face> = Vec::new();
    let mut current_object: Option<u32> = None;
    let scale = unit.metres();
    for (index, raw) in bytes.split(|&b| b == b'\n').enumerate() {
        let line_no = u32::try_from(index + 1).unwrap_or(u32::MAX);
        let text = String::from_utf8_lossy(raw);
        let text = text.split('#').next().unwrap_or("");
        let mut tokens = tokens_with_columns(text);
        let Some((keyword, key_col)) = tokens.next() else {
            continue;
        };
        match keyword {
            "v" => {
                let mut xyz = [0.0; 3];
                let mut count = 0;
                for (tok, col) in tokens {
                    let v: f64 = tok
                        .parse()
                        .map_err(|_| syntax(line_no, col, format!("'{tok}' is not a number")))?;
                    if !v.is_finite() {
                        return Err(syntax(
                            line_no,
                            col,
                            format!("'{tok}' is not a finite number"),
                        ));
                    }
                    if count < 3 {
                        xyz[count] = v;
                    }
                    count += 1;
                }
                if count < 3 {
                    return Err(syntax(
                        line_no,
                        key_col,
                        format!("a vertex needs x y z, found {count} numbers"),
                    ));
                }
                if soup.positions.len() >= MAX_OBJ_VERTICES {
                    return Err(ObjError::Limit {
                        file: file.into(),
                        message: format!("line {line_no}: more than {MAX_OBJ_VERTICES} vertices"),
                    });
                }
                soup.positions.push(DVec3::from_array(xyz) * scale);
            }
            "f" => {
                let mut refs = Vec::new();
                for (tok, col) in tokens {
                    let first = tok.split('/').next().unwrap_or("");
                    for part in tok.split('/').skip(1) {
                        if !part.is_empty() && part.parse::<i64>().is_err() {
                            return Err(syntax(
                                line_no,
                                col,
                                format!(
                                    "'{tok}' is not a vertex reference (v, v/vt, v//vn, v/vt/vn)"
                                ),
                            ));
                        }
                    }
                    let r: i64 = first.parse().map_err(|_| {
                        syntax(
                            line_no,
                            col,
                            format!("'{tok}' is not a vertex reference (v, v/vt, v//vn, v/vt/vn)"),
                        )
                    })?;
                    // OBJ indices are 1-based; negative ones count back from the latest vertex.
                    let absolute = match r {
                        0 => {
                            return Err(syntax(
                                line_no,
                                col,
                                "vertex index 0 (OBJ indices start at 1)".into(),
                            ))
                        }
                        r if r < 0 => soup.positions.len() as i64 + r,
                        r => r - 1,
                    };
                    if absolute < 0 {
                        return Err(syntax(
                            line_no,
                            col,
                            format!("relative index {r} reaches before the first vertex"),
                        ));
                    }
                    refs.push((absolute, col));
                }
                if refs.len() > MAX_POLYGON_CORNERS {
                    return Err(ObjError::Limit {
                        file: file.into(),
                        message: format!(
                            "line {line_no}: a polygon of {} corners exceeds {MAX_POLYGON_CORNERS}",
                            refs.len()
                        ),
                    });
                }
                if faces.len() >= MAX_OBJ_FACES {
                    return Err(ObjError::Limit {
                        file: file.into(),
                        message: format!("line {line_no}: more than {MAX_OBJ_FACES} faces"),
                    });
                }
                let object = match current_object {
                    Some(o) => o,
                    None => {
                        soup.objects.push("default".into());
                        let o = (soup.objects.len() - 1) as u32;
                        current_object = Some(o);
                        o
                    }
                };
                soup.polygon_object.push(object);
                soup.polygon_line.push(line_no);
                faces.push(Face {
                    line: line_no,
                    refs,
                });
            }
            "o" | "g" => {
                let name: Vec<&str> = tokens.map(|(t, _)| t).collect();
                let name = if name.is_empty() {
                    "default".to_string()
                } else {
                    name.join(" ")
                };
                soup.objects.push(name);
                current_object = Some((soup.objects.len() - 1) as u32);
            }
            "vt" | "vn" | "vp" | "s" | "usemtl" | "mtllib" => {}
            other => warn(&mut soup, line_no, format!("statement '{other}' ignored")),
        }
    }
    let vertex_count = soup.positions.len() as i64;
    for (polygon, face) in faces.iter().enumerate() {
        let mut corners: Vec<u32> = Vec::with_capacity(face.refs.len());
        for &(r, col) in &face.refs {
            if r >= vertex_count {
                return Err(syntax(
                    face.line,
                    col,
                    format!(
                        "vertex {} does not exist (the file has {vertex_count})",
                        r + 1
                    ),
                ));
            }
            let r = r as u32;
            if corners.last() != Some(&r) {
                corners.push(r);
            }
        }
        while corners.len() > 1 && corners.first() == corners.last() {
            corners.pop();
        }
        if corners.len() < 3 {
            warn(
                &mut soup,
                face.line,
                format!("face with {} distinct vertices ignored", corners.len()),
            );
            continue;
        }
        let before = soup.triangles.len();
        if !triangulate(&soup.positions, &corners, &mut soup.triangles) {
            warn(
                &mut soup,
                face.line,
                "polygon is degenerate or self-intersecting: triangulated as well as possible"
                    .into(),
            );
        }
        let added = soup.triangles.len() - before;
        soup.triangle_polygon
            .extend(std::iter::repeat_n(polygon as u32, added));
    }
    if soup.triangles.is_empty() {
        return Err(ObjError::Empty {
            file: file.into(),
            message: "no faces (f statements with 3 or more vertices)".into(),
        });
    }
    Ok(soup)
}

fn warn(soup: &mut PolygonSoup, line: u32, message: String) {
    soup.warning_count += 1;
    if soup.warnings.len() < MAX_WARNINGS {
        soup.warnings.push(ObjWarning { line, message });
    }
}

/// Whitespace-separated tokens with their 1-based column.
fn tokens_with_columns(text: &str) -> impl Iterator<Item = (&str, u32)> {
    let base = text.as_ptr() as usize;
    text.split_ascii_whitespace()
        .filter(|t| !t.is_empty())
        .map(move |t| (t, (t.as_ptr() as usize - base + 1) as u32))
}

/// Triangulate one polygon into `out`, keeping its winding. Ear clipping in the plane of
/// the polygon's Newell normal. Returns false when the polygon had to be forced
/// (degenerate or self-intersecting), true when every ear was a proper ear.
pub fn triangulate(positions: &[DVec3], corners: &[u32], out: &mut Vec<[u32; 3]>) -> bool {
    if corners.len() == 3 {
        out.push([corners[0], corners[1], corners[2]]);
        return true;
    }
    let p: Vec<DVec3> = corners.iter().map(|&c| positions[c as usize]).collect();
    let mut normal = DVec3::ZERO;
    for i in 0..p.len() {
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        normal += DVec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    if normal.length_squared() == 0.0 || !normal.is_finite() {
        fan(corners, out);
        return false;
    }
    let normal = normal.normalize();
    let u = normal.any_orthonormal_vector();
    let v = normal.cross(u);
    // With u × v = normal the polygon runs counter-clockwise in (u, v).
    let q: Vec<DVec2> = p.iter().map(|x| DVec2::new(x.dot(u), x.dot(v))).collect();
    let mut remaining: Vec<usize> = (0..corners.len()).collect();
    let mut proper = true;
    let mut from = 0; // search on from the last ear: O(n²) for ordinary polygons
    while remaining.len() > 3 {
        let m = remaining.len();
        let ear = (0..m)
            .map(|k| (from + k) % m)
            .find(|&i| is_ear(&q, &remaining, i));
        let i = match ear {
            Some(i) => i,
            None => {
                proper = false;
                // No proper ear (self-intersecting or degenerate): clip the most convex corner.
                (0..m)
                    .max_by(|&a, &b| {
                        corner_turn(&q, &remaining, a).total_cmp(&corner_turn(&q, &remaining, b))
                    })
                    .unwrap_or(0)
            }
        };
        let (a, b, c) = (
            remaining[(i + m - 1) % m],
            remaining[i],
            remaining[(i + 1) % m],
        );
        out.push([corners[a], corners[b], corners[c]]);
        remaining.remove(i);
        from = if i == 0 { 0 } else { i - 1 };
    }
    out.push([
        corners[remaining[0]],
        corners[remaining[1]],
        corners[remaining[2]],
    ]);
    proper
}

fn fan(corners: &[u32], out: &mut Vec<[u32; 3]>) {
    for i in 1..corners.len() - 1 {
        out.push([corners[0], corners[i], corners[i + 1]]);
    }
}

fn corner_turn(q: &[DVec2], remaining: &[usize], i: usize) -> f64 {
    let m = remaining.len();
    let (a, b, c) = (
        q[remaining[(i + m - 1) % m]],
        q[remaining[i]],
        q[remaining[(i + 1) % m]],
    );
    crate::geom::cross2(b - a, c - b)
}

fn is_ear(q: &[DVec2], remaining: &[usize], i: usize) -> bool {
    let m = remaining.len();
    let (ia, ib, ic) = (
        remaining[(i + m - 1) % m],
        remaining[i],
        remaining[(i + 1) % m],
    );
    let (a, b, c) = (q[ia], q[ib], q[ic]);
    let area2 = crate::geom::cross2(b - a, c - a);
    if area2 <= 0.0 {
        return false; // reflex or collinear corner
    }
    // No other remaining corner inside (or on) the triangle a b c.
    remaining.iter().all(|&k| {
        if k == ia || k == ib || k == ic || q[k] == a || q[k] == b || q[k] == c {
            return true;
        }
        let x = q[k];
        let d1 = crate::geom::cross2(b - a, x - a);
        let d2 = crate::geom::cross2(c - b, x - b);
        let d3 = crate::geom::cross2(a - c, x - c);
        !(d1 >= 0.0 && d2 >= 0.0 && d3 >= 0.0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area_normal(s: &PolygonSoup) -> DVec3 {
        s.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| s.positions[i as usize]);
                (b - a).cross(c - a) * 0.5
            })
            .sum()
    }

    #[test]
    fn all_reference_forms_crlf_and_no_final_newline() {
        let text = "# a square\r\nv 0 0 0\r\nv 1 0 0 1.0\r\nv 1 1 0\r\n\r\nv 0 1 0\r\nvt 0 0\r\nvn 0 0 1\r\no wall\r\nf 1/1 2//1 3/1/1 -1\r\nusemtl x\r\nfoo bar";
        let s = read_obj(text.as_bytes(), "sq.obj", Unit::M).unwrap();
        assert_eq!(s.positions.len(), 4);
        assert_eq!(s.triangles.len(), 2);
        assert_eq!(s.objects, vec!["wall".to_string()]);
        assert!((area_normal(&s) - DVec3::Z).length() < 1e-12);
        assert_eq!(
            s.warnings,
            vec![ObjWarning {
                line: 12,
                message: "statement 'foo' ignored".into()
            }]
        );
    }

    #[test]
    fn non_convex_polygon_is_triangulated_without_overlap() {
        // An L-shaped hexagon: a fan from vertex 1 (index 0) would cover the notch.
        let text = "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 4 5 6 1 2 3\n";
        let s = read_obj(text.as_bytes(), "l.obj", Unit::M).unwrap();
        assert_eq!(s.triangles.len(), 4);
        // Every triangle has positive area along +z, and the areas sum to the L's area 3.
        let mut total = 0.0;
        for t in &s.triangles {
            let [a, b, c] = t.map(|i| s.positions[i as usize]);
            let z = (b - a).cross(c - a).z * 0.5;
            assert!(z > 0.0, "{t:?}");
            total += z;
        }
        assert!((total - 3.0).abs() < 1e-12);
        assert!(s.warnings.is_empty());
    }

    #[test]
    fn a_comb_polygon_is_triangulated_into_its_area() {
        // A comb of 40 teeth (160 corners, many reflex): areas must add up exactly.
        let mut pts = Vec::new();
        for k in 0..40 {
            let x = k as f64 * 2.0;
            pts.extend([(x, 0.0), (x + 1.0, 0.0), (x + 1.0, 5.0), (x + 2.0, 5.0)]);
        }
        pts.push((80.0, -1.0));
        pts.push((0.0, -1.0));
        let mut text = String::new();
        for (x, y) in &pts {
            text += &format!("v {x} {y} 0\n");
        }
        text += "f";
        for i in 1..=pts.len() {
            text += &format!(" {i}");
        }
        let s = read_obj(text.as_bytes(), "comb.obj", Unit::M).unwrap();
        assert_eq!(s.triangles.len(), pts.len() - 2);
        assert!(s.warnings.is_empty());
        // The comb runs clockwise (east over the teeth, west along y = −1): every triangle
        // keeps that winding and the areas add up to the polygon's.
        let shoelace: f64 = (0..pts.len())
            .map(|i| {
                let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
                p.0 * q.1 - q.0 * p.1
            })
            .sum::<f64>()
            * 0.5;
        assert!(shoelace < 0.0);
        let mut area = 0.0;
        for t in &s.triangles {
            let [a, b, c] = t.map(|i| s.positions[i as usize]);
            let z = (b - a).cross(c - a).z * 0.5;
            assert!(z < 0.0, "{t:?}");
            area += z;
        }
        assert!((area - shoelace).abs() < 1e-9, "{area} vs {shoelace}");
    }

    #[test]
    fn units_scale_to_metres() {
        let s = read_obj(
            b"v 1000 0 0\nv 0 1000 0\nv 0 0 1000\nf 1 2 3",
            "mm.obj",
            Unit::Mm,
        )
        .unwrap();
        assert!((s.positions[0] - DVec3::X).length() < 1e-15);
    }

    #[test]
    fn errors_name_line_and_column() {
        let e = read_obj(b"v 0 0 0\nv 1 x 0\n", "bad.obj", Unit::M).unwrap_err();
        assert_eq!(
            e.to_string(),
            "bad.obj: line 2, column 5: 'x' is not a number"
        );
        let e = read_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", "bad.obj", Unit::M).unwrap_err();
        assert_eq!(
            e.to_string(),
            "bad.obj: line 4, column 7: vertex 7 does not exist (the file has 3)"
        );
        let e = read_obj(b"v 0 0 nan\n", "bad.obj", Unit::M).unwrap_err();
        assert!(e.to_string().contains("line 1, column 7"), "{e}");
        let e = read_obj(b"v 0 0 0\nf 1 -3 1\n", "bad.obj", Unit::M).unwrap_err();
        assert!(
            e.to_string()
                .contains("line 2, column 5: relative index -3"),
            "{e}"
        );
        let e = read_obj(b"v 0 0 0\nf 0 1 1\n", "bad.obj", Unit::M).unwrap_err();
        assert!(e.to_string().contains("index 0"), "{e}");
        assert!(matches!(
            read_obj(b"v 0 0 0\n", "e.obj", Unit::M),
            Err(ObjError::Empty { .. })
        ));
    }

    #[test]
    fn objects_are_kept_per_face() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng wall 2\nf 3 2 1\n";
        let s = read_obj(text.as_bytes(), "o.obj", Unit::M).unwrap();
        assert_eq!(s.objects, vec!["default".to_string(), "wall 2".to_string()]);
        assert_eq!(s.polygon_object, vec![0, 1]);
        assert_eq!(s.triangle_polygon, vec![0, 1]);
    }
}
