// The systematic families of the corpus. Each case carries an expectation derived from
// its construction (docs/corpus.md): analytic where the solution is known in closed
// form (a uniform layer: the offset corner), otherwise the validator's verdict and the
// procedures that the construction forces; a golden hash pins the rest (regression).

import { LIBRARY, uniformLayer } from './details.mjs';
import { CUBE, convexAt, faceAngles, faceNormals, jitteredPyramid, randomRotation, regularPyramid, reentrantPyramid, thetas, trihedral } from './corners.mjs';
import { offsetCorner } from './offset.mjs';
import { prng, r12, r12v, rad, uniform } from './vec.mjs';

const SCORE_FIELDS = ['x2+y2', 'xy2', 'x+y2', 'x'];
const CAPS = ['extend', 'fan'];
const ALL_PROCEDURES = [
  'full_horizontal', 'full_slanted', 'side_effect', 'partial_to_t', 'reach_limited', 'hole_closing', 'hbp_contraction',
  'ilp_shape_extraction', 'ofp_limited', 'joint_limited', 'overflow_limited', 'overlap_limited', 'seam_stop_limited', 'parent_child', 'merge', 'beyond_zero', 'final_partial', 'cap',
];

function config(skeleton, details, assign, params) {
  return { format: 'cornerfold-corner/1', skeleton: { top: skeleton.top, edges: skeleton.edges }, details, assign, params };
}

const fmtTheta = (edges) => thetas(edges).map((t) => t.toFixed(1)).join(', ');

/** A uniform layer on every edge: the analytic offset corner (scripts/corpus/offset.mjs). */
function uniformLayerCase(name, skeleton, t, d, extraParams = {}, shows = '', mirrorEdges = [], extraExpect = {}) {
  const n = skeleton.edges.length;
  const lambdaMin = Math.min(...faceAngles(skeleton.edges));
  // Free ends stop short of the face's middle (a perpendicular offset x from the edge
  // reaches the middle of the base line at x = d·sin λ / 2).
  const freeEnd = r12(Math.min(0.3 * d, 0.6 * d * Math.sin(rad(lambdaMin)) / 2));
  const sol = offsetCorner(skeleton, t, d);
  if (!sol) throw new Error(`${name}: offset planes share no point`);
  const assign = skeleton.edges.map((_, i) => (mirrorEdges.includes(i) ? { detail: 0, mirror: true } : 0));
  return {
    name,
    config: config(skeleton, [uniformLayer(t, freeEnd)], assign, { T: 0.01, alpha_deg: 20, d, ...extraParams }),
    expect: {
      shows: shows || `uniform layer t = ${t} on a convex ${n}-edge corner (θ = ${fmtTheta(skeleton.edges)}°)`,
      derivation:
        'offset corner (SPEC first worked example, generalised in scripts/corpus/offset.mjs): one full ' +
        'contraction per face down to the point at distance t from every face plane; each face a planar ' +
        'triangle in its offset plane; joint points = offset lines ∩ segment planes at s = d; nothing left ' +
        'to cap (the terminal cap marker of the step log may appear, with no cap piece and no cap area)',
      outcome: 'valid',
      contraction_steps: { min: n, max: n },
      steps: { min: n, max: n + 1 },
      cap_pieces_max: 0,
      procedures: { allowed: ['full_horizontal', 'beyond_zero', 'cap'], forbidden: ['hole_closing'] },
      faces_contracted: n,
      cap_share_max: 0,
      ...extraExpect,
      mesh: {
        vertices: sol.vertices,
        triangles: sol.triangles,
        boundary_vertices: sol.boundaryVertices,
        area: r12(sol.area),
        vertices_include: [r12v(sol.apex)],
        planes: sol.planes.map(r12v),
      },
    },
  };
}

function validCase(name, skeleton, details, assign, params, shows, derivation, extra = {}) {
  return {
    name,
    config: config(skeleton, details, assign, params),
    expect: {
      shows,
      derivation:
        derivation ||
        'no closed form: a convex corner with library details must give a valid corner solution ' +
          '(SPEC invariants, validator); at least one contraction step per corner; the golden hash pins the mesh',
      outcome: 'valid',
      steps: { min: 1 },
      ...extra,
    },
  };
}

