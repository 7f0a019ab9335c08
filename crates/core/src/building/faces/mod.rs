//! Face interiors: the plain part of each face between its corners' and
//! edges' pieces — its offset at the height of the details' free ends. Found by walking
//! the face's corners along its edges (no corner polygon of the extraction is needed, so
//! a face with two corners, e.g. a gable under a curved edge, is built too), through the
//! mitre points of its curved edges. A planar face is one polygon; a curved face is cut
//! into its planar facets between the mitre points of its two curved edges
//! (docs/ALGORITHM.md, "The building", step 6).

mod band_steps;
mod open_bands;

use super::boundary::End;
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
    /// A reflex face's virtual joint points (its parts' runs meet there), when the corner
    /// splits the face.
    joints: Vec<u32>,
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
    /// The leg runs to the open boundary, along it and back by the face's other edge that
    /// ends open (this one; `mitres`: the two edges' ends on the boundary).
    open: Option<u32>,
    /// The edges with no corner that the way along the boundary crosses (their sections'
    /// ends are in `mitres`, between the two edges' ends).
    free: Vec<Crossed>,
    /// The leg's edges to the open boundary are curved: `mitres` begins with the leaving
    /// edge's mitre points (this many) and ends with the arriving edge's (this many).
    curved_open: (usize, usize),
}

/// An edge with no corner crossed on a face's way along the open boundary: the end it is
/// reached at, and the position of its section's point there in the way's points (its
/// other end's point follows, after its mitre points when it is curved).
type Crossed = (End, usize);

fn walk(
    builder: &mut Builder,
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
        // A reflex face (angle above 180° at the corner) is split by one or two virtual
        // flat edges into faces j..=last (docs/ALGORITHM.md "Re-entrant edges"): one run
        // through every part and the virtual joint points between them; the face's edges
        // are j and last + 1.
        let virtual_after = |k: usize| {
            c.solved
                .composition
                .virtual_edges
                .contains(&(((k + 1) % n) as u32))
        };
        let mut last = j;
        while virtual_after(last) && (last + 1) % n != j {
            last = (last + 1) % n;
        }
        let here = r.runs[j].ok_or(format!("corner {corner}: no plain part on this face"))?;
        let mut joints: Vec<u32> = Vec::new();
        let (run, far) = if last != j {
            let mut parts = vec![here];
            let mut k = j;
            while k != last {
                k = (k + 1) % n;
                parts.push(r.runs[k].ok_or(format!(
                    "corner {corner}: no plain part on a part of this reflex face"
                ))?);
            }
            // The parts meet across each virtual edge at its joint point: a part's right
            // piece and the next part's left piece are one flat piece when they end at one
            // height there. One part of two may have its own step (its two edges' details
            // at different heights, Fig. 6.7): the run keeps that step.
            for w in parts.windows(2) {
                let (h, h2) = (w[0].right.2, w[1].left.2);
                if (h2 - h).abs() > 100.0 * builder.tol {
                    return Err(format!("corner {corner}: the parts of the reflex face end at different heights where they meet ({h:.4} m and {h2:.4} m): not implemented yet"));
                }
            }
            // Between the parts' runs, the virtual joint points (on the ring, in order).
            joints = parts[..parts.len() - 1]
                .iter()
                .map(|p| r.ids[p.right.1])
                .collect();
            let end = parts[parts.len() - 1];
            let stepped: Vec<usize> = (0..parts.len()).filter(|&k| !parts[k].single()).collect();
            let run = match stepped[..] {
                [] => {
                    let whole = (here.left.0, end.right.1, here.left.2);
                    Run {
                        left: whole,
                        right: whole,
                    }
                }
                // The run before the step spans the parts before it, the run after it the
                // parts after it (their ring ranges are contiguous through the joints).
                [s] => Run {
                    left: (here.left.0, parts[s].left.1, parts[s].left.2),
                    right: (parts[s].right.0, end.right.1, parts[s].right.2),
                },
                _ => {
                    return Err(format!("corner {corner}: {} parts of the reflex face have a step: not implemented yet", stepped.len()));
                }
            };
            (run, (last + 1) % n)
        } else {
            (here, (j + 1) % n)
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
            joints,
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
        let ends = b.edges[edge as usize].corners;
        let mut free = Vec::new();
        let mut curved_open = (0, 0);
        let (next, mitres, open) = match ends {
            [Some(x), Some(y)] if x == corner || y == corner => {
                let mitres = match builder.mitres.get(&(edge, fi)) {
                    Some(m) if ends[0] == Some(corner) => m.clone(),
                    Some(m) => m.iter().rev().copied().collect(),
                    None if b.edges[edge as usize].pieces.len() > 1 => {
                        return Err(format!("its curved edge {edge} was not swept: not built"))
                    }
                    None => Vec::new(),
                };
                came_by = Some(edge);
                (if x == corner { y } else { x }, mitres, None)
            }
            // The edge ends at the open boundary: the face's loop follows the boundary
            // to the next open end of an edge of the face, past edges with no corner
            // (through their sections' ends), to an edge with a corner and back by it.
            [Some(_), None] | [None, Some(_)] => {
                let start = (edge, if ends[0].is_some() { 1 } else { 0 });
                let (way, arrival, crossed) = match builder.boundary.next.get(&(start, fi)) {
                    Some(Ok(_)) => along_boundary(builder, b, fi, start)?,
                    _ => by_faces(builder, b, fi, start)?,
                };
                let other = arrival.0;
                // A curved edge's mitre points (from its corner outward) lie on the
                // face's loop before its open end, and the arriving edge's after it.
                let before = builder.mitres.get(&(edge, fi)).cloned().unwrap_or_default();
                let after: Vec<u32> = builder
                    .mitres
                    .get(&(other, fi))
                    .map(|m| m.iter().rev().copied().collect())
                    .unwrap_or_default();
                if b.edges[edge as usize].pieces.len() > 1 && before.is_empty() {
                    return Err(format!("its curved edge {edge} was not swept: not built"));
                }
                curved_open = (before.len(), after.len());
                let shift = before.len();
                let crossed: Vec<Crossed> =
                    crossed.into_iter().map(|(e, at)| (e, at + shift)).collect();
                let mut mitres = before;
                mitres.extend(way);
                mitres.extend(after);
                let back = b.edges[other as usize].corners;
                if arrival == start || back[1 - arrival.1 as usize].is_none() {
                    return Err(format!("the open boundary from edge {edge} comes to no edge of the face with a corner: not built"));
                }
                came_by = Some(other);
                free = crossed;
                (back[0].or(back[1]).unwrap_or(corner), mitres, Some(other))
            }
            _ => return Err(format!("edge {edge} does not end in two corners")),
        };
        legs.push(Leg {
            visit,
            edge,
            mitres,
            open,
            free,
            curved_open,
        });
        corner = next;
        if corner == first {
            return Ok(legs);
        }
    }
    Err("walking its corners did not come back to the first one".into())
}

/// Where the open loop does not say which way it runs into the face (a "T": the face
/// goes on past the end along the edge's line), the rule before the loops: the face's
/// only other edge with one corner that ends open.
fn by_faces(
    builder: &Builder,
    b: &BuildingSkeleton,
    fi: u32,
    start: End,
) -> Result<(Vec<u32>, End, Vec<Crossed>), String> {
    let edge = start.0;
    let others: Vec<u32> = (0..b.edges.len() as u32)
        .filter(|&k| {
            k != edge
                && b.edges[k as usize].faces.contains(&fi)
                && super::builder::open_end(&b.edges[k as usize]).is_some()
        })
        .collect();
    let [other] = others[..] else {
        return Err(if others.is_empty() {
            format!("its edge {edge} ends open and no other edge of the face does (its boundary runs on along edges without corners): not built (not implemented yet)")
        } else {
            format!("its edge {edge} ends open and {} other edges of the face do: a face along several open boundaries is not built (not implemented yet)", others.len())
        });
    };
    let arrival = (
        other,
        super::boundary::open_index(&b.edges[other as usize]).ok_or("no open end")?,
    );
    let swept = |end: End| {
        builder.open_ends.get(&(end, fi)).copied().ok_or(format!(
            "its edge {} was not swept to the open boundary: not built",
            end.0
        ))
    };
    Ok((vec![swept(start)?, swept(arrival)?], arrival, Vec::new()))
}

