//! The `close` operation of the step model (docs/ALGORITHM.md, "How a step moves the
//! geometry"), the elimination of features that reach length zero, the merging of collinear
//! neighbours and the cancelling of antiparallel overlapping neighbours, and the swept pieces
//! of a step.

use glam::DVec2;

use super::{FacePoint, PieceKind, SweptPiece};
use crate::feature::analysis::{
    close_vertices_at, eps, joints_intersection, left_joint_side, right_joint_side, Cut,
};
use crate::feature::FeatureCollection;
use crate::geom::{cross2, EPS_ANGLE};
use crate::skeleton::FaceFrame;

/// The result of closing one face by δa.
pub struct Closed {
    /// The collection after the step (zero-length features eliminated, not yet merged).
    pub after: FeatureCollection,
    /// One piece per feature present before the step.
    pub pieces: Vec<SweptPiece>,
    /// Ids of the features eliminated by reaching length zero.
    pub eliminated: Vec<u32>,
}

/// Close `c` at `cut` by `delta_a` (§7.3, §8.1): every vertex moves with its group, a
/// sliding vertex to the intersection of its features' shifted lines; `s` decreases by
/// `δa / (2 sin(λ/2))`.
pub fn close(c: &FeatureCollection, frame: &FaceFrame, cut: Cut, delta_a: f64) -> Option<Closed> {
    close_at(c, frame, &[(cut, delta_a)])
}

/// Close at several cuts at once (parent–child, §8.2).
pub fn close_at(c: &FeatureCollection, frame: &FaceFrame, cuts: &[(Cut, f64)]) -> Option<Closed> {
    let mut moved = close_vertices_at(c, cuts)?;
    let delta_a: f64 = cuts.iter().map(|x| x.1).sum();
    let s_after = c.s - frame.delta_s(delta_a);
    let e = eps(c);
    let m = c.features.len();
    let (first_via, last_via) = clip_to_joints(c, frame, s_after, &mut moved);
    let pieces = (0..m)
        .map(|k| {
            let mut ring = vec![
                FacePoint {
                    s: c.s,
                    p: c.vertices[k],
                },
                FacePoint {
                    s: c.s,
                    p: c.vertices[k + 1],
                },
                FacePoint {
                    s: s_after,
                    p: moved[k + 1],
                },
                FacePoint {
                    s: s_after,
                    p: moved[k],
                },
            ];
            // a joint vertex that passed the joints' intersection point went through it
            if k + 1 == m {
                if let Some(via) = last_via {
                    ring.insert(2, via);
                }
            }
            if k == 0 {
                if let Some(via) = first_via {
                    ring.push(via);
                }
            }
            SweptPiece {
                kind: PieceKind::FeatureSweep,
                face: c.face,
                feature: Some(c.features[k].id),
                owner_edge: Some(c.features[k].owner_edge),
                polygon: drop_coincident(frame, &ring, e),
            }
        })
        .collect();
    let mut after = c.clone();
    after.s = s_after;
    after.vertices = moved;
    let eliminated = eliminate_points(&mut after);
    Some(Closed {
        after,
        pieces,
        eliminated,
    })
}

