//! One plane per building face, shared by all its corners (our extension of §9.1; the
//! thesis fits each corner alone, Fig. 9.6–9.8). A noisy or cracked conceptual model
//! stands for an idealised building: every planar face is one plane, fitted once over
//! all its triangles (area-weighted), and every corner and straight edge is made to agree
//! with those planes — the corner point is where its faces' planes meet (least squares
//! for four or more), an edge's direction is the intersection line of its two faces'
//! planes, oriented as measured. So the two corners of an edge, the edge's sweep and the
//! face's interior all see the same geometry, and the strips between corners are planar.
//!
//! A model whose measured corners already agree with the planes (to `EXACT_RELATIVE` ×
//! its size) keeps its measured geometry bit for bit: exact input is not rounded anew.

use glam::{DMat3, DVec3};

use super::neighbours::Neighbours;
use super::weld::Welded;
use super::{BuildingCorner, BuildingEdge, BuildingFace};

/// Agreement (relative to the model's size) below which the measured geometry stands.
pub const EXACT_RELATIVE: f64 = 1e-9;
/// Smallest sine of the angle between two face planes that still defines their line.
const MIN_SINE: f64 = 1e-3;

/// The offset `d` of each face's plane `n·x = d` (n the face's area-weighted normal):
/// the area-weighted least-squares offset over the face's triangles (the mean of n·x over
/// the face's area, i.e. over the triangles' centroids weighted by area).
pub fn face_offsets(mesh: &Welded, nb: &Neighbours, faces: &[BuildingFace]) -> Vec<f64> {
    let mut sum = vec![0.0; faces.len()];
    let mut area = vec![0.0; faces.len()];
    for (t, &reg) in nb.region_of.iter().enumerate() {
        let r = reg as usize;
        let centroid = mesh.triangles[t].iter().map(|&v| mesh.positions[v as usize]).sum::<DVec3>() / 3.0;
        sum[r] += nb.areas[t] * faces[r].normal.dot(centroid);
        area[r] += nb.areas[t];
    }
    sum.iter().zip(&area).map(|(s, a)| if *a > 0.0 { s / a } else { 0.0 }).collect()
}

/// Where four or more planar faces meet at a corner, their fitted planes (noisy) do not
/// pass through one point. The idealised building's do: the offsets are moved, as little
/// as possible in the area-weighted sense, into the set where every corner's planes meet
/// — alternating projections (each corner's offsets onto the range of its normals,
/// `d ← N (NᵀWN)⁻¹ NᵀW d`), which converge to the nearest offsets meeting every corner.
/// Normals (and so edge directions) stay as fitted.
pub fn concurrent_offsets(corners: &[BuildingCorner], faces: &[BuildingFace], offsets: &mut [f64], size: f64) {
    let sets: Vec<Vec<usize>> = corners
        .iter()
        .filter_map(|c| {
            let f: Option<Vec<usize>> = c.faces.iter().map(|f| f.map(|f| f as usize)).collect();
            let mut f = f?;
            f.sort_unstable();
            f.dedup();
            (f.len() > 3 && f.iter().all(|&k| faces.get(k).is_some_and(|x| x.planar))).then_some(f)
        })
        .collect();
    if sets.is_empty() {
        return;
    }
    let total: f64 = faces.iter().map(|f| f.area).sum::<f64>().max(f64::MIN_POSITIVE);
    let weight = |k: usize| (faces[k].area / total).max(1e-12);
    for _ in 0..10_000 {
        let mut moved: f64 = 0.0;
        for set in &sets {
            let (mut m, mut r) = (DMat3::ZERO, DVec3::ZERO);
            for &k in set {
                let n = faces[k].normal;
                m += super::pca::outer(n, n) * weight(k);
                r += n * (weight(k) * offsets[k]);
            }
            if m.determinant().abs() < 1e-18 {
                continue;
            }
            let x = m.inverse() * r;
            for &k in set {
                let d = faces[k].normal.dot(x);
                moved = moved.max((d - offsets[k]).abs());
                offsets[k] = d;
            }
        }
        if moved <= 1e-13 * size {
            break;
        }
    }
}

