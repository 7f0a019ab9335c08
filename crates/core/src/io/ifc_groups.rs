//! The element tables of the IFC export (`io::ifc`): which IFC element each piece of a
//! mesh belongs to. docs/formats.md, "IFC4 export".
//!
//! - A corner solution: one element per export group (`io::groups`): each corner edge's
//!   detail (`edge_k`, type = the detail's name), then the cap, the hole closings and the
//!   cappings — the same grouping as the OBJ and glTF exports.
//! - A building's table is the building's own (`building::ifc`): the writer below does not
//!   depend on the building.

use std::collections::BTreeMap;

use super::groups::{group_of, Group};
use super::ifc::{write_ifc, ElementTable, IfcElement, IfcSummary};
use crate::config::{CornerConfig, DetailSource};
use crate::skeleton::CornerSkeleton;
use crate::solution::Mesh;
use crate::SolveError;

/// The detail name of each edge of a corner configuration, in the normalised edge order
/// the mesh's owner edges use (as `pipeline::compose_config` resolves them).
pub fn corner_detail_names(config: &CornerConfig, file: &str) -> Result<Vec<String>, SolveError> {
    let explicit = config.skeleton.explicit(file)?;
    let normalised = CornerSkeleton::from_spec(explicit)?;
    let mut details = crate::config::resolve_details(config, file)?;
    let assign = crate::config::resolve_assign(config, &mut details, explicit.edges.len(), file)?;
    let name = |given: usize| {
        assign
            .get(given)
            .and_then(|a| details.get(a.detail))
            .map_or_else(|| "detail".to_string(), |d| d.name.clone())
    };
    Ok(normalised.order.iter().map(|&given| name(given)).collect())
}

pub(crate) fn table<K: Ord + Copy>(
    mesh: &Mesh,
    key_of: impl Fn(usize) -> K,
    element: impl Fn(K) -> IfcElement,
) -> ElementTable {
    let keys: Vec<K> = (0..mesh.pieces.len()).map(key_of).collect();
    let mut index: BTreeMap<K, u32> = keys.iter().map(|&k| (k, 0)).collect();
    let mut elements = Vec::with_capacity(index.len());
    for (k, slot) in index.iter_mut() {
        *slot = elements.len() as u32;
        elements.push(element(*k));
    }
    ElementTable {
        elements,
        piece_element: keys.iter().map(|k| index[k]).collect(),
    }
}

/// A corner solution's elements; `detail_names[k]` names the detail of (normalised) edge k.
pub fn corner_table(mesh: &Mesh, detail_names: &[String]) -> ElementTable {
    // the group of a piece is the group of its triangles (io::groups)
    let mut first_triangle = vec![None; mesh.pieces.len()];
    for (t, &p) in mesh.triangle_piece.iter().enumerate().rev() {
        if let Some(slot) = first_triangle.get_mut(p as usize) {
            *slot = Some(t);
        }
    }
    let key_of = |p: usize| first_triangle[p].map_or(Group::Unowned, |t| group_of(mesh, t));
    table(mesh, key_of, |g| {
        let object_type = match g {
            Group::Edge(k) => detail_names
                .get(k as usize)
                .cloned()
                .unwrap_or_else(|| "detail".into()),
            other => other.name(),
        };
        let description = match g {
            Group::Edge(k) => {
                format!("corner solution: the pieces swept from the detail of corner edge {k}")
            }
            Group::Cap => "corner solution: the cap (§7.3)".into(),
            Group::HoleClosing => "corner solution: hole closings (§7.2)".into(),
            Group::Capping => "corner solution: cappings (§7.2)".into(),
            Group::Unowned => "corner solution: pieces of no edge".into(),
        };
        IfcElement {
            name: g.name(),
            object_type,
            description,
        }
    })
}

/// The name of a detail source: a library name without its prefix, an embedded detail's
/// `name`.
pub fn detail_source_name(source: &DetailSource) -> String {
    match source {
        DetailSource::Library(r) => r
            .strip_prefix(crate::config::LIBRARY_PREFIX)
            .unwrap_or(r)
            .to_string(),
        DetailSource::Embedded(v) => v
            .get("name")
            .and_then(|n| n.as_str())
            .unwrap_or("embedded detail")
            .to_string(),
    }
}

/// What can stop an IFC export: the configuration (its details resolved again for their
/// names) or the writer.
#[derive(Debug, thiserror::Error)]
pub enum IfcExportError {
    #[error(transparent)]
    Solve(#[from] SolveError),
    #[error(transparent)]
    Ifc(#[from] super::ifc::IfcError),
}

impl IfcExportError {
    pub fn kind(&self) -> crate::ErrorKind {
        match self {
            IfcExportError::Solve(e) => e.kind(),
            IfcExportError::Ifc(e) => e.kind(),
        }
    }
}

/// The IFC file of a corner solution of `config` (`file` names the configuration; the
/// header's FILE_NAME is `out_name`).
pub fn corner_ifc(
    config: &CornerConfig,
    solved: &crate::Solved,
    file: &str,
    out_name: &str,
) -> Result<(String, IfcSummary), IfcExportError> {
    let names = corner_detail_names(config, file)?;
    Ok(write_ifc(
        &solved.mesh,
        &corner_table(&solved.mesh, &names),
        &format!("cornerfold corner {file}"),
        out_name,
    )?)
}