/// Beyond base line length zero (Figs. 7.9–7.12) the joint lines cross at the joints'
/// intersection point M, which rises as the face contracts; the collection lives between
/// the joints, above M. A joint vertex moves along its own joint line (its seam); once M
/// has passed its height it would lie outside the *other* joint (in 3d: across that edge's
/// bisector plane, inside the neighbour face, whose strips it would overlap). So the end
/// feature is clipped by the other joint line: its end becomes the crossing with that line
/// and from then on slides along it (in 3d along the other bisector plane, which the
/// neighbour's end feature meets from its side). Returns, per end, the point M where the
/// vertex met the other joint during this step (its track bends there: the swept piece gets
/// that corner). An end whose neighbouring vertex is outside too is left unclipped (the
/// checks refuse it: `check::judge`, Overflow).
fn clip_to_joints(
    c: &FeatureCollection,
    frame: &FaceFrame,
    s_after: f64,
    moved: &mut [DVec2],
) -> (Option<FacePoint>, Option<FacePoint>) {
    let m = c.features.len();
    if s_after >= 0.0 || m < 2 {
        return (None, None);
    }
    let e = eps(c);
    let ha = frame.half_angle;
    let mut after = c.clone();
    after.s = s_after;
    after.vertices = moved.to_vec();
    // where a vertex of height h met the joints' intersection point (it lies on M's track)
    let via = |h: f64| -> Option<FacePoint> {
        let (s, p) = joints_meet_at_height(c, frame, h)?;
        (s < c.s && s > s_after).then_some(FacePoint { s, p })
    };
    let crossing = |side: &dyn Fn(DVec2) -> f64, inner: DVec2, end: DVec2| -> DVec2 {
        let (a, b) = (side(inner), side(end));
        inner + (end - inner) * (a / (a - b))
    };
    let mut last_via = None;
    let lside = |p: DVec2| left_joint_side(&after, ha, p);
    if lside(moved[m]) > e && lside(moved[m - 1]) < -e {
        moved[m] = crossing(&lside, moved[m - 1], moved[m]);
        if left_joint_side(c, ha, c.vertices[m]) < -e {
            last_via = via(c.vertices[m].y);
        }
    }
    let mut first_via = None;
    let rside = |p: DVec2| -right_joint_side(&after, ha, p);
    if rside(moved[0]) > e && rside(moved[1]) < -e {
        moved[0] = crossing(&rside, moved[1], moved[0]);
        if right_joint_side(c, ha, c.vertices[0]) > e {
            first_via = via(c.vertices[0].y);
        }
    }
    (first_via, last_via)
}

/// The `s` at which the joints' intersection point M of `c`'s face has height `h`, and M
/// there (M scales with s: both joint lines pass through (∓s·sin(λ/2), 0)); `None` when
/// the joints are parallel or never reach that height.
pub fn joints_meet_at_height(
    c: &FeatureCollection,
    frame: &FaceFrame,
    h: f64,
) -> Option<(f64, DVec2)> {
    let mut unit = c.clone();
    unit.s = 1.0;
    let m1 = joints_intersection(&unit, frame.half_angle)?;
    if m1.y.abs() < crate::tolerance::ROUNDING {
        return None;
    }
    let s = h / m1.y;
    Some((s, m1 * s))
}

/// Drop consecutive points that coincide in 3d (a triangle when a feature collapses).
pub fn drop_coincident(frame: &FaceFrame, ring: &[FacePoint], e: f64) -> Vec<FacePoint> {
    let mut out: Vec<FacePoint> = Vec::with_capacity(ring.len());
    for p in ring {
        let q = frame.point(p.s, p.p);
        if out
            .last()
            .is_none_or(|l| (frame.point(l.s, l.p) - q).length() > e)
        {
            out.push(*p);
        }
    }
    while out.len() > 1 {
        let (f, l) = (out[0], out[out.len() - 1]);
        if (frame.point(f.s, f.p) - frame.point(l.s, l.p)).length() <= e {
            out.pop();
        } else {
            break;
        }
    }
    out
}

/// Remove every feature whose end points coincide; its neighbours are joined. A joint
/// vertex keeps its place (it stays on its joint); two inner vertices meet at their middle.
pub fn eliminate_points(c: &mut FeatureCollection) -> Vec<u32> {
    let e = eps(c);
    let mut removed = Vec::new();
    let mut k = 0;
    while k < c.features.len() {
        if (c.vertices[k + 1] - c.vertices[k]).length() <= e {
            let m = c.features.len();
            let keep = if m == 1 {
                (c.vertices[0] + c.vertices[1]) * 0.5
            } else if k == 0 {
                c.vertices[0]
            } else if k + 1 == m {
                c.vertices[m]
            } else {
                (c.vertices[k] + c.vertices[k + 1]) * 0.5
            };
            removed.push(c.features[k].id);
            c.features.remove(k);
            c.vertices.remove(k + 1);
            c.vertices[k] = keep;
        } else {
            k += 1;
        }
    }
    removed
}

