//! Numerical tolerances: the lowest room of the core, used by every stage. All geometry is
//! f64 in metres; the thresholds the user sets (T, α, in `config::Params`) are never mixed
//! with these.

/// Two points closer than this (metres) are the same point.
pub const EPS_LEN: f64 = 1e-9;
/// Two directions closer than this (radians) are parallel.
pub const EPS_ANGLE: f64 = 1e-9;

/// Relative weld tolerance: two points closer than `WELD_RELATIVE × size` are one vertex,
/// and a vertex closer than that to a piece edge lies on it. `size` is the largest
/// distance of a piece vertex from the top (the corner's size), at least 1 mm.
pub const WELD_RELATIVE: f64 = 1e-8;

/// The weld tolerance for a corner of the given size (metres).
pub fn weld_tolerance(size: f64) -> f64 {
    WELD_RELATIVE * size.max(1e-3)
}