function* uniformLayerFamilies() {
  // T, α, the score field and the cap cannot matter at the cube's offset corner: each such
  // case claims the mesh of the plain one (`same_as`, checked on the golden hashes)
  const same = { same_as: ['corpus/ul-cube-t0.2-d1.corner.json'] };
  for (const t of [0.05, 0.1, 0.2, 0.3]) {
    for (const d of [1, 1.5]) yield uniformLayerCase(`ul-cube-t${t}-d${d}`, CUBE, t, d);
  }
  for (const sf of SCORE_FIELDS) {
    yield uniformLayerCase(`ul-cube-score-${sf.replace('+', 'p')}`, CUBE, 0.2, 1, { score_field: sf },
      `the score field (${sf}) cannot change a corner with one feature per face`, [], same);
  }
  for (const cap of CAPS) {
    yield uniformLayerCase(`ul-cube-cap-${cap}`, CUBE, 0.2, 1, { cap }, `cap style ${cap} is unused: the offset corner needs no cap`, [], same);
  }
  for (const [T, a] of [[0.001, 10], [0.02, 30], [0.05, 45], [0.005, 5]]) {
    yield uniformLayerCase(`ul-cube-T${T}-a${a}`, CUBE, 0.2, 1, { T, alpha_deg: a }, `thresholds T = ${T}, α = ${a}° do not bind on the offset corner`, [], same);
  }
  yield uniformLayerCase('ul-cube-mirror-1', CUBE, 0.2, 1, {}, 'a symmetric detail mirrored on one edge is the same detail', [1]);
  yield uniformLayerCase('ul-cube-mirror-all', CUBE, 0.2, 1, {}, 'a symmetric detail mirrored on every edge is the same detail', [0, 1, 2]);
  yield uniformLayerCase('ul-cube-shifted-top', { top: [3.5, -2, 7.25], edges: CUBE.edges }, 0.2, 1, {}, 'translating the corner translates the offset corner');
  for (const n of [3, 4, 5, 6]) {
    for (const beta of n === 3 ? [25, 40, 54.7356103172, 70] : [30, 40, 50, 60]) {
      yield uniformLayerCase(`ul-pyr${n}-b${beta}`, regularPyramid(n, beta), 0.15, 1);
    }
  }
  // θ from 30° to 150° on edge 0, the other two dihedrals chosen so the corner exists.
  const rnd = prng(0x5eed01);
  for (let theta = 30; theta <= 150; theta += 10) {
    for (const variant of ['a', 'b']) {
      let sk = null;
      while (!sk) {
        const others = [uniform(rnd, 40, 150), uniform(rnd, 40, 150)];
        sk = trihedral([theta, ...others], randomRotation(rnd));
      }
      const t = Math.round(uniform(rnd, 0.05, 0.25) * 1000) / 1000;
      yield uniformLayerCase(`ul-tri-th${String(theta).padStart(3, '0')}${variant}`, sk, t, 1);
    }
  }
  for (let k = 0; k < 20; k++) {
    let sk = null;
    while (!sk) sk = trihedral([uniform(rnd, 35, 145), uniform(rnd, 35, 145), uniform(rnd, 35, 145)], randomRotation(rnd), [uniform(rnd, -5, 5), uniform(rnd, -5, 5), uniform(rnd, -5, 5)]);
    const t = Math.round(uniform(rnd, 0.03, 0.3) * 1000) / 1000;
    const d = Math.round(uniform(rnd, 0.8, 2) * 1000) / 1000;
    yield uniformLayerCase(`ul-tri-rand${String(k).padStart(2, '0')}`, sk, t, d);
  }
  // n ≥ 4 irregular: the offset planes share no point ("partial overlapping"): no closed form.
  for (const n of [4, 4, 5, 5, 6, 6]) {
    const sk = jitteredPyramid(rnd, n, 45, 8, randomRotation(rnd));
    const layer = uniformLayer(0.15, 0.2);
    yield validCase(`ul-jit${n}-${rnd().toString(36).slice(2, 6)}`, sk, [layer], sk.edges.map(() => 0), { d: 1 },
      `uniform layer on an irregular convex ${n}-edge corner (θ = ${fmtTheta(sk.edges)}°): the offset face planes do not meet in one point`);
  }
}

function* libraryFamilies() {
  for (const name of LIBRARY) {
    const details = [`library:${name}`];
    yield validCase(`lib-${name}-cube`, CUBE, details, [0, 0, 0], {}, `library detail ${name} on every edge of the cube corner`);
    yield validCase(`lib-${name}-cube-mirror`, CUBE, details, [0, 1, 2].map(() => ({ detail: 0, mirror: true })), {},
      `library detail ${name}, mirrored, on every edge of the cube corner`);
    for (const n of [3, 4, 5, 6]) {
      const sk = regularPyramid(n, 45);
      yield validCase(`lib-${name}-pyr${n}`, sk, details, sk.edges.map(() => 0), {},
        `library detail ${name} on a regular ${n}-edge pyramid (θ = ${thetas(sk.edges)[0].toFixed(2)}°)`);
    }
    for (const theta of [30, 60, 120, 150]) {
      const sk = trihedral([theta, 100, 100], null);
      yield validCase(`lib-${name}-tri-th${String(theta).padStart(3, '0')}`, sk, details, [0, 0, 0], {},
        `library detail ${name} on a trihedral corner with θ = ${fmtTheta(sk.edges)}° (template instance at ${theta}°)`);
    }
  }
}

export { ALL_PROCEDURES, SCORE_FIELDS, CAPS, config, validCase, uniformLayerFamilies, libraryFamilies };
export { convexAt, faceNormals, reentrantPyramid };