/// From the open end `start` of an edge of face `fi`, the face's way along the open
/// boundary (`OpenBoundary::next`): the sections' points on the face's side at every open
/// end met — `start`'s, then both ends of every edge with no corner crossed — and the
/// open end it arrives at (an edge with a corner, or `start` again round a face with no
/// corner). The boundary between two ends must run straight in the face (one missing
/// wall), so the face's loop goes straight from one section's point to the next.
fn along_boundary(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
    start: End,
) -> Result<(Vec<u32>, End, Vec<Crossed>), String> {
    let line_tol = crate::skeleton::extract::DEFAULT_COLLINEAR_FACTOR * b.tolerance;
    let face = &b.faces[fi as usize];
    let (unit, offset) = (
        face.normal / face.normal.length(),
        face.offset / face.normal.length(),
    );
    let point = |end: End| {
        builder.open_ends.get(&(end, fi)).copied().ok_or(format!(
            "its edge {} was not swept to the open boundary: not built",
            end.0
        ))
    };
    let at = |end: End| {
        let e = &b.edges[end.0 as usize];
        if end.1 == 0 {
            e.start
        } else {
            e.end
        }
    };
    // Beside a "T" cut the face's loop turns at its tee point: after the section's
    // point when it leaves the edge for the boundary, before it when it arrives.
    let tee = |end: End| builder.tee_points.get(&(end, fi)).copied();
    let mut points = vec![point(start)?];
    points.extend(tee(start));
    let mut free = Vec::new();
    let mut end = start;
    for _ in 0..=b.edges.len() {
        let (next, path) = builder
            .boundary
            .next
            .get(&(end, fi))
            .cloned()
            .unwrap_or_else(|| Err(format!("edge {}'s open end is on no open loop", end.0)))
            .map_err(|m| format!("{m}: not built"))?;
        // Where the boundary bends inside the face (a notch of the ground where a back
        // extension was left out), the loop turns there too: at the bend lifted along the
        // face's normal to the height of the loop's point before it — the missing walls
        // taken square to the face, the model saying nothing of them.
        let mut kept = at(end);
        for (j, x) in path.iter().enumerate() {
            let after = path.get(j + 1).copied().unwrap_or(at(next));
            let u = (after - kept).normalize_or_zero();
            if (*x - kept).cross(u).length() <= line_tol {
                continue;
            }
            kept = *x;
            let last = *points.last().ok_or("no point")?;
            let q = builder.mesh.positions[last as usize];
            let h = q.dot(unit) - offset;
            let id = builder.mesh.positions.len() as u32;
            // Lifted from the face's plane, not from the model's vertex: a real face's
            // vertices lie off its fitted plane by the input's precision (millimetres on
            // a wall given in millimetres), which lifting the vertex itself carries into
            // the face's offset plane, so the loop was not planar. Within that precision
            // (the extraction's collinearity, as the straight test above) the vertex is
            // on the face; farther off, the model's face bends there and stays as it is
            // (docs/ALGORITHM.md §13, "A bend of the boundary inside a face").
            let off = x.dot(unit) - offset;
            let off = if off.abs() <= line_tol { off } else { 0.0 };
            builder.mesh.positions.push(*x + unit * (h - off));
            builder.bends.insert(id);
            points.push(id);
        }
        if next == start {
            return Ok((points, next, free));
        }
        points.extend(tee(next));
        // Across an empty way (the face's outline turning from one edge to the next at a
        // vertex of the boundary) the two sections meet at one point: the later one is
        // the same vertex for the weld, and kept out of the loop.
        let arriving = point(next)?;
        let coincide = path.is_empty()
            && points.last().is_some_and(|&v| {
                crate::tolerance::same_point(
                    builder.mesh.positions[v as usize],
                    builder.mesh.positions[arriving as usize],
                    10.0 * builder.tol,
                )
            });
        if !coincide {
            points.push(arriving);
        }
        let e = &b.edges[next.0 as usize];
        let far = 1 - next.1;
        if e.corners[far as usize].is_some() {
            return Ok((points, next, free));
        }
        // An edge with no corner: along it to its other end (through its mitre points
        // when it is curved, kept from end 0 to end 1), on along the boundary.
        free.push((next, points.len() - 1));
        if let Some(mitres) = builder.mitres.get(&(next.0, fi)) {
            if next.1 == 0 {
                points.extend(mitres.iter());
            } else {
                points.extend(mitres.iter().rev());
            }
        }
        end = (next.0, far);
        points.push(point(end)?);
        points.extend(tee(end));
        if end == start {
            return Ok((points, end, free));
        }
    }
    Err("its way along the open boundary does not end: not built".into())
}

/// The bends of a face's way along the open boundary among `ids`, put at the field's
/// height `h` above the face's plane. `along_boundary` lifts a bend to the height of the
/// loop's point before it, which is the field's where the way leaves an edge at the
/// field's height; where it leaves a band (an edge whose detail ends at another height,
/// the band cut at the boundary) or an edge with no corner stepping to the field, that
/// point is at the band's or the edge's height, and the bend would stand off the field
/// by the step. The boundary beyond the cut section is the field's (docs/ALGORITHM.md
/// §13, "Open boundaries", "The face").
fn bends_to_field(builder: &mut Builder, b: &BuildingSkeleton, fi: u32, ids: &[u32], h: f64) {
    let face = &b.faces[fi as usize];
    let len = face.normal.length();
    let (unit, offset) = (face.normal / len, face.offset / len);
    for &id in ids {
        let p = builder.mesh.positions[id as usize];
        let off = h - (p.dot(unit) - offset);
        // Already there (the way left an edge at the field's height): kept as it is.
        if builder.bends.contains(&id) && off.abs() > builder.tol {
            builder.mesh.positions[id as usize] = p + unit * off;
        }
    }
}

/// A face on which no corner lies (a roof face between an eave and a ridge that both run
/// from one missing wall to another): its loop is its way along the open boundary
/// (`along_boundary`) from an end of one of its edges back to it, through the cut
/// sections' ends of every edge, all of which have no corner. With one free-end height
/// it is one polygon in the face's offset plane, turned along the face's outward normal.
fn cornerless(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
    same: &dyn Fn(f64, f64) -> bool,
) -> Result<(), String> {
    let Some(first) = (0..b.edges.len() as u32).find(|&k| {
        let e = &b.edges[k as usize];
        e.faces.contains(&fi) && e.corners == [None, None]
    }) else {
        return Err("no corner lies on it and none of its edges ends open at both ends: its interior is not built (not implemented yet)".into());
    };
    let (ids, arrival, crossed) = along_boundary(builder, b, fi, (first, 0))?;
    if arrival != (first, 0) {
        return Err(
            "its way along the open boundary does not come back round it: not built".into(),
        );
    }
    // The starting edge is crossed last: its point at end 1, then end 0 again (the first
    // point, repeated at the end of the way until the steps are made).
    let mut ids = ids;
    let heights: Vec<(Crossed, f64, f64)> = crossed
        .iter()
        .map(|&(end, at)| {
            let h = builder
                .free_heights
                .get(&(end.0, fi))
                .copied()
                .ok_or(format!("its edge {} was not swept: not built", end.0))?;
            Ok(((end, at), h, b.edges[end.0 as usize].length))
        })
        .collect::<Result<_, String>>()?;
    // The field at the height its edges have along the greatest length; the others
    // step to it at their own section's end (`step_to_field`).
    let mut by_height: Vec<(f64, f64)> = Vec::new();
    for &(_, h, len) in &heights {
        match by_height.iter_mut().find(|(x, _)| same(*x, h)) {
            Some(slot) => slot.1 += len,
            None => by_height.push((h, len)),
        }
    }
    let field = by_height
        .iter()
        .copied()
        .fold(None, |best: Option<(f64, f64)>, x| match best {
            Some(b) if b.1 >= x.1 => Some(b),
            _ => Some(x),
        })
        .map(|x| x.0)
        .ok_or("no edge: not built")?;
    let mut steps = Vec::new();
    for &(crossed, h, _) in &heights {
        if !same(h, field) {
            steps.extend(step_to_field(builder, b, fi, crossed, &mut ids, h, field)?);
        }
    }
    if let Some(last) = ids.pop() {
        if let Some(first) = ids.first_mut() {
            *first = last;
        }
    }
    let pts: Vec<glam::DVec3> = ids
        .iter()
        .map(|&v| builder.mesh.positions[v as usize])
        .collect();
    let reverse = super::builder::newell(&pts).dot(b.faces[fi as usize].normal) < 0.0;
    finish_with_steps(
        builder,
        ids,
        steps,
        PieceRole::FaceInterior { face: fi },
        reverse,
    )
}

