//! A geometry's `boundaries` walked down to its surfaces (each a list of rings of vertex
//! indices), with the semantic surface of each from `semantics.values`, which nests one
//! level less than the boundaries (a value per surface, not per ring).

use serde_json::Value;

use super::error::Place;
use super::{CityJsonError, MAX_RING_CORNERS};

/// One surface: its rings (the first is the outer ring) and where it is.
#[derive(Debug, Clone)]
pub(crate) struct Surface {
    /// `[shell][surface]` indices, as text: "[0][3]".
    pub place: String,
    pub rings: Vec<Vec<u32>>,
    /// The CityJSON type of its semantic surface.
    pub semantic: Option<String>,
}

/// Levels of arrays above a surface: MultiSurface [surface], Solid [shell][surface],
/// MultiSolid [solid][shell][surface].
fn surface_depth(geometry_type: &str) -> usize {
    match geometry_type {
        "MultiSurface" | "CompositeSurface" => 1,
        "Solid" => 2,
        _ => 3, // MultiSolid, CompositeSolid
    }
}

fn path_text(path: &[usize]) -> String {
    path.iter().map(|i| format!("[{i}]")).collect()
}

/// The surfaces of a geometry of one of the surface types; `at` names the object and the
/// geometry in errors.
pub(crate) fn geometry_surfaces(
    g: &Value,
    geometry_type: &str,
    vertex_count: usize,
    place: &Place,
    at: &str,
) -> Result<Vec<Surface>, CityJsonError> {
    let boundaries = g
        .get("boundaries")
        .ok_or_else(|| place.invalid(at, "\"boundaries\" is missing"))?;
    let semantic_types: Vec<Option<String>> = match g.get("semantics") {
        None | Some(Value::Null) => Vec::new(),
        Some(s) => {
            let list = s.get("surfaces").and_then(Value::as_array).ok_or_else(|| {
                place.invalid(
                    format!("{at}, semantics"),
                    "\"surfaces\" is missing or not an array",
                )
            })?;
            list.iter()
                .map(|x| x.get("type").and_then(Value::as_str).map(str::to_string))
                .collect()
        }
    };
    let values = g.get("semantics").and_then(|s| s.get("values"));
    let mut out = Vec::new();
    let mut path = Vec::new();
    let walk = Walk {
        depth: surface_depth(geometry_type),
        vertex_count,
        place,
        at,
        semantic_types: &semantic_types,
        values,
    };
    walk.level(boundaries, &mut path, &mut out)?;
    Ok(out)
}

struct Walk<'a> {
    depth: usize,
    vertex_count: usize,
    place: &'a Place<'a>,
    at: &'a str,
    semantic_types: &'a [Option<String>],
    values: Option<&'a Value>,
}

impl Walk<'_> {
    fn level(
        &self,
        v: &Value,
        path: &mut Vec<usize>,
        out: &mut Vec<Surface>,
    ) -> Result<(), CityJsonError> {
        let Some(items) = v.as_array() else {
            return Err(self.place.invalid(
                format!("{}, boundary {}", self.at, path_text(path)),
                "not an array",
            ));
        };
        for (k, item) in items.iter().enumerate() {
            path.push(k);
            if path.len() == self.depth {
                out.push(self.surface(item, path)?);
            } else {
                self.level(item, path, out)?;
            }
            path.pop();
        }
        Ok(())
    }

    fn surface(&self, v: &Value, path: &[usize]) -> Result<Surface, CityJsonError> {
        let here = |p: String, m: String| {
            self.place
                .invalid(format!("{}, boundary {}{p}", self.at, path_text(path)), m)
        };
        let Some(rings) = v.as_array() else {
            return Err(here(String::new(), "not an array of rings".into()));
        };
        let mut out = Vec::with_capacity(rings.len());
        for (r, ring) in rings.iter().enumerate() {
            let Some(ids) = ring.as_array() else {
                return Err(here(
                    format!("[{r}]"),
                    "not an array of vertex indices".into(),
                ));
            };
            if ids.len() > MAX_RING_CORNERS {
                return Err(self.place.limit(
                    format!("{}, boundary {}[{r}]", self.at, path_text(path)),
                    format!(
                        "a ring of {} vertices exceeds the limit of {MAX_RING_CORNERS}",
                        ids.len()
                    ),
                ));
            }
            let mut ring_out = Vec::with_capacity(ids.len());
            for (i, id) in ids.iter().enumerate() {
                let index = id.as_u64().ok_or_else(|| {
                    here(format!("[{r}][{i}]"), format!("{id} is not a vertex index"))
                })?;
                if index >= self.vertex_count as u64 {
                    return Err(here(
                        format!("[{r}]"),
                        format!(
                            "vertex index {index} out of range ({} vertices)",
                            self.vertex_count
                        ),
                    ));
                }
                ring_out.push(index as u32);
            }
            out.push(ring_out);
        }
        Ok(Surface {
            place: path_text(path),
            rings: out,
            semantic: self.semantic(path)?,
        })
    }

    /// `semantics.values` at the surface's path: an index into `semantics.surfaces`, or null.
    fn semantic(&self, path: &[usize]) -> Result<Option<String>, CityJsonError> {
        let Some(mut v) = self.values else {
            return Ok(None);
        };
        for &k in path {
            match v {
                Value::Null => return Ok(None),
                Value::Array(a) => match a.get(k) {
                    Some(x) => v = x,
                    None => return Ok(None),
                },
                _ => {
                    return Err(self.place.invalid(
                        format!("{}, semantics.values{}", self.at, path_text(path)),
                        "not an array where the boundaries nest",
                    ))
                }
            }
        }
        match v {
            Value::Null => Ok(None),
            x => {
                let at = || format!("{}, semantics.values{}", self.at, path_text(path));
                let i = x.as_u64().ok_or_else(|| {
                    self.place
                        .invalid(at(), format!("{x} is not an index into semantics.surfaces"))
                })?;
                match self.semantic_types.get(i as usize) {
                    Some(t) => Ok(t.clone()),
                    None => Err(self.place.invalid(
                        at(),
                        format!(
                            "index {i} out of range ({} semantic surfaces)",
                            self.semantic_types.len()
                        ),
                    )),
                }
            }
        }
    }
}