/// One pass of merging collinear neighbours and cancelling antiparallel overlapping
/// neighbours (the Merge procedure). Returns the ids removed; empty when nothing changed.
pub fn merge_neighbours(c: &mut FeatureCollection) -> Vec<u32> {
    let e = eps(c);
    let mut removed = Vec::new();
    let mut j = 1;
    while j < c.vertices.len().saturating_sub(1) {
        let a = c.vertices[j] - c.vertices[j - 1];
        let b = c.vertices[j + 1] - c.vertices[j];
        let (la, lb) = (a.length(), b.length());
        let parallel = cross2(a, b).abs() <= EPS_ANGLE * la * lb;
        // an active generated feature (`a`, §6.3) is contracted next: it is not merged away
        let active = c.features[j - 1].descriptor.active || c.features[j].descriptor.active;
        if !parallel || la <= e || lb <= e || (active && a.dot(b) > 0.0) {
            j += 1;
            continue;
        }
        if a.dot(b) > 0.0 {
            // collinear, same direction: one feature; the joint-adjacent or left one stays
            let keep_right = c.features[j].descriptor.joint_continuity
                && !c.features[j - 1].descriptor.joint_continuity;
            let (stay, gone) = if keep_right { (j, j - 1) } else { (j - 1, j) };
            let jc = c.features[j - 1].descriptor.joint_continuity
                || c.features[j].descriptor.joint_continuity;
            c.features[stay].descriptor.joint_continuity = jc;
            removed.push(c.features[gone].id);
            c.features.remove(gone);
            c.vertices.remove(j);
        } else {
            // antiparallel and overlapping: the shorter is eliminated, the longer shortened
            if (la - lb).abs() <= e {
                removed.push(c.features[j - 1].id);
                removed.push(c.features[j].id);
                let last = j + 1 == c.vertices.len() - 1;
                let keep = if last {
                    c.vertices[j + 1]
                } else {
                    c.vertices[j - 1]
                };
                c.features.drain(j - 1..=j);
                c.vertices.drain(j..=j + 1);
                c.vertices[j - 1] = keep;
            } else if la > lb {
                removed.push(c.features[j].id);
                c.features.remove(j);
                c.vertices.remove(j);
            } else {
                removed.push(c.features[j - 1].id);
                c.features.remove(j - 1);
                c.vertices.remove(j);
            }
            j = j.saturating_sub(1).max(1);
        }
    }
    removed
}

/// The hole closing procedure (§8.1, Fig. 8.3, §9.3.1): feature `nid` (just brought down
/// to T) has a contraction chord — the horizontal line from its upper end `U` towards its
/// lower end's side, up to the first feature that reaches `U`'s height again. The chord
/// becomes a new generated feature `g` (score 0, contracted next); the features it spans are
/// eliminated and the one it ends on is clipped at the chord's end `Q`. The polygon between
/// the chord and the eliminated features (in the polyline's order, from the left) is the
/// hole-closing piece, flat in the segment plane at the current `s`.
pub fn hole_close(
    c: &FeatureCollection,
    frame: &FaceFrame,
    nid: u32,
    g_id: u32,
) -> Result<(FeatureCollection, SweptPiece), String> {
    let n = c
        .features
        .iter()
        .position(|f| f.id == nid)
        .ok_or(format!("feature {nid} vanished before hole closing"))?;
    let m = c.features.len();
    let e = eps(c);
    let (a, b) = (c.vertices[n], c.vertices[n + 1]);
    if (a.y - b.y).abs() <= e {
        return Err(format!("feature {nid} is horizontal: it has no chord"));
    }
    let walk_right = a.y > b.y; // lower end on the right: the chord runs to the right
    let y = a.y.max(b.y);
    let mut out = c.clone();
    let g_owner = c.features[n].owner_edge;
    let (ring, q, g_index);
    if walk_right {
        let mut i = n + 1;
        loop {
            if i >= m {
                return Err(format!(
                    "feature {nid}: its chord meets only the right joint"
                ));
            }
            if c.vertices[i + 1].y >= y - e {
                break;
            }
            i += 1;
        }
        let (p0, p1) = (c.vertices[i], c.vertices[i + 1]);
        q = p0 + (p1 - p0) * ((y - p0.y) / (p1.y - p0.y));
        let mut r: Vec<DVec2> = c.vertices[n..=i].to_vec();
        r.push(q);
        ring = r;
        // vertices n+1..=i → Q; features n..i−1 → g
        out.vertices.splice(n + 1..=i, [q]);
        out.features.splice(n..i, [c.features[n].clone()]);
        g_index = n;
    } else {
        let mut i = n as isize - 1;
        loop {
            if i < 0 {
                return Err(format!(
                    "feature {nid}: its chord meets only the left joint"
                ));
            }
            if c.vertices[i as usize].y >= y - e {
                break;
            }
            i -= 1;
        }
        let i = i as usize;
        let (p0, p1) = (c.vertices[i + 1], c.vertices[i]);
        q = p0 + (p1 - p0) * ((y - p0.y) / (p1.y - p0.y));
        let mut r = vec![q];
        r.extend_from_slice(&c.vertices[i + 1..=n + 1]);
        ring = r;
        // vertices i+1..=n → Q; features i+1..=n → g
        out.vertices.splice(i + 1..=n, [q]);
        out.features.splice(i + 1..=n, [c.features[n].clone()]);
        g_index = i + 1;
    }
    let gv = out.vertices[g_index + 1] - out.vertices[g_index];
    if gv.x <= e {
        return Err(format!("feature {nid}: its chord would run right to left"));
    }
    let g = &mut out.features[g_index];
    g.id = g_id;
    g.owner_edge = g_owner;
    g.descriptor.generated = true;
    g.descriptor.joint_continuity = false;
    g.descriptor.orientation = crate::feature::FeatureOrientation::Horizontal;
    g.descriptor.fixed_shape = None;
    g.descriptor.parent = None;
    g.descriptor.child = None;
    g.descriptor.active = true;
    g.source = None;
    out.vertices[g_index].y = y;
    out.vertices[g_index + 1].y = y;
    let ring: Vec<FacePoint> = ring.iter().map(|&p| FacePoint { s: c.s, p }).collect();
    let piece = SweptPiece {
        kind: PieceKind::HoleClosing,
        face: c.face,
        feature: Some(g_id),
        owner_edge: None,
        polygon: drop_coincident(frame, &ring, e),
    };
    eliminate_points(&mut out);
    Ok((out, piece))
}

