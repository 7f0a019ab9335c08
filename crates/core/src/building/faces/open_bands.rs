//! A band along several edges that reaches the open boundary (docs/ALGORITHM.md §13, "A
//! face between several heights", "A band along several edges to the open boundary"):
//! where a wall shared with a neighbour is left out, a face's layer at another height
//! than its field may run from a corner's step round one or more corners to the boundary,
//! from the boundary round corners to a step, or from the boundary round corners back to
//! it. Each is the band of a chain as between two steps (`stepped`): the corners' runs,
//! an inner line at one width turning at each corner inside it where the lines parallel
//! to its two edges meet, the step strips along it down to the field; at the boundary the
//! inner line is cut by the boundary's plane along the edge as the single edge's band is
//! (`cut_at_boundary`), and so is its strip.

use super::{cut_at_boundary, strips_along, Visit};
use crate::building::builder::Builder;
use crate::skeleton::extract::BuildingSkeleton;
use glam::{DVec2, DVec3};

/// One end of a band: a corner's step between the field and the band, or the open
/// boundary, where the band's edge ends open (its section's point there, the plane).
pub(super) enum BandEnd<'a> {
    Step(&'a Visit),
    Boundary {
        edge: u32,
        /// The corner at the edge's other end.
        corner: u32,
        section_end: u32,
        plane: (DVec3, DVec3),
    },
}

