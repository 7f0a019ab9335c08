//! The attributed polyline that travels from a detail to a feature collection (§9.2,
//! Fig. 9.17: "expanded from 3 to 5 dimensions by adding the feature descriptor and the
//! index of the owner edge").

use glam::DVec2;

use crate::feature::{FeatureOrientation, FeatureSource};

/// What a segment carries besides its two end points.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct SegmentInfo {
    /// The skeleton edge whose detail the segment came from.
    pub owner: u32,
    pub source: Option<FeatureSource>,
    pub fixed_shape: Option<u32>,
    pub parent: Option<u32>,
    pub child: Option<u32>,
    pub significant: bool,
    /// The orientation in the face frame when it follows from the detail's class
    /// rather than from measurement (e.g. a `=` segment in axis 1's face).
    pub exact: Option<FeatureOrientation>,
    /// The detail's class (`=` / `|` / `<`), before projection.
    pub detail_class: Option<crate::detail::Orientation>,
}

impl SegmentInfo {
    /// A segment the composition made (a chamfer, a join's jog), of edge `owner` and no
    /// detail segment: no source, parent or child, not significant, no class.
    pub fn made(owner: u32, fixed_shape: Option<u32>) -> SegmentInfo {
        SegmentInfo {
            owner,
            source: None,
            fixed_shape,
            parent: None,
            child: None,
            significant: false,
            exact: None,
            detail_class: None,
        }
    }
}

/// `segments[k]` joins `vertices[k]` and `vertices[k+1]`.
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct Polyline {
    pub vertices: Vec<DVec2>,
    pub segments: Vec<SegmentInfo>,
}

impl Polyline {
    pub fn reversed(mut self) -> Polyline {
        self.vertices.reverse();
        self.segments.reverse();
        self
    }

    pub fn last(&self) -> DVec2 {
        self.vertices[self.vertices.len() - 1]
    }

    pub fn segment(&self, k: usize) -> (DVec2, DVec2) {
        (self.vertices[k], self.vertices[k + 1])
    }
}

/// True when the two segments `a0→a1`, `b0→b1` share a point (touching counts).
pub(crate) fn segments_meet(a0: DVec2, a1: DVec2, b0: DVec2, b1: DVec2, eps: f64) -> bool {
    use crate::geom::cross2;
    let d1 = a1 - a0;
    let d2 = b1 - b0;
    let o1 = cross2(d1, b0 - a0);
    let o2 = cross2(d1, b1 - a0);
    let o3 = cross2(d2, a0 - b0);
    let o4 = cross2(d2, a1 - b0);
    let scale1 = d1.length().max(eps);
    let scale2 = d2.length().max(eps);
    let side = |o: f64, s: f64| {
        if o > eps * s {
            1
        } else if o < -eps * s {
            -1
        } else {
            0
        }
    };
    let (s1, s2, s3, s4) = (
        side(o1, scale1),
        side(o2, scale1),
        side(o3, scale2),
        side(o4, scale2),
    );
    if s1 * s2 < 0 && s3 * s4 < 0 {
        return true;
    }
    let on = |p: DVec2, q0: DVec2, q1: DVec2| {
        let d = q1 - q0;
        let len2 = d.length_squared();
        if len2 == 0.0 {
            return (p - q0).length() <= eps;
        }
        let t = ((p - q0).dot(d) / len2).clamp(0.0, 1.0);
        (q0 + d * t - p).length() <= eps
    };
    on(b0, a0, a1) || on(b1, a0, a1) || on(a0, b0, b1) || on(a1, b0, b1)
}

/// The first pair of segments that are not neighbours and meet, or two neighbours that
/// fold back onto each other.
pub(crate) fn first_self_intersection(p: &Polyline, eps: f64) -> Option<(usize, usize)> {
    let m = p.segments.len();
    for a in 0..m {
        let (a0, a1) = p.segment(a);
        if a + 1 < m {
            let (_, b1) = p.segment(a + 1);
            let (d1, d2) = (a1 - a0, b1 - a1);
            if crate::geom::cross2(d1, d2).abs() <= eps * d1.length() * d2.length()
                && d1.dot(d2) < 0.0
            {
                return Some((a, a + 1));
            }
        }
        for b in a + 2..m {
            let (b0, b1) = p.segment(b);
            if segments_meet(a0, a1, b0, b1, eps) {
                return Some((a, b));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_and_touching_segments_meet() {
        let v = |x, y| DVec2::new(x, y);
        assert!(segments_meet(
            v(0., 0.),
            v(2., 2.),
            v(0., 2.),
            v(2., 0.),
            1e-12
        ));
        assert!(segments_meet(
            v(0., 0.),
            v(2., 0.),
            v(1., 0.),
            v(1., 1.),
            1e-12
        ));
        assert!(!segments_meet(
            v(0., 0.),
            v(2., 0.),
            v(0., 1.),
            v(2., 1.),
            1e-12
        ));
        assert!(!segments_meet(
            v(0., 0.),
            v(1., 0.),
            v(2., 0.),
            v(3., 0.),
            1e-12
        ));
    }
}