/// An edge with no corner whose detail ends at height h in a face whose field lies at
/// another height H: with no corner there is no join to put the step elsewhere, so the
/// detail's layer steps to the field where its section ends — a strip normal to the face
/// along the whole edge, from the section's end points to their copies at H, each slid
/// along the edge onto its end's boundary plane (both copies differ from the points by
/// one lift and a slide along the edge: the strip is planar). The field's loop takes the
/// copies (`ids` patched); returns the strip (section points, then copies, in the loop's
/// order).
fn step_to_field(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
    (end, at): Crossed,
    ids: &mut [u32],
    h: f64,
    field: f64,
) -> Result<Vec<[u32; 4]>, String> {
    let far = (end.0, 1 - end.1);
    if let Some(k) = builder.mitres.get(&(end.0, fi)).map(Vec::len) {
        return curved_step_to_field(builder, b, fi, (end, at), ids, (h, field), k);
    }
    let (sa, sb) = (ids[at], ids[at + 1]);
    let t = (builder.mesh.positions[sb as usize] - builder.mesh.positions[sa as usize])
        .normalize_or_zero();
    let lift = b.faces[fi as usize].normal.normalize_or_zero() * (field - h);
    let mut copy = |v: u32, end: End| -> Result<u32, String> {
        let (point, normal) = builder
            .open
            .get(&end)
            .cloned()
            .unwrap_or_else(|| Err("no open boundary".into()))?;
        let q = builder.mesh.positions[v as usize] + lift;
        let along = t.dot(normal);
        if along.abs() <= crate::tolerance::EPS_LEN {
            return Err(format!(
                "edge {}: its step to the field runs in the open boundary's plane: not built",
                end.0
            ));
        }
        let id = builder.mesh.positions.len() as u32;
        builder
            .mesh
            .positions
            .push(q + t * ((point - q).dot(normal) / along));
        Ok(id)
    };
    let (la, lb) = (copy(sa, end)?, copy(sb, far)?);
    // Where the detail's own last segment before its free end is that step (it runs
    // normal to the face from h to H), the field meets the section there: the segment's
    // strip and the step would be one surface twice, so the strip goes and the field's
    // loop takes the section's points before the end.
    let inner = |end: End| builder.free_inner.get(&(end, fi)).copied();
    let mut from = (sa, sb);
    if let (Some(ia), Some(ib)) = (inner(end), inner(far)) {
        let weld = 10.0 * builder.tol;
        let pos = |v: u32| builder.mesh.positions[v as usize];
        let near = |x: u32, y: u32| crate::tolerance::same_point(pos(x), pos(y), weld);
        // Where that segment runs normal to the face but stops short of the field (a
        // ridge's capping rising 4 cm from the roof before it turns), the step stands on
        // its top: the segment's own strip and the step's part below its top would be one
        // surface twice, so the strip goes and the step runs from its top.
        let (up, rise) = (lift.normalize_or_zero(), lift.length());
        let on_step = |s: u32, i: u32| {
            let d = pos(i) - pos(s);
            let height = d.dot(up);
            height > weld && height < rise - weld && d.cross(up).length() <= weld
        };
        let reaches = near(la, ia) && near(lb, ib);
        if reaches || (on_step(sa, ia) && on_step(sb, ib)) {
            drop_strip(builder, end.0, [ia, sa, sb, ib]);
            if reaches {
                builder
                    .mesh
                    .positions
                    .truncate(builder.mesh.positions.len() - 2);
                ids[at] = ia;
                ids[at + 1] = ib;
                return Ok(Vec::new());
            }
            from = (ia, ib);
        }
    }
    ids[at] = la;
    ids[at + 1] = lb;
    builder.field_steps.insert((end, fi), (la, field));
    builder.field_steps.insert((far, fi), (lb, field));
    Ok(vec![[from.0, from.1, lb, la]])
}

/// `step_to_field` along a curved edge with no corner (`sweep::free_sweep`), whose `k`
/// mitre points lie on the loop between its two ends: every point of the way lifted along
/// the face's normal to the field, the two ends' copies slid along their own pieces onto
/// their boundary planes, one strip per piece (each joins two points a translation along
/// the piece apart and their copies one lift apart: planar). Where the detail's own last
/// segment is the step (`step_to_field`'s dropped strip) the curved edge is not built yet.
fn curved_step_to_field(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
    (end, at): Crossed,
    ids: &mut [u32],
    (h, field): (f64, f64),
    k: usize,
) -> Result<Vec<[u32; 4]>, String> {
    let far = (end.0, 1 - end.1);
    let way: Vec<u32> = ids
        .get(at..at + k + 2)
        .ok_or("the curved edge's way is not on the loop")?
        .to_vec();
    let pos = |builder: &Builder, v: u32| builder.mesh.positions[v as usize];
    let lift = b.faces[fi as usize].normal.normalize_or_zero() * (field - h);
    let weld = 10.0 * builder.tol;
    if let (Some(ia), Some(ib)) = (
        builder.free_inner.get(&(end, fi)).copied(),
        builder.free_inner.get(&(far, fi)).copied(),
    ) {
        let up = lift.normalize_or_zero();
        let normal_to_face = |s: u32, i: u32| {
            let d = pos(builder, i) - pos(builder, s);
            d.dot(up) > weld && d.cross(up).length() <= weld
        };
        if normal_to_face(way[0], ia) || normal_to_face(way[k + 1], ib) {
            return Err(format!(
                "edge {}: a curved edge with no corner whose detail's last segment is the step to the face's field: not built (not implemented yet)",
                end.0
            ));
        }
    }
    let copy_at_end = |builder: &mut Builder, v: u32, next: u32, at_end: End| {
        let (point, normal) = builder
            .open
            .get(&at_end)
            .cloned()
            .unwrap_or_else(|| Err("no open boundary".into()))?;
        let t = (pos(builder, next) - pos(builder, v)).normalize_or_zero();
        let along = t.dot(normal);
        if along.abs() <= crate::tolerance::EPS_LEN {
            return Err(format!(
                "edge {}: its step to the field runs in the open boundary's plane: not built",
                at_end.0
            ));
        }
        let q = pos(builder, v) + lift;
        let id = builder.mesh.positions.len() as u32;
        builder
            .mesh
            .positions
            .push(q + t * ((point - q).dot(normal) / along));
        Ok::<u32, String>(id)
    };
    let mut copies = Vec::with_capacity(k + 2);
    copies.push(copy_at_end(builder, way[0], way[1], end)?);
    for &v in &way[1..=k] {
        let id = builder.mesh.positions.len() as u32;
        let q = pos(builder, v) + lift;
        builder.mesh.positions.push(q);
        copies.push(id);
    }
    copies.push(copy_at_end(builder, way[k + 1], way[k], far)?);
    ids[at..at + k + 2].copy_from_slice(&copies);
    builder.field_steps.insert((end, fi), (copies[0], field));
    builder
        .field_steps
        .insert((far, fi), (copies[k + 1], field));
    Ok((0..=k)
        .map(|j| [way[j], way[j + 1], copies[j + 1], copies[j]])
        .collect())
}

/// Take away edge `edge`'s sweep strip between the section points `quad` (its last
/// segment's, which a step to the field replaces).
fn drop_strip(builder: &mut Builder, edge: u32, quad: [u32; 4]) {
    let strip = |t: &[u32; 3], p: u32| {
        builder.roles[p as usize] == PieceRole::EdgeSweep { edge }
            && t.iter().all(|v| quad.contains(v))
    };
    let keep: Vec<bool> = builder
        .mesh
        .triangles
        .iter()
        .zip(&builder.mesh.triangle_piece)
        .map(|(t, &p)| !strip(t, p))
        .collect();
    let mut k = keep.iter();
    builder
        .mesh
        .triangles
        .retain(|_| *k.next().unwrap_or(&true));
    let mut k = keep.iter();
    builder
        .mesh
        .triangle_piece
        .retain(|_| *k.next().unwrap_or(&true));
}

