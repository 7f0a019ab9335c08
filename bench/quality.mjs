// Buildability figures of a triangle mesh, computed the same way for our corner solution
// and for the naive prism union (docs/BENCHMARKS.md says what each one means):
//   short_edges  crease or boundary edges shorter than T (an edge between two coplanar
//                triangles is a triangulation artefact, not an edge anybody builds);
//   sharp_angles corners of a face below α: triangle corners whose two sides are both
//                crease/boundary edges;
//   slivers      triangles thinner than T (height over the longest side).

const key = (a, b) => (a < b ? `${a},${b}` : `${b},${a}`);

export function quality(positions, triangles, T, alphaDeg) {
  const P = (i) => [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const len = (a) => Math.hypot(a[0], a[1], a[2]);
  const nt = triangles.length / 3;
  const normals = [];
  const edgeTris = new Map();
  let slivers = 0;
  for (let t = 0; t < nt; t++) {
    const [a, b, c] = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
    const n = cross(sub(P(b), P(a)), sub(P(c), P(a)));
    const area2 = len(n);
    normals.push(area2 > 0 ? n.map((v) => v / area2) : [0, 0, 0]);
    const longest = Math.max(len(sub(P(b), P(a))), len(sub(P(c), P(b))), len(sub(P(a), P(c))));
    if (longest > 0 && area2 / longest < T) slivers++;
    for (const [u, v] of [[a, b], [b, c], [c, a]]) {
      const k = key(u, v);
      if (!edgeTris.has(k)) edgeTris.set(k, []);
      edgeTris.get(k).push(t);
    }
  }
  const crease = new Set();
  let shortEdges = 0;
  for (const [k, tris] of edgeTris) {
    const coplanar = tris.length === 2 && dot(normals[tris[0]], normals[tris[1]]) > 1 - 1e-9;
    if (coplanar) continue;
    crease.add(k);
    const [u, v] = k.split(',').map(Number);
    if (len(sub(P(u), P(v))) < T) shortEdges++;
  }
  let sharpAngles = 0;
  const cosAlpha = Math.cos((alphaDeg * Math.PI) / 180);
  for (let t = 0; t < nt; t++) {
    const v = [triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]];
    for (let k = 0; k < 3; k++) {
      const [p, q, r] = [v[k], v[(k + 1) % 3], v[(k + 2) % 3]];
      if (!crease.has(key(p, q)) || !crease.has(key(p, r))) continue;
      const e1 = sub(P(q), P(p));
      const e2 = sub(P(r), P(p));
      const l = len(e1) * len(e2);
      if (l > 0 && dot(e1, e2) / l > cosAlpha) sharpAngles++;
    }
  }
  return { triangles: nt, vertices: positions.length / 3, short_edges: shortEdges, sharp_angles: sharpAngles, slivers };
}
