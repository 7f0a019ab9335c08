//! Triangulation of one planar piece in its own plane: ear clipping that accepts the
//! collinear vertices inserted on seams (they are never ears themselves, but every
//! triangle keeps them as corners, so no T-junction reappears). Deterministic: the ear
//! with the largest smallest angle wins, ties to the lowest position in the polygon.

use crate::geom::DetMath;
use glam::{DVec2, DVec3};

/// Newell's area vector of a closed 3d polygon: twice its area along its normal
/// (counter-clockwise vertices ⇒ the normal seen from where they turn left).
pub fn newell_normal(points: &[DVec3]) -> DVec3 {
    let m = points.len();
    let mut n = DVec3::ZERO;
    for k in 0..m {
        let (a, b) = (points[k], points[(k + 1) % m]);
        n += (a - points[0]).cross(b - points[0]);
    }
    n
}

fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// sin² of the triangle's smallest angle, for choosing well-shaped ears. The smallest
/// angle has the smallest sine (the others lie in [A, π − A]), and sin² = cross² / (|u|²|v|²)
/// needs no trigonometry: the choice is bit-identical natively and in WASM (whose libm
/// may round `atan2` differently).
fn min_angle(a: DVec2, b: DVec2, c: DVec2) -> f64 {
    let sin2 = |p: DVec2, q: DVec2, r: DVec2| {
        let (u, v) = (q - p, r - p);
        let den = u.length_squared() * v.length_squared();
        if den > 0.0 {
            cross2(u, v).dpowi(2) / den
        } else {
            0.0
        }
    };
    sin2(a, b, c).min(sin2(b, c, a)).min(sin2(c, a, b))
}

/// Triangulate a simple polygon (counter-clockwise around `normal`) lying in a plane.
/// Returns local index triples, counter-clockwise around `normal`. `tol` is the length
/// below which a vertex lies on a line. A remainder of collinear vertices (no area) is
/// dropped; a remainder with area that has no ear means the polygon is not simple (error).
pub fn triangulate_polygon(
    points: &[DVec3],
    normal: DVec3,
    tol: f64,
) -> Result<Vec<[usize; 3]>, String> {
    let m = points.len();
    if m < 3 {
        return Ok(Vec::new());
    }
    let n = normal.normalize();
    let u = n.any_orthonormal_vector();
    let v = n.cross(u);
    let p: Vec<DVec2> = points
        .iter()
        .map(|q| DVec2::new(q.dot(u), q.dot(v)))
        .collect();
    let mut ring: Vec<usize> = (0..m).collect();
    let mut out = Vec::with_capacity(m - 2);
    if m == 3 {
        let c = cross2(p[1] - p[0], p[2] - p[1]);
        if c > tol * (p[1] - p[0]).length() {
            out.push([0, 1, 2]);
        }
        return Ok(out);
    }
    while ring.len() > 3 {
        let r = ring.len();
        let mut best: Option<(usize, f64)> = None;
        for k in 0..r {
            let (a, b, c) = (ring[(k + r - 1) % r], ring[k], ring[(k + 1) % r]);
            let (pa, pb, pc) = (p[a], p[b], p[c]);
            // strictly convex: c is farther than tol on the left of the line a→b
            let ab = pb - pa;
            if cross2(ab, pc - pb) <= tol * ab.length()
                || cross2(pc - pb, pa - pc) <= tol * (pc - pb).length()
            {
                continue;
            }
            let blocked = ring.iter().any(|&j| {
                if j == a || j == b || j == c {
                    return false;
                }
                let q = p[j];
                if [pa, pb, pc].iter().any(|&x| (x - q).length() <= tol) {
                    return false;
                }
                let side = |x: DVec2, y: DVec2| {
                    cross2(y - x, q - x) / (y - x).length().max(f64::MIN_POSITIVE)
                };
                side(pa, pb) >= -tol && side(pb, pc) >= -tol && side(pc, pa) >= -tol
            });
            if blocked {
                continue;
            }
            let quality = min_angle(pa, pb, pc);
            if best.is_none_or(|(_, q)| quality > q) {
                best = Some((k, quality));
            }
        }
        let Some((k, _)) = best else { break };
        let r = ring.len();
        out.push([ring[(k + r - 1) % r], ring[k], ring[(k + 1) % r]]);
        ring.remove(k);
    }
    let area: f64 = (0..ring.len())
        .map(|k| cross2(p[ring[k]], p[ring[(k + 1) % ring.len()]]))
        .sum::<f64>()
        * 0.5;
    let extent = ring
        .iter()
        .map(|&j| (p[j] - p[ring[0]]).length())
        .fold(0.0, f64::max);
    if ring.len() == 3 && area > tol * extent {
        out.push([ring[0], ring[1], ring[2]]);
    } else if area.abs() > tol * extent.max(tol) * 2.0 {
        return Err(format!(
            "polygon of {m} vertices is not simple (no ear among {} left)",
            ring.len()
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(points: &[DVec3], tris: &[[usize; 3]]) -> f64 {
        tris.iter()
            .map(|t| {
                (points[t[1]] - points[t[0]])
                    .cross(points[t[2]] - points[t[0]])
                    .z
                    * 0.5
            })
            .sum()
    }

    #[test]
    fn l_shape_is_covered_exactly() {
        // L-shaped hexagon of area 3, counter-clockwise about +z
        let pts: Vec<DVec3> = [(0., 0.), (2., 0.), (2., 1.), (1., 1.), (1., 2.), (0., 2.)]
            .iter()
            .map(|&(x, y)| DVec3::new(x, y, 0.0))
            .collect();
        let t = triangulate_polygon(&pts, DVec3::Z, 1e-9).unwrap();
        assert_eq!(t.len(), 4);
        assert!((area(&pts, &t) - 3.0).abs() < 1e-12);
        assert!(t
            .iter()
            .all(|t| (pts[t[1]] - pts[t[0]]).cross(pts[t[2]] - pts[t[0]]).z > 0.0));
    }

    #[test]
    fn collinear_inserted_vertices_stay_corners() {
        // unit square with two extra points on its bottom edge
        let pts: Vec<DVec3> = [(0., 0.), (0.3, 0.), (0.6, 0.), (1., 0.), (1., 1.), (0., 1.)]
            .iter()
            .map(|&(x, y)| DVec3::new(x, y, 0.0))
            .collect();
        let t = triangulate_polygon(&pts, DVec3::Z, 1e-9).unwrap();
        assert_eq!(t.len(), 4);
        assert!((area(&pts, &t) - 1.0).abs() < 1e-12);
        for k in [1, 2] {
            assert!(t.iter().any(|tri| tri.contains(&k)), "vertex {k} unused");
        }
    }

    #[test]
    fn tilted_plane_and_clockwise_input() {
        let n = DVec3::new(1.0, 1.0, 1.0).normalize();
        let pts = vec![DVec3::X, DVec3::Y, DVec3::Z];
        assert_eq!(triangulate_polygon(&pts, n, 1e-9).unwrap().len(), 1);
        let cw = vec![DVec3::X, DVec3::Z, DVec3::Y];
        assert!(triangulate_polygon(&cw, n, 1e-9).unwrap().is_empty());
    }
}
