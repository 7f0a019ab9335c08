//! From a polygon soup to the building skeleton (§9.1, with §3.1–3.4, §4, §6.1).
//!
//! Steps, each in its own file: `weld` (near-coincident vertex pairs across meshes,
//! degenerate and duplicated faces, T-junctions), `neighbours` (consistent outward
//! orientation, dihedral angles, sharp edges, face regions), `chains` (edge chains and
//! their straight pieces with PCA axis and pivot, merged within 25°), `corners` (nodes of
//! three or more sharp edges, least-squares point, cyclic order), `fit` (pyramid model,
//! polar decomposition), `faces` (face polygons of corner indices).
//!
//! Tolerance policy: one length tolerance, by default `DEFAULT_TOLERANCE_FACTOR` × the
//! model's bounding-box diagonal; vertices closer than it are one vertex and a vertex
//! closer than it to an open edge splits that edge. Angles are the user's thresholds.
//! Output order is deterministic: corners by position, edges by their corners.

mod chains;
mod corners;
mod faces;
pub mod fit;
mod ground;
mod neighbours;
mod open;
pub mod pca;
mod planes;
mod weld;

use glam::DVec3;
use serde::Serialize;

use super::{CornerSkeleton, SkeletonError};
use crate::soup::PolygonSoup;
pub use fit::PyramidFit;
pub use weld::RepairStats;

/// Default weld tolerance relative to the bounding-box diagonal.
pub const DEFAULT_TOLERANCE_FACTOR: f64 = 1e-4;
/// Default dihedral threshold: faces whose normals turn more than this meet at a sharp edge.
pub const DEFAULT_SHARP_ANGLE_DEG: f64 = 30.0;
/// Default merge angle of §9.1 ("the angle between any 2 vectors is less than 25°").
pub const DEFAULT_MERGE_ANGLE_DEG: f64 = 25.0;
/// Default collinearity tolerance of a piece relative to the weld tolerance.
pub const DEFAULT_COLLINEAR_FACTOR: f64 = 3.0;
/// Cracks between different polygons' open edges up to this × the weld tolerance are
/// closed (`weld::close_cracks`): an exporter's or a modeller's gaps of a few millimetres
/// on a 10 m building (the weld tolerance is 1.4 mm there), far below any buildable length.
pub const CRACK_FACTOR: f64 = 5.0;
/// Default snap angle of the pyramid fit (below building tolerances).
pub const DEFAULT_SNAP_ANGLE_DEG: f64 = 0.25;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(default, deny_unknown_fields)]
pub struct ExtractOptions {
    /// Weld tolerance in metres; `None` = `DEFAULT_TOLERANCE_FACTOR` × model diagonal.
    pub tolerance: Option<f64>,
    pub sharp_angle_deg: f64,
    pub merge_angle_deg: f64,
    /// Largest distance of a straight piece's vertices from its chord, metres;
    /// `None` = `DEFAULT_COLLINEAR_FACTOR` × the weld tolerance.
    pub collinear_tolerance: Option<f64>,
    pub snap_angle_deg: f64,
}

impl Default for ExtractOptions {
    fn default() -> Self {
        ExtractOptions {
            tolerance: None,
            sharp_angle_deg: DEFAULT_SHARP_ANGLE_DEG,
            merge_angle_deg: DEFAULT_MERGE_ANGLE_DEG,
            collinear_tolerance: None,
            snap_angle_deg: DEFAULT_SNAP_ANGLE_DEG,
        }
    }
}

/// The building skeleton (§3, §4): corners, the edges between them, and the faces.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildingSkeleton {
    /// Weld tolerance used, metres.
    pub tolerance: f64,
    /// Bounding-box diagonal of the model, metres.
    pub size: f64,
    pub corners: Vec<BuildingCorner>,
    pub edges: Vec<BuildingEdge>,
    pub faces: Vec<BuildingFace>,
    pub repair: RepairStats,
    /// The model's open boundary (`open::open_loops`): each loop of mesh edges used by
    /// one triangle, its vertices in order. Empty for a closed model.
    #[serde(skip)]
    #[cfg_attr(feature = "ts", ts(skip))]
    pub open_loops: Vec<OpenLoop>,
}

