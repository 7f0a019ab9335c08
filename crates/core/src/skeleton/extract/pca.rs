//! Principal component analysis of an edge piece (§9.1, Fig. 9.5: "main axis and pivot of
//! each edge chain") and the small 3×3 linear algebra it and the pyramid fit need.

use glam::{DMat3, DVec3};

/// Eigen decomposition of a symmetric 3×3 matrix by cyclic Jacobi rotations.
/// Returns the eigenvalues in descending order and the matching unit eigenvectors
/// (the columns of the returned matrix).
pub fn symmetric_eigen(m: DMat3) -> ([f64; 3], DMat3) {
    let mut a = m.to_cols_array_2d(); // a[col][row]; symmetric, so a[i][j] = a[j][i]
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _sweep in 0..50 {
        let off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        let scale = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if off <= 1e-30 * scale.max(1e-300) {
            break;
        }
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            if a[p][q].abs() < 1e-300 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A ← Jᵀ A J with the rotation J in the (p, q) plane.
            for col in a.iter_mut() {
                let (akp, akq) = (col[p], col[q]);
                col[p] = c * akp - s * akq;
                col[q] = s * akp + c * akq;
            }
            let (cp, cq) = (a[p], a[q]);
            for k in 0..3 {
                a[p][k] = c * cp[k] - s * cq[k];
                a[q][k] = s * cp[k] + c * cq[k];
            }
            for row in v.iter_mut() {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    // v[row][col]: column j is the eigenvector of a[j][j].
    let mut order = [0usize, 1, 2];
    order.sort_by(|&i, &j| a[j][j].total_cmp(&a[i][i]));
    let values = order.map(|i| a[i][i]);
    let vectors = order.map(|j| DVec3::new(v[0][j], v[1][j], v[2][j]).normalize());
    (values, DMat3::from_cols(vectors[0], vectors[1], vectors[2]))
}

/// The line that best fits a polyline, treating it as a uniform density along its length
/// (so that extra vertices from T-junctions or fine tessellation do not bias it).
#[derive(Debug, Clone, Copy)]
pub struct LineFit {
    pub pivot: DVec3,
    /// Unit main axis.
    pub axis: DVec3,
    pub length: f64,
    /// RMS distance of the polyline from the line: the fit's residual, which the unit test
    /// checks; no stage reads it yet.
    #[allow(dead_code)]
    pub rms: f64,
}

pub fn fit_line(points: &[DVec3]) -> Option<LineFit> {
    let mut length = 0.0;
    let mut first = DVec3::ZERO;
    for w in points.windows(2) {
        let l = (w[1] - w[0]).length();
        length += l;
        first += (w[0] + w[1]) * (0.5 * l);
    }
    if length <= 0.0 {
        return None;
    }
    let pivot = first / length;
    let mut second = DMat3::ZERO;
    for w in points.windows(2) {
        let l = (w[1] - w[0]).length();
        let (a, b) = (w[0] - pivot, w[1] - pivot);
        // ∫ over the segment of x xᵀ for a uniform density: l·(aaᵀ + bbᵀ + (abᵀ + baᵀ)/2)/3
        let m = outer(a, a) + outer(b, b) + (outer(a, b) + outer(b, a)) * 0.5;
        second += m * (l / 3.0);
    }
    let (values, vectors) = symmetric_eigen(second * (1.0 / length));
    let axis = vectors.x_axis;
    let rms = (values[1].max(0.0) + values[2].max(0.0)).sqrt();
    Some(LineFit {
        pivot,
        axis,
        length,
        rms,
    })
}

pub fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// The point that minimises the summed squared distances to the lines `(pivot, unit axis)`
/// (§9.1, Fig. 9.6, "the point closest to all edge lines"); `None` when the lines are
/// (nearly) all parallel.
pub fn closest_point_to_lines(lines: &[(DVec3, DVec3)]) -> Option<DVec3> {
    let mut m = DMat3::ZERO;
    let mut rhs = DVec3::ZERO;
    for &(p, a) in lines {
        let proj = DMat3::IDENTITY - outer(a, a);
        m += proj;
        rhs += proj * p;
    }
    let (values, _) = symmetric_eigen(m);
    if values[2] < crate::tolerance::LOOSE_RELATIVE * values[0].max(1e-300) {
        return None;
    }
    let x = m.inverse() * rhs;
    x.is_finite().then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigen_of_a_rotated_diagonal_matrix() {
        let r = DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.7);
        let m = r * DMat3::from_diagonal(DVec3::new(5.0, 2.0, -1.0)) * r.transpose();
        let (values, vectors) = symmetric_eigen(m);
        assert!(
            (values[0] - 5.0).abs() < 1e-12
                && (values[1] - 2.0).abs() < 1e-12
                && (values[2] + 1.0).abs() < 1e-12
        );
        assert!(vectors.x_axis.dot(r.x_axis).abs() > 1.0 - 1e-12);
        assert!(vectors.z_axis.dot(r.z_axis).abs() > 1.0 - 1e-12);
    }

    #[test]
    fn line_fit_ignores_vertex_density() {
        // A straight polyline with many vertices at one end: pivot at the middle of the length.
        let pts = [
            DVec3::ZERO,
            DVec3::X * 0.1,
            DVec3::X * 0.2,
            DVec3::X * 0.3,
            DVec3::X * 4.0,
        ];
        let f = fit_line(&pts).unwrap();
        assert!((f.pivot - DVec3::X * 2.0).length() < 1e-12);
        assert!(f.axis.dot(DVec3::X).abs() > 1.0 - 1e-12);
        assert!(f.rms < 1e-9);
    }

    #[test]
    fn three_axes_meet_at_the_origin() {
        let lines = [
            (DVec3::X * 3.0, DVec3::X),
            (DVec3::Y * -2.0, DVec3::Y),
            (DVec3::new(0.0, 0.0, 5.0), DVec3::Z),
        ];
        let p = closest_point_to_lines(&lines).unwrap();
        assert!(p.length() < 1e-12);
        assert!(closest_point_to_lines(&[(DVec3::ZERO, DVec3::X), (DVec3::Y, DVec3::X)]).is_none());
    }
}
