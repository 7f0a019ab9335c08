#![allow(clippy::disallowed_methods)] // test inputs only; the core itself uses geom::DetMath
//! The validator on a large mesh: a wavy height-field disc of 2·N² triangles is accepted
//! (no false crossing between neighbours of the grid), and one folded-over triangle in
//! its middle is found among them.

use cornerfold::{validate, Mesh, Params};
use glam::DVec3;

fn height_field(n: u32) -> Mesh {
    let mut mesh = Mesh::default();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            mesh.positions
                .push(DVec3::new(x, y, 0.05 * (6.0 * x).sin() * (5.0 * y).cos()));
        }
    }
    let at = |i: u32, j: u32| j * (n + 1) + i;
    for j in 0..n {
        for i in 0..n {
            mesh.triangles
                .push([at(i, j), at(i + 1, j), at(i + 1, j + 1)]);
            mesh.triangles
                .push([at(i, j), at(i + 1, j + 1), at(i, j + 1)]);
        }
    }
    mesh
}

#[test]
fn large_height_field_is_one_disc_and_a_piercing_spike_is_found() {
    // 10 000 triangles by default; VALIDATE_SCALE_N=224 gives 100 000 (a benchmark run)
    let n: u32 = std::env::var("VALIDATE_SCALE_N")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(70);
    let mut mesh = height_field(n);
    let r = validate(&mesh, None, None, &Params::default());
    assert!(r.ok(), "{:?}", r.failures);
    assert_eq!(r.triangles, 2 * (n * n) as usize);
    assert_eq!((r.disc.euler_characteristic, r.disc.boundary_loops), (1, 1));
    // a separate small triangle through the surface near its middle
    let c = DVec3::new(0.503, 0.497, 0.0);
    let z = 0.05 * (6.0 * c.x).sin() * (5.0 * c.y).cos();
    let base = mesh.positions.len() as u32;
    mesh.positions.extend([
        c + DVec3::new(0.0, 0.0, z - 0.01),
        c + DVec3::new(0.0, 0.0, z + 0.01),
        c + DVec3::new(0.002, 0.001, z),
    ]);
    mesh.triangles.push([base, base + 1, base + 2]);
    let r = validate(&mesh, None, None, &Params::default());
    assert!(r.failed("self_intersection"), "{:?}", r.failures);
    assert!(r.self_intersection.pairs.iter().all(|p| p[1] == 2 * n * n));
}
