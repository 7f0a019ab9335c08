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
    let mut assign: Vec<EdgeAssign> = b
        .edges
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
            let semantics = e.faces.map(|f| {
                b.faces
                    .get(f as usize)
                    .and_then(|face| face.semantic.as_deref())
            });
            let by_model = by_semantics(e.convex, t.z.abs() >= VERTICAL_COS, e.faces, n, semantics);
            let (detail, axis1, reason) = if let Some(rule) = by_model {
                rule
            } else if !e.convex && t.z.abs() >= VERTICAL_COS {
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
        .collect();
    super::narrow::plain_where_narrow(b, &mut assign);
    assign
}

/// The rule for an edge between two faces the model names (CityJSON semantics, read into
/// `BuildingFace::semantic`): the model's word for what a face is wins over its slope — a
/// ground surface on a sloping site still takes the plinth, a steep mansard roof face still
/// meets its wall at an eave. `None` (the slope's rules decide) when either face is not
/// named, names another type (a closure surface, an outer ceiling …), or the pair has no
/// rule here (a sloped edge between two walls, a roof meeting the ground). Returns the
/// detail, the axis-1 face and the reason, as the slope's rules do.
fn by_semantics(
    convex: bool,
    vertical: bool,
    faces: [u32; 2],
    n: [DVec3; 2],
    semantics: [Option<&str>; 2],
) -> Option<(Option<DetailSource>, u32, &'static str)> {
    let [a, b] = semantics;
    let (a, b) = (a?, b?);
    let face = |name: &str| if a == name { faces[0] } else { faces[1] };
    let pair = |x: &str, y: &str| (a == x && b == y) || (a == y && b == x);
    let lower = faces[0].min(faces[1]);
    const WALL: &str = "WallSurface";
    const ROOF: &str = "RoofSurface";
    const GROUND: &str = "GroundSurface";
    if pair(WALL, GROUND) && convex {
        return Some((
            lib("plinth"),
            face(GROUND),
            "wall on the ground (WallSurface | GroundSurface in the model)",
        ));
    }
    if pair(WALL, ROOF) {
        let roof = face(ROOF);
        if !convex {
            return Some((
                lib("roof-valley"),
                roof,
                "wall rising from a roof (WallSurface | RoofSurface in the model, re-entrant): the valley's build-up, the covering turned up the wall",
            ));
        }
        let flat = n[(roof != faces[0]) as usize].z >= VERTICAL_COS;
        return Some(if flat {
            (
                lib("parapet"),
                roof,
                "flat roof at a wall (WallSurface | RoofSurface in the model)",
            )
        } else {
            (
                lib("eave"),
                roof,
                "sloped roof at a wall (WallSurface | RoofSurface in the model)",
            )
        });
    }
    if pair(ROOF, ROOF) {
        return Some(if convex {
            (
                lib("ridge"),
                lower,
                "between two roof faces (RoofSurface | RoofSurface in the model: ridge, hip)",
            )
        } else {
            (
                lib("roof-valley"),
                lower,
                "valley between two roof faces (RoofSurface | RoofSurface in the model)",
            )
        });
    }
    if pair(WALL, WALL) && vertical {
        return Some(if convex {
            (
                lib("insulated-wall-corner"),
                lower,
                "vertical corner of two walls (WallSurface | WallSurface in the model)",
            )
        } else {
            (
                lib("inner-wall-corner"),
                lower,
                "inside corner of two walls (WallSurface | WallSurface in the model)",
            )
        });
    }
    None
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
