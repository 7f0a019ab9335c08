//! Repair of the soup before any topology (§3.1, §9.1 Fig. 9.2–9.3): vertices of
//! different meshes within the tolerance become one vertex (this closes cracks), then
//! degenerate and duplicated triangles go, then T-junctions (a vertex lying on another
//! triangle's open edge) split that edge, so that neighbouring faces share edges.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use glam::DVec3;

use super::CRACK_FACTOR;

/// A small multiplicative hasher for integer grid keys (lookups only; nothing is ever
/// iterated in hash order, so output stays deterministic).
#[derive(Default)]
pub struct GridHasher(u64);

impl Hasher for GridHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        // An `[i64; 3]` key arrives as its 24 bytes: mix 8 at a time.
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut word = [0u8; 8];
            word.copy_from_slice(c);
            self.write_u64(u64::from_le_bytes(word));
        }
        for &b in chunks.remainder() {
            self.write_u64(b as u64);
        }
    }
    fn write_i64(&mut self, i: i64) {
        self.write_u64(i as u64);
    }
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

pub type GridMap<V> = HashMap<[i64; 3], V, BuildHasherDefault<GridHasher>>;

pub fn cell_of(p: DVec3, size: f64) -> [i64; 3] {
    [
        (p.x / size).floor() as i64,
        (p.y / size).floor() as i64,
        (p.z / size).floor() as i64,
    ]
}

/// The mesh after repair: welded vertices and triangles that share edges.
#[derive(Debug, Clone, Default)]
pub struct Welded {
    pub positions: Vec<DVec3>,
    pub triangles: Vec<[u32; 3]>,
    /// Per triangle, the soup triangle it comes from.
    pub source: Vec<u32>,
    pub stats: RepairStats,
}

#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct RepairStats {
    /// Soup vertices merged into another within the tolerance (§9.1 Fig. 9.2).
    pub vertices_welded: usize,
    /// Vertex clusters on open edges of different polygons welded across a crack wider
    /// than the tolerance (up to `CRACK_FACTOR` × it).
    pub cracks_closed: usize,
    pub degenerate_triangles: usize,
    pub duplicate_triangles: usize,
    /// Open edges split at a vertex of another triangle lying on them.
    pub t_junctions: usize,
    /// Triangles flipped to make the orientation consistent (§3.1).
    pub triangles_flipped: usize,
    pub pieces: usize,
    pub closed_pieces: usize,
    /// Edges with more than two triangles (not used for orientation or sharp edges).
    pub non_manifold_edges: usize,
    /// Open loops at the model's lowest level closed by a ground polygon (a model without
    /// its ground surface).
    pub grounds_closed: usize,
}

fn find(parent: &mut [u32], mut i: u32) -> u32 {
    while parent[i as usize] != i {
        let p = parent[parent[i as usize] as usize];
        parent[i as usize] = p;
        i = p;
    }
    i
}

