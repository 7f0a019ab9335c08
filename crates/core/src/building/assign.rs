//! Default assignment of a detail to every building edge by its type, and the
//! axis-1 face rule that decides each corner's mirroring (docs/ALGORITHM.md, "The building").

use glam::DVec3;

use super::config::EdgeAssign;
use crate::config::DetailSource;
use crate::skeleton::extract::BuildingSkeleton;

/// |cos| of the angle to the vertical above which an edge is vertical / a face horizontal.
const VERTICAL_COS: f64 = 0.99;
/// |n.z| below which a face is a wall.
const WALL_SIN: f64 = 0.1;

fn lib(name: &str) -> Option<DetailSource> {
    Some(DetailSource::Library(format!("library:{name}")))
}

/// The default detail of every building edge, in edge order:
/// - re-entrant and vertical → inner-wall-corner (drawn at θ = 270°); re-entrant between two
///   roof faces (n·z > 0.1 both: a valley) → roof-valley (drawn at θ = 270° too); other
///   re-entrant → none;
/// - vertical (|t·z| ≥ 0.99, t the direction of its first piece) → insulated-wall-corner;
/// - straight and at the ground (both ends at the model's lowest height, within its
///   tolerance) → plinth;
/// - between a wall and a flat roof (n·z ≥ 0.99) → parapet, a sloped roof → eave;
/// - between two roof faces (n·z > 0.1: ridge, hip, sloped roof edges) → ridge;
/// - anything else → uniform-layer.
///
/// Axis-1 face: parapet and eave: the roof; plinth: the floor (the plinth is drawn with
/// axis 1 on the slab's underside); otherwise the lower-numbered face.
pub fn default_assignment(b: &BuildingSkeleton) -> Vec<EdgeAssign> {
    let ground = b
        .corners
        .iter()
        .map(|c| c.skeleton.top.z)
        .fold(f64::INFINITY, f64::min);
    b.edges
        .iter()
        .enumerate()
        .map(|(k, e)| {
            let n = e.faces.map(|f| {
                b.faces
                    .get(f as usize)
                    .map_or(DVec3::ZERO, |face| face.normal)
            });
            // A curved edge is typed by its direction at its corners (its first piece):
            // a hall's gable edge rises as a wall corner before it turns over the vault.
            let t = e
                .pieces
                .first()
                .map_or((e.end - e.start).normalize_or_zero(), |p| p.axis);
            let straight = e.pieces.len() <= 1;
            let lower = e.faces[0].min(e.faces[1]);
            let roof_of =
                |pred: &dyn Fn(DVec3) -> bool| if pred(n[0]) { e.faces[0] } else { e.faces[1] };
            let wall = |v: DVec3| v.z.abs() < WALL_SIN;
            let (detail, axis1, reason) = if !e.convex && t.z.abs() >= VERTICAL_COS {
                (
                    lib("inner-wall-corner"),
                    lower,
                    "vertical re-entrant edge (an inside corner of the walls)",
                )
            } else if !e.convex && n[0].z > WALL_SIN && n[1].z > WALL_SIN {
                (lib("roof-valley"), lower, "re-entrant edge between two roof faces (a valley)")
            } else if !e.convex && (n[0].z > WALL_SIN || n[1].z > WALL_SIN) {
                (lib("roof-valley"), roof_of(&|v: DVec3| v.z > WALL_SIN), "re-entrant edge where a wall rises from a roof (an abutment): the valley's build-up, the covering turned up the wall")
            } else if !e.convex {
                (
                    None,
                    lower,
                    "re-entrant edge other than vertical, under no roof face: no default detail yet",
                )
            } else if t.z.abs() >= VERTICAL_COS {
                (lib("insulated-wall-corner"), lower, "vertical convex edge")
            } else if straight
                && (e.start.z - ground).abs() <= b.tolerance
                && (e.end.z - ground).abs() <= b.tolerance
            {
                (
                    lib("plinth"),
                    roof_of(&|v: DVec3| v.z < -WALL_SIN),
                    "edge at the ground",
                )
            } else if (wall(n[0]) && n[1].z > WALL_SIN) || (wall(n[1]) && n[0].z > WALL_SIN) {
                let roof = roof_of(&|v: DVec3| v.z > WALL_SIN);
                let flat = n[0].z.max(n[1].z) >= VERTICAL_COS;
                (
                    lib(if flat { "parapet" } else { "eave" }),
                    roof,
                    if flat {
                        "convex edge of a flat roof"
                    } else {
                        "eave of a sloped roof"
                    },
                )
            } else if n[0].z > WALL_SIN && n[1].z > WALL_SIN {
                (
                    lib("ridge"),
                    lower,
                    "edge between two roof faces (ridge, hip)",
                )
            } else {
                (
                    lib("uniform-layer"),
                    lower,
                    "no rule for this edge type: uniform layer",
                )
            };
            EdgeAssign {
                edge: k as u32,
                detail,
                axis1_face: axis1,
                reason: Some(reason.into()),
            }
        })
        .collect()
}

/// Every building edge with `detail` (e.g. `library:uniform-layer`), axis 1 on the
/// lower-numbered face.
pub fn uniform_assignment(b: &BuildingSkeleton, detail: &DetailSource) -> Vec<EdgeAssign> {
    b.edges
        .iter()
        .enumerate()
        .map(|(k, e)| EdgeAssign {
            edge: k as u32,
            detail: Some(detail.clone()),
            axis1_face: e.faces[0].min(e.faces[1]),
            reason: None,
        })
        .collect()
}
