//! Export groups of the corner solution: one per owner edge (`edge_N`), then the cap and
//! the unowned generated pieces (`cap`, `hole_closing`, `capping`). Shared by the OBJ and
//! glTF writers so both group alike.

use std::collections::BTreeMap;

use crate::solution::Mesh;
use crate::steplog::PieceKind;

/// A group key in export order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Group {
    Edge(u32),
    Cap,
    HoleClosing,
    Capping,
    Unowned,
}

impl Group {
    pub fn name(&self) -> String {
        match self {
            Group::Edge(k) => format!("edge_{k}"),
            Group::Cap => "cap".into(),
            Group::HoleClosing => "hole_closing".into(),
            Group::Capping => "capping".into(),
            Group::Unowned => "unowned".into(),
        }
    }
}

/// The group of triangle `t`.
pub fn group_of(mesh: &Mesh, t: usize) -> Group {
    let Some(piece) = mesh
        .triangle_piece
        .get(t)
        .and_then(|&p| mesh.pieces.get(p as usize))
    else {
        return Group::Unowned;
    };
    match (piece.kind, piece.owner_edge) {
        (PieceKind::Cap, _) => Group::Cap,
        (_, Some(k)) => Group::Edge(k),
        (PieceKind::HoleClosing, None) => Group::HoleClosing,
        (PieceKind::Capping, None) => Group::Capping,
        (PieceKind::FeatureSweep, None) => Group::Unowned,
    }
}

/// Triangle indices per group, groups in export order, triangles in mesh order.
pub fn grouped_triangles(mesh: &Mesh) -> BTreeMap<Group, Vec<usize>> {
    let mut groups: BTreeMap<Group, Vec<usize>> = BTreeMap::new();
    for t in 0..mesh.triangles.len() {
        groups.entry(group_of(mesh, t)).or_default().push(t);
    }
    groups
}
