// Mixed details per corner (realistic building corners and fixed-seed random mixes),
// parameter variations, and re-entrant corners.

import { LIBRARY, uniformLayer } from './details.mjs';
import { CUBE, convexAt, faceNormals, jitteredPyramid, randomRotation, reentrantPyramid, rotate, splitReflex, thetas, trihedral } from './corners.mjs';
import { offsetCorner } from './offset.mjs';
import { ALL_PROCEDURES, SCORE_FIELDS, config, libraryFamilies, validCase } from './families.mjs';
import { prng, r12, r12v, uniform, unit } from './vec.mjs';

/** What a face is, from its outward normal (z up). */
function faceRole(N) {
  if (N[2] > 0.5) return 'roof';
  if (N[2] < -0.5) return 'ground';
  return 'wall';
}

/**
 * Details for a real building corner: per edge, by the roles of its two faces
 * (face i−1 before, face i after). A detail drawn with its axis 1 in the roof (or the
 * ground) is mirrored where that face is the one *before* the edge (docs/formats.md).
 */
function buildingAssign(skeleton, roofDetail) {
  const N = faceNormals(skeleton.edges);
  const n = N.length;
  const names = [];
  const assign = skeleton.edges.map((_, i) => {
    const before = faceRole(N[(i + n - 1) % n]);
    const after = faceRole(N[i]);
    let name;
    let mirror = false;
    if (before === 'wall' && after === 'wall') name = 'insulated-wall-corner';
    else if (before === 'roof' && after === 'roof') name = 'ridge';
    else if (before === 'ground' || after === 'ground') {
      name = 'plinth';
      mirror = before === 'ground';
    } else {
      name = roofDetail;
      mirror = before === 'roof';
    }
    if (!names.includes(name)) names.push(name);
    const index = names.indexOf(name);
    return mirror ? { detail: index, mirror: true } : index;
  });
  return { details: names.map((nm) => `library:${nm}`), assign };
}

/** Order three edges so that e_i × e_{i+1} points out of the building. */
function orient(top, edges) {
  const sk = { top, edges: edges.map((e) => r12v(unit(e))) };
  if (convexAt(sk.edges).every((c) => !c)) sk.edges.reverse();
  return sk;
}

const BUILDING_CORNERS = [
  ['box-top', orient([0, 0, 0], [[-1, 0, 0], [0, -1, 0], [0, 0, -1]])],
  ['box-bottom', orient([0, 0, 0], [[-1, 0, 0], [0, -1, 0], [0, 0, 1]])],
  ['gable-top', orient([0, 0, 0], [[-1, 0, 0], [0, Math.cos(0.6), -Math.sin(0.6)], [0, -Math.cos(0.6), -Math.sin(0.6)]])],
  ['eave-corner', orient([0, 0, 0], [[-1, 0, 0], [0, -Math.cos(0.6), Math.sin(0.6)], [0, 0, -1]])],
  ['hip-end', orient([0, 0, 0], [[-1, 0, 0], [0.45, 0.6, -0.5], [0.45, -0.6, -0.5]])],
];

