#!/usr/bin/env node
// Sample conceptual models (polygon soups) for cornerfold: `node scripts/gen-models.mjs`
// writes public/models/*.obj; `node scripts/gen-models.mjs --big 100000 --out big.obj`
// writes a finely tessellated hall of about that many triangles (benchmark input, not
// committed); `--check` fails when the committed models differ from what it would write.
// Deterministic: a fixed-seed PRNG, no dependencies.
//
// Models (metres; the geometry is restated independently in crates/core/tests/extract_*.rs):
//   box        10 × 8 × 6, min corner at the origin
//   l-shape    footprint (0,0) (12,0) (12,5) (5,5) (5,10) (0,10), height 7: two re-entrant corners
//   pentagon   regular pentagon, circumradius 4, walls 9 high, pyramid roof apex at z = 14
//   hipped     12 × 8, walls 5 high, hipped roof with ridge (4,4,8)–(8,4,8)
//   hall       20 × 10, walls 4 high, half-cylinder vault radius 5 in 24 facets, flat gables
// Defect variants of each: -split (one object per polygon, own vertices), -cracks (split,
// vertices moved by < ¼ of the default tolerance per axis), -duplicates, -flipped,
// -tjunctions (quads cut in two so their new vertices lie on the neighbours' edges),
// -noise (every vertex moved by up to NOISE per axis).
// No-corner models: sphere, plane, two-edges (a point with only two sharp edges).
//   street     ten detached hipped-roof houses stepping up, 100 corners (no defect variants)

import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const NOISE = 1e-3;

