//! Compound corners (docs/ALGORITHM.md, "Real buildings", "Compound corners"): two
//! corners joined by an edge shorter than both ask are one construction problem. Not
//! solved yet; what is built here is the reading of each face of the short edge that the
//! derivation distinguishes (§7.1's joints as the straight skeleton of the face polygon),
//! so that a refused corner names its class.

use crate::geom::DetMath;
use crate::skeleton::extract::BuildingSkeleton;

/// How one face of the short edge e (from corner A to corner B) reads near e, by its
/// interior angles α_A, α_B at the two corners: moving every edge of the face inwards by
/// h, e changes length by −h·(cot(α_A/2) + cot(α_B/2)) (§7.1's joints: the face polygon's
/// straight skeleton).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FaceReading {
    /// Both corners turn the same way and e shortens: its arcs meet at the *edge event*
    /// `depth` = |e| / (cot(α_A/2) + cot(α_B/2)) (a low wall, a narrow building part: e
    /// between two edges at 90° meets at |e|/2; the face's two neighbouring edges then
    /// share one joint, or run side by side as a band when they are parallel).
    Event { depth: f64 },
    /// One corner convex and one re-entrant in the face (cot(α_A/2) + cot(α_B/2) ≤ 0 with
    /// α_A < 180° < α_B or the other way): a step, e's collection never vanishes (a reflex
    /// event where its neighbours are not parallel).
    Step,
    /// Both corners re-entrant in the face: e grows inwards, no event.
    Widens,
    /// The face's angle at one of the corners is not known (no such face there).
    Open,
}

/// The class of the compound corner of corners A and B along edge e: the reading of each
/// of e's two faces.
#[derive(Debug, Clone, PartialEq)]
pub struct CompoundClass {
    pub edge: u32,
    pub faces: Vec<(u32, FaceReading)>,
}

impl CompoundClass {
    /// The class in words, face by face.
    pub fn describe(&self) -> String {
        let e = self.edge;
        self.faces
            .iter()
            .map(|(f, r)| match r {
                FaceReading::Event { depth } => format!(
                    "in face {f} edge {e} vanishes at the edge event {depth:.4} m deep (both corners turn the same way)"
                ),
                FaceReading::Step => format!(
                    "in face {f} edge {e} is a step (one corner convex, one re-entrant in the face)"
                ),
                FaceReading::Widens => {
                    format!("in face {f} edge {e} widens (both corners re-entrant in the face)")
                }
                FaceReading::Open => format!("face {f}: its angle at one of the corners is not known"),
            })
            .collect::<Vec<_>>()
            .join("; ")
    }
}

/// The interior angle of building face `f` at corner `c`, in [0, 2π): counter-clockwise
/// about the face's outward normal from the corner's written edge k to edge k + 1, face k
/// being `f` (as `skeleton::corner::reflex_faces_of` reads it).
fn interior_angle(b: &BuildingSkeleton, c: u32, f: u32) -> Option<f64> {
    let corner = b.corners.get(c as usize)?;
    let n = b.faces.get(f as usize)?.normal;
    let edges = &corner.skeleton.edges;
    let k = corner.faces.iter().position(|&x| x == Some(f))?;
    let (a, bb) = (*edges.get(k)?, *edges.get((k + 1) % edges.len())?);
    let angle = n.dot(a.cross(bb)).datan2(a.dot(bb));
    Some(if angle < 0.0 {
        angle + std::f64::consts::TAU
    } else {
        angle
    })
}

/// Read each face of edge `e` between corners `a` and `o` (docs/ALGORITHM.md, "Compound
/// corners").
pub fn classify(b: &BuildingSkeleton, e: u32, a: u32, o: u32) -> CompoundClass {
    let mut faces = Vec::new();
    let Some(edge) = b.edges.get(e as usize) else {
        return CompoundClass { edge: e, faces };
    };
    for &f in &edge.faces {
        let reading = match (interior_angle(b, a, f), interior_angle(b, o, f)) {
            (Some(alpha_a), Some(alpha_b)) => {
                let cot_half = |x: f64| {
                    let (sin, cos) = (0.5 * x).dsin_cos();
                    cos / sin
                };
                let rate = cot_half(alpha_a) + cot_half(alpha_b);
                let pi = std::f64::consts::PI;
                if alpha_a > pi && alpha_b > pi {
                    FaceReading::Widens
                } else if rate > crate::tolerance::NEAR_ZERO && alpha_a < pi && alpha_b < pi {
                    FaceReading::Event {
                        depth: edge.length / rate,
                    }
                } else {
                    FaceReading::Step
                }
            }
            _ => FaceReading::Open,
        };
        faces.push((f, reading));
    }
    CompoundClass { edge: e, faces }
}