export function* mixedFamilies() {
  for (const [corner, sk] of BUILDING_CORNERS) {
    for (const roofDetail of ['parapet', 'eave']) {
      const { details, assign } = buildingAssign(sk, roofDetail);
      yield validCase(`mix-${corner}-${roofDetail}`, sk, details, assign, {},
        `a real ${corner} corner (θ = ${thetas(sk.edges).map((t) => t.toFixed(1)).join(', ')}°): details by the roles of the faces, ${roofDetail} at the roof`);
    }
  }
  const rnd = prng(0x5eed02);
  const pick = () => LIBRARY[Math.floor(rnd() * LIBRARY.length)];
  const randomAssign = (n) => {
    const names = [];
    const assign = [];
    for (let i = 0; i < n; i++) {
      const nm = pick();
      if (!names.includes(nm)) names.push(nm);
      const idx = names.indexOf(nm);
      assign.push(rnd() < 0.5 ? idx : { detail: `library:${nm}`, mirror: rnd() < 0.5 });
    }
    return { details: names.map((nm) => `library:${nm}`), assign };
  };
  for (let k = 0; k < 10; k++) {
    const { details, assign } = randomAssign(3);
    yield validCase(`mix-rand-cube-${String(k).padStart(2, '0')}`, CUBE, details, assign, {}, 'fixed-seed random mix of library details on the cube corner');
  }
  for (let k = 0; k < 10; k++) {
    let sk = null;
    while (!sk) sk = trihedral([uniform(rnd, 45, 140), uniform(rnd, 45, 140), uniform(rnd, 45, 140)], randomRotation(rnd));
    const { details, assign } = randomAssign(3);
    yield validCase(`mix-rand-tri-${String(k).padStart(2, '0')}`, sk, details, assign, {},
      `fixed-seed random mix on an irregular trihedral corner (θ = ${thetas(sk.edges).map((t) => t.toFixed(1)).join(', ')}°)`);
  }
  for (const n of [4, 4, 4, 5, 5, 5, 6, 6, 6, 4, 5, 6]) {
    const sk = jitteredPyramid(rnd, n, 45, 10, randomRotation(rnd));
    const { details, assign } = randomAssign(n);
    yield validCase(`mix-rand-n${n}-${rnd().toString(36).slice(2, 6)}`, sk, details, assign, {},
      `fixed-seed random mix on an irregular convex ${n}-edge corner (θ = ${thetas(sk.edges).map((t) => t.toFixed(1)).join(', ')}°)`);
  }
}

export function* paramFamilies() {
  const [, sk] = BUILDING_CORNERS[0];
  const { details, assign } = buildingAssign(sk, 'parapet');
  // each case names the case it varies and must change its mesh (`differs_from`), or claims
  // its mesh (`same_as`): a parameter that changes nothing shows nothing
  const base = 'corpus/mix-box-top-parapet.corner.json';
  const differs = { differs_from: [base] };
  for (const sf of SCORE_FIELDS) {
    if (sf === 'x+y2') {
      yield validCase('param-roof-xpy2-extend', sk, details, assign, { score_field: sf, cap: 'extend' },
        'the flat-roof parapet corner with the score field x + y² and the extend cap written out: the defaults (config::Params), so the same mesh as the corner without parameters',
        undefined, { same_as: [base] });
    } else {
      yield validCase(`param-roof-${sf.replace('+', 'p')}-extend`, sk, details, assign, { score_field: sf, cap: 'extend' },
        `the flat-roof parapet corner with score field ${sf} and cap style extend`, undefined, differs);
    }
  }
  for (const [T, a] of [[0.005, 20], [0.02, 20], [0.05, 20]]) {
    yield validCase(`param-roof-T${T}-a${a}`, sk, details, assign, { T, alpha_deg: a }, `the flat-roof parapet corner with T = ${T}, α = ${a}°`, undefined, differs);
  }
  // d above the default (the diameter of the circle enclosing the details, §4): a smaller
  // d can leave no room to join the details' free ends (Fig. 6.7), a bad input.
  for (const d of [2.5, 3, 4]) {
    yield validCase(`param-roof-d${d}`, sk, details, assign, { d }, `the flat-roof parapet corner composed at d = ${d} m`, undefined, differs);
  }
  // α and the fan cap act only where a full contraction would leave an angle near α, or
  // where something is left to cap: the flat roof has neither, so these vary corners that do
  const sources = new Map();
  for (const c of [...libraryFamilies(), ...mixedFamilies()]) sources.set(c.name, c);
  const variants = [
    ['param-alpha10-parapet-pyr5', 'lib-parapet-pyr5', { alpha_deg: 10 }, 'α = 10° (below the default 20°)',
      'a feature whose full contraction leaves an angle between 10° and 20° is contracted fully instead of to T with a hole closing'],
    ['param-alpha30-parapet-pyr4', 'lib-parapet-pyr4', { alpha_deg: 30 }, 'α = 30°',
      'a full contraction that leaves an angle between 20° and 30° is refused and taken partially to T instead'],
    ['param-alpha45-parapet-pyr4', 'lib-parapet-pyr4', { alpha_deg: 45 }, 'α = 45°',
      'a full contraction that leaves an angle between 20° and 45° is refused and taken partially to T instead'],
    ['param-fan-parapet-pyr6', 'lib-parapet-pyr6', { cap: 'fan' }, 'the fan cap',
      "the cap over what the rules leave (7 % of the area with extend) is a fan from the leftover polygon's centre instead of the extended features"],
    ['param-fan-eave-tri-th120', 'lib-eave-tri-th120', { cap: 'fan' }, 'the fan cap',
      "the cap over what the rules leave is a fan from the leftover polygon's centre instead of the extended features"],
    ['param-fan-eave-corner-eave', 'mix-eave-corner-eave', { cap: 'fan' }, 'the fan cap',
      "the cap over what the rules leave is a fan from the leftover polygon's centre instead of the extended features"],
  ];
  for (const [name, from, params, what, why] of variants) {
    const src = sources.get(from);
    if (!src) throw new Error(`${name}: no case ${from}`);
    const { skeleton, details: ds, assign: as } = src.config;
    yield validCase(name, skeleton, ds, as, { ...src.config.params, ...params },
      `${what} on ${from}: the parameter's effect on a corner where it acts`,
      `the same corner as ${from} with only ${Object.keys(params).join(', ')} changed; ${why}, so the mesh must differ from ${from}'s (checked on the golden hashes); validity as for any library corner (SPEC invariants, validator)`,
      { differs_from: [`corpus/${from}.corner.json`] });
  }
}

