//! Edge sweeps (thesis Abstract, Fig. 1.1 d: "ruled surfaces between
//! neighbouring corner manifolds"): each edge's detail swept between the boundary loops
//! of its two corner solutions as planar strips. A curved edge (several straight pieces,
//! §9.1 Fig. 9.5) is swept piece by piece, the section mitred at every intermediate
//! vertex, i.e. carried into the plane that bisects the two pieces there; every strip
//! joins two sections whose points differ by one translation along its piece, so it stays
//! planar (docs/ALGORITHM.md, "The building", step 5).

use crate::geom::DetMath;
use glam::DVec3;

use super::boundary::End;
use super::builder::{range, At, Builder, PieceRole, Ring};
use super::corners::SolvedCorner;
use crate::skeleton::extract::{BuildingEdge, BuildingSkeleton};

/// A corner's section of an edge: vertex ids, which are key points, the face it starts in.
type Chain = (Vec<u32>, Vec<bool>, Option<u32>);

/// One cross-section of an edge sweep: its vertices and, per unit, where its strips part.
struct Section {
    ids: Vec<u32>,
    cuts: Vec<usize>,
}

impl Section {
    /// The vertices of strip u's side on this section.
    fn side(&self, u: usize) -> &[u32] {
        &self.ids[self.cuts[u]..=self.cuts[u + 1]]
    }
}

pub(super) fn edge_sweep(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    rings: &[Option<Ring>],
    ei: u32,
    at: &At,
) -> Result<(), String> {
    let e = &b.edges[ei as usize];
    let (ca, cb) = match e.corners {
        [Some(ca), Some(cb)] => (ca, cb),
        [Some(c), None] | [None, Some(c)] => {
            return open_sweep(builder, b, corners, rings, ei, c, at)
        }
        [None, None] => {
            return Err(
                "neither end of the edge is a corner: not swept (not implemented yet)".into(),
            )
        }
    };
    let (Some(ka), Some(kb)) = (at(ca), at(cb)) else {
        return Err("a corner of the edge was not solved: not swept".into());
    };
    let (Some(ra), Some(rb)) = (&rings[ka], &rings[kb]) else {
        return Err("a corner's boundary is unknown: not swept".into());
    };
    let chain = |c: &SolvedCorner, r: &Ring| chain_of(c, r, ei);
    let (va, key_a, from_a) = chain(&corners[ka], ra)?;
    let (mut vb, mut key_b, from_b) = chain(&corners[kb], rb)?;
    if from_a != from_b {
        vb.reverse();
        key_b.reverse();
    }
    let dir_of = |c: &SolvedCorner| dir_of(c, ei);
    let (dir_a, dir_b) = (dir_of(&corners[ka]), dir_of(&corners[kb]));
    let tol = builder.tol;
    let positions = &builder.mesh.positions;
    let ua = units(&va, &key_a, positions, dir_a, tol);
    let ub = units(&vb, &key_b, positions, dir_b, tol);
    if ua.len() != ub.len() {
        return Err(format!(
            "the detail's sections at its corners differ ({} points at corner {ca}, {} at corner {cb}): the corners' joins changed it; not swept (not implemented yet)",
            ua.len(),
            ub.len()
        ));
    }
    let m = ua.len();
    if m == 0 {
        return Err("the section has no point: nothing to sweep".into());
    }
    let (cuts_a, seams_a) = cuts(
        &va,
        &ua,
        positions,
        corners[ka].solved.composition.skeleton.top,
        dir_a,
    );
    let (cuts_b, seams_b) = cuts(
        &vb,
        &ub,
        positions,
        corners[kb].solved.composition.skeleton.top,
        dir_b,
    );
    for seam in seams_a.into_iter().chain(seams_b) {
        builder.seams.insert(seam[0], seam);
    }
    let mut sections = vec![Section {
        ids: va.clone(),
        cuts: cuts_a,
    }];
    // A curved edge: the section carried through every intermediate vertex's mitre plane,
    // one new vertex per unit (a seam's points, on one line along the piece, meet there).
    let planes = mitre_planes(e, dir_a, -dir_b)?;
    let mut carried: Vec<DVec3> = ua
        .iter()
        .map(|&(first, _)| builder.mesh.positions[va[first] as usize])
        .collect();
    let mut dir = dir_a;
    for (k, (point, normal)) in planes.iter().enumerate() {
        let along = dir.dot(*normal);
        if along.abs() <= crate::tolerance::EPS_LEN {
            return Err(format!(
                "piece {k} runs inside the mitre plane at its end: not swept"
            ));
        }
        let start = builder.mesh.positions.len() as u32;
        for p in carried.iter_mut() {
            let t = (*point - *p).dot(*normal) / along;
            if t <= tol {
                return Err(format!("the section reaches beyond the edge's vertex {} (piece {k} is {:.4} m long): not swept", k + 1, e.pieces[k].length));
            }
            *p += dir * t;
            builder.mesh.positions.push(*p);
        }
        sections.push(Section {
            ids: (start..start + m as u32).collect(),
            cuts: (0..m).collect(),
        });
        dir = piece_dir(e, k + 1, planes.len(), dir_a, -dir_b);
    }
    if let Some((point, normal)) = planes.last() {
        if ub.iter().any(|&(first, _)| {
            (builder.mesh.positions[vb[first] as usize] - *point).dot(*normal) <= tol
        }) {
            return Err(format!("corner {cb}'s section reaches beyond the edge's last vertex (its last piece is {:.4} m long): not swept", e.pieces[planes.len()].length));
        }
    }
    sections.push(Section {
        ids: vb.clone(),
        cuts: cuts_b,
    });
    // The face each end unit belongs to: unit 0 starts in the face before the edge at A.
    let face_first = from_a;
    let face_last = e.faces.iter().copied().find(|f| Some(*f) != from_a);
    if sections.len() > 2 {
        for (unit, face) in [(0, face_first), (m - 1, face_last)] {
            if let Some(f) = face {
                let ids = sections[1..sections.len() - 1]
                    .iter()
                    .map(|s| s.ids[unit])
                    .collect();
                builder.mitres.insert((ei, f), ids);
            }
        }
    }
    strips(builder, &sections, m, ei)
}