/// Weld, clean and split the soup (`positions`, `triangles`, and per triangle its source
/// polygon `polygon_of`) with tolerance `tol` (metres).
pub fn repair(positions: &[DVec3], triangles: &[[u32; 3]], polygon_of: &[u32], tol: f64) -> Welded {
    let mut stats = RepairStats::default();
    // 1. Weld: union of vertex pairs closer than tol, then across cracks (below).
    let n = positions.len();
    let mut parent: Vec<u32> = (0..n as u32).collect();
    union_within(positions, 0..n as u32, tol, &mut parent, |_, _| true);
    stats.cracks_closed = close_cracks(positions, triangles, polygon_of, tol, &mut parent);
    // New vertex ids in order of first use by a triangle; position = mean of the cluster.
    let mut new_id = vec![u32::MAX; n];
    let mut sum: Vec<DVec3> = Vec::new();
    let mut count: Vec<u32> = Vec::new();
    let mut used = vec![false; n];
    for t in triangles {
        for &v in t {
            used[v as usize] = true;
        }
    }
    for v in 0..n {
        if !used[v] {
            continue;
        }
        let r = find(&mut parent, v as u32) as usize;
        if new_id[r] == u32::MAX {
            new_id[r] = sum.len() as u32;
            sum.push(DVec3::ZERO);
            count.push(0);
        }
        let id = new_id[r] as usize;
        if v != r {
            new_id[v] = new_id[r];
        }
        sum[id] += positions[v];
        count[id] += 1;
    }
    let welded_positions: Vec<DVec3> = sum
        .iter()
        .zip(&count)
        .map(|(s, &c)| *s / c as f64)
        .collect();
    stats.vertices_welded = count.iter().map(|&c| c as usize - 1).sum();

    // 2. Degenerate (a repeated vertex, or no height above its longest edge to the weld's
    //    precision) and duplicate (the same three vertices, in either winding) triangles
    //    go; the first one stays. A triangle whose apex lies within the weld tolerance of
    //    its longest edge is a cap of the input's precision: its apex is a T-junction on
    //    that edge (step 3 splits the triangle across it there), not a face of the model —
    //    left, a 17.8 m cap 0.26 mm high on a Rotterdam ground made a "face" of its own
    //    and two spurious corners refused as slivers.
    let mut tris: Vec<([u32; 3], u32)> = Vec::with_capacity(triangles.len());
    for (k, t) in triangles.iter().enumerate() {
        let t = t.map(|v| new_id[find(&mut parent, v) as usize]);
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || too_thin(&welded_positions, t, tol) {
            stats.degenerate_triangles += 1;
            continue;
        }
        tris.push((t, k as u32));
    }
    // A polygon with the same welded vertices as an earlier one is a duplicate even when
    // it was triangulated differently (e.g. written in the opposite winding).
    let mut polygon_vertices: Vec<(u32, u32)> = tris
        .iter()
        .flat_map(|(t, k)| {
            let p = polygon_of.get(*k as usize).copied().unwrap_or(*k);
            t.map(|v| (p, v))
        })
        .collect();
    polygon_vertices.sort_unstable();
    polygon_vertices.dedup();
    let mut polygons: Vec<(Vec<u32>, u32)> = Vec::new();
    for &(p, v) in &polygon_vertices {
        match polygons.last_mut() {
            Some((vs, q)) if *q == p => vs.push(v),
            _ => polygons.push((vec![v], p)),
        }
    }
    polygons.sort_unstable();
    let mut duplicate_polygon: Vec<u32> = polygons
        .windows(2)
        .filter(|w| w[0].0 == w[1].0)
        .map(|w| w[1].1)
        .collect();
    duplicate_polygon.sort_unstable();
    if !duplicate_polygon.is_empty() {
        let before = tris.len();
        tris.retain(|(_, k)| {
            let p = polygon_of.get(*k as usize).copied().unwrap_or(*k);
            duplicate_polygon.binary_search(&p).is_err()
        });
        stats.duplicate_triangles += before - tris.len();
    }
    let mut keyed: Vec<([u32; 3], u32)> = tris
        .iter()
        .enumerate()
        .map(|(i, (t, _))| {
            let mut s = *t;
            s.sort_unstable();
            (s, i as u32)
        })
        .collect();
    keyed.sort_unstable();
    let mut keep = vec![true; tris.len()];
    for w in keyed.windows(2) {
        if w[0].0 == w[1].0 {
            keep[w[1].1 as usize] = false;
            stats.duplicate_triangles += 1;
        }
    }
    let mut out = Welded {
        positions: welded_positions,
        ..Welded::default()
    };
    for (i, (t, k)) in tris.into_iter().enumerate() {
        if keep[i] {
            out.triangles.push(t);
            out.source.push(k);
        }
    }
    // 3. T-junctions, a few passes (a triangle with vertices on two edges needs two); then
    //    across cracks, a vertex of one polygon within `CRACK_FACTOR` × tol of another
    //    polygon's open edge (the crack's other side has no vertex there to weld to).
    for (radius, across) in [(tol, None), (CRACK_FACTOR * tol, Some(polygon_of))] {
        for _pass in 0..3 {
            let split = split_t_junctions(&mut out, radius, across);
            stats.t_junctions += split;
            if split == 0 {
                break;
            }
        }
    }
    out.stats = stats;
    out
}

