// The naive corner a user builds today (issue 6): every edge's detail extruded as a prism
// along its edge and the prisms unioned with manifold-3d. The profile is the edge
// composition (§6.2: the θ-instance of the detail's envelope contour in the plane normal
// to the edge at distance d, from the core's `Composition.edge_composition`), closed into
// a polygon through v0 (the edge point at distance d, where the structural axes cross).
// Each prism runs from s = d back past the top by the profile's radius, so that the
// prisms overlap at the corner as they would in a CAD model.

import Module from 'manifold-3d';

import { quality } from './quality.mjs';

let wasm = null;
export async function loadManifold() {
  if (!wasm) {
    wasm = await Module();
    wasm.setup();
  }
  return wasm;
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => {
  const l = Math.hypot(...a);
  return a.map((v) => v / l);
};

function prism(M, top, edge, d, contour) {
  const e = unit(edge);
  const o = top.map((t, k) => t + d * e[k]);
  const w = e.map((v) => -v); // extrusion direction: back towards (and past) the top
  const first = contour.find((p) => Math.hypot(...sub(p, o)) > 1e-12) ?? [1, 0, 0];
  let u = sub(first, o);
  u = unit(sub(u, e.map((v) => v * dot(u, e))));
  const v = cross(w, u);
  let poly = [...contour.map((p) => [dot(sub(p, o), u), dot(sub(p, o), v)]), [0, 0]];
  let area = 0;
  for (let k = 0; k < poly.length; k++) {
    const [a, b] = [poly[k], poly[(k + 1) % poly.length]];
    area += a[0] * b[1] - a[1] * b[0];
  }
  if (area < 0) poly = poly.reverse();
  const radius = Math.max(...poly.map((p) => Math.hypot(p[0], p[1])));
  const length = d + radius;
  const section = new M.CrossSection([poly], 'Positive');
  const solid = M.Manifold.extrude(section, length);
  // Column-major 4×4: local x → u, y → v, z → w, origin o.
  const m = [u[0], u[1], u[2], 0, v[0], v[1], v[2], 0, w[0], w[1], w[2], 0, o[0], o[1], o[2], 1];
  const placed = solid.transform(m);
  section.delete();
  solid.delete();
  return placed;
}

/** The naive union for one case: time (ms) and quality, or an error. */
export async function naiveCorner(data) {
  const M = await loadManifold();
  const { skeleton, d, edge_composition: edgeComposition, T, alpha_deg: alpha } = data;
  const t0 = performance.now();
  let result;
  const prisms = [];
  try {
    for (let i = 0; i < skeleton.edges.length; i++) {
      const contour = edgeComposition[i]?.[0];
      if (!contour || contour.length < 2) throw new Error(`edge ${i}: no envelope contour`);
      prisms.push(prism(M, skeleton.top, skeleton.edges[i], d, contour));
    }
    result = M.Manifold.union(prisms);
    const mesh = result.getMesh();
    const ms = performance.now() - t0;
    const positions = new Float64Array(mesh.numVert * 3);
    for (let k = 0; k < mesh.numVert; k++) {
      for (let c = 0; c < 3; c++) positions[3 * k + c] = mesh.vertProperties[k * mesh.numProp + c];
    }
    const parts = result.decompose();
    const status = result.status();
    const out = {
      ms,
      status,
      components: parts.length,
      genus: result.genus(),
      single_manifold: status === 'NoError' && parts.length === 1,
      ...quality(positions, mesh.triVerts, T, alpha),
    };
    for (const p of parts) p.delete();
    return out;
  } catch (e) {
    return { error: String(e?.message ?? e) };
  } finally {
    for (const p of prisms) p.delete();
    result?.delete();
  }
}