const REENTRANT_DERIVATION =
  'a re-entrant edge (θ > 180°) is composed by the same frames as a convex one (docs/ALGORITHM.md ' +
  '"Re-entrant edges": the θ-instance by the rotation of Fig. 5.5, its joint lines lean inward, eq. 6.4 ' +
  'with tan(θ/2) < 0); no closed form here: the validator must accept the corner solution (SPEC ' +
  'invariants) and the golden hash pins it';

/** The inner corners of an L-shaped building, written as the extraction writes them. */
const L_TOP = { top: [5, 5, 7], edges: [[0, 0, -1], [0, 1, 0], [1, 0, 0]], reflex: [1] };
const L_BOTTOM = { top: [5, 5, 0], edges: [[0, 1, 0], [0, 0, 1], [1, 0, 0]], reflex: [2] };

function reflexConfig(sk, details, assign, params) {
  return {
    format: 'cornerfold-corner/1',
    skeleton: { top: sk.top, edges: sk.edges, reflex_faces: sk.reflex },
    details,
    assign,
    params,
  };
}

function moved(sk, rotation, top) {
  return { top: top.map(r12), edges: sk.edges.map((e) => r12v(rotate(rotation, e))), reflex: sk.reflex };
}

/** A uniform layer on every edge of a corner with a reflex face: its offset (analytic). */
function reflexLayerCase(name, sk, t, d, shows) {
  const split = splitReflex(sk, sk.reflex);
  const n = split.edges.length;
  const sol = offsetCorner(split, t, d);
  if (!sol) throw new Error(`${name}: offset planes share no point`);
  const freeEnd = r12(0.3 * d);
  return {
    name,
    config: reflexConfig(sk, [uniformLayer(t, freeEnd)], sk.edges.map(() => 0), { T: 0.01, alpha_deg: 20, d }),
    expect: {
      shows,
      derivation:
        'the offset of the L (docs/ALGORITHM.md "Re-entrant edges"): the reflex face is split by a virtual ' +
        'flat edge along the bisector of its 270° angle into two 135° faces (scripts/corpus/corners.mjs ' +
        'splitReflex); the three offset planes meet in one point at distance t from every face; each face one ' +
        'full contraction to it (the two halves of the reflex face beyond base line length zero), a planar ' +
        'triangle in its offset plane (scripts/corpus/offset.mjs); nothing to cap',
      outcome: 'valid',
      contraction_steps: { min: n, max: n },
      steps: { min: n, max: n + 1 },
      cap_pieces_max: 0,
      procedures: { allowed: ['full_horizontal', 'beyond_zero', 'cap'], forbidden: ['hole_closing'] },
      faces_contracted: n,
      cap_share_max: 0,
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

export function* reentrantFamilies() {
  const cases = [
    [5, 50, 0, 5], [5, 50, 2, 0], [6, 45, 0, 10], [6, 45, 3, 5], [6, 60, 1, 15], [5, 40, 1, 8], [6, 35, 5, 3], [5, 65, 4, 10],
  ];
  for (const [n, beta, k, inner] of cases) {
    const sk = reentrantPyramid(n, beta, k, inner);
    const convex = convexAt(sk.edges);
    // Pushed past the hull of its neighbours but still on its own side of the axis, so the
    // edges wind once around the corner (a 4-edge cone cannot fold that way).
    const reentrant = convex.map((c, i) => (c ? null : i)).filter((i) => i !== null);
    if (reentrant.length === 0) throw new Error(`re-entrant case n=${n} k=${k} is convex`);
    for (const detail of ['layer', 'lib']) {
      const details = detail === 'layer' ? [uniformLayer(0.15, 0.2)] : ['library:insulated-wall-corner'];
      yield validCase(`reentrant-n${n}-b${beta}-k${k}-${detail}`, sk, details, sk.edges.map(() => 0), { d: 1 },
        `a corner with re-entrant edge(s) ${reentrant.join(', ')} (θ = ${thetas(sk.edges).map((t) => t.toFixed(1)).join(', ')}°)`,
        REENTRANT_DERIVATION);
    }
  }
  // The inner corners of an L-shaped building (public/models/l-shape.obj): a re-entrant
  // vertical edge and a reflex face (the roof at the top, the floor at the ground).
  const rnd = prng(0x1a5e);
  yield reflexLayerCase('reentrant-l-top-layer', L_TOP, 0.2, 1.5, 'uniform layer on the inner top corner of an L (re-entrant wall edge, roof 270° at the corner)');
  yield reflexLayerCase('reentrant-l-bottom-layer', L_BOTTOM, 0.15, 1, 'uniform layer on the inner ground corner of an L (re-entrant wall edge, floor 270° at the corner)');
  for (const k of [0, 1]) {
    const rot = randomRotation(rnd);
    const top = [uniform(rnd, -5, 5), uniform(rnd, -5, 5), uniform(rnd, -5, 5)];
    yield reflexLayerCase(`reentrant-l-top-layer-moved${k}`, moved(L_TOP, rot, top), 0.1 + 0.1 * k, 1.2,
      'the inner top corner of an L, rotated and moved: its offset moves with it');
  }
  // Library details as the building assigns them (crates/core/src/building/assign.rs):
  // parapet on the roof edges (axis 1 in the roof, mirrored where the roof is the face before
  // the edge), plinth on the ground edges (axis 1 in the floor), the inner wall corner on the
  // re-entrant vertical edge.
  const libDerivation =
    'library details at the inner corners of an L (docs/ALGORITHM.md "Re-entrant edges", docs/formats.md ' +
    '"inner-wall-corner"): no closed form; the validator must accept the corner solution and the golden ' +
    'hash pins it';
  yield {
    name: 'reentrant-l-top-lib',
    config: reflexConfig(L_TOP, ['library:inner-wall-corner', 'library:parapet'], [0, 1, { detail: 1, mirror: true }], {}),
    expect: { shows: 'parapets turning the inner corner of an L over an inner wall corner', derivation: libDerivation, outcome: 'valid', steps: { min: 1 } },
  };
  yield {
    name: 'reentrant-l-bottom-lib',
    config: reflexConfig(L_BOTTOM, ['library:inner-wall-corner', 'library:plinth'], [{ detail: 1, mirror: true }, 0, 1], {}),
    expect: { shows: 'plinths turning the inner corner of an L under an inner wall corner', derivation: libDerivation, outcome: 'valid', steps: { min: 1 } },
  };
  yield {
    name: 'reentrant-l-top-inner-layer',
    config: reflexConfig(L_TOP, ['library:uniform-layer', 'library:parapet'], [0, 1, { detail: 1, mirror: true }], {}),
    expect: { shows: 'parapets turning the inner corner of an L over a uniform layer', derivation: libDerivation, outcome: 'valid', steps: { min: 1 } },
  };
}

export { ALL_PROCEDURES, r12 };