/// One loop of the model's open boundary: its vertices in order, and per edge (from
/// vertex i to i + 1) the building face whose triangle it bounds.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenLoop {
    pub points: Vec<DVec3>,
    pub faces: Vec<u32>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildingCorner {
    /// Top and edge directions in the skeleton's cyclic convention (§6.1).
    pub skeleton: CornerSkeleton,
    /// Per skeleton edge: the building edge (index into `BuildingSkeleton::edges`).
    pub edges: Vec<u32>,
    /// Per skeleton edge: convex (true) or re-entrant (false).
    pub convex: Vec<bool>,
    /// Per skeleton face i (between e_i and e_{i+1}): the building face, when known.
    pub faces: Vec<Option<u32>>,
    /// True when any edge is re-entrant.
    pub re_entrant: bool,
    pub fit: PyramidFit,
    /// False when the mesh round the corner is open or non-manifold and the cyclic order
    /// came from the directions round the mean outward normal instead of the face fan.
    pub ordered_by_fan: bool,
    /// True when `skeleton` (point and directions) was made to agree with its faces'
    /// shared planes (`planes`: a noisy model's idealised building); the pyramid fit is
    /// then reported but its directions are not used.
    pub from_face_planes: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildingEdge {
    /// The corners at its start and end (an end that is no corner is `None`).
    pub corners: [Option<u32>; 2],
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub start: DVec3,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub end: DVec3,
    /// Length along the chain.
    pub length: f64,
    /// Interior angle of the building across the edge, degrees (90 for a box).
    pub dihedral_deg: f64,
    pub convex: bool,
    /// The two building faces it separates.
    pub faces: [u32; 2],
    /// The straight pieces (one for a straight edge) with PCA pivot and axis.
    pub pieces: Vec<EdgePiece>,
}

impl BuildingEdge {
    /// How a message names the edge's ends for a person: "corners 2 and 7", "corner 2 and
    /// an open end", "no corner at either end".
    pub fn ends_label(&self) -> String {
        match self.corners {
            [Some(a), Some(b)] => format!("corners {a} and {b}"),
            [Some(a), None] | [None, Some(a)] => format!("corner {a} and an open end"),
            [None, None] => "no corner at either end".to_string(),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct EdgePiece {
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub pivot: DVec3,
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub axis: DVec3,
    pub length: f64,
    /// Mesh edges in the piece.
    pub segments: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct BuildingFace {
    /// Area-weighted outward normal.
    #[cfg_attr(feature = "ts", ts(as = "[f64; 3]"))]
    pub normal: DVec3,
    pub area: f64,
    /// The face's plane is `normal · x = offset` (area-weighted least squares over its
    /// triangles; meaningful when `planar`).
    pub offset: f64,
    /// True when every triangle is within the sharp angle's tenth of the mean normal.
    pub planar: bool,
    /// How far the model's own vertices of a planar face lie from its plane (metres; 0
    /// for a curved face): the model's warp. A face interior whose vertices all lie within
    /// it (and the tolerance) of the plane is built as the model has it, faceted
    /// (docs/ALGORITHM.md, "A warped face").
    pub unevenness: f64,
    /// Its corners in boundary order (counter-clockwise seen from outside), when the face
    /// has one boundary loop through three or more corners.
    pub corners: Option<Vec<u32>>,
    /// What the model says the face is, when it says it (a CityJSON semantic surface type:
    /// "WallSurface", "RoofSurface", "GroundSurface", …; `building::cityjson::label_faces`).
    /// The default assignment reads it before the face's slope.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub semantic: Option<String>,
}

/// The origin of the local frame a model is worked in (docs/ALGORITHM.md, §9.1 "Local
/// frame"): its bounding-box centre rounded to a multiple of the smallest power of two
/// not below its size. A model near the origin (|centre| < half that step) keeps the
/// origin, so its numbers are not touched; one in national grid coordinates (10⁵–10⁷ m)
/// is moved next to it, where a float's spacing is that of its own size, not of its
/// position. The step depends on the model's size only.
pub fn local_origin(lo: DVec3, hi: DVec3) -> DVec3 {
    let size = (hi - lo).length();
    if !(size.is_finite() && size > 0.0) {
        return DVec3::ZERO;
    }
    // Doubling and halving are exact (no platform log2/powi: native and WASM agree).
    let mut step = 1.0f64;
    while step < size {
        step *= 2.0;
    }
    while 0.5 * step >= size {
        step *= 0.5;
    }
    (0.5 * (lo + hi) / step).round() * step
}

impl BuildingSkeleton {
    /// A building with no corner that is still one to build: its sharp edges all end at
    /// its open boundary (the middle house of a row, its party walls left out), swept
    /// between the boundary's planes with its faces between them (docs/ALGORITHM.md §13,
    /// "A building with no corner").
    pub fn open_without_corners(&self) -> bool {
        self.corners.is_empty() && !self.edges.is_empty() && !self.open_loops.is_empty()
    }

    /// The skeleton moved by `by`: corner points, edge ends and pivots, face planes
    /// (directions unchanged). `by = 0` gives the skeleton itself, bit for bit.
    pub fn translated(&self, by: DVec3) -> BuildingSkeleton {
        let mut out = self.clone();
        if by == DVec3::ZERO {
            return out;
        }
        for c in &mut out.corners {
            c.skeleton.top += by;
        }
        for e in &mut out.edges {
            e.start += by;
            e.end += by;
            for p in &mut e.pieces {
                p.pivot += by;
            }
        }
        for f in &mut out.faces {
            f.offset += f.normal.dot(by);
        }
        for p in out.open_loops.iter_mut().flat_map(|l| l.points.iter_mut()) {
            *p += by;
        }
        out
    }

    /// The origin of the skeleton's local frame (`local_origin` of its corners and edge
    /// ends): the building is solved there and its mesh moved back.
    pub fn local_origin(&self) -> DVec3 {
        let points = self
            .corners
            .iter()
            .map(|c| c.skeleton.top)
            .chain(self.edges.iter().flat_map(|e| [e.start, e.end]));
        let (lo, hi) = points.fold(
            (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.min(p), hi.max(p)),
        );
        if lo.is_finite() && hi.is_finite() {
            local_origin(lo, hi)
        } else {
            DVec3::ZERO
        }
    }
}

fn invalid(place: &str, message: String) -> SkeletonError {
    SkeletonError::Invalid {
        place: place.into(),
        message,
    }
}

/// Extract the building skeleton of a polygon soup (§9.1).
pub fn extract(
    soup: &PolygonSoup,
    options: &ExtractOptions,
) -> Result<BuildingSkeleton, SkeletonError> {
    for (name, v) in [
        ("sharp_angle_deg", options.sharp_angle_deg),
        ("merge_angle_deg", options.merge_angle_deg),
    ] {
        if !(v.is_finite() && v > 0.0 && v < 180.0) {
            return Err(invalid(name, format!("{v} is not an angle in (0°, 180°)")));
        }
    }
    if !(options.snap_angle_deg.is_finite() && options.snap_angle_deg >= 0.0) {
        return Err(invalid(
            "snap_angle_deg",
            format!("{} is not a non-negative angle", options.snap_angle_deg),
        ));
    }
    if let Some(bad) = soup.positions.iter().position(|p| !p.is_finite()) {
        return Err(invalid(
            &format!("vertex {}", bad + 1),
            "coordinate is not finite".into(),
        ));
    }
    if let Some(t) = soup
        .triangles
        .iter()
        .position(|t| t.iter().any(|&v| v as usize >= soup.positions.len()))
    {
        return Err(invalid(
            &format!("triangle {t}"),
            "vertex index out of range".into(),
        ));
    }
    if soup.triangles.is_empty() {
        return Err(invalid("model", "no faces".into()));
    }
    let (lo, hi) = neighbours::bounds(&soup.positions);
    let size = (hi - lo).length();
    // Worked in the local frame, written back in the input's coordinates: no step below
    // sees the model's absolute position (its tolerances are relative to its size).
    let origin = local_origin(lo, hi);
    let local: Vec<DVec3>;
    let positions: &[DVec3] = if origin == DVec3::ZERO {
        &soup.positions
    } else {
        local = soup.positions.iter().map(|p| *p - origin).collect();
        &local
    };
    let tolerance = match options.tolerance {
        Some(t) if t.is_finite() && t > 0.0 => t,
        Some(t) => {
            return Err(invalid(
                "tolerance",
                format!("{t} is not a positive length"),
            ))
        }
        None => DEFAULT_TOLERANCE_FACTOR * size,
    };
    if tolerance > 0.1 * size && size > 0.0 {
        // Welding would merge whole walls (and the weld grid would degenerate).
        return Err(invalid(
            "tolerance",
            format!("{tolerance} m is not below a tenth of the model's size ({size} m)"),
        ));
    }
    if tolerance.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return Err(SkeletonError::NoCorner(
            "no corner: the model has no extent (all vertices coincide)".into(),
        ));
    }
    let mut mesh = weld::repair(
        positions,
        &soup.triangles,
        &soup.triangle_polygon,
        tolerance,
    );
    if mesh.triangles.is_empty() {
        return Err(SkeletonError::NoCorner(
            "no corner: every face is degenerate at the weld tolerance".into(),
        ));
    }
    mesh.stats.grounds_closed = ground::close_ground(&mut mesh, tolerance);
    neighbours::orient(&mut mesh);
    let nb = neighbours::neighbours(&mesh, options.sharp_angle_deg.to_radians());
    let graph = chains::SharpGraph::new(mesh.positions.len(), &nb.edges);
    let collinear = match options.collinear_tolerance {
        Some(c) if c.is_finite() && c > 0.0 => c,
        Some(c) => {
            return Err(invalid(
                "collinear_tolerance",
                format!("{c} is not a positive length"),
            ))
        }
        None => DEFAULT_COLLINEAR_FACTOR * tolerance,
    };
    // The two faces beside each sharp mesh edge: a chain ends where they change.
    let sides: Vec<(u32, u32)> = nb
        .edges
        .iter()
        .map(|e| {
            let (a, b) = (
                nb.region_of[e.tris[0] as usize],
                nb.region_of[e.tris[1] as usize],
            );
            (a.min(b), a.max(b))
        })
        .collect();
    let chain_list = chains::chains(
        &graph,
        &sides,
        &mesh.positions,
        options.merge_angle_deg.to_radians(),
        collinear,
    );
    let fan = corners::VertexFan::new(&mesh);
    let raw = corners::find_corners(&mesh, &nb, &graph, &chain_list, &fan);
    // A model with no corner whose sharp edges all end at its open boundary (the middle
    // house of a row, its two party walls left out) is still a building: its edges are
    // swept between the boundary's planes and its faces built between them
    // (docs/ALGORITHM.md §13, "Open boundaries", "A building with no corner").
    if raw.is_empty() && !open_edges_only(&mesh, &chain_list) {
        let sharp = nb.edges.iter().filter(|e| e.sharp).count();
        return Err(SkeletonError::NoCorner(format!(
            "no corner: a corner is a point where three or more sharp edges meet (faces turning by more than {}°); \
             this model has {sharp} sharp mesh edges in {} chains and no such point",
            options.sharp_angle_deg,
            chain_list.len()
        )));
    }
    Ok(assemble(&mesh, &nb, &chain_list, raw, tolerance, size, options).translated(origin))
}

/// Whether a model with no corner is still a building (`BuildingSkeleton::
/// open_without_corners`): it has sharp edges, and every one runs from the open boundary to
/// the open boundary on its own (no two end at one vertex: a point where two sharp edges
/// meet is no corner, and nothing joins them there).
fn open_edges_only(mesh: &weld::Welded, chain_list: &[chains::Chain]) -> bool {
    if chain_list.is_empty() {
        return false;
    }
    // The vertices of mesh edges used by one triangle.
    let mut uses: std::collections::BTreeMap<(u32, u32), u32> = std::collections::BTreeMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *uses.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    let on_boundary: std::collections::BTreeSet<u32> = uses
        .iter()
        .filter(|(_, &n)| n == 1)
        .flat_map(|(&(a, b), _)| [a, b])
        .collect();
    let mut ends = std::collections::BTreeSet::new();
    chain_list.iter().all(|c| {
        let (Some(&a), Some(&b)) = (c.vertices.first(), c.vertices.last()) else {
            return false;
        };
        a != b
            && on_boundary.contains(&a)
            && on_boundary.contains(&b)
            && ends.insert(a)
            && ends.insert(b)
    })
}

fn assemble(
    mesh: &weld::Welded,
    nb: &neighbours::Neighbours,
    chain_list: &[chains::Chain],
    mut raw: Vec<corners::RawCorner>,
    tolerance: f64,
    size: f64,
    options: &ExtractOptions,
) -> BuildingSkeleton {
    // Corners sorted by position (quantised by the tolerance, so noise does not reorder ties).
    let key = |p: DVec3| (p / tolerance).round().to_array().map(|x| x as i64);
    raw.sort_by(|a, b| key(a.top).cmp(&key(b.top)).then(a.vertex.cmp(&b.vertex)));
    let mut corner_at_vertex: Vec<(u32, u32)> = raw
        .iter()
        .enumerate()
        .map(|(i, c)| (c.vertex, i as u32))
        .collect();
    corner_at_vertex.sort_unstable();
    let corner_of = |v: u32| {
        corner_at_vertex
            .binary_search_by_key(&v, |x| x.0)
            .ok()
            .map(|k| corner_at_vertex[k].1)
    };

    let mut edges: Vec<(BuildingEdge, u32)> = chain_list
        .iter()
        .enumerate()
        .map(|(ci, c)| {
            let (first, last) = (c.vertices[0], c.vertices[c.vertices.len() - 1]);
            let mut length = 0.0;
            let mut angle = 0.0;
            let mut convex_len = 0.0;
            for (k, &e) in c.edges.iter().enumerate() {
                let l = mesh.positions[c.vertices[k] as usize]
                    .distance(mesh.positions[c.vertices[k + 1] as usize]);
                let me = &nb.edges[e as usize];
                length += l;
                angle += l * corners::interior_angle(me);
                if me.convex {
                    convex_len += l;
                }
            }
            let e0 = &nb.edges[c.edges[0] as usize];
            let mut faces = [
                nb.region_of[e0.tris[0] as usize],
                nb.region_of[e0.tris[1] as usize],
            ];
            faces.sort_unstable();
            let pieces = c
                .pieces
                .iter()
                .map(|p| EdgePiece {
                    pivot: p.line.pivot,
                    axis: p.line.axis,
                    length: p.line.length,
                    segments: (p.last - p.first) as u32,
                })
                .collect();
            let edge = BuildingEdge {
                corners: [corner_of(first), corner_of(last)],
                start: mesh.positions[first as usize],
                end: mesh.positions[last as usize],
                length,
                dihedral_deg: if length > 0.0 {
                    (angle / length).to_degrees()
                } else {
                    f64::NAN
                },
                convex: convex_len * 2.0 >= length,
                faces,
                pieces,
            };
            (edge, ci as u32)
        })
        .collect();
    // Edges by their corners (none last), then by their start point.
    let ek = |e: &BuildingEdge| (e.corners.map(|c| c.unwrap_or(u32::MAX)), key(e.start));
    edges.sort_by(|a, b| ek(&a.0).cmp(&ek(&b.0)).then(a.1.cmp(&b.1)));
    let mut edge_of_chain = vec![0u32; chain_list.len()];
    for (i, (_, ci)) in edges.iter().enumerate() {
        edge_of_chain[*ci as usize] = i as u32;
    }
    let snap = options.snap_angle_deg.to_radians();
    let corners = raw
        .iter()
        .map(|c| {
            let measured: Vec<DVec3> = c
                .incidences
                .iter()
                .map(|x| x.direction.normalize())
                .collect();
            let (directions, fit) = fit::fit_pyramid(&measured, snap);
            let convex: Vec<bool> = c.incidences.iter().map(|x| x.convex).collect();
            BuildingCorner {
                skeleton: CornerSkeleton {
                    top: c.top,
                    edges: directions,
                    scales: Vec::new(),
                },
                edges: c
                    .incidences
                    .iter()
                    .map(|x| edge_of_chain[x.chain as usize])
                    .collect(),
                re_entrant: convex.iter().any(|c| !c),
                convex,
                faces: c.faces.clone(),
                fit,
                ordered_by_fan: c.fan_ordered,
                from_face_planes: false,
            }
        })
        .collect::<Vec<_>>();
    let mut faces = faces::faces(nb, &corner_of, options.sharp_angle_deg.to_radians() * 0.1);
    let fitted = planes::idealised_planes(
        mesh,
        nb,
        &corners,
        &faces,
        options.snap_angle_deg.to_radians(),
        tolerance,
    );
    let residuals = planes::plane_residuals(mesh, nb, &faces, &fitted);
    let mut corners = corners;
    let mut edges: Vec<BuildingEdge> = edges.into_iter().map(|e| e.0).collect();
    let mut open_loops = open::open_loops(mesh, &nb.region_of);
    let facets = planes::facets_along(
        mesh,
        nb,
        &edges,
        &faces,
        DEFAULT_COLLINEAR_FACTOR * tolerance,
        options.sharp_angle_deg.to_radians() * 0.1,
        options.snap_angle_deg.to_radians(),
    );
    planes::idealise(
        &mut corners,
        &mut edges,
        &mut faces,
        &fitted,
        &facets,
        &residuals,
        planes::Limits {
            tolerance,
            size,
            planar_angle: options.sharp_angle_deg.to_radians() * 0.1,
        },
        &mut open_loops,
    );
    // The warp against the face's plane as idealised (the one its pieces are built in).
    let planes: Vec<(DVec3, f64)> = faces.iter().map(|f| (f.normal, f.offset)).collect();
    let warp = planes::plane_residuals(mesh, nb, &faces, &planes);
    for (f, w) in faces.iter_mut().zip(warp) {
        f.unevenness = w;
    }
    BuildingSkeleton {
        tolerance,
        size,
        corners,
        edges,
        faces,
        repair: mesh.stats.clone(),
        open_loops,
    }
}
