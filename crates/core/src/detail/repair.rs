//! Buildability repair of a template instance (§5.3, Fig. 5.6), thresholds T and α.
//!
//! Rules, applied until none fires:
//! 1. A free end shorter than T is lengthened to T (free ends may be lengthened, §5.3).
//! 2. The shortest inner segment shorter than T is eliminated by intersecting its two
//!    neighbours (Fig. 5.6 left). When the neighbours are parallel the thesis defers the
//!    case (§5.3, Chapter 11); we eliminate the short segment together with its shorter
//!    inner neighbour and intersect the two segments around them.
//! 3. The sharpest angle below α is chamfered (Fig. 5.6 right) by a new segment of length
//!    exactly T that forms the same angle with both neighbours. When a neighbour is too
//!    short to take the cut and keep T, that neighbour is eliminated first (rule 2's way).
//!
//! Termination: rules 2 and 3-with-elimination remove a segment; a chamfer adds one, but
//! it creates no short segment (it is T long, its neighbours keep ≥ T) and no sharp angle
//! (both new angles are 90° + φ/2 > α since α < 90°). So every chamfer removes one
//! violation for good and the loop ends after at most (segments + vertices) rounds; an
//! explicit round limit turns a bug into an error instead of a hang.

use crate::geom::DetMath;
use glam::DVec2;

use super::model::{Contour, Detail, Orientation, SegmentDescriptor};
use super::{Buildability, DetailError};

/// Relative slack so that a chamfer of length exactly T is not "shorter than T".
const SLACK: f64 = 1e-9;

fn angle_at(points: &[DVec2], k: usize) -> f64 {
    crate::geom::angle_between2(points[k - 1] - points[k], points[k + 1] - points[k]).to_degrees()
}

fn seg_len(points: &[DVec2], k: usize) -> f64 {
    (points[k + 1] - points[k]).length()
}

/// Eliminate inner segment `k` by intersecting segments `k−1` and `k+1`.
fn eliminate(points: &mut Vec<DVec2>, segments: &mut Vec<SegmentDescriptor>, k: usize) -> bool {
    let (p, u) = (points[k - 1], points[k] - points[k - 1]);
    let (q, v) = (points[k + 1], points[k + 2] - points[k + 1]);
    match crate::geom::line_intersection(p, u, q, v) {
        Some(x) => {
            points[k] = x;
            points.remove(k + 1);
            segments.remove(k);
            true
        }
        None => false,
    }
}

/// Eliminate the short inner segment `k`; with parallel neighbours, also its shorter inner
/// neighbour. False when no rule applies.
fn eliminate_short(
    points: &mut Vec<DVec2>,
    segments: &mut Vec<SegmentDescriptor>,
    k: usize,
) -> bool {
    if eliminate(points, segments, k) {
        return true;
    }
    let n = segments.len();
    let prev_inner = k >= 2;
    let next_inner = k + 2 < n;
    let take_prev = match (prev_inner, next_inner) {
        (true, true) => seg_len(points, k - 1) <= seg_len(points, k + 1),
        (true, false) => true,
        (false, true) => false,
        (false, false) => return false,
    };
    // Merge k with a neighbour into one segment, then eliminate that one.
    let first = if take_prev { k - 1 } else { k };
    points.remove(first + 1);
    segments.remove(first + 1);
    eliminate(points, segments, first)
}

fn repair_contour(
    contour: &Contour,
    b: &Buildability,
    c: usize,
    detail: &Detail,
) -> Result<Contour, DetailError> {
    let fail = |message: String| DetailError::Unbuildable {
        detail: detail.name.clone(),
        theta_deg: detail.theta_deg,
        place: format!("contour {c}"),
        message,
    };
    let t = b.t;
    let short = t * (1.0 - SLACK);
    let mut points = contour.points.clone();
    let mut segments = contour.segments.clone();
    let rounds = 4 * (segments.len() + points.len()) + 16;
    for _ in 0..rounds {
        let n = segments.len();
        // Rule 1: free ends.
        for (end, inner) in [(0usize, 1usize), (n, n - 1)] {
            let d = points[end] - points[inner];
            if d.length() < short {
                points[end] = points[inner] + d.normalize() * t;
            }
        }
        // Rule 2: the shortest inner segment below T.
        let shortest = (1..n.saturating_sub(1))
            .filter(|&k| seg_len(&points, k) < short)
            .min_by(|&a, &b| seg_len(&points, a).total_cmp(&seg_len(&points, b)));
        if let Some(k) = shortest {
            if !eliminate_short(&mut points, &mut segments, k) {
                return Err(fail(format!(
                    "segment {k} is shorter than T = {t} and no neighbour can take its place"
                )));
            }
            continue;
        }
        // Rule 3: the sharpest angle below α.
        let sharpest = (1..n)
            .filter(|&k| angle_at(&points, k) < b.alpha_deg)
            .min_by(|&a, &b| angle_at(&points, a).total_cmp(&angle_at(&points, b)));
        let Some(k) = sharpest else {
            return Ok(Contour {
                name: contour.name.clone(),
                points,
                segments,
            });
        };
        let phi = angle_at(&points, k).to_radians();
        let cut = t / (2.0 * (0.5 * phi).dsin());
        let (before, after) = (k - 1, k);
        // Free ends can be lengthened to take the cut; inner neighbours must be long enough.
        for (seg, end, inner) in [(before, 0usize, 1usize), (after, n, n - 1)] {
            let is_free = seg == 0 || seg == n - 1;
            if is_free && seg_len(&points, seg) < cut + t {
                let d = (points[end] - points[inner]).normalize();
                points[end] = points[inner] + d * (cut + t);
            }
        }
        let too_short = [before, after]
            .into_iter()
            .find(|&s| s != 0 && s != n - 1 && seg_len(&points, s) < cut + t);
        if let Some(s) = too_short {
            if !eliminate_short(&mut points, &mut segments, s) {
                return Err(fail(format!(
                    "the angle at point {k} is below α and segment {s} is too short to chamfer"
                )));
            }
            continue;
        }
        let v = points[k];
        let a = v + (points[k - 1] - v).normalize() * cut;
        let e = v + (points[k + 1] - v).normalize() * cut;
        points[k] = a;
        points.insert(k + 1, e);
        let mut chamfer = SegmentDescriptor::plain(Orientation::Angled);
        chamfer.generated = true;
        segments.insert(k, chamfer);
    }
    Err(fail(format!(
        "buildability repair did not settle after {rounds} rounds"
    )))
}

/// Every contour of an instance repaired for T and α.
pub fn repair_detail(detail: &Detail, b: &Buildability) -> Result<Detail, DetailError> {
    let contours = detail
        .contours
        .iter()
        .enumerate()
        .map(|(c, contour)| repair_contour(contour, b, c, detail))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Detail {
        contours,
        ..detail.clone()
    })
}