/// Union every pair of the vertices `which` closer than `radius` for which `allow(ri, rj)`
/// holds (called with the two vertices' current roots). Grid of cell size
/// 2·radius: a point's partners lie in the 2×2×2 cells on its side of its own cell. Cells
/// hold linked lists (`head` per cell, `next` per vertex) so that no cell allocates.
fn union_within(
    positions: &[DVec3],
    which: impl Iterator<Item = u32> + Clone,
    radius: f64,
    parent: &mut [u32],
    mut allow: impl FnMut(u32, u32) -> bool,
) {
    let cell = 2.0 * radius;
    let mut head: GridMap<u32> = GridMap::default();
    head.reserve(which.clone().count());
    let mut next = vec![u32::MAX; positions.len()];
    for i in which {
        let p = positions[i as usize];
        let c = cell_of(p, cell);
        let side = |k: usize, x: f64| {
            if x - c[k] as f64 * cell < radius {
                -1
            } else {
                1
            }
        };
        let s = [side(0, p.x), side(1, p.y), side(2, p.z)];
        for dx in [0, s[0]] {
            for dy in [0, s[1]] {
                for dz in [0, s[2]] {
                    let mut j = head
                        .get(&[c[0] + dx, c[1] + dy, c[2] + dz])
                        .copied()
                        .unwrap_or(u32::MAX);
                    while j != u32::MAX {
                        if positions[j as usize].distance_squared(p) <= radius * radius {
                            let (ri, rj) = (find(parent, i), find(parent, j));
                            if ri != rj && allow(ri, rj) {
                                let (lo, hi) = (ri.min(rj), ri.max(rj));
                                parent[hi as usize] = lo;
                            }
                        }
                        j = next[j as usize];
                    }
                }
            }
        }
        let h = head.entry(c).or_insert(u32::MAX);
        next[i as usize] = *h;
        *h = i;
    }
}

/// Close cracks (our reading of §9.1 Fig. 9.2's "vertex pairs, belonging to different
/// meshes, within a predefined threshold" for a soup whose patches were moved apart by more
/// than the weld tolerance): after the weld, a cluster with an open edge is welded to any
/// other within `CRACK_FACTOR` × the tolerance, but only where the two share no source
/// polygon, so no polygon loses an edge of its own and a real boundary's short edges stay;
/// two clusters that are both closed already stay apart.
/// Returns the number of unions made.
fn close_cracks(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    polygon_of: &[u32],
    tol: f64,
    parent: &mut [u32],
) -> usize {
    let welded: Vec<[u32; 3]> = triangles
        .iter()
        .map(|t| t.map(|v| find(parent, v)))
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
        .collect();
    let mut open_root = vec![false; positions.len()];
    for (a, b, _, _) in open_edges(&welded) {
        open_root[a as usize] = true;
        open_root[b as usize] = true;
    }
    if !open_root.iter().any(|&o| o) {
        return 0;
    }
    // per root: its source polygons (sorted, small)
    let mut polygons: Vec<Vec<u32>> = vec![Vec::new(); positions.len()];
    for (k, t) in triangles.iter().enumerate() {
        let poly = polygon_of.get(k).copied().unwrap_or(k as u32);
        for &v in t {
            let r = find(parent, v) as usize;
            if let Err(at) = polygons[r].binary_search(&poly) {
                polygons[r].insert(at, poly);
            }
        }
    }
    // a cluster on an open edge may take any vertex of another polygon: the crack's other
    // side can be closed already elsewhere (a duplicated patch welded along three sides)
    let mut unions = 0;
    union_within(
        positions,
        0..positions.len() as u32,
        CRACK_FACTOR * tol,
        parent,
        |ri, rj| {
            let (ri, rj) = (ri as usize, rj as usize);
            if !(open_root[ri] || open_root[rj]) {
                return false;
            }
            let (a, b) = (&polygons[ri], &polygons[rj]);
            if a.iter().any(|p| b.binary_search(p).is_ok()) {
                return false;
            }
            let (lo, hi) = (ri.min(rj), ri.max(rj));
            let moved = std::mem::take(&mut polygons[hi]);
            for p in moved {
                if let Err(at) = polygons[lo].binary_search(&p) {
                    polygons[lo].insert(at, p);
                }
            }
            open_root[lo] = true;
            unions += 1;
            true
        },
    );
    unions
}

/// No height above its longest edge beyond the weld tolerance (module doc, step 2).
fn too_thin(p: &[DVec3], t: [u32; 3], tol: f64) -> bool {
    let [a, b, c] = t.map(|i| p[i as usize]);
    let longest = (b - a).length().max((c - b).length()).max((a - c).length());
    let twice_area = (b - a).cross(c - a).length();
    twice_area <= tol * longest
}

