// The analytic corner solution of a uniform layer of thickness t on every edge of a
// convex corner whose offset face planes meet in one point (every trihedral corner;
// regular pyramids by symmetry): the offset corner (SPEC "first worked example",
// generalised). Derived from the frames of docs/ALGORITHM.md, not from any output:
//   - the detail's corner point lies on the edge's offset line (distance t from both
//     faces); projected along e_i onto face i's segment plane at s = d (Def. 7.1: normal
//     to the face through top + d·e_i and top + d·e_{i+1}) it is face i's joint point;
//   - each face's collection is one horizontal feature at height t; its joint lines lie
//     in the bisector planes, so it reaches length zero at the point at distance t from
//     faces i−1, i, i+1: the offset apex A. One full contraction per face, no cap.
//   - face i's piece is the planar triangle (A, J_iL, J_iR) in the plane N_i·p = N_i·top + t.
//     Where the joint points of faces i−1 and i on the seam of edge i differ, the nearer
//     one is a vertex on the other face's seam side (no T-junctions), and the boundary
//     runs along the seam between them.

import { add, cross, dist, dot, norm, scale, solve3, sub, unit } from './vec.mjs';
import { faceNormals } from './corners.mjs';

const EPS = 1e-9;

/** Returns the expected mesh facts, or null when the offset planes share no point. */
export function offsetCorner(skeleton, t, d) {
  const top = skeleton.top;
  const e = skeleton.edges.map(unit);
  const n = e.length;
  const N = faceNormals(skeleton.edges);
  const offsetOf = (i) => dot(N[i], top) + t;
  // Three faces whose planes are independent (a reflex face split in two gives two
  // coplanar halves: docs/ALGORITHM.md "Re-entrant edges").
  let apex = null;
  for (let a = 0; a < n && !apex; a++) {
    for (let b = a + 1; b < n && !apex; b++) {
      for (let c = b + 1; c < n && !apex; c++) {
        if (Math.abs(dot(N[a], cross(N[b], N[c]))) > 1e-6) apex = solve3([N[a], N[b], N[c]], [offsetOf(a), offsetOf(b), offsetOf(c)]);
      }
    }
  }
  if (!apex) return null;
  if (!N.every((Ni, i) => Math.abs(dot(Ni, apex) - offsetOf(i)) < EPS)) return null;

  // w_i: from the top to the edge's offset line, normal to the edge.
  // (At a flat edge, the virtual edge of a reflex face, both faces are one plane: t·N_i.)
  const w = e.map((ei, i) =>
    norm(cross(N[(i + n - 1) % n], N[i])) < 1e-9 ? scale(N[i], t) : solve3([N[(i + n - 1) % n], N[i], ei], [t, t, 0]));
  // Segment plane of face i at s = d: normal m_i (in the face, normal to the base line).
  const m = e.map((ei, i) => unit(cross(N[i], unit(sub(e[(i + 1) % n], ei)))));
  const onPlane = (face, edge) => {
    const base = add(top, scale(e[face], d));
    const from = add(top, w[edge]);
    const r = dot(m[face], sub(base, from)) / dot(m[face], e[edge]);
    return add(from, scale(e[edge], r));
  };
  const joints = e.map((_, i) => ({ left: onPlane(i, i), right: onPlane(i, (i + 1) % n) }));

  // Seam i: face i−1's right joint and face i's left joint, both on edge i's offset line.
  let extra = new Array(n).fill(0);
  let distinct = 0;
  const boundary = [];
  for (let i = 0; i < n; i++) {
    const p = joints[(i + n - 1) % n].right;
    const q = joints[i].left;
    const rp = dot(sub(p, apex), e[i]);
    const rq = dot(sub(q, apex), e[i]);
    if (rp <= EPS || rq <= EPS) return null; // the joint must lie beyond the apex
    if (Math.abs(rp - rq) < EPS) {
      distinct += 1;
      boundary.push(q);
    } else {
      distinct += 2;
      boundary.push(p, q);
      // The face whose seam side is longer carries the nearer point as a vertex.
      if (rp > rq) extra[(i + n - 1) % n] += 1;
      else extra[i] += 1;
    }
  }
  let area = 0;
  let triangles = 0;
  for (let i = 0; i < n; i++) {
    const { left, right } = joints[i];
    area += 0.5 * norm(cross(sub(left, apex), sub(right, apex)));
    triangles += 3 + extra[i] - 2;
    if (dist(left, right) < EPS) return null;
  }
  return {
    apex,
    joints,
    vertices: 1 + distinct,
    triangles,
    boundaryVertices: distinct,
    area,
    planes: N.map((Ni, i) => [...Ni, offsetOf(i)]),
  };
}