/// The sweep's planar polygons, one per detail segment and piece: section k's side forward,
/// section k+1's reversed. All of one edge turn the same way: the first that meets a
/// corner boundary decides.
fn strips(builder: &mut Builder, sections: &[Section], m: usize, ei: u32) -> Result<(), String> {
    let mut strips = Vec::new();
    for pair in sections.windows(2) {
        for u in 0..m - 1 {
            let mut ids: Vec<u32> = pair[0].side(u).to_vec();
            ids.extend(pair[1].side(u).iter().rev());
            strips.push(ids);
        }
    }
    let reverse = strips
        .iter()
        .find_map(|s| builder.reversal(s))
        .unwrap_or(false);
    for ids in strips {
        builder.polygon_as(ids, PieceRole::EdgeSweep { edge: ei }, reverse)?;
    }
    Ok(())
}

/// A corner's section of edge `ei`: from the edge's own free end in the face before (that
/// face's right piece) to its own free end in the face after (that face's left piece) — a
/// step between two edges' free ends belongs to the face (`faces`), not to either edge's
/// sweep.
fn chain_of(c: &SolvedCorner, r: &Ring, ei: u32) -> Result<Chain, String> {
    let n = c.edges.len();
    let i = c
        .edges
        .iter()
        .position(|&x| x == ei)
        .ok_or("the corner does not list the edge")?;
    let before = (i + n - 1) % n;
    let (Some(rb), Some(ra)) = (r.runs[before], r.runs[i]) else {
        return Err(format!("corner {}: a face has no plain part", c.corner));
    };
    let pos = range(r.ids.len(), rb.right.1, ra.left.0);
    Ok((
        pos.iter().map(|&k| r.ids[k]).collect(),
        pos.iter().map(|&k| r.is_key[k]).collect(),
        c.faces[before],
    ))
}

/// Each corner's seam runs along its own skeleton edge (the fitted direction, which
/// differs from the chord of the building edge by the fit's residual), away from it.
fn dir_of(c: &SolvedCorner, ei: u32) -> DVec3 {
    let i = c.edges.iter().position(|&x| x == ei).unwrap_or(0);
    c.solved
        .composition
        .skeleton
        .edges
        .get(i)
        .copied()
        .unwrap_or(DVec3::ZERO)
}