/// Turn a potential vector into a generated feature (§8.2): the horizontal chord from vertex
/// `j` to the line of feature `sid` replaces the polyline between them; `sid` is clipped at
/// the chord's end `Q`. HBP contraction closes the hole this way (`HoleClosing` piece); ILP
/// shape extraction splits off the features within the vector's reach and caps them
/// (`Capping` piece). The piece is the polygon between the chord and the replaced polyline.
pub fn chord_replace(
    c: &FeatureCollection,
    frame: &FaceFrame,
    j: usize,
    sid: u32,
    g_id: u32,
    kind: PieceKind,
) -> Result<(FeatureCollection, SweptPiece), String> {
    let m = c.features.len();
    let si = c
        .features
        .iter()
        .position(|f| f.id == sid)
        .ok_or(format!("feature {sid} vanished"))?;
    if j == 0 || j >= m || si + 1 == j || si == j {
        return Err(format!("vertex {j} and feature {sid} do not span a chord"));
    }
    let e = eps(c);
    let v = c.vertices[j];
    let (a, b) = (c.vertices[si], c.vertices[si + 1]);
    if (a.y - b.y).abs() <= e {
        return Err(format!("feature {sid} is horizontal"));
    }
    let q = a + (b - a) * ((v.y - a.y) / (b.y - a.y));
    let mut out = c.clone();
    let template = c.features[if si > j { j } else { j - 1 }].clone();
    let (ring, g_index): (Vec<DVec2>, usize) = if si > j {
        let mut r: Vec<DVec2> = c.vertices[j..=si].to_vec();
        r.push(q);
        out.vertices.splice(j + 1..=si, [q]);
        out.features.splice(j..si, [template]);
        (r, j)
    } else {
        let mut r = vec![q];
        r.extend_from_slice(&c.vertices[si + 1..=j]);
        out.vertices.splice(si + 1..j, [q]);
        out.features.splice(si + 1..j, [template]);
        (r, si + 1)
    };
    if out.vertices[g_index + 1].x - out.vertices[g_index].x <= e {
        return Err(format!(
            "the chord from vertex {j} to feature {sid} would run right to left"
        ));
    }
    let g = &mut out.features[g_index];
    g.id = g_id;
    g.descriptor = crate::feature::Descriptor {
        orientation: crate::feature::FeatureOrientation::Horizontal,
        joint_continuity: false,
        fixed_shape: None,
        parent: None,
        child: None,
        generated: true,
        active: true,
    };
    g.source = None;
    let ring: Vec<FacePoint> = ring.iter().map(|&p| FacePoint { s: c.s, p }).collect();
    let piece = SweptPiece {
        kind,
        face: c.face,
        feature: Some(g_id),
        owner_edge: None,
        polygon: drop_coincident(frame, &ring, e),
    };
    eliminate_points(&mut out);
    Ok((out, piece))
}
