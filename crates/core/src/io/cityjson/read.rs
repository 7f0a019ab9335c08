//! A CityJSON file (1.0, 1.1, 2.0) and the city objects of a document (a file, a
//! CityJSONSeq line): version, `transform`, Building / BuildingPart, the geometry chosen by
//! LOD, its soup in the object's local frame.

use std::collections::{BTreeMap, HashMap};

use glam::DVec3;
use serde_json::Value;

use super::boundary::{geometry_surfaces, Surface};
use super::error::Place;
use super::raw::{Objects, RawDocument};
use super::rings::triangulate_surface;
use super::{
    push_note, CityJsonError, CityModel, CityObjectSoup, Frame, ObjectKind, ReadOptions,
    SurfaceSemantic,
};
use super::{
    DETAILED_GEOMETRY_ATTRIBUTE, MAX_CITYJSON_BYTES, MAX_OBJECT_EXTENT, MAX_WORLD_COORDINATE,
};
use crate::io::obj::PolygonSoup;

/// The geometry types read as surfaces (SPEC: "Solid and surface geometries").
pub(crate) const SURFACE_TYPES: [&str; 5] = [
    "MultiSurface",
    "CompositeSurface",
    "Solid",
    "MultiSolid",
    "CompositeSolid",
];
/// The versions read.
pub(crate) const VERSIONS: [&str; 3] = ["1.0", "1.1", "2.0"];

/// Read a CityJSON file: every Building and BuildingPart (or `options.object`) with the
/// geometry of the chosen LOD; `file` names it in errors and notes.
pub fn read_cityjson(
    bytes: &[u8],
    file: &str,
    options: &ReadOptions,
) -> Result<CityModel, CityJsonError> {
    let place = Place::file(file);
    let doc = parse_document(bytes, &place)?;
    expect_type(&doc, "CityJSON", &place)?;
    let version = read_version(doc.version.as_ref(), &place)?;
    let frame = read_transform(doc.transform.as_ref(), &place)?;
    let vertices = doc.vertices.map(|v| v.0).unwrap_or_default();
    let mut model = CityModel {
        version,
        frame,
        objects: Vec::new(),
        notes: Vec::new(),
    };
    let objects = doc.city_objects.unwrap_or(Objects(Vec::new()));
    read_objects(&objects, &vertices, &frame, &place, 0, options, &mut model)?;
    if let Some(id) = &options.object {
        if model.objects.is_empty() {
            return Err(place.invalid(
                format!("object \"{id}\""),
                "no Building or BuildingPart of this id in the file",
            ));
        }
    }
    Ok(model)
}

pub(crate) fn parse_document(bytes: &[u8], place: &Place) -> Result<RawDocument, CityJsonError> {
    if bytes.len() > MAX_CITYJSON_BYTES {
        return Err(place.limit(
            "file",
            format!("{} bytes exceed the limit of {MAX_CITYJSON_BYTES} bytes (docs/formats.md \"Limits\"; stream a city as CityJSONSeq)", bytes.len()),
        ));
    }
    // serde_json's recursion limit (128, MAX_JSON_NESTING) is on: a deep file is an error.
    serde_json::from_slice::<RawDocument>(bytes).map_err(|e| place.json(&e))
}

pub(crate) fn expect_type(
    doc: &RawDocument,
    expected: &str,
    place: &Place,
) -> Result<(), CityJsonError> {
    match doc.kind.as_ref().and_then(Value::as_str) {
        Some(t) if t == expected => Ok(()),
        Some(t) => Err(place.unsupported(
            "\"type\"",
            format!("\"{t}\" where \"{expected}\" is expected"),
        )),
        None => Err(place.invalid(
            "\"type\"",
            format!("missing or not a string (a {expected} document has \"type\": \"{expected}\")"),
        )),
    }
}

/// "1.0", "1.1" or "2.0" (a patch number, "1.0.3", is accepted and dropped).
pub(crate) fn read_version(v: Option<&Value>, place: &Place) -> Result<String, CityJsonError> {
    let Some(text) = v.and_then(Value::as_str) else {
        return Err(place.invalid("\"version\"", "missing or not a string"));
    };
    let mut parts = text.split('.');
    let major_minor = match (parts.next(), parts.next()) {
        (Some(a), Some(b)) => format!("{a}.{b}"),
        _ => text.to_string(),
    };
    if VERSIONS.contains(&major_minor.as_str())
        && parts.all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
    {
        Ok(major_minor)
    } else {
        Err(place.unsupported(
            "\"version\"",
            format!("CityJSON \"{text}\" is not read (versions 1.0, 1.1 and 2.0 are)"),
        ))
    }
}

