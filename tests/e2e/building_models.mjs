// A generated building for the browser tests and the bench: a "comb" — a long slab with
// teeth along one side, so that it has many corners (convex and re-entrant). With 12 teeth
// (the first flush with the slab's end) its footprint has 50 vertices: 100 corners.
// Written as OBJ polygons (the core's reader ear-clips the non-convex roof and floor).

/** Footprint of the comb, counter-clockwise seen from above (z up). */
export function combFootprint(teeth = 12, { width = 6, gap = 6, depth = 10, reach = 6 } = {}) {
  const pitch = width + gap;
  const length = teeth * pitch;
  const pts = [[0, 0], [length, 0], [length, depth]];
  for (let k = teeth - 1; k >= 0; k--) {
    const x0 = k * pitch;
    const x1 = x0 + width;
    pts.push([x1, depth], [x1, depth + reach], [x0, depth + reach]);
    if (k > 0) pts.push([x0, depth]); // the first tooth is flush with the slab's end x = 0
  }
  return pts;
}

/** The comb as an OBJ prism of height `height`: floor, roof, one quad per wall. */
export function combObj(teeth = 12, height = 6, dims = undefined) {
  const fp = combFootprint(teeth, dims);
  const n = fp.length;
  const lines = [`# cornerfold test model: a comb with ${teeth} teeth, ${2 * n} corners (tests/e2e/building_models.mjs)`];
  for (const [x, y] of fp) lines.push(`v ${x} ${y} 0`);
  for (const [x, y] of fp) lines.push(`v ${x} ${y} ${height}`);
  // Floor seen from below (clockwise from above), roof counter-clockwise from above.
  lines.push(`f ${fp.map((_, i) => n - i).join(' ')}`);
  lines.push(`f ${fp.map((_, i) => n + i + 1).join(' ')}`);
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    lines.push(`f ${i + 1} ${j + 1} ${n + j + 1} ${n + i + 1}`);
  }
  return lines.join('\n') + '\n';
}
