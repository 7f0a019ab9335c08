//! CityJSON 2.0 out: the input model as it was, each built object with its detailed surface
//! added as one more geometry (a Solid where the mesh is one closed shell, else a
//! MultiSurface), semantic surfaces per polygon, the detail names as attributes, in the
//! input's coordinates.
//!
//! Coordinates: the output keeps the input's `translate` and divides its `scale` by the
//! smallest power of ten that makes it ≤ 0.1 mm (1 mm grids become 0.1 mm grids), so every
//! input vertex is written exactly (its integer × 10ⁿ) and the detailed surface is rounded
//! to 0.1 mm, not to the input's millimetre. A file without `transform` gets one of scale
//! 0.1 mm and translate 0, its vertices rounded to that grid.
//!
//! Semantics of the detailed surface: each triangle takes the semantic surface of the
//! nearest input polygon (distance of its centroid to that polygon's plane) among those
//! whose normal is within 45° of its own, none when no input polygon faces its way.
//! Triangles of one semantic and one part of the building (an edge's detail, a face's
//! interior, a corner's cap) are joined into planar polygons with holes
//! (`io::ifc_faces::element_faces`, as the IFC writer does).

use std::collections::BTreeMap;

use glam::DVec3;
use serde_json::{json, Map, Value};

use super::error::Place;
use super::{
    CityJsonError, CityObjectSoup, Frame, SeqHeader, SurfaceSemantic, DETAILED_GEOMETRY_ATTRIBUTE,
    DETAILS_ATTRIBUTE,
};
use crate::building::{BuildingSolved, PieceRole};
use crate::io::ifc_faces::{element_faces, face_of_piece};

/// Finest output grid before `scale` is refined, metres.
const OUTPUT_GRID: f64 = 1e-4;
/// cos 45°: an input polygon lends its semantic to triangles facing within 45° of it.
const SEMANTIC_COS: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// Triangles of one semantic and one part of the building, as polygons.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceGroup {
    pub semantic: Option<SurfaceSemantic>,
    /// "edge 3", "face 2", "corner 1 cap".
    pub part: String,
    /// The detail of the edge the part belongs to.
    pub detail: Option<String>,
    /// Rings (outer first, then holes) of indices into `DetailedSurface::positions`.
    pub polygons: Vec<Vec<Vec<u32>>>,
}

/// One object's detailed surface, ready to be written.
#[derive(Debug, Clone, PartialEq)]
pub struct DetailedSurface {
    pub id: String,
    pub lod: String,
    /// One closed shell: written as a Solid.
    pub closed: bool,
    /// The object's local frame origin (grid units of the input).
    pub origin_grid: DVec3,
    /// Local coordinates (metres from the origin).
    pub positions: Vec<DVec3>,
    pub groups: Vec<SurfaceGroup>,
    /// The detail names used, sorted.
    pub details: Vec<String>,
}

impl DetailedSurface {
    /// Per semantic type name ("none" without): the number of polygons and their area, in
    /// name order (as `CityObjectSoup::semantic_areas` counts a read-back soup).
    pub fn semantic_areas(&self) -> Vec<(String, usize, f64)> {
        let mut out: BTreeMap<String, (usize, f64)> = BTreeMap::new();
        for g in &self.groups {
            let e = out
                .entry(
                    g.semantic
                        .as_ref()
                        .map_or("none", |s| s.type_name())
                        .to_string(),
                )
                .or_default();
            for p in &g.polygons {
                e.0 += 1;
                e.1 += polygon_area(&self.positions, p);
            }
        }
        out.into_iter().map(|(k, (n, a))| (k, n, a)).collect()
    }
}

/// Area of a polygon with holes (Newell vectors: the holes run the other way).
fn polygon_area(positions: &[DVec3], rings: &[Vec<u32>]) -> f64 {
    let mut n = DVec3::ZERO;
    for r in rings {
        for k in 0..r.len() {
            let (a, b) = (
                positions[r[k] as usize],
                positions[r[(k + 1) % r.len()] as usize],
            );
            n += a.cross(b);
        }
    }
    0.5 * n.length()
}

