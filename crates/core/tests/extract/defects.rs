#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! Soups with several defects at once (SPEC "Real buildings": a conceptual model exported
//! from a city model or a modeller is all of these at the same time): every wall, floor and
//! roof split into patches with their own vertices, the patches moved apart by cracks of up
//! to 2 mm (wider than the default weld tolerance of a 10 m building, 1e-4 × its diagonal),
//! 30 % of the patches flipped and 5 % duplicated. Each defect alone is one of the sample
//! variants (tests/extract/models.rs). The skeleton must be the clean model's: the same
//! corners (within the cracks), the same edges, no extra corner on a patch seam. The models
//! are restated here from their dimensions, the expected corners from the clean prism.

use cornerfold::{extract, read_obj, ExtractOptions, Unit};
use glam::{DVec2, DVec3};

/// Largest crack between two patches, per axis (each patch vertex moves by up to half).
const CRACK: f64 = 2e-3;

/// xorshift64*, a fixed seed per model.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn jitter(&mut self) -> DVec3 {
        let mut c = || (self.unit() - 0.5) * CRACK;
        DVec3::new(c(), c(), c())
    }
}

/// A prism over a counter-clockwise footprint, as patches: each wall a grid of
/// `along` × `up` rectangles, the floor and the roof a fan of triangles from `kernel`, a
/// point that sees the whole footprint (each footprint edge in `along_floor` pieces).
/// Outward winding.
fn prism_patches(
    footprint: &[DVec2],
    kernel: DVec2,
    height: f64,
    along: usize,
    along_floor: usize,
    up: usize,
) -> Vec<Vec<DVec3>> {
    let n = footprint.len();
    let at = |p: DVec2, z: f64| DVec3::new(p.x, p.y, z);
    let centroid = kernel;
    let mut patches = Vec::new();
    for i in 0..n {
        let (a, b) = (footprint[i], footprint[(i + 1) % n]);
        let piece = |s: usize, of: usize| {
            (
                a.lerp(b, s as f64 / of as f64),
                a.lerp(b, (s + 1) as f64 / of as f64),
            )
        };
        for s in 0..along {
            let (p, q) = piece(s, along);
            for t in 0..up {
                let (z0, z1) = (
                    height * t as f64 / up as f64,
                    height * (t + 1) as f64 / up as f64,
                );
                patches.push(vec![at(p, z0), at(q, z0), at(q, z1), at(p, z1)]);
            }
        }
        // floor (seen from below: clockwise in plan) and roof, in pieces of their own along
        // the edge: where they differ from the walls' their vertices are T-junctions
        for s in 0..along_floor {
            let (p, q) = piece(s, along_floor);
            patches.push(vec![at(centroid, 0.0), at(q, 0.0), at(p, 0.0)]);
            patches.push(vec![at(centroid, height), at(p, height), at(q, height)]);
        }
    }
    patches
}

/// OBJ text: every patch its own vertices, moved by up to CRACK / 2 per axis; a patch
/// flipped with probability 0.3, duplicated (another copy, own vertices) with 0.05.
fn defective_obj(patches: &[Vec<DVec3>], seed: u64) -> String {
    let mut rng = Rng(seed);
    let mut text = String::new();
    let mut count = 0usize;
    let mut emit = |poly: &[DVec3], rng: &mut Rng, text: &mut String| {
        let mut ids = Vec::new();
        for p in poly {
            let q = *p + rng.jitter();
            *text += &format!("v {} {} {}\n", q.x, q.y, q.z);
            count += 1;
            ids.push(count.to_string());
        }
        *text += &format!("f {}\n", ids.join(" "));
    };
    for (k, patch) in patches.iter().enumerate() {
        text += &format!("o patch{k}\n");
        let mut poly = patch.clone();
        if rng.unit() < 0.3 {
            poly.reverse();
        }
        emit(&poly, &mut rng, &mut text);
        if rng.unit() < 0.05 {
            emit(&poly, &mut rng, &mut text);
        }
    }
    text
}

