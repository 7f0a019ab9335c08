//! One CityJSON surface (an outer ring and any inner rings) into triangles of the soup.
//! Without holes: the OBJ reader's ear clipping, so a surface triangulates as the same
//! polygon would from an OBJ. With holes: the constrained Delaunay triangulation of the
//! region (`solution::triangulate_region`), which keeps them; when the rings cross or
//! touch, the outer ring alone, and a note says the holes were filled.

use glam::DVec3;

/// What became of a surface's rings.
pub(crate) struct RingOutcome {
    /// Inner rings kept as holes.
    pub holes: u32,
    /// For a person: what was dropped or forced.
    pub note: Option<String>,
}

/// Consecutive repeats and a repeated closing vertex removed.
fn clean(ring: &[u32]) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::with_capacity(ring.len());
    for &v in ring {
        if out.last() != Some(&v) {
            out.push(v);
        }
    }
    while out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    out
}

fn newell(positions: &[DVec3], ring: &[u32]) -> DVec3 {
    let mut n = DVec3::ZERO;
    for k in 0..ring.len() {
        let (a, b) = (
            positions[ring[k] as usize],
            positions[ring[(k + 1) % ring.len()] as usize],
        );
        n += DVec3::new(
            (a.y - b.y) * (a.z + b.z),
            (a.z - b.z) * (a.x + b.x),
            (a.x - b.x) * (a.y + b.y),
        );
    }
    n
}

/// Triangulate the surface `rings` (indices into `positions`, the outer ring first) into
/// `out`, with the outer ring's winding.
pub(crate) fn triangulate_surface(
    positions: &[DVec3],
    rings: &[Vec<u32>],
    out: &mut Vec<[u32; 3]>,
) -> RingOutcome {
    let Some(outer) = rings.first().map(|r| clean(r)) else {
        return RingOutcome {
            holes: 0,
            note: Some("no ring: skipped".into()),
        };
    };
    if outer.len() < 3 {
        return RingOutcome {
            holes: 0,
            note: Some(format!(
                "outer ring of {} distinct vertices: skipped",
                outer.len()
            )),
        };
    }
    let mut notes = Vec::new();
    let mut inner: Vec<Vec<u32>> = Vec::new();
    for (k, r) in rings.iter().enumerate().skip(1) {
        let r = clean(r);
        if r.len() < 3 {
            notes.push(format!(
                "inner ring {k} of {} distinct vertices dropped",
                r.len()
            ));
        } else {
            inner.push(r);
        }
    }
    let mut holes = 0;
    let mut done = false;
    if !inner.is_empty() {
        let normal = newell(positions, &outer);
        let loops: Vec<Vec<usize>> = std::iter::once(&outer)
            .chain(&inner)
            .map(|r| r.iter().map(|&v| v as usize).collect())
            .collect();
        match crate::solution::triangulate_region(positions, normal, &loops) {
            Ok(tris) => {
                out.extend(tris.iter().map(|t| t.map(|v| v as u32)));
                holes = inner.len() as u32;
                done = true;
            }
            Err(reason) => notes.push(format!("its {} inner rings could not be kept ({reason}): triangulated as its outer ring, the holes filled", inner.len())),
        }
    }
    if !done && !crate::io::obj::triangulate(positions, &outer, out) {
        notes.push("degenerate or self-intersecting: triangulated as well as possible".into());
    }
    RingOutcome {
        holes,
        note: if notes.is_empty() {
            None
        } else {
            Some(notes.join("; "))
        },
    }
}
