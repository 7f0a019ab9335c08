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

use crate::geom::DetMath;
use glam::{DMat3, DVec3};

use super::neighbours::Neighbours;
use super::weld::Welded;
use super::{BuildingCorner, BuildingEdge, BuildingFace, OpenLoop};

/// Agreement (relative to the model's size) below which the measured geometry stands.
pub use crate::tolerance::EXACT_RELATIVE;
/// Smallest sine of the angle between two face planes that still defines their line.
use crate::tolerance::SUB_TOLERANCE as MIN_SINE;

/// Faces within the snap angle of level (floors, flat roofs) or plumb (walls) are kept so:
/// the idealised building's walls are vertical (as §9.1's pyramid fit picks the cube
/// corner for a corner within its snap angle of one).
#[derive(Clone, Copy, PartialEq)]
enum Snap {
    Level,
    Plumb,
    Free,
}

fn snap_of(n: DVec3, snap_angle: f64) -> Snap {
    let s = snap_angle.dsin();
    if n.z.abs() >= (1.0 - s * s).sqrt() {
        Snap::Level
    } else if n.z.abs() <= s {
        Snap::Plumb
    } else {
        Snap::Free
    }
}

/// Area-weighted moments of a face's triangles (each vertex carrying a third of its
/// triangle's area): total weight, first and second moments.
#[derive(Clone, Copy, Default)]
struct Moments {
    w: f64,
    s: DVec3,
    ss: DMat3,
}

impl Moments {
    fn add(&mut self, p: DVec3, w: f64) {
        self.w += w;
        self.s += p * w;
        self.ss += super::pca::outer(p, p) * w;
    }
    fn plus(self, o: Moments) -> Moments {
        Moments {
            w: self.w + o.w,
            s: self.s + o.s,
            ss: self.ss + o.ss,
        }
    }
    fn scaled(self, k: f64) -> Moments {
        Moments {
            w: self.w * k,
            s: self.s * k,
            ss: self.ss * k,
        }
    }
    /// The least-squares plane (n, d) of the weighted points, n on the side of `towards`;
    /// a `Level` face keeps n = ±z, a `Plumb` face keeps n horizontal.
    fn plane(self, towards: DVec3, snap: Snap) -> Option<(DVec3, f64)> {
        if self.w <= 0.0 {
            return None;
        }
        let c = self.s / self.w;
        let cov = self.ss - super::pca::outer(c, c) * self.w;
        let n = match snap {
            Snap::Level => DVec3::Z,
            Snap::Plumb => {
                // Smallest eigenvector of the covariance's horizontal 2×2 block: the largest
                // lies at θ = ½·atan2(2b, a − c), the smallest normal to it.
                let (a, b, c2) = (cov.x_axis.x, cov.x_axis.y, cov.y_axis.y);
                let (sin, cos) = (0.5 * (2.0 * b).datan2(a - c2)).dsin_cos();
                DVec3::new(-sin, cos, 0.0)
            }
            Snap::Free => {
                let (_, v) = super::pca::symmetric_eigen(cov);
                v.col(2).normalize_or_zero()
            }
        };
        let n = if n.dot(towards) < 0.0 { -n } else { n };
        (n != DVec3::ZERO).then(|| (n, n.dot(c)))
    }
}

