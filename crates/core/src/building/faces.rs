//! Face interiors (issue 10): the plain part of each face between its corners' and
//! edges' pieces — its offset at the height of the details' free ends. Found by walking
//! the face's corners along its edges (no corner polygon of the extraction is needed, so
//! a face with two corners, e.g. a gable under a curved edge, is built too), through the
//! mitre points of its curved edges. A planar face is one polygon; a curved face is cut
//! into its planar facets between the mitre points of its two curved edges
//! (docs/ALGORITHM.md, "The building", step 6).

use super::builder::{range, At, Builder, PieceRole, Ring, Run};
use super::corners::SolvedCorner;
use crate::skeleton::extract::BuildingSkeleton;

/// One corner on the face's loop, in walking order: its free end on the edge it was
/// reached by (`inp`, height `h_in`) and on the edge it is left by (`out`, `h_out`); when
/// the join put a step between them (`Run`), `step` runs from `inp`'s last point to
/// `out`'s first (both included); otherwise `inp` = `out` = the one run.
struct Visit {
    corner: u32,
    single: bool,
    inp: Vec<u32>,
    step: Vec<u32>,
    out: Vec<u32>,
    h_in: f64,
    h_out: f64,
}

/// A corner and the edge after it: the edge's mitre points on this face (curved edges).
struct Leg {
    visit: Visit,
    edge: u32,
    mitres: Vec<u32>,
}

fn walk(
    builder: &Builder,
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    rings: &[Option<Ring>],
    fi: u32,
    at: &At,
) -> Result<Vec<Leg>, String> {
    let first = b
        .corners
        .iter()
        .position(|c| c.faces.contains(&Some(fi)))
        .ok_or("no corner lies on it: its interior is not built (not implemented yet)")?
        as u32;
    let mut legs = Vec::new();
    let mut corner = first;
    let mut came_by: Option<u32> = None;
    for _ in 0..=b.corners.len() {
        let k = at(corner).ok_or(format!("corner {corner} was not solved: not built"))?;
        let c = &corners[k];
        let r = rings[k]
            .as_ref()
            .ok_or(format!("corner {corner}'s boundary is unknown"))?;
        let j = c
            .faces
            .iter()
            .position(|f| *f == Some(fi))
            .ok_or(format!("corner {corner} does not list the face"))?;
        let n = c.edges.len();
        // A reflex face (angle above 180° at the corner) is split by a virtual flat edge
        // into faces j and j+1 (docs/ALGORITHM.md "Re-entrant edges"): one run through both
        // halves and the virtual joint point between them; the face's edges are j and j+2.
        let split = c
            .solved
            .composition
            .virtual_edges
            .contains(&(((j + 1) % n) as u32));
        let first_half = r.runs[j].ok_or(format!("corner {corner}: no plain part on this face"))?;
        let (run, far) = if split {
            let second = r.runs[(j + 1) % n].ok_or(format!(
                "corner {corner}: no plain part on this face's second half"
            ))?;
            let (h, h2) = (first_half.left.2, second.right.2);
            if !first_half.single() || !second.single() || (h2 - h).abs() > 100.0 * builder.tol {
                return Err(format!("corner {corner}: the halves of the reflex face end at different heights ({h:.4} m and {h2:.4} m): not implemented yet"));
            }
            let whole = (first_half.left.0, second.right.1, h);
            (
                Run {
                    left: whole,
                    right: whole,
                },
                (j + 2) % n,
            )
        } else {
            (first_half, (j + 1) % n)
        };
        // Leave by the face's edge we did not come by: its right edge at the first corner
        // (the run then goes left to right); at a corner whose cyclic order runs the other
        // way round the face (a re-entrant corner) that is its left edge, and the run is
        // taken backwards.
        let (left, right) = (c.edges[j], c.edges[far]);
        let forward = came_by != Some(right);
        let edge = if forward { right } else { left };
        let m = r.ids.len();
        let ids =
            |a: usize, z: usize| -> Vec<u32> { range(m, a, z).iter().map(|&x| r.ids[x]).collect() };
        let (pl, pr) = (ids(run.left.0, run.left.1), ids(run.right.0, run.right.1));
        let step = if run.single() {
            Vec::new()
        } else {
            ids(run.left.1, run.right.0)
        };
        let mut visit = Visit {
            corner,
            single: run.single(),
            inp: pl,
            step,
            out: pr,
            h_in: run.left.2,
            h_out: run.right.2,
        };
        if !forward {
            let rev = |v: &mut Vec<u32>| v.reverse();
            std::mem::swap(&mut visit.inp, &mut visit.out);
            std::mem::swap(&mut visit.h_in, &mut visit.h_out);
            rev(&mut visit.inp);
            rev(&mut visit.out);
            rev(&mut visit.step);
        }
        // Seams that this face's loop passes through at the run's ends (`sweep::cuts`).
        if let Some(seam) = visit.inp.first().and_then(|v| builder.seams.get(v)) {
            let mut ext: Vec<u32> = seam[1..].iter().rev().copied().collect();
            ext.append(&mut visit.inp);
            visit.inp = ext;
        }
        if let Some(seam) = visit.out.last().and_then(|v| builder.seams.get(v)) {
            visit.out.extend(seam[1..].iter());
        }
        if visit.single {
            // One run serves both edges: the same list with both ends extended.
            let mut both = visit.inp.clone();
            if let Some(seam) = both.last().and_then(|v| builder.seams.get(v)) {
                both.extend(seam[1..].iter());
            }
            visit.inp = both.clone();
            visit.out = both;
        }
        came_by = Some(edge);
        let ends = b.edges[edge as usize].corners;
        let next = match ends {
            [Some(x), Some(y)] if x == corner => y,
            [Some(x), Some(y)] if y == corner => x,
            _ => return Err(format!("edge {edge} does not end in two corners")),
        };
        let mitres = match builder.mitres.get(&(edge, fi)) {
            Some(m) if ends[0] == Some(corner) => m.clone(),
            Some(m) => m.iter().rev().copied().collect(),
            None if b.edges[edge as usize].pieces.len() > 1 => {
                return Err(format!("its curved edge {edge} was not swept: not built"))
            }
            None => Vec::new(),
        };
        legs.push(Leg {
            visit,
            edge,
            mitres,
        });
        corner = next;
        if corner == first {
            return Ok(legs);
        }
    }
    Err("walking its corners did not come back to the first one".into())
}