function mulberry32(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const mid = (a, b) => [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2];

function newell(points) {
  const n = [0, 0, 0];
  for (let i = 0; i < points.length; i++) {
    const a = points[i], b = points[(i + 1) % points.length];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

/** A model: polygons as point lists, wound counter-clockwise seen from outside. */
class Model {
  constructor(name) { this.name = name; this.polygons = []; }
  /** Add a polygon; `outward` is a hint only used to fix the winding. */
  poly(points, outward, group) {
    const p = dot(newell(points), outward) < 0 ? [...points].reverse() : points;
    this.polygons.push({ points: p, group: group ?? `face${this.polygons.length}` });
  }
}

function prism(model, footprint, height, { roof = true } = {}) {
  const n = footprint.length;
  const bottom = footprint.map(([x, y]) => [x, y, 0]);
  const top = footprint.map(([x, y]) => [x, y, height]);
  model.poly(bottom, [0, 0, -1], 'floor');
  if (roof) model.poly(top, [0, 0, 1], 'roof');
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const e = sub(bottom[j], bottom[i]);
    model.poly([bottom[i], bottom[j], top[j], top[i]], [e[1], -e[0], 0], `wall${i}`);
  }
  return { bottom, top };
}

function boxModel() {
  const m = new Model('box');
  prism(m, [[0, 0], [10, 0], [10, 8], [0, 8]], 6);
  return m;
}

function lShape() {
  const m = new Model('l-shape');
  prism(m, [[0, 0], [12, 0], [12, 5], [5, 5], [5, 10], [0, 10]], 7);
  return m;
}

function pentagon() {
  const m = new Model('pentagon');
  const fp = [0, 1, 2, 3, 4].map((k) => [4 * Math.cos((2 * Math.PI * k) / 5), 4 * Math.sin((2 * Math.PI * k) / 5)]);
  const { top } = prism(m, fp, 9, { roof: false });
  const apex = [0, 0, 14];
  for (let i = 0; i < 5; i++) {
    const j = (i + 1) % 5;
    const c = mid(top[i], top[j]);
    m.poly([top[i], top[j], apex], [c[0], c[1], 1], `roof${i}`);
  }
  return m;
}

function hipped() {
  const m = new Model('hipped');
  const { top } = prism(m, [[0, 0], [12, 0], [12, 8], [0, 8]], 5, { roof: false });
  const [a, b, c, d] = top;
  const r1 = [4, 4, 8], r2 = [8, 4, 8];
  m.poly([a, b, r2, r1], [0, -1, 1], 'roof-front');
  m.poly([b, c, r2], [1, 0, 1], 'roof-right');
  m.poly([c, d, r1, r2], [0, 1, 1], 'roof-back');
  m.poly([d, a, r1], [-1, 0, 1], 'roof-left');
  return m;
}

/**
 * A street of ten detached hipped-roof houses (10 corners each: 4 at the ground, 4 at the
 * eaves, 2 at the ridge), 100 corners in all: the 100-corner benchmark building.
 * They step up along the street — each 0.5 m higher at the eaves and 1 m longer than the
 * one before — so no two are alike; 3 m apart, so no corner's pieces reach the next house.
 */
function street() {
  const m = new Model('street');
  let x0 = 0;
  for (let h = 0; h < 10; h++) {
    const [w, d, eaves] = [12 + h, 8, 4 + 0.5 * h];
    const { top } = prism(m, [[x0, 0], [x0 + w, 0], [x0 + w, d], [x0, d]], eaves, { roof: false });
    const [a, b, c, e] = top;
    const r1 = [x0 + 4, 4, eaves + 3], r2 = [x0 + w - 4, 4, eaves + 3];
    m.poly([a, b, r2, r1], [0, -1, 1], `house${h}-roof-front`);
    m.poly([b, c, r2], [1, 0, 1], `house${h}-roof-right`);
    m.poly([c, e, r1, r2], [0, 1, 1], `house${h}-roof-back`);
    m.poly([e, a, r1], [-1, 0, 1], `house${h}-roof-left`);
    x0 += w + 3;
  }
  return m;
}

/** Barrel-vault hall; `facets` vault facets, the long faces cut into `along` strips. */
function hall({ facets = 24, along = 1, wallRows = 1, floorRows = 1, name = 'hall' } = {}) {
  const m = new Model(name);
  const L = 20, W = 10, H = 4, R = 5;
  const arc = [];
  for (let k = 0; k <= facets; k++) {
    const t = (Math.PI * k) / facets;
    arc.push([W / 2 - R * Math.cos(t), H + R * Math.sin(t)]); // (y, z)
  }
  const xs = Array.from({ length: along + 1 }, (_, i) => (L * i) / along);
  const grid = (corner, u, v, nu, nv, outward, group) => {
    for (let i = 0; i < nu; i++) {
      for (let j = 0; j < nv; j++) {
        const p = (s, t) => [0, 1, 2].map((k) => corner[k] + u[k] * s + v[k] * t);
        const [s0, s1, t0, t1] = [i / nu, (i + 1) / nu, j / nv, (j + 1) / nv];
        m.poly([p(s0, t0), p(s1, t0), p(s1, t1), p(s0, t1)], outward, group);
      }
    }
  };
  grid([0, 0, 0], [L, 0, 0], [0, W, 0], along, floorRows, [0, 0, -1], 'floor');
  grid([0, 0, 0], [L, 0, 0], [0, 0, H], along, wallRows, [0, -1, 0], 'wall-south');
  grid([0, W, 0], [L, 0, 0], [0, 0, H], along, wallRows, [0, 1, 0], 'wall-north');
  for (let k = 0; k < facets; k++) {
    const [y0, z0] = arc[k], [y1, z1] = arc[k + 1];
    const tm = (Math.PI * (k + 0.5)) / facets;
    for (let i = 0; i < along; i++) {
      m.poly([[xs[i], y0, z0], [xs[i + 1], y0, z0], [xs[i + 1], y1, z1], [xs[i], y1, z1]], [0, -Math.cos(tm), Math.sin(tm)], `vault${k}`);
    }
  }
  for (const [x, s] of [[0, -1], [L, 1]]) {
    const pts = [[x, 0, 0], [x, W, 0], ...[...arc].reverse().map(([y, z]) => [x, y, z])];
    m.poly(pts, [s, 0, 0], x === 0 ? 'gable-west' : 'gable-east');
  }
  return m;
}

function sphere() {
  const m = new Model('sphere');
  const [nu, nv, r] = [32, 16, 5];
  const p = (i, j) => {
    const th = (Math.PI * j) / nv, ph = (2 * Math.PI * i) / nu;
    return [r * Math.sin(th) * Math.cos(ph), r * Math.sin(th) * Math.sin(ph), r * Math.cos(th)];
  };
  for (let i = 0; i < nu; i++) {
    for (let j = 0; j < nv; j++) {
      const q = [p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)];
      const c = p(i + 0.5, j + 0.5);
      if (j === 0) m.poly([q[0], q[2], q[3]], c, 'sphere');
      else if (j === nv - 1) m.poly([q[0], q[1], q[2]], c, 'sphere');
      else m.poly(q, c, 'sphere');
    }
  }
  return m;
}

function plane() {
  const m = new Model('plane');
  for (let i = 0; i < 10; i++) for (let j = 0; j < 10; j++) m.poly([[i, j, 0], [i + 1, j, 0], [i + 1, j + 1, 0], [i, j + 1, 0]], [0, 0, 1], 'plane');
  return m;
}

function twoEdges() {
  const m = new Model('two-edges');
  m.poly([[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0]], [0, 0, -1], 'floor');
  m.poly([[0, 0, 0], [0, 4, 0], [0, 4, 3]], [-1, 0, 0], 'wall-west');
  m.poly([[0, 0, 0], [4, 0, 3], [4, 0, 0]], [0, -1, 0], 'wall-south');
  return m;
}

// --- writing, with the defects -------------------------------------------------------

function diagonal(model) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const { points } of model.polygons) for (const p of points) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

