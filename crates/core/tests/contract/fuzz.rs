//! Fixed-seed random collections on the cube corner: the contraction never panics; it either
//! returns a log that passes every invariant check or a typed error.

use crate::common;

use cornerfold::{contract, ContractError, Params};

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn random_collections_never_panic() {
    let mut rng = Lcg(0x5eed);
    let k = common::cube();
    let p = Params::default();
    let (mut ok, mut errs) = (0, 0);
    for _ in 0..150 {
        let mut cs = Vec::new();
        for face in 0..3 {
            // a monotone-x polyline of 1–5 inner vertices at random heights
            let n = 1 + (rng.next() * 5.0) as usize;
            let mut xs: Vec<f64> = (0..n).map(|_| -1.5 + 3.0 * rng.next()).collect();
            xs.sort_by(f64::total_cmp);
            let inner: Vec<(f64, f64)> = xs
                .iter()
                .map(|&x| {
                    (
                        (x * 100.0).round() / 100.0,
                        0.2 + (rng.next() * 10.0).round() / 10.0,
                    )
                })
                .collect();
            let yl = 0.2 + (rng.next() * 10.0).round() / 10.0;
            let yr = 0.2 + (rng.next() * 10.0).round() / 10.0;
            let mut c = common::collection(
                &k,
                face,
                2.0 * std::f64::consts::SQRT_2,
                yl,
                &inner,
                yr,
                10 * face as u32,
            );
            // drop zero-length features from coincident random points
            let mut i = 0;
            while i < c.features.len() {
                if (c.vertices[i + 1] - c.vertices[i]).length() < 1e-6 {
                    c.features.remove(i);
                    c.vertices.remove(i + 1);
                } else {
                    i += 1;
                }
            }
            cs.push(c);
        }
        match contract(&k, &cs, &p) {
            Ok(log) => {
                common::check_log(&k, &log, &p);
                ok += 1;
            }
            Err(ContractError::Internal(m)) => panic!("internal error: {m}"),
            Err(_) => errs += 1,
        }
    }
    eprintln!("{ok} ok, {errs} typed errors");
    assert!(ok > 0, "{ok} ok, {errs} errors");
}