/// A slid section's point that lies in another piece's plane (within `tol`) and inside
/// one of its triangles, next to that triangle's edge on the mesh's boundary: the field's
/// outline along the boundary and the section's cut were made from two readings of the
/// missing wall (the loop's line and the plane through the fields' meeting line, 0.6°
/// apart on a model whose walls are that far off square), so the section's corner pokes
/// 10⁻⁵ m into the field. The field's outline passes that point instead: the triangle
/// is split there as if the point were on that edge (what lies between goes to the open
/// boundary), so the two meet at a vertex and do not cross. Only across a boundary edge
/// (used by that triangle alone): an inner edge would tear.
fn outline_through(mesh: &mut crate::solution::Mesh, points: &[u32], tol: f64) {
    use std::collections::BTreeMap;
    for &v in points {
        let x = mesh.positions[v as usize];
        let mut uses: BTreeMap<(u32, u32), usize> = BTreeMap::new();
        for t in &mesh.triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *uses.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        let found = mesh.triangles.iter().enumerate().find_map(|(k, t)| {
            if t.contains(&v) {
                return None;
            }
            let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
            let n = (b - a).cross(c - a);
            let len = n.length();
            if len <= f64::MIN_POSITIVE || ((x - a).dot(n) / len).abs() > tol {
                return None;
            }
            // Inside: on the inner side of each edge; the nearest edge, if on the boundary.
            let mut nearest = None;
            for j in 0..3 {
                let (p, q) = (t[j], t[(j + 1) % 3]);
                let (pp, pq) = (mesh.positions[p as usize], mesh.positions[q as usize]);
                let side = (pq - pp).cross(x - pp).dot(n) / len;
                let dist = side / pp.distance(pq).max(f64::MIN_POSITIVE);
                if side <= 0.0 {
                    return None;
                }
                if nearest.is_none_or(|(_, d)| dist < d) {
                    nearest = Some((j, dist));
                }
            }
            let (j, _) = nearest?;
            let (p, q) = (t[j], t[(j + 1) % 3]);
            (uses.get(&(p.min(q), p.max(q))) == Some(&1)).then_some((k, j))
        });
        if let Some((k, j)) = found {
            let t = mesh.triangles[k];
            let (a, b, c) = (t[j], t[(j + 1) % 3], t[(j + 2) % 3]);
            let piece = mesh.triangle_piece[k];
            mesh.triangles[k] = [a, v, c];
            mesh.triangles.push([v, b, c]);
            mesh.triangle_piece.push(piece);
        }
    }
}

/// At a re-entrant edge with no corner whose detail's section is one point (the roof
/// valley's covering turned up a wall rising from a lower roof: its two free ends meet in
/// the valley angle), a face whose field stands out farther than the section's end steps
/// up to it there (`step_to_field`) — towards the other face, whose field it then crosses
/// when that stands out farther too (the roof's field, 0.25 m up, runs on to 0.16 m from
/// the wall, past the wall's field 0.25 m out: the two fields intersect, and each step
/// strip lies inside the other face's layer). Both layers' outer surfaces meet where the
/// two fields' planes do, and the section lies inside the material there (within its
/// free ends' 0.16 m of one face or the other, so within that face's layer). So both
/// faces' loops meet at that line: at each open end the section's point and the fields'
/// copies of it are moved to where the two fields' planes meet on the boundary's plane,
/// and the weld makes them one vertex (the step strips, collapsed, go with it). Where
/// the face's outline turns at the end to another edge with no corner there (a pinch:
/// that edge was cut where this one's section ended in the face), that edge's cut
/// section slides along it onto the plane through the meeting line, and its points on
/// or just inside the other field's boundary edge are put on that field's outline
/// (`clip::split_at`, `outline_through`). Only where neither field lies below the
/// section's end (a step down is no crossing), at both ends, and no "T" is at either;
/// otherwise nothing changes.
pub(super) fn meet_fields(builder: &mut Builder, b: &BuildingSkeleton) {
    use glam::DVec3;
    use std::collections::BTreeSet;
    for (ei, e) in b.edges.iter().enumerate() {
        let ei = ei as u32;
        if e.convex || e.corners != [None, None] {
            continue;
        }
        let [fa, fb] = e.faces;
        let n = |f: u32| b.faces[f as usize].normal.normalize_or_zero();
        let (na, nb) = (n(fa), n(fb));
        let c = na.dot(nb);
        let den = 1.0 - c * c;
        if den <= crate::tolerance::EPS_ANGLE {
            continue;
        }
        let t = na.cross(nb).normalize_or_zero();
        let mut moves = Vec::new();
        let mut slides: Vec<(u32, DVec3)> = Vec::new();
        let mut replans: Vec<(End, (DVec3, DVec3))> = Vec::new();
        let end_point = |(k, i): End| {
            let e = &b.edges[k as usize];
            if i == 0 {
                e.start
            } else {
                e.end
            }
        };
        for k in 0..2u8 {
            let end = (ei, k);
            let (Some(&p), Some(&q)) = (
                builder.open_ends.get(&(end, fa)),
                builder.open_ends.get(&(end, fb)),
            ) else {
                break;
            };
            let tee = builder.boundary.tees.contains_key(&end)
                || builder.tee_points.contains_key(&(end, fa))
                || builder.tee_points.contains_key(&(end, fb));
            let (Some(&ha), Some(&hb), Some(Ok((point, normal)))) = (
                builder.free_heights.get(&(ei, fa)),
                builder.free_heights.get(&(ei, fb)),
                builder.open.get(&end),
            ) else {
                break;
            };
            if p != q || tee {
                break; // a section of more than one point, or a "T" at the end
            }
            // Where the face's outline turns at the end to another edge with no corner
            // there (an empty way), that edge was cut where this one's section ends in
            // the face (`stitch`'s pinches), before the fields were known: its cut is
            // moved to the fields' meeting line too (below).
            let partners: Vec<End> = builder
                .boundary
                .next
                .iter()
                .filter_map(|(&(from, f), way)| match way {
                    Ok((to, path)) if path.is_empty() && (f == fa || f == fb) => {
                        if from == end {
                            Some(*to)
                        } else if *to == end {
                            Some(from)
                        } else {
                            None
                        }
                    }
                    _ => None,
                })
                .filter(|&o| {
                    o != end
                        && crate::tolerance::same_point(end_point(o), end_point(end), b.tolerance)
                })
                .collect();
            if partners.iter().any(|o| {
                builder.boundary.tees.contains_key(o) || !matches!(builder.open.get(o), Some(Ok(_)))
            }) {
                break;
            }
            let step = |f: u32, h: f64| match builder.field_steps.get(&(end, f)) {
                Some(&(copy, field)) => (Some(copy), field - h),
                None => (None, 0.0),
            };
            let ((ca, da), (cb, db)) = (step(fa, ha), step(fb, hb));
            if da < 0.0 || db < 0.0 || (ca.is_none() && cb.is_none()) {
                break;
            }
            // n_a·(x − p) = da, n_b·(x − p) = db, x − p normal to the edge; then slid
            // along the edge onto the boundary's plane.
            let p0 = builder.mesh.positions[p as usize];
            let x = p0 + na * ((da - c * db) / den) + nb * ((db - c * da) / den);
            let along = t.dot(*normal);
            if along.abs() <= crate::tolerance::EPS_LEN {
                break;
            }
            let x = x + t * ((*point - x).dot(*normal) / along);
            moves.push((x, [Some(p), ca, cb]));
            // The partner's cut section slides along its edge onto the plane through the
            // meeting line parallel to its cut (a section slid along its edge: its strips
            // stay planar).
            for o in partners {
                let Some(Ok((po, no))) = builder.open.get(&o).cloned() else {
                    continue;
                };
                let to = super::boundary::out_of(&b.edges[o.0 as usize], o.1);
                let along = to.dot(no);
                if along.abs() <= crate::tolerance::EPS_LEN {
                    continue;
                }
                let on_cut: BTreeSet<u32> = builder
                    .mesh
                    .triangles
                    .iter()
                    .zip(&builder.mesh.triangle_piece)
                    .filter(|(_, &pc)| {
                        builder.roles[pc as usize] == PieceRole::EdgeSweep { edge: o.0 }
                    })
                    .flat_map(|(tri, _)| tri.iter().copied())
                    .filter(|&v| {
                        ((builder.mesh.positions[v as usize] - po).dot(no)).abs()
                            <= 10.0 * builder.tol
                    })
                    .collect();
                for v in on_cut {
                    let y = builder.mesh.positions[v as usize];
                    slides.push((v, y + to * ((x - y).dot(no) / along)));
                }
                replans.push((o, (x, no)));
            }
        }
        // Both ends or neither: the loops meet along one line.
        if moves.len() == 2 {
            for (x, ids) in moves {
                for v in ids.into_iter().flatten() {
                    builder.mesh.positions[v as usize] = x;
                }
            }
            let slid: Vec<u32> = slides.iter().map(|&(v, _)| v).collect();
            for (v, y) in slides {
                builder.mesh.positions[v as usize] = y;
            }
            // The slid section now lies in the other face's field plane, beside that
            // field's edge along the boundary: a point of it on that edge is put on it,
            // so the two meet at vertices (no edge ends inside another).
            super::clip::split_at(&mut builder.mesh, &slid, 10.0 * builder.tol);
            outline_through(&mut builder.mesh, &slid, 10.0 * builder.tol);
            for (o, plane) in replans {
                builder.open.insert(o, Ok(plane));
            }
        }
    }
}

/// The field polygon and the step strips that join it to the sections of edges at other
/// heights: each strip turned against the field along their shared side (the field runs
/// from the first copy to the second unless reversed).
fn finish_with_steps(
    builder: &mut Builder,
    ids: Vec<u32>,
    steps: Vec<[u32; 4]>,
    role: PieceRole,
    reverse: bool,
) -> Result<(), String> {
    builder.polygon_as(ids, role, reverse)?;
    for strip in steps {
        builder.polygon_as(strip.to_vec(), role, reverse)?;
    }
    Ok(())
}

