#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Shared helpers of the composition tests: a fixed-seed PRNG, random corners, details
//! built in code for any θ.
#![allow(dead_code)]

use cornerfold::{Convexity, CornerSkeleton, Detail};
use glam::{DVec2, DVec3};

/// splitmix64: small, fixed-seed, good enough for property tests.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    pub fn pick(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
}

/// A random corner with 3–6 edges winding counter-clockwise around +z, below the top,
/// every face angle in [20°, 160°]; `convex_only` rejects corners with a non-convex edge.
pub fn random_corner(rng: &mut Rng, convex_only: bool) -> CornerSkeleton {
    loop {
        let n = 3 + rng.pick(4);
        let mut steps: Vec<f64> = (0..n).map(|_| rng.range(0.3, 1.0)).collect();
        let sum: f64 = steps.iter().sum();
        steps
            .iter_mut()
            .for_each(|s| *s *= std::f64::consts::TAU / sum);
        let mut azimuth = rng.range(0.0, std::f64::consts::TAU);
        let mut edges = Vec::with_capacity(n);
        for s in &steps {
            let elevation = rng.range(0.1, 1.4);
            edges.push(DVec3::new(
                azimuth.cos() * elevation.cos(),
                azimuth.sin() * elevation.cos(),
                -elevation.sin(),
            ));
            azimuth += s;
        }
        let top = DVec3::new(
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
            rng.range(-5.0, 5.0),
        );
        let Ok(k) = CornerSkeleton::normalised(top, &edges) else {
            continue;
        };
        let k = k.skeleton;
        let angles_ok =
            (0..n).all(|i| (20f64.to_radians()..=160f64.to_radians()).contains(&k.face_angle(i)));
        let convex_ok = !convex_only || (0..n).all(|i| k.convexity(i) == Convexity::Convex);
        if angles_ok && convex_ok {
            return k;
        }
    }
}

/// A detail for the axes angle θ: a layer `t` outside both axes with a bump of height
/// `bump` on each arm, free ends `len` along each axis. Contour from the axis-1 free end
/// to the axis-2 free end; built through serde so that added fields keep defaults.
pub fn bumped_layer(name: &str, theta_deg: f64, t: f64, bump: f64, len: f64) -> Detail {
    let th = theta_deg.to_radians();
    let a2 = DVec2::new(th.cos(), -th.sin());
    let n2 = DVec2::new(-th.sin(), -th.cos());
    let arm2 = |along: f64, off: f64| a2 * along + n2 * off;
    let corner = DVec2::new(-t * (1.0 + th.cos()) / th.sin(), t);
    let pts = [
        DVec2::new(len, t),
        DVec2::new(0.7 * len, t),
        DVec2::new(0.7 * len, t + bump),
        DVec2::new(0.4 * len, t + bump),
        DVec2::new(0.4 * len, t),
        corner,
        arm2(0.4 * len, t),
        arm2(0.4 * len, t + bump),
        arm2(0.7 * len, t + bump),
        arm2(0.7 * len, t),
        arm2(len, t),
    ];
    let right = (theta_deg - 90.0).abs() < 1e-12;
    let (across1, across2) = if right { ("|", "=") } else { ("<", "<") };
    let classes = [
        "=", across1, "=", across1, "=", "|", across2, "|", across2, "|",
    ];
    let points: Vec<[f64; 2]> = pts.iter().map(|p| [p.x, p.y]).collect();
    let segments: Vec<_> = classes
        .iter()
        .map(|c| serde_json::json!({ "orientation": c }))
        .collect();
    serde_json::from_value(serde_json::json!({
        "name": name, "theta_deg": theta_deg,
        "contours": [{ "points": points, "segments": segments }]
    }))
    .expect("test detail")
}

/// A plain layer of thickness `t` outside both axes (SPEC's worked example).
pub fn layer(name: &str, theta_deg: f64, t: f64, len: f64) -> Detail {
    let th = theta_deg.to_radians();
    let corner = DVec2::new(-t * (1.0 + th.cos()) / th.sin(), t);
    let end2 = corner + DVec2::new(th.cos(), -th.sin()) * len;
    serde_json::from_value(serde_json::json!({
        "name": name, "theta_deg": theta_deg,
        "contours": [{ "points": [[len, t], [corner.x, corner.y], [end2.x, end2.y]],
                       "segments": [{"orientation": "="}, {"orientation": "|"}] }]
    }))
    .expect("test detail")
}

pub fn cross2(a: DVec2, b: DVec2) -> f64 {
    a.x * b.y - a.y * b.x
}
