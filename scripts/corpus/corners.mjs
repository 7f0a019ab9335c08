// Corner skeletons built from their defining angles (docs/ALGORITHM.md "Frames"):
// top + edge directions in cyclic order with outward face normals N_i = e_i × e_{i+1}.
// θ_i (the structural axes angle of edge i, eq. 6.3) is the dihedral angle inside the
// building between face i−1 and face i: θ_i = π − ∠(N_{i−1}, N_i) at a convex edge.

import { add, angle, cross, deg, dot, r12v, rad, scale, unit, uniform } from './vec.mjs';

export const CUBE = { top: [0, 0, 0], edges: [[-1, 0, 0], [0, -1, 0], [0, 0, -1]] };

/** Face normals of a skeleton (edges normalised first, as the core does). */
export function faceNormals(edges) {
  const e = edges.map(unit);
  return e.map((ei, i) => unit(cross(ei, e[(i + 1) % e.length])));
}

/** Face angles λ_i (degrees) between e_i and e_{i+1}. */
export function faceAngles(edges) {
  const e = edges.map(unit);
  return e.map((ei, i) => deg(angle(ei, e[(i + 1) % e.length])));
}

/** Signed convexity per edge: true when the cone is convex at edge i. */
export function convexAt(edges) {
  const e = edges.map(unit);
  const n = e.length;
  // With N_i = e_i × e_{i+1} outward, a convex edge has det(e_{i−1}, e_i, e_{i+1}) < 0
  // (cube: det(−z, −x, −y) = −1).
  return e.map((ei, i) => dot(e[(i + n - 1) % n], cross(ei, e[(i + 1) % n])) < 0);
}

/** θ_i in degrees (interior dihedral; > 180 at a re-entrant edge). */
export function thetas(edges) {
  const N = faceNormals(edges);
  const convex = convexAt(edges);
  const n = edges.length;
  return N.map((_, i) => {
    const between = deg(angle(N[(i + n - 1) % n], N[i]));
    return convex[i] ? 180 - between : 180 + between;
  });
}

/** True when every face of the cone is strictly on one side of every other edge. */
export function isConvexCone(edges) {
  const e = edges.map(unit);
  const N = faceNormals(edges);
  return N.every((Ni, i) => e.every((ej, j) => j === i || j === (i + 1) % e.length || dot(Ni, ej) < -1e-6));
}

/** Regular pyramid with n edges at angle beta (degrees) from the downward axis. */
export function regularPyramid(n, betaDeg) {
  const b = rad(betaDeg);
  const edges = [];
  for (let k = 0; k < n; k++) {
    const phi = (2 * Math.PI * k) / n;
    edges.push(r12v([Math.sin(b) * Math.cos(phi), Math.sin(b) * Math.sin(phi), -Math.cos(b)]));
  }
  return { top: [0, 0, 0], edges };
}

/** A rotation matrix from a fixed-seed PRNG (uniform enough for variety). */
export function randomRotation(rnd) {
  const axis = unit([uniform(rnd, -1, 1), uniform(rnd, -1, 1), uniform(rnd, -1, 1)]);
  const a = uniform(rnd, 0, 2 * Math.PI);
  const [x, y, z] = axis;
  const c = Math.cos(a), s = Math.sin(a), C = 1 - c;
  return [
    [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
    [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
    [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
  ];
}
export const rotate = (m, v) => m.map((row) => dot(row, v));

/**
 * A trihedral corner with prescribed dihedral angles θ_0, θ_1, θ_2 (degrees) at its
 * edges, built from its polar triangle: the angle between consecutive outward normals
 * is π − θ. Feasible when the polar sides obey the triangle inequality and sum < 2π.
 */
export function trihedral(thetaDeg, rotation, top = [0, 0, 0]) {
  const [a0, a1, a2] = thetaDeg.map((t) => Math.PI - rad(t)); // ∠(N2,N0), ∠(N0,N1), ∠(N1,N2)
  if (!(a0 < a1 + a2 && a1 < a0 + a2 && a2 < a0 + a1 && a0 + a1 + a2 < 2 * Math.PI)) return null;
  const N0 = [0, 0, 1];
  const N1 = [Math.sin(a1), 0, Math.cos(a1)];
  const x = (Math.cos(a2) - Math.cos(a0) * Math.cos(a1)) / Math.sin(a1);
  const y2 = Math.sin(a0) ** 2 - x * x;
  if (y2 <= 1e-9) return null;
  for (const sign of [1, -1]) {
    const N2 = [x, sign * Math.sqrt(y2), Math.cos(a0)];
    const N = [N0, N1, N2];
    // Edge i lies in faces i−1 and i and points to the building side of face i+1.
    const e = [0, 1, 2].map((i) => {
      const d = unit(cross(N[(i + 2) % 3], N[i]));
      return dot(d, N[(i + 1) % 3]) < 0 ? d : d.map((v) => -v);
    });
    const ok = e.every((ei, i) => dot(unit(cross(ei, e[(i + 1) % 3])), N[i]) > 1 - 1e-9);
    if (!ok) continue;
    const edges = e.map((ei) => r12v(rotation ? rotate(rotation, ei) : ei));
    return { top: r12v(top), edges };
  }
  return null;
}

/** A convex n-edge corner: a regular pyramid with every edge jittered (fixed seed). */
export function jitteredPyramid(rnd, n, betaDeg, jitterDeg, rotation) {
  for (let attempt = 0; attempt < 100; attempt++) {
    const edges = [];
    for (let k = 0; k < n; k++) {
      const phi = (2 * Math.PI * k) / n + rad(uniform(rnd, -jitterDeg, jitterDeg)) * (Math.PI / n);
      const b = rad(betaDeg + uniform(rnd, -jitterDeg, jitterDeg));
      const v = [Math.sin(b) * Math.cos(phi), Math.sin(b) * Math.sin(phi), -Math.cos(b)];
      edges.push(r12v(rotation ? rotate(rotation, v) : v));
    }
    const lam = faceAngles(edges);
    const th = thetas(edges);
    if (isConvexCone(edges) && lam.every((l) => l > 25) && th.every((t) => t > 25 && t < 155)) {
      return { top: [0, 0, 0], edges };
    }
  }
  return null;
}

/**
 * A corner with one re-entrant (valley) edge: a regular pyramid whose edge `k` is
 * pushed towards the axis until the cone folds inward there.
 */
export function reentrantPyramid(n, betaDeg, k, innerBetaDeg) {
  const { edges } = regularPyramid(n, betaDeg);
  const b = rad(innerBetaDeg);
  const phi = (2 * Math.PI * k) / n;
  edges[k] = r12v([Math.sin(b) * Math.cos(phi), Math.sin(b) * Math.sin(phi), -Math.cos(b)]);
  return { top: [0, 0, 0], edges };
}

/**
 * A corner with reflex faces (angle at the top > 180°, e.g. the roof at the inner corner of
 * an L-shaped building) split as the composition splits it (docs/ALGORITHM.md "Re-entrant
 * edges"): after each reflex face k a virtual flat edge v = −unit(e_k + e_{k+1}).
 */
export function splitReflex(skeleton, reflexFaces) {
  const e = skeleton.edges.map(unit);
  const n = e.length;
  const edges = [];
  for (let k = 0; k < n; k++) {
    edges.push(e[k]);
    if (reflexFaces.includes(k)) edges.push(scale(unit(add(e[k], e[(k + 1) % n])), -1));
  }
  return { top: skeleton.top, edges };
}
