//! The detailed surface of a built CityJSON object, for the CityJSON writer
//! (`io::cityjson`): each triangle's semantic surface from the input polygons facing its
//! way, triangles of one semantic and one part of the building joined into planar polygons.
//! Here, not in `io`, because it reads the building's result (as `building::ifc` does).

use std::collections::BTreeMap;

use glam::DVec3;

use super::{BuildingSolved, PieceRole};
use crate::io::cityjson::{
    CityObjectSoup, DetailedSurface, SurfaceGroup, SurfaceSemantic, SEMANTIC_COS,
};
use crate::io::ifc_faces::{element_faces, face_of_piece};
use crate::skeleton::extract::BuildingSkeleton;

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

/// The skeleton of a city object (`extract` on its soup, in its local frame) with each face
/// labelled by what the model says it is (`label_faces`), so the default assignment reads
/// the model's semantics where it has them.
pub fn object_skeleton(
    object: &CityObjectSoup,
    options: &crate::skeleton::extract::ExtractOptions,
) -> Result<BuildingSkeleton, crate::skeleton::SkeletonError> {
    let mut b = crate::skeleton::extract::extract(&object.soup, options)?;
    label_faces(object, &mut b);
    Ok(b)
}

/// Label every face of `b` (extracted from `object`'s soup) with the semantic surface type
/// that covers most of its area: each input triangle lends its polygon's semantic to the
/// face whose plane it lies nearest to among those facing within 45° of it (as the writer
/// lends semantics to output triangles). A face no labelled triangle reaches stays `None`.
pub fn label_faces(object: &CityObjectSoup, b: &mut BuildingSkeleton) {
    let soup = &object.soup;
    let mut area: Vec<BTreeMap<String, f64>> = vec![BTreeMap::new(); b.faces.len()];
    for (t, &p) in soup.triangles.iter().zip(&soup.triangle_polygon) {
        let Some(semantic) = object
            .face_semantics
            .get(p as usize)
            .and_then(Option::as_ref)
        else {
            continue;
        };
        let [x, y, z] = t.map(|i| soup.positions[i as usize]);
        let cross = (y - x).cross(z - x);
        let (n, a) = (cross.normalize_or_zero(), cross.length() / 2.0);
        if n == DVec3::ZERO {
            continue;
        }
        let centroid = (x + y + z) / 3.0;
        let nearest = b
            .faces
            .iter()
            .enumerate()
            .filter(|(_, f)| n.dot(f.normal) >= SEMANTIC_COS)
            .map(|(k, f)| (k, (f.normal.dot(centroid) - f.offset).abs()))
            .min_by(|p, q| p.1.total_cmp(&q.1));
        if let Some((k, _)) = nearest {
            *area[k].entry(semantic.type_name().to_string()).or_default() += a;
        }
    }
    for (face, by_type) in b.faces.iter_mut().zip(area) {
        face.semantic = by_type
            .into_iter()
            .max_by(|p, q| p.1.total_cmp(&q.1))
            .map(|(name, _)| name);
    }
}