/// The planes of the idealised building, one per face (`(normal, offset)`, `n·x = d`).
/// A face's plane alone is the area-weighted least-squares plane of its triangles. But
/// where four or more faces meet at a corner, noisy planes do not pass through one point
/// (and with fitted normals kept, offsets alone cannot make them: the pentagon tower's
/// constraints leave only a point). So planes and corner points are fitted together:
/// alternately each face's plane is fitted to its triangles and its corners' points
/// (weight μ relative to the face's own area), and each corner's point is put at the
/// least-squares point of its faces' planes; μ grows from 10⁻² to 10¹² so the planes end
/// passing through their corners (the corners of three faces meet them anyway). Curved
/// faces (`planar: false`) keep their mean normal and take no part.
pub fn idealised_planes(
    mesh: &Welded,
    nb: &Neighbours,
    corners: &[BuildingCorner],
    faces: &[BuildingFace],
    snap_angle: f64,
    tolerance: f64,
) -> Vec<(DVec3, f64)> {
    let snaps: Vec<Snap> = faces
        .iter()
        .map(|f| snap_of(f.normal, snap_angle))
        .collect();
    let mut data = vec![Moments::default(); faces.len()];
    for (t, &reg) in nb.region_of.iter().enumerate() {
        for &v in &mesh.triangles[t] {
            data[reg as usize].add(mesh.positions[v as usize], nb.areas[t] / 3.0);
        }
    }
    let mut planes: Vec<(DVec3, f64)> = faces
        .iter()
        .zip(&data)
        .zip(&snaps)
        .map(|((f, m), &snap)| {
            if f.planar {
                m.plane(f.normal, snap).unwrap_or((f.normal, 0.0))
            } else {
                (f.normal, f.normal.dot(m.s / m.w.max(f64::MIN_POSITIVE)))
            }
        })
        .collect();
    // Faces of one plane (`coplanar`) fit it together, and keep it together below.
    let group = coplanar(
        mesh, nb, faces, &data, &planes, &snaps, snap_angle, tolerance,
    );
    let mut one_plane: Vec<Vec<usize>> = vec![Vec::new(); faces.len()];
    for (f, &g) in group.iter().enumerate() {
        one_plane[g].push(f);
    }
    let joint = |per_face: &[Moments], f: usize| {
        one_plane[f]
            .iter()
            .fold(Moments::default(), |m, &g| m.plus(per_face[g]))
    };
    for f in 0..faces.len() {
        if one_plane[f].len() < 2 || !faces[f].planar {
            continue;
        }
        if let Some(pl) = joint(&data, f).plane(planes[f].0, snaps[f]) {
            for &g in &one_plane[f] {
                planes[g] = pl;
            }
        }
    }
    // Corners whose faces are all known and planar, with their (deduplicated) faces.
    let members: Vec<(usize, Vec<usize>)> = corners
        .iter()
        .enumerate()
        .filter_map(|(i, c)| {
            let mut f: Vec<usize> = c
                .faces
                .iter()
                .map(|f| f.map(|f| f as usize))
                .collect::<Option<_>>()?;
            f.sort_unstable();
            f.dedup();
            (f.len() >= 3 && f.iter().all(|&k| faces.get(k).is_some_and(|x| x.planar)))
                .then_some((i, f))
        })
        .collect();
    if !members.iter().any(|(_, f)| f.len() > 3) {
        return planes; // three planes always meet: nothing to reconcile
    }
    let mut points: Vec<DVec3> = members
        .iter()
        .map(|(i, _)| corners[*i].skeleton.top)
        .collect();
    let normalised: Vec<Moments> = data
        .iter()
        .map(|m| m.scaled(1.0 / m.w.max(f64::MIN_POSITIVE)))
        .collect();
    let mut mu = 1e-2;
    while mu <= 1e12 {
        for _ in 0..30 {
            let mut fit = normalised.clone();
            for ((_, fs), p) in members.iter().zip(&points) {
                for &f in fs {
                    fit[f].add(*p, mu);
                }
            }
            for (f, face) in faces.iter().enumerate() {
                if face.planar && group[f] == f {
                    if let Some(pl) = joint(&fit, f).plane(planes[f].0, snaps[f]) {
                        for &g in &one_plane[f] {
                            planes[g] = pl;
                        }
                    }
                }
            }
            for ((_, fs), p) in members.iter().zip(points.iter_mut()) {
                if let Some(x) = meet(fs.iter().map(|&f| planes[f])) {
                    *p = x;
                }
            }
        }
        mu *= 100.0;
    }
    planes
}

