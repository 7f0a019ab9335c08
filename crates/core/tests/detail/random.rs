#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Random bare contours (fixed seed): reading and instancing either succeed with a
//! buildable, regular result or fail with a typed error — never a panic, never an
//! internal error.

use cornerfold::{instance, parse_detail_json, Buildability, ErrorKind};
use glam::DVec2;

/// xorshift64*: a fixed-seed PRNG (no dependency, deterministic).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// A staircase-like outline from the roof side round the corner to the wall side: random
/// steps with random classes, free ends horizontal and vertical.
fn random_contour(rng: &mut Rng) -> Vec<DVec2> {
    let mut pts = vec![DVec2::new(rng.range(0.6, 1.2), rng.range(0.05, 0.4))];
    let inner = 1 + (rng.next() * 6.0) as usize;
    let mut p = DVec2::new(rng.range(-0.1, 0.3), pts[0].y);
    pts.push(p);
    for _ in 0..inner {
        // Move outward-left or down, sometimes diagonally, sometimes a tiny step.
        let step = if rng.next() < 0.2 {
            rng.range(0.002, 0.015)
        } else {
            rng.range(0.02, 0.2)
        };
        let a = rng.range(-110.0, 20.0).to_radians() + std::f64::consts::PI;
        p += DVec2::new(a.cos(), a.sin()) * step;
        pts.push(p);
    }
    let x = p.x;
    pts.push(DVec2::new(x, rng.range(-1.2, -0.6)));
    pts
}

#[test]
fn random_details_never_panic() {
    let mut rng = Rng(0x5EED_CAFE_F00D_0001);
    let (mut read_ok, mut inst_ok) = (0, 0);
    for case in 0..400 {
        let pts = random_contour(&mut rng);
        let text = serde_json::json!({
            "format": "cornerfold-detail/1",
            "name": format!("random-{case}"),
            "contours": [{ "points": pts.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>() }],
        })
        .to_string();
        let d = match parse_detail_json(text.as_bytes(), "random.json") {
            Ok(d) => d,
            Err(e) => {
                assert_eq!(e.kind(), ErrorKind::BadInput, "case {case}: {e}");
                continue;
            }
        };
        read_ok += 1;
        let b = Buildability::default();
        for theta in [25.0, 70.0, 90.0, 135.0, 165.0] {
            match instance(&d, theta, &b) {
                Ok(i) => {
                    inst_ok += 1;
                    for c in &i.contours {
                        for w in c.points.windows(2) {
                            assert!(
                                (w[1] - w[0]).length() >= b.t * (1.0 - 1e-9),
                                "case {case} at {theta}°"
                            );
                        }
                        for k in 1..c.points.len() - 1 {
                            let (u, v) =
                                (c.points[k - 1] - c.points[k], c.points[k + 1] - c.points[k]);
                            assert!(
                                u.perp_dot(v).abs().atan2(u.dot(v)).to_degrees()
                                    >= b.alpha_deg - 1e-9,
                                "case {case} at {theta}°"
                            );
                        }
                    }
                }
                // Typically a zig-zag that the rotation moves across the bisector: the
                // composition could not split it, so the instance is refused.
                Err(e) => assert_eq!(
                    e.kind(),
                    ErrorKind::Unsolvable,
                    "case {case} at {theta}°: {e}"
                ),
            }
        }
    }
    // The generator makes mostly usable details, so the test exercises the template.
    assert!(
        read_ok > 100 && inst_ok > 300,
        "read {read_ok}, instances {inst_ok}"
    );
}
