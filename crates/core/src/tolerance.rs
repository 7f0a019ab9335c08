//! Numerical tolerances: the lowest room of the core, used by every stage. All geometry is
//! f64 in metres; the thresholds the user sets (T, α, in `config::Params`) are never mixed
//! with these, except through the buildability slack below.
//!
//! # The scaling rule
//!
//! A length tolerance is a relative factor times the size of what is compared:
//! `scaled(rel, size) = rel × max(size, MIN_SIZE)`, where `size` is the largest distance of
//! a point of the object from its origin (a corner's top, a collection's base point, a
//! mesh's box centre; `size_of`) and `MIN_SIZE` is 1 mm, so a degenerate object still has a
//! tolerance. The weld tolerance `weld_tolerance(size) = scaled(WELD_RELATIVE, size)` is
//! the "same point" of every mesh and step log. Unit-free quantities (sines, cosines,
//! ratios, normalised denominators) use the absolute constants below, named after their
//! role. T and α: a length is short when it is below T·(1 − BUILDABLE_SLACK), an angle
//! sharp when below α − BUILDABLE_SLACK rad, so a length of T up to rounding is T (§5.3);
//! the validator, the contraction's checks and the repairs all ask `is_short`/`is_sharp`.
//!
//! # Documented exceptions
//!
//! The values below are one per role; the places that scale differently keep their own
//! expression, because changing it would change meshes (the corpus golden hashes), and are
//! listed in `scripts/tolerances-allowed.txt` (checked by `scripts/check-source.mjs`):
//! - a floor of 1 m instead of `MIN_SIZE` (`solution::cap`'s apex solve,
//!   `skeleton::extract::planes`' exact-corner test), or of `EPS_LEN`
//!   (`contract::overlap`), and the collection scale of `feature::analysis::scale` (largest
//!   coordinate, at least 1 m) in the contraction's potentials and checks;
//! - fixed absolute lengths: `contract::check`'s joint-line check (1e-6 m), and the
//!   building's edge weld at ten times the weld tolerance (`building::stitch`);
//! - numerical-analysis guards that are not geometric tolerances: the Jacobi eigen solver's
//!   1e-30/1e-300 (`skeleton::extract::pca`) and the Levenberg–Marquardt damping start
//!   (`skeleton::extract::planes`);
//! - defaults of user-visible options: the corpus expectation tolerance
//!   (`corpus::expect`, docs/corpus.md) and the extraction's tolerance factor
//!   (`skeleton::extract`);
//! - limits and grids of a file format: the CityJSON reader's accepted `transform` scale
//!   and the writer's 0.1 mm output grid (`io::cityjson`, docs/formats.md).

/// Two points closer than this (metres) are the same point, in absolute terms (inputs in
/// metres, before any size is known).
pub const EPS_LEN: f64 = 1e-9;
/// Two directions closer than this (radians, or the sine of their angle) are parallel.
pub const EPS_ANGLE: f64 = 1e-9;
/// Relative weld tolerance: two points closer than `WELD_RELATIVE × size` are one vertex,
/// and a vertex closer than that to a piece edge lies on it.
pub const WELD_RELATIVE: f64 = 1e-8;
/// The smallest size a tolerance scales with (metres): 1 mm.
pub const MIN_SIZE: f64 = 1e-3;
/// Relative slack of the length threshold T and absolute slack (radians) of the angle
/// threshold α.
pub const BUILDABLE_SLACK: f64 = 1e-9;
/// A unit-free quantity (a ratio, a rate, a denominator of unit vectors) at most this is
/// zero.
pub const NEAR_ZERO: f64 = 1e-12;
/// Differences of unit-sized quantities below this are f64 rounding.
pub const ROUNDING: f64 = 1e-15;
/// Two scores or parameters are tied when they differ by less than this, relative to the
/// larger (at least 1).
pub const TIE_RELATIVE: f64 = 1e-9;
/// Two unit normals are the same when their dot product exceeds 1 − this.
pub const SAME_NORMAL_COS: f64 = 1e-9;
/// Relative accuracy of an exact construction (a solve, an intersection, a measured
/// corner) against the size it works at.
pub const EXACT_RELATIVE: f64 = 1e-9;
/// Derived quantities (after trigonometry, a solve, a fit) are checked to this relative
/// accuracy, or this absolute one for unit-free values and degrees.
pub const LOOSE_RELATIVE: f64 = 1e-6;
/// A thousandth of a tolerance: what lies well within it.
pub const SUB_TOLERANCE: f64 = 1e-3;