pub(crate) fn read_transform(t: Option<&Value>, place: &Place) -> Result<Frame, CityJsonError> {
    let Some(t) = t else {
        return Ok(Frame::default());
    };
    let triple = |key: &str| -> Result<DVec3, CityJsonError> {
        let v = t
            .get(key)
            .and_then(Value::as_array)
            .filter(|a| a.len() == 3);
        let v = v.ok_or_else(|| {
            place.invalid(format!("transform.{key}"), "not an array of 3 numbers")
        })?;
        let mut out = [0.0; 3];
        for (k, x) in v.iter().enumerate() {
            out[k] = x.as_f64().filter(|x| x.is_finite()).ok_or_else(|| {
                place.invalid(
                    format!("transform.{key}[{k}]"),
                    format!("{x} is not a finite number"),
                )
            })?;
        }
        Ok(DVec3::from_array(out))
    };
    let scale = triple("scale")?;
    let translate = triple("translate")?;
    for k in 0..3 {
        if !(scale[k] > 1e-9 && scale[k] <= 1e3) {
            return Err(place.invalid(
                format!("transform.scale[{k}]"),
                format!("{:?} is not a scale in (1e-9, 1000]", scale[k]),
            ));
        }
        if translate[k].abs() > MAX_WORLD_COORDINATE {
            return Err(place.invalid(
                format!("transform.translate[{k}]"),
                format!(
                    "{:?} is beyond ±{MAX_WORLD_COORDINATE} m (no map projection reaches it)",
                    translate[k]
                ),
            ));
        }
    }
    Ok(Frame {
        scale,
        translate,
        has_transform: true,
    })
}

/// Every Building and BuildingPart of `objects` into `model` (file order); other types
/// counted in a note. `line` is the CityJSONSeq line (0 in a file).
pub(crate) fn read_objects(
    objects: &Objects,
    vertices: &[[f64; 3]],
    frame: &Frame,
    place: &Place,
    line: u32,
    options: &ReadOptions,
    model: &mut CityModel,
) -> Result<(), CityJsonError> {
    let mut skipped: BTreeMap<String, usize> = BTreeMap::new();
    for (id, value) in &objects.0 {
        if options.object.as_ref().is_some_and(|o| o != id) {
            continue;
        }
        let at = format!("object \"{id}\"");
        let kind = match value.get("type").and_then(Value::as_str) {
            Some("Building") => ObjectKind::Building,
            Some("BuildingPart") => ObjectKind::BuildingPart,
            Some(other) => {
                *skipped.entry(other.to_string()).or_default() += 1;
                continue;
            }
            None => return Err(place.invalid(&at, "\"type\" is missing or not a string")),
        };
        model.objects.push(read_object(
            id, kind, value, vertices, frame, place, line, options,
        )?);
    }
    if !skipped.is_empty() {
        let list: Vec<String> = skipped.iter().map(|(t, n)| format!("{t} ({n})")).collect();
        model.notes.push(format!(
            "city objects of other types skipped (only Building and BuildingPart are built): {}",
            list.join(", ")
        ));
    }
    Ok(())
}

/// An LOD as text ("2", "2.2"; 1.0 files write numbers) and its value for ordering.
fn lod_of(g: &Value) -> Option<(String, f64)> {
    let text = match g.get("lod")? {
        Value::String(s) => s.clone(),
        Value::Number(n) => n.to_string(),
        _ => return None,
    };
    let value: f64 = text.parse().ok().filter(|v: &f64| v.is_finite())?;
    Some((text, value))
}