/// A corner's geometry from its faces' planes: (top, edge directions), or `None` when a
/// face is unknown or curved, two neighbouring planes are near parallel, or the point
/// lands farther than `reach` from the measured one.
fn corner_from_planes(c: &BuildingCorner, faces: &[BuildingFace], offsets: &[f64], reach: f64) -> Option<(DVec3, Vec<DVec3>)> {
    let n = c.skeleton.edges.len();
    if c.faces.len() != n || n < 3 {
        return None;
    }
    let mut planes = Vec::with_capacity(n);
    for f in &c.faces {
        let f = (*f)? as usize;
        let face = faces.get(f)?;
        if !face.planar || face.normal == DVec3::ZERO {
            return None;
        }
        planes.push((face.normal, offsets[f]));
    }
    // Edge i lies between faces i − 1 and i.
    let mut dirs = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b) = (planes[(i + n - 1) % n].0, planes[i].0);
        let line = a.cross(b);
        if line.length() < MIN_SINE {
            return None;
        }
        let line = line.normalize();
        dirs.push(if line.dot(c.skeleton.edges[i]) >= 0.0 { line } else { -line });
    }
    // Least-squares point of the planes: (Σ n nᵀ) x = Σ n d.
    let (mut m, mut r) = (DMat3::ZERO, DVec3::ZERO);
    for (nrm, d) in &planes {
        m += super::pca::outer(*nrm, *nrm);
        r += *nrm * *d;
    }
    if m.determinant().abs() < MIN_SINE * MIN_SINE {
        return None;
    }
    let top = m.inverse() * r;
    (top.is_finite() && top.distance(c.skeleton.top) <= reach).then_some((top, dirs))
}

/// Make corners and straight edges agree with the faces' shared planes (module doc).
/// Returns the number of corners changed.
pub fn idealise(corners: &mut [BuildingCorner], edges: &mut [BuildingEdge], faces: &[BuildingFace], offsets: &[f64], tolerance: f64, size: f64) -> usize {
    let ideal: Vec<Option<(DVec3, Vec<DVec3>)>> = corners.iter().map(|c| corner_from_planes(c, faces, offsets, 10.0 * tolerance)).collect();
    let exact = EXACT_RELATIVE * size;
    let deviates = corners.iter().zip(&ideal).any(|(c, i)| match i {
        Some((top, dirs)) => top.distance(c.skeleton.top) > exact || dirs.iter().zip(&c.skeleton.edges).any(|(d, e)| d.distance(*e) > EXACT_RELATIVE),
        None => false,
    });
    if !deviates {
        return 0;
    }
    let mut changed = 0;
    for (c, i) in corners.iter_mut().zip(ideal) {
        if let Some((top, dirs)) = i {
            c.skeleton.top = top;
            c.skeleton.edges = dirs;
            c.from_face_planes = true;
            changed += 1;
        }
    }
    for e in edges.iter_mut() {
        // Its ends at corners are those corners' points.
        for (k, end) in [&mut e.start, &mut e.end].into_iter().enumerate() {
            if let Some(c) = e.corners[k].and_then(|c| corners.get(c as usize)).filter(|c| c.from_face_planes) {
                *end = c.skeleton.top;
            }
        }
        let [fa, fb] = e.faces.map(|f| faces.get(f as usize));
        let (Some(fa), Some(fb)) = (fa, fb) else { continue };
        if e.pieces.len() != 1 || !fa.planar || !fb.planar {
            continue;
        }
        let line = fa.normal.cross(fb.normal);
        if line.length() < MIN_SINE {
            continue;
        }
        let line = line.normalize();
        let p = &mut e.pieces[0];
        let axis = if line.dot(p.axis) >= 0.0 { line } else { -line };
        // The pivot moves onto the planes' line: the point of both planes nearest to it.
        let (da, db) = (offsets[e.faces[0] as usize], offsets[e.faces[1] as usize]);
        let m = DMat3::from_cols(fa.normal, fb.normal, axis).transpose();
        if let Some(pivot) = (m.determinant().abs() > MIN_SINE).then(|| m.inverse() * DVec3::new(da, db, axis.dot(p.pivot))) {
            p.pivot = pivot;
        }
        p.axis = axis;
    }
    changed
}