pub(super) fn face_interior(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    rings: &[Option<Ring>],
    fi: u32,
    at: &At,
) -> Result<(), String> {
    let role = PieceRole::FaceInterior { face: fi };
    let tol = builder.tol;
    let same = move |a: f64, b: f64| (a - b).abs() <= 100.0 * tol;
    if !b.corners.iter().any(|c| c.faces.contains(&Some(fi))) {
        return cornerless(builder, b, fi, &same);
    }
    let legs = walk(builder, b, corners, rings, fi, at)?;
    let h0 = legs[0].visit.h_in;
    for l in &legs {
        for &(end, _) in &l.free {
            if !builder.free_heights.contains_key(&(end.0, fi)) {
                return Err(format!("its edge {} was not swept: not built", end.0));
            }
        }
    }
    if legs
        .iter()
        .all(|l| l.visit.single && same(l.visit.h_in, h0))
    {
        // One height: one loop through every corner's run and the edges' mitre points;
        // an edge with no corner whose detail ends at another height steps to it.
        let mut ids = Vec::new();
        let mut curved = Vec::new();
        let mut crossed = Vec::new();
        for l in &legs {
            ids.extend(l.visit.inp.iter());
            if !l.mitres.is_empty() && l.open.is_none() {
                curved.push((ids.len()..ids.len() + l.mitres.len()).collect::<Vec<usize>>());
            }
            crossed.extend(l.free.iter().map(|&(end, at)| (end, ids.len() + at)));
            ids.extend(l.mitres.iter());
        }
        let mut steps = Vec::new();
        for c in crossed {
            let h = builder.free_heights[&(c.0 .0, fi)];
            if !same(h, h0) {
                steps.extend(step_to_field(builder, b, fi, c, &mut ids, h, h0)?);
            }
        }
        bends_to_field(builder, b, fi, &ids, h0);
        if b.faces[fi as usize].planar {
            let reverse = builder.reversal(&ids).unwrap_or(false);
            return finish_with_steps(builder, ids, steps, role, reverse);
        }
        if !steps.is_empty() {
            return Err("a curved face with an edge with no corner at another height: not built (not implemented yet)".into());
        }
        return curved_facets(builder, ids, &curved, role);
    }
    if !b.faces[fi as usize].planar && legs.iter().any(|l| l.curved_open != (0, 0)) {
        return Err(
            "a face with steps along a curved edge ending open: not built (not implemented yet)"
                .into(),
        );
    }
    let (ids, curved) = stepped(builder, b, fi, &legs, role, &same)?;
    if b.faces[fi as usize].planar {
        let reverse = builder.reversal(&ids).unwrap_or(false);
        return builder.polygon_as(ids, role, reverse);
    }
    curved_facets(builder, ids, &curved, role)
}

/// A planar face whose edges' free ends lie at different heights (the joins put steps at
/// some of its corners, Fig. 6.7): the face's *field* at one height H, and along each
/// chain of consecutive edges at another height h a *band* at h, joined to the field by
/// a *step strip* (docs/ALGORITHM.md, "The building", step 6, and "Real buildings", "A
/// face between several heights"). A chain runs from the step at its first corner A
/// (H → h) through corners with no step (both edges at h) to the step at its last
/// corner B (h → H); at each corner inside it the band's inner line turns at a new
/// vertex, where the lines parallel to its two edges at one width meet (the width
/// interpolated along the chain between the step's distances from the edge at A and at
/// B). H is a height at which no corner has a step between two other heights, so each
/// chain has one height; among those, the one every corner touches, then a curved
/// edge's, then the one most corners have on both sides, then the longest edges'. Every
/// step is the join's segment normal to the face, so every strip is planar (two
/// parallel segments); the band and the field lie in the face's offset planes. Builds
/// the bands and strips; returns the field's loop and the positions of its curved
/// edges' mitre points.
fn stepped(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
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
    let n = legs.len();
    let edge_length = |l: &Leg| b.edges[l.edge as usize].length;
    let candidates: Vec<f64> = heights
        .iter()
        .copied()
        .filter(|&h| {
            legs.iter().all(|l| {
                let v = &l.visit;
                same(v.h_in, h) || same(v.h_out, h) || same(v.h_in, v.h_out)
            })
        })
        .collect();
    let key = |h: f64| {
        let touches = legs
            .iter()
            .filter(|l| same(l.visit.h_in, h) || same(l.visit.h_out, h))
            .count();
        // Where a curved edge's free end lies (a band must be planar), then the height
        // most corners have on both sides, then the one of the longest edges (in mm).
        let curved = legs
            .iter()
            .filter(|l| !l.mitres.is_empty() && same(l.visit.h_out, h))
            .count();
        let both = legs
            .iter()
            .filter(|l| same(l.visit.h_in, h) && same(l.visit.h_out, h))
            .count();
        let length: f64 = legs
            .iter()
            .filter(|l| same(l.visit.h_out, h))
            .map(edge_length)
            .sum();
        (touches == n, curved, both, (length * 1e3).round() as i64)
    };
    // Where every height has some corner stepping between two others, the field takes the
    // best of all heights by the same rule, and a chain steps between its bands at such a
    // corner (`band_steps`; docs/ALGORITHM.md §13, "A chain through several heights").
    let pool = if candidates.is_empty() {
        &heights
    } else {
        &candidates
    };
    let Some(main) = pool.iter().copied().max_by_key(|&h| key(h)) else {
        return Err("its edges' free ends lie at no height: not built".into());
    };
    // Whether a leg leaves its corner at the main height, and whether it arrives at the
    // next corner at it (a leg along the open boundary arrives by another edge).
    let on_main = |l: &Leg| same(l.visit.h_out, main);
    let arrives = |i: usize| {
        if legs[i].open.is_some() {
            same(legs[(i + 1) % n].visit.h_in, main)
        } else {
            on_main(&legs[i])
        }
    };
    for (i, l) in legs.iter().enumerate() {
        let w = &legs[(i + 1) % n].visit;
        if l.open.is_none() && !same(w.h_in, l.visit.h_out) {
            return Err(format!("edge {}: its free ends lie at {:.4} m at corner {} and {:.4} m at corner {}: not built", l.edge, l.visit.h_out, l.visit.corner, w.h_in, w.corner));
        }
    }
    let mut main_ids = Vec::new();
    let mut curved = Vec::new();
    let mut pieces = Vec::new();
    // A band along several edges that reaches the open boundary (`open_bands`) is built
    // from its first leg: the walk then starts at a leg on the field (the loop is cyclic),
    // so that leg comes before the open legs inside the band. The open legs whose way to
    // the boundary a band has built already:
    let mut departed = std::collections::BTreeSet::new();
    let band_arrives =
        |i: usize| legs[i].open.is_some() && !arrives(i) && !on_main(&legs[(i + 1) % n]);
    let band_departs =
        |i: usize| legs[i].open.is_some() && !on_main(&legs[i]) && !arrives((i + n - 1) % n);
    let first = if (0..n).any(|i| band_arrives(i) || band_departs(i)) {
        (0..n)
            .find(|&i| on_main(&legs[i]) && legs[i].open.is_none())
            .unwrap_or(0)
    } else {
        0
    };
    for i in (0..n).map(|k| (first + k) % n) {
        let l = &legs[i];
        let v = &l.visit;
        let came_main = arrives((i + n - 1) % n);
        match (came_main, on_main(l)) {
            (true, true) if v.single => main_ids.extend(v.inp.iter()),
            (true, true) => main_ids.extend(v.inp.iter().chain(&v.step).chain(&v.out)),
            (true, false) => main_ids.extend(v.inp.iter()),
            (false, true) => main_ids.extend(v.out.iter()),
            (false, false) => {}
        }
        if let Some(other) = l.open {
            let w = &legs[(i + 1) % n].visit;
            let at_boundary = open_leg(
                builder,
                b,
                fi,
                l,
                w,
                came_main,
                (on_main(l), departed.contains(&i)),
                (arrives(i), band_arrives(i)),
                same,
                main,
                &mut pieces,
            )?;
            main_ids.extend(at_boundary);
            if band_arrives(i) {
                // From the boundary along `other` to the next corner and on.
                let mut edges = vec![other];
                let mut inside = Vec::new();
                let mut k = (i + 1) % n;
                let end = loop {
                    inside.push(&legs[k].visit);
                    edges.push(legs[k].edge);
                    if legs[k].open.is_some() {
                        departed.insert(k);
                        break departure_end(builder, b, fi, &legs[k])?;
                    }
                    let next = (k + 1) % n;
                    if on_main(&legs[next]) {
                        break open_bands::BandEnd::Step(&legs[next].visit);
                    }
                    k = next;
                    if k == i {
                        return Err("no edge at the main height: not built".into());
                    }
                };
                let start = arrival_end(builder, b, fi, l, other)?;
                let h = w.h_in;
                main_ids.extend(open_bands::band_along(
                    builder,
                    b,
                    fi,
                    (&edges, &inside),
                    (start, end),
                    (h, main),
                    same,
                    &mut pieces,
                )?);
            }
            continue;
        }
        if on_main(l) {
            if !l.mitres.is_empty() {
                curved.push(
                    (main_ids.len()..main_ids.len() + l.mitres.len()).collect::<Vec<usize>>(),
                );
            }
            main_ids.extend(l.mitres.iter());
            continue;
        }
        if !came_main {
            continue; // inside a chain: built with the chain from its first corner
        }
        // The chain from this corner A to its last corner B: legs i..=j.
        let mut j = i;
        while !on_main(&legs[(j + 1) % n]) {
            j = (j + 1) % n;
            if j == i {
                return Err("no edge at the main height: not built".into());
            }
        }
        let chain: Vec<&Leg> = (0..=(j + n - i) % n).map(|k| &legs[(i + k) % n]).collect();
        if let Some(p) = chain.iter().position(|l| l.open.is_some()) {
            // From this corner's step round the corners to the boundary.
            let edges: Vec<u32> = chain[..=p].iter().map(|l| l.edge).collect();
            let inside: Vec<&Visit> = chain[1..=p].iter().map(|l| &l.visit).collect();
            departed.insert((i + p) % n);
            let end = departure_end(builder, b, fi, chain[p])?;
            main_ids.extend(open_bands::band_along(
                builder,
                b,
                fi,
                (&edges, &inside),
                (open_bands::BandEnd::Step(v), end),
                (v.h_out, main),
                same,
                &mut pieces,
            )?);
            continue;
        }
        let end = &legs[(j + 1) % n].visit;
        let mut inner = band_inner_line(builder, b, fi, &chain, end)?;
        if chain
            .windows(2)
            .any(|w| !same(w[0].visit.h_out, w[1].visit.h_out))
        {
            let (out_a, turns_a) = band_from_joint(builder, v, false, &mut inner);
            let (in_b, turns_b) = band_from_joint(builder, end, true, &mut inner);
            if turns_a + turns_b > 0 {
                return Err("a band through several heights beside a reflex corner's joints: not built (not implemented yet)".into());
            }
            let field = band_steps::chain_through_heights(
                builder,
                &chain,
                v,
                end,
                &inner,
                (out_a, in_b),
                main,
                same,
                &mut pieces,
            )?;
            main_ids.extend(field);
            continue;
        }
        // At a reflex corner whose step lies in one half of the face, the band's run
        // there bends at the virtual joint (the two halves' segment planes meet there) and
        // the step lies past the bend: a straight inner line to the step would cross the
        // run. The inner line turns at the joint instead (a new vertex of the inner line,
        // as at a corner inside the chain, on the ring itself): the run from the step to
        // the joint is the step strip's top (docs/ALGORITHM.md §13, "A face between
        // several heights").
        let (out_a, turns_a) = band_from_joint(builder, v, false, &mut inner);
        let (in_b, turns_b) = band_from_joint(builder, end, true, &mut inner);
        let mut band: Vec<u32> = out_a;
        band.extend(chain[0].mitres.iter());
        for l in &chain[1..] {
            band.extend(l.visit.inp.iter());
        }
        band.extend(in_b);
        let strips = strips_along(&v.step, &inner, &end.step);
        // The band's inner line back from B's step to A's, through the new vertices; of
        // the points it follows along a run bent at a reflex corner's joints, only the
        // farthest joint bounds the band (the rest lie on the run, under the strips).
        let line = &inner[turns_a.saturating_sub(1)..inner.len() - turns_b.saturating_sub(1)];
        band.extend(line.iter().rev().map(|&(xh, _)| xh));
        main_ids.extend(inner.iter().map(|&(_, xm)| xm));
        pieces.push(band);
        pieces.extend(strips);
    }
    let reverse = builder.reversal(&main_ids).unwrap_or(false);
    for p in pieces {
        builder.polygon_as(p, role, reverse)?;
    }
    Ok((main_ids, curved))
}