/// The detailed surface of a built object (`solved` from its soup in its local frame).
pub fn detailed_surface(object: &CityObjectSoup, solved: &BuildingSolved) -> DetailedSurface {
    let mesh = &solved.mesh;
    let soup = &object.soup;
    // the input triangles' planes and their polygons' semantics
    let planes: Vec<(DVec3, DVec3, Option<&SurfaceSemantic>)> = soup
        .triangles
        .iter()
        .zip(&soup.triangle_polygon)
        .filter_map(|(t, &p)| {
            let [a, b, c] = t.map(|i| soup.positions[i as usize]);
            let n = (b - a).cross(c - a).normalize_or_zero();
            (n != DVec3::ZERO).then(|| {
                (
                    a,
                    n,
                    object
                        .face_semantics
                        .get(p as usize)
                        .and_then(Option::as_ref),
                )
            })
        })
        .collect();
    let detail_of = |e: u32| {
        solved
            .assign
            .get(e as usize)
            .and_then(|a| a.detail.as_ref())
            .map(crate::io::ifc_groups::detail_source_name)
    };
    // (semantic, part) → (the part's detail, its triangles)
    type Groups = BTreeMap<(Option<SurfaceSemantic>, String), (Option<String>, Vec<usize>)>;
    let mut groups: Groups = BTreeMap::new();
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|i| mesh.positions[i as usize]);
        let n = (b - a).cross(c - a).normalize_or_zero();
        let centroid = (a + b + c) / 3.0;
        let mut best: Option<(f64, Option<&SurfaceSemantic>)> = None;
        for &(p, m, s) in &planes {
            if n.dot(m) >= SEMANTIC_COS {
                let d = m.dot(centroid - p).abs();
                if best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, s));
                }
            }
        }
        let semantic = best.and_then(|(_, s)| s.cloned());
        let piece = mesh.triangle_piece.get(t).copied().unwrap_or(u32::MAX) as usize;
        let (part, detail) = match (
            solved.roles.get(piece).copied(),
            mesh.pieces.get(piece).and_then(|p| p.owner_edge),
        ) {
            (Some(PieceRole::EdgeSweep { edge }), _)
            | (Some(PieceRole::Corner { .. }), Some(edge)) => {
                (format!("edge {edge}"), detail_of(edge))
            }
            (Some(PieceRole::FaceInterior { face }), _) => (format!("face {face}"), None),
            (Some(PieceRole::Corner { corner }), None) => (format!("corner {corner} cap"), None),
            (None, _) => ("unassigned".to_string(), None),
        };
        groups
            .entry((semantic, part))
            .or_insert((detail, Vec::new()))
            .1
            .push(t);
    }
    let face_of = face_of_piece(mesh);
    let groups = groups
        .into_iter()
        .map(|((semantic, part), (detail, tris))| {
            let polygons = element_faces(mesh, &tris, &face_of)
                .into_iter()
                .map(|f| std::iter::once(f.outer).chain(f.inner).collect())
                .collect();
            SurfaceGroup {
                semantic,
                part,
                detail,
                polygons,
            }
        })
        .collect();
    let mut details: Vec<String> = solved
        .assign
        .iter()
        .filter_map(|a| a.detail.as_ref())
        .map(crate::io::ifc_groups::detail_source_name)
        .collect();
    details.sort();
    details.dedup();
    DetailedSurface {
        id: object.id.clone(),
        lod: object.lod.clone().unwrap_or_else(|| "2".into()),
        closed: solved.verdict.closed_manifold && solved.verdict.components == 1,
        origin_grid: object.origin_grid,
        positions: mesh.positions.clone(),
        groups,
        details,
    }
}

/// The output grid: per axis the factor 10ⁿ the input scale is divided by.
fn refinement(frame: &Frame) -> DVec3 {
    let scale = if frame.has_transform {
        frame.scale
    } else {
        DVec3::ONE
    };
    let k = |s: f64| {
        let mut k = 1.0;
        while s / k > OUTPUT_GRID * (1.0 + 1e-9) && k < 1e12 {
            k *= 10.0;
        }
        k
    };
    DVec3::new(k(scale.x), k(scale.y), k(scale.z))
}

fn out_transform(frame: &Frame) -> Value {
    let scale = if frame.has_transform {
        frame.scale
    } else {
        DVec3::ONE
    };
    let s = scale / refinement(frame);
    json!({"scale": s.to_array(), "translate": frame.translate.to_array()})
}