/// Which planar faces lie in one plane of the input, as a representative face per face
/// (the lowest of its group; itself when alone). Two faces of the model that the sharp
/// edges keep apart can still be one plane of the building: the strips of one wall left
/// standing beside a neighbour's lower roofs, or a façade interrupted by a balcony's
/// recess. Fitted alone, each takes its own plane from its own few triangles — two strips
/// of one Rotterdam party wall came out 3.4·10⁻⁴ rad and 4.5·10⁻⁴ m apart — and everything
/// cut by one and built on the other (the open boundary's planes of one missing wall, a
/// field corner on one strip and the cut by the other) disagrees by that much, far above
/// the builder's rounding. They are one plane when the input cannot tell them apart: their
/// normals within the snap angle (as level and plumb are read), and the plane fitted to
/// both (area-weighted, snapped as each is) within the weld tolerance of both faces' own
/// centroids, and of every vertex of theirs beyond what each face's own unevenness already
/// is. A plane apart by more than the weld tolerance is the model's (a façade step of a
/// few centimetres keeps its two planes): the weld already reads points that close as one.
#[allow(clippy::too_many_arguments)]
fn coplanar(
    mesh: &Welded,
    nb: &Neighbours,
    faces: &[BuildingFace],
    data: &[Moments],
    planes: &[(DVec3, f64)],
    snaps: &[Snap],
    snap_angle: f64,
    tolerance: f64,
) -> Vec<usize> {
    let n = faces.len();
    let mut group: Vec<usize> = (0..n).collect();
    let planar: Vec<usize> = (0..n)
        .filter(|&f| faces[f].planar && data[f].w > 0.0)
        .collect();
    let centroid = |f: usize| data[f].s / data[f].w;
    let cos = snap_angle.dcos();
    // The pairs the cheap tests leave (the same snap, normals within the snap angle, each
    // centroid within the tolerance of the other's plane); most models have none.
    let mut pairs = Vec::new();
    for (k, &a) in planar.iter().enumerate() {
        for &b in &planar[k + 1..] {
            let ((na, da), (nb_, db)) = (planes[a], planes[b]);
            if snaps[a] == snaps[b]
                && na.dot(nb_) >= cos
                && (na.dot(centroid(b)) - da).abs() <= tolerance
                && (nb_.dot(centroid(a)) - db).abs() <= tolerance
            {
                pairs.push((a, b));
            }
        }
    }
    if pairs.is_empty() {
        return group;
    }
    let mut wanted = vec![false; n];
    for &(a, b) in &pairs {
        wanted[a] = true;
        wanted[b] = true;
    }
    let mut vertices: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (t, &reg) in nb.region_of.iter().enumerate() {
        if wanted[reg as usize] {
            vertices[reg as usize].extend(mesh.triangles[t]);
        }
    }
    for v in &mut vertices {
        v.sort_unstable();
        v.dedup();
    }
    let residual = |f: usize, (nn, d): (DVec3, f64)| {
        vertices[f]
            .iter()
            .map(|&v| (nn.dot(mesh.positions[v as usize]) - d).abs())
            .fold(0.0, f64::max)
    };
    let own: Vec<f64> = (0..n)
        .map(|f| {
            if wanted[f] {
                residual(f, planes[f])
            } else {
                0.0
            }
        })
        .collect();
    let find = |group: &[usize], mut f: usize| {
        while group[f] != f {
            f = group[f];
        }
        f
    };
    for (a, b) in pairs {
        let Some(pl) = data[a].plus(data[b]).plane(planes[a].0, snaps[a]) else {
            continue;
        };
        let near = |f: usize| {
            (pl.0.dot(centroid(f)) - pl.1).abs() <= tolerance
                && residual(f, pl) <= own[f] + tolerance
        };
        if near(a) && near(b) {
            let (ra, rb) = (find(&group, a), find(&group, b));
            group[ra.max(rb)] = ra.min(rb);
        }
    }
    let mut groups: Vec<Vec<usize>> = vec![Vec::new(); n];
    for f in 0..n {
        groups[find(&group, f)].push(f);
    }
    // Joined pair by pair, a group is one plane only if its joint plane is near every
    // member; otherwise its faces stay apart.
    let mut out: Vec<usize> = (0..n).collect();
    for (r, members) in groups.iter().enumerate() {
        if members.len() < 2 {
            continue;
        }
        let m = members
            .iter()
            .fold(Moments::default(), |m, &f| m.plus(data[f]));
        let Some(pl) = m.plane(planes[r].0, snaps[r]) else {
            continue;
        };
        if members.iter().all(|&f| {
            (pl.0.dot(centroid(f)) - pl.1).abs() <= tolerance
                && residual(f, pl) <= own[f] + tolerance
        }) {
            for &f in members {
                out[f] = r;
            }
        }
    }
    out
}

