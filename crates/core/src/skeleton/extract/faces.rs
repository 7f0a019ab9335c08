//! Building faces: the regions of triangles between sharp (or open) edges, with their
//! mean normal and, where the region has one boundary loop, its corners in order.

use crate::geom::DetMath;
use glam::DVec3;

use super::neighbours::Neighbours;
use super::BuildingFace;

pub fn faces(
    nb: &Neighbours,
    corner_of: &dyn Fn(u32) -> Option<u32>,
    planar_angle: f64,
) -> Vec<BuildingFace> {
    let r = nb.region_count;
    let mut normal = vec![DVec3::ZERO; r];
    let mut area = vec![0.0; r];
    for (t, &reg) in nb.region_of.iter().enumerate() {
        normal[reg as usize] += nb.normals[t] * nb.areas[t];
        area[reg as usize] += nb.areas[t];
    }
    let normal: Vec<DVec3> = normal.iter().map(|n| n.normalize_or_zero()).collect();
    let mut planar = vec![true; r];
    let cos_planar = planar_angle.dcos();
    for (t, &reg) in nb.region_of.iter().enumerate() {
        if nb.areas[t] > 0.0 && nb.normals[t].dot(normal[reg as usize]) < cos_planar {
            planar[reg as usize] = false;
        }
    }
    let mut boundary: Vec<Vec<(u32, u32)>> = vec![Vec::new(); r];
    for &(reg, x, y) in &nb.boundary {
        boundary[reg as usize].push((x, y));
    }
    (0..r)
        .map(|reg| BuildingFace {
            normal: normal[reg],
            area: area[reg],
            offset: 0.0, // set by `planes::face_offsets`
            planar: planar[reg],
            unevenness: 0.0, // set from the final planes (`extract`)
            corners: corner_loop(&boundary[reg], corner_of),
            semantic: None,
        })
        .collect()
}

fn corner_loop(
    boundary: &[(u32, u32)],
    corner_of: &dyn Fn(u32) -> Option<u32>,
) -> Option<Vec<u32>> {
    // `boundary` is sorted by start vertex; a vertex that starts two half-edges makes
    // the loop ambiguous.
    if boundary.is_empty() || boundary.windows(2).any(|w| w[0].0 == w[1].0) {
        return None;
    }
    let mut loop_corners = Vec::new();
    let start = boundary[0].0;
    let mut cur = start;
    for _ in 0..boundary.len() {
        if let Some(c) = corner_of(cur) {
            loop_corners.push(c);
        }
        let k = boundary.binary_search_by_key(&cur, |e| e.0).ok()?;
        cur = boundary[k].1;
        if cur == start {
            break;
        }
    }
    // One loop covering every boundary half-edge, through three or more corners.
    let steps_ok = cur == start;
    let mut count = 0;
    let mut v = start;
    loop {
        count += 1;
        let k = boundary.binary_search_by_key(&v, |e| e.0).ok()?;
        v = boundary[k].1;
        if v == start || count > boundary.len() {
            break;
        }
    }
    (steps_ok && count == boundary.len() && loop_corners.len() >= 3).then_some(loop_corners)
}