/// Extract the defective soup and compare with the clean prism's corners: as many, each
/// within the cracks of a clean corner (3 edges each, a vertical one among them), and as
/// many edges.
fn same_skeleton_as_clean_one(
    name: &str,
    footprint: &[DVec2],
    kernel: DVec2,
    height: f64,
    seed: u64,
) {
    // the walls in thirds along each footprint edge, the floor and roof in halves: their
    // seams meet in T-junctions across the cracks
    let patches = prism_patches(footprint, kernel, height, 3, 2, 2);
    let text = defective_obj(&patches, seed);
    if let Ok(dir) = std::env::var("CORNERFOLD_DEFECTS_DUMP") {
        std::fs::write(format!("{dir}/{seed}.obj"), &text).expect("write the soup");
    }
    let soup = read_obj(text.as_bytes(), name, Unit::M).unwrap();
    let b = extract(&soup, &ExtractOptions::default()).unwrap();
    let expected: Vec<DVec3> = [0.0, height]
        .iter()
        .flat_map(|&z| footprint.iter().map(move |p| DVec3::new(p.x, p.y, z)))
        .collect();
    let found: Vec<DVec3> = b.corners.iter().map(|c| c.skeleton.top).collect();
    let near = |p: DVec3, q: DVec3| (p - q).length() <= 2.0 * CRACK;
    let missing: Vec<&DVec3> = expected
        .iter()
        .filter(|p| !found.iter().any(|q| near(**p, *q)))
        .collect();
    let extra: Vec<&DVec3> = found
        .iter()
        .filter(|q| !expected.iter().any(|p| near(*p, **q)))
        .collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "{name}: {} corners found, {} expected; missing {missing:?}; extra {extra:?}; repair {:?}",
        found.len(),
        expected.len(),
        b.repair
    );
    // one closed piece: orientation decided across the cracks, not per patch
    assert_eq!(
        (b.repair.pieces, b.repair.closed_pieces),
        (1, 1),
        "{name}: {:?}",
        b.repair
    );
    for c in &b.corners {
        assert_eq!(
            c.skeleton.edges.len(),
            3,
            "{name}: corner at {}",
            c.skeleton.top
        );
        assert!(
            c.skeleton.edges.iter().any(|e| e.z.abs() > 1.0 - 1e-3),
            "{name}: corner at {} has no vertical edge: {:?}",
            c.skeleton.top,
            c.skeleton.edges
        );
    }
    assert_eq!(b.edges.len(), 3 * footprint.len(), "{name}: edges");
}

/// Twenty soups per model (seeds `seed`, `seed + 1`, …): the rule, not one lucky draw.
fn same_skeleton_as_clean(name: &str, footprint: &[DVec2], kernel: DVec2, height: f64, seed: u64) {
    for k in 0..20 {
        same_skeleton_as_clean_one(
            &format!("{name} (seed {})", seed + k),
            footprint,
            kernel,
            height,
            seed + k,
        );
    }
}

#[test]
fn a_box_of_cracked_flipped_duplicated_patches_has_the_box_skeleton() {
    let footprint = [(0.0, 0.0), (10.0, 0.0), (10.0, 8.0), (0.0, 8.0)].map(DVec2::from);
    same_skeleton_as_clean(
        "box-patches.obj",
        &footprint,
        DVec2::new(5.0, 4.0),
        6.0,
        0x5eed_0001,
    );
}

#[test]
fn an_l_of_cracked_flipped_duplicated_patches_has_the_l_skeleton() {
    let footprint = [
        (0.0, 0.0),
        (12.0, 0.0),
        (12.0, 5.0),
        (5.0, 5.0),
        (5.0, 10.0),
        (0.0, 10.0),
    ]
    .map(DVec2::from);
    // the L is star-shaped from its lower wing's middle
    same_skeleton_as_clean(
        "l-patches.obj",
        &footprint,
        DVec2::new(2.5, 2.5),
        7.0,
        0x5eed_0002,
    );
}

#[test]
fn a_hexagonal_prism_of_cracked_flipped_duplicated_patches_has_its_skeleton() {
    let footprint: Vec<DVec2> = (0..6)
        .map(|k| DVec2::from_angle(std::f64::consts::TAU * k as f64 / 6.0) * 5.0)
        .collect();
    same_skeleton_as_clean(
        "hexagon-patches.obj",
        &footprint,
        DVec2::ZERO,
        6.0,
        0x5eed_0003,
    );
}