/// The band's run at a chain's end corner (`v.out` at its first corner A, `v.inp` at its
/// last corner B when `arriving`) where a reflex corner's virtual joints lie inside it:
/// the run bends at them, so the band's inner line follows the run from the step to the
/// joint farthest from it (each point added to `inner` with its copy at the field's
/// height: the step moved along the run, one planar quad per segment), and the band
/// begins (ends) there. Otherwise the whole run. Returns the run and how many points
/// were added to `inner` (at its front for A, its back for B).
fn band_from_joint(
    builder: &mut Builder,
    v: &Visit,
    arriving: bool,
    inner: &mut Vec<(u32, u32)>,
) -> (Vec<u32>, usize) {
    let run = if arriving { &v.inp } else { &v.out };
    let at: Vec<usize> = v
        .joints
        .iter()
        .filter_map(|x| run.iter().position(|y| y == x))
        .collect();
    // The joint farthest from the step along the run (the step's band point is the run's
    // first point at A, its last at B).
    let far = if arriving {
        at.iter().copied().min().filter(|&k| k + 1 < run.len())
    } else {
        at.iter().copied().max().filter(|&k| k > 0)
    };
    let (Some(k), false, true) = (far, v.single, v.step.len() >= 2) else {
        return (run.clone(), 0);
    };
    // The step runs from the field to the band at A, from the band to the field at B.
    let (field, band) = if arriving {
        (v.step[v.step.len() - 1], v.step[0])
    } else {
        (v.step[0], v.step[v.step.len() - 1])
    };
    let pos = |id: u32| builder.mesh.positions[id as usize];
    let lift = pos(field) - pos(band);
    let followed: Vec<u32> = if arriving {
        run[k..run.len() - 1].to_vec()
    } else {
        run[1..=k].to_vec()
    };
    let mut turns = Vec::with_capacity(followed.len());
    for q in followed {
        let copy = builder.mesh.positions.len() as u32;
        let lifted = builder.mesh.positions[q as usize] + lift;
        builder.mesh.positions.push(lifted);
        turns.push((q, copy));
    }
    let count = turns.len();
    if arriving {
        inner.extend(turns);
        (run[..=k].to_vec(), count)
    } else {
        inner.splice(0..0, turns);
        (run[k..].to_vec(), count)
    }
}