/// An edge with one corner, ending at the model's open boundary (a wall shared with a
/// neighbour left out): its detail swept from the corner's section to the boundary's
/// plane (`Builder::open`), where it is cut — every unit's point carried along the
/// corner's own edge direction onto the plane, one strip per detail segment between the
/// two sections (each joins a section and its translate: planar). The cut section stays
/// the mesh's boundary. Its end units' points on the plane are kept per (edge, face) for
/// the faces' loops (`Builder::open_ends`).
fn open_sweep(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    rings: &[Option<Ring>],
    ei: u32,
    ca: u32,
    at: &At,
) -> Result<(), String> {
    let e = &b.edges[ei as usize];
    let end = (ei, if e.corners[0] == Some(ca) { 1 } else { 0 });
    let (point, normal) = builder
        .open
        .get(&end)
        .cloned()
        .unwrap_or_else(|| Err("its open end lies on no open boundary: not swept".into()))?;
    let ka = at(ca).ok_or("its corner was not solved: not swept")?;
    let ra = rings[ka]
        .as_ref()
        .ok_or("its corner's boundary is unknown: not swept")?;
    let c = &corners[ka];
    let (va, key_a, from_a) = chain_of(c, ra, ei)?;
    let dir = dir_of(c, ei);
    let tol = builder.tol;
    let positions = &builder.mesh.positions;
    let ua = units(&va, &key_a, positions, dir, tol);
    let m = ua.len();
    if m == 0 {
        return Err("the section has no point: nothing to sweep".into());
    }
    let (cuts_a, seams_a) = cuts(&va, &ua, positions, c.solved.composition.skeleton.top, dir);
    let along = dir.dot(normal);
    if along.abs() <= crate::tolerance::EPS_LEN {
        return Err("the edge runs in the open boundary's plane: not swept".into());
    }
    let starts: Vec<DVec3> = ua
        .iter()
        .map(|&(first, _)| builder.mesh.positions[va[first] as usize])
        .collect();
    // A curved edge (§9.1 Fig. 9.5): the section carried from the corner through each
    // vertex's mitre plane, piece by piece, as between two corners (`edge_sweep`), then
    // along its last piece to the boundary's plane.
    let (starts, dir, mid) =
        carry_through_mitres(builder, e, e.corners[0] == Some(ca), starts, dir, m)?;
    builder.open_dirs.insert(ei, dir);
    let along = dir.dot(normal);
    if along.abs() <= crate::tolerance::EPS_LEN {
        return Err("the edge runs in the open boundary's plane: not swept".into());
    }
    let ts: Vec<f64> = starts
        .iter()
        .map(|p| (point - *p).dot(normal) / along)
        .collect();
    // A corner solved at the d it needs next to the open boundary (its segment plane past
    // the open end): the sweep runs on to a parallel plane beyond the section, by the
    // section's own extent, and the stitch cuts it, the corner's pieces and the faces by
    // the boundary's plane (`clip`; docs/ALGORITHM.md, "Corners past the open end"). The
    // faces' loops follow the sweep's end there.
    // A section swept to the boundary's plane lands where a cut square to the edge would,
    // give or take what the plane's slant takes over the section's width: the slant of
    // each point, (plane's distance) − (square cut's distance), stays within the section's
    // extent and the edge's length unless the plane meets the edge at a glancing angle
    // (read through the open ends, it then hardly bounds this edge) — its cut would carry
    // the sweep along the plane far past the model instead of closing the edge there.
    let slant = starts
        .iter()
        .zip(&ts)
        .map(|(p, t)| (t - (point - *p).dot(dir)).abs())
        .fold(0.0, f64::max);
    let extent = starts
        .iter()
        .flat_map(|p| starts.iter().map(move |q| p.distance(*q)))
        .fold(0.0, f64::max);
    if slant > e.length + extent {
        return Err(format!(
            "the open boundary's plane meets the edge at {:.1}° (a glancing cut, {slant:.3} m along the edge past a square one): not swept (not implemented yet)",
            90.0 - along.abs().clamp(0.0, 1.0).dacos().to_degrees()
        ));
    }
    let past = ts.iter().copied().fold(f64::INFINITY, f64::min);
    let ts = if past <= tol {
        let shift = extent.max((-past).max(0.0)) + (-past).max(0.0);
        let moved = point + dir * shift;
        builder.open.insert(end, Ok((moved, normal)));
        // (moved − p)·n / (dir·n) = t + shift: every unit now lies before the plane.
        ts.iter().map(|t| t + shift).collect::<Vec<_>>()
    } else {
        ts
    };
    let mut carried = Vec::with_capacity(m);
    for (p, t) in starts.iter().zip(&ts) {
        if *t <= tol {
            return Err(format!(
                "corner {ca}'s section reaches {:.4} m past the open boundary: not swept",
                -t
            ));
        }
        carried.push(*p + dir * *t);
    }
    for seam in seams_a {
        builder.seams.insert(seam[0], seam);
    }
    let start = builder.mesh.positions.len() as u32;
    builder.mesh.positions.extend(carried);
    let face_last = e.faces.iter().copied().find(|f| Some(*f) != from_a);
    // The mitre points of the end units, from the corner outward, for the faces' loops.
    for (unit, face) in [(0, from_a), (m - 1, face_last)] {
        if let (Some(f), false) = (face, mid.is_empty()) {
            builder
                .mitres
                .insert((ei, f), mid.iter().map(|s| s.ids[unit]).collect());
        }
    }
    let mut sections = vec![Section {
        ids: va,
        cuts: cuts_a,
    }];
    sections.extend(mid);
    sections.push(Section {
        ids: (start..start + m as u32).collect(),
        cuts: (0..m).collect(),
    });
    for (unit, face) in [(0, from_a), (m - 1, face_last)] {
        if let Some(f) = face {
            builder.open_ends.insert((end, f), start + unit as u32);
        }
    }
    tee_point(builder, b, end)?;
    strips(builder, &sections, m, ei)
}