/// Per face, how far its own vertices lie from its fitted plane (0 for a curved face):
/// the face's unevenness, which `idealise` lets a corner move by (amplified by how
/// sharply its planes meet).
pub fn plane_residuals(
    mesh: &Welded,
    nb: &Neighbours,
    faces: &[BuildingFace],
    fitted: &[(DVec3, f64)],
) -> Vec<f64> {
    let mut out = vec![0.0f64; faces.len()];
    for (t, &reg) in nb.region_of.iter().enumerate() {
        let f = reg as usize;
        if !faces.get(f).is_some_and(|x| x.planar) {
            continue;
        }
        let (n, d) = fitted[f];
        for &v in &mesh.triangles[t] {
            out[f] = out[f].max((n.dot(mesh.positions[v as usize]) - d).abs());
        }
    }
    out
}

/// Least-squares point of planes: (Σ n nᵀ) x = Σ n d.
fn meet(planes: impl Iterator<Item = (DVec3, f64)>) -> Option<DVec3> {
    let (mut m, mut r) = (DMat3::ZERO, DVec3::ZERO);
    for (n, d) in planes {
        m += super::pca::outer(n, n);
        r += n * d;
    }
    (m.determinant().abs() >= MIN_SINE * MIN_SINE)
        .then(|| m.inverse() * r)
        .filter(|x| x.is_finite())
}

/// A corner's geometry from its faces' planes: (top, edge directions), or `None` when a
/// face is unknown or curved, two neighbouring planes are near parallel, or the point
/// lands farther from the measured one than `reach` or than its faces' unevenness can
/// account for: each face's vertices lie up to ρ from its plane, so a point that close to
/// each of k planes lies up to √k·ρ / σ from where they meet, σ the smallest singular
/// value of their normals (how sharply they meet: 1 for a box corner, small for the
/// shallow ridge of a hipped roof).
fn corner_from_planes(
    c: &BuildingCorner,
    faces: &[BuildingFace],
    fitted: &[(DVec3, f64)],
    residuals: &[f64],
    reach: f64,
) -> Option<(DVec3, Vec<DVec3>)> {
    let n = c.skeleton.edges.len();
    if c.faces.len() != n || n < 3 {
        return None;
    }
    let mut planes = Vec::with_capacity(n);
    for f in &c.faces {
        let f = (*f)? as usize;
        let face = faces.get(f)?;
        if !face.planar || fitted[f].0 == DVec3::ZERO {
            return None;
        }
        planes.push(fitted[f]);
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
        dirs.push(if line.dot(c.skeleton.edges[i]) >= 0.0 {
            line
        } else {
            -line
        });
    }
    // The planes meet in one point (to rounding) when `idealised_planes` reconciled them.
    let top = meet(planes.iter().copied())?;
    let off = planes
        .iter()
        .map(|(n, d)| (n.dot(top) - d).abs())
        .fold(0.0, f64::max);
    let uneven = c
        .faces
        .iter()
        .filter_map(|f| residuals.get((*f)? as usize))
        .fold(0.0, |a: f64, &b| a.max(b));
    let normals = planes
        .iter()
        .fold(DMat3::ZERO, |m, (n, _)| m + super::pca::outer(*n, *n));
    let sigma = super::pca::symmetric_eigen(normals).0[2].max(0.0).sqrt();
    let allowed = if sigma >= MIN_SINE {
        reach.max((planes.len() as f64).sqrt() * uneven / sigma)
    } else {
        reach
    };
    (off <= EXACT_RELATIVE * reach.max(1.0) && top.distance(c.skeleton.top) <= allowed)
        .then_some((top, dirs))
}