const fmt = (x) => (Math.abs(x) < 5e-13 ? '0' : String(Number(x.toPrecision(15))));
const key = (p) => p.map(fmt).join(' ');

/** OBJ text; `shared` = one vertex per position, else own vertices per polygon. */
function toObj(model, { shared = true, jitter = null, objects = false, comment = '' } = {}) {
  const lines = [`# cornerfold sample model: ${model.name}${comment ? ` (${comment})` : ''}`, '# generated by scripts/gen-models.mjs; units: metres'];
  const index = new Map();
  let count = 0;
  const vertex = (p) => {
    const k = key(p);
    if (shared && index.has(k)) return index.get(k);
    const q = jitter ? jitter(p, k) : p;
    lines.push(`v ${q.map(fmt).join(' ')}`);
    count += 1;
    if (shared) index.set(k, count);
    return count;
  };
  let group = null;
  for (const { points, group: g } of model.polygons) {
    if (objects && g !== group) { lines.push(`o ${g}`); group = g; }
    const ids = points.map(vertex);
    lines.push(`f ${ids.join(' ')}`);
  }
  return lines.join('\n') + '\n';
}

function variants(model) {
  const tol = 1e-4 * diagonal(model);
  const out = { [`${model.name}.obj`]: toObj(model, { objects: true }) };
  // split: one object per polygon, own vertex copies (§9.1's "several meshes").
  const split = new Model(model.name);
  model.polygons.forEach((p, i) => split.polygons.push({ points: p.points, group: `${p.group}-${i}` }));
  out[`${model.name}-split.obj`] = toObj(split, { shared: false, objects: true, comment: 'one object per polygon' });
  // cracks: like split, each copy moved by < tol/4 per axis (seeded per model).
  const rc = mulberry32(7 + model.name.length);
  out[`${model.name}-cracks.obj`] = toObj(split, {
    shared: false, objects: true, comment: `cracks below ${fmt(tol / 4)} m per axis`,
    jitter: (p) => p.map((x) => x + (rc() * 2 - 1) * tol * 0.24),
  });
  // duplicates: every third polygon twice, every other duplicate reversed.
  const dup = new Model(model.name);
  model.polygons.forEach((p, i) => {
    dup.polygons.push(p);
    if (i % 3 === 0) dup.polygons.push({ points: i % 2 ? p.points : [...p.points].reverse(), group: p.group });
  });
  out[`${model.name}-duplicates.obj`] = toObj(dup, { objects: true, comment: 'duplicated faces' });
  // flipped: every other polygon wound the wrong way.
  const flip = new Model(model.name);
  model.polygons.forEach((p, i) => flip.polygons.push({ points: i % 2 ? [...p.points].reverse() : p.points, group: p.group }));
  out[`${model.name}-flipped.obj`] = toObj(flip, { objects: true, comment: 'inconsistent orientation' });
  // T-junctions: every quad cut in two across its first and third edge.
  const tj = new Model(model.name);
  const rt = mulberry32(5 + model.name.length);
  const lerp = (a, b, t) => a.map((x, k) => x + (b[k] - x) * t);
  for (const p of model.polygons) {
    if (p.points.length !== 4) { tj.polygons.push(p); continue; }
    const [a, b, c, d] = p.points;
    // cut at a random fraction, so that the neighbours' cuts do not meet
    const t = 0.3 + 0.4 * rt();
    const m1 = lerp(a, b, t), m2 = lerp(d, c, t);
    tj.polygons.push({ points: [a, m1, m2, d], group: p.group }, { points: [m1, b, c, m2], group: p.group });
  }
  out[`${model.name}-tjunctions.obj`] = toObj(tj, { objects: true, comment: 'T-junctions' });
  // noise: every (shared) vertex moved by up to NOISE per axis.
  const rn = mulberry32(11 + model.name.length);
  out[`${model.name}-noise.obj`] = toObj(model, { objects: true, comment: `noise ${NOISE} m per axis`, jitter: (p) => p.map((x) => x + (rn() * 2 - 1) * NOISE) });
  return out;
}

