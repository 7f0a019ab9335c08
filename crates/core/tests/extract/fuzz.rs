//! Fixed-seed random soups and random OBJ text: the reader and the extractor return a
//! value or a typed error, never panic, and are deterministic.

use cornerfold::{extract, read_obj, ExtractOptions, Unit};

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
}

#[test]
fn random_soups_never_panic_and_are_deterministic() {
    let mut rng = Lcg(42);
    for case in 0..200 {
        // A few vertices on a coarse lattice (so that faces share edges and fold sharply).
        let nv = 4 + rng.below(12);
        let mut text = String::new();
        for _ in 0..nv {
            text += &format!("v {} {} {}\n", rng.below(4), rng.below(4), rng.below(3));
        }
        for _ in 0..(2 + rng.below(20)) {
            let k = 3 + rng.below(3);
            text += "f";
            for _ in 0..k {
                text += &format!(" {}", 1 + rng.below(nv));
            }
            text += "\n";
        }
        let Ok(soup) = read_obj(text.as_bytes(), "fuzz.obj", Unit::M) else {
            continue;
        };
        let a = extract(&soup, &ExtractOptions::default());
        let b = extract(&soup, &ExtractOptions::default());
        match (&a, &b) {
            (Ok(x), Ok(y)) => assert_eq!(x, y, "case {case}"),
            (Err(x), Err(y)) => assert_eq!(x.to_string(), y.to_string(), "case {case}"),
            _ => panic!("case {case}: not deterministic"),
        }
        if let Ok(s) = a {
            for c in &s.corners {
                assert!(
                    c.skeleton.edges.len() >= 3 && c.skeleton.top.is_finite(),
                    "case {case}"
                );
                assert!(
                    c.skeleton
                        .edges
                        .iter()
                        .all(|e| (e.length() - 1.0).abs() < 1e-9),
                    "case {case}"
                );
            }
        }
    }
}

#[test]
fn random_obj_bytes_never_panic() {
    let mut rng = Lcg(7);
    let pieces: [&str; 14] = [
        "v", "f", " ", "1", "-1", "/", "//", "0.5", "\n", "\r\n", "o x", "#", "nan", "1e400",
    ];
    for _ in 0..2000 {
        let mut text = String::new();
        for _ in 0..rng.below(40) {
            text += pieces[rng.below(pieces.len() as u64) as usize];
        }
        if let Ok(soup) = read_obj(text.as_bytes(), "noise.obj", Unit::Cm) {
            let _ = extract(&soup, &ExtractOptions::default());
        }
    }
}