/// A corner with a curved face among its faces (a vault, a bent wall) and planar ones:
/// no point of planes stands for it, but its planar faces still are planes of the building,
/// and the sweeps of its edges run in them. Its top moves onto its planar faces' planes
/// (the nearest such point to the measured one: onto one plane, onto two planes' line, or
/// where three or more meet), no farther than `reach`; an edge between two planar faces
/// takes their planes' line, an edge beside one planar face the measured direction laid
/// into that plane (the nearest direction in it), an edge between two curved faces stays.
/// Kept measured, the fitted pyramid's edge along a bent wall's foot rose 1.1·10⁻³ rad from
/// the level ground, and the section carried along it drifted 7.6 mm off the ground's
/// plane over the wall's 7 m piece: the ground's loop was refused as not planar (Rotterdam
/// 71B60053). `None` when every face is planar (`corner_from_planes` decides) or none is.
fn corner_beside_curved(
    c: &BuildingCorner,
    faces: &[BuildingFace],
    fitted: &[(DVec3, f64)],
    facets: &Facets,
    reach: f64,
) -> Option<(DVec3, Vec<DVec3>)> {
    let n = c.skeleton.edges.len();
    if c.faces.len() != n || n < 3 || c.edges.len() != n {
        return None;
    }
    let planar = |f: Option<u32>| {
        let f = f? as usize;
        let face = faces.get(f)?;
        (face.planar && fitted[f].0 != DVec3::ZERO).then_some(fitted[f])
    };
    if c.faces.iter().all(|&f| planar(f).is_some()) {
        return None;
    }
    // Face i lies between edges i and i + 1; a curved one is read as its facet along
    // either of them where it has one (`facets_along`).
    let plane_of = |i: usize| {
        let f = c.faces[i];
        planar(f).or_else(|| {
            let f = f?;
            facets
                .get(&(f, c.edges[i]))
                .or_else(|| facets.get(&(f, c.edges[(i + 1) % n])))
                .copied()
        })
    };
    let planes: Vec<Option<(DVec3, f64)>> = (0..n).map(plane_of).collect();
    let known: Vec<(DVec3, f64)> = planes.iter().flatten().copied().collect();
    if known.is_empty() {
        return None;
    }
    let mut dirs = Vec::with_capacity(n);
    for i in 0..n {
        let e = c.skeleton.edges[i];
        let d = match (planes[(i + n - 1) % n], planes[i]) {
            (Some((a, _)), Some((b, _))) => {
                let line = a.cross(b);
                if line.length() < MIN_SINE {
                    return None;
                }
                line.normalize()
            }
            (Some((a, _)), None) | (None, Some((a, _))) => (e - a * a.dot(e)).normalize_or_zero(),
            (None, None) => e,
        };
        if d == DVec3::ZERO {
            return None;
        }
        dirs.push(if d.dot(e) >= 0.0 { d } else { -d });
    }
    // The point nearest the measured top on every planar face's plane: the top moved by
    // Σ λ_k n_k with the λ solving (n_j·n_k) λ = d_j − n_j·top (least squares for more
    // than three planes, which `meet` then gives).
    let top = c.skeleton.top;
    let moved = match known[..] {
        [(a, d)] => top - a * (a.dot(top) - d),
        [(a, da), (b, db)] => {
            let g = DMat3::from_cols(
                DVec3::new(a.dot(a), a.dot(b), 0.0),
                DVec3::new(a.dot(b), b.dot(b), 0.0),
                DVec3::Z,
            );
            if g.determinant().abs() < MIN_SINE * MIN_SINE {
                return None;
            }
            let l = g.inverse() * DVec3::new(da - a.dot(top), db - b.dot(top), 0.0);
            top + a * l.x + b * l.y
        }
        _ => meet(known.iter().copied())?,
    };
    (moved.is_finite() && moved.distance(top) <= reach).then_some((moved, dirs))
}

/// Per (curved face, straight edge of it beside a planar face): the plane of the curved
/// face's triangles along that edge (`facets_along`).
pub type Facets = std::collections::BTreeMap<(u32, u32), (DVec3, f64)>;

