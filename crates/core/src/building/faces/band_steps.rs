//! A chain of bands that steps between two heights, neither of them the field's: a
//! corner inside a chain whose two edges' free ends lie at two heights other than the
//! field's (docs/ALGORITHM.md §13, "A face between several heights", "A chain through
//! several heights"). Seen where an edge took a layer other than its neighbours' (the
//! plain layer thinned on a façade step, beside a plinth and a wall corner): no one height
//! is then free of steps between two others.
//!
//! The chain A → C₁ … Cₖ → B is cut at each such corner C into bands of one height each.
//! The two bands meet at C's step, the join's segment normal to the face from the one
//! band's height to the other's on the corner's ring: it is the inner line's vertex at C
//! (each band's inner line runs straight to it), and its copy at the field's height is the
//! field's. The step strips along the inner line join each band to the field as before;
//! at C each strip's side lists every one of the three heights it spans, so the two
//! strips and the corner's step share each segment of the line normal to the face there.

use super::{Leg, Visit};
use crate::building::builder::Builder;

/// The pieces of a chain whose corners inside it step between two heights (`stepped`):
/// `inner` the inner line's vertex pairs (at the chain's first height, at the field's
/// `main`) at the chain's corners inside it, in order; `out_a`, `in_b` the runs at A and
/// B. Pushes the bands and the step strips to `pieces`; returns the field's vertices at
/// the chain's corners inside it, in order.
#[allow(clippy::too_many_arguments)]
pub(super) fn chain_through_heights(
    builder: &mut Builder,
    chain: &[&Leg],
    start: &Visit,
    end: &Visit,
    inner: &[(u32, u32)],
    (out_a, in_b): (Vec<u32>, Vec<u32>),
    main: f64,
    same: &dyn Fn(f64, f64) -> bool,
    pieces: &mut Vec<Vec<u32>>,
) -> Result<Vec<u32>, String> {
    let m = chain.len();
    if inner.len() + 1 != m {
        return Err("a band through several heights beside a reflex corner's joints: not built (not implemented yet)".into());
    }
    let h_first = chain[0].visit.h_out;
    let (Some(&s0), Some(&s1)) = (start.step.first(), start.step.last()) else {
        return Err(format!(
            "corner {}: a step of the join has no point",
            start.corner
        ));
    };
    // Along the face's normal per unit of height, from A's step (field → band).
    let pos = |id: u32| builder.mesh.positions[id as usize];
    let unit = (pos(s0) - pos(s1)) / (main - h_first);
    // The heights of the inner line's vertex k (at corner k + 1): before it (leg k) and
    // after it (leg k + 1).
    let before = |k: usize| chain[k].visit.h_out;
    let after = |k: usize| chain[k + 1].visit.h_out;
    let mut line = InnerLine {
        unit,
        made: Vec::with_capacity(m - 1),
    };
    for (k, &(at_first, at_main)) in inner.iter().enumerate() {
        let c = &chain[k + 1].visit;
        if same(before(k), after(k)) {
            line.made.push(vec![(h_first, at_first), (main, at_main)]);
            continue;
        }
        // A corner inside the chain that steps: the vertex is its step.
        let (Some(&first), true) = (c.step.first(), c.step.len() >= 2 && !c.single) else {
            return Err(format!(
                "corner {}: its edges' free ends lie at {:.4} m and {:.4} m with no step between them: not built",
                c.corner, c.h_in, c.h_out
            ));
        };
        let p0 = pos(first);
        let height = |id: u32| c.h_in + (pos(id) - p0).dot(unit) / unit.length_squared();
        line.made
            .push(c.step.iter().map(|&id| (height(id), id)).collect());
    }
    for k in 0..m - 1 {
        for h in [main, before(k), after(k)] {
            line.at(builder, k, h, same);
        }
    }
    // The bands: legs s..=e of one height, cut at the corners inside that step.
    let mut cuts: Vec<usize> = (1..m)
        .filter(|&k| !same(before(k - 1), after(k - 1)))
        .collect();
    cuts.push(m);
    let mut s = 0;
    for &next in &cuts {
        let h = chain[s].visit.h_out;
        let mut band = if s == 0 {
            out_a.clone()
        } else {
            chain[s].visit.out.clone()
        };
        band.extend(chain[s].mitres.iter());
        for l in &chain[s + 1..next] {
            band.extend(l.visit.inp.iter());
        }
        if next == m {
            band.extend(in_b.iter());
        } else {
            band.extend(chain[next].visit.inp.iter());
        }
        // The inner line back, at this band's height: vertices next − 1 … s − 1 (vertex k
        // is at corner k + 1; those at A and B are their steps' band points, in the runs).
        let last = next.min(m - 1);
        for k in (s.max(1)..=last).rev() {
            band.push(line.at(builder, k - 1, h, same));
        }
        pieces.push(band);
        s = next;
    }
    // The step strips along the inner line, from A's step to B's, each between the field
    // and the band of its leg.
    for (k, leg) in chain.iter().enumerate() {
        let h = leg.visit.h_out;
        let mut strip = if k == 0 {
            start.step.clone()
        } else {
            line.column(builder, k - 1, main, h, same)
        };
        if k + 1 == m {
            strip.extend(end.step.iter());
        } else {
            strip.extend(line.column(builder, k, h, main, same));
        }
        pieces.push(strip);
    }
    Ok((0..m - 1)
        .map(|k| line.at(builder, k, main, same))
        .collect())
}

/// The inner line's vertices at the chain's corners inside it, each at the heights it is
/// needed at: a corner that steps gives its step's points, another corner the pair
/// `band_inner_line` made; any other height is made on demand along the face's normal.
struct InnerLine {
    unit: glam::DVec3,
    /// Per vertex: (height, vertex id) on its line normal to the face.
    made: Vec<Vec<(f64, u32)>>,
}

impl InnerLine {
    /// Vertex k at height h.
    fn at(
        &mut self,
        builder: &mut Builder,
        k: usize,
        h: f64,
        same: &dyn Fn(f64, f64) -> bool,
    ) -> u32 {
        if let Some(&(_, id)) = self.made[k].iter().find(|(x, _)| same(*x, h)) {
            return id;
        }
        let (h0, first) = self.made[k][0];
        let p = builder.mesh.positions[first as usize] + self.unit * (h - h0);
        let id = builder.mesh.positions.len() as u32;
        builder.mesh.positions.push(p);
        self.made[k].push((h, id));
        id
    }

    /// Vertex k's side from height `from` to `to` (both made), through every point made on
    /// its line between them, so the pieces meeting there share each segment of it.
    fn column(
        &mut self,
        builder: &mut Builder,
        k: usize,
        from: f64,
        to: f64,
        same: &dyn Fn(f64, f64) -> bool,
    ) -> Vec<u32> {
        self.at(builder, k, from, same);
        self.at(builder, k, to, same);
        let (lo, hi) = (from.min(to), from.max(to));
        let mut on: Vec<(f64, u32)> = self.made[k]
            .iter()
            .copied()
            .filter(|&(h, _)| (h >= lo || same(h, lo)) && (h <= hi || same(h, hi)))
            .collect();
        if to > from {
            on.sort_by(|a, b| a.0.total_cmp(&b.0));
        } else {
            on.sort_by(|a, b| b.0.total_cmp(&a.0));
        }
        on.into_iter().map(|(_, id)| id).collect()
    }
}