/// The band along `edges` (in walking order; `inside` the corners between them, each with
/// one height on both sides) from `start` to `end` at height `h`: pushes the band and its
/// step strips to `pieces`; returns the field's points it adds (at the field's height
/// `main`) in walking order — the boundary cuts and the inner line's vertices (a step
/// end's points are the corner's own, which the walk adds).
#[allow(clippy::too_many_arguments)]
pub(super) fn band_along(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    fi: u32,
    (edges, inside): (&[u32], &[&Visit]),
    (start, end): (BandEnd, BandEnd),
    (h, main): (f64, f64),
    same: &dyn Fn(f64, f64) -> bool,
    pieces: &mut Vec<Vec<u32>>,
) -> Result<Vec<u32>, String> {
    if let Some(c) = inside
        .iter()
        .find(|c| !c.single || !same(c.h_in, h) || !same(c.h_out, h))
    {
        return Err(format!("corner {}: a band to the open boundary through a corner with a step: not built (not implemented yet)", c.corner));
    }
    if edges.iter().any(|&e| b.edges[e as usize].pieces.len() > 1) {
        return Err("a band along several edges to the open boundary, one of them curved: not built (not implemented yet)".into());
    }
    let normal = b.faces[fi as usize].normal.normalize_or_zero();
    // The free ends' heights are offsets along the face's outward normal (a step is the
    // join's segment normal to the face between two of them).
    let lift = normal * (main - h);
    let pos = |builder: &Builder, id: u32| builder.mesh.positions[id as usize];
    // The band's plane: through a point of the first run, normal to the face.
    let origin = match &start {
        BandEnd::Step(a) => pos(builder, *a.step.last().ok_or("a step with no point")?),
        BandEnd::Boundary { section_end, .. } => pos(builder, *section_end),
    };
    let u = normal.any_orthonormal_vector();
    let w = normal.cross(u);
    let two = |p: DVec3| {
        let p = p - normal * (p - origin).dot(normal);
        DVec2::new((p - origin).dot(u), (p - origin).dot(w))
    };
    // Per edge: a point on it, its direction, and its normal into the face (towards the
    // runs of its corners in the band).
    let mut lines = Vec::with_capacity(edges.len());
    for (k, &edge) in edges.iter().enumerate() {
        let e = &b.edges[edge as usize];
        let (p, q) = (two(e.start), two(e.end));
        let dir = (q - p).normalize_or_zero();
        if dir == DVec2::ZERO {
            return Err(format!("edge {edge}: its ends coincide in the face"));
        }
        let mut runs: Vec<DVec2> = Vec::new();
        if k > 0 {
            runs.extend(inside[k - 1].out.iter().map(|&v| two(pos(builder, v))));
        }
        if let Some(c) = inside.get(k) {
            runs.extend(c.inp.iter().map(|&v| two(pos(builder, v))));
        }
        if let (0, BandEnd::Step(a)) = (k, &start) {
            runs.extend(a.out.iter().map(|&v| two(pos(builder, v))));
        }
        if let (true, BandEnd::Step(z)) = (k + 1 == edges.len(), &end) {
            runs.extend(z.inp.iter().map(|&v| two(pos(builder, v))));
        }
        let mid = runs.iter().copied().sum::<DVec2>() / runs.len().max(1) as f64;
        let mut m = DVec2::new(-dir.y, dir.x);
        if (mid - p).dot(m) < 0.0 {
            m = -m;
        }
        lines.push((p, dir, m));
    }
    let width = |x: DVec2, (p, _, m): (DVec2, DVec2, DVec2)| (x - p).dot(m);
    // One width: a step's distance from its edge where the band has one (the band meets
    // the field there), and at least what the corners' runs inside it take up of the face
    // by T (each run point lies within the band of one of its corner's two edges).
    let at_step = |end: &BandEnd, line| match end {
        BandEnd::Step(v) => v.step.last().map(|&x| width(two(pos(builder, x)), line)),
        BandEnd::Boundary { .. } => None,
    };
    let steps = [
        at_step(&start, lines[0]),
        at_step(&end, lines[lines.len() - 1]),
    ];
    // Where the lines parallel to edges k and k + 1 at width `at` meet (the inner line's
    // vertex at corner k + 1 of the band).
    let turn = |k: usize, at: f64| -> Result<DVec2, String> {
        let (p0, d0, m0) = lines[k];
        let (p1, d1, m1) = lines[k + 1];
        let den = d0.perp_dot(d1);
        if den.abs() <= crate::tolerance::SUB_TOLERANCE {
            return Err(format!(
                "corner {}: its edges in the face are parallel: the band cannot turn there",
                inside[k].corner
            ));
        }
        let r = (p1 + m1 * at) - (p0 + m0 * at);
        Ok(p0 + m0 * at + d0 * (r.perp_dot(d1) / den))
    };
    let mut wide = steps.iter().flatten().copied().fold(0.0, f64::max);
    for (k, c) in inside.iter().enumerate() {
        let run: Vec<DVec2> = c.inp.iter().map(|&v| two(pos(builder, v))).collect();
        for &x in &run {
            let taken = width(x, lines[k]).min(width(x, lines[k + 1]));
            wide = wide.max(taken + builder.t);
        }
        // The vertex runs out from the corner's top along the bisector as the width grows;
        // it must clear the corner's run (the corner's pieces lie between the top and the
        // run), by T: where that ray leaves the run, in units of width.
        let (top, unit) = (turn(k, 0.0)?, turn(k, 1.0)? - turn(k, 0.0)?);
        for seg in run.windows(2) {
            let (p, q) = (seg[0], seg[1]);
            let den = unit.perp_dot(q - p);
            if den.abs() <= crate::tolerance::SUB_TOLERANCE {
                continue;
            }
            let t = (p - top).perp_dot(q - p) / den;
            let along = (p - top).perp_dot(unit) / den;
            if t > 0.0 && (0.0..=1.0).contains(&along) {
                wide = wide.max(t + builder.t / unit.length().max(1.0));
            }
        }
    }
    // The inner line's vertices at the corners inside the band.
    let mut inner = Vec::with_capacity(inside.len());
    for k in 1..edges.len() {
        let x = turn(k - 1, wide)?;
        let at = origin + u * x.x + w * x.y;
        let id = builder.mesh.positions.len() as u32;
        builder.mesh.positions.push(at);
        builder.mesh.positions.push(at + lift);
        inner.push((id, id + 1));
    }
    // The cuts at the boundary ends: the inner line's end segment carried along its edge.
    let cut = |builder: &mut Builder, end: &BandEnd, through: u32| match *end {
        BandEnd::Boundary {
            edge,
            corner,
            plane,
            ..
        } => cut_at_boundary(builder, b, edge, corner, through, lift, plane).map(Some),
        BandEnd::Step(_) => Ok(None),
    };
    let first = inner.first().map(|p| p.0);
    let last = inner.last().map(|p| p.0);
    let (Some(first), Some(last)) = (first, last) else {
        return Err("a band to the open boundary with no corner inside it: not built".into());
    };
    let start_cut = cut(builder, &start, first)?;
    let end_cut = cut(builder, &end, last)?;
    // The band: its start, the runs of the corners inside it, its end, the inner line back.
    let mut band = match &start {
        BandEnd::Step(a) => a.out.clone(),
        BandEnd::Boundary { section_end, .. } => vec![*section_end],
    };
    for c in inside {
        band.extend(c.inp.iter());
    }
    match &end {
        BandEnd::Step(z) => band.extend(z.inp.iter()),
        BandEnd::Boundary { section_end, .. } => band.push(*section_end),
    }
    if let Some((xh, _)) = end_cut {
        band.push(xh);
    }
    band.extend(inner.iter().rev().map(|&(xh, _)| xh));
    if let Some((yh, _)) = start_cut {
        band.push(yh);
    }
    pieces.push(band);
    // The step strips: each between two sides normal to the face, from the field up to
    // the band at the start of a segment of the inner line and back down at its end.
    let first = match (&start, start_cut) {
        (BandEnd::Step(a), _) => a.step.clone(),
        (_, Some((yh, ym))) => vec![ym, yh],
        _ => Vec::new(),
    };
    let last = match (&end, end_cut) {
        (BandEnd::Step(z), _) => z.step.clone(),
        (_, Some((xh, xm))) => vec![xh, xm],
        _ => Vec::new(),
    };
    pieces.extend(strips_along(&first, &inner, &last));
    let mut field = Vec::new();
    if let Some((_, ym)) = start_cut {
        field.push(ym);
    }
    field.extend(inner.iter().map(|&(_, xm)| xm));
    if let Some((_, xm)) = end_cut {
        field.push(xm);
    }
    Ok(field)
}
