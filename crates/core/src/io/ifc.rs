//! IFC4 (ISO 16739-1:2018) in the STEP physical file form (ISO 10303-21) of a mesh and an
//! element table: which element each piece belongs to (`io::ifc_groups` builds the table
//! of a corner solution and of a building). docs/formats.md, "IFC4 export", gives the
//! mapping. Pure and deterministic: no clock (the header's time stamp is fixed), GlobalIds
//! derived from the mesh's hash and the entity's role, entities in a fixed order.
//!
//! Structure: IfcProject (SI units: metre, square and cubic metre, radian; one 3d model
//! context with a `Body` sub-context) ⊃ IfcSite ⊃ IfcBuilding ⊃ IfcBuildingStorey
//! (IfcRelAggregates), the storey containing one IfcBuildingElementProxy per element
//! (IfcRelContainedInSpatialStructure). Each element's body is one IfcPolygonalFaceSet
//! over its own IfcCartesianPointList3D (the element's vertices in order of first use)
//! with one IfcIndexedPolygonalFace per planar face (`io::ifc_faces`), holes as
//! IfcIndexedPolygonalFaceWithVoids. No OwnerHistory (optional in IFC4).

use std::fmt::Write;

use super::ifc_faces::{element_faces, face_of_piece, FaceLoops};
use crate::solution::Mesh;

/// One element of the export: an IfcBuildingElementProxy (PredefinedType USERDEFINED,
/// so `object_type` is its type: the detail's name).
#[derive(Debug, Clone, PartialEq)]
pub struct IfcElement {
    pub name: String,
    pub object_type: String,
    pub description: String,
}

/// The elements and, per mesh piece, the index of its element.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ElementTable {
    pub elements: Vec<IfcElement>,
    pub piece_element: Vec<u32>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IfcError {
    #[error("IFC export: {0} (please file an issue)")]
    Table(String),
    #[error("IFC export: vertex {vertex} has a coordinate that is not a finite number (please file an issue)")]
    NonFinite { vertex: usize },
}

impl IfcError {
    /// Both come from the core's own mesh and table: an invariant broken in cornerfold.
    pub fn kind(&self) -> crate::ErrorKind {
        crate::ErrorKind::Internal
    }
}

/// What was written (the CLI's summary; tests count entities in the text instead).
#[derive(Debug, Clone, PartialEq, Eq, Default, serde::Serialize)]
pub struct IfcSummary {
    pub elements: usize,
    pub faces: usize,
    pub faces_with_voids: usize,
    pub points: usize,
}

const ALPHABET: &[u8; 64] = b"0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";

/// An IfcGloballyUniqueId (22 characters of the IFC base-64 alphabet, 128 bits) derived
/// from `seed` by 128-bit FNV-1a: the same content gives the same id.
pub fn global_id(seed: &str) -> String {
    const OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
    const PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;
    let mut h = OFFSET;
    for &b in seed.as_bytes() {
        h ^= u128::from(b);
        h = h.wrapping_mul(PRIME);
    }
    let mut s = String::with_capacity(22);
    s.push(ALPHABET[(h >> 126) as usize & 3] as char);
    for i in 0..21 {
        s.push(ALPHABET[(h >> (120 - 6 * i)) as usize & 63] as char);
    }
    s
}

/// A STEP string literal: ' and \ doubled, printable ASCII as is, anything else as
/// `\X2\hhhh\X0\` (UTF-16 code units, ISO 10303-21 §6.4.3).
pub fn step_string(text: &str) -> String {
    let mut out = String::from("'");
    let mut wide = String::new();
    let flush = |out: &mut String, wide: &mut String| {
        if !wide.is_empty() {
            let _ = write!(out, "\\X2\\{wide}\\X0\\");
            wide.clear();
        }
    };
    for c in text.chars() {
        if (' '..='~').contains(&c) {
            flush(&mut out, &mut wide);
            match c {
                '\'' => out.push_str("''"),
                '\\' => out.push_str("\\\\"),
                _ => out.push(c),
            }
        } else {
            let mut units = [0u16; 2];
            for u in c.encode_utf16(&mut units) {
                let _ = write!(wide, "{u:04X}");
            }
        }
    }
    flush(&mut out, &mut wide);
    out.push('\'');
    out
}

/// A STEP REAL that reads back as the same f64: the shortest round-trip digits, always
/// with a decimal point, exponent as `E` (`1.5`, `-0.25`, `1.E-7`).
pub fn step_real(x: f64) -> String {
    let s = format!("{x:?}");
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => format!("{m}E{e}"),
        Some((m, e)) => format!("{m}.E{e}"),
        None if s.contains('.') => s,
        None => format!("{s}."),
    }
}