function main() {
  const args = process.argv.slice(2);
  const root = join(dirname(fileURLToPath(import.meta.url)), '..');
  const big = args.indexOf('--big');
  if (big >= 0) {
    const n = Number(args[big + 1]);
    if (!Number.isFinite(n) || n < 1000) throw new Error('--big N needs a triangle count ≥ 1000');
    const o = args.indexOf('--out');
    const path = o >= 0 ? args[o + 1] : join(root, 'public', 'models', 'big.obj');
    const facets = 64, wallRows = 20, floorRows = 40;
    const along = Math.max(1, Math.round(n / (2 * facets + 4 * wallRows + 2 * floorRows)));
    const text = toObj(hall({ facets, along, wallRows, floorRows, name: `hall-big-${n}` }), { shared: false, objects: true, comment: `about ${n} triangles` });
    writeFileSync(path, text);
    console.log(`wrote ${path}`);
    return;
  }
  const dir = join(root, 'public', 'models');
  mkdirSync(dir, { recursive: true });
  const files = {};
  for (const m of [boxModel(), lShape(), pentagon(), hipped(), hall()]) Object.assign(files, variants(m));
  for (const m of [sphere(), plane(), twoEdges(), street()]) files[`${m.name}.obj`] = toObj(m, { objects: true });
  if (args.includes('--check')) {
    // The committed models must be what this script writes (golden files).
    const stale = Object.entries(files).filter(([name, text]) => {
      try { return readFileSync(join(dir, name), 'utf8') !== text; } catch { return true; }
    }).map(([name]) => name);
    if (stale.length > 0) {
      console.error(`public/models out of date: ${stale.join(', ')} (run node scripts/gen-models.mjs)`);
      process.exit(1);
    }
    console.log(`${Object.keys(files).length} models up to date`);
    return;
  }
  for (const [name, text] of Object.entries(files)) writeFileSync(join(dir, name), text);
  console.log(`wrote ${Object.keys(files).length} models to ${dir}`);
}

main();