/// The section of an edge with no corner (`free_sweep`): its points (the detail's
/// proper points placed at the edge), the line's direction, the two faces (axis 1's
/// first), the free ends' heights in them, and the detail's proper points in 2d with the
/// frame (u1, the axis-1 face's normal) that places them.
pub(super) struct FreeSection {
    pub(super) starts: Vec<DVec3>,
    pub(super) t: DVec3,
    pub(super) faces: [u32; 2],
    pub(super) heights: [f64; 2],
    proper: Vec<glam::DVec2>,
    u1: DVec3,
    na: DVec3,
}

pub(super) fn free_section(
    b: &BuildingSkeleton,
    ei: u32,
    assign: Option<&super::config::EdgeAssign>,
    params: &crate::config::Params,
) -> Result<FreeSection, String> {
    let e = &b.edges[ei as usize];
    let a = assign.ok_or("no assignment for the edge: not swept")?;
    let source = a.detail.as_ref().ok_or_else(|| {
        format!(
            "the edge has no detail ({}): not swept",
            a.reason.as_deref().unwrap_or("none assigned")
        )
    })?;
    let face_a = a.axis1_face;
    let Some(&face_b) = e.faces.iter().find(|&&f| f != face_a) else {
        return Err("the detail's axis-1 face is not a face of the edge: not swept".into());
    };
    let plane = |f: u32| {
        let face = &b.faces[f as usize];
        let len = face.normal.length();
        (face.normal / len, face.offset / len)
    };
    let ((na, oa), (nb, ob)) = (plane(face_a), plane(face_b));
    let (t, na, nb, origin) = if let [first, _, ..] = &e.pieces[..] {
        // A curved edge (§9.1 Fig. 9.5): the section is placed square to its first piece,
        // on that piece's line, in the frame of its faces' normals taken square to it
        // (a curved edge lies on a curved or warped face, whose fitted plane the piece
        // need not lie in); `free_sweep` carries it through the mitres.
        let t = if first.axis.dot(e.end - e.start) < 0.0 {
            -first.axis
        } else {
            first.axis
        };
        let square = |n: DVec3| (n - t * n.dot(t)).normalize_or_zero();
        let (na, nb) = (square(na), square(nb));
        if na == DVec3::ZERO
            || nb == DVec3::ZERO
            || na.cross(nb).length() <= crate::tolerance::EPS_ANGLE
        {
            return Err("its faces do not meet across its first piece: not swept".into());
        }
        (t, na, nb, first.pivot)
    } else {
        let mut t = na.cross(nb).normalize_or_zero();
        if t == DVec3::ZERO {
            return Err("its two faces are parallel: not swept".into());
        }
        if t.dot(e.end - e.start) < 0.0 {
            t = -t;
        }
        // The point of the planes' line nearest to the edge's middle.
        let mid = 0.5 * (e.start + e.end);
        let c = na.dot(nb);
        let (ra, rb) = (oa - na.dot(mid), ob - nb.dot(mid));
        let den = 1.0 - c * c;
        (
            t,
            na,
            nb,
            mid + na * ((ra - c * rb) / den) + nb * ((rb - c * ra) / den),
        )
    };
    // Into each face from the edge: away from the other face's outside at a convex edge,
    // towards it at a re-entrant one.
    let into = |n: DVec3, other: DVec3| {
        let u = t.cross(n).normalize();
        if (u.dot(other) < 0.0) == e.convex {
            u
        } else {
            -u
        }
    };
    let (u1, u2) = (into(na, nb), into(nb, na));
    let theta = (-u2.dot(na)).datan2(u2.dot(u1)).to_degrees();
    let theta = if theta < 0.0 { theta + 360.0 } else { theta };
    let detail = match source {
        crate::config::DetailSource::Library(r) => crate::detail::library_detail(r),
        crate::config::DetailSource::Embedded(v) => {
            crate::detail::detail_from_json_value(v, &format!("edge {ei}"))
        }
    }
    .map_err(|x| format!("its detail: {x}: not swept"))?;
    let buildability = crate::detail::Buildability {
        t: params.t,
        alpha_deg: params.alpha_deg,
    };
    let instance = crate::detail::instance(&detail, theta, &buildability)
        .map_err(|x| format!("its detail at θ = {theta:.2}°: {x}: not swept"))?;
    let contour = &instance
        .contours
        .first()
        .ok_or("its detail has no contour: not swept")?
        .points;
    let k = contour.len();
    if k < 3 {
        return Err("its detail has no point besides its free ends: not swept".into());
    }
    let place = |p: glam::DVec2| origin + u1 * p.x + na * p.y;
    let proper = &contour[1..k - 1];
    let heights = [
        (place(contour[0]) - origin).dot(na),
        (place(contour[k - 1]) - origin).dot(nb),
    ];
    let starts: Vec<DVec3> = proper.iter().map(|p| place(*p)).collect();
    Ok(FreeSection {
        starts,
        t,
        faces: [face_a, face_b],
        heights,
        proper: proper.to_vec(),
        u1,
        na,
    })
}