/// `rel` times the size, the size at least `MIN_SIZE` (the scaling rule).
pub fn scaled(rel: f64, size: f64) -> f64 {
    rel * size.max(MIN_SIZE)
}

/// The weld tolerance for an object of the given size (metres).
pub fn weld_tolerance(size: f64) -> f64 {
    scaled(WELD_RELATIVE, size)
}

/// The size of an object from the lengths of its points' offsets from its origin: the
/// largest, at least `MIN_SIZE`.
pub fn size_of(lengths: impl IntoIterator<Item = f64>) -> f64 {
    lengths.into_iter().fold(MIN_SIZE, f64::max)
}

/// Lengths below this are shorter than T (the validator's threshold).
pub fn short_below(t: f64) -> f64 {
    t * (1.0 - BUILDABLE_SLACK)
}

/// Angles (radians) below this are sharper than α (radians).
pub fn sharp_below(alpha: f64) -> f64 {
    alpha - BUILDABLE_SLACK
}

/// A feature or segment shorter than T (§5.3).
pub fn is_short(length: f64, t: f64) -> bool {
    length < short_below(t)
}

/// At least T long (up to the slack): `!is_short` except that NaN is not long enough.
pub fn long_enough(length: f64, t: f64) -> bool {
    length >= short_below(t)
}

/// An angle (radians) sharper than α (radians) (§5.3).
pub fn is_sharp(angle: f64, alpha: f64) -> bool {
    angle < sharp_below(alpha)
}

/// Two points within `tol` of each other.
pub fn same_point(a: glam::DVec3, b: glam::DVec3, tol: f64) -> bool {
    (a - b).length() <= tol
}

/// Two unit normals pointing the same way (`SAME_NORMAL_COS`).
pub fn same_normal(a: glam::DVec3, b: glam::DVec3) -> bool {
    a.dot(b) > 1.0 - SAME_NORMAL_COS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_thresholds_keep_t_and_alpha_up_to_rounding() {
        let t = 0.01;
        assert!(!is_short(t, t) && long_enough(t, t));
        assert!(!is_short(t * (1.0 - 1e-12), t), "rounding below T is T");
        assert!(is_short(t * (1.0 - 1e-6), t) && !long_enough(t * (1.0 - 1e-6), t));
        assert!(!long_enough(f64::NAN, t) && !is_short(f64::NAN, t));
        let alpha = 20f64.to_radians();
        assert!(!is_sharp(alpha, alpha) && is_sharp(alpha - 1e-6, alpha));
    }

    #[test]
    fn tolerances_scale_with_the_size_and_stop_at_a_millimetre() {
        assert_eq!(weld_tolerance(10.0), 1e-7);
        assert_eq!(weld_tolerance(0.0), weld_tolerance(MIN_SIZE));
        assert_eq!(size_of([0.5, 2.0, 1.0]), 2.0);
        assert_eq!(size_of([]), MIN_SIZE);
        assert!(same_point(glam::DVec3::ZERO, glam::DVec3::X * 1e-8, 1e-7));
        assert!(same_normal(
            glam::DVec3::Z,
            glam::DVec3::new(0.0, 1e-5, 1.0).normalize()
        ));
        assert!(!same_normal(
            glam::DVec3::Z,
            glam::DVec3::new(0.0, 1e-4, 1.0).normalize()
        ));
    }
}