/// A leg of a face with steps that runs from corner A (`l`) along its edge e to the open
/// boundary, along the boundary and back along the face's other edge e' ending open to
/// corner C (`w`). Each of the two edges is at the main height (the field reaches the
/// boundary at its end point there) or is a band from the step at its corner to the
/// boundary: its inner line, through the step's band point parallel to the edge, is cut
/// by the boundary's plane, and its step strip ends there. Adds the bands and strips to
/// `pieces`; returns the field's points on the boundary, in walking order.
#[allow(clippy::too_many_arguments)]
fn open_leg(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
    l: &Leg,
    w: &Visit,
    came_main: bool,
    (leaves_main, departed): (bool, bool),
    (arrives_main, band_arrives): (bool, bool),
    same: &dyn Fn(f64, f64) -> bool,
    main: f64,
    pieces: &mut Vec<Vec<u32>>,
) -> Result<Vec<u32>, String> {
    let v = &l.visit;
    let k = l.mitres.len();
    if k < 2 {
        return Err("a leg along the open boundary without its two ends: not built".into());
    }
    // A curved edge's mitre points lie on the face's loop between its corner's run and
    // its cut point: where the edge is at the field's height the field passes them in
    // walking order, as a straight edge's cut point; a band along a curved edge would
    // need its inner line carried through the mitre planes.
    let (before, after) = l.curved_open;
    if (before > 0 && !leaves_main) || (after > 0 && !arrives_main) {
        return Err(
            "a face with a band along a curved edge ending open: not built (not implemented yet)"
                .into(),
        );
    }
    let (p_e, p_other) = (l.mitres[0], l.mitres[k - 1]);
    // Between them: tee points, and the sections' ends of the edges with no corner that
    // the way crosses, each stepping to the field when its detail ends at another height.
    let mut middle: Vec<u32> = l.mitres[1..k - 1].to_vec();
    for &(crossed, at) in &l.free {
        let h = builder
            .free_heights
            .get(&(crossed.0, fi))
            .copied()
            .ok_or(format!("its edge {} was not swept: not built", crossed.0))?;
        if !same(h, main) {
            let strips = step_to_field(builder, b, fi, (crossed, at - 1), &mut middle, h, main)?;
            pieces.extend(strips.into_iter().map(|s| s.to_vec()));
        }
    }
    bends_to_field(builder, b, fi, &middle, main);
    let other = l.open;
    let end_of = |edge: u32| -> Result<End, String> {
        Ok((
            edge,
            super::boundary::open_index(&b.edges[edge as usize]).ok_or("no open end")?,
        ))
    };
    let end = end_of(l.edge)?;
    let plane_at = |builder: &Builder, end: End| {
        builder
            .open
            .get(&end)
            .cloned()
            .unwrap_or_else(|| Err("no open boundary".into()))
    };
    let plane = plane_at(builder, end)?;
    let tee = |builder: &Builder, end: End| builder.tee_points.contains_key(&(end, fi));
    let pos = |builder: &Builder, id: u32| builder.mesh.positions[id as usize];
    let cut = |builder: &mut Builder,
               edge: u32,
               corner: u32,
               q: u32,
               lift: glam::DVec3,
               plane: (glam::DVec3, glam::DVec3)| {
        cut_at_boundary(builder, b, edge, corner, q, lift, plane)
    };
    let mut field = Vec::new();
    if leaves_main {
        field.push(p_e);
    } else if departed {
        // Its band along several edges, built from the band's first corner.
    } else {
        if !came_main || v.step.len() < 2 {
            return Err(format!("corner {}: a band along several edges up to the open boundary: not built (not implemented yet)", v.corner));
        }
        let (a_main, a_band) = (v.step[0], v.step[v.step.len() - 1]);
        let lift = pos(builder, a_main) - pos(builder, a_band);
        // At a reflex corner whose step lies past its virtual joints, the band begins at
        // the joint farthest from the step, and the run from the step to it is the top of
        // the step strips (as in a chain, `band_from_joint`).
        let mut turns = Vec::new();
        let (run, count) = band_from_joint(builder, v, false, &mut turns);
        let through = turns.last().map_or(a_band, |&(q, _)| q);
        let (xh, xm) = cut(builder, l.edge, v.corner, through, lift, plane)?;
        let mut band = run;
        band.extend([p_e, xh]);
        pieces.push(band);
        pieces.extend(strips_along(&v.step, &turns, &[xh, xm]));
        field.extend(turns.iter().map(|&(_, copy)| copy));
        field.push(xm);
        if count > 0 && tee(builder, end) {
            return Err(format!("corner {}: a band from a step past its reflex joints to a \"T\" of the open boundary: not built (not implemented yet)", v.corner));
        }
        if tee(builder, end) {
            let (pe_main, x_main, band_tee) = band_at_tee(builder, b, end, p_e, lift)?;
            if middle.first() == Some(&band_tee) {
                middle.remove(0);
            }
            pieces.push(vec![p_e, pe_main, xm, xh]);
            field.extend([pe_main, x_main]);
        }
    }
    field.extend(middle);
    if arrives_main {
        field.push(p_other);
    } else if band_arrives {
        // Its band along several edges, built next by the walk (`stepped`).
    } else {
        let Some(other) = other else {
            return Err("the face's other edge at the open boundary is unknown: not built".into());
        };
        if !same(w.h_out, main) || w.step.len() < 2 {
            return Err(format!("corner {}: a band along several edges from the open boundary: not built (not implemented yet)", w.corner));
        }
        let arrival = end_of(other)?;
        let (c_band, c_main) = (w.step[0], w.step[w.step.len() - 1]);
        let lift = pos(builder, c_main) - pos(builder, c_band);
        let mut turns = Vec::new();
        let (run, count) = band_from_joint(builder, w, true, &mut turns);
        let through = turns.first().map_or(c_band, |&(q, _)| q);
        let (yh, ym) = cut(
            builder,
            other,
            w.corner,
            through,
            lift,
            plane_at(builder, arrival)?,
        )?;
        let mut band = vec![p_other];
        band.extend(run.iter());
        band.push(yh);
        pieces.push(band);
        pieces.extend(strips_along(&[ym, yh], &turns, &w.step));
        if count > 0 && tee(builder, arrival) {
            return Err(format!("corner {}: a band from a \"T\" of the open boundary to a step past its reflex joints: not built (not implemented yet)", w.corner));
        }
        if tee(builder, arrival) {
            // Arriving, the tee point at the band's height is the way's last point.
            let (po_main, x_main, band_tee) = band_at_tee(builder, b, arrival, p_other, lift)?;
            if field.last() == Some(&band_tee) {
                field.pop();
            }
            pieces.push(vec![p_other, yh, ym, po_main]);
            field.extend([x_main, po_main]);
        }
        field.push(ym);
        field.extend(turns.iter().map(|&(_, copy)| copy));
    }
    Ok(field)
}

/// The step strips along a band's inner line from the column `first` (from the field up to
/// the band) through the points `turns` (each at the band's height and its copy at the
/// field's) to the column `last` (from the band down to the field): one planar strip per
/// segment, each between two segments normal to the face.
pub(super) fn strips_along(first: &[u32], turns: &[(u32, u32)], last: &[u32]) -> Vec<Vec<u32>> {
    let mut strips = Vec::with_capacity(turns.len() + 1);
    let mut prev = first.to_vec();
    for &(at_band, at_field) in turns {
        let mut strip = prev;
        strip.extend([at_band, at_field]);
        strips.push(strip);
        prev = vec![at_field, at_band];
    }
    prev.extend(last.iter());
    strips.push(prev);
    strips
}

/// The open end of a band at an open leg's way out (`l`: its corner, its edge to the
/// boundary), where no "T" stands and the edge is straight.
fn departure_end<'a>(
    builder: &Builder,
    b: &BuildingSkeleton,
    fi: u32,
    l: &'a Leg,
) -> Result<open_bands::BandEnd<'a>, String> {
    let end = open_end_of(builder, b, fi, l.edge)?;
    let section_end = *l
        .mitres
        .first()
        .ok_or("a leg along the open boundary without its two ends: not built")?;
    Ok(open_bands::BandEnd::Boundary {
        edge: l.edge,
        corner: l.visit.corner,
        section_end,
        plane: end,
    })
}

/// The open end of a band at an open leg's way back (`l`, arriving by edge `other` at the
/// next corner).
fn arrival_end<'a>(
    builder: &Builder,
    b: &BuildingSkeleton,
    fi: u32,
    l: &'a Leg,
    other: u32,
) -> Result<open_bands::BandEnd<'a>, String> {
    let plane = open_end_of(builder, b, fi, other)?;
    let section_end = *l
        .mitres
        .last()
        .ok_or("a leg along the open boundary without its two ends: not built")?;
    let corner = b.edges[other as usize]
        .corners
        .iter()
        .flatten()
        .copied()
        .next()
        .ok_or("an edge ending open with no corner: not built")?;
    Ok(open_bands::BandEnd::Boundary {
        edge: other,
        corner,
        section_end,
        plane,
    })
}

/// The open boundary's plane at edge `edge`'s open end, where a band along several edges
/// may end: not at a "T" (a band stopping at the cut while the field goes on past it is
/// built for one edge only, `band_at_tee`).
fn open_end_of(
    builder: &Builder,
    b: &BuildingSkeleton,
    fi: u32,
    edge: u32,
) -> Result<(glam::DVec3, glam::DVec3), String> {
    let e = &b.edges[edge as usize];
    let end: End = (edge, super::boundary::open_index(e).ok_or("no open end")?);
    if builder.tee_points.contains_key(&(end, fi)) {
        return Err(format!("edge {edge}: a band along several edges ending at a \"T\" of the open boundary: not built (not implemented yet)"));
    }
    builder
        .open
        .get(&end)
        .cloned()
        .unwrap_or_else(|| Err("no open boundary".into()))
}

/// Where the line through point `q` along edge `edge` from `corner` to its open end meets
/// the open boundary's plane `(p0, n)`: two new vertices, there and `lift` from there (the
/// band's inner line's cut and its copy at the field's height).
pub(super) fn cut_at_boundary(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    edge: u32,
    corner: u32,
    q: u32,
    lift: glam::DVec3,
    (p0, n): (glam::DVec3, glam::DVec3),
) -> Result<(u32, u32), String> {
    let e = &b.edges[edge as usize];
    let end = super::builder::open_end(e).ok_or("no open end")?;
    // Along the direction the edge's section was carried to the plane (the corner's own
    // edge direction): the chord from the corner's top to the open end differs from it by
    // the fit's residual, and a band cut along the chord would part from the section it
    // runs beside (its step strip twisted by 10⁻⁵ m over 10 m).
    let u = builder
        .open_dirs
        .get(&edge)
        .copied()
        .unwrap_or_else(|| (end - b.corners[corner as usize].skeleton.top).normalize_or_zero());
    let along = u.dot(n);
    if along.abs() <= crate::tolerance::EPS_LEN {
        return Err(format!(
            "edge {edge} runs in the open boundary's plane: not built"
        ));
    }
    let q = builder.mesh.positions[q as usize];
    let x = q + u * ((p0 - q).dot(n) / along);
    let id = builder.mesh.positions.len() as u32;
    builder.mesh.positions.push(x);
    builder.mesh.positions.push(x + lift);
    Ok((id, id + 1))
}

