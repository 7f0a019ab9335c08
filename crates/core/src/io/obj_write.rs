//! Wavefront OBJ of the corner solution: every vertex (shortest round-trip decimal, so
//! reading it back gives the same f64), one normal per triangle (flat faces), and one
//! `g` group per owner edge, then `g cap` etc. (`io::groups`). Faces are 1-based,
//! `f v//vn`, counter-clockwise seen from outside.

use std::fmt::Write;

use super::groups::grouped_triangles;
use crate::solution::Mesh;

/// The mesh as OBJ text.
pub fn write_obj(mesh: &Mesh) -> String {
    let mut out = String::with_capacity(64 * (mesh.positions.len() + 2 * mesh.triangles.len()));
    let _ = writeln!(
        out,
        "# cornerfold {} corner solution: {} vertices, {} triangles",
        crate::VERSION,
        mesh.positions.len(),
        mesh.triangles.len()
    );
    let _ = writeln!(out, "o corner");
    for p in &mesh.positions {
        let _ = writeln!(out, "v {} {} {}", p.x, p.y, p.z);
    }
    for t in 0..mesh.triangles.len() {
        let c = mesh.triangle_cross(t);
        let n = if c.length() > 0.0 { c.normalize() } else { c };
        let _ = writeln!(out, "vn {} {} {}", n.x, n.y, n.z);
    }
    for (group, tris) in grouped_triangles(mesh) {
        let _ = writeln!(out, "g {}", group.name());
        for t in tris {
            let [a, b, c] = mesh.triangles[t].map(|i| i + 1);
            let n = t + 1;
            let _ = writeln!(out, "f {a}//{n} {b}//{n} {c}//{n}");
        }
    }
    out
}