/// The facet a curved face has along each straight edge it shares with a planar face: the
/// area-weighted plane of its triangles with a side on the edge (two vertices within the
/// extraction's collinearity of the edge's line), when they all lie within `planar_angle`
/// of it (kept level or plumb within the snap angle, as the faces' planes are). A vault's
/// springing or a bent wall's straight end is a line of the building's
/// planes, but the curved face has no plane: each corner at the edge's ends read the face
/// from its own fitted directions, the two corners saw it at angles up to 10⁻⁴ rad apart
/// (the noisy hall, Rotterdam 71B60053), and the edge's strip between their sections was
/// up to 10⁻⁴ m off planar. Read as this one facet, both corners see the same face along the
/// edge (`corner_beside_curved`).
pub fn facets_along(
    mesh: &Welded,
    nb: &Neighbours,
    edges: &[BuildingEdge],
    faces: &[BuildingFace],
    collinear: f64,
    planar_angle: f64,
    snap_angle: f64,
) -> Facets {
    let mut out = Facets::new();
    for (ei, e) in edges.iter().enumerate() {
        let [piece] = &e.pieces[..] else {
            continue;
        };
        let [fa, fb] = e.faces.map(|f| faces.get(f as usize).map(|x| x.planar));
        let curved = match (fa, fb) {
            (Some(true), Some(false)) => e.faces[1],
            (Some(false), Some(true)) => e.faces[0],
            _ => continue,
        };
        let half = 0.5 * piece.length + collinear;
        let on_edge = |p: DVec3| {
            let r = p - piece.pivot;
            let along = r.dot(piece.axis);
            along.abs() <= half && (r - piece.axis * along).length() <= collinear
        };
        let mut m = Moments::default();
        let mut normals = Vec::new();
        for (t, &reg) in nb.region_of.iter().enumerate() {
            if reg != curved {
                continue;
            }
            let pts = mesh.triangles[t].map(|v| mesh.positions[v as usize]);
            if pts.iter().filter(|&&p| on_edge(p)).count() < 2 {
                continue;
            }
            for p in pts {
                m.add(p, nb.areas[t] / 3.0);
            }
            normals.push(nb.normals[t]);
        }
        // Oriented as its own triangles face (the curved face's mean normal may lie
        // square to the facet: a vault's side wall).
        let towards = normals.iter().copied().sum::<DVec3>();
        // Level or plumb when within the snap angle of it, as a planar face's plane is.
        let snap = snap_of(towards.normalize_or_zero(), snap_angle);
        let Some((n, d)) = m.plane(towards, snap) else {
            continue;
        };
        let cos = planar_angle.dcos();
        if !normals.is_empty() && normals.iter().all(|t| t.dot(n) >= cos) {
            out.insert((curved, ei as u32), (n, d));
        }
    }
    out
}

/// The model's scales `idealise` works to.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// The extraction's weld tolerance.
    pub tolerance: f64,
    /// The model's size (`BuildingSkeleton::size`).
    pub size: f64,
    /// The largest angle between a planar face's triangles and its mean normal (a tenth
    /// of the sharp angle): the pieces of an edge between two planar faces may turn by it.
    pub planar_angle: f64,
}