/// Open edges (used by one triangle) sorted: (min, max, triangle, position in triangle).
pub fn open_edges(triangles: &[[u32; 3]]) -> Vec<(u32, u32, u32, u8)> {
    // One u64 key per half-edge (min << 32 | max) and its place (triangle × 3 + k).
    let mut edges: Vec<(u64, u32)> = Vec::with_capacity(triangles.len() * 3);
    for (t, tri) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (tri[k], tri[(k + 1) % 3]);
            edges.push((
                ((a.min(b) as u64) << 32) | a.max(b) as u64,
                (t * 3 + k) as u32,
            ));
        }
    }
    edges.sort_unstable();
    let mut open = Vec::new();
    let mut i = 0;
    while i < edges.len() {
        let mut j = i + 1;
        while j < edges.len() && edges[j].0 == edges[i].0 {
            j += 1;
        }
        if j - i == 1 {
            let (key, place) = edges[i];
            open.push(((key >> 32) as u32, key as u32, place / 3, (place % 3) as u8));
        }
        i = j;
    }
    open
}

/// A triangle, the position of its edge to split, and the inner vertices by parameter.
type EdgeSplit = (u32, u8, Vec<(f64, u32)>);

/// Split every open edge at the open-edge vertices that lie on it (within tol, strictly
/// inside). With `across` (the soup triangles' polygons), only at vertices of no polygon of
/// the edge's own triangle. Returns the number of vertices inserted.
fn split_t_junctions(mesh: &mut Welded, tol: f64, across: Option<&[u32]>) -> usize {
    let open = open_edges(&mesh.triangles);
    if open.is_empty() {
        return 0;
    }
    let polygon = |t: usize| {
        let src = mesh.source[t] as usize;
        across.map(|a| a.get(src).copied().unwrap_or(src as u32))
    };
    // per vertex its polygons, when asked
    let mut polygons_of: HashMap<u32, Vec<u32>> = HashMap::new();
    if across.is_some() {
        for (t, tri) in mesh.triangles.iter().enumerate() {
            for &v in tri {
                if let Some(poly) = polygon(t) {
                    let list = polygons_of.entry(v).or_default();
                    if !list.contains(&poly) {
                        list.push(poly);
                    }
                }
            }
        }
    }
    let p = &mesh.positions;
    let mut vertices: Vec<u32> = open.iter().flat_map(|e| [e.0, e.1]).collect();
    vertices.sort_unstable();
    vertices.dedup();
    let mean_len = open
        .iter()
        .map(|e| p[e.0 as usize].distance(p[e.1 as usize]))
        .sum::<f64>()
        / open.len() as f64;
    let cell = mean_len.max(tol * 4.0);
    let mut grid: GridMap<Vec<u32>> = GridMap::default();
    for &v in &vertices {
        grid.entry(cell_of(p[v as usize], cell))
            .or_default()
            .push(v);
    }
    // Per triangle: the edge (position k) to split and its inner vertices by parameter.
    let mut splits: Vec<EdgeSplit> = Vec::new();
    for &(a, b, t, k) in &open {
        let (pa, pb) = (p[a as usize], p[b as usize]);
        let d = pb - pa;
        let len2 = d.length_squared();
        let lo = cell_of(pa.min(pb) - DVec3::splat(tol), cell);
        let hi = cell_of(pa.max(pb) + DVec3::splat(tol), cell);
        let cells = (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1);
        if cells > 1_000_000 {
            continue; // an absurdly long edge against a fine grid: leave it open
        }
        let mut inner: Vec<(f64, u32)> = Vec::new();
        for x in lo[0]..=hi[0] {
            for y in lo[1]..=hi[1] {
                for z in lo[2]..=hi[2] {
                    let Some(list) = grid.get(&[x, y, z]) else {
                        continue;
                    };
                    for &v in list {
                        if v == a || v == b {
                            continue;
                        }
                        if let Some(own) = polygon(t as usize) {
                            if polygons_of.get(&v).is_some_and(|l| l.contains(&own)) {
                                continue;
                            }
                        }
                        let q = p[v as usize];
                        let s = (q - pa).dot(d) / len2;
                        if s * len2.sqrt() <= tol || (1.0 - s) * len2.sqrt() <= tol {
                            continue;
                        }
                        if (pa + d * s).distance_squared(q) <= tol * tol {
                            inner.push((s, v));
                        }
                    }
                }
            }
        }
        if !inner.is_empty() {
            inner.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
            splits.push((t, k, inner));
        }
    }
    // One edge per triangle and pass; the others wait for the next pass.
    splits.sort_by_key(|s| (s.0, s.1));
    splits.dedup_by_key(|s| s.0);
    let mut inserted = 0;
    for (t, k, inner) in splits {
        let tri = mesh.triangles[t as usize];
        let (k, src) = (k as usize, mesh.source[t as usize]);
        let (a, b, c) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
        // Walk a → b in the triangle's winding; the inner vertices are sorted from min to max.
        let mut chain: Vec<u32> = inner.iter().map(|x| x.1).collect();
        if a > b {
            chain.reverse();
        }
        inserted += chain.len();
        let mut prev = a;
        let mut first = true;
        for &m in chain.iter().chain(std::iter::once(&b)) {
            let new = [prev, m, c];
            if first {
                mesh.triangles[t as usize] = new;
                first = false;
            } else {
                mesh.triangles.push(new);
                mesh.source.push(src);
            }
            prev = m;
        }
    }
    inserted
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cracked_pair_is_welded_and_duplicates_removed() {
        let p = [
            DVec3::ZERO,
            DVec3::X,
            DVec3::Y,
            DVec3::new(1e-5, 0.0, 0.0),
            DVec3::new(1.0, 1e-5, 0.0),
            DVec3::new(1.0, 1.0, 0.0),
        ];
        let t = [[0, 1, 2], [3, 5, 4], [2, 1, 0]];
        let w = repair(&p, &t, &[0, 1, 2], 1e-4);
        assert_eq!(w.positions.len(), 4);
        assert_eq!(w.stats.vertices_welded, 2);
        assert_eq!(w.stats.duplicate_triangles, 1);
        assert_eq!(w.triangles.len(), 2);
    }

    #[test]
    fn a_cap_within_the_weld_tolerance_goes_and_its_apex_splits_the_edge_across() {
        // A ground square (0..10)² and a wall on its front edge whose foot has a vertex m
        // 0.2 mm in front of the square's edge; the soup closes the gap with a cap A m B
        // 10 m long and 0.2 mm high (tol 1 mm): the cap goes, the square's edge is split
        // at m, and the ground and the wall share the foot A m B.
        let p = [
            DVec3::ZERO,
            DVec3::new(10.0, 0.0, 0.0),
            DVec3::new(10.0, 10.0, 0.0),
            DVec3::new(0.0, 10.0, 0.0),
            DVec3::new(5.0, -2e-4, 0.0),
            DVec3::new(0.0, 0.0, 3.0),
            DVec3::new(10.0, 0.0, 3.0),
        ];
        let t = [
            [0, 2, 1],
            [0, 3, 2],
            [0, 1, 4],
            [0, 4, 5],
            [4, 1, 6],
            [4, 6, 5],
        ];
        let w = repair(&p, &t, &[0, 0, 1, 2, 2, 2], 1e-3);
        assert_eq!(w.stats.degenerate_triangles, 1);
        assert_eq!(w.stats.t_junctions, 1);
        assert_eq!(w.triangles.len(), 6);
        let m = 4;
        let foot: Vec<_> = open_edges(&w.triangles)
            .into_iter()
            .filter(|e| e.0 == m || e.1 == m)
            .collect();
        assert!(foot.is_empty(), "{foot:?}");
    }

    #[test]
    fn t_junction_splits_the_long_edge() {
        // Big triangle below y = 0 edge (0,0)-(2,0); two small ones above meeting at (1,0).
        let p = [
            DVec3::ZERO,
            DVec3::X * 2.0,
            DVec3::new(1.0, -1.0, 0.0),
            DVec3::X,
            DVec3::new(1.0, 1.0, 0.0),
        ];
        let t = [[0, 2, 1], [0, 3, 4], [3, 1, 4]];
        let w = repair(&p, &t, &[0, 1, 2], 1e-6);
        assert_eq!(w.stats.t_junctions, 1);
        assert_eq!(w.triangles.len(), 4);
        assert!(!open_edges(&w.triangles)
            .iter()
            .any(|e| e.1 == 3 && e.0 <= 1));
    }
}