/// An edge with no corner at either end (an eave or a ridge running from one
/// neighbour's missing wall to the other's; docs/ALGORITHM.md, "Real buildings", "Open
/// boundaries"): nothing was solved along it, so its section is its detail's θ-instance
/// itself, placed in the plane normal to the line where its two faces' planes meet —
/// axis 1 in the assignment's `axis1_face` (x → u1 into that face, y → its outward
/// normal, the detail frame of §2), without the free ends' outer points, as a corner's
/// section is (`chain_of`). Every point is carried along that line to the open
/// boundary's plane at each end; one planar strip per detail segment between the two
/// cut sections (a section and its translate), turned to the envelope's outside (the
/// contour runs from axis 1's free end to axis 2's with the outside on its right). The
/// free ends' heights in the two faces are kept for the face interiors
/// (`Builder::free_heights`), the cut sections' end points per (end, face)
/// (`Builder::open_ends`).
pub(super) fn free_sweep(
    builder: &mut Builder,
    b: &BuildingSkeleton,
    ei: u32,
    assign: Option<&super::config::EdgeAssign>,
    params: &crate::config::Params,
) -> Result<(), String> {
    let e = &b.edges[ei as usize];
    let FreeSection {
        starts,
        t,
        faces: [face_a, face_b],
        heights,
        proper,
        u1,
        na,
    } = free_section(b, ei, assign, params)?;
    let extent = starts
        .iter()
        .flat_map(|p| starts.iter().map(move |q| p.distance(*q)))
        .fold(0.0, f64::max);
    let tol = builder.tol;
    let m = proper.len();
    // A curved edge: the section carried from its first piece through every mitre plane
    // (as between two corners), the cut at end 1 along the last piece.
    let (last, last_dir, mid) = carry_through_mitres(builder, e, true, starts.clone(), t, m)?;
    let mut sections = Vec::new();
    for (end, at) in [(0u8, e.start), (1u8, e.end)] {
        let (point, normal) =
            builder.open.get(&(ei, end)).cloned().unwrap_or_else(|| {
                Err("its open end lies on no open boundary: not swept".into())
            })?;
        let (starts, t) = if end == 0 {
            (&starts, t)
        } else {
            (&last, last_dir)
        };
        let along = t.dot(normal);
        if along.abs() <= crate::tolerance::EPS_LEN {
            return Err("the edge runs in the open boundary's plane: not swept".into());
        }
        let cut: Vec<DVec3> = starts
            .iter()
            .map(|q| *q + t * ((point - *q).dot(normal) / along))
            .collect();
        // As for an edge with one corner: a plane meeting the edge at a glancing angle
        // carries the cut along itself, far from where the edge ends.
        let slant = cut
            .iter()
            .map(|q| (*q - at).dot(t).abs())
            .fold(0.0, f64::max);
        if slant > e.length + extent {
            return Err(format!(
                "the open boundary's plane meets the edge at {:.1}° (a glancing cut, {slant:.3} m along the edge from its end): not swept (not implemented yet)",
                90.0 - along.abs().clamp(0.0, 1.0).dacos().to_degrees()
            ));
        }
        sections.push(cut);
    }
    // Each cut lies before the next section along its piece (the first mitre's, or the
    // other cut's on a straight edge).
    let pos = |v: u32| builder.mesh.positions[v as usize];
    let after_first: Vec<DVec3> = match mid.first() {
        Some(s) => s.ids.iter().map(|&v| pos(v)).collect(),
        None => sections[1].clone(),
    };
    let before_last: Vec<DVec3> = match mid.last() {
        Some(s) => s.ids.iter().map(|&v| pos(v)).collect(),
        None => sections[0].clone(),
    };
    let crosses = |a: &[DVec3], b: &[DVec3], dir: DVec3| {
        a.iter().zip(b).any(|(p, q)| (*q - *p).dot(dir) <= tol)
    };
    if crosses(&sections[0], &after_first, t) || crosses(&before_last, &sections[1], last_dir) {
        return Err(if mid.is_empty() {
            "the open boundary's planes at its two ends cross inside its section: not swept".into()
        } else {
            "the open boundary's plane at an end crosses the section at the edge's vertex next to it: not swept".into()
        });
    }
    let start = builder.mesh.positions.len() as u32;
    for s in &sections {
        builder.mesh.positions.extend(s.iter().copied());
    }
    let (first, second) = (start, start + m as u32);
    if !mid.is_empty() {
        for (unit, face) in [(0, face_a), (m - 1, face_b)] {
            builder
                .mitres
                .insert((ei, face), mid.iter().map(|s| s.ids[unit]).collect());
        }
    }
    for (end, base) in [(0u8, first), (1u8, second)] {
        builder.open_ends.insert(((ei, end), face_a), base);
        builder
            .open_ends
            .insert(((ei, end), face_b), base + m as u32 - 1);
        if m >= 2 {
            builder.free_inner.insert(((ei, end), face_a), base + 1);
            builder
                .free_inner
                .insert(((ei, end), face_b), base + m as u32 - 2);
        }
    }
    builder.free_heights.insert((ei, face_a), heights[0]);
    builder.free_heights.insert((ei, face_b), heights[1]);
    tee_point(builder, b, (ei, 0))?;
    tee_point(builder, b, (ei, 1))?;
    // The sections from end 0 to end 1 (the mitres' between), one strip per detail
    // segment and piece; each joins a section and its translate along one piece.
    let mut chain: Vec<Vec<u32>> = vec![(first..first + m as u32).collect()];
    chain.extend(mid.into_iter().map(|s| s.ids));
    chain.push((second..second + m as u32).collect());
    for pair in chain.windows(2) {
        for j in 0..m - 1 {
            let ids = vec![pair[0][j], pair[0][j + 1], pair[1][j + 1], pair[1][j]];
            let d = proper[j + 1] - proper[j];
            let outside = u1 * d.y - na * d.x;
            let pts: Vec<DVec3> = ids
                .iter()
                .map(|&v| builder.mesh.positions[v as usize])
                .collect();
            let reverse = super::builder::newell(&pts).dot(outside) < 0.0;
            builder.polygon_as(ids, PieceRole::EdgeSweep { edge: ei }, reverse)?;
        }
    }
    Ok(())
}