/// Make corners, straight edges and planar faces agree with the idealised planes
/// (module doc); a model that already agrees keeps its measured geometry. Returns the
/// number of corners changed.
#[allow(clippy::too_many_arguments)]
pub fn idealise(
    corners: &mut [BuildingCorner],
    edges: &mut [BuildingEdge],
    faces: &mut [BuildingFace],
    fitted: &[(DVec3, f64)],
    facets: &Facets,
    residuals: &[f64],
    limits: Limits,
    open_loops: &mut [OpenLoop],
) -> usize {
    let Limits {
        tolerance,
        size,
        planar_angle,
    } = limits;
    let ideal: Vec<Option<(DVec3, Vec<DVec3>)>> = corners
        .iter()
        .map(|c| {
            corner_from_planes(c, faces, fitted, residuals, 10.0 * tolerance)
                .or_else(|| corner_beside_curved(c, faces, fitted, facets, 10.0 * tolerance))
        })
        .collect();
    let exact = EXACT_RELATIVE * size;
    let deviates = corners.iter().zip(&ideal).any(|(c, i)| match i {
        Some((top, dirs)) => {
            top.distance(c.skeleton.top) > exact
                || dirs
                    .iter()
                    .zip(&c.skeleton.edges)
                    .any(|(d, e)| d.distance(*e) > EXACT_RELATIVE)
        }
        None => false,
    });
    for (f, p) in faces.iter_mut().zip(fitted) {
        f.offset = if deviates && f.planar {
            p.1
        } else {
            f.normal.dot(p.0) * p.1
        };
    }
    if !deviates {
        return 0;
    }
    for (f, p) in faces.iter_mut().zip(fitted) {
        if f.planar {
            f.normal = p.0;
        }
    }
    let mut changed = 0;
    // The open ends of merged edges: (measured end, the edge's pivot and axis).
    let mut lines: Vec<(DVec3, DVec3, DVec3)> = Vec::new();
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
            if let Some(c) = e.corners[k]
                .and_then(|c| corners.get(c as usize))
                .filter(|c| c.from_face_planes)
            {
                *end = c.skeleton.top;
            }
        }
        let [fa, fb] = e.faces.map(|f| faces.get(f as usize));
        let (Some(fa), Some(fb)) = (fa, fb) else {
            continue;
        };
        if fa.planar != fb.planar {
            // A curved edge of a planar face (a gable's arc under a vault, a bent wall's
            // foot on the ground) lies in that face's plane: its pieces are laid into it
            // (axis and pivot), so its section, carried through the mitres, turns about
            // the plane's normal only and arrives at the far corner as that corner's own
            // section; left as fitted, the noisy hall's arcs twisted it by 10⁻⁴ m.
            let p = if fa.planar { fa } else { fb };
            let len = p.normal.length();
            if e.pieces.len() > 1 && len > MIN_SINE {
                let (n, d) = (p.normal / len, p.offset / len);
                for piece in &mut e.pieces {
                    let axis = (piece.axis - n * n.dot(piece.axis)).normalize_or_zero();
                    if axis != DVec3::ZERO {
                        piece.axis = axis;
                    }
                    piece.pivot -= n * (n.dot(piece.pivot) - d);
                }
            }
            continue;
        }
        if !fa.planar || !fb.planar {
            continue;
        }
        let line = fa.normal.cross(fb.normal);
        if line.length() < MIN_SINE {
            continue;
        }
        let line = line.normalize();
        // Two planes meet in one line: an edge of several pieces between two planar faces
        // (its pieces a few degrees apart, within what the faces' planarity allows) is one
        // straight piece of the idealised building. Kept as measured, the section carried
        // along each piece's own fitted line left the faces' planes (6 mm over 3 m on a
        // Rotterdam eave) and the faces' loops were not planar.
        let merged = e.pieces.len() > 1;
        if merged {
            let cos = planar_angle.dcos();
            if !e.pieces.iter().all(|p| p.axis.dot(line).abs() >= cos) {
                continue;
            }
            // The measured chain moves onto the line only as far as a corner's point may
            // (`corner_from_planes`' reach, ten weld tolerances), not as far as its faces'
            // unevenness: the chain's vertices are its faces' vertices, so their unevenness
            // always accounts for the bend. Farther, the bend is the model's and the edge
            // stays curved (on a Rotterdam house a chain 9 cm off the planes' line at its
            // open end ran nearly along the open boundary, and moving the end bent it).
            let allowed = 10.0 * tolerance;
            let m = DMat3::from_cols(fa.normal, fb.normal, line).transpose();
            let Some(inv) = (m.determinant().abs() > MIN_SINE).then(|| m.inverse()) else {
                continue;
            };
            let off_line =
                |q: DVec3| q.distance(inv * DVec3::new(fa.offset, fb.offset, line.dot(q)));
            let open_ends = (0..2).filter(|&k| e.corners[k].is_none()).map(|k| {
                if k == 0 {
                    e.start
                } else {
                    e.end
                }
            });
            let chain = e.pieces.iter().flat_map(|p| {
                let h = p.axis * (0.5 * p.length);
                [p.pivot - h, p.pivot + h]
            });
            if !chain.chain(open_ends).all(|q| off_line(q) <= allowed) {
                continue;
            }
            let length: f64 = e.pieces.iter().map(|p| p.length).sum();
            let pivot = e.pieces.iter().map(|p| p.pivot * p.length).sum::<DVec3>()
                / length.max(f64::MIN_POSITIVE);
            let merged = super::EdgePiece {
                pivot,
                axis: e.pieces[0].axis,
                length,
                segments: e.pieces.iter().map(|p| p.segments).sum(),
            };
            e.pieces = vec![merged];
        }
        let p = &mut e.pieces[0];
        let axis = if line.dot(p.axis) >= 0.0 { line } else { -line };
        // The pivot moves onto the planes' line: the point of both planes nearest to it.
        let m = DMat3::from_cols(fa.normal, fb.normal, axis).transpose();
        if m.determinant().abs() > MIN_SINE {
            p.pivot = m.inverse() * DVec3::new(fa.offset, fb.offset, axis.dot(p.pivot));
        }
        p.axis = axis;
        if merged {
            lines.extend(
                (0..2)
                    .filter(|&k| e.corners[k].is_none())
                    .map(|k| (if k == 0 { e.start } else { e.end }, p.pivot, p.axis)),
            );
        }
    }
    // A merged edge's open end was the measured vertex, off the planes' line by the pieces'
    // bend (up to ten weld tolerances, above): it moves to the point nearest to the lines of the
    // merged edges ending there, and every edge end and open loop vertex at that vertex
    // moves with it, so the building reads one point from the edge's sweep and the loop's
    // way round the boundary alike.
    let mut ends: Vec<(DVec3, DMat3, DVec3, f64)> = Vec::new();
    for (at, pivot, axis) in lines {
        // Least squares over the lines: Σ (I − a aᵀ) x = Σ (I − a aᵀ) p.
        let m = DMat3::IDENTITY - super::pca::outer(axis, axis);
        match ends.iter_mut().find(|x| x.0 == at) {
            Some(x) => {
                x.1 += m;
                x.2 += m * pivot;
                x.3 += 1.0;
            }
            None => ends.push((at, m, m * pivot, 1.0)),
        }
    }
    for (at, m, rhs, count) in ends {
        let onto = if count > 1.0 && m.determinant().abs() > MIN_SINE {
            m.inverse() * rhs
        } else {
            // One line (or parallel ones): the point nearest to the measured end.
            at - (m * at - rhs) / count
        };
        for q in open_loops
            .iter_mut()
            .flat_map(|l| l.points.iter_mut())
            .filter(|q| **q == at)
        {
            *q = onto;
        }
        for e in edges.iter_mut() {
            for k in 0..2 {
                let end = if k == 0 { &mut e.start } else { &mut e.end };
                if e.corners[k].is_none() && *end == at {
                    *end = onto;
                }
            }
        }
    }
    changed
}