#[allow(clippy::too_many_arguments)]
fn read_object(
    id: &str,
    kind: ObjectKind,
    value: &Value,
    vertices: &[[f64; 3]],
    frame: &Frame,
    place: &Place,
    line: u32,
    options: &ReadOptions,
) -> Result<CityObjectSoup, CityJsonError> {
    let at = format!("object \"{id}\"");
    let mut notes = Vec::new();
    let mut dropped = 0usize;
    let parent = match value.get("parents") {
        None | Some(Value::Null) => None,
        Some(Value::Array(a)) => match a.first() {
            None => None,
            Some(Value::String(p)) => Some(p.clone()),
            Some(_) => return Err(place.invalid(format!("{at}, parents[0]"), "not a string")),
        },
        Some(_) => return Err(place.invalid(format!("{at}, parents"), "not an array")),
    };
    let geometries: &[Value] = match value.get("geometry") {
        None | Some(Value::Null) => &[],
        Some(Value::Array(a)) => a,
        Some(_) => return Err(place.invalid(format!("{at}, geometry"), "not an array")),
    };
    let detailed = value
        .get("attributes")
        .and_then(|a| a.get(DETAILED_GEOMETRY_ATTRIBUTE))
        .and_then(Value::as_u64)
        .map(|k| k as usize);
    // candidates: (index, type, lod text, lod value)
    let mut candidates: Vec<(usize, &str, String, f64)> = Vec::new();
    for (k, g) in geometries.iter().enumerate() {
        let gat = format!("{at}, geometry {k}");
        let Some(t) = g.get("type").and_then(Value::as_str) else {
            return Err(place.invalid(gat, "\"type\" is missing or not a string"));
        };
        if options.detailed != (detailed == Some(k)) {
            if detailed == Some(k) {
                push_note(
                    &mut notes,
                    &mut dropped,
                    format!("geometry {k}: the detailed surface a previous run added, skipped"),
                );
            }
            continue;
        }
        if t == "GeometryInstance" {
            push_note(
                &mut notes,
                &mut dropped,
                format!(
                    "geometry {k}: a geometry template instance, skipped (templates are not read)"
                ),
            );
            continue;
        }
        if !SURFACE_TYPES.contains(&t) {
            push_note(
                &mut notes,
                &mut dropped,
                format!("geometry {k}: a {t}, skipped (only solids and surfaces are built)"),
            );
            continue;
        }
        let Some((lod, lod_value)) = lod_of(g) else {
            return Err(place.invalid(gat, "\"lod\" is missing or not an LOD (\"2\", \"2.2\")"));
        };
        candidates.push((k, t, lod, lod_value));
    }
    let chosen = match &options.lod {
        Some(want) => {
            let want_value: Option<f64> = want.parse().ok();
            let found = candidates
                .iter()
                .find(|c| Some(c.3) == want_value || &c.2 == want);
            if found.is_none() && !candidates.is_empty() {
                let have: Vec<&str> = candidates.iter().map(|c| c.2.as_str()).collect();
                push_note(
                    &mut notes,
                    &mut dropped,
                    format!("no geometry at LOD {want} (it has LOD {})", have.join(", ")),
                );
            }
            found
        }
        None => {
            candidates.iter().fold(
                None,
                |best: Option<&(usize, &str, String, f64)>, c| match best {
                    Some(b) if b.3 >= c.3 => Some(b),
                    _ => Some(c),
                },
            )
        }
    };
    for c in &candidates {
        if let Some(ch) = chosen {
            if c.0 != ch.0 {
                push_note(
                    &mut notes,
                    &mut dropped,
                    format!(
                        "geometry {}: {} at LOD {} not read (geometry {} at LOD {} is)",
                        c.0, c.1, c.2, ch.0, ch.2
                    ),
                );
            }
        }
    }
    let mut object = CityObjectSoup {
        id: id.to_string(),
        kind,
        parent,
        lod: None,
        geometry_index: None,
        geometry_type: None,
        soup: PolygonSoup {
            objects: vec![id.to_string()],
            ..PolygonSoup::default()
        },
        face_semantics: Vec::new(),
        face_place: Vec::new(),
        face_holes: Vec::new(),
        origin_grid: DVec3::ZERO,
        notes: Vec::new(),
    };
    match chosen {
        Some((k, t, lod, _)) => {
            let gat = format!("{at}, geometry {k}");
            let surfaces = geometry_surfaces(&geometries[*k], t, vertices.len(), place, &gat)?;
            object.lod = Some(lod.clone());
            object.geometry_index = Some(*k);
            object.geometry_type = Some(t.to_string());
            build_soup(
                &mut object,
                &surfaces,
                vertices,
                frame,
                place,
                &gat,
                line,
                &mut notes,
                &mut dropped,
            )?;
        }
        None if geometries.is_empty() && kind == ObjectKind::Building => {
            push_note(
                &mut notes,
                &mut dropped,
                "no geometry of its own (its BuildingParts carry it)".into(),
            );
        }
        None if candidates.is_empty() => push_note(
            &mut notes,
            &mut dropped,
            "no solid or surface geometry to build".into(),
        ),
        None => {}
    }
    if dropped > 0 {
        notes.push(format!("… and {dropped} more notes"));
    }
    object.notes = notes;
    Ok(object)
}