/// A band (an edge's layer at another height than the field) ending at a "T": its layer
/// stops at the cut while the field goes on past it to the missing part. The band's cut
/// end is joined to the field by a strip in the cut (the band's section end and the
/// inner line's cut point, both lifted to the field's height: a parallelogram), and the
/// field's loop turns at the tee point at its own height instead of the band's. Returns
/// (the section end lifted, the tee point at the field's height, the one at the band's
/// that it replaces in the way along the boundary).
fn band_at_tee(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    end: End,
    section: u32,
    lift: glam::DVec3,
) -> Result<(u32, u32, u32), String> {
    let faces = *builder
        .boundary
        .tees
        .get(&end)
        .ok_or("no T at the band's end")?;
    let plane = builder
        .open
        .get(&end)
        .cloned()
        .unwrap_or_else(|| Err("no open boundary".into()))?;
    let band_tee = builder
        .tee_points
        .get(&(end, faces.1))
        .copied()
        .ok_or("no tee point at the band's end")?;
    let lifted = builder.mesh.positions[section as usize] + lift;
    let x = super::sweep::tee_corner(b, end, faces, plane, lifted)?;
    let id = builder.mesh.positions.len() as u32;
    builder.mesh.positions.push(lifted);
    builder.mesh.positions.push(x);
    Ok((id, id + 1, band_tee))
}

/// The new vertices of a band's inner line at the corners inside its chain (`stepped`):
/// per inner corner, (at the band's height, at the field's height). The chain's first
/// corner A has its step (field point first, band point last) and so has `end` (band
/// point first); at an inner corner the lines parallel to its two edges, at the width
/// interpolated by length along the chain between A's and B's, meet in the band's plane.
fn band_inner_line(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
    chain: &[&Leg],
    end: &Visit,
) -> Result<Vec<(u32, u32)>, String> {
    if chain.len() < 2 {
        return Ok(Vec::new());
    }
    if chain.iter().any(|l| !l.mitres.is_empty()) {
        return Err(
            "a band of one height along several edges, one of them curved: not implemented yet"
                .into(),
        );
    }
    let a = &chain[0].visit;
    let (Some(&a_main), Some(&a_band), Some(&b_band)) =
        (a.step.first(), a.step.last(), end.step.first())
    else {
        return Err(format!(
            "corner {} or {}: a step of the join has no point",
            a.corner, end.corner
        ));
    };
    let pos = |v: u32| builder.mesh.positions[v as usize];
    let normal = b.faces[fi as usize].normal.normalize_or_zero();
    let lift = pos(a_main) - pos(a_band);
    // The band's plane: through A's band point, normal to the face.
    let origin = pos(a_band);
    let flat = |p: glam::DVec3| p - normal * (p - origin).dot(normal);
    let u = normal.any_orthonormal_vector();
    let w = normal.cross(u);
    let two = |p: glam::DVec3| glam::DVec2::new((p - origin).dot(u), (p - origin).dot(w));
    // The chain's corners A, C1…Ck, B and per edge: a point on it, its direction and its
    // inward normal (to the side of the runs at its ends), all in the band's plane.
    let mut tops: Vec<u32> = chain.iter().map(|l| l.visit.corner).collect();
    tops.push(end.corner);
    let top = |c: u32| two(flat(b.corners[c as usize].skeleton.top));
    let mut lines = Vec::new();
    for (k, l) in chain.iter().enumerate() {
        let (p, q) = (top(tops[k]), top(tops[k + 1]));
        let dir = (q - p).normalize_or_zero();
        if dir == glam::DVec2::ZERO {
            return Err(format!("edge {}: its corners coincide in the face", l.edge));
        }
        let next = if k + 1 < chain.len() {
            &chain[k + 1].visit.inp
        } else {
            &end.inp
        };
        let runs: Vec<glam::DVec2> = l
            .visit
            .out
            .iter()
            .chain(next)
            .map(|&v| two(flat(pos(v))))
            .collect();
        let mid = runs.iter().copied().sum::<glam::DVec2>() / runs.len().max(1) as f64;
        let mut m = glam::DVec2::new(-dir.y, dir.x);
        if (mid - p).dot(m) < 0.0 {
            m = -m;
        }
        lines.push((p, dir, m, l.edge));
    }
    let width =
        |x: glam::DVec2, (p, _, m, _): (glam::DVec2, glam::DVec2, glam::DVec2, u32)| (x - p).dot(m);
    let (w_a, w_b) = (
        width(two(pos(a_band)), lines[0]),
        width(two(flat(pos(b_band))), lines[lines.len() - 1]),
    );
    let lengths: Vec<f64> = chain
        .iter()
        .map(|l| b.edges[l.edge as usize].length)
        .collect();
    let total: f64 = lengths.iter().sum();
    let mut along = 0.0;
    let mut out = Vec::new();
    for k in 1..chain.len() {
        along += lengths[k - 1];
        let wk = w_a + (w_b - w_a) * along / total.max(f64::MIN_POSITIVE);
        let (p0, d0, m0, _) = lines[k - 1];
        let (p1, d1, m1, e1) = lines[k];
        // p0 + m0·wk + s·d0 = p1 + m1·wk + t·d1
        let den = d0.perp_dot(d1);
        if den.abs() <= crate::tolerance::SUB_TOLERANCE {
            return Err(format!(
                "corner {}: its edges in the face are parallel: the band cannot turn there",
                tops[k]
            ));
        }
        let r = (p1 + m1 * wk) - (p0 + m0 * wk);
        let s = r.perp_dot(d1) / den;
        let x = p0 + m0 * wk + d0 * s;
        if !(width(x, lines[k - 1]) > 0.0 && width(x, (p1, d1, m1, e1)) > 0.0) {
            return Err(format!(
                "corner {}: the band's inner line turns outside the face",
                tops[k]
            ));
        }
        let at = origin + u * x.x + w * x.y;
        let id = builder.mesh.positions.len() as u32;
        builder.mesh.positions.push(at);
        builder.mesh.positions.push(at + lift);
        out.push((id, id + 1));
    }
    Ok(out)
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

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;

    /// A field's triangle along the open boundary (its edge from (0, 0) to (0, 3) used by
    /// it alone) and an abutting section's corner 2·10⁻⁵ m inside it, in its plane: the
    /// outline passes the corner (two triangles, both using it, the boundary edge gone),
    /// so the section's strip at the corner meets the field at a vertex. The same point
    /// behind an inner edge (one shared with another triangle) is left alone: splitting
    /// there would tear the mesh.
    #[test]
    fn a_section_corner_just_inside_a_field_along_the_boundary_is_on_its_outline() {
        let tol = 1e-6;
        let mut m = crate::solution::Mesh {
            positions: vec![
                DVec3::new(0.0, 0.0, 0.0),
                DVec3::new(0.0, 3.0, 0.0),
                DVec3::new(-2.0, 1.0, 0.0),
                DVec3::new(-2e-5, 0.5, 0.0), // the section's corner
            ],
            triangles: vec![[0, 1, 2]],
            triangle_piece: vec![0],
            ..Default::default()
        };
        // (0, 1, 2) turns clockwise seen from +z: the point lies inside it.
        outline_through(&mut m, &[3], tol);
        assert_eq!(m.triangles.len(), 2, "{:?}", m.triangles);
        assert!(m.triangles.iter().all(|t| t.contains(&3)));
        assert!(!m
            .triangles
            .iter()
            .any(|t| (0..3).any(|k| (t[k], t[(k + 1) % 3]) == (0, 1))));
        // Behind an inner edge: nothing changes.
        let mut shared = crate::solution::Mesh {
            positions: m.positions.clone(),
            triangles: vec![[0, 1, 2], [1, 0, 3]],
            triangle_piece: vec![0, 1],
            ..Default::default()
        };
        shared.positions.push(DVec3::new(1.0, 1.0, 0.0));
        shared.triangles[1] = [1, 0, 4];
        let before = shared.triangles.clone();
        outline_through(&mut shared, &[3], tol);
        assert_eq!(shared.triangles, before);
    }
}