pub(super) fn face_interior(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    rings: &[Option<Ring>],
    fi: u32,
    at: &At,
) -> Result<(), String> {
    let legs = walk(builder, b, corners, rings, fi, at)?;
    let role = PieceRole::FaceInterior { face: fi };
    let tol = builder.tol;
    let same = move |a: f64, b: f64| (a - b).abs() <= 100.0 * tol;
    let h0 = legs[0].visit.h_in;
    if legs
        .iter()
        .all(|l| l.visit.single && same(l.visit.h_in, h0))
    {
        // One height: one loop through every corner's run and the edges' mitre points.
        let mut ids = Vec::new();
        let mut curved = Vec::new();
        for l in &legs {
            ids.extend(l.visit.inp.iter());
            if !l.mitres.is_empty() {
                curved.push((ids.len()..ids.len() + l.mitres.len()).collect::<Vec<usize>>());
                ids.extend(l.mitres.iter());
            }
        }
        if b.faces[fi as usize].planar {
            return builder.polygon(ids, role);
        }
        return curved_facets(builder, ids, &curved, role);
    }
    let (ids, curved) = stepped(builder, &legs, role, &same)?;
    if b.faces[fi as usize].planar {
        let reverse = builder.reversal(&ids).unwrap_or(false);
        return builder.polygon_as(ids, role, reverse);
    }
    curved_facets(builder, ids, &curved, role)
}

