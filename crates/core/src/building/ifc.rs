//! The element table of a solved building's IFC export (docs/formats.md, "IFC4 export"):
//! one element per building edge with a detail (its corners' pieces of that detail and the
//! edge sweep between them), one per face interior (the plain part of a building face),
//! one per corner for its pieces that belong to no edge (cap, hole closings, cappings).
//! The building's side of `io::ifc_groups`, so the writer does not depend on the building.

use super::{BuildingSolved, PieceRole};
use crate::io::ifc::{write_ifc, ElementTable, IfcElement, IfcSummary};
use crate::io::ifc_groups::{detail_source_name, table, IfcExportError};

/// A building element key, in export order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Part {
    Edge(u32),
    Face(u32),
    Corner(u32),
}

/// A solved building's elements.
pub fn building_table(solved: &BuildingSolved) -> ElementTable {
    let mesh = &solved.mesh;
    let key_of = |p: usize| match (solved.roles.get(p), mesh.pieces[p].owner_edge) {
        (Some(PieceRole::EdgeSweep { edge }), _) => Part::Edge(*edge),
        (Some(PieceRole::FaceInterior { face }), _) => Part::Face(*face),
        (Some(PieceRole::Corner { .. }), Some(edge)) => Part::Edge(edge),
        (Some(PieceRole::Corner { corner }), None) => Part::Corner(*corner),
        (None, _) => Part::Corner(u32::MAX),
    };
    table(mesh, key_of, |part| match part {
        Part::Edge(e) => {
            let detail = solved
                .assign
                .get(e as usize)
                .and_then(|a| a.detail.as_ref())
                .map_or("no detail".into(), detail_source_name);
            IfcElement { name: format!("edge {e}: {detail}"), object_type: detail, description: format!("building edge {e}: its corners' pieces of the detail and the edge sweep between them") }
        }
        Part::Face(f) => IfcElement {
            name: format!("face {f}"),
            object_type: "face interior".into(),
            description: format!(
                "building face {f}: the plain part between the corner and edge pieces"
            ),
        },
        Part::Corner(c) => IfcElement {
            name: format!("corner {c}: cap"),
            object_type: "cap".into(),
            description: format!(
                "building corner {c}: the cap, hole closings and cappings (§7.2, §7.3)"
            ),
        },
    })
}

/// The IFC file of a solved building (`file` names its model).
pub fn building_ifc(
    solved: &BuildingSolved,
    file: &str,
    out_name: &str,
) -> Result<(String, IfcSummary), IfcExportError> {
    Ok(write_ifc(
        &solved.mesh,
        &building_table(solved),
        &format!("cornerfold building {file}"),
        out_name,
    )?)
}
