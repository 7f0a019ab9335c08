//! Faithfulness (SPEC invariants): every triangle lies in the plane of the piece it was
//! swept from, and every feature sweep's plane contains its feature's segment (in the
//! collection before its step) and the edge its side moved along (the face's left or
//! right edge; between the two for the group a parent–child step moves off both joints). Reports the share of the surface area from cap, capping and hole-closing
//! pieces: a triangulated boundary loop is a disc too, this is what tells a corner
//! solution from a patch.

use std::collections::BTreeMap;

use serde::Serialize;

use super::{Failure, SolveContext};
use crate::feature::FeatureCollection;
use crate::solution::Mesh;
use crate::steplog::{PieceKind, Procedure};

#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct FaithfulnessReport {
    /// False for a mesh without pieces (a bare OBJ): nothing to be faithful to.
    pub checked: bool,
    pub off_plane_triangles: Vec<u32>,
    /// Largest distance of a triangle vertex from its piece's plane.
    pub max_plane_distance: f64,
    /// Feature-sweep pieces whose plane misses their feature or edge direction.
    pub wrong_sweep_planes: Vec<u32>,
    pub total_area: f64,
    pub cap_area_share: f64,
    pub hole_closing_area_share: f64,
    pub capping_area_share: f64,
}

/// Sine below which a plane contains a direction.
use crate::tolerance::LOOSE_RELATIVE as CONTAINS_SIN;

pub(super) fn check_faithfulness(
    mesh: &Mesh,
    context: Option<SolveContext<'_>>,
    tol: f64,
    failures: &mut Vec<Failure>,
) -> FaithfulnessReport {
    let checked = !mesh.pieces.is_empty() && mesh.triangle_piece.len() == mesh.triangles.len();
    let mut report = FaithfulnessReport {
        checked,
        off_plane_triangles: Vec::new(),
        max_plane_distance: 0.0,
        wrong_sweep_planes: Vec::new(),
        total_area: 0.0,
        cap_area_share: 0.0,
        hole_closing_area_share: 0.0,
        capping_area_share: 0.0,
    };
    let mut by_kind = [0.0f64; 3];
    for t in 0..mesh.triangles.len() {
        let area = mesh.triangle_cross(t).length() * 0.5;
        report.total_area += area;
        if !checked {
            continue;
        }
        let Some(piece) = mesh.pieces.get(mesh.triangle_piece[t] as usize) else {
            report.off_plane_triangles.push(t as u32);
            continue;
        };
        let distance = mesh.triangles[t]
            .iter()
            .map(|&i| (piece.normal.dot(mesh.positions[i as usize]) - piece.offset).abs())
            .fold(0.0, f64::max);
        report.max_plane_distance = report.max_plane_distance.max(distance);
        if distance > tol || !distance.is_finite() {
            report.off_plane_triangles.push(t as u32);
        }
        match piece.kind {
            PieceKind::Cap => by_kind[0] += area,
            PieceKind::HoleClosing => by_kind[1] += area,
            PieceKind::Capping => by_kind[2] += area,
            PieceKind::FeatureSweep => {}
        }
    }
    if report.total_area > 0.0 {
        report.cap_area_share = by_kind[0] / report.total_area;
        report.hole_closing_area_share = by_kind[1] / report.total_area;
        report.capping_area_share = by_kind[2] / report.total_area;
    }
    if let (true, Some(c)) = (checked, context) {
        report.wrong_sweep_planes = wrong_sweep_planes(mesh, c);
    }
    if let Some(&first) = report.off_plane_triangles.first() {
        failures.push(Failure::OffPlane {
            count: report.off_plane_triangles.len(),
            first,
        });
    }
    if let Some(&first) = report.wrong_sweep_planes.first() {
        failures.push(Failure::SweepPlane {
            count: report.wrong_sweep_planes.len(),
            first,
        });
    }
    report
}

fn wrong_sweep_planes(mesh: &Mesh, c: SolveContext<'_>) -> Vec<u32> {
    // the collection of every face before every step
    let mut current: BTreeMap<u32, &FeatureCollection> =
        c.log.initial.iter().map(|f| (f.face, f)).collect();
    let mut before: BTreeMap<(u32, u32), (&FeatureCollection, &FeatureCollection)> =
        BTreeMap::new();
    let mut procedure: BTreeMap<u32, Procedure> = BTreeMap::new();
    for step in &c.log.steps {
        if let Some(&b) = current.get(&step.face) {
            before.insert((step.index, step.face), (b, &step.after));
        }
        current.insert(step.face, &step.after);
        procedure.insert(step.index, step.procedure);
    }
    let n = c.skeleton.n();
    let mut wrong = Vec::new();
    for (p, piece) in mesh.pieces.iter().enumerate() {
        if piece.kind != PieceKind::FeatureSweep {
            continue;
        }
        let (Some(face), Some(feature)) = (piece.face, piece.feature) else {
            continue;
        };
        if face as usize >= n {
            wrong.push(p as u32);
            continue;
        }
        let frame = c.skeleton.face_frame(face as usize);
        // with a per-edge d the frame's edges are scaled directions
        let (left, right) = if frame.skewed {
            (frame.left.normalize(), frame.right.normalize())
        } else {
            (frame.left, frame.right)
        };
        let (on_left, on_right) = (piece.normal.dot(left), piece.normal.dot(right));
        let edge_ok = on_left.abs() <= CONTAINS_SIN
            || on_right.abs() <= CONTAINS_SIN
            // the parent–child procedure (§8.2, Fig. 8.6): the features between the child's
            // and the parent's cut move relative to both joints, their group translating by
            // a convex combination of the two edges (`feature::close_vertices_at`), so the
            // plane holds a direction between the face's left and right edge
            || (procedure.get(&piece.step) == Some(&Procedure::ParentChild)
                && on_left * on_right <= 0.0);
        let segment = before
            .get(&(piece.step, face))
            .and_then(|(b, a)| segment_of(b, feature).or_else(|| segment_of(a, feature)));
        let segment_ok = match segment {
            Some(d) if d.length() > 0.0 => {
                let dir = (frame.x_axis * d.x + frame.normal * d.y).normalize();
                piece.normal.dot(dir).abs() <= CONTAINS_SIN
            }
            Some(_) => true, // a feature already reduced to a point: only its edge counts
            None => false,   // the feature is in neither collection of its step
        };
        if !(edge_ok && segment_ok) {
            wrong.push(p as u32);
        }
    }
    wrong
}

/// 2d direction of feature `id` in the collection.
fn segment_of(c: &FeatureCollection, id: u32) -> Option<glam::DVec2> {
    let k = c.features.iter().position(|f| f.id == id)?;
    Some(*c.vertices.get(k + 1)? - *c.vertices.get(k)?)
}