struct Step {
    data: String,
    next: u32,
}

impl Step {
    fn add(&mut self, entity: &str) -> u32 {
        let id = self.next;
        self.next += 1;
        let _ = writeln!(self.data, "#{id}={entity};");
        id
    }
}

fn refs(ids: &[u32]) -> String {
    ids.iter()
        .map(|i| format!("#{i}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn index_list(local: &[u32], ids: &[u32]) -> String {
    let inner: Vec<String> = ids
        .iter()
        .map(|&v| (local[v as usize] + 1).to_string())
        .collect();
    format!("({})", inner.join(","))
}

/// The mesh as an IFC4 file named `file_name` (the header's FILE_NAME) with the project
/// called `project`.
pub fn write_ifc(
    mesh: &Mesh,
    table: &ElementTable,
    project: &str,
    file_name: &str,
) -> Result<(String, IfcSummary), IfcError> {
    if table.piece_element.len() != mesh.pieces.len() {
        return Err(IfcError::Table(format!(
            "{} element entries for {} pieces",
            table.piece_element.len(),
            mesh.pieces.len()
        )));
    }
    if let Some(vertex) = mesh.positions.iter().position(|p| !p.is_finite()) {
        return Err(IfcError::NonFinite { vertex });
    }
    let mut tris_of: Vec<Vec<usize>> = vec![Vec::new(); table.elements.len()];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        if tri.iter().any(|&v| v as usize >= mesh.positions.len()) {
            return Err(IfcError::Table(format!(
                "triangle {t} names a vertex that does not exist"
            )));
        }
        let element = mesh
            .triangle_piece
            .get(t)
            .and_then(|&p| table.piece_element.get(p as usize));
        match element.and_then(|&e| tris_of.get_mut(e as usize)) {
            Some(list) => list.push(t),
            None => {
                return Err(IfcError::Table(format!(
                    "triangle {t} has no piece or its piece no element"
                )))
            }
        }
    }
    let content = mesh.hash();
    let id = |role: &str| step_string(&global_id(&format!("cornerfold {content} {role}")));
    let mut s = Step {
        data: String::new(),
        next: 1,
    };
    let origin = s.add("IFCCARTESIANPOINT((0.,0.,0.))");
    let z = s.add("IFCDIRECTION((0.,0.,1.))");
    let x = s.add("IFCDIRECTION((1.,0.,0.))");
    let world = s.add(&format!("IFCAXIS2PLACEMENT3D(#{origin},#{z},#{x})"));
    let context = s.add(&format!(
        "IFCGEOMETRICREPRESENTATIONCONTEXT($,'Model',3,1.E-05,#{world},$)"
    ));
    let body = s.add(&format!(
        "IFCGEOMETRICREPRESENTATIONSUBCONTEXT('Body','Model',*,*,*,*,#{context},$,.MODEL_VIEW.,$)"
    ));
    let units = [
        s.add("IFCSIUNIT(*,.LENGTHUNIT.,$,.METRE.)"),
        s.add("IFCSIUNIT(*,.AREAUNIT.,$,.SQUARE_METRE.)"),
        s.add("IFCSIUNIT(*,.VOLUMEUNIT.,$,.CUBIC_METRE.)"),
        s.add("IFCSIUNIT(*,.PLANEANGLEUNIT.,$,.RADIAN.)"),
    ];
    let unit_assignment = s.add(&format!("IFCUNITASSIGNMENT(({}))", refs(&units)));
    let name = step_string(project);
    let project_id = s.add(&format!(
        "IFCPROJECT({},$,{name},$,$,$,$,(#{context}),#{unit_assignment})",
        id("project")
    ));
    let place = |s: &mut Step, rel: Option<u32>| {
        let rel = rel.map_or("$".into(), |r| format!("#{r}"));
        s.add(&format!("IFCLOCALPLACEMENT({rel},#{world})"))
    };
    let site_place = place(&mut s, None);
    let site = s.add(&format!(
        "IFCSITE({},$,'Site',$,$,#{site_place},$,$,.ELEMENT.,$,$,$,$,$)",
        id("site")
    ));
    let building_place = place(&mut s, Some(site_place));
    let building = s.add(&format!(
        "IFCBUILDING({},$,{name},$,$,#{building_place},$,$,.ELEMENT.,$,$,$)",
        id("building")
    ));
    let storey_place = place(&mut s, Some(building_place));
    let storey = s.add(&format!(
        "IFCBUILDINGSTOREY({},$,'Storey',$,$,#{storey_place},$,$,.ELEMENT.,0.)",
        id("storey")
    ));
    s.add(&format!(
        "IFCRELAGGREGATES({},$,$,$,#{project_id},(#{site}))",
        id("project-site")
    ));
    s.add(&format!(
        "IFCRELAGGREGATES({},$,$,$,#{site},(#{building}))",
        id("site-building")
    ));
    s.add(&format!(
        "IFCRELAGGREGATES({},$,$,$,#{building},(#{storey}))",
        id("building-storey")
    ));

    let face_of = face_of_piece(mesh);
    let mut local = vec![u32::MAX; mesh.positions.len()];
    let mut summary = IfcSummary::default();
    let mut products = Vec::new();
    for (e, (element, tris)) in table.elements.iter().zip(&tris_of).enumerate() {
        if tris.is_empty() {
            continue; // an IfcPolygonalFaceSet needs at least one face
        }
        let mut used: Vec<u32> = Vec::new();
        for &t in tris {
            for v in mesh.triangles[t] {
                if local[v as usize] == u32::MAX {
                    local[v as usize] = used.len() as u32;
                    used.push(v);
                }
            }
        }
        let coords: Vec<String> = used
            .iter()
            .map(|&v| {
                let p = mesh.positions[v as usize];
                format!("({},{},{})", step_real(p.x), step_real(p.y), step_real(p.z))
            })
            .collect();
        let points = s.add(&format!("IFCCARTESIANPOINTLIST3D(({}))", coords.join(",")));
        let faces: Vec<FaceLoops> = element_faces(mesh, tris, &face_of);
        let mut face_ids = Vec::with_capacity(faces.len());
        for f in &faces {
            let outer = index_list(&local, &f.outer);
            face_ids.push(if f.inner.is_empty() {
                s.add(&format!("IFCINDEXEDPOLYGONALFACE({outer})"))
            } else {
                summary.faces_with_voids += 1;
                let inner: Vec<String> = f.inner.iter().map(|l| index_list(&local, l)).collect();
                s.add(&format!(
                    "IFCINDEXEDPOLYGONALFACEWITHVOIDS({outer},({}))",
                    inner.join(",")
                ))
            });
        }
        let closed = if is_closed(mesh, tris) { ".T." } else { ".F." };
        let face_set = s.add(&format!(
            "IFCPOLYGONALFACESET(#{points},{closed},({}),$)",
            refs(&face_ids)
        ));
        let shape = s.add(&format!(
            "IFCSHAPEREPRESENTATION(#{body},'Body','Tessellation',(#{face_set}))"
        ));
        let product_shape = s.add(&format!("IFCPRODUCTDEFINITIONSHAPE($,$,(#{shape}))"));
        let element_place = place(&mut s, Some(storey_place));
        let guid = id(&format!("element {e} {}", element.name));
        let (n, d, o) = (
            step_string(&element.name),
            step_string(&element.description),
            step_string(&element.object_type),
        );
        products.push(s.add(&format!("IFCBUILDINGELEMENTPROXY({guid},$,{n},{d},{o},#{element_place},#{product_shape},$,.USERDEFINED.)")));
        summary.elements += 1;
        summary.faces += faces.len();
        summary.points += used.len();
        for v in used {
            local[v as usize] = u32::MAX;
        }
    }
    if !products.is_empty() {
        s.add(&format!(
            "IFCRELCONTAINEDINSPATIALSTRUCTURE({},$,$,$,({}),#{storey})",
            id("storey-contains"),
            refs(&products)
        ));
    }
    let mut out = String::with_capacity(s.data.len() + 512);
    out.push_str("ISO-10303-21;\nHEADER;\n");
    out.push_str("FILE_DESCRIPTION(('ViewDefinition [ReferenceView]'),'2;1');\n");
    let generator = step_string(&format!("cornerfold {}", crate::VERSION));
    // Fixed time stamp: the same building gives the same file (docs/formats.md).
    let _ = writeln!(
        out,
        "FILE_NAME({},'1970-01-01T00:00:00',(''),(''),{generator},{generator},'');",
        step_string(file_name)
    );
    out.push_str("FILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n");
    out.push_str(&s.data);
    out.push_str("ENDSEC;\nEND-ISO-10303-21;\n");
    Ok((out, summary))
}

/// Every edge of the element's triangles used exactly twice (IfcPolygonalFaceSet.Closed).
fn is_closed(mesh: &Mesh, tris: &[usize]) -> bool {
    let mut count = std::collections::BTreeMap::<(u32, u32), u32>::new();
    for &t in tris {
        let tri = mesh.triangles[t];
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    count.values().all(|&c| c == 2)
}

#[cfg(test)]
#[path = "ifc_tests.rs"]
mod tests;