/// A coordinate reference in 1.0's form (`urn:ogc:def:crs:EPSG::7415`) or as a bare
/// `EPSG:7415` in 2.0's form (`https://www.opengis.net/def/crs/EPSG/0/7415`).
fn reference_system(v: &Value) -> Value {
    let Some(s) = v.as_str() else {
        return v.clone();
    };
    let code = s
        .strip_prefix("urn:ogc:def:crs:EPSG::")
        .or_else(|| s.strip_prefix("EPSG:"));
    match code {
        Some(c) if c.bytes().all(|b| b.is_ascii_digit()) => {
            json!(format!("https://www.opengis.net/def/crs/EPSG/0/{c}"))
        }
        _ => v.clone(),
    }
}

/// The members of 2.0's `metadata` kept from the input's.
fn metadata(v: &Value) -> Option<Value> {
    let m = v.as_object()?;
    let mut out = Map::new();
    for key in ["geographicalExtent", "identifier", "referenceDate", "title"] {
        if let Some(x) = m.get(key) {
            out.insert(key.into(), x.clone());
        }
    }
    if let Some(r) = m.get("referenceSystem") {
        out.insert("referenceSystem".into(), reference_system(r));
    }
    Some(Value::Object(out))
}

/// One input city object brought to 2.0's form: LODs as strings (1.0 wrote numbers), an
/// `address` object as an array of one (1.1 → 2.0).
fn upgrade_object(o: &mut Value) {
    if let Some(gs) = o.get_mut("geometry").and_then(Value::as_array_mut) {
        for g in gs {
            if let Some(Value::Number(n)) = g.get("lod") {
                let text = n.to_string();
                g["lod"] = json!(text);
            }
        }
    }
    if let Some(a) = o.get_mut("address") {
        if a.is_object() {
            *a = json!([a.take()]);
        }
    }
}

/// Rewrite a document's `vertices` onto the output grid and add each built object's
/// detailed surface (a file, or one CityJSONSeq feature).
fn rewrite(
    doc: &mut Map<String, Value>,
    frame: &Frame,
    built: &[DetailedSurface],
    place: &Place,
) -> Result<(), CityJsonError> {
    let k = refinement(frame);
    let grid = |v: DVec3| -> Value {
        let g = (v * k).round();
        json!([g.x as i64, g.y as i64, g.z as i64])
    };
    let mut vertices: Vec<Value> = Vec::new();
    if let Some(vs) = doc.get("vertices").and_then(Value::as_array) {
        for (i, v) in vs.iter().enumerate() {
            let xyz: Option<Vec<f64>> = v
                .as_array()
                .map(|a| a.iter().filter_map(Value::as_f64).collect());
            match xyz.as_deref() {
                Some([x, y, z]) => vertices.push(grid(DVec3::new(*x, *y, *z))),
                _ => return Err(place.invalid(format!("vertices[{i}]"), "not three numbers")),
            }
        }
    }
    let scale = if frame.has_transform {
        frame.scale
    } else {
        DVec3::ONE
    };
    let objects = doc.get_mut("CityObjects").and_then(Value::as_object_mut);
    let Some(objects) = objects else {
        return Err(place.invalid("CityObjects", "missing or not an object"));
    };
    for o in objects.values_mut() {
        upgrade_object(o);
    }
    // a surface without polygons (no triangle was built) adds nothing
    for d in built
        .iter()
        .filter(|d| d.groups.iter().any(|g| !g.polygons.is_empty()))
    {
        let Some(o) = objects.get_mut(&d.id) else {
            return Err(CityJsonError::Internal {
                file: place.file.into(),
                message: format!("object \"{}\" built but not in the document", d.id),
            });
        };
        let base = vertices.len() as u64;
        for &p in &d.positions {
            // grid units of the output: origin × 10ⁿ exactly, plus the local offset rounded
            let g = d.origin_grid * k + (p / scale * k).round();
            vertices.push(json!([g.x as i64, g.y as i64, g.z as i64]));
        }
        let mut surfaces = Vec::new();
        let mut boundaries = Vec::new();
        let mut values = Vec::new();
        for g in &d.groups {
            // a polygon no input polygon faces (module comment) has no semantic: null
            let index = match &g.semantic {
                None => Value::Null,
                Some(semantic) => {
                    let mut s = Map::new();
                    s.insert("type".into(), json!(semantic.type_name()));
                    s.insert("cornerfold_part".into(), json!(g.part));
                    if let Some(detail) = &g.detail {
                        s.insert("cornerfold_detail".into(), json!(detail));
                    }
                    surfaces.push(Value::Object(s));
                    json!(surfaces.len() - 1)
                }
            };
            for polygon in &g.polygons {
                boundaries.push(json!(polygon
                    .iter()
                    .map(|r| r.iter().map(|&v| base + u64::from(v)).collect::<Vec<_>>())
                    .collect::<Vec<_>>()));
                values.push(index.clone());
            }
        }
        let geometry = if d.closed {
            json!({"type": "Solid", "lod": d.lod, "boundaries": [boundaries], "semantics": {"surfaces": surfaces, "values": [values]}})
        } else {
            json!({"type": "MultiSurface", "lod": d.lod, "boundaries": boundaries, "semantics": {"surfaces": surfaces, "values": values}})
        };
        let geometries = o
            .as_object_mut()
            .map(|m| m.entry("geometry").or_insert_with(|| json!([])));
        let Some(Value::Array(geometries)) = geometries else {
            return Err(place.invalid(format!("object \"{}\", geometry", d.id), "not an array"));
        };
        geometries.push(geometry);
        let index = geometries.len() - 1;
        let attributes = o
            .as_object_mut()
            .map(|m| m.entry("attributes").or_insert_with(|| json!({})));
        let Some(Value::Object(attributes)) = attributes else {
            return Err(place.invalid(format!("object \"{}\", attributes", d.id), "not an object"));
        };
        attributes.insert(DETAILED_GEOMETRY_ATTRIBUTE.into(), json!(index));
        attributes.insert(DETAILS_ATTRIBUTE.into(), json!(d.details));
    }
    doc.insert("vertices".into(), Value::Array(vertices));
    Ok(())
}