/// Where the going face's offset plane through `through`, the stopping face's plane and
/// the cut's plane meet at a "T" end (`tee_point`).
pub(super) fn tee_corner(
    b: &BuildingSkeleton,
    end: End,
    (stops, goes_on): (u32, u32),
    (point, cut): (DVec3, DVec3),
    through: DVec3,
) -> Result<DVec3, String> {
    let n_on = b.faces[goes_on as usize].normal.normalize_or_zero();
    let (n_stop, at) = stop_plane(b, end, stops);
    let (d1, d2, d3) = (n_on.dot(through), n_stop.dot(at), cut.dot(point));
    let det = n_on.dot(n_stop.cross(cut));
    if det.abs() <= crate::tolerance::EPS_ANGLE {
        return Err("at its open end one face stops and the other goes on, and their planes and the cut's meet in no point: not swept".into());
    }
    Ok((n_stop.cross(cut) * d1 + cut.cross(n_on) * d2 + n_on.cross(n_stop) * d3) / det)
}

/// The stopping face's plane at a "T" end: its unit normal and the edge's end as that
/// plane has it (moved onto the face's plane along its normal). The open end is the
/// model's vertex, within the face's unevenness of its plane, not on it; the tee point
/// and the wedge cut of the stitch both read the face's plane itself, so that the
/// field's corner there lies on the plane that cuts beside it (read through the vertex,
/// the two disagreed by 1.5·10⁻⁵ m on a Rotterdam party wall, and the cut left slivers).
pub(super) fn stop_plane(b: &BuildingSkeleton, end: End, stops: u32) -> (DVec3, DVec3) {
    let e = &b.edges[end.0 as usize];
    let at = if end.1 == 0 { e.start } else { e.end };
    let face = &b.faces[stops as usize];
    let len = face.normal.length();
    if len <= crate::tolerance::NEAR_ZERO || !face.planar {
        return (face.normal.normalize_or_zero(), at);
    }
    let n = face.normal / len;
    (n, at - n * (n.dot(at) - face.offset / len))
}

/// At a "T" end (`OpenBoundary::tees`: one face of the edge stops, the other goes on
/// past the end along the edge's line) the face that goes on is not cut with the
/// detail: its layer runs on beside the cut up to the missing part of the face that
/// stops, which continues that face's plane. The corner of its loop there is where its
/// offset plane (through its section point), the stopping face's plane and the cut's
/// plane meet (`Builder::tee_points`).
fn tee_point(builder: &mut Builder, b: &BuildingSkeleton, end: End) -> Result<(), String> {
    let Some(&(stops, goes_on)) = builder.boundary.tees.get(&end) else {
        return Ok(());
    };
    let Some(&section) = builder.open_ends.get(&(end, goes_on)) else {
        return Ok(());
    };
    let Some(Ok((point, cut))) = builder.open.get(&end).cloned() else {
        return Ok(());
    };
    let s = builder.mesh.positions[section as usize];
    let x = tee_corner(b, end, (stops, goes_on), (point, cut), s)?;
    let id = builder.mesh.positions.len() as u32;
    builder.mesh.positions.push(x);
    builder.tee_points.insert((end, goes_on), id);
    Ok(())
}

