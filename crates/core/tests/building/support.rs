//! Helpers the building tests share.

use cornerfold::{BuildingConfig, BuildingSkeleton, DetailSource, EdgeAssign};

/// The model's floor: the face whose outward normal points down.
pub(crate) fn floor_of(b: &BuildingSkeleton) -> u32 {
    b.faces
        .iter()
        .position(|f| f.normal.z < -0.9)
        .expect("a floor") as u32
}

/// `c` with the library detail `name` on building edge `edge` (axis 1 on its first face),
/// as the page's edit of one edge writes it.
pub(crate) fn override_detail(c: &mut BuildingConfig, b: &BuildingSkeleton, edge: u32, name: &str) {
    c.overrides.push(EdgeAssign {
        edge,
        detail: Some(DetailSource::Library(format!("library:{name}"))),
        axis1_face: b.edges[edge as usize].faces[0],
        reason: None,
    });
}