fn parse_object(bytes: &[u8], place: &Place) -> Result<Map<String, Value>, CityJsonError> {
    match serde_json::from_slice::<Value>(bytes) {
        Ok(Value::Object(m)) => Ok(m),
        Ok(_) => Err(place.invalid("document", "not a JSON object")),
        Err(e) => Err(place.json(&e)),
    }
}

/// The document as text with its members in a fixed order (type, version, transform,
/// metadata, the rest by name, CityObjects, vertices) and the city objects in the order of
/// the input (`order`: serde_json's map would sort them by id).
fn to_text(
    v: &Map<String, Value>,
    order: &[String],
    place: &Place,
) -> Result<String, CityJsonError> {
    struct Objects<'a>(&'a Map<String, Value>, &'a [String]);
    impl serde::Serialize for Objects<'_> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            use serde::ser::SerializeMap;
            let mut m = s.serialize_map(Some(self.0.len()))?;
            for id in self.1.iter().filter(|id| self.0.contains_key(*id)) {
                m.serialize_entry(id, &self.0[id])?;
            }
            for (id, o) in self.0.iter().filter(|(id, _)| !self.1.contains(id)) {
                m.serialize_entry(id, o)?;
            }
            m.end()
        }
    }
    struct Doc<'a>(&'a Map<String, Value>, &'a [String]);
    impl serde::Serialize for Doc<'_> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            use serde::ser::SerializeMap;
            const FIRST: [&str; 5] = ["type", "id", "version", "transform", "metadata"];
            const LAST: [&str; 2] = ["CityObjects", "vertices"];
            let mut m = s.serialize_map(Some(self.0.len()))?;
            for k in FIRST {
                if let Some(x) = self.0.get(k) {
                    m.serialize_entry(k, x)?;
                }
            }
            for (k, x) in self
                .0
                .iter()
                .filter(|(k, _)| !FIRST.contains(&k.as_str()) && !LAST.contains(&k.as_str()))
            {
                m.serialize_entry(k, x)?;
            }
            if let Some(Value::Object(objects)) = self.0.get("CityObjects") {
                m.serialize_entry("CityObjects", &Objects(objects, self.1))?;
            }
            if let Some(x) = self.0.get("vertices") {
                m.serialize_entry("vertices", x)?;
            }
            m.end()
        }
    }
    serde_json::to_string(&Doc(v, order)).map_err(|e| CityJsonError::Internal {
        file: place.file.into(),
        message: e.to_string(),
    })
}

