//! Fit of a pyramid model with n edges to a corner (§9.1, Fig. 9.7–9.8): the affine map
//! of a regular n-sided pyramid's edge vectors onto the measured ones, its shear (and
//! scale) removed by polar decomposition `A = R·S`, leaves the rotation `R`. When the
//! rotated model matches every measured edge within the snap angle the corner *is* that
//! regular pyramid (a cube corner for n = 3 with right face angles: "we can pick the
//! representation of a cube corner") and its exact directions are used; otherwise the
//! measured directions stand and the residual is reported.

use crate::geom::DetMath;
use glam::{DMat3, DVec3};
use serde::Serialize;

use super::pca::{outer, symmetric_eigen};

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PyramidFit {
    /// Number of edges of the model pyramid.
    pub n: usize,
    /// Half apex angle of the model (angle of each edge to the pyramid's axis), degrees.
    pub half_apex_deg: f64,
    /// Largest angle between a measured edge and the fitted model's edge, degrees;
    /// `None` when no rigid placement of the model exists (its best affine map is
    /// singular or a reflection, e.g. for a strongly re-entrant corner).
    pub residual_deg: Option<f64>,
    /// True when the model was within the snap angle and its directions are used.
    pub regular: bool,
}

/// Rotation part of a 3×3 matrix by polar decomposition (`R = A·(AᵀA)^{-1/2}`);
/// `None` when `A` is singular.
pub fn polar_rotation(a: DMat3) -> Option<DMat3> {
    let (values, v) = symmetric_eigen(a.transpose() * a);
    if values[2] <= 1e-12 * values[0].max(1e-300) {
        return None;
    }
    let inv_sqrt =
        DMat3::from_diagonal(DVec3::new(values[0], values[1], values[2]).map(|x| 1.0 / x.sqrt()));
    let r = a * (v * inv_sqrt * v.transpose());
    // A reflection (det < 0) is not a rigid placement of the model.
    (r.determinant() > 0.0).then_some(r)
}

/// Fit the regular pyramid to the unit `edges` (cyclic order); returns the directions to
/// use and the fit.
pub fn fit_pyramid(edges: &[DVec3], snap_angle: f64) -> (Vec<DVec3>, PyramidFit) {
    let n = edges.len();
    let axis = {
        let s: DVec3 = edges.iter().copied().sum();
        (-s).normalize_or_zero()
    };
    let half_apex = if axis == DVec3::ZERO {
        std::f64::consts::FRAC_PI_2
    } else {
        edges
            .iter()
            .map(|e| crate::geom::angle_between(*e, -axis))
            .sum::<f64>()
            / n as f64
    };
    let measured = PyramidFit {
        n,
        half_apex_deg: half_apex.to_degrees(),
        residual_deg: None,
        regular: false,
    };
    // Model pyramid: apex at the origin, axis +z, edges going down, counter-clockwise
    // seen from above (so e_i × e_{i+1} points outward, as in the skeleton's convention).
    let (s, c) = half_apex.dsin_cos();
    let model: Vec<DVec3> = (0..n)
        .map(|i| {
            let phi = std::f64::consts::TAU * i as f64 / n as f64;
            DVec3::new(s * phi.dcos(), s * phi.dsin(), -c)
        })
        .collect();
    // Least-squares affine map A with A·model_i ≈ edge_i: A = (Σ e mᵀ)(Σ m mᵀ)⁻¹.
    let (mut em, mut mm) = (DMat3::ZERO, DMat3::ZERO);
    for (e, m) in edges.iter().zip(&model) {
        em += outer(*e, *m);
        mm += outer(*m, *m);
    }
    if mm.determinant().abs() < 1e-12 {
        return (edges.to_vec(), measured);
    }
    let Some(r) = polar_rotation(em * mm.inverse()) else {
        return (edges.to_vec(), measured);
    };
    let fitted: Vec<DVec3> = model.iter().map(|m| (r * *m).normalize()).collect();
    let residual = edges
        .iter()
        .zip(&fitted)
        .map(|(e, f)| crate::geom::angle_between(*e, *f))
        .fold(0.0, f64::max);
    let fit = PyramidFit {
        residual_deg: Some(residual.to_degrees()),
        regular: residual <= snap_angle,
        ..measured
    };
    // Edges that already are the model (to rounding) stay as measured: exact input keeps
    // its exact directions instead of the rotation's rounding.
    if fit.regular && residual > 1e-9 {
        (fitted, fit)
    } else {
        (edges.to_vec(), fit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slightly_sheared_cube_corner_snaps_to_the_cube_corner() {
        let r = DMat3::from_axis_angle(DVec3::new(0.3, -1.0, 0.2).normalize(), 0.4);
        let cube = [-DVec3::X, -DVec3::Y, -DVec3::Z];
        let shear = DMat3::from_cols(DVec3::X, DVec3::new(0.001, 1.0, 0.0), DVec3::Z);
        let measured: Vec<DVec3> = cube.iter().map(|e| (r * shear * *e).normalize()).collect();
        let (dirs, fit) = fit_pyramid(&measured, 0.25f64.to_radians());
        assert!(fit.regular, "{fit:?}");
        assert!((fit.half_apex_deg - (1.0f64 / 3f64.sqrt()).dacos().to_degrees()).abs() < 0.1);
        for (d, e) in dirs.iter().zip(&cube) {
            // the shear of 0.001 (0.06°) is spread over the three edges
            assert!(
                d.dot(r * *e) > (0.05f64.to_radians()).dcos(),
                "{d} vs {}",
                r * *e
            );
        }
    }

    #[test]
    fn an_exact_cube_corner_keeps_its_exact_edges() {
        let cube = vec![-DVec3::X, -DVec3::Y, -DVec3::Z];
        let (dirs, fit) = fit_pyramid(&cube, 0.25f64.to_radians());
        assert!(fit.regular);
        assert_eq!(dirs, cube);
    }

    #[test]
    fn an_irregular_corner_keeps_its_measured_edges() {
        let measured = vec![
            -DVec3::Z,
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0).normalize(),
            DVec3::Y,
        ];
        let (dirs, fit) = fit_pyramid(&measured, 0.25f64.to_radians());
        assert!(!fit.regular);
        assert_eq!(dirs, measured);
    }

    #[test]
    fn polar_rotation_of_a_rotation_times_stretch() {
        let r = DMat3::from_axis_angle(DVec3::Y, 0.9);
        let a = r * DMat3::from_diagonal(DVec3::new(2.0, 0.5, 3.0));
        let q = polar_rotation(a).unwrap();
        assert!((q - r).to_cols_array().iter().all(|x| x.abs() < 1e-12));
    }
}
