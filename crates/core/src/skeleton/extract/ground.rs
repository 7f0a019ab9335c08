//! A missing ground closed (our extension of §9.1): many LOD1/LOD2 city models have no
//! ground surface — the walls stop at an open loop at the model's lowest level. That loop
//! is the building's footprint, so it is closed by a floor polygon through its vertices
//! (ear clipping in the level plane), counted in `RepairStats::grounds_closed`; the new
//! face is then a floor like any other (the default assignment gives its edges the
//! plinth). Only a loop lying wholly at the lowest level (within the weld tolerance) is
//! closed: any other open boundary (a wall shared with a neighbour left out) stays the
//! model's boundary (docs/ALGORITHM.md, "Real buildings", "Open boundaries").

use std::collections::BTreeMap;

use glam::DVec3;

use super::weld::Welded;

/// Close every open loop at the lowest level; returns how many were closed.
pub fn close_ground(mesh: &mut Welded, tol: f64) -> usize {
    let mut uses: BTreeMap<(u32, u32), u32> = BTreeMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *uses.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut next: BTreeMap<u32, Vec<u32>> = BTreeMap::new();
    for (&(a, b), &n) in &uses {
        if n == 1 {
            next.entry(a).or_default().push(b);
            next.entry(b).or_default().push(a);
        }
    }
    // Only a boundary where every vertex has two open edges is followed as loops.
    if next.is_empty() || next.values().any(|v| v.len() != 2) {
        return 0;
    }
    let lowest = mesh
        .positions
        .iter()
        .map(|p| p.z)
        .fold(f64::INFINITY, f64::min);
    let mut seen: BTreeMap<u32, bool> = BTreeMap::new();
    let mut closed = 0;
    let starts: Vec<u32> = next.keys().copied().collect();
    for start in starts {
        if seen.contains_key(&start) {
            continue;
        }
        let mut ring = vec![start];
        seen.insert(start, true);
        let (mut prev, mut at) = (start, next[&start][0]);
        while at != start {
            if seen.insert(at, true).is_some() {
                ring.clear(); // not a simple loop
                break;
            }
            ring.push(at);
            let n = &next[&at];
            let step = if n[0] == prev { n[1] } else { n[0] };
            (prev, at) = (at, step);
        }
        if ring.len() < 3 {
            continue;
        }
        let pts: Vec<DVec3> = ring.iter().map(|&v| mesh.positions[v as usize]).collect();
        if pts.iter().any(|p| (p.z - lowest).abs() > tol) {
            continue;
        }
        // The loop's own turning (seen from above) decides the normal the ear clipping
        // wants; the orientation step turns the new face outward with the rest.
        let area2: f64 = (0..pts.len())
            .map(|k| {
                let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
                a.x * b.y - b.x * a.y
            })
            .sum();
        let normal = if area2 >= 0.0 { DVec3::Z } else { -DVec3::Z };
        let Ok(tris) = crate::geom::triangulate::triangulate_polygon(&pts, normal, tol) else {
            continue;
        };
        if tris.len() != ring.len() - 2 {
            continue;
        }
        for [a, b, c] in tris {
            mesh.triangles.push([ring[a], ring[b], ring[c]]);
            // No soup polygon: the ground is the extraction's.
            mesh.source.push(u32::MAX);
        }
        closed += 1;
    }
    closed
}