/// The ids of `CityObjects` in the order of the input.
fn object_order(bytes: &[u8]) -> Vec<String> {
    #[derive(serde::Deserialize)]
    struct Order {
        #[serde(rename = "CityObjects")]
        objects: Option<Keys>,
    }
    struct Keys(Vec<String>);
    impl<'de> serde::Deserialize<'de> for Keys {
        fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            struct V;
            impl<'de> serde::de::Visitor<'de> for V {
                type Value = Keys;
                fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                    f.write_str("an object")
                }
                fn visit_map<A: serde::de::MapAccess<'de>>(
                    self,
                    mut map: A,
                ) -> Result<Keys, A::Error> {
                    let mut out = Vec::new();
                    while let Some((k, _)) = map.next_entry::<String, serde::de::IgnoredAny>()? {
                        out.push(k);
                    }
                    Ok(Keys(out))
                }
            }
            d.deserialize_map(V)
        }
    }
    // the document parsed as a whole already; a failure here only loses the order
    serde_json::from_slice::<Order>(bytes)
        .ok()
        .and_then(|o| o.objects)
        .map_or(Vec::new(), |k| k.0)
}

/// A CityJSON 2.0 file: the input file (`bytes`, as read) with the detailed surfaces added.
pub fn write_cityjson(
    bytes: &[u8],
    file: &str,
    built: &[DetailedSurface],
) -> Result<String, CityJsonError> {
    let place = Place::file(file);
    let mut doc = parse_object(bytes, &place)?;
    let frame = super::read::read_transform(doc.get("transform"), &place)?;
    rewrite(&mut doc, &frame, built, &place)?;
    doc.insert("type".into(), json!("CityJSON"));
    doc.insert("version".into(), json!("2.0"));
    doc.insert("transform".into(), out_transform(&frame));
    match doc.get("metadata").and_then(metadata) {
        Some(m) => doc.insert("metadata".into(), m),
        None => doc.remove("metadata"),
    };
    to_text(&doc, &object_order(bytes), &place)
}

/// The first line of a written CityJSONSeq: 2.0, the output `transform`, no objects.
pub fn write_seq_header(
    bytes: &[u8],
    file: &str,
    header: &SeqHeader,
) -> Result<String, CityJsonError> {
    let place = Place::seq_line(file, 1);
    let input = parse_object(bytes, &place)?;
    let mut doc = Map::new();
    doc.insert("type".into(), json!("CityJSON"));
    doc.insert("version".into(), json!("2.0"));
    doc.insert("transform".into(), out_transform(&header.frame));
    if let Some(m) = input.get("metadata").and_then(metadata) {
        doc.insert("metadata".into(), m);
    }
    for key in ["extensions", "geometry-templates"] {
        if let Some(x) = input.get(key) {
            doc.insert(key.into(), x.clone());
        }
    }
    doc.insert("CityObjects".into(), json!({}));
    doc.insert("vertices".into(), json!([]));
    to_text(&doc, &object_order(bytes), &place)
}

/// One CityJSONFeature line of a written CityJSONSeq (`bytes` the input line).
pub fn write_seq_feature(
    header: &SeqHeader,
    bytes: &[u8],
    file: &str,
    line: usize,
    built: &[DetailedSurface],
) -> Result<String, CityJsonError> {
    let place = Place::seq_line(file, line);
    let mut doc = parse_object(bytes, &place)?;
    rewrite(&mut doc, &header.frame, built, &place)?;
    doc.insert("type".into(), json!("CityJSONFeature"));
    for key in [
        "version",
        "transform",
        "metadata",
        "extensions",
        "geometry-templates",
    ] {
        doc.remove(key);
    }
    if !doc.contains_key("id") {
        let first = doc
            .get("CityObjects")
            .and_then(Value::as_object)
            .and_then(|m| m.keys().next().cloned())
            .unwrap_or_default();
        doc.insert("id".into(), json!(first));
    }
    to_text(&doc, &object_order(bytes), &place)
}