#[cfg(test)]
mod tests {
    use super::*;

    fn moments(points: &[DVec3]) -> Moments {
        let mut m = Moments::default();
        for p in points {
            m.add(*p, 1.0);
        }
        m
    }

    #[test]
    fn a_plumb_face_keeps_a_horizontal_normal_through_its_points() {
        // A wall 0.01 rad off plumb: its plumb plane is the vertical least-squares plane.
        let (s, c) = 0.5f64.dsin_cos(); // wall direction in plan
        let along = DVec3::new(c, s, 0.0);
        let out = DVec3::new(-s, c, 0.0);
        let pts: Vec<DVec3> = [(0.0, 0.0), (4.0, 0.0), (0.0, 3.0), (4.0, 3.0)]
            .iter()
            .map(|&(u, z)| out * 2.0 + along * u + DVec3::Z * z + out * (0.01 * (z - 1.5)))
            .collect();
        let (n, d) = moments(&pts).plane(out, Snap::Plumb).unwrap();
        assert!(n.z == 0.0 && (n - out).length() < 1e-12, "{n}");
        assert!((d - 2.0).abs() < 1e-12, "{d}");
        let (n, _) = moments(&pts).plane(out, Snap::Free).unwrap();
        assert!((n.z.abs() - 0.01).abs() < 1e-4, "{n}"); // free: the tilt stays
    }
}