/// The object's local frame and its soup: one polygon per surface, holes kept.
#[allow(clippy::too_many_arguments)]
fn build_soup(
    object: &mut CityObjectSoup,
    surfaces: &[Surface],
    vertices: &[[f64; 3]],
    frame: &Frame,
    place: &Place,
    gat: &str,
    line: u32,
    notes: &mut Vec<String>,
    dropped: &mut usize,
) -> Result<(), CityJsonError> {
    // the used vertices, in order of first use, and their bounding box in grid units
    let mut local_of: HashMap<u32, u32> = HashMap::new();
    let mut used: Vec<u32> = Vec::new();
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for s in surfaces {
        for &v in s.rings.iter().flatten() {
            local_of.entry(v).or_insert_with(|| {
                used.push(v);
                let g = DVec3::from_array(vertices[v as usize]);
                lo = lo.min(g);
                hi = hi.max(g);
                (used.len() - 1) as u32
            });
        }
    }
    if used.is_empty() {
        push_note(notes, dropped, "its geometry has no surface".into());
        return Ok(());
    }
    // Origin: the grid point nearest the box centre, so (vertex − origin) is exact for
    // integer vertices and the local coordinates are small (module comment, "Frame").
    let origin = ((lo + hi) * 0.5).round();
    object.origin_grid = origin;
    for &v in &used {
        let g = DVec3::from_array(vertices[v as usize]);
        let local = (g - origin) * frame.scale;
        let world = frame.translate + g * frame.scale;
        if !local.is_finite() || local.abs().max_element() > MAX_OBJECT_EXTENT {
            return Err(place.limit(
                format!("{gat}, vertex {v}"),
                format!(
                    "{:?} lies more than {MAX_OBJECT_EXTENT} m from the object's centre",
                    vertices[v as usize]
                ),
            ));
        }
        if !world.is_finite() || world.abs().max_element() > MAX_WORLD_COORDINATE {
            return Err(place.limit(
                format!("{gat}, vertex {v}"),
                format!(
                    "{:?} is beyond ±{MAX_WORLD_COORDINATE} m after the transform",
                    vertices[v as usize]
                ),
            ));
        }
        object.soup.positions.push(local);
    }
    let mut with_holes = 0usize;
    for s in surfaces {
        let rings: Vec<Vec<u32>> = s
            .rings
            .iter()
            .map(|r| r.iter().map(|v| local_of[v]).collect())
            .collect();
        let polygon = object.face_semantics.len() as u32;
        let before = object.soup.triangles.len();
        let outcome =
            triangulate_surface(&object.soup.positions, &rings, &mut object.soup.triangles);
        let added = object.soup.triangles.len() - before;
        if let Some(note) = outcome.note {
            push_note(notes, dropped, format!("surface {}: {note}", s.place));
        }
        if added == 0 {
            continue;
        }
        if outcome.holes > 0 {
            with_holes += 1;
        }
        object
            .soup
            .triangle_polygon
            .extend(std::iter::repeat_n(polygon, added));
        object.soup.polygon_object.push(0);
        object.soup.polygon_line.push(line);
        object
            .face_semantics
            .push(s.semantic.as_deref().map(SurfaceSemantic::from_type));
        object.face_place.push(s.place.clone());
        object.face_holes.push(outcome.holes);
    }
    if with_holes > 0 {
        push_note(
            notes,
            dropped,
            format!(
                "{with_holes} surfaces with inner rings: the holes are kept in their triangulation"
            ),
        );
    }
    Ok(())
}
