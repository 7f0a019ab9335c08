// Small 3d vector helpers, a fixed-seed PRNG and the rounding the corpus writes.
// Everything the generator derives is computed from the *rounded* values it writes,
// so the expectations describe exactly the configuration on disk.

export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const norm = (a) => Math.hypot(a[0], a[1], a[2]);
export const unit = (a) => scale(a, 1 / norm(a));
export const angle = (a, b) => Math.atan2(norm(cross(a, b)), dot(a, b));
export const deg = (r) => (r * 180) / Math.PI;
export const rad = (d) => (d * Math.PI) / 180;
export const dist = (a, b) => norm(sub(a, b));

/** Solve the 3×3 system rows·x = rhs (Cramer); throws on a singular system. */
export function solve3(rows, rhs) {
  const det = dot(rows[0], cross(rows[1], rows[2]));
  if (Math.abs(det) < 1e-12) throw new Error('singular 3x3 system');
  const cols = [0, 1, 2].map((k) => {
    const m = rows.map((r, i) => r.map((v, j) => (j === k ? rhs[i] : v)));
    return dot(m[0], cross(m[1], m[2])) / det;
  });
  return cols;
}

/** Round to 12 decimals (what the corpus files carry); -0 becomes 0. */
export function r12(x) {
  const v = Math.round(x * 1e12) / 1e12;
  return Object.is(v, -0) ? 0 : v;
}
export const r12v = (a) => a.map(r12);

/** mulberry32: a tiny deterministic PRNG (fixed seeds only). */
export function prng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
export const uniform = (rnd, lo, hi) => lo + (hi - lo) * rnd();