/// A planar face whose edges' free ends lie at different heights (the joins put steps at
/// its corners, Fig. 6.7): the main interior at the height H that every corner touches,
/// and along each edge of another height a band at its height, joined to the main
/// interior by a step strip from the step at one end corner to the step at the other.
/// Both steps are the join's segments normal to the face, so every strip is a planar
/// trapezoid; the band and the main interior lie in the face's offset planes (for a
/// curved face: the bands lie along straight edges, in one facet; the main interior is
/// cut into facets by the caller). Builds the bands and strips; returns the main loop and
/// the positions of its curved edges' mitre points.
fn stepped(
    builder: &mut Builder,
    legs: &[Leg],
    role: PieceRole,
    same: &dyn Fn(f64, f64) -> bool,
) -> Result<(Vec<u32>, Vec<Vec<usize>>), String> {
    let mut heights: Vec<f64> = legs
        .iter()
        .flat_map(|l| [l.visit.h_in, l.visit.h_out])
        .collect();
    heights.sort_by(f64::total_cmp);
    heights.dedup_by(|a, b| same(*a, *b));
    let touches = |h: f64| {
        legs.iter()
            .filter(|l| same(l.visit.h_in, h) || same(l.visit.h_out, h))
            .count()
    };
    let Some(&main) = heights
        .iter()
        .filter(|&&h| touches(h) == legs.len())
        .max_by_key(|&&h| {
            // The main height: where a curved edge's free end lies (a band must be planar), then
            // the one most corners have on both sides.
            let curved = legs
                .iter()
                .filter(|l| !l.mitres.is_empty() && same(l.visit.h_out, h))
                .count();
            (
                curved,
                legs.iter()
                    .filter(|l| same(l.visit.h_in, h) && same(l.visit.h_out, h))
                    .count(),
            )
        })
    else {
        let list: Vec<String> = heights.iter().map(|h| format!("{h:.4} m")).collect();
        return Err(format!("its edges' free ends lie at heights {} and no one height reaches every corner: a face interior with steps between two other heights is not implemented yet", list.join(", ")));
    };
    let n = legs.len();
    let mut main_ids = Vec::new();
    let mut curved = Vec::new();
    let mut pieces = Vec::new();
    for (i, l) in legs.iter().enumerate() {
        let v = &l.visit;
        let (h_in, h_out) = (same(v.h_in, main), same(v.h_out, main));
        match (h_in, h_out) {
            (true, true) if v.single => main_ids.extend(v.inp.iter()),
            (true, true) => main_ids.extend(v.inp.iter().chain(&v.step).chain(&v.out)),
            (true, false) => main_ids.extend(v.inp.iter()),
            (false, true) => main_ids.extend(v.out.iter()),
            (false, false) => return Err(format!("at corner {} both edges' free ends differ from the main height {main:.4} m: not implemented yet", v.corner)),
        }
        if h_out {
            if !l.mitres.is_empty() {
                curved.push(
                    (main_ids.len()..main_ids.len() + l.mitres.len()).collect::<Vec<usize>>(),
                );
            }
            main_ids.extend(l.mitres.iter());
            continue;
        }
        // The band along this leg's edge, and its step strip.
        let w = &legs[(i + 1) % n].visit;
        if !same(w.h_in, v.h_out) {
            return Err(format!("edge {}: its free ends lie at {:.4} m at corner {} and {:.4} m at corner {}: not built", l.edge, v.h_out, v.corner, w.h_in, w.corner));
        }
        let band: Vec<u32> = v
            .out
            .iter()
            .chain(&l.mitres)
            .chain(&w.inp)
            .copied()
            .collect();
        let strip: Vec<u32> = v.step.iter().chain(&w.step).copied().collect();
        pieces.push(band);
        pieces.push(strip);
    }
    let reverse = builder.reversal(&main_ids).unwrap_or(false);
    for p in pieces {
        builder.polygon_as(p, role, reverse)?;
    }
    Ok((main_ids, curved))
}

/// A curved face between two curved edges of as many pieces (a vault, a shell swept along
/// a curve): facet k joins mitre points k, k+1 of one edge with the matching ones of the
/// other; the first and the last facet hold the rest of the loop.
fn curved_facets(
    builder: &mut Builder,
    ids: Vec<u32>,
    curved: &[Vec<usize>],
    role: PieceRole,
) -> Result<(), String> {
    let [p, q] = curved else {
        return Err(format!("a curved face bounded by {} curved edges: only a face between two curved edges is built (its facets run between their mitre points); not implemented yet", curved.len()));
    };
    if p.len() != q.len() || p.is_empty() {
        return Err(format!("a curved face between curved edges of {} and {} pieces: its facets cannot be paired; not implemented yet", p.len() + 1, q.len() + 1));
    }
    let reverse = builder.reversal(&ids).unwrap_or(false);
    let l = ids.len();
    let around = |from: usize, to: usize| -> Vec<u32> {
        range(l, from, to).iter().map(|&k| ids[k]).collect()
    };
    let m = p.len();
    let mut facets = vec![around(q[m - 1], p[0])];
    for k in 0..m - 1 {
        facets.push(vec![
            ids[p[k]],
            ids[p[k + 1]],
            ids[q[m - 2 - k]],
            ids[q[m - 1 - k]],
        ]);
    }
    facets.push(around(p[m - 1], q[0]));
    for f in facets {
        builder.polygon_as(f, role, reverse)?;
    }
    Ok(())
}
