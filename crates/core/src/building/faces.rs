//! Face interiors (issue 10): the plain part of each face between its corners' and
//! edges' pieces — its offset at the height of the details' free ends. Found by walking
//! the face's corners along its edges (no corner polygon of the extraction is needed, so
//! a face with two corners, e.g. a gable under a curved edge, is built too), through the
//! mitre points of its curved edges. A planar face is one polygon; a curved face is cut
//! into its planar facets between the mitre points of its two curved edges
//! (docs/ALGORITHM.md, "The building", step 6).

use super::corners::SolvedCorner;
use super::stitch::{range, At, Builder, PieceRole, Ring};
use crate::skeleton::extract::BuildingSkeleton;

/// The face's boundary loop: vertex ids, and per curved edge passed its mitre points'
/// positions in the loop.
struct Walk {
    ids: Vec<u32>,
    curved: Vec<Vec<usize>>,
}

fn walk(builder: &Builder, b: &BuildingSkeleton, corners: &[SolvedCorner], rings: &[Option<Ring>], fi: u32, at: &At) -> Result<Walk, String> {
    let first = b.corners.iter().position(|c| c.faces.contains(&Some(fi))).ok_or("no corner lies on it: its interior is not built (not implemented yet)")? as u32;
    let mut out = Walk { ids: Vec::new(), curved: Vec::new() };
    let mut height: Option<f64> = None;
    let mut corner = first;
    let mut came_by: Option<u32> = None;
    for _ in 0..=b.corners.len() {
        let k = at(corner).ok_or(format!("corner {corner} was not solved: not built"))?;
        let c = &corners[k];
        let r = rings[k].as_ref().ok_or(format!("corner {corner}'s boundary is unknown"))?;
        let j = c.faces.iter().position(|f| *f == Some(fi)).ok_or(format!("corner {corner} does not list the face"))?;
        let n = c.edges.len();
        // A reflex face (angle above 180° at the corner) is split by a virtual flat edge
        // into faces j and j+1 (docs/ALGORITHM.md "Re-entrant edges"): one run through both
        // halves and the virtual joint point between them; the face's edges are j and j+2.
        let split = c.solved.composition.virtual_edges.contains(&(((j + 1) % n) as u32));
        let (s, t, h) = r.runs[j].ok_or(format!("corner {corner}: no plain part on this face"))?;
        let (t, far) = if split {
            let (_, t2, h2) = r.runs[(j + 1) % n].ok_or(format!("corner {corner}: no plain part on this face's second half"))?;
            if (h2 - h).abs() > 100.0 * builder.tol {
                return Err(format!("corner {corner}: the halves of the reflex face end at different heights ({h:.4} m and {h2:.4} m): not implemented yet"));
            }
            (t2, (j + 2) % n)
        } else {
            (t, (j + 1) % n)
        };
        if let Some(h0) = height {
            if (h - h0).abs() > 100.0 * builder.tol {
                return Err(format!("its free ends lie at different heights ({h0:.4} m and {h:.4} m at corner {corner}): a face interior between them is not implemented yet"));
            }
        }
        height = Some(h);
        // Leave by the face's edge we did not come by: its right edge at the first corner
        // (the run then goes left to right); at a corner whose cyclic order runs the other
        // way round the face (a re-entrant corner) that is its left edge, and the run is
        // taken backwards.
        let (left, right) = (c.edges[j], c.edges[far]);
        let forward = came_by != Some(right);
        let edge = if forward { right } else { left };
        let run = range(r.ids.len(), s, t);
        if forward {
            out.ids.extend(run.iter().map(|&x| r.ids[x]));
        } else {
            out.ids.extend(run.iter().rev().map(|&x| r.ids[x]));
        }
        came_by = Some(edge);
        let ends = b.edges[edge as usize].corners;
        let next = match ends {
            [Some(x), Some(y)] if x == corner => y,
            [Some(x), Some(y)] if y == corner => x,
            _ => return Err(format!("edge {edge} does not end in two corners")),
        };
        if let Some(mitres) = builder.mitres.get(&(edge, fi)) {
            let start = out.ids.len();
            if ends[0] == Some(corner) {
                out.ids.extend(mitres.iter());
            } else {
                out.ids.extend(mitres.iter().rev());
            }
            out.curved.push((start..out.ids.len()).collect());
        } else if b.edges[edge as usize].pieces.len() > 1 {
            return Err(format!("its curved edge {edge} was not swept: not built"));
        }
        corner = next;
        if corner == first {
            return Ok(out);
        }
    }
    Err("walking its corners did not come back to the first one".into())
}

pub(super) fn face_interior(builder: &mut Builder, b: &BuildingSkeleton, corners: &[SolvedCorner], rings: &[Option<Ring>], fi: u32, at: &At) -> Result<(), String> {
    let w = walk(builder, b, corners, rings, fi, at)?;
    let role = PieceRole::FaceInterior { face: fi };
    if b.faces[fi as usize].planar {
        return builder.polygon(w.ids, role);
    }
    // A curved face between two curved edges of as many pieces (a vault, a shell swept
    // along a curve): facet k joins mitre points k, k+1 of one edge with the matching
    // ones of the other; the first and the last facet hold the rest of the loop.
    let [p, q] = w.curved.as_slice() else {
        return Err(format!("a curved face bounded by {} curved edges: only a face between two curved edges is built (its facets run between their mitre points); not implemented yet", w.curved.len()));
    };
    if p.len() != q.len() || p.is_empty() {
        return Err(format!("a curved face between curved edges of {} and {} pieces: its facets cannot be paired; not implemented yet", p.len() + 1, q.len() + 1));
    }
    let reverse = builder.reversal(&w.ids).unwrap_or(false);
    let l = w.ids.len();
    let around = |from: usize, to: usize| -> Vec<u32> { range(l, from, to).iter().map(|&k| w.ids[k]).collect() };
    let m = p.len();
    let mut facets = vec![around(q[m - 1], p[0])];
    for k in 0..m - 1 {
        facets.push(vec![w.ids[p[k]], w.ids[p[k + 1]], w.ids[q[m - 2 - k]], w.ids[q[m - 1 - k]]]);
    }
    facets.push(around(p[m - 1], q[0]));
    for f in facets {
        builder.polygon_as(f, role, reverse)?;
    }
    Ok(())
}