/// Where an edge's section ends in one of its faces (before any cut: the section is
/// carried along the edge, so its distance from the edge does not depend on where it is
/// cut): at its corner's ring for an edge with a corner, from its detail for one with
/// none.
#[allow(clippy::too_many_arguments)]
pub(super) fn section_end(
    builder: &Builder,
    b: &BuildingSkeleton,
    corners: &[SolvedCorner],
    rings: &[Option<Ring>],
    at: &At,
    assign: &[super::config::EdgeAssign],
    params: &crate::config::Params,
    ei: u32,
    face: u32,
) -> Option<DVec3> {
    let e = &b.edges[ei as usize];
    match e.corners {
        [None, None] => {
            let s = free_section(b, ei, assign.get(ei as usize), params).ok()?;
            if s.faces[0] == face {
                s.starts.first().copied()
            } else {
                s.starts.last().copied()
            }
        }
        [Some(c), _] | [None, Some(c)] => {
            let k = at(c)?;
            let ring = rings[k].as_ref()?;
            let (ids, _, from) = chain_of(&corners[k], ring, ei).ok()?;
            let v = if from == Some(face) {
                ids.first()
            } else {
                ids.last()
            }?;
            Some(builder.mesh.positions[*v as usize])
        }
    }
}

/// The section of an edge with one corner carried through the mitre planes of its
/// curved edge (nothing for a straight one): every unit's point moved along its piece
/// onto each vertex's mitre plane (through the vertex where the two pieces meet, normal
/// to the bisector of their directions, oriented away from the corner), one new section
/// per vertex. Returns the points and the direction of the last piece, and the sections.
fn carry_through_mitres(
    builder: &mut Builder,
    e: &BuildingEdge,
    from_start: bool,
    starts: Vec<DVec3>,
    dir: DVec3,
    m: usize,
) -> Result<(Vec<DVec3>, DVec3, Vec<Section>), String> {
    let n = e.pieces.len();
    if n < 2 {
        return Ok((starts, dir, Vec::new()));
    }
    // The vertices between consecutive pieces, in the edge's own order.
    let mut vertices: Vec<DVec3> = (1..n)
        .map(|k| {
            let (p, q) = (&e.pieces[k - 1], &e.pieces[k]);
            meet(p.pivot, p.axis, q.pivot, q.axis).unwrap_or(
                0.5 * (p.pivot + p.axis * (0.5 * p.length) + q.pivot - q.axis * (0.5 * q.length)),
            )
        })
        .collect();
    let mut axes: Vec<DVec3> = e.pieces.iter().map(|p| p.axis).collect();
    if !from_start {
        vertices.reverse();
        axes.reverse();
        for a in &mut axes {
            *a = -*a;
        }
    }
    let tol = builder.tol;
    let mut points = starts;
    let mut d = dir;
    let mut sections = Vec::new();
    for (k, vertex) in vertices.iter().enumerate() {
        let next = axes[k + 1];
        let normal = (d + next).normalize_or_zero();
        let along = d.dot(normal);
        if normal == DVec3::ZERO || along.abs() <= crate::tolerance::EPS_LEN {
            return Err(format!(
                "the edge turns back on itself at its vertex {}: not swept",
                k + 1
            ));
        }
        let start = builder.mesh.positions.len() as u32;
        for p in points.iter_mut() {
            let t = (*vertex - *p).dot(normal) / along;
            if t <= tol {
                return Err(format!(
                    "the section reaches beyond the edge's vertex {} from its corner: not swept",
                    k + 1
                ));
            }
            *p += d * t;
            builder.mesh.positions.push(*p);
        }
        sections.push(Section {
            ids: (start..start + m as u32).collect(),
            cuts: (0..m).collect(),
        });
        d = next;
    }
    Ok((points, d, sections))
}

/// The direction of piece k of a curved edge with `inner` intermediate vertices, oriented
/// from corner A to corner B: the corners' own edge directions at both ends.
fn piece_dir(e: &BuildingEdge, k: usize, inner: usize, first: DVec3, last: DVec3) -> DVec3 {
    if k == 0 {
        first
    } else if k == inner {
        last
    } else {
        e.pieces[k].axis
    }
}

/// The mitre plane (point, unit normal) at every intermediate vertex of a curved edge:
/// through the vertex where two consecutive pieces meet, normal to the bisector of their
/// directions. Empty for a straight edge.
fn mitre_planes(
    e: &BuildingEdge,
    first: DVec3,
    last: DVec3,
) -> Result<Vec<(DVec3, DVec3)>, String> {
    let inner = e.pieces.len().saturating_sub(1);
    let mut out = Vec::with_capacity(inner);
    for k in 1..=inner {
        let (p, q) = (&e.pieces[k - 1], &e.pieces[k]);
        let vertex = meet(p.pivot, p.axis, q.pivot, q.axis).unwrap_or(
            0.5 * (p.pivot + p.axis * (0.5 * p.length) + q.pivot - q.axis * (0.5 * q.length)),
        );
        let bisector = (piece_dir(e, k - 1, inner, first, last)
            + piece_dir(e, k, inner, first, last))
        .normalize_or_zero();
        if bisector == DVec3::ZERO {
            return Err(format!(
                "the edge turns back on itself at its vertex {k}: not swept"
            ));
        }
        out.push((vertex, bisector));
    }
    Ok(out)
}

/// The point where two lines (nearly) meet: the midpoint of their closest points; None
/// when they are parallel.
fn meet(p: DVec3, u: DVec3, q: DVec3, v: DVec3) -> Option<DVec3> {
    let w = p - q;
    let (a, b, c, d, e) = (u.dot(u), u.dot(v), v.dot(v), u.dot(w), v.dot(w));
    let den = a * c - b * b;
    if den <= crate::tolerance::NEAR_ZERO * a * c {
        return None;
    }
    let s = (b * e - c * d) / den;
    let t = (a * e - b * d) / den;
    Some(0.5 * (p + u * s + q + v * t))
}

/// Where the strips of one corner's section part (chain indices, one per unit): strip u
/// runs from cut u to cut u+1. A seam (the two faces' sections of one detail point, on a
/// line along the edge) goes with the piece whose edge on that line is the longer one —
/// the piece on the side of the seam end farther from the other corner — so that the
/// shorter edge, shared by both pieces, lies inside it and the pieces on that line are
/// conforming (decided at each corner alone: the faces' angles differ). Between two
/// strips that is the strip before or after; at the first and the last unit it may be
/// the face interior beyond: then the seam's points are returned (run end first,
/// outward) for the face's loop to pass through (`Builder::seams`).
fn cuts(
    chain: &[u32],
    units: &[(usize, usize)],
    positions: &[DVec3],
    top: DVec3,
    dir: DVec3,
) -> (Vec<usize>, Vec<Vec<u32>>) {
    let m = units.len();
    let along = |k: usize| (positions[chain[k] as usize] - top).dot(dir);
    let mut seams = Vec::new();
    let cuts = (0..m)
        .map(|k| {
            let (first, last) = units[k];
            // The end of the seam farther from the other corner, i.e. nearer this one.
            let first_outer = along(first) < along(last);
            if k == 0 && k + 1 == m {
                // One unit: the two faces meet at the seam; the one with the longer edge takes it.
                if first != last {
                    seams.push(if first_outer {
                        chain[first..=last].to_vec()
                    } else {
                        chain[first..=last].iter().rev().copied().collect()
                    });
                }
                first
            } else if k == 0 {
                // The face before is the piece before the seam.
                if first_outer {
                    seams.push(chain[first..=last].to_vec());
                    last
                } else {
                    first
                }
            } else if k + 1 == m {
                if first_outer {
                    last
                } else {
                    seams.push(chain[first..=last].iter().rev().copied().collect());
                    first
                }
            } else if first_outer {
                last
            } else {
                first
            }
        })
        .collect();
    (cuts, seams)
}

/// The key points of a corner's section of an edge grouped into units: consecutive key
/// points on one line parallel to the edge (a seam segment, §6.2: the two faces' joint
/// points) are one unit. Each unit is (first, last) index into the chain.
fn units(
    chain: &[u32],
    key: &[bool],
    positions: &[DVec3],
    dir: DVec3,
    tol: f64,
) -> Vec<(usize, usize)> {
    // On one line along the edge: off it by less than 10⁻⁶ of the distance, or by rounding
    // (a noisy corner's micro-seam, 10⁻⁷ m long, is off by 10⁻¹² m).
    let on_line = |a: usize, b: usize| {
        let d = positions[chain[a] as usize] - positions[chain[b] as usize];
        d.cross(dir).length()
            <= (crate::tolerance::LOOSE_RELATIVE * d.length())
                .max(crate::tolerance::SUB_TOLERANCE * tol)
    };
    let near = |a: usize, b: usize| {
        positions[chain[a] as usize].distance(positions[chain[b] as usize]) <= 100.0 * tol
    };
    let mut out: Vec<(usize, usize)> = Vec::new();
    // A ring vertex that is no key point but lies on a key point's line next to it (a
    // slightly irregular corner's micro-step along the edge, 10⁻⁷ m) belongs to its unit,
    // as a seam does: else the two corners' sections part their strips on either side of it.
    let mut pending: Option<usize> = None;
    for k in 0..chain.len() {
        if key[k] {
            match out.last_mut() {
                Some(last) if on_line(k, last.1) => last.1 = k,
                _ => {
                    let start = pending
                        .filter(|&j| j + 1 == k && on_line(j, k) && near(j, k))
                        .unwrap_or(k);
                    out.push((start, k));
                }
            }
            pending = None;
        } else {
            match out.last_mut() {
                Some(last)
                    if last.1 + 1 == k && key[last.1] && on_line(k, last.1) && near(k, last.1) =>
                {
                    last.1 = k
                }
                _ => pending = Some(k),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_lines_meet_at_their_common_point() {
        let p = meet(
            DVec3::new(0.0, 0.0, 1.0),
            DVec3::Z,
            DVec3::new(1.0, 0.0, 2.0),
            DVec3::X,
        )
        .unwrap();
        assert!((p - DVec3::new(0.0, 0.0, 2.0)).length() < 1e-12, "{p}");
        assert!(meet(DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::X).is_none());
    }
}
